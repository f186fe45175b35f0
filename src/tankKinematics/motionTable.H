// tankKinematics: the tabulated 6-DoF motion file and its reader.
//
// Plain text, one row per time:
//
//     # t   dx   dy   dz   roll   pitch   yaw
//     0.0   0    0    0    0      0       0
//     0.01  ...
//
// '#' starts a comment (to the end of the line); blank lines are ignored;
// each remaining line holds exactly 7 whitespace-separated numbers:
// time (s), displacement of the rotation centre (m), roll, pitch and yaw
// (degrees) about the lab x, y and z axes. Times must increase strictly and
// there must be at least 4 rows (the cubic spline's minimum).
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_motionTable_H
#define tankKinematics_motionTable_H

#include <array>
#include <cmath>
#include <cstddef>
#include <istream>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tankKinematics
{

// A malformed table; what() names the file and line.
class TableError
:
    public std::runtime_error
{
public:
    explicit TableError(const std::string& message)
    :
        std::runtime_error(message)
    {}
};


struct MotionTable
{
    // Column order of a row after the time.
    enum Column : std::size_t { dx = 0, dy, dz, roll, pitch, yaw, nColumns };

    std::vector<double> time;
    std::array<std::vector<double>, nColumns> values;   // m and degrees
    std::vector<int> line;                              // file line of a row

    std::size_t size() const { return time.size(); }
    bool empty() const { return time.empty(); }

    void append(const double t, const std::array<double, nColumns>& row, int ln)
    {
        time.push_back(t);
        for (std::size_t c = 0; c < nColumns; ++c)
        {
            values[c].push_back(row[c]);
        }
        line.push_back(ln);
    }
};


namespace detail
{

// Parses a whole token as a finite number, independently of the C locale.
inline bool parseNumber(const std::string& token, double& value)
{
    std::istringstream is(token);
    is.imbue(std::locale::classic());
    is >> value;
    if (is.fail() || !std::isfinite(value))
    {
        return false;
    }
    return is.peek() == std::char_traits<char>::eof();
}

inline std::string numberString(const double v)
{
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os.precision(12);
    os << v;
    return os.str();
}

} // End namespace detail


// Reads a motion table; name is used in messages (normally the file path).
// Throws TableError naming the line on a malformed, non-monotonic or too
// short table.
inline MotionTable readMotionTable(std::istream& is, const std::string& name)
{
    MotionTable table;
    std::string text;
    int ln = 0;

    while (std::getline(is, text))
    {
        ++ln;
        const std::string::size_type hash = text.find('#');
        if (hash != std::string::npos)
        {
            text.erase(hash);
        }

        std::istringstream tokens(text);
        std::vector<std::string> words;
        std::string w;
        while (tokens >> w)
        {
            words.push_back(w);
        }
        if (words.empty())
        {
            continue;
        }

        const std::string where = name + " line " + std::to_string(ln);
        if (words.size() != 1 + MotionTable::nColumns)
        {
            throw TableError
            (
                where + ": expected 7 numbers (t dx dy dz roll pitch yaw), found "
              + std::to_string(words.size()) + " entries"
            );
        }

        double t = 0;
        std::array<double, MotionTable::nColumns> row;
        for (std::size_t k = 0; k < words.size(); ++k)
        {
            double v = 0;
            if (!detail::parseNumber(words[k], v))
            {
                throw TableError
                (
                    where + ": entry " + std::to_string(k + 1) + " '" + words[k]
                  + "' is not a finite number"
                );
            }
            if (k == 0) t = v; else row[k-1] = v;
        }

        if (!table.empty() && !(t > table.time.back()))
        {
            throw TableError
            (
                where + ": time " + detail::numberString(t)
              + " does not increase (previous time "
              + detail::numberString(table.time.back()) + " on line "
              + std::to_string(table.line.back())
              + "); times must increase strictly"
            );
        }
        table.append(t, row, ln);
    }

    if (is.bad())
    {
        throw TableError(name + ": read error after line " + std::to_string(ln));
    }
    if (table.size() < 4)
    {
        throw TableError
        (
            name + ": " + std::to_string(table.size())
          + " data rows; at least 4 are needed for the cubic spline"
        );
    }
    return table;
}

} // End namespace tankKinematics

#endif
