/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "namedLocations.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::UPtrList<const Foam::dictionary> Foam::namedLocations
(
    const dictionary& dict,
    const word& keyword,
    const word& kind,
    const string& owner,
    const string& example,
    wordList& names
)
{
    const dictionary& listDict = dict.subDict(keyword);

    DynamicList<word> found;
    DynamicList<const dictionary*> dicts;

    for (const entry& e : listDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(listDict)
                << kind << " '" << e.keyword() << "' of " << owner
                << " is not a dictionary; expected " << e.keyword() << ' '
                << example << nl
                << exit(FatalIOError);
        }

        for (const entry& le : e.dict())
        {
            if (le.keyword() != "location")
            {
                FatalIOErrorInFunction(e.dict())
                    << "unknown keyword '" << le.keyword() << "' in " << kind
                    << " '" << e.keyword() << "' of " << owner << " (a "
                    << kind << " has only 'location')" << nl
                    << exit(FatalIOError);
            }
        }

        found.append(e.keyword());
        dicts.append(&e.dict());
    }

    if (found.empty())
    {
        FatalIOErrorInFunction(listDict)
            << "keyword '" << keyword << "' of " << owner << " lists no "
            << kind << nl
            << exit(FatalIOError);
    }

    names.transfer(found);

    UPtrList<const dictionary> result(dicts.size());
    forAll(dicts, i)
    {
        result.set(i, dicts[i]);
    }
    return result;
}


// ************************************************************************* //
