/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::solidBodyMotionFunctions::swayMotion

Description
    Sway of the tank, paper eq. (15) as a displacement from rest:
    d(t) = A (1 - cos(omega t)), i.e. x = -A cos(omega t) about the mean.

Usage
    \verbatim
    solidBodyMotionFunction swayMotion;
    swayMotionCoeffs
    {
        amplitude   (0.02 0 0);     // m
        omega       5.8125;         // rad/s (or: frequency in Hz)
    }
    \endverbatim

    The law itself is tankKinematics' (src/tankKinematics), shared with the
    MPS solver.

SourceFiles
    swayMotion.C

\*---------------------------------------------------------------------------*/

#ifndef swayMotion_H
#define swayMotion_H

#include "tankKinematicsMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{

/*---------------------------------------------------------------------------*\
                          Class swayMotion Declaration
\*---------------------------------------------------------------------------*/

class swayMotion
:
    public tankKinematicsMotion
{
public:

    //- Runtime type information
    TypeName("swayMotion");


    // Constructors

        //- Construct from the solid-body coefficients and time
        swayMotion(const dictionary& SBMFCoeffs, const Time& runTime);

        //- Construct and return a clone
        virtual autoPtr<solidBodyMotionFunction> clone() const
        {
            return autoPtr<solidBodyMotionFunction>
            (
                new swayMotion(SBMFCoeffs_, time_)
            );
        }


    //- Destructor
    virtual ~swayMotion() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidBodyMotionFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
