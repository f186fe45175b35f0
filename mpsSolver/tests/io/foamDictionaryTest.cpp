// SPDX-License-Identifier: GPL-3.0-or-later
#include "foamDictionary.hpp"
#include "testFiles.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mps;
using mps::test::errorOf;
using mps::test::TemporaryFolder;
using mps::test::writeFile;

namespace
{

Dictionary parse(const std::string& text, const std::string& file = "system/testDict")
{
    return Dictionary::parse(text, file);
}

const std::string header =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  =========                 |\n"
    "\\*---------------------------------------------------------------------------*/\n"
    "FoamFile\n"
    "{\n"
    "    version     2.0;\n"
    "    format      ascii;\n"
    "    class       dictionary;\n"
    "    location    \"system\";\n"
    "    object      controlDict;\n"
    "}\n"
    "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";

} // namespace

TEST(foamDictionary, headerIsSkippedAndKeysKeepTheirOrder)
{
    const Dictionary d = parse(header + "b 1;\na 2;\nc { x 1; }\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"b", "a", "c"}));
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_TRUE(d.isDict("c"));
    EXPECT_FALSE(d.isDict("a"));
    EXPECT_FALSE(d.isDict("none"));
    EXPECT_EQ(d.subDict("c").name(), "c");
    EXPECT_EQ(d.subDict("c").parent(), &d);
}

TEST(foamDictionary, binaryHeaderIsAnError)
{
    const std::string text = "FoamFile\n{\n    version 2.0;\n    format binary;\n}\n";
    EXPECT_EQ(errorOf([&] { parse(text); }),
              "system/testDict:4: keyword 'format': FoamFile format 'binary' is not supported (ascii only)");
}

TEST(foamDictionary, typedLookups)
{
    const Dictionary d = parse
    (
        "endTime 2.5;\n"
        "nSteps 12;\n"
        "on1 on; on2 yes; on3 true; off1 off; off2 no; off3 false;\n"
        "w word; s \"two words\";\n"
        "v (1 -2 3.5);\n"
        "l (1 2 3); n 3(4 5 6); u 4{0.5}; e ();\n"
        "words (water air);\n"
        "vs ((0 0 0) (1 2 3));\n"
        "big 4000000000;\n"
    );
    EXPECT_EQ(d.get<double>("endTime"), 2.5);
    EXPECT_EQ(d.get<int>("nSteps"), 12);
    EXPECT_EQ(d.get<double>("nSteps"), 12);
    EXPECT_TRUE(d.get<bool>("on1"));
    EXPECT_TRUE(d.get<bool>("on2"));
    EXPECT_TRUE(d.get<bool>("on3"));
    EXPECT_FALSE(d.get<bool>("off1"));
    EXPECT_FALSE(d.get<bool>("off2"));
    EXPECT_FALSE(d.get<bool>("off3"));
    EXPECT_EQ(d.get<std::string>("w"), "word");
    EXPECT_EQ(d.get<std::string>("s"), "two words");
    EXPECT_EQ(d.get<vec3>("v"), (vec3{1, -2, 3.5}));
    EXPECT_EQ(d.get<std::vector<double>>("l"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<double>>("n"), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<double>>("u"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
    EXPECT_TRUE(d.get<std::vector<double>>("e").empty());
    EXPECT_EQ(d.get<std::vector<std::string>>("words"), (std::vector<std::string>{"water", "air"}));
    EXPECT_EQ(d.get<std::vector<vec3>>("vs"), (std::vector<vec3>{{0, 0, 0}, {1, 2, 3}}));
    EXPECT_EQ(d.get<long>("big"), 4000000000L);
    EXPECT_EQ(d.getOrDefault<double>("missing", 7.5), 7.5);
    EXPECT_EQ(d.getOrDefault<double>("endTime", 7.5), 2.5);
    EXPECT_EQ(d.getOrDefault<std::string>("w", "x"), "word");
}

TEST(foamDictionary, wrongValuesNameFileLineAndKeyword)
{
    const std::string text =
        "a 1;\n"
        "endTime abc;\n"
        "half 2.5;\n"
        "flag maybe;\n"
        "v (1 2);\n"
        "n 3(1 2);\n"
        "d { }\n"
        "l (1 a);\n"
        "big 4000000000;\n";
    const Dictionary d = parse(text, "system/controlDict");
    EXPECT_EQ(errorOf([&] { d.get<double>("endTime"); }),
              "system/controlDict:2: keyword 'endTime': expected a number, got 'abc'");
    EXPECT_EQ(errorOf([&] { d.get<int>("half"); }),
              "system/controlDict:3: keyword 'half': expected an integer, got '2.5'");
    EXPECT_EQ(errorOf([&] { d.get<bool>("flag"); }),
              "system/controlDict:4: keyword 'flag': expected a switch (true/false, on/off, yes/no), got 'maybe'");
    EXPECT_EQ(errorOf([&] { d.get<vec3>("v"); }),
              "system/controlDict:5: keyword 'v': expected a vector (x y z), got '( 1 2 )'");
    EXPECT_EQ(errorOf([&] { d.get<std::vector<double>>("n"); }),
              "system/controlDict:6: keyword 'n': list announced 3 items but holds 2");
    EXPECT_EQ(errorOf([&] { d.get<double>("d"); }),
              "system/controlDict:7: keyword 'd': expected a number, got 'a dictionary'");
    EXPECT_EQ(errorOf([&] { d.subDict("a"); }),
              "system/controlDict:1: keyword 'a': expected a dictionary, got '1'");
    EXPECT_EQ(errorOf([&] { d.get<std::vector<double>>("l"); }),
              "system/controlDict:8: keyword 'l': expected a list of numbers, got '( 1 a )'");
    EXPECT_EQ(errorOf([&] { d.get<std::string>("a"); }),
              "system/controlDict:1: keyword 'a': expected a word, got '1'");
    EXPECT_EQ(errorOf([&] { d.get<int>("big"); }),
              "system/controlDict:9: keyword 'big': expected an integer, got '4000000000'");
    EXPECT_EQ(errorOf([&] { d.get<double>("deltaT"); }),
              "system/controlDict: keyword 'deltaT' is undefined");
    EXPECT_EQ(errorOf([&] { d.subDict("d").get<double>("x"); }),
              "system/controlDict:7: keyword 'x' is undefined in dictionary 'd'");
}

TEST(foamDictionary, syntaxErrorsNameFileLineAndKeyword)
{
    EXPECT_EQ(errorOf([] { parse("a 1;\nb 2\n}\n"); }), "system/testDict:3: keyword 'b': missing ';'");
    EXPECT_EQ(errorOf([] { parse("a 1;\nb 2\n"); }),
              "system/testDict:2: keyword 'b': missing ';' at the end of the file");
    EXPECT_EQ(errorOf([] { parse("a (1 2;\nb 1;\n"); }),
              "system/testDict:2: keyword 'a': missing ';' at the end of the file");
    EXPECT_EQ(errorOf([] { parse("a (1 2]);\n"); }), "system/testDict:1: keyword 'a': unbalanced ']'");
    EXPECT_EQ(errorOf([] { parse("d\n{\n  a 1;\n"); }),
              "system/testDict:1: dictionary 'd' opened here has no closing '}'");
    EXPECT_EQ(errorOf([] { parse("a 1;\n}\n"); }), "system/testDict:2: unexpected '}'");
    EXPECT_EQ(errorOf([] { parse("a ;\n"); }), "system/testDict:1: keyword 'a': no value");
    EXPECT_EQ(errorOf([] { parse("(a) 1;\n"); }), "system/testDict:1: expected a keyword, got '('");
}

TEST(foamDictionary, dimensionedValues)
{
    const Dictionary d = parse
    (
        "nu [0 2 -1 0 0 0 0] 1e-06;\n"
        "old nu [0 2 -1 0 0 0 0] 2e-06;\n"
        "plain 3;\n"
        "five [0 2 -1 0 0] 4;\n"
        "dimensions [0 1 -2 0 0 0 0];\n"
        "bad [m^2/s] 1;\n"
        "six [0 1 2 3 4 5] 1;\n"
    );
    const DimensionedScalar nu = d.getDimensioned("nu");
    EXPECT_EQ(nu.value, 1e-06);
    EXPECT_EQ(nu.dimensions, (std::vector<double>{0, 2, -1, 0, 0, 0, 0}));
    EXPECT_TRUE(nu.name.empty());
    const DimensionedScalar old = d.getDimensioned("old");
    EXPECT_EQ(old.name, "nu");
    EXPECT_EQ(old.value, 2e-06);
    EXPECT_EQ(d.getDimensioned("plain").value, 3);
    EXPECT_TRUE(d.getDimensioned("plain").dimensions.empty());
    EXPECT_EQ(d.getDimensioned("five").dimensions.size(), 5u);
    EXPECT_EQ(d.getDimensionSet("dimensions"), (std::vector<double>{0, 1, -2, 0, 0, 0, 0}));
    EXPECT_NE(errorOf([&] { d.getDimensioned("bad"); }).find("system/testDict:6: keyword 'bad'"), std::string::npos);
    EXPECT_EQ(errorOf([&] { d.getDimensioned("six"); }),
              "system/testDict:7: keyword 'six': a dimension set has 5 or 7 exponents");
}

TEST(foamDictionary, substitutionFollowsOpenFOAMScoping)
{
    const Dictionary d = parse
    (
        "height 0.5;\n"
        "alpha.water 0.9;\n"
        "top { inner { x 1; } y 2; }\n"
        "outer\n"
        "{\n"
        "    height 0.25;\n"
        "    h1 $height;\n"         // this dictionary first
        "    h2 $../height;\n"      // the parent
        "    sub { h3 $height; h4 $../../height; h5 $..height; }\n"
        "    y1 $:top.y;\n"         // from the top
        "    x1 $:top.inner.x;\n"
        "    x2 $top.inner.x;\n"    // dotted, first component searched upwards
        "    x3 ${top.inner.x};\n"
        "    x4 $/top/inner/x;\n"
        "    a $alpha.water;\n"     // a keyword holding a dot
        "    list ($height 1 $../height);\n"
        "}\n"
    );
    const Dictionary& o = d.subDict("outer");
    EXPECT_EQ(o.get<double>("h1"), 0.25);
    EXPECT_EQ(o.get<double>("h2"), 0.5);
    EXPECT_EQ(o.subDict("sub").get<double>("h3"), 0.25);
    EXPECT_EQ(o.subDict("sub").get<double>("h4"), 0.5);
    EXPECT_EQ(o.subDict("sub").get<double>("h5"), 0.25);
    EXPECT_EQ(o.get<double>("y1"), 2);
    EXPECT_EQ(o.get<double>("x1"), 1);
    EXPECT_EQ(o.get<double>("x2"), 1);
    EXPECT_EQ(o.get<double>("x3"), 1);
    EXPECT_EQ(o.get<double>("x4"), 1);
    EXPECT_EQ(o.get<double>("a"), 0.9);
    EXPECT_EQ(o.get<std::vector<double>>("list"), (std::vector<double>{0.25, 1, 0.5}));
}

TEST(foamDictionary, dictionaryVariablesCopyAndMerge)
{
    const Dictionary d = parse
    (
        "base { a 1; b 2; sub { c 3; } }\n"
        "copy $base;\n"
        "merged { b 5; $base; d 4; }\n"
    );
    const Dictionary& copy = d.subDict("copy");
    EXPECT_EQ(copy.keys(), (std::vector<std::string>{"a", "b", "sub"}));
    EXPECT_EQ(copy.name(), "copy");
    EXPECT_EQ(copy.parent(), &d);
    EXPECT_EQ(copy.subDict("sub").parent(), &copy);
    EXPECT_EQ(copy.subDict("sub").get<double>("c"), 3);
    const Dictionary& merged = d.subDict("merged");
    EXPECT_EQ(merged.keys(), (std::vector<std::string>{"b", "a", "sub", "d"}));
    EXPECT_EQ(merged.get<double>("b"), 2);  // the later entry wins
    EXPECT_EQ(merged.subDict("sub").name(), "merged.sub");
}

TEST(foamDictionary, repeatedKeywordsReplaceAndDictionariesMerge)
{
    const Dictionary d = parse("a 1;\nd { x 1; y 2; }\na 3;\nd { y 5; z 6; }\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "d"}));
    EXPECT_EQ(d.get<double>("a"), 3);
    EXPECT_EQ(d.lookupEntry("a").where().line, 3);
    EXPECT_EQ(d.subDict("d").keys(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(d.subDict("d").get<double>("y"), 5);
}

TEST(foamDictionary, undefinedVariables)
{
    EXPECT_EQ(errorOf([] { parse("a 1;\nb $c;\n"); }), "system/testDict:2: keyword 'b': undefined variable '$c'");
    EXPECT_EQ(errorOf([] { parse("a 1;\n$a;\n"); }),
              "system/testDict:2: '$a' between entries must name a dictionary");
    EXPECT_EQ(errorOf([] { parse("d { }\nb (1 $d);\n"); }),
              "system/testDict:2: keyword 'b': '$d' is a dictionary, not a value");
}

TEST(foamDictionary, evalExpressions)
{
    const Dictionary d = parse
    (
        "height 0.477;\n"
        "fillDepth #eval{ 0.7*$height };\n"
        "half #eval \"$height/2\";\n"
        "v (#eval{ 2*3 } 0 #eval{ -$height });\n"
        "n #eval{ round(10/3) };\n"
        "sub { deep #eval{ $../height*2 }; }\n"
    );
    EXPECT_EQ(d.get<double>("fillDepth"), 0.7*0.477);
    EXPECT_EQ(d.get<double>("half"), 0.477/2);
    EXPECT_EQ(d.get<vec3>("v"), (vec3{6, 0, -0.477}));
    EXPECT_EQ(d.get<int>("n"), 3);
    EXPECT_EQ(d.subDict("sub").get<double>("deep"), 0.954);
}

TEST(foamDictionary, evalErrorsNameFileLineAndKeyword)
{
    EXPECT_EQ(errorOf([] { parse("h 1;\n\nfill #eval{ 0.7*$height };\n", "system/tankDict"); }),
              "system/tankDict:3: keyword 'fill': #eval: undefined variable '$height'");
    EXPECT_EQ(errorOf([] { parse("h (1 2 3);\nfill #eval{ 2*$h };\n", "system/tankDict"); }),
              "system/tankDict:2: keyword 'fill': #eval: variable '$h' is not a number (it is '( 1 2 3 )')");
    EXPECT_EQ(errorOf([] { parse("fill #eval{ 2*foo(3) };\n", "system/tankDict"); }),
              "system/tankDict:1: keyword 'fill': #eval: unknown function 'foo' in ' 2*foo(3) '");
    EXPECT_EQ(errorOf([] { parse("fill #eval{pow(-1, 0.5)};\n", "system/tankDict"); }),
              "system/tankDict:1: keyword 'fill': #eval: the result is not a finite number in 'pow(-1, 0.5)'");
    EXPECT_EQ(errorOf([] { parse("fill #eval 3;\n", "system/tankDict"); }),
              "system/tankDict:1: keyword 'fill': #eval needs {expression} or \"expression\"");
}

TEST(foamDictionary, unsupportedDirectivesNameFileAndLine)
{
    EXPECT_EQ(errorOf([] { parse("a 1;\n#inputMode merge\n"); }), "system/testDict:2: unsupported directive #inputMode");
    EXPECT_EQ(errorOf([] { parse("a 1;\n\n#remove a\n"); }), "system/testDict:3: unsupported directive #remove");
    EXPECT_EQ(errorOf([] { parse("a #calc \"1+1\";\n"); }),
              "system/testDict:1: keyword 'a': unsupported directive #calc");
    EXPECT_EQ(errorOf([] { parse("a #codeStream { code #{ #}; };\n"); }),
              "system/testDict:1: keyword 'a': unsupported directive #codeStream");
    EXPECT_EQ(errorOf([] { parse("a (#include \"x\");\n"); }),
              "system/testDict:1: keyword 'a': #include is only allowed between entries");
    const std::string etc = errorOf([] { parse("\n#includeEtc \"caseDicts/setConstraintTypes\"\n"); });
    EXPECT_EQ(etc.rfind("system/testDict:2: #includeEtc is not supported", 0), 0u) << etc;
}

TEST(foamDictionary, includeIsRelativeToTheIncludingFile)
{
    const TemporaryFolder tmp;
    writeFile(tmp / "system/tankDict", header + "height 0.5;\nlength 1;\n");
    writeFile(tmp / "system/parts/inner", "width #eval{ $height*2 };\n");
    writeFile(tmp / "system/blockMeshDict",
              header + "#include \"tankDict\"\nsub { #include \"parts/inner\" }\nlength 2;\n"
              "#includeIfPresent \"absent\"\n#sinclude \"tankDict\"\n");
    const Dictionary d = Dictionary::read(tmp / "system/blockMeshDict");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"height", "length", "sub"}));
    EXPECT_EQ(d.get<double>("length"), 1);  // the second inclusion wins
    EXPECT_EQ(d.subDict("sub").get<double>("width"), 1);
    // positions name the file each entry came from
    EXPECT_EQ(d.lookupEntry("height").where().file, tmp / "system/tankDict");
    EXPECT_EQ(d.subDict("sub").lookupEntry("width").where().file, tmp / "system/parts/inner");
    EXPECT_EQ(d.subDict("sub").lookupEntry("width").where().line, 1);

    writeFile(tmp / "system/broken", "a 1;\n#include \"nothere\"\n");
    EXPECT_EQ(errorOf([&] { Dictionary::read(tmp / "system/broken"); }),
              tmp / "system/broken:2: cannot open included file '" + tmp / "system/nothere'");
    writeFile(tmp / "system/bad", "x 1;\n\ny abc;\n");
    writeFile(tmp / "system/outer", "#include \"bad\"\n");
    const Dictionary outer = Dictionary::read(tmp / "system/outer");
    EXPECT_EQ(errorOf([&] { outer.get<double>("y"); }),
              tmp / "system/bad:3: keyword 'y': expected a number, got 'abc'");
    writeFile(tmp / "system/loop", "#include \"loop\"\n");
    EXPECT_NE(errorOf([&] { Dictionary::read(tmp / "system/loop"); }).find("nested too deeply"), std::string::npos);
    EXPECT_EQ(errorOf([&] { Dictionary::read(tmp / "system/none"); }),
              tmp / "system/none: cannot open file '" + tmp / "system/none'");
}

TEST(foamDictionary, copiesAndMovesKeepParentsRight)
{
    Dictionary d = parse("a { b { c 1; } }\n");
    const Dictionary copy(d);
    EXPECT_EQ(copy.subDict("a").parent(), &copy);
    EXPECT_EQ(copy.subDict("a").subDict("b").parent(), &copy.subDict("a"));
    const Dictionary moved(std::move(d));
    EXPECT_EQ(moved.subDict("a").parent(), &moved);
    Dictionary assigned;
    assigned = copy;
    EXPECT_EQ(assigned.subDict("a").parent(), &assigned);
    EXPECT_EQ(assigned.subDict("a").subDict("b").get<double>("c"), 1);
}

TEST(foamDictionary, checkKnownKeysNamesTheTypo)
{
    const std::string text = header + "numberDensityRadius 2.1;\nlaplacianRadus 4;\n";
    const Dictionary d = parse(text, "system/mpsDict");
    const int line = mps::test::lineOf(text, "laplacianRadus");
    EXPECT_EQ(errorOf([&] { checkKnownKeys(d, {"numberDensityRadius", "laplacianRadius", "sourceBlending"}); }),
              "system/mpsDict:" + std::to_string(line)
            + ": keyword 'laplacianRadus' is not known (did you mean 'laplacianRadius'?)"
              " (known: numberDensityRadius, laplacianRadius, sourceBlending)");
    EXPECT_EQ(errorOf([&] { checkKnownKeys(d, {"numberDensityRadius", "laplacianRadus"}); }), "");
    const Dictionary s = parse("p { zzz 1; }\n", "system/mpsDict");
    EXPECT_EQ(errorOf([&] { checkKnownKeys(s.subDict("p"), {"tolerance"}); }),
              "system/mpsDict:1: keyword 'zzz' is not known in dictionary 'p' (known: tolerance)");
}
