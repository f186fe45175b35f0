/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Namespace
    Foam::sloshing::fvc

Description
    OpenFOAM's fvc namespace with one function replaced: reconstruct, the
    cell vector from face fluxes, inv(sum Sf Sf/|Sf|) & sum(Sf/|Sf| phi).

    On a 2D mesh the tensor sum Sf Sf/|Sf| is singular along the normal of
    the empty patches. fvc::reconstruct makes it invertible by adding the
    unit tensor of the coordinate directions whose diagonal entry is small
    in the first cell only. That is exact while the empty direction is a
    coordinate axis; on a mesh that has turned out of that alignment (a
    tank section rolled about an in-plane axis, or a mesh generated tilted)
    the tensor stays singular: v1912's interFoam then fails with a floating
    point exception in the first step, and near-singular tensors amplify
    round-off into a cell-to-cell pattern. Here the missing direction is
    taken per cell from the current normal of its own empty faces, n:
        T^+ = inv(T + s n n) - n n / s,    s = tr(T)/2,
    the pseudo-inverse of T in the plane, whatever the plane's orientation.
    3D meshes use fvc::reconstruct unchanged.

    T^+ depends on the geometry only: planarReconstructTensor keeps it on
    the mesh and recomputes it when the mesh moves, so a reconstruction
    costs one face sum and one product per cell (fvc::reconstruct inverts
    the tensor at every call).

    The solver brings this namespace in with a block-scope alias
        namespace fvc = Foam::sloshing::fvc;
    so that interFoam's own pEqn.H, which calls fvc::reconstruct, is included
    unchanged. Every other fvc function is OpenFOAM's, through the using
    directive below (qualified lookup finds the declaration here first).

SourceFiles
    planarReconstruct.C

\*---------------------------------------------------------------------------*/

#ifndef planarReconstruct_H
#define planarReconstruct_H

#include "fvc.H"
#include "MeshObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sloshing
{

/*---------------------------------------------------------------------------*\
                  Class planarReconstructTensor Declaration
\*---------------------------------------------------------------------------*/

class planarReconstructTensor
:
    public MeshObject<fvMesh, MoveableMeshObject, planarReconstructTensor>
{
    // Private data

        //- Per cell: the pseudo-inverse of sum Sf Sf/|Sf| in the plane
        tensorField Tplus_;


    // Private Member Functions

        void calc();


public:

    //- Runtime type information
    TypeName("planarReconstructTensor");


    // Constructors

        explicit planarReconstructTensor(const fvMesh& mesh);


    //- Destructor
    virtual ~planarReconstructTensor() = default;


    // Member Functions

        const tensorField& Tplus() const
        {
            return Tplus_;
        }

        //- Recompute for the moved mesh
        virtual bool movePoints();
};


namespace fvc
{
    using namespace Foam::fvc;

    //- Cell vector from face fluxes, exact in the plane of a 2D mesh of
    //  any orientation
    tmp<volVectorField> reconstruct(const surfaceScalarField& ssf);

    tmp<volVectorField> reconstruct(const tmp<surfaceScalarField>& tssf);

    //- Per-cell unit normal dyad n n of the empty direction (2D meshes;
    //  zero in 3D), from the current geometry of the empty patches
    tmp<tensorField> emptyDirections(const fvMesh& mesh);

} // End namespace fvc
} // End namespace sloshing
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
