/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "requireEntries.H"
#include "dictionary.H"
#include "wordList.H"
#include "addToMemberFunctionSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionEntries
{
    addNamedToMemberFunctionSelectionTable
    (
        functionEntry,
        requireEntries,
        execute,
        dictionaryIstream,
        requireEntries
    );
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionEntries::requireEntries::execute
(
    dictionary& parentDict,
    Istream& is
)
{
    const label lineNo = is.lineNumber();
    const wordList keys(is);

    for (const word& key : keys)
    {
        if (!parentDict.findScoped(key))
        {
            FatalIOErrorInFunction(parentDict)
                << "keyword '" << key << "' is required (line " << lineNo
                << ": #requireEntries " << keys << ") but is not defined;"
                << " it is read from system/tankDict" << nl
                << exit(FatalIOError);
        }
    }

    return true;
}


// ************************************************************************* //
