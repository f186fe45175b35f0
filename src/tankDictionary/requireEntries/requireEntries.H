/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::functionEntries::requireEntries

Description
    Dictionary directive \c \#requireEntries: stops with a FatalIOError naming
    the first keyword of the list that the dictionary (or, with scoped
    names, its parents) does not define.

    A blockMeshDict that reads its sizes from system/tankDict states what it
    needs, so that a missing tankDict entry is reported by name instead of
    as a syntax error in an expression with an empty \$variable.

Usage
    \verbatim
    #include "tankDict"
    #requireEntries (length breadth height cellSize dimension);
    \endverbatim

SourceFiles
    requireEntries.C

\*---------------------------------------------------------------------------*/

#ifndef requireEntries_H
#define requireEntries_H

#include "functionEntry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionEntries
{

/*---------------------------------------------------------------------------*\
                       Class requireEntries Declaration
\*---------------------------------------------------------------------------*/

class requireEntries
:
    public functionEntry
{
public:

    //- Execute in a sub-dictionary context
    static bool execute(dictionary& parentDict, Istream& is);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
