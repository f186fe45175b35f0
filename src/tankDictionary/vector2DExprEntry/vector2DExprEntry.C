/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vector2DExprEntry.H"
#include "vector2D.H"
#include "OStringStream.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace exprTools
{
    addNamedToRunTimeSelectionTable
    (
        expressionEntry,
        vector2DExprEntry,
        empty,
        vector2D
    );
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::exprTools::vector2DExprEntry::evaluate(const entry& e)
{
    ITstream& is = e.stream();

    vector2D value(Zero);
    is >> value;

    if (is.fail() || !is.eof())
    {
        FatalIOErrorInFunction(is)
            << "$[(vector2D)" << e.keyword() << "]: expected two scalars"
            << " (a b), found " << is.toString()
            << exit(FatalIOError);
    }

    OStringStream buf;
    buf << "vector(" << value.x() << ',' << value.y() << ",0)";

    return buf.str();
}


// ************************************************************************* //
