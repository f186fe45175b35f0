/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::tankSensorFrame

Description
    Where the tank frame of the sensors is in the lab: the motion of the
    mesh.

    The mesh moves with the tank law of constant/dynamicMeshDict
    (tankMotionLaw) when it is a dynamicFvMesh that moves (not a
    staticFvMesh): interFoam or sloshingFoam on a moving mesh. Otherwise
    the mesh is the tank frame itself and the map is the identity: a
    static tank, and sloshingFoam in its tank-fixed frame, which reads the
    same law for the fictitious forces but keeps the mesh as built.

SourceFiles
    tankSensorFrame.C

\*---------------------------------------------------------------------------*/

#ifndef tankSensorFrame_H
#define tankSensorFrame_H

#include "fvMesh.H"
#include "tankMotionLaw.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class tankSensorFrame Declaration
\*---------------------------------------------------------------------------*/

class tankSensorFrame
{
    // Private data

        //- The law the mesh moves with; null when the mesh does not move
        std::unique_ptr<tankMotionLaw> law_;


public:

    // Constructors

        //- For this mesh
        explicit tankSensorFrame(const fvMesh& mesh);


    // Member Functions

        //- Does the mesh move with the tank?
        bool moving() const
        {
            return law_ && law_->moving();
        }

        //- Name of the motion ("none" when the mesh does not move)
        word type() const;

        //- The map from the tank frame to the lab at time t
        tankKinematics::State state(const scalar t) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
