/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankFrame.H"
#include "foamMotionSource.H"
#include "staticFvMesh.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::tankFrame::frameType>
Foam::tankFrame::frameTypeNames
({
    { frameType::movingMesh, "movingMesh" },
    { frameType::tankFixed, "tankFixed" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tankFrame::tankFrame(const Time& runTime)
:
    runTime_(runTime),
    dict_
    (
        IOobject
        (
            "sloshingProperties",
            runTime.constant(),
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    ),
    type_
    (
        frameTypeNames.getOrDefault("frame", dict_, frameType::movingMesh)
    ),
    velocityFromFlux_(dict_.getOrDefault<bool>("velocityFromFlux", true)),
    law_(runTime)
{
    Info<< "Frame: " << frameTypeNames[type_]
        << ", tank motion: " << law_.type()
        << ", cell velocity from face fluxes: "
        << (velocityFromFlux_ ? "yes" : "no") << nl << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::tankFrame::tankAxes
(
    vector& gApparent,
    vector& Omega,
    vector& OmegaDot,
    vector& centre,
    const vector& g
) const
{
    const tankKinematics::State s(law_.state(runTime_.value()));

    gApparent = toFoam(s.rotateToTank(toTankKinematics(g) - s.acceleration));
    Omega = toFoam(s.rotateToTank(s.omega));
    OmegaDot = toFoam(s.rotateToTank(s.omegaDot));
    centre = toFoam(s.centre);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::autoPtr<Foam::dynamicFvMesh> Foam::tankFrame::newMesh() const
{
    const IOobject io
    (
        polyMesh::defaultRegion,
        runTime_.timeName(),
        runTime_,
        IOobject::MUST_READ
    );

    if (tankFixed())
    {
        return autoPtr<dynamicFvMesh>(new staticFvMesh(io));
    }

    return dynamicFvMesh::New(io);
}


void Foam::tankFrame::checkPlanar(const fvMesh& mesh) const
{
    if (mesh.nGeometricD() == 3 || !law_.moving())
    {
        return;
    }

    // The empty direction as built
    const Vector<label>& D = mesh.geometricD();
    vector normal(Zero);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (D[d] < 0)
        {
            normal[d] = 1;
        }
    }

    // Sample the run: the angular velocity must stay along the normal
    const label nSamples = 200;
    const scalar t0 = runTime_.startTime().value();
    const scalar t1 = runTime_.endTime().value();

    for (label i = 0; i <= nSamples; ++i)
    {
        const scalar t = t0 + (t1 - t0)*i/nSamples;
        const vector omega(toFoam(law_.state(t).omega));

        if (mag(omega ^ normal) > 1e-12*(1 + mag(omega)))
        {
            FatalErrorInFunction
                << "The case is 2D in the plane normal to " << normal
                << " but the tank motion " << law_.type()
                << " rotates about " << omega/(mag(omega) + VSMALL)
                << " at t = " << t << nl
                << "    A 2D tank may only rotate about the normal of its"
                << " plane; use a 3D mesh for this motion."
                << exit(FatalError);
        }
    }
}


void Foam::tankFrame::updateGh
(
    const uniformDimensionedVectorField& g,
    const dimensionedScalar& ghRef,
    volScalarField& gh,
    surfaceScalarField& ghf
) const
{
    vector gApparent, Omega, OmegaDot, centre;
    tankAxes(gApparent, Omega, OmegaDot, centre, g.value());

    const fvMesh& mesh = gh.mesh();
    const dimensionedVector gA("gApparent", g.dimensions(), gApparent);
    const dimensionedVector W("Omega", dimless/dimTime, Omega);
    const dimensionedVector c("centre", dimLength, centre);

    // -grad(gh) = -(apparent gravity) + Omega x (Omega x r): the apparent
    // gravity and the centrifugal acceleration as one potential
    gh = (gA & mesh.C()) + 0.5*magSqr(W ^ (mesh.C() - c)) - ghRef;
    ghf = (gA & mesh.Cf()) + 0.5*magSqr(W ^ (mesh.Cf() - c)) - ghRef;
}


Foam::tmp<Foam::volVectorField> Foam::tankFrame::inertialForce
(
    const volScalarField& rho,
    const volVectorField& U
) const
{
    vector gApparent, Omega, OmegaDot, centre;
    tankAxes(gApparent, Omega, OmegaDot, centre, vector::zero);

    const fvMesh& mesh = U.mesh();
    const dimensionedVector W("Omega", dimless/dimTime, Omega);
    const dimensionedVector dW("OmegaDot", dimless/sqr(dimTime), OmegaDot);
    const dimensionedVector c("centre", dimLength, centre);

    return -rho*((dW ^ (mesh.C() - c)) + 2*(W ^ U));
}


void Foam::tankFrame::makeRelative(volVectorField& U) const
{
    const tankKinematics::State s(law_.state(runTime_.value()));

    const fvMesh& mesh = U.mesh();

    // Tank axes coincide with the lab at t = 0 (R = I); in general the
    // frame velocity of point x is R^T (V + omega x R (x - c))
    const dimensionedVector V
    (
        "V", dimVelocity, toFoam(s.rotateToTank(s.velocity))
    );
    const dimensionedVector W
    (
        "Omega", dimless/dimTime, toFoam(s.rotateToTank(s.omega))
    );
    const dimensionedVector c("centre", dimLength, toFoam(s.centre));

    U -= V + (W ^ (mesh.C() - c));
    U.correctBoundaryConditions();

    Info<< "Tank-fixed frame: U made relative to the tank at t = "
        << runTime_.timeName() << " (frame velocity " << V.value()
        << ", angular velocity " << W.value() << ")" << nl << endl;
}


Foam::tmp<Foam::volVectorField> Foam::tankFrame::labVelocity
(
    const volVectorField& U
) const
{
    const tankKinematics::State s(law_.state(runTime_.value()));

    const fvMesh& mesh = U.mesh();
    const dimensionedVector V
    (
        "V", dimVelocity, toFoam(s.rotateToTank(s.velocity))
    );
    const dimensionedVector W
    (
        "Omega", dimless/dimTime, toFoam(s.rotateToTank(s.omega))
    );
    const dimensionedVector c("centre", dimLength, toFoam(s.centre));
    const dimensionedTensor R("R", dimless, toFoam(s.R));

    tmp<volVectorField> tUlab
    (
        new volVectorField
        (
            IOobject
            (
                "Ulab",
                runTime_.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            R & (U + V + (W ^ (mesh.C() - c)))
        )
    );

    return tUlab;
}


// ************************************************************************* //
