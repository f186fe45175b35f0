/*---------------------------------------------------------------------------*\
    sloshing: VOF (OpenFOAM) and improved-MPS solvers for tank sloshing
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "evalLabelEntry.H"
#include "dictionary.H"
#include "ISstream.H"
#include "exprString.H"
#include "fieldExprDriver.H"
#include "stringOps.H"
#include "addToMemberFunctionSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionEntries
{
    addNamedToMemberFunctionSelectionTable
    (
        functionEntry,
        evalLabelEntry,
        execute,
        primitiveEntryIstream,
        evalLabel
    );
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::functionEntries::evalLabelEntry::evaluate
(
    const dictionary& parentDict,
    Istream& is
)
{
    string expr;
    token tok(is);

    if (tok.good() && tok.isString())
    {
        expr = tok.stringToken();
    }
    else if (tok == token::BEGIN_BLOCK)
    {
        dynamic_cast<ISstream&>(is).getLine(expr, token::END_BLOCK);
    }
    else
    {
        FatalIOErrorInFunction(is)
            << "#evalLabel expects a quoted string or a { } block"
            << exit(FatalIOError);
    }

    expressions::exprString::inplaceExpand(expr, parentDict, true);
    stringOps::inplaceTrim(expr);

    if (expr.empty() || std::string::npos != expr.find(';'))
    {
        FatalIOErrorInFunction(is)
            << "#evalLabel: invalid expression '" << expr << "'"
            << exit(FatalIOError);
    }

    expressions::fieldExprDriver driver(1);
    driver.parse(expr);

    const tmp<scalarField> tvalues(driver.result().getResult<scalar>());
    const scalarField& values = tvalues();

    if (values.size() != 1 || !std::isfinite(values[0]))
    {
        FatalIOErrorInFunction(is)
            << "#evalLabel: '" << expr << "' does not give one finite value"
            << exit(FatalIOError);
    }

    return label(std::lround(values[0]));
}


bool Foam::functionEntries::evalLabelEntry::execute
(
    const dictionary& parentDict,
    primitiveEntry& entry,
    Istream& is
)
{
    const label value = evaluate(parentDict, is);

    tokenList toks(1, token(value, is.lineNumber()));
    entry.append(std::move(toks), true);

    return true;
}


// ************************************************************************* //
