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
    velocityFromFlux_(dict_.getOrDefault<bool>("velocityFromFlux", false)),
    law_(runTime)
{
    Info<< "Frame: " << frameTypeNames[type_]
        << ", tank motion: " << law_.type() << nl << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tankFrame::frameMotion Foam::tankFrame::motion() const
{
    const tankKinematics::State s(law_.state(runTime_.value()));

    return frameMotion
    {
        dimensionedTensor("R", dimless, toFoam(s.R)),
        dimensionedVector
        (
            "V", dimVelocity, toFoam(s.rotateToTank(s.velocity))
        ),
        dimensionedVector
        (
            "a", dimAcceleration, toFoam(s.rotateToTank(s.acceleration))
        ),
        dimensionedVector
        (
            "Omega", dimless/dimTime, toFoam(s.rotateToTank(s.omega))
        ),
        dimensionedVector
        (
            "OmegaDot", dimless/sqr(dimTime), toFoam(s.rotateToTank(s.omegaDot))
        ),
        dimensionedVector("centre", dimLength, toFoam(s.centre))
    };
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
    Info<< "Cell velocity from the face fluxes: "
        << (velocityFromFlux_ ? "yes" : "no") << nl << endl;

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
    const frameMotion m(motion());
    const fvMesh& mesh = gh.mesh();

    // Apparent gravity in tank axes: R^T g - a
    const dimensionedVector gA((m.R.T() & g) - m.a);

    // -grad(gh) = -(apparent gravity) + Omega x (Omega x r): the apparent
    // gravity and the centrifugal acceleration as one potential. Products
    // that mix components take named operands, never a temporary they
    // could be written into (see sloshingReconstruct.H)
    const volVectorField r(mesh.C() - m.centre);
    const surfaceVectorField rf(mesh.Cf() - m.centre);
    gh = (gA & mesh.C()) + 0.5*magSqr(m.Omega ^ r) - ghRef;
    ghf = (gA & mesh.Cf()) + 0.5*magSqr(m.Omega ^ rf) - ghRef;
}


Foam::tmp<Foam::volVectorField> Foam::tankFrame::inertialForce
(
    const volScalarField& rho,
    const volVectorField& U
) const
{
    const frameMotion m(motion());
    const fvMesh& mesh = U.mesh();

    const volVectorField r(mesh.C() - m.centre);

    return -rho*((m.OmegaDot ^ r) + 2*(m.Omega ^ U));
}


void Foam::tankFrame::makeRelative(volVectorField& U) const
{
    const frameMotion m(motion());
    const fvMesh& mesh = U.mesh();

    // Tank axes coincide with the lab at t = 0 (R = I); in general the
    // frame velocity of point x is V + Omega x (x - c) in tank axes
    const volVectorField r(mesh.C() - m.centre);
    U -= m.V + (m.Omega ^ r);
    U.correctBoundaryConditions();

    Info<< "Tank-fixed frame: U made relative to the tank at t = "
        << runTime_.timeName() << " (frame velocity " << m.V.value()
        << ", angular velocity " << m.Omega.value() << ")" << nl << endl;
}


Foam::tmp<Foam::volVectorField> Foam::tankFrame::labVelocity
(
    const volVectorField& U
) const
{
    const frameMotion m(motion());
    const fvMesh& mesh = U.mesh();
    const volVectorField r(mesh.C() - m.centre);
    const volVectorField Uabs(U + m.V + (m.Omega ^ r));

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
            m.R & Uabs
        )
    );

    return tUlab;
}


// ************************************************************************* //
