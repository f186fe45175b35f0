/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::tankFrame

Description
    The frame in which sloshingFoam solves, selected by constant/
    sloshingProperties:
    \verbatim
    frame   movingMesh;     // movingMesh (default) | tankFixed
    velocityFromFlux no;    // cell velocity from the face fluxes
                            // (default no)
    \endverbatim

    - movingMesh: the mesh moves with the tank motion of constant/
      dynamicMeshDict (solidBody + libtankMotion); U is the lab velocity.
    - tankFixed: the mesh stays as built and U is the velocity relative to
      the tank. The same law (tankMotionLaw, read from the same
      dynamicMeshDict) gives, at each time, in tank axes: the apparent
      gravity R^T (g - a0) and the centrifugal potential, which enter g.h
      (so they are balanced at the interface exactly as gravity is), and
      the Euler and Coriolis accelerations -(dOmega/dt x r + 2 Omega x U),
      which enter the momentum equation. r is measured from the law's
      rotation centre. At t = 0 the field U read is the lab velocity of the
      fluid and is made relative: U - V(0) - Omega(0) x r, so both frames
      start from the same state (water at rest in the lab, for instance,
      while pitch theta0 sin(wt) starts with an angular velocity).

    velocityFromFlux yes rebuilds the cell velocity from the conservative
    face fluxes after each pressure correction (UfromFlux.H). It removes
    the cell-to-cell velocity pattern interFoam's update leaves in an
    inviscid rotating box, but it is a smoothing of the velocity, applied
    three times a step, and it takes the momentum out of a jet before the
    wall pressure stops it: on a rolling tank (SPHERIC test 10 geometry,
    validation/checks/Allcheck.rollingTank, 10 mm cells) it lowers the
    impact peaks by 15-48 % in the two frames, where interFoam's update
    agrees with stock interFoam in the tank frame
    (tabulatedAccelerationSource) within 5.2 %.
    So interFoam's update is the default.

    2D cases (one cell thick, empty front and back) must rotate about the
    normal of their plane only; any other law is refused before the first
    step.

SourceFiles
    tankFrame.C

\*---------------------------------------------------------------------------*/

#ifndef tankFrame_H
#define tankFrame_H

#include "IOdictionary.H"
#include "Enum.H"
#include "tankMotionLaw.H"
#include "dynamicFvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class argList;

/*---------------------------------------------------------------------------*\
                          Class tankFrame Declaration
\*---------------------------------------------------------------------------*/

class tankFrame
{
public:

    //- The frames
    enum class frameType { movingMesh, tankFixed };

    //- Their names
    static const Enum<frameType> frameTypeNames;


private:

    // Private data

        const Time& runTime_;

        //- constant/sloshingProperties (optional)
        IOdictionary dict_;

        frameType type_;

        //- Reconstruct the cell velocity from the face fluxes after each
        //  pressure correction (see UfromFlux.H)
        bool velocityFromFlux_;

        //- The tank motion, from constant/dynamicMeshDict
        tankMotionLaw law_;


    // Private Member Functions

        //- The frame's motion at the current time, in tank axes
        struct frameMotion
        {
            dimensionedTensor R;            // tank axes to lab axes
            dimensionedVector V;            // velocity of the centre
            dimensionedVector a;            // acceleration of the centre
            dimensionedVector Omega;        // angular velocity
            dimensionedVector OmegaDot;     // angular acceleration
            dimensionedVector centre;       // rotation centre (tank frame)
        };

        frameMotion motion() const;


public:

    // Constructors

        //- Read constant/sloshingProperties and the motion law
        explicit tankFrame(const Time& runTime);


    // Member Functions

        //- The tank-fixed frame?
        bool tankFixed() const
        {
            return type_ == frameType::tankFixed;
        }

        //- Cell velocity from the face fluxes (velocityFromFlux)?
        bool velocityFromFlux() const
        {
            return velocityFromFlux_;
        }

        //- The motion law
        const tankMotionLaw& law() const
        {
            return law_;
        }

        //- The mesh: dynamicMeshDict's in the moving-mesh frame, a static
        //  mesh in the tank-fixed frame
        autoPtr<dynamicFvMesh> newMesh() const;

        //- Refuse a 2D case whose motion turns its plane
        void checkPlanar(const fvMesh& mesh) const;

        //- Tank-fixed frame: g.h with the apparent gravity and the
        //  centrifugal potential at the current time
        void updateGh
        (
            const uniformDimensionedVectorField& g,
            const dimensionedScalar& ghRef,
            volScalarField& gh,
            surfaceScalarField& ghf
        ) const;

        //- Tank-fixed frame: the Euler and Coriolis force density,
        //  -rho (dOmega/dt x r + 2 Omega x U), explicit
        tmp<volVectorField> inertialForce
        (
            const volScalarField& rho,
            const volVectorField& U
        ) const;

        //- Tank-fixed frame, at t = 0: lab velocity to relative velocity
        void makeRelative(volVectorField& U) const;

        //- Tank-fixed frame: the lab velocity, in lab axes, of the fluid at
        //  each cell (R (U + V' + Omega' x r)), named Ulab
        tmp<volVectorField> labVelocity(const volVectorField& U) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
