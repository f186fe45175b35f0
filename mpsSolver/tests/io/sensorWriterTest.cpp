// SPDX-License-Identifier: GPL-3.0-or-later
#include "sensorWriter.hpp"
#include "testFiles.hpp"
#include "timeName.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace mps;
using mps::test::errorOf;
using mps::test::readLines;
using mps::test::splitWords;
using mps::test::TemporaryFolder;

TEST(timeName, followsOpenFOAMsGeneralFormat)
{
    EXPECT_EQ(timeName(0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.5), "0.5");
    EXPECT_EQ(timeName(1.25), "1.25");
    EXPECT_EQ(timeName(2), "2");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");
    EXPECT_EQ(timeName(1e-05), "1e-05");
    EXPECT_EQ(timeName(100000), "100000");
    EXPECT_EQ(timeName(1234567), "1.23457e+06");
    EXPECT_EQ(timeName(0.123456789), "0.123457");
}

TEST(sensorWriter, aRestartAtTheSameTimeGetsAFreshFolder)
{
    const TemporaryFolder tmp;
    const std::string first = newSensorFolder(tmp.path(), "tankProbes", 0.5);
    const std::string second = newSensorFolder(tmp.path(), "tankProbes", 0.5);
    const std::string third = newSensorFolder(tmp.path(), "tankProbes", 0.5);
    EXPECT_EQ(first, tmp / "postProcessing/tankProbes/0.5");
    EXPECT_EQ(second, tmp / "postProcessing/tankProbes/0.5_1");
    EXPECT_EQ(third, tmp / "postProcessing/tankProbes/0.5_2");
    EXPECT_TRUE(std::filesystem::is_directory(third));
    EXPECT_EQ(newSensorFolder(tmp.path(), "tankProbes", 0), tmp / "postProcessing/tankProbes/0");
}

TEST(sensorWriter, fileLayoutIsOpenFOAMsProbes)
{
    const TemporaryFolder tmp;
    const std::string folder = newSensorFolder(tmp.path(), "tankProbes", 0);
    const std::vector<std::string> names{"P1", "P2", "P3"};
    {
        SensorFileWriter w(folder, "p", names, {{0, 0.175, 0.25}, {0, 0.175, 0.35}, {0.834, 0.332, 0.1234567891}});
        w.write(0, {0, 1, 2});
        w.write(0.00123456789012, {1716.75, -0.5, 1.234567891e-7});
        w.write(12.5, {3.14159265358979, 1e10, -2});
        EXPECT_EQ(w.path(), folder + "/p");
    }
    const std::vector<std::string> lines = readLines(folder + "/p");
    ASSERT_EQ(lines.size(), 3u + 1u + 3u);
    EXPECT_EQ(lines[0], "# Sensor 0 P1 (0 0.175 0.25)");
    EXPECT_EQ(lines[1], "# Sensor 1 P2 (0 0.175 0.35)");
    EXPECT_EQ(lines[2], "# Sensor 2 P3 (0.834 0.332 0.123456789)");
    EXPECT_EQ(splitWords(lines[3]), (std::vector<std::string>{"#", "Time", "P1", "P2", "P3"}));
    const std::vector<std::vector<double>> expected{
        {0, 0, 1, 2}, {0.00123456789012, 1716.75, -0.5, 1.234567891e-7}, {12.5, 3.14159265358979, 1e10, -2}};
    for (std::size_t r = 0; r < expected.size(); ++r)
    {
        const std::vector<std::string> columns = splitWords(lines[4 + r]);
        ASSERT_EQ(columns.size(), 1u + names.size()) << lines[4 + r];
        EXPECT_NEAR(std::strtod(columns[0].c_str(), nullptr), expected[r][0], 1e-10*std::fabs(expected[r][0]));
        for (std::size_t c = 1; c < columns.size(); ++c)
        {
            EXPECT_NEAR(std::strtod(columns[c].c_str(), nullptr), expected[r][c], 1e-8*std::fabs(expected[r][c]));
        }
    }
    EXPECT_EQ(splitWords(lines[5])[0], "0.00123456789");  // time: 10 significant digits
}

TEST(sensorWriter, gaugeHeadersGiveXAndY)
{
    const TemporaryFolder tmp;
    const std::string folder = newSensorFolder(tmp.path(), "waveGauges", 0);
    {
        SensorFileWriter w(folder, "elevation", {"G1", "G2"}, {{0.05, 0.1, 0}, {0.35, 0.1, 7}}, "Gauge", 2);
        w.write(0, {0, -0.001});
    }
    const std::vector<std::string> lines = readLines(folder + "/elevation");
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], "# Gauge 0 G1 (0.05 0.1)");
    EXPECT_EQ(lines[1], "# Gauge 1 G2 (0.35 0.1)");
    EXPECT_EQ(splitWords(lines[2]), (std::vector<std::string>{"#", "Time", "G1", "G2"}));
    EXPECT_EQ(splitWords(lines[3]), (std::vector<std::string>{"0", "0", "-0.001"}));
}

TEST(sensorWriter, neverOverwritesAndChecksColumns)
{
    const TemporaryFolder tmp;
    const std::string folder = newSensorFolder(tmp.path(), "g", 0);
    SensorFileWriter w(folder, "elevation", {"G1"}, {{0.1, 0.2, 0}});
    EXPECT_THROW(w.write(0, {1, 2}), std::invalid_argument);
    EXPECT_NE(errorOf([&] { SensorFileWriter(folder, "elevation", {"G1"}, {{0.1, 0.2, 0}}); }).find("refusing to overwrite"),
              std::string::npos);
    EXPECT_THROW(SensorFileWriter(folder, "x", {"G1", "G2"}, {{0, 0, 0}}), std::invalid_argument);
}
