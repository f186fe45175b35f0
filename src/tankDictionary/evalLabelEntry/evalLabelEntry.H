/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::functionEntries::evalLabelEntry

Description
    Dictionary directive \c \#evalLabel: evaluates an expression as \c \#eval
    does and inserts the result rounded to the nearest integer, as a label.

    OpenFOAM v1912's \c \#eval always yields a scalar token, which blockMesh
    refuses for cell counts; and \c \#calc compiles code, which OpenFOAM
    refuses to do as root. So the tutorials derive their cell counts from
    system/tankDict with this directive, loaded through controlDict's
    \c libs ("libtankDictionary.so").

Usage
    \verbatim
    #include "tankDict"
    nx  #evalLabel{ $length/$cellSize };
    nz  #evalLabel "$height/$cellSize";
    \endverbatim

    The result must be a single finite value; anything else is a
    FatalIOError naming the file and line.

SourceFiles
    evalLabelEntry.C

\*---------------------------------------------------------------------------*/

#ifndef evalLabelEntry_H
#define evalLabelEntry_H

#include "functionEntry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionEntries
{

/*---------------------------------------------------------------------------*\
                       Class evalLabelEntry Declaration
\*---------------------------------------------------------------------------*/

class evalLabelEntry
:
    public functionEntry
{
public:

    //- The expression's value rounded to a label
    static label evaluate(const dictionary& parentDict, Istream& is);

    //- Execute in a primitiveEntry context
    static bool execute
    (
        const dictionary& parentDict,
        primitiveEntry& entry,
        Istream& is
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
