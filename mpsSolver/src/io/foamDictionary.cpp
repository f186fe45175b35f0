// SPDX-License-Identifier: GPL-3.0-or-later
#include "foamDictionary.hpp"
#include "foamEval.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace mps
{

// ---------------------------------------------------------------- Entry

Entry::Entry(std::string keyword, SourcePosition where, std::vector<Token> tokens)
:
    keyword_(std::move(keyword)), where_(std::move(where)), tokens_(std::move(tokens))
{}

Entry::Entry(std::string keyword, SourcePosition where, std::unique_ptr<Dictionary> dict)
:
    keyword_(std::move(keyword)), where_(std::move(where)), dict_(std::move(dict))
{}

Entry::Entry(Entry&&) noexcept = default;
Entry& Entry::operator=(Entry&&) noexcept = default;
Entry::~Entry() = default;

const Dictionary& Entry::dict() const
{
    if (!dict_)
    {
        throwKeywordError(where_, keyword_, "expected a dictionary, got '" + valueText() + "'");
    }
    return *dict_;
}

std::string Entry::valueText() const
{
    if (dict_)
    {
        return "a dictionary";
    }
    std::string text;
    for (const Token& t : tokens_)
    {
        if (!text.empty())
        {
            text += ' ';
        }
        text += t.written();
    }
    return text;
}

// ----------------------------------------------------------- Dictionary

Dictionary::Dictionary(std::string fileName)
:
    where_{std::move(fileName), 0}
{}

Dictionary::Dictionary(const Dictionary& other)
:
    name_(other.name_), where_(other.where_), parent_(other.parent_)
{
    for (const Entry& e : other.entries_)
    {
        if (e.isDict())
        {
            entries_.emplace_back
            (
                e.keyword_, e.where_, std::make_unique<Dictionary>(*e.dict_)
            );
        }
        else
        {
            entries_.emplace_back(e.keyword_, e.where_, e.tokens_);
        }
    }
    adoptChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
:
    name_(std::move(other.name_)),
    where_(std::move(other.where_)),
    parent_(other.parent_),
    entries_(std::move(other.entries_))
{
    adoptChildren();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        *this = Dictionary(other);
    }
    return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    name_ = std::move(other.name_);
    where_ = std::move(other.where_);
    parent_ = other.parent_;
    entries_ = std::move(other.entries_);
    adoptChildren();
    return *this;
}

Dictionary::~Dictionary() = default;

void Dictionary::adoptChildren()
{
    for (Entry& e : entries_)
    {
        if (e.dict_)
        {
            e.dict_->parent_ = this;
        }
    }
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict();
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    for (const Entry& e : entries_)
    {
        if (e.keyword() == key)
        {
            return &e;
        }
    }
    return nullptr;
}

const Entry& Dictionary::lookupEntry(const std::string& key) const
{
    const Entry* e = findEntry(key);
    if (!e)
    {
        throw FoamIOError
        (
            where_,
            "keyword '" + key + "' is undefined"
          + (name_.empty() ? std::string() : " in dictionary '" + name_ + "'")
        );
    }
    return *e;
}

const Dictionary* Dictionary::findDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict() ? &e->dict() : nullptr;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    return lookupEntry(key).dict();
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    k.reserve(entries_.size());
    for (const Entry& e : entries_)
    {
        k.push_back(e.keyword());
    }
    return k;
}

std::string Dictionary::describe() const
{
    return name_.empty() ? where_.file : "'" + name_ + "' in " + where_.str();
}

void Dictionary::add(Entry entry)
{
    for (Entry& existing : entries_)
    {
        if (existing.keyword() != entry.keyword())
        {
            continue;
        }
        if (existing.isDict() && entry.isDict())
        {
            // OpenFOAM's default (#inputMode merge): dictionaries merge
            for (Entry& e : entry.dict_->entries_)
            {
                existing.dict_->add(std::move(e));
            }
            existing.dict_->adoptChildren();
        }
        else
        {
            existing = std::move(entry);
            if (existing.dict_)
            {
                existing.dict_->parent_ = this;
            }
        }
        return;
    }
    entries_.push_back(std::move(entry));
    if (entries_.back().dict_)
    {
        entries_.back().dict_->parent_ = this;
    }
    adoptChildren();  // the vector may have moved its entries
}

// ------------------------------------------------------------- parsing

namespace
{

std::string readFileText(const std::string& path, const SourcePosition& requestedFrom)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw FoamIOError(requestedFrom, "cannot open file '" + path + "'");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool fileExists(const std::string& path)
{
    return std::ifstream(path).good();
}

std::string folderOf(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

const Dictionary& rootOf(const Dictionary& d)
{
    const Dictionary* r = &d;
    while (r->parent())
    {
        r = r->parent();
    }
    return *r;
}

const Entry* findUpwards(const Dictionary* d, const std::string& key)
{
    for (; d; d = d->parent())
    {
        if (const Entry* e = d->findEntry(key))
        {
            return e;
        }
    }
    return nullptr;
}

std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> parts;
    std::string part;
    for (const char c : s)
    {
        if (c == sep)
        {
            parts.push_back(part);
            part.clear();
        }
        else
        {
            part += c;
        }
    }
    parts.push_back(part);
    return parts;
}

// a.b.c below d; the first component searched in the parents too if asked
const Entry* findDotted(const Dictionary* d, const std::string& path, bool upwards)
{
    const std::vector<std::string> parts = split(path, '.');
    const Entry* e = upwards ? findUpwards(d, parts[0]) : d->findEntry(parts[0]);
    for (std::size_t i = 1; e && i < parts.size(); ++i)
    {
        e = e->isDict() ? e->dict().findEntry(parts[i]) : nullptr;
    }
    return e;
}

// OpenFOAM's scoped variable names, seen from dictionary `from`
const Entry* findScoped(const Dictionary& from, const std::string& name)
{
    if (name.empty())
    {
        return nullptr;
    }
    if (name[0] == ':')
    {
        return findDotted(&rootOf(from), name.substr(1), false);
    }
    if (name.find('/') != std::string::npos)
    {
        const Dictionary* d = &from;
        std::vector<std::string> parts = split(name, '/');
        bool upwards = true;
        if (name[0] == '/')
        {
            d = &rootOf(from);
            upwards = false;
        }
        parts.erase
        (
            std::remove(parts.begin(), parts.end(), std::string()), parts.end()
        );
        if (parts.empty())
        {
            return nullptr;
        }
        for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        {
            if (parts[i] == "..")
            {
                d = d->parent();
                upwards = false;
            }
            else if (parts[i] == ".")
            {
                upwards = false;
            }
            else
            {
                const Entry* e = upwards ? findUpwards(d, parts[i]) : d->findEntry(parts[i]);
                d = e && e->isDict() ? &e->dict() : nullptr;
                upwards = false;
            }
            if (!d)
            {
                return nullptr;
            }
        }
        return upwards ? findUpwards(d, parts.back()) : d->findEntry(parts.back());
    }
    if (const Entry* e = findUpwards(&from, name))
    {
        return e;  // a keyword may itself hold dots: alpha.water
    }
    if (name[0] == '.')
    {
        // .x: this dictionary; ..x: the parent; ...x: the grandparent
        std::size_t dots = 0;
        while (dots < name.size() && name[dots] == '.')
        {
            ++dots;
        }
        const Dictionary* d = &from;
        for (std::size_t k = 1; d && k < dots; ++k)
        {
            d = d->parent();
        }
        return d && dots < name.size() ? findDotted(d, name.substr(dots), false) : nullptr;
    }
    if (name.find('.') != std::string::npos)
    {
        return findDotted(&from, name, true);
    }
    return nullptr;
}

} // namespace

class DictionaryParser
{
public:
    DictionaryParser(std::vector<Token> tokens, std::string file, int includeDepth)
    :
        tokens_(std::move(tokens)), file_(std::move(file)), includeDepth_(includeDepth)
    {}

    // the entries of a whole file into dict
    void parseFile(Dictionary& dict)
    {
        parseEntries(dict, false, 0);
    }

private:
    std::vector<Token> tokens_;
    std::string file_;
    int includeDepth_;
    std::size_t pos_ = 0;
    int braceDepth_ = 0;  // 0: at the top level of this file

    static constexpr int maxIncludeDepth = 32;

    bool atEnd() const { return pos_ >= tokens_.size(); }
    const Token& current() const { return tokens_[pos_]; }
    int lastLine() const { return tokens_.empty() ? 0 : tokens_.back().line; }
    SourcePosition at(int line) const { return SourcePosition{file_, line}; }

    [[noreturn]] void fail(int line, const std::string& message) const
    {
        throw FoamIOError(at(line), message);
    }

    [[noreturn]] void failKeyword(int line, const std::string& keyword, const std::string& detail) const
    {
        throwKeywordError(at(line), keyword, detail);
    }

    void parseEntries(Dictionary& dict, bool inBraces, int openLine)
    {
        for (;;)
        {
            if (atEnd())
            {
                if (inBraces)
                {
                    fail
                    (
                        openLine,
                        "dictionary '" + dict.name() + "' opened here has no closing '}'"
                    );
                }
                return;
            }
            const Token& t = current();
            if (t.isPunctuation('}'))
            {
                if (!inBraces)
                {
                    fail(t.line, "unexpected '}'");
                }
                ++pos_;
                return;
            }
            if (t.isPunctuation(';'))
            {
                ++pos_;  // a stray ';' is harmless
                continue;
            }
            if (t.is(Token::Kind::directive))
            {
                entryDirective(dict);
                continue;
            }
            if (t.is(Token::Kind::variable))
            {
                mergeVariable(dict);
                continue;
            }
            if (!t.is(Token::Kind::word) && !t.is(Token::Kind::string))
            {
                fail(t.line, "expected a keyword, got '" + t.written() + "'");
            }
            entry(dict);
        }
    }

    void entry(Dictionary& dict)
    {
        const Token keywordToken = current();
        const std::string& keyword = keywordToken.text;
        const SourcePosition where = at(keywordToken.line);
        ++pos_;
        if (!atEnd() && current().isPunctuation('{'))
        {
            ++pos_;
            auto sub = std::make_unique<Dictionary>(file_);
            sub->name_ = dict.name().empty() ? keyword : dict.name() + "." + keyword;
            sub->where_ = where;
            sub->parent_ = &dict;
            ++braceDepth_;
            parseEntries(*sub, true, keywordToken.line);
            --braceDepth_;
            if (keyword == "FoamFile" && braceDepth_ == 0)
            {
                checkHeader(*sub);
                return;  // the header is not content
            }
            dict.add(Entry(keyword, where, std::move(sub)));
            return;
        }
        const Dictionary* copied = nullptr;
        std::vector<Token> value = parseValue(dict, keyword, keywordToken.line, copied);
        if (copied)
        {
            auto sub = std::make_unique<Dictionary>(*copied);
            rename(*sub, dict.name().empty() ? keyword : dict.name() + "." + keyword);
            sub->where_ = where;
            sub->parent_ = &dict;
            sub->adoptChildren();
            dict.add(Entry(keyword, where, std::move(sub)));
            return;
        }
        dict.add(Entry(keyword, where, std::move(value)));
    }

    static void rename(Dictionary& d, const std::string& name)
    {
        d.name_ = name;
        for (Entry& e : d.entries_)
        {
            if (e.dict_)
            {
                rename(*e.dict_, name + "." + e.keyword());
            }
        }
    }

    void checkHeader(const Dictionary& header) const
    {
        if (const Entry* format = header.findEntry("format"))
        {
            const std::string f = entryValue<std::string>(*format);
            if (f != "ascii")
            {
                throwKeywordError
                (
                    format->where(), "format",
                    "FoamFile format '" + f + "' is not supported (ascii only)"
                );
            }
        }
        if (const Entry* cls = header.findEntry("class"))
        {
            entryValue<std::string>(*cls);
        }
    }

    // $name; between entries: the entries of that dictionary are copied here
    void mergeVariable(Dictionary& dict)
    {
        const Token t = current();
        ++pos_;
        if (atEnd() || !current().isPunctuation(';'))
        {
            fail(t.line, "'" + t.written() + "' between entries must be followed by ';'");
        }
        ++pos_;
        const Entry* e = findScoped(dict, t.text);
        if (!e)
        {
            fail(t.line, "undefined variable '" + t.written() + "'");
        }
        if (!e->isDict())
        {
            fail(t.line, "'" + t.written() + "' between entries must name a dictionary");
        }
        const Dictionary copy(e->dict());
        for (const std::string& key : copy.keys())
        {
            const Entry& source = *copy.findEntry(key);
            if (source.isDict())
            {
                auto sub = std::make_unique<Dictionary>(source.dict());
                rename(*sub, dict.name().empty() ? key : dict.name() + "." + key);
                dict.add(Entry(key, source.where(), std::move(sub)));
            }
            else
            {
                dict.add(Entry(key, source.where(), source.tokens()));
            }
        }
    }

    void entryDirective(Dictionary& dict)
    {
        const Token t = current();
        ++pos_;
        const std::string& d = t.text;
        if (d == "#include" || d == "#includeIfPresent" || d == "#sinclude")
        {
            if (atEnd() || !(current().is(Token::Kind::string) || current().is(Token::Kind::word)))
            {
                fail(t.line, d + " needs a file name");
            }
            const std::string name = current().text;
            ++pos_;
            include(dict, name, t.line, d == "#include");
            return;
        }
        if (d == "#includeEtc")
        {
            fail
            (
                t.line,
                "#includeEtc is not supported: sloshingMPS reads the case only;"
                " copy the file into the case and #include it"
            );
        }
        fail(t.line, "unsupported directive " + d);
    }

    void include(Dictionary& dict, const std::string& name, int line, bool required)
    {
        if (name.find('$') != std::string::npos)
        {
            fail(line, "variables in #include file names are not supported: '" + name + "'");
        }
        const std::string path = !name.empty() && name[0] == '/' ? name : folderOf(file_) + name;
        if (!fileExists(path))
        {
            if (!required)
            {
                return;
            }
            fail(line, "cannot open included file '" + path + "'");
        }
        if (includeDepth_ >= maxIncludeDepth)
        {
            fail(line, "#include nested too deeply (a file including itself?)");
        }
        const std::string text = readFileText(path, at(line));
        DictionaryParser nested(tokenize(text, path), path, includeDepth_ + 1);
        nested.parseEntries(dict, false, 0);
    }

    // tokens up to the ';' ending the entry, with $var and #eval expanded;
    // `copied` is set when the whole value is $var naming a dictionary
    std::vector<Token> parseValue
    (
        const Dictionary& dict,
        const std::string& keyword,
        int line,
        const Dictionary*& copied
    )
    {
        std::vector<Token> value;
        std::vector<char> open;
        for (;;)
        {
            if (atEnd())
            {
                failKeyword(lastLine(), keyword, "missing ';' at the end of the file");
            }
            const Token& t = current();
            if (t.isPunctuation(';') && open.empty())
            {
                ++pos_;
                if (value.empty() && !copied)
                {
                    failKeyword(line, keyword, "no value");
                }
                return value;
            }
            if (copied)
            {
                failKeyword(t.line, keyword, "a dictionary variable must be the whole value");
            }
            if (t.isPunctuation('(') || t.isPunctuation('[') || t.isPunctuation('{'))
            {
                open.push_back(t.text[0]);
            }
            else if (t.isPunctuation(')') || t.isPunctuation(']') || t.isPunctuation('}'))
            {
                const char match = t.text[0] == ')' ? '(' : t.text[0] == ']' ? '[' : '{';
                if (open.empty() || open.back() != match)
                {
                    failKeyword
                    (
                        t.line, keyword,
                        open.empty() && t.text[0] == '}'
                      ? "missing ';'"
                      : "unbalanced '" + t.text + "'"
                    );
                }
                open.pop_back();
            }
            else if (t.is(Token::Kind::variable))
            {
                const Entry* e = findScoped(dict, t.text);
                if (!e)
                {
                    failKeyword(t.line, keyword, "undefined variable '" + t.written() + "'");
                }
                if (e->isDict())
                {
                    if (!value.empty() || !open.empty())
                    {
                        failKeyword
                        (
                            t.line, keyword,
                            "'" + t.written() + "' is a dictionary, not a value"
                        );
                    }
                    copied = &e->dict();
                }
                else
                {
                    value.insert(value.end(), e->tokens().begin(), e->tokens().end());
                }
                ++pos_;
                continue;
            }
            else if (t.is(Token::Kind::directive))
            {
                value.push_back(valueDirective(dict, keyword));
                continue;
            }
            value.push_back(t);
            ++pos_;
        }
    }

    Token valueDirective(const Dictionary& dict, const std::string& keyword)
    {
        const Token t = current();
        ++pos_;
        if (t.text != "#eval")
        {
            if (t.text.rfind("#include", 0) == 0 || t.text == "#sinclude")
            {
                failKeyword(t.line, keyword, t.text + " is only allowed between entries");
            }
            failKeyword(t.line, keyword, "unsupported directive " + t.text);
        }
        if (atEnd() || !(current().is(Token::Kind::verbatim) || current().is(Token::Kind::string)))
        {
            failKeyword(t.line, keyword, "#eval needs {expression} or \"expression\"");
        }
        const std::string expression = current().text;
        ++pos_;
        const EvalVariableLookup lookup = [&dict](const std::string& name) -> double
        {
            const Entry* e = findScoped(dict, name);
            if (!e)
            {
                throw EvalError("undefined variable '$" + name + "'");
            }
            if
            (
                e->isDict() || e->tokens().size() != 1
             || !e->tokens()[0].is(Token::Kind::number)
            )
            {
                throw EvalError
                (
                    "variable '$" + name + "' is not a number (it is '"
                  + e->valueText() + "')"
                );
            }
            return e->tokens()[0].number;
        };
        try
        {
            return numberToken(evaluateExpression(expression, lookup), t.line);
        }
        catch (const EvalError& error)
        {
            failKeyword(t.line, keyword, std::string("#eval: ") + error.what());
        }
    }
};

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    Dictionary dict(fileName);
    DictionaryParser(tokenize(text, fileName), fileName, 0).parseFile(dict);
    return dict;
}

Dictionary Dictionary::read(const std::string& path)
{
    return parse(readFileText(path, SourcePosition{path, 0}), path);
}

// ---------------------------------------------------------- conversions

namespace
{

// A value as a small tree: atoms, ( ) lists (N( ) and N{ } expanded) and
// [ ] dimension sets
struct ValueNode
{
    enum class Kind { atom, list, bracket };
    Kind kind = Kind::atom;
    Token atom;
    std::vector<ValueNode> items;
};

class ValueReader
{
public:
    explicit ValueReader(const Entry& entry)
    :
        entry_(entry), tokens_(entry.tokens())
    {}

    std::vector<ValueNode> nodes()
    {
        std::vector<ValueNode> all;
        while (pos_ < tokens_.size())
        {
            all.push_back(node());
        }
        return all;
    }

    [[noreturn]] void fail(const std::string& detail) const
    {
        throwKeywordError(entry_.where(), entry_.keyword(), detail);
    }

private:
    const Entry& entry_;
    const std::vector<Token>& tokens_;
    std::size_t pos_ = 0;

    ValueNode node()
    {
        const Token& t = tokens_[pos_];
        if (t.isPunctuation('('))
        {
            ++pos_;
            return list(')', ValueNode::Kind::list);
        }
        if (t.isPunctuation('['))
        {
            ++pos_;
            return list(']', ValueNode::Kind::bracket);
        }
        const bool sized =
            t.is(Token::Kind::number) && t.integral && pos_ + 1 < tokens_.size()
         && (tokens_[pos_ + 1].isPunctuation('(') || tokens_[pos_ + 1].isPunctuation('{'));
        if (sized)
        {
            if (t.number < 0)
            {
                fail("negative list size " + t.text);
            }
            const auto n = static_cast<std::size_t>(t.number);
            const bool uniform = tokens_[pos_ + 1].isPunctuation('{');
            pos_ += 2;
            ValueNode items = list(uniform ? '}' : ')', ValueNode::Kind::list);
            if (uniform)
            {
                if (items.items.size() != 1)
                {
                    fail("N{value} needs exactly one value");
                }
                const ValueNode one = items.items[0];
                items.items.assign(n, one);
            }
            else if (items.items.size() != n)
            {
                fail
                (
                    "list announced " + std::to_string(n) + " items but holds "
                  + std::to_string(items.items.size())
                );
            }
            return items;
        }
        ++pos_;
        ValueNode atom;
        atom.atom = t;
        return atom;
    }

    ValueNode list(char close, ValueNode::Kind kind)
    {
        ValueNode l;
        l.kind = kind;
        while (pos_ < tokens_.size())
        {
            const Token& t = tokens_[pos_];
            if (t.kind == Token::Kind::punctuation && t.text[0] == close)
            {
                ++pos_;
                return l;
            }
            l.items.push_back(node());
        }
        fail(std::string("missing '") + close + "'");
    }
};

[[noreturn]] void wrongValue(const Entry& e, const std::string& expected)
{
    throwKeywordError(e.where(), e.keyword(), "expected " + expected + ", got '" + e.valueText() + "'");
}

std::vector<ValueNode> valueNodes(const Entry& e, const std::string& expected)
{
    if (e.isDict())
    {
        wrongValue(e, expected);
    }
    return ValueReader(e).nodes();
}

bool isNumber(const ValueNode& n)
{
    return n.kind == ValueNode::Kind::atom && n.atom.is(Token::Kind::number);
}

bool isWord(const ValueNode& n)
{
    return n.kind == ValueNode::Kind::atom
        && (n.atom.is(Token::Kind::word) || n.atom.is(Token::Kind::string));
}

bool isVector(const ValueNode& n)
{
    return n.kind == ValueNode::Kind::list && n.items.size() == 3
        && isNumber(n.items[0]) && isNumber(n.items[1]) && isNumber(n.items[2]);
}

vec3 toVector(const ValueNode& n)
{
    return {n.items[0].atom.number, n.items[1].atom.number, n.items[2].atom.number};
}

// the single list of a value, e.g. "(1 2 3)" or "3(1 2 3)"
const ValueNode& singleList(const Entry& e, const std::vector<ValueNode>& nodes, const std::string& expected)
{
    if (nodes.size() != 1 || nodes[0].kind != ValueNode::Kind::list)
    {
        wrongValue(e, expected);
    }
    return nodes[0];
}

long integerValue(const Entry& e, long lowest, long highest)
{
    const std::vector<ValueNode> n = valueNodes(e, "an integer");
    if (n.size() != 1 || !isNumber(n[0]))
    {
        wrongValue(e, "an integer");
    }
    const double v = n[0].atom.number;
    if (v != std::floor(v) || v < static_cast<double>(lowest) || v > static_cast<double>(highest))
    {
        wrongValue(e, "an integer");
    }
    return static_cast<long>(v);
}

} // namespace

template<>
double entryValue<double>(const Entry& e)
{
    const std::vector<ValueNode> n = valueNodes(e, "a number");
    if (n.size() != 1 || !isNumber(n[0]))
    {
        wrongValue(e, "a number");
    }
    return n[0].atom.number;
}

template<>
int entryValue<int>(const Entry& e)
{
    return static_cast<int>
    (
        integerValue(e, std::numeric_limits<int>::min(), std::numeric_limits<int>::max())
    );
}

template<>
long entryValue<long>(const Entry& e)
{
    // limited to what a double holds exactly
    return integerValue(e, -(1L << 53), 1L << 53);
}

template<>
bool entryValue<bool>(const Entry& e)
{
    const std::vector<ValueNode> n = valueNodes(e, "a switch (true/false, on/off, yes/no)");
    if (n.size() == 1 && n[0].kind == ValueNode::Kind::atom && n[0].atom.is(Token::Kind::word))
    {
        const std::string& w = n[0].atom.text;
        if (w == "true" || w == "on" || w == "yes")
        {
            return true;
        }
        if (w == "false" || w == "off" || w == "no")
        {
            return false;
        }
    }
    wrongValue(e, "a switch (true/false, on/off, yes/no)");
}

template<>
std::string entryValue<std::string>(const Entry& e)
{
    const std::vector<ValueNode> n = valueNodes(e, "a word");
    if (n.size() != 1 || !isWord(n[0]))
    {
        wrongValue(e, "a word");
    }
    return n[0].atom.text;
}

template<>
vec3 entryValue<vec3>(const Entry& e)
{
    const std::vector<ValueNode> n = valueNodes(e, "a vector (x y z)");
    if (n.size() != 1 || !isVector(n[0]))
    {
        wrongValue(e, "a vector (x y z)");
    }
    return toVector(n[0]);
}

template<>
std::vector<double> entryValue<std::vector<double>>(const Entry& e)
{
    const std::string expected = "a list of numbers";
    const std::vector<ValueNode> n = valueNodes(e, expected);
    std::vector<double> values;
    for (const ValueNode& item : singleList(e, n, expected).items)
    {
        if (!isNumber(item))
        {
            wrongValue(e, expected);
        }
        values.push_back(item.atom.number);
    }
    return values;
}

template<>
std::vector<std::string> entryValue<std::vector<std::string>>(const Entry& e)
{
    const std::string expected = "a list of words";
    const std::vector<ValueNode> n = valueNodes(e, expected);
    std::vector<std::string> values;
    for (const ValueNode& item : singleList(e, n, expected).items)
    {
        if (!isWord(item))
        {
            wrongValue(e, expected);
        }
        values.push_back(item.atom.text);
    }
    return values;
}

template<>
std::vector<vec3> entryValue<std::vector<vec3>>(const Entry& e)
{
    const std::string expected = "a list of vectors";
    const std::vector<ValueNode> n = valueNodes(e, expected);
    std::vector<vec3> values;
    for (const ValueNode& item : singleList(e, n, expected).items)
    {
        if (!isVector(item))
        {
            wrongValue(e, expected);
        }
        values.push_back(toVector(item));
    }
    return values;
}

namespace
{

std::vector<double> dimensionExponents(const Entry& e, const ValueNode& bracket)
{
    std::vector<double> exponents;
    for (const ValueNode& item : bracket.items)
    {
        if (!isNumber(item))
        {
            throwKeywordError
            (
                e.where(), e.keyword(),
                "only numeric dimension sets such as [0 2 -1 0 0 0 0] are supported"
            );
        }
        exponents.push_back(item.atom.number);
    }
    if (exponents.size() != 5 && exponents.size() != 7)
    {
        throwKeywordError(e.where(), e.keyword(), "a dimension set has 5 or 7 exponents");
    }
    return exponents;
}

} // namespace

DimensionedScalar Dictionary::getDimensioned(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    const std::string expected = "a number, [dimensions] number or name [dimensions] number";
    const std::vector<ValueNode> n = valueNodes(e, expected);
    DimensionedScalar d;
    std::size_t i = 0;
    if (i < n.size() && isWord(n[i]) && n.size() > 1)
    {
        d.name = n[i++].atom.text;
    }
    if (i < n.size() && n[i].kind == ValueNode::Kind::bracket)
    {
        d.dimensions = dimensionExponents(e, n[i]);
        ++i;
    }
    if (i + 1 != n.size() || !isNumber(n[i]))
    {
        wrongValue(e, expected);
    }
    d.value = n[i].atom.number;
    return d;
}

std::vector<double> Dictionary::getDimensionSet(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    const std::vector<ValueNode> n = valueNodes(e, "a dimension set [...]");
    if (n.size() != 1 || n[0].kind != ValueNode::Kind::bracket)
    {
        wrongValue(e, "a dimension set [...]");
    }
    return dimensionExponents(e, n[0]);
}

// -------------------------------------------------------- checkKnownKeys

namespace
{

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

} // namespace

void checkKnownKeys(const Dictionary& dict, const std::vector<std::string>& known)
{
    for (const std::string& key : dict.keys())
    {
        if (std::find(known.begin(), known.end(), key) != known.end())
        {
            continue;
        }
        std::string list;
        std::string closest;
        std::size_t best = 3;  // suggest only near misses
        for (const std::string& k : known)
        {
            list += (list.empty() ? "" : ", ") + k;
            const std::size_t d = editDistance(key, k);
            if (d <= best)
            {
                best = d;
                closest = k;
            }
        }
        std::string message = "keyword '" + key + "' is not known";
        if (!dict.name().empty())
        {
            message += " in dictionary '" + dict.name() + "'";
        }
        if (!closest.empty())
        {
            message += " (did you mean '" + closest + "'?)";
        }
        message += " (known: " + list + ")";
        throw FoamIOError(dict.findEntry(key)->where(), message);
    }
}

} // namespace mps
