/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankSensorFrame.H"
#include "dynamicFvMesh.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tankSensorFrame::tankSensorFrame(const fvMesh& mesh)
:
    law_()
{
    const dynamicFvMesh* dynMesh = dynamic_cast<const dynamicFvMesh*>(&mesh);
    if (dynMesh && dynMesh->dynamic())
    {
        law_.reset(new tankMotionLaw(mesh.time()));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::tankSensorFrame::type() const
{
    return moving() ? law_->type() : word("none");
}


tankKinematics::State Foam::tankSensorFrame::state(const scalar t) const
{
    return moving() ? law_->state(t) : tankKinematics::State();
}


// ************************************************************************* //
