// A small valid case written to a scratch folder, whose files the tests edit.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "testFiles.hpp"

#include <map>
#include <string>

namespace mps::test
{

class CaseFixture
{
public:
    CaseFixture();

    // the default text of each case file, by path within the case
    std::map<std::string, std::string> files;

    // Replaces `from` (which must occur) by `to` in a file's text
    void edit(const std::string& file, const std::string& from, const std::string& to);

    // Writes the files (without those set to "") and returns the case folder
    std::string write();

    std::string path(const std::string& file) const { return folder_ / file; }

private:
    TemporaryFolder folder_;
};

} // namespace mps::test
