// SPDX-License-Identifier: GPL-3.0-or-later
#include "foamTokenizer.hpp"
#include "testFiles.hpp"

#include <gtest/gtest.h>

using namespace mps;
using mps::test::errorOf;

namespace
{

std::vector<std::string> texts(const std::vector<Token>& tokens)
{
    std::vector<std::string> t;
    for (const Token& token : tokens)
    {
        t.push_back(token.written());
    }
    return t;
}

} // namespace

TEST(foamTokenizer, commentsAreDroppedAndLinesCounted)
{
    const std::vector<Token> t = tokenize
    (
        "a 1; // comment ; {\n"
        "/* block\n comment */ b\n"
        "  \"quoted; { string\";\n",
        "f"
    );
    ASSERT_EQ(texts(t), (std::vector<std::string>{"a", "1", ";", "b", "\"quoted; { string\"", ";"}));
    EXPECT_EQ(t[0].line, 1);
    EXPECT_EQ(t[3].line, 3);
    EXPECT_EQ(t[4].line, 4);
    EXPECT_TRUE(t[4].is(Token::Kind::string));
    EXPECT_EQ(t[4].text, "quoted; { string");
}

TEST(foamTokenizer, numbersAndWords)
{
    const std::vector<Token> t = tokenize("1e-06 -3 +2.5 .5 3D 1st div(phi,U) a.b 3(1 2)", "f");
    ASSERT_EQ(t.size(), 13u);
    EXPECT_TRUE(t[0].is(Token::Kind::number));
    EXPECT_DOUBLE_EQ(t[0].number, 1e-06);
    EXPECT_FALSE(t[0].integral);
    EXPECT_TRUE(t[1].is(Token::Kind::number));
    EXPECT_TRUE(t[1].integral);
    EXPECT_DOUBLE_EQ(t[1].number, -3);
    EXPECT_DOUBLE_EQ(t[2].number, 2.5);
    EXPECT_DOUBLE_EQ(t[3].number, 0.5);
    EXPECT_TRUE(t[4].is(Token::Kind::word));
    EXPECT_EQ(t[4].text, "3D");
    EXPECT_EQ(t[5].text, "1st");
    EXPECT_TRUE(t[6].is(Token::Kind::word));
    EXPECT_EQ(t[6].text, "div(phi,U)");
    EXPECT_EQ(t[7].text, "a.b");
    EXPECT_TRUE(t[8].is(Token::Kind::number));  // the size of 3(1 2)
    EXPECT_TRUE(t[9].isPunctuation('('));
    EXPECT_TRUE(t[12].isPunctuation(')'));
}

TEST(foamTokenizer, escapedQuotesAndContinuations)
{
    const std::vector<Token> t = tokenize("\"a \\\"b\\\" c\\\\\" \"x\\\ny\"", "f");
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].text, "a \"b\" c\\");
    EXPECT_EQ(t[1].text, "xy");
}

TEST(foamTokenizer, variablesAndDirectives)
{
    const std::vector<Token> t = tokenize
    (
        "$a ${b.c} $../d $:e.f ($g) #include \"x\" #eval{ 2*{3} } #eval \"1+1\" #{ code #}",
        "f"
    );
    ASSERT_GE(t.size(), 12u);
    EXPECT_TRUE(t[0].is(Token::Kind::variable));
    EXPECT_EQ(t[0].text, "a");
    EXPECT_EQ(t[1].text, "b.c");
    EXPECT_EQ(t[2].text, "../d");
    EXPECT_EQ(t[3].text, ":e.f");
    EXPECT_TRUE(t[4].isPunctuation('('));
    EXPECT_EQ(t[5].text, "g");
    EXPECT_TRUE(t[6].isPunctuation(')'));
    EXPECT_TRUE(t[7].is(Token::Kind::directive));
    EXPECT_EQ(t[7].text, "#include");
    EXPECT_EQ(t[8].text, "x");
    EXPECT_EQ(t[9].text, "#eval");
    EXPECT_TRUE(t[10].is(Token::Kind::verbatim));
    EXPECT_EQ(t[10].text, " 2*{3} ");
    EXPECT_EQ(t[11].text, "#eval");
    EXPECT_TRUE(t[12].is(Token::Kind::string));
    EXPECT_EQ(t[13].text, "#{");
}

TEST(foamTokenizer, errorsNameFileAndLine)
{
    EXPECT_EQ(errorOf([] { tokenize("a;\n/* never closed\n", "system/x"); }),
              "system/x:2: unterminated /* comment");
    EXPECT_EQ(errorOf([] { tokenize("a \"open\n\n", "system/x"); }),
              "system/x:1: unterminated string");
    EXPECT_EQ(errorOf([] { tokenize("\n\n a # b", "system/x"); }), "system/x:3: stray '#'");
    EXPECT_EQ(errorOf([] { tokenize("x #eval{ 1 + (2", "system/x"); }),
              "system/x:1: unterminated #eval{");
    EXPECT_EQ(errorOf([] { tokenize("x $;", "system/x"); }),
              "system/x:1: '$' without a variable name");
}

TEST(foamTokenizer, numberTokenRoundTrips)
{
    const double v = 0.1 + 0.2;
    const Token t = numberToken(v, 7);
    const std::vector<Token> back = tokenize(t.text, "f");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].number, v);
    EXPECT_EQ(t.line, 7);
}
