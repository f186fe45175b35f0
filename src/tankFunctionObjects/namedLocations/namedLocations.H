/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::namedLocations

Description
    The sub-dictionary of named locations that tankProbes (sensors) and
    tankWaveGauges (gauges) share:
    \verbatim
    sensors
    {
        P1 { location (0 0.175 0.25); }
        P2 { location (0 0.175 0.35); }
    }
    \endverbatim
    Returns each entry's name and dictionary, in order, after checking that
    every entry is a dictionary holding only 'location' and that there is at
    least one; anything else is a FatalIOError naming the entry.

SourceFiles
    namedLocations.C

\*---------------------------------------------------------------------------*/

#ifndef namedLocations_H
#define namedLocations_H

#include "dictionary.H"
#include "wordList.H"
#include "UPtrList.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The entries of dict.subDict(keyword); kind ("sensor", "gauge") and
//  owner (the function object, e.g. "tankProbes 'wallPressure'") name them
//  in messages; example is the expected form of an entry
UPtrList<const dictionary> namedLocations
(
    const dictionary& dict,
    const word& keyword,
    const word& kind,
    const string& owner,
    const string& example,
    wordList& names
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
