// sloshingMPS: when to write, and how long the next step may be.
//
// Follows controlDict's writeControl: timeStep writes every writeInterval
// steps; runTime writes at the step nearest to each multiple of
// writeInterval after the start (OpenFOAM's half-step rule);
// adjustableRunTime also shortens steps, when the time step is adjustable,
// so that each write time is hit exactly. Every run ends exactly at endTime.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"

namespace mps
{

class WriteSchedule
{
public:
    WriteSchedule(const Control& control, double startTime);

    // Longest next step: reaches endTime or (adjustableRunTime) the next
    // write time exactly, spread over equal steps so that no sliver of a
    // step is left; lastDeltaT is the step just taken.
    double stepLimit(double time, double lastDeltaT) const;

    // After a step of deltaT that ended at time (stepsDone since the start):
    // is this a write time? Call once per step, in order.
    bool reached(double time, double deltaT, long stepsDone);

    bool finished(double time) const;

    double endTime() const { return endTime_; }

private:
    enum class Mode { timeStep, runTime, adjustableRunTime };

    long writeIndex(double time, double deltaT) const;

    Mode mode_;
    bool adjustTimeStep_;
    double startTime_;
    double endTime_;
    double interval_;
    long lastIndex_ = 0;
};

} // namespace mps
