/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankKinematicsMotion.H"
#include "foamMotionSource.H"
#include "tankKinematics/motionLawFactory.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::tankKinematicsMotion::tankKinematicsMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    solidBodyMotionFunction(SBMFCoeffs, runTime)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::septernion
Foam::solidBodyMotionFunctions::tankKinematicsMotion::septernionOf
(
    const tankKinematics::State& state
)
{
    const tensor R(toFoam(state.R));
    const vector c(toFoam(state.centre));
    const vector d(toFoam(state.translation));

    return septernion(c - (R.T() & (c + d)), quaternion(R));
}


Foam::septernion
Foam::solidBodyMotionFunctions::tankKinematicsMotion::transformation() const
{
    const septernion TR(septernionOf(law_->state(time_.value())));

    DebugInFunction
        << "Time = " << time_.value() << " transformation: " << TR << endl;

    return TR;
}


bool Foam::solidBodyMotionFunctions::tankKinematicsMotion::read
(
    const dictionary& SBMFCoeffs
)
{
    solidBodyMotionFunction::read(SBMFCoeffs);

    law_ = tankKinematics::newMotionLaw
    (
        type(),
        foamMotionSource(SBMFCoeffs_, time_.globalPath()),
        time_.endTime().value()
    );

    return true;
}


// ************************************************************************* //
