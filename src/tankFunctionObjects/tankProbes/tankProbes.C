/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tankProbes.H"
#include "namedLocations.H"
#include "foamMotionSource.H"
#include "volFields.H"
#include "emptyPolyPatch.H"
#include "coupledPolyPatch.H"
#include "boundBox.H"
#include "IOmanip.H"
#include "mapPolyMesh.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(tankProbes, 0);
    addToRunTimeSelectionTable(functionObject, tankProbes, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tensor Foam::functionObjects::tankProbes::planeProjection() const
{
    tensor P(tensor::I);
    const Vector<label>& dirs = mesh_.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (dirs[d] == -1)
        {
            vector e(Zero);
            e[d] = 1;
            P -= e*e;
        }
    }
    return P;
}


void Foam::functionObjects::tankProbes::readSensors(const dictionary& dict)
{
    wordList names;
    const UPtrList<const dictionary> sensors
    (
        namedLocations
        (
            dict, "sensors", "sensor", type() + " '" + name() + "'",
            "{ location (x y z); }", names
        )
    );

    pointField locations(sensors.size());
    forAll(sensors, i)
    {
        locations[i] = sensors[i].get<point>("location");
    }

    names_.transfer(names);
    locations_.transfer(locations);
}


void Foam::functionObjects::tankProbes::checkFields
(
    const dictionary& dict
) const
{
    for (const word& fieldName : fieldNames_)
    {
        if
        (
            foundObject<volScalarField>(fieldName)
         || foundObject<volVectorField>(fieldName)
        )
        {
            continue;
        }

        // Not (yet) registered: accept a field the start time holds
        IOobject io
        (
            fieldName,
            time_.timeName(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if
        (
            io.typeHeaderOk<volScalarField>(true)
         || io.typeHeaderOk<volVectorField>(true)
        )
        {
            continue;
        }

        wordList known(mesh_.sortedNames<volScalarField>());
        known.append(mesh_.sortedNames<volVectorField>());

        FatalIOErrorInFunction(dict)
            << "unknown field '" << fieldName << "' in keyword 'fields' of "
            << type() << " '" << name() << "': not a volScalarField or"
            << " volVectorField of the case (registered: "
            << tankSensorFiles::text(known).c_str() << ")" << nl
            << exit(FatalIOError);
    }
}


void Foam::functionObjects::tankProbes::findPatches(const dictionary& dict)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    labelHashSet ids;
    for (const keyType& key : patchNames_)
    {
        const labelList matches(pbm.indices(key, true));
        if (matches.empty())
        {
            FatalIOErrorInFunction(dict)
                << "unknown patch '" << key << "' in keyword 'patches' of "
                << type() << " '" << name() << "' (patches: "
                << tankSensorFiles::text(pbm.names()).c_str() << ")" << nl
                << exit(FatalIOError);
        }

        for (const label patchi : matches)
        {
            // Empty and coupled patches carry no wall values of their own:
            // an error when named, skipped when matched by a pattern
            const polyPatch& pp = pbm[patchi];
            if (isA<emptyPolyPatch>(pp) || isA<coupledPolyPatch>(pp))
            {
                if (!key.isPattern())
                {
                    FatalIOErrorInFunction(dict)
                        << "patch '" << pp.name() << "' in keyword 'patches'"
                        << " of " << type() << " '" << name() << "' is of"
                        << " type " << pp.type() << ": it has no wall faces"
                        << " of its own" << nl
                        << exit(FatalIOError);
                }
                continue;
            }
            ids.insert(patchi);
        }
    }

    patchIDs_ = ids.sortedToc();
}


void Foam::functionObjects::tankProbes::readPRef(const dictionary& dict)
{
    if (dict.found("pRef"))
    {
        pRef_ = dict.get<scalar>("pRef");
        pRefSource_ = "keyword pRef of " + name();
        return;
    }

    const dictionary& solution = mesh_.solutionDict();
    for (const word algorithm : {"PIMPLE", "PISO", "SIMPLE"})
    {
        const dictionary* algDict = solution.findDict(algorithm);
        if (algDict && algDict->found("pRefValue"))
        {
            pRef_ = algDict->get<scalar>("pRefValue");
            pRefSource_ = "pRefValue of system/fvSolution " + algorithm;
            return;
        }
    }

    pRef_ = 0;
    pRefSource_ = "no pRef and no pRefValue in system/fvSolution";
}


void Foam::functionObjects::tankProbes::attach(const dictionary& dict)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const tankKinematics::State state(frame_.state(time_.value()));
    const tensor P(planeProjection());
    const bool twoD = (mesh_.nGeometricD() < 3);
    const label nSensors = names_.size();
    const label myProc = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // Thickness of a 2D mesh, for the in-plane size of a wall face
    scalar thickness = 1;
    if (twoD)
    {
        const boundBox bb(mesh_.points(), true);
        thickness = mag((tensor::I - P) & bb.span());
    }

    auto tankFrame = [&state](const point& x)
    {
        return toFoam(state.toTankFrame(toTankKinematics(x)));
    };

    ownerProc_.setSize(nSensors);
    faces_.setSize(nSensors);
    discFaces_.setSize(nSensors);
    discWeights_.setSize(nSensors);

    const dictionary& sensorsDict = dict.subDict("sensors");

    Info<< type() << ' ' << name() << ": " << nSensors << " sensors on "
        << tankSensorFiles::text(patchNames_).c_str()
        << ", sensorDiameter " << sensorDiameter_
        << " m; p is written as p - " << pRef_ << " (" << pRefSource_.c_str()
        << "); mesh motion " << frame_.type() << nl;

    forAll(names_, sensori)
    {
        const point& location = locations_[sensori];

        // The nearest face of this processor
        scalar myDist = GREAT;
        labelPair myFace(-1, -1);
        for (const label patchi : patchIDs_)
        {
            const vectorField::subField Cf(pbm[patchi].faceCentres());
            forAll(Cf, facei)
            {
                const scalar d = mag(P & (tankFrame(Cf[facei]) - location));
                if (d < myDist)
                {
                    myDist = d;
                    myFace = labelPair(patchi, facei);
                }
            }
        }

        // The globally nearest face; ties go to the lowest processor
        const scalar dist = returnReduce(myDist, minOp<scalar>());
        const label owner = returnReduce
        (
            (myFace.first() >= 0 && myDist == dist) ? myProc : nProcs,
            minOp<label>()
        );

        if (owner == nProcs)
        {
            FatalIOErrorInFunction(dict)
                << "the patches "
                << tankSensorFiles::text(patchNames_).c_str() << " of "
                << type() << " '" << name() << "' have no faces" << nl
                << exit(FatalIOError);
        }

        // Owner's face geometry in the tank frame; the size of its cell
        point centre(Zero);
        vector normal(Zero);
        scalar cellSize = 0;
        label sensorPatch = -1;
        if (myProc == owner)
        {
            const polyPatch& pp = pbm[myFace.first()];
            const label facei = myFace.second();
            const point Cf(pp.faceCentres()[facei]);
            const vector Sf(pp.faceAreas()[facei]);
            const point& Cc = mesh_.cellCentres()[pp.faceCells()[facei]];

            centre = tankFrame(Cf);
            normal = toFoam(state.rotateToTank(toTankKinematics(Sf/mag(Sf))));
            const scalar faceSize =
                twoD ? mag(Sf)/max(thickness, VSMALL) : Foam::sqrt(mag(Sf));
            cellSize = max(2*mag(P & (Cf - Cc)), faceSize);
            sensorPatch = myFace.first();
        }
        reduce(centre, sumOp<point>());
        reduce(normal, sumOp<vector>());
        reduce(cellSize, maxOp<scalar>());
        reduce(sensorPatch, maxOp<label>());

        if (dist > cellSize)
        {
            FatalIOErrorInFunction(sensorsDict.subDict(names_[sensori]))
                << "sensor '" << names_[sensori] << "' of " << type() << " '"
                << name() << "' at " << location << " is " << dist
                << " m from the nearest face of "
                << tankSensorFiles::text(patchNames_).c_str()
                << ", more than one cell (" << cellSize << " m):"
                << " a sensor must sit on a wall" << nl
                << exit(FatalIOError);
        }

        ownerProc_[sensori] = owner;
        faces_[sensori] = (myProc == owner) ? myFace : labelPair(-1, -1);

        // The faces averaged over
        DynamicList<labelPair> disc;
        DynamicList<scalar> weights;
        if (sensorDiameter_ > 0)
        {
            const scalar radius = 0.5*sensorDiameter_;
            const scalar cosMax = Foam::sqrt(0.5);    // cos 45 degrees
            const polyPatch& pp = pbm[sensorPatch];
            const vectorField::subField Cf(pp.faceCentres());
            const vectorField::subField Sf(pp.faceAreas());
            forAll(Cf, facei)
            {
                const vector d(P & (tankFrame(Cf[facei]) - centre));
                const scalar dn = d & normal;
                const vector nf
                (
                    toFoam
                    (
                        state.rotateToTank
                        (
                            toTankKinematics(Sf[facei]/mag(Sf[facei]))
                        )
                    )
                );
                const bool own =
                    (myProc == owner && facei == myFace.second());

                if
                (
                    own
                 || (
                        mag(d - dn*normal) < radius
                     && mag(dn) < radius
                     && (nf & normal) > cosMax
                    )
                )
                {
                    disc.append(labelPair(sensorPatch, facei));
                    weights.append(mag(Sf[facei]));
                }
            }
        }
        else if (myProc == owner)
        {
            disc.append(myFace);
            weights.append(1);
        }
        discFaces_[sensori].transfer(disc);
        discWeights_[sensori].transfer(weights);

        const label nDisc =
            returnReduce(discFaces_[sensori].size(), sumOp<label>());

        Info<< "    " << names_[sensori] << ' ' << location << ": patch "
            << pbm[sensorPatch].name() << ", face centre " << centre
            << " (tank frame), " << dist << " m away";
        if (Pstream::parRun())
        {
            Info<< ", processor " << owner;
        }
        if (sensorDiameter_ > 0)
        {
            Info<< ", " << nDisc << " faces in the disc";
        }
        Info<< nl;
    }
    Info<< endl;
}


void Foam::functionObjects::tankProbes::writeHeader
(
    Ostream& os,
    const string& comment
) const
{
    os  << "# " << type() << ' ' << name() << ": " << comment.c_str() << nl;
    forAll(names_, sensori)
    {
        os  << "# Sensor " << sensori << ' ' << names_[sensori] << ' '
            << locations_[sensori] << nl;
    }
    os  << "# Time";
    for (const word& sensorName : names_)
    {
        os  << ' ' << sensorName;
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::tankProbes::tankProbes
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    frame_(mesh_),
    fieldNames_(),
    patchNames_(),
    patchIDs_(),
    sensorDiameter_(0),
    pRef_(0),
    pRefSource_(),
    names_(),
    locations_(),
    ownerProc_(),
    faces_(),
    discFaces_(),
    discWeights_(),
    dict_(),
    files_(mesh_, name)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::tankProbes::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    static const wordHashSet known
    ({
        "type", "libs", "fields", "patches", "sensorDiameter", "sensors",
        "pRef", "writePrecision", "enabled", "log", "region", "timeStart",
        "timeEnd", "executeControl", "executeInterval", "writeControl",
        "writeInterval", "outputControl", "outputInterval", "writeToFile",
        "useUserTime", "updateHeader"
    });
    for (const entry& e : dict)
    {
        if (!known.found(e.keyword()))
        {
            IOWarningInFunction(dict)
                << "unknown keyword '" << e.keyword() << "' in " << type()
                << " '" << name() << "' ignored" << endl;
        }
    }

    fieldNames_ = dict.getOrDefault<wordList>("fields", wordList(1, "p"));
    if (fieldNames_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "keyword 'fields' of " << type() << " '" << name()
            << "' lists no field" << nl
            << exit(FatalIOError);
    }

    patchNames_ = dict.get<List<keyType>>("patches");

    sensorDiameter_ = dict.getOrDefault<scalar>("sensorDiameter", 0);
    if (sensorDiameter_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "keyword 'sensorDiameter' of " << type() << " '" << name()
            << "' is negative: " << sensorDiameter_ << nl
            << exit(FatalIOError);
    }

    const label precision =
        dict.getOrDefault<label>
        (
            "writePrecision",
            IOstream::defaultPrecision()
        );
    if (precision < 1)
    {
        FatalIOErrorInFunction(dict)
            << "keyword 'writePrecision' of " << type() << " '" << name()
            << "' must be positive" << nl
            << exit(FatalIOError);
    }

    readSensors(dict);
    checkFields(dict);
    findPatches(dict);
    readPRef(dict);
    attach(dict);

    // A changed set of sensors or fields starts new files
    if (dict_.size() && dict_.digest() != dict.digest())
    {
        files_.restart();
    }
    dict_ = dict;
    files_.setPrecision(precision);

    return true;
}


bool Foam::functionObjects::tankProbes::execute()
{
    return true;
}


bool Foam::functionObjects::tankProbes::write()
{
    for (const word& fieldName : fieldNames_)
    {
        if
        (
            !writeField<scalar>(fieldName)
         && !writeField<vector>(fieldName)
        )
        {
            FatalErrorInFunction
                << "field '" << fieldName << "' of " << type() << " '"
                << name() << "' is not registered at time "
                << time_.timeName() << exit(FatalError);
        }
    }

    // The current centre of each sensor's face
    List<point> centres(names_.size(), Zero);
    forAll(faces_, sensori)
    {
        const labelPair& pf = faces_[sensori];
        if (pf.first() >= 0)
        {
            centres[sensori] =
                mesh_.boundaryMesh()[pf.first()].faceCentres()[pf.second()];
        }
    }
    Pstream::listCombineGather(centres, plusEqOp<point>());

    if (Pstream::master())
    {
        const bool isNew = !files_.opened("faceCentres");
        OFstream& os = files_.file("faceCentres");
        if (isNew)
        {
            os.precision(max(files_.precision(), label(12)));
            writeHeader(os, "current centre of each sensor's face (lab)");
        }
        files_.writeTime(os);
        for (const point& c : centres)
        {
            os  << ' ' << c;
        }
        os  << endl;
    }

    return true;
}


void Foam::functionObjects::tankProbes::updateMesh(const mapPolyMesh& mpm)
{
    if (&mpm.mesh() == &mesh_)
    {
        findPatches(dict_);
        attach(dict_);
    }
}


void Foam::functionObjects::tankProbes::movePoints(const polyMesh&)
{}


// ************************************************************************* //
