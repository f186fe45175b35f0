// sloshingMPS: the sensors of controlDict's functions.
//
// tankProbes and tankWaveGauges entries become ProbeSet and GaugeSet (the
// dictionaries the VOF function objects read, DESIGN.md section 5); every
// other function object is left to OpenFOAM and only named in `skipped`.
//
//   tankProbes  { type tankProbes; fields (p); sensorDiameter 0;
//                 sensors { P1 { location (0 0.175 0.25); } } }
//   waveGauges  { type tankWaveGauges;
//                 gauges  { G1 { location (0.05 0.175 0); } } }
//
// (a tankWaveGauges entry may call its sub-dictionary `sensors` instead).
// `enabled false;` skips an entry as OpenFOAM does.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"
#include "foamDictionary.hpp"

#include <string>
#include <vector>

namespace mps
{

struct FunctionObjects
{
    std::vector<ProbeSet> probes;
    std::vector<GaugeSet> gauges;
    std::vector<std::string> skipped;   // "name (type)"
};

// Reads controlDict's `functions` (none if absent). Sensor locations must lie
// in the tank's bounding box widened by one particle spacing (gauges: in x
// and y); every error names file, line, keyword and the sensor.
FunctionObjects readFunctionObjects(const Dictionary& controlDict, const TankGeometry& tank);

} // namespace mps
