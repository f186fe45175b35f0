/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankMotionLaw.H"
#include "foamMotionSource.H"
#include "tankKinematics/motionLawFactory.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tankMotionLaw::tankMotionLaw(const dictionary& dict, const Time& runTime)
:
    law_(),
    type_(dict.get<word>("solidBodyMotionFunction"))
{
    law_ = tankKinematics::newMotionLaw
    (
        type_,
        foamMotionSource
        (
            dict.optionalSubDict(type_ + "Coeffs"),
            runTime.globalPath()
        ),
        runTime.endTime().value()
    );
}


Foam::tankMotionLaw::tankMotionLaw(const Time& runTime)
:
    law_(),
    type_("none")
{
    IOobject io
    (
        "dynamicMeshDict",
        runTime.constant(),
        runTime,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );

    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }

    const IOdictionary meshDict(io);

    if (meshDict.getOrDefault<word>("dynamicFvMesh", "staticFvMesh") == "staticFvMesh")
    {
        return;
    }

    const dictionary& dict = meshDict.optionalSubDict("solidBodyCoeffs");
    if (!dict.found("solidBodyMotionFunction"))
    {
        FatalIOErrorInFunction(meshDict)
            << "the tank moves (dynamicFvMesh "
            << meshDict.get<word>("dynamicFvMesh")
            << ") but no solidBodyMotionFunction is given" << nl
            << exit(FatalIOError);
    }

    *this = tankMotionLaw(dict, runTime);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

tankKinematics::State Foam::tankMotionLaw::state(const scalar t) const
{
    return law_ ? law_->state(t) : tankKinematics::State();
}


// ************************************************************************* //
