/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidBodyMotionFunctions::pitchMotion

Description
    Pitch of the tank, paper eq. (16): theta(t) = theta0 sin(omega t) about
    axis through origin (the rotation centre), right-hand rule.

Usage
    \verbatim
    solidBodyMotionFunction pitchMotion;
    pitchMotionCoeffs
    {
        origin      (0.417 0.332 0.229);
        axis        (0 1 0);
        amplitude   12;             // degrees
        frequency   0.85;           // Hz (or: omega in rad/s)
    }
    \endverbatim

    The law itself is tankKinematics' (src/tankKinematics), shared with the
    MPS solver.

SourceFiles
    pitchMotion.C

\*---------------------------------------------------------------------------*/

#ifndef pitchMotion_H
#define pitchMotion_H

#include "tankKinematicsMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{

/*---------------------------------------------------------------------------*\
                          Class pitchMotion Declaration
\*---------------------------------------------------------------------------*/

class pitchMotion
:
    public tankKinematicsMotion
{
public:

    //- Runtime type information
    TypeName("pitchMotion");


    // Constructors

        //- Construct from the solid-body coefficients and time
        pitchMotion(const dictionary& SBMFCoeffs, const Time& runTime);

        //- Construct and return a clone
        virtual autoPtr<solidBodyMotionFunction> clone() const
        {
            return autoPtr<solidBodyMotionFunction>
            (
                new pitchMotion(SBMFCoeffs_, time_)
            );
        }


    //- Destructor
    virtual ~pitchMotion() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidBodyMotionFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
