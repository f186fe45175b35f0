/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "swayMotion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{
    defineTypeNameAndDebug(swayMotion, 0);
    addToRunTimeSelectionTable
    (
        solidBodyMotionFunction,
        swayMotion,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::swayMotion::swayMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    tankKinematicsMotion(SBMFCoeffs, runTime)
{
    // read() is virtual: call it here, where type() is already "swayMotion"
    read(SBMFCoeffs);
}


// ************************************************************************* //
