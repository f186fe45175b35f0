/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::functionObjects::tankProbes

Group
    grpSamplingFunctionObjects

Description
    Wall pressure sensors that move with the tank.

    Each sensor is named and located in the tank frame (the mesh as built,
    DESIGN.md section 3) and sits on the nearest face, by face centre, of
    the listed wall patches. It keeps that face as the mesh moves, so it
    moves with the tank in serial and in parallel. A function object that
    starts at a later time (a restart of a moving case) maps the current
    face centres back to the tank frame with the motion of the mesh
    (tankSensorFrame: the law of constant/dynamicMeshDict when the mesh is
    a moving dynamicFvMesh, else none), so it finds the same faces as a run
    from t = 0. In a 2D case the empty direction is ignored
    when measuring distances, so a sensor laid out for the 3D tank sits at
    the same (x, z).

    The value of a sensor is the boundary value of the field on its face,
    or, with sensorDiameter D > 0, the area-weighted average over the faces
    of the same patch whose centres lie within the sensor's disc: distance
    less than D/2 in the plane of the sensor's face, less than D/2 off that
    plane, and face normal within 45 degrees of the sensor face's normal
    (so that a disc near a corner does not take the adjoining wall). The
    sensor's own face always counts. The selection is made once, in the
    tank frame.

    Gauge pressure: the field called p is written as p - pRef. pRef is the
    keyword pRef when given, otherwise pRefValue of the PIMPLE (or PISO,
    SIMPLE) dictionary of system/fvSolution, otherwise 0. A closed tank is
    solved with pRefValue imposed at pRefPoint (or pRefCell), which belongs
    in the ullage: at rest a sensor at depth h below the still surface then
    reads rho g h (plus the negligible weight of the gas above it). Other
    fields, p_rgh included, are written as they are.

    Output, in the layout of OpenFOAM's probes, written by the master:
    \verbatim
    postProcessing/<name>/<startTime>/<field>
        # Sensor 0 P1 (0 0.1 0.05)      one line per sensor, tank frame
        # ...
        # Time P1 P2 ...
        0.001  1471.2  490.3 ...        vector fields: (x y z) per column
    postProcessing/<name>/<startTime>/faceCentres
        the same header; per row the current (lab-frame) centre of each
        sensor's face, with at least 12 significant digits
    \endverbatim
    A second run from the same time writes to \<startTime\>_1, and so on:
    nothing is overwritten.

    Errors, all FatalIOError naming the keyword or sensor, raised when the
    function object is constructed, i.e. before the first time step: an
    unknown patch, a patch without faces of its own (empty, processor), a
    sensor farther than one cell from every listed patch, a sensor without
    a location or with another keyword, a negative sensorDiameter, and a
    field that is neither registered as a volScalarField or volVectorField
    nor present as one in the start time folder.

Usage
    \verbatim
    wallPressure
    {
        type            tankProbes;
        libs            ("libtankFunctionObjects.so");
        fields          (p p_rgh alpha.water U);  // default (p)
        patches         (walls);        // names, groups or patterns
        sensorDiameter  0;              // optional, default 0
        pRef            1e5;            // optional, see above
        writePrecision  8;              // optional, default the case's
        sensors
        {
            P1  { location (0 0.1 0.05); }
            P2  { location (0 0.1 0.15); }
        }
        // writeControl timeStep; writeInterval 1;  (the default)
    }
    \endverbatim

SourceFiles
    tankProbes.C
    tankProbesTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_tankProbes_H
#define functionObjects_tankProbes_H

#include "fvMeshFunctionObject.H"
#include "tankSensorFiles.H"
#include "tankSensorFrame.H"
#include "volFieldsFwd.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class tankProbes Declaration
\*---------------------------------------------------------------------------*/

class tankProbes
:
    public fvMeshFunctionObject
{
    // Private data

        //- The motion of the mesh (identity when it does not move)
        const tankSensorFrame frame_;

        //- The fields to sample
        wordList fieldNames_;

        //- Names or patterns of the wall patches
        List<keyType> patchNames_;

        //- The patches they select
        labelList patchIDs_;

        //- Sensor diameter; 0: the single face value
        scalar sensorDiameter_;

        //- Reference pressure subtracted from p
        scalar pRef_;

        //- Where pRef came from, for the log and the file header
        string pRefSource_;

        //- Sensor names
        wordList names_;

        //- Sensor locations in the tank frame
        List<point> locations_;

        //- Processor that owns each sensor's face
        labelList ownerProc_;

        //- Each sensor's (patch, face): valid on its owner, (-1 -1) elsewhere
        List<labelPair> faces_;

        //- Per sensor the local (patch, face) pairs averaged over
        List<List<labelPair>> discFaces_;

        //- Weight of each disc face (its area; 1 for a single face)
        List<scalarList> discWeights_;

        //- The settings, for re-attaching after a topology change
        dictionary dict_;

        //- The output files
        tankSensorFiles files_;


    // Private Member Functions

        //- Project out the empty direction of a 2D mesh
        tensor planeProjection() const;

        //- Read and check the sensors sub-dictionary
        void readSensors(const dictionary& dict);

        //- Check that every field is known
        void checkFields(const dictionary& dict) const;

        //- Look up the patches
        void findPatches(const dictionary& dict);

        //- Attach each sensor to its face and collect its disc
        void attach(const dictionary& dict);

        //- Reference pressure from the dictionary or fvSolution
        void readPRef(const dictionary& dict);

        //- Write the sensor lines and the column line of a new file
        void writeHeader(Ostream& os, const string& comment) const;

        //- Area-weighted sensor values (on the master)
        template<class Type>
        List<Type> sample
        (
            const GeometricField<Type, fvPatchField, volMesh>& fld
        ) const;

        //- Sample and write one field, if it is of this type
        template<class Type>
        bool writeField(const word& fieldName);

        //- No copy construct
        tankProbes(const tankProbes&) = delete;

        //- No copy assignment
        void operator=(const tankProbes&) = delete;


public:

    //- Runtime type information
    TypeName("tankProbes");


    // Constructors

        //- Construct from Time and dictionary
        tankProbes
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~tankProbes() = default;


    // Member Functions

        //- Read the settings and attach the sensors
        virtual bool read(const dictionary& dict);

        //- Nothing to do: sampling happens at write
        virtual bool execute();

        //- Sample and write
        virtual bool write();

        //- Re-attach after a topology change
        virtual void updateMesh(const mapPolyMesh& mpm);

        //- Sensors follow their faces: nothing to do
        virtual void movePoints(const polyMesh& mesh);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "tankProbesTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
