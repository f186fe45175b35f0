/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidBodyMotionFunctions::tankKinematicsMotion

Description
    Base of the solid-body motion functions that wrap a tankKinematics law
    (swayMotion, pitchMotion, tankMotion). The law is the one definition of
    the tank's motion, shared with the MPS solver; this class only converts
    its state into OpenFOAM's septernion.

    The law maps a point p0 of the mesh as built to
        x = c + d + R (p0 - c),
    and a septernion (t, r) maps p0 to r.R() & (p0 - t), so
        t = c - R^T (c + d).

    Coefficients are read, and checked, by tankKinematics::newMotionLaw from
    the \<type\>Coeffs sub-dictionary; bad ones are a FatalIOError naming the
    file and keyword, raised at construction (before the first time step).

SourceFiles
    tankKinematicsMotion.C

\*---------------------------------------------------------------------------*/

#ifndef tankKinematicsMotion_H
#define tankKinematicsMotion_H

#include "solidBodyMotionFunction.H"
#include "tankKinematics/motionLaw.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{

/*---------------------------------------------------------------------------*\
                    Class tankKinematicsMotion Declaration
\*---------------------------------------------------------------------------*/

class tankKinematicsMotion
:
    public solidBodyMotionFunction
{
    // Private data

        //- The motion law built from the coefficients
        std::unique_ptr<tankKinematics::MotionLaw> law_;


public:

    // Constructors

        //- Construct from the solid-body coefficients and time
        tankKinematicsMotion
        (
            const dictionary& SBMFCoeffs,
            const Time& runTime
        );


    //- Destructor
    virtual ~tankKinematicsMotion() = default;


    // Member Functions

        //- The law
        const tankKinematics::MotionLaw& law() const
        {
            return *law_;
        }

        //- The transformation of the mesh as built at the current time
        virtual septernion transformation() const;

        //- Update properties from the coefficients, building a new law
        virtual bool read(const dictionary& SBMFCoeffs);


    // Static Functions

        //- The septernion of a tankKinematics state
        static septernion septernionOf(const tankKinematics::State& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidBodyMotionFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
