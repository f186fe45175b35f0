/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pitchMotion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{
    defineTypeNameAndDebug(pitchMotion, 0);
    addToRunTimeSelectionTable
    (
        solidBodyMotionFunction,
        pitchMotion,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::pitchMotion::pitchMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    tankKinematicsMotion(SBMFCoeffs, runTime)
{
    // read() is virtual: call it here, where type() is already "pitchMotion"
    read(SBMFCoeffs);
}


// ************************************************************************* //
