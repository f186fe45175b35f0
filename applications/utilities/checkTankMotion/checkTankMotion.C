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

      - \par -accelerationTable \<file\>
        Instead of checking the mesh, write the law as the table of a static
        mesh in the tank frame for OpenFOAM's tabulatedAccelerationSource
        (file format of tabulated6DoFAcceleration): at each time
        (t ((a) (Omega) (dOmega/dt))), all in tank axes, with
        a = g0 - R^T (g0 - a_c): the source sets g = g0 - a, so the
        apparent gravity is the lab gravity g0 (constant/g) turned into
        tank axes less the acceleration a_c of the rotation centre. The
        mesh must have its origin at the law's rotation centre (the source
        takes r as the cell centre). Times from 0 to endTime (controlDict)
        every -tableStep (default 1e-3 s)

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
#include "uniformDimensionedFields.H"
#include "OFstream.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The law as tabulatedAccelerationSource's table, in tank axes
void writeAccelerationTable
(
    const tankMotionLaw& law,
    const Time& runTime,
    const fileName& file,
    const scalar step
)
{
    if (!(step > 0))
    {
        FatalErrorInFunction
            << "-tableStep " << step << " must be positive" << exit(FatalError);
    }

    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const tankKinematics::Vector g0(toTankKinematics(g.value()));

    const scalar endTime = runTime.endTime().value();
    const label n = ceil(endTime/step - 1e-9);

    OFstream os(file);
    os.precision(15);
    os  << "// (t ((a) (Omega) (dOmega/dt))) in tank axes, from the law "
        << law.type() << nl << '(' << nl;
    for (label i = 0; i <= n; ++i)
    {
        const scalar t = min(i*step, endTime);
        const tankKinematics::State s(law.state(t));

        const vector a(toFoam(g0 - s.rotateToTank(g0 - s.acceleration)));
        const vector omega(toFoam(s.rotateToTank(s.omega)));
        const vector omegaDot(toFoam(s.rotateToTank(s.omegaDot)));

        os  << "    (" << t << " (" << a << ' ' << omega << ' ' << omegaDot
            << "))" << nl;
    }
    os  << ')' << nl;

    Info<< "Wrote " << n + 1 << " times of the law to " << file << nl;
}

} // End anonymous namespace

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

    argList::addOption
    (
        "accelerationTable",
        "file",
        "Write the law as a tabulatedAccelerationSource table (tank axes,"
        " origin at the rotation centre) instead of checking the mesh"
    );

    argList::addOption
    (
        "tableStep",
        "s",
        "Time step of the -accelerationTable (default 1e-3)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    const scalar tolerance = args.getOrDefault<scalar>("tolerance", GREAT);

    const tankMotionLaw law(runTime);
    Info<< "Motion law: " << law.type() << nl << endl;

    if (args.found("accelerationTable"))
    {
        writeAccelerationTable
        (
            law,
            runTime,
            args.get<fileName>("accelerationTable"),
            args.getOrDefault<scalar>("tableStep", 1e-3)
        );

        Info<< nl << "End\n" << endl;
        return 0;
    }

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
