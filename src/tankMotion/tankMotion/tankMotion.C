/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankMotion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{
    defineTypeNameAndDebug(tankMotion, 0);
    addToRunTimeSelectionTable
    (
        solidBodyMotionFunction,
        tankMotion,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::tankMotion::tankMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    tankKinematicsMotion(SBMFCoeffs, runTime)
{
    // read() is virtual: call it here, where type() is already "tankMotion"
    read(SBMFCoeffs);
}


// ************************************************************************* //
