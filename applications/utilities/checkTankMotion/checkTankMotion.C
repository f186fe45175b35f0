/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    checkTankMotion

Group
    grpMeshManipulationUtilities

Description
    Compares the mesh points written at each time (by moveMesh or a solver
    on a moving mesh) with the tank motion law's transformation of the
    points as built (constant/polyMesh/points), and reports the largest
    distance. The law is read from constant/dynamicMeshDict, exactly as the
    solvers read it.

Usage
    \b checkTankMotion [OPTION]

    Options:
      - \par -tolerance \<m\>
        Exit with status 1 when any point is farther than this from the law

      - \par -points \<list\>
        Instead of checking the mesh, print the law's transformation of
        these tank-frame points at each selected time, one line each:
        "point (x0 y0 z0) -> (x y z)", with 15 significant digits

      - \par -time, -latestTime ...
        The usual time selection

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "timeSelector.H"
#include "Time.H"
#include "pointIOField.H"
#include "polyMesh.H"
#include "tankMotionLaw.H"
#include "foamMotionSource.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Compare the mesh points at each time with the tank motion law"
    );
    timeSelector::addOptions(false, false);
    argList::noParallel();
    argList::addOption
    (
        "tolerance",
        "m",
        "Fail (exit 1) when a point is farther than this from the law"
    );

    argList::addOption
    (
        "points",
        "((x y z) ...)",
        "Print the law's transformation of these tank-frame points at each"
        " selected time instead of checking the mesh"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    const scalar tolerance = args.getOrDefault<scalar>("tolerance", GREAT);

    const tankMotionLaw law(runTime);
    Info<< "Motion law: " << law.type() << nl << endl;

    if (args.found("points"))
    {
        const pointField points0(args.getList<point>("points"));

        const auto oldPrecision = Info().precision(15);
        for (const instant& inst : timeSelector::select0(runTime, args))
        {
            runTime.setTime(inst, 0);
            const tankKinematics::State state(law.state(runTime.value()));

            Info<< "Time = " << runTime.timeName() << nl;
            for (const point& p0 : points0)
            {
                Info<< "point " << p0 << " -> "
                    << toFoam(state.transform(toTankKinematics(p0))) << nl;
            }
        }
        Info().precision(oldPrecision);

        Info<< nl << "End\n" << endl;
        return 0;
    }

    const pointIOField points0
    (
        IOobject
        (
            "points",
            runTime.constant(),
            polyMesh::meshSubDir,
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    scalar maxError = 0;
    scalar maxMoved = 0;
    label nChecked = 0;

    for (const instant& inst : timeSelector::select0(runTime, args))
    {
        runTime.setTime(inst, 0);

        IOobject io
        (
            "points",
            runTime.timeName(),
            polyMesh::meshSubDir,
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (!io.typeHeaderOk<pointIOField>(false))
        {
            continue;
        }
        const pointIOField points(io);

        if (points.size() != points0.size())
        {
            FatalErrorInFunction
                << "Time " << runTime.timeName() << " has " << points.size()
                << " points, the mesh as built " << points0.size()
                << exit(FatalError);
        }

        const tankKinematics::State state(law.state(runTime.value()));

        scalar err = 0;
        scalar moved = 0;
        forAll(points0, pointi)
        {
            const vector x
            (
                toFoam(state.transform(toTankKinematics(points0[pointi])))
            );
            err = max(err, mag(points[pointi] - x));
            moved = max(moved, mag(points[pointi] - points0[pointi]));
        }

        Info<< "Time = " << runTime.timeName()
            << "  max |x - law(x0)| = " << err << " m"
            << "  max |x - x0| = " << moved << " m" << endl;

        maxError = max(maxError, err);
        maxMoved = max(maxMoved, moved);
        ++nChecked;
    }

    Info<< nl << "Checked " << nChecked << " times; maxError " << maxError
        << " m; maxDisplacement " << maxMoved << " m" << nl << endl;

    if (nChecked == 0)
    {
        FatalErrorInFunction
            << "No time with polyMesh/points to check" << exit(FatalError);
    }

    Info<< "End\n" << endl;

    return (maxError <= tolerance) ? 0 : 1;
}


// ************************************************************************* //
