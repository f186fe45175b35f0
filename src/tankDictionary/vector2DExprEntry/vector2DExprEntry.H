/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::exprTools::vector2DExprEntry

Description
    The \c (vector2D) cast of the \c $[...] expansion in \c \#eval,
    \c \#evalLabel and other expressions: a two-component entry such as
    system/tankDict's

    \verbatim
    lowerChamfer    (0.06 0.06);    // (width height)
    \endverbatim

    becomes \c vector(0.06,0.06,0), whose components the expression
    grammar reads with \c .x() and \c .y(). OpenFOAM v1912 has the casts
    \c (vector), \c (tensor), \c (symmTensor) and \c (sphericalTensor)
    only, none of which accepts two components.

Usage
    With controlDict's \c libs ("libtankDictionary.so"):
    \verbatim
    #include "tankDict"
    lowerWidth  #eval{ $[(vector2D)lowerChamfer].x() };
    nzLower     #evalLabel{ $[(vector2D)lowerChamfer].y()/$cellSize };
    \endverbatim

SourceFiles
    vector2DExprEntry.C

\*---------------------------------------------------------------------------*/

#ifndef vector2DExprEntry_H
#define vector2DExprEntry_H

#include "expressionEntry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace exprTools
{

/*---------------------------------------------------------------------------*\
                     Class vector2DExprEntry Declaration
\*---------------------------------------------------------------------------*/

class vector2DExprEntry
:
    public expressionEntry
{
public:

    //- The entry, two scalars, as the expression vector(a,b,0)
    static string evaluate(const entry& e);

    //- The entry as an expression string
    virtual string toExpr(const entry& e) const
    {
        return evaluate(e);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace exprTools
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
