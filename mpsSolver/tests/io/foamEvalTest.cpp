// SPDX-License-Identifier: GPL-3.0-or-later
#include "foamEval.hpp"
#include "testFiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace mps;
using mps::test::errorOf;

namespace
{

const double pi = std::acos(-1.0);

double eval(const std::string& e)
{
    const std::map<std::string, double> vars{
        {"height", 0.5}, {"../x", 4}, {":a.b", 3}, {"neg", -2}, {"a.b", 6}};
    return evaluateExpression(e, [&vars](const std::string& name)
    {
        const auto it = vars.find(name);
        if (it == vars.end())
        {
            throw EvalError("undefined variable '$" + name + "'");
        }
        return it->second;
    });
}

} // namespace

TEST(foamEval, arithmeticAndPrecedence)
{
    EXPECT_DOUBLE_EQ(eval("1 + 2*3"), 7);
    EXPECT_DOUBLE_EQ(eval("(1 + 2)*3"), 9);
    EXPECT_DOUBLE_EQ(eval("8/4/2"), 1);
    EXPECT_DOUBLE_EQ(eval("2 - 3 - 4"), -5);
    EXPECT_DOUBLE_EQ(eval("-2*-3"), 6);
    EXPECT_DOUBLE_EQ(eval("--2 + +1"), 3);
    EXPECT_DOUBLE_EQ(eval("1e-3*2"), 0.002);
    EXPECT_DOUBLE_EQ(eval(" 0.7 * $height "), 0.35);
}

TEST(foamEval, functions)
{
    EXPECT_DOUBLE_EQ(eval("pow(2, 10)"), 1024);
    EXPECT_DOUBLE_EQ(eval("sqrt(16)"), 4);
    EXPECT_NEAR(eval("sin(pi()/6)"), 0.5, 1e-15);
    EXPECT_NEAR(eval("cos(pi())"), -1, 1e-15);
    EXPECT_NEAR(eval("tan(pi()/4)"), 1, 1e-15);
    EXPECT_NEAR(eval("exp(log(3))"), 3, 1e-15);
    EXPECT_DOUBLE_EQ(eval("abs(-2.5) + mag(-1)"), 3.5);
    EXPECT_DOUBLE_EQ(eval("min(3, -4) + max(3, -4)"), -1);
    EXPECT_DOUBLE_EQ(eval("pi()"), pi);
    EXPECT_DOUBLE_EQ(eval("degToRad(180)"), pi);
    EXPECT_DOUBLE_EQ(eval("radToDeg(pi())"), 180);
    EXPECT_DOUBLE_EQ(eval("degToRad()*90"), pi/2);
    EXPECT_DOUBLE_EQ(eval("floor(2.7) + ceil(2.2) + round(2.5)"), 8);
    EXPECT_DOUBLE_EQ(eval("atan2(1, 1)"), pi/4);
}

TEST(foamEval, variablesAndScoping)
{
    EXPECT_DOUBLE_EQ(eval("$height/2"), 0.25);   // '/' after a name divides
    EXPECT_DOUBLE_EQ(eval("$../x/2"), 2);        // a leading ../ scopes
    EXPECT_DOUBLE_EQ(eval("$:a.b*2"), 6);
    EXPECT_DOUBLE_EQ(eval("${a.b} - 1"), 5);
    EXPECT_DOUBLE_EQ(eval("2*$neg"), -4);
    EXPECT_DOUBLE_EQ(eval("-$neg"), 2);
}

TEST(foamEval, errors)
{
    EXPECT_EQ(errorOf([] { eval("1 +"); }), "unexpected end in '1 +'");
    EXPECT_EQ(errorOf([] { eval("2 3"); }), "unexpected '3' in '2 3'");
    EXPECT_EQ(errorOf([] { eval("foo(1)"); }), "unknown function 'foo' in 'foo(1)'");
    EXPECT_EQ(errorOf([] { eval("pi"); }),
              "unknown name 'pi' (functions need parentheses, e.g. pi()) in 'pi'");
    EXPECT_EQ(errorOf([] { eval("1/(2-2)"); }), "division by zero in '1/(2-2)'");
    EXPECT_EQ(errorOf([] { eval("pow(2)"); }), "pow() takes 2 arguments, got 1 in 'pow(2)'");
    EXPECT_EQ(errorOf([] { eval("sqrt(-1)"); }), "sqrt() argument out of range in 'sqrt(-1)'");
    EXPECT_EQ(errorOf([] { eval("(1 + 2"); }), "expected ')' in '(1 + 2'");
    EXPECT_EQ(errorOf([] { eval("$nope + 1"); }), "undefined variable '$nope'");
}
