// sloshingMPS: when to write, and how long the next step may be.
//
// Follows controlDict's writeControl: timeStep writes every writeInterval
// steps; runTime writes at the step nearest to each multiple of
// writeInterval after the start (OpenFOAM's half-step rule);
// adjustableRunTime also shortens steps, when the time step is adjustable,
// so that each write time is hit exactly. Every run ends exactly at endTime.
//
// Within a few steps of such a target the remaining time is cut into equal
// steps no longer than the solver's own recent step, so that the solver
// takes them as they are and no sliver of a step is left (a very short
// step would inflate the (n* - n0)/dt^2 source of the pressure equation).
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

    // The longest next step from time (the solver's maxStep)
    double stepLimit(double time) const;

    // After a step of deltaT, taken with stepLimit = limit, that ended at
    // time (stepsDone since the start): is this a write time? Call once per
    // step, in order.
    bool afterStep(double time, double deltaT, double limit, long stepsDone);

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
    double naturalStep_;    // the last step the solver chose itself
};

} // namespace mps
