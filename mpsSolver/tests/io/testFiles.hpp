// Helpers of the io tests: scratch folders, files, expected errors.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mps::test
{

// A fresh folder under the system's temporary folder, removed afterwards
class TemporaryFolder
{
public:
    TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    ~TemporaryFolder();

    const std::string& path() const { return path_; }
    std::string operator/(const std::string& relative) const { return path_ + "/" + relative; }

private:
    std::string path_;
};

// Writes text to path, creating its folders
void writeFile(const std::string& path, const std::string& text);
std::string readFile(const std::string& path);
std::vector<std::string> readLines(const std::string& path);
std::vector<std::string> splitWords(const std::string& line);
std::vector<std::string> filesIn(const std::string& folder);  // names, sorted

// The message of the exception f throws ("" when it throws none)
std::string errorOf(const std::function<void()>& f);

// The 1-based line of the first occurrence of needle in text
int lineOf(const std::string& text, const std::string& needle);

} // namespace mps::test
