// tankKinematics: construction and validation of a motion law from a
// dictionary. This is the one place where coefficients are read and checked;
// every check runs before the law exists, so bad input is reported before
// the first time step.
//
// Usage:
//     std::unique_ptr<MotionLaw> law =
//         newMotionLaw(type, CoeffsAdapter(dict.subDict(type + "Coeffs")), endTime);
//
// type is swayMotion, pitchMotion or tankMotion; endTime (s) is the end of
// the run, which a motion table must cover.
//
// Source is an adapter each solver writes around its own dictionary class:
//
//     bool        found(const std::string& key) const;
//     double      scalar(const std::string& key) const;
//     Vector      vector(const std::string& key) const;
//     std::string word(const std::string& key) const;
//         // scalar/vector/word report a missing or malformed entry themselves
//     std::vector<std::string> subDictNames(const std::string& key) const;
//         // names of the sub-dictionaries of dictionary 'key', in order of
//         // appearance
//     Source      subDict(const std::string& key, const std::string& name) const;
//         // sub-dictionary 'name' of dictionary 'key'
//     std::string filePath(const std::string& key) const;
//         // the file named by 'key', resolved against the case directory
//     void        error(const std::string& key, const std::string& message) const;
//         // reports a bad entry 'key' of this dictionary and never returns
//         // (throws or aborts); OpenFOAM: FatalIOError naming file and keyword
//
// Coefficients (angles in degrees; exactly one of omega (rad/s) or
// frequency (Hz), positive):
//
//     swayMotionCoeffs  { amplitude (0.02 0 0); omega 5.8125; }
//     pitchMotionCoeffs { origin (0.417 0.332 0.229); axis (0 1 0);
//                         amplitude 12; frequency 0.85; }
//     tankMotionCoeffs
//     {
//         origin    (0.417 0.332 0.229);   // rotation centre
//         rampTime  0.5;                   // optional, >= 0, default 0
//         components                       // optional, applied in order
//         {
//             sway { type translation; direction (1 0 0); amplitude 0.02;
//                    omega 5.8; phase 0; form fromRest; }
//             roll { type rotation; axis (1 0 0); amplitude 3;
//                    frequency 0.6; form sin; }
//         }
//         table     "constant/motion.dat"; // optional (motionTable.H)
//     }
//
// phase is optional (degrees, default 0); form (sin | fromRest) is required.
// tankMotion needs at least one component or a table. Without a ramp a sin
// component must have a phase of 0 or 180 degrees so the tank does not jump
// from its mesh position at t = 0.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_motionLawFactory_H
#define tankKinematics_motionLawFactory_H

#include "motionLaw.H"
#include "swayMotion.H"
#include "pitchMotion.H"
#include "tankMotion.H"
#include "motionTable.H"

#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tankKinematics
{

namespace factoryDetail
{

// Source::error must not return; if an adapter's does, stop here anyway.
template<class Source>
[[noreturn]] void fail
(
    const Source& dict,
    const std::string& key,
    const std::string& message
)
{
    dict.error(key, message);
    throw std::logic_error
    (
        "tankKinematics: Source::error returned (keyword " + key + ")"
    );
}

template<class Source>
void require
(
    const Source& dict,
    const std::string& key,
    const std::string& context
)
{
    if (!dict.found(key))
    {
        fail(dict, key, context + "missing keyword '" + key + "'");
    }
}

template<class Source>
double readScalar
(
    const Source& dict,
    const std::string& key,
    const std::string& context
)
{
    require(dict, key, context);
    const double v = dict.scalar(key);
    if (!std::isfinite(v))
    {
        fail(dict, key, context + "'" + key + "' is not a finite number");
    }
    return v;
}

template<class Source>
Vector readVector
(
    const Source& dict,
    const std::string& key,
    const std::string& context
)
{
    require(dict, key, context);
    const Vector v = dict.vector(key);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    {
        fail(dict, key, context + "'" + key + "' is not a finite vector");
    }
    return v;
}

// An axis or direction: non-zero, returned normalised.
template<class Source>
Vector readDirection
(
    const Source& dict,
    const std::string& key,
    const std::string& context
)
{
    const Vector v = readVector(dict, key, context);
    const double m = mag(v);
    if (!(m > 1e-12) || !std::isfinite(m))
    {
        fail
        (
            dict, key,
            context + "'" + key + "' has zero length; it must give a direction"
        );
    }
    return v/m;
}

// Exactly one of omega (rad/s) or frequency (Hz), positive; returns rad/s.
template<class Source>
double readOmega(const Source& dict, const std::string& context)
{
    const bool hasOmega = dict.found("omega");
    const bool hasFrequency = dict.found("frequency");
    if (hasOmega && hasFrequency)
    {
        fail
        (
            dict, "omega",
            context + "give either 'omega' (rad/s) or 'frequency' (Hz), not both"
        );
    }
    if (!hasOmega && !hasFrequency)
    {
        fail
        (
            dict, "omega",
            context + "missing keyword 'omega' (rad/s) or 'frequency' (Hz)"
        );
    }
    const std::string key(hasOmega ? "omega" : "frequency");
    const double v = readScalar(dict, key, context);
    if (!(v > 0))
    {
        fail
        (
            dict, key,
            context + "'" + key + "' must be positive, got "
          + detail::numberString(v)
        );
    }
    return hasOmega ? v : 2*pi*v;
}

template<class Source>
HarmonicComponent readComponent
(
    const Source& dict,
    const std::string& name,
    const double rampTime
)
{
    const std::string context("component '" + name + "': ");

    require(dict, "type", context);
    const std::string type(dict.word("type"));
    ComponentKind kind = ComponentKind::translation;
    std::string dirKey;
    if (type == "translation")
    {
        kind = ComponentKind::translation;
        dirKey = "direction";
    }
    else if (type == "rotation")
    {
        kind = ComponentKind::rotation;
        dirKey = "axis";
    }
    else
    {
        fail
        (
            dict, "type",
            context + "unknown component type '" + type
          + "' (expected translation or rotation)"
        );
    }

    if (!dict.found(dirKey))
    {
        fail
        (
            dict, dirKey,
            context + "missing keyword '" + dirKey + "' (a " + type
          + " component needs '" + dirKey + "')"
        );
    }
    const Vector direction(readDirection(dict, dirKey, context));
    const double amplitude = readScalar(dict, "amplitude", context);
    const double omega = readOmega(dict, context);
    const double phase =
        dict.found("phase") ? readScalar(dict, "phase", context) : 0.0;

    require(dict, "form", context);
    const std::string formName(dict.word("form"));
    ComponentForm form = ComponentForm::sin;
    if (formName == "sin")
    {
        form = ComponentForm::sin;
    }
    else if (formName == "fromRest")
    {
        form = ComponentForm::fromRest;
    }
    else
    {
        fail
        (
            dict, "form",
            context + "unknown form '" + formName
          + "' (expected sin or fromRest)"
        );
    }

    if (form == ComponentForm::sin && rampTime == 0 && sinDegrees(phase) != 0)
    {
        fail
        (
            dict, "phase",
            context + "form sin with phase " + detail::numberString(phase)
          + " degrees is not zero at t = 0, so the tank would jump from its"
            " mesh position; use phase 0 or 180, form fromRest, or a rampTime"
        );
    }

    return HarmonicComponent(kind, direction, amplitude, omega, phase, form);
}

template<class Source>
MotionTable readTable(const Source& dict, const double endTime)
{
    const std::string path(dict.filePath("table"));
    std::ifstream is(path.c_str());
    if (!is)
    {
        fail(dict, "table", "cannot open motion table file '" + path + "'");
    }

    MotionTable table;
    try
    {
        table = readMotionTable(is, path);
    }
    catch (const TableError& e)
    {
        fail(dict, "table", e.what());
    }

    const double t0 = table.time.front();
    const double t1 = table.time.back();
    const double slack = 1e-12*std::fmax(1.0, std::fabs(endTime));
    if (t0 > slack || t1 < endTime - slack)
    {
        fail
        (
            dict, "table",
            "motion table '" + path + "' covers t = ["
          + detail::numberString(t0) + ", " + detail::numberString(t1)
          + "] s but the run needs [0, endTime] with endTime = "
          + detail::numberString(endTime) + " s"
        );
    }
    return table;
}

template<class Source>
std::unique_ptr<MotionLaw> newSwayMotion(const Source& dict)
{
    const Vector amplitude(readVector(dict, "amplitude", ""));
    const double omega = readOmega(dict, "");
    return std::unique_ptr<MotionLaw>(new SwayMotion(amplitude, omega));
}

template<class Source>
std::unique_ptr<MotionLaw> newPitchMotion(const Source& dict)
{
    const Vector origin(readVector(dict, "origin", ""));
    const Vector axis(readDirection(dict, "axis", ""));
    const double amplitude = readScalar(dict, "amplitude", "");
    const double omega = readOmega(dict, "");
    return std::unique_ptr<MotionLaw>
    (
        new PitchMotion(origin, axis, amplitude, omega)
    );
}

template<class Source>
std::unique_ptr<MotionLaw> newTankMotion
(
    const Source& dict,
    const double endTime
)
{
    const Vector origin(readVector(dict, "origin", ""));

    double rampTime = 0;
    if (dict.found("rampTime"))
    {
        rampTime = readScalar(dict, "rampTime", "");
        if (rampTime < 0)
        {
            fail
            (
                dict, "rampTime",
                "'rampTime' must be >= 0, got " + detail::numberString(rampTime)
            );
        }
    }

    std::vector<HarmonicComponent> components;
    if (dict.found("components"))
    {
        const std::vector<std::string> names(dict.subDictNames("components"));
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            components.push_back
            (
                readComponent
                (
                    dict.subDict("components", names[i]), names[i], rampTime
                )
            );
        }
    }

    const bool hasTable = dict.found("table");
    if (components.empty() && !hasTable)
    {
        fail
        (
            dict, "components",
            "tankMotion needs at least one entry in 'components' or a 'table'"
        );
    }

    if (hasTable)
    {
        if (!std::isfinite(endTime))
        {
            throw std::invalid_argument("tankKinematics: endTime is not finite");
        }
        const MotionTable table(readTable(dict, endTime));
        return std::unique_ptr<MotionLaw>
        (
            new TankMotion(origin, components, rampTime, table)
        );
    }
    return std::unique_ptr<MotionLaw>
    (
        new TankMotion(origin, components, rampTime)
    );
}

} // End namespace factoryDetail


// The motion law 'type' from its coefficient dictionary (see above).
// Reports bad coefficients through coeffs.error(key, message).
template<class Source>
std::unique_ptr<MotionLaw> newMotionLaw
(
    const std::string& type,
    const Source& coeffs,
    const double endTime
)
{
    if (type == "swayMotion")
    {
        return factoryDetail::newSwayMotion(coeffs);
    }
    if (type == "pitchMotion")
    {
        return factoryDetail::newPitchMotion(coeffs);
    }
    if (type == "tankMotion")
    {
        return factoryDetail::newTankMotion(coeffs, endTime);
    }
    factoryDetail::fail
    (
        coeffs, "solidBodyMotionFunction",
        "unknown motion law '" + type
      + "' (expected swayMotion, pitchMotion or tankMotion)"
    );
}

} // End namespace tankKinematics

#endif
