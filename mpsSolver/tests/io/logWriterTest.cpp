// SPDX-License-Identifier: GPL-3.0-or-later
#include "logWriter.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

using namespace mps;

TEST(logWriter, stepBlockIsWhatFoamLogParses)
{
    std::ostringstream os;
    LogWriter log(os);
    log.timeStep(0.0123456789, 4.1234567891e-4, 0.0123, 0.198);
    log.pressureSolve("PCG", 1, 9.1e-09, 87);
    log.executionTime(1.52, 2.7);
    EXPECT_EQ(os.str(),
              "Courant Number mean: 0.0123 max: 0.198\n"
              "deltaT = 0.000412345679\n"
              "Time = 0.0123456789\n"
              "\n"
              "PCG:  Solving for p, Initial residual = 1, Final residual = 9.1e-09, No Iterations 87\n"
              "ExecutionTime = 1.52 s  ClockTime = 2 s\n"
              "\n");

    // the expressions foamLog uses
    const std::string text = os.str();
    std::smatch m;
    EXPECT_TRUE(std::regex_search(text, m, std::regex("^Time = (\\S+)$", std::regex::multiline)));
    EXPECT_EQ(m[1], "0.0123456789");
    EXPECT_TRUE(std::regex_search(text, m, std::regex("Courant Number mean: (\\S+) max: (\\S+)")));
    EXPECT_EQ(m[2], "0.198");
    EXPECT_TRUE(std::regex_search(text, m, std::regex(
        "Solving for p, Initial residual = (\\S+), Final residual = (\\S+), No Iterations (\\d+)")));
    EXPECT_EQ(m[3], "87");
    EXPECT_TRUE(std::regex_search(text, m, std::regex("ExecutionTime = (\\S+) s  ClockTime = (\\S+) s")));
    EXPECT_EQ(m[1], "1.52");
}

TEST(logWriter, bannerAndEnd)
{
    std::ostringstream os;
    LogWriter log(os);
    log.banner("sloshingMPS -case tank", "/cases/tank", 4);
    log.line("Create time");
    log.end();
    const std::string text = os.str();
    EXPECT_NE(text.find("Exec   : sloshingMPS -case tank\n"), std::string::npos);
    EXPECT_NE(text.find("Case   : /cases/tank\n"), std::string::npos);
    EXPECT_NE(text.find("Threads: 4 (OpenMP)\n"), std::string::npos);
    EXPECT_NE(text.find("\nCreate time\n"), std::string::npos);
    EXPECT_EQ(text.substr(text.size() - 5), "End\n\n");
}
