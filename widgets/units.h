// Unit conversions at the GUI boundary: the engine is SI (m, rad), the GUI shows mm and degrees.
// The constants are the engine's (engine/document/units.h); this header adds the GUI's helpers.
#pragma once

#include "engine/document/units.h"

namespace spine::widgets {

using engine::kMmPerM;
using engine::kRadPerDeg;

constexpr double toMm(double metres) {
    return metres * kMmPerM;
}
constexpr double toDeg(double radians) {
    return radians * 180.0 / engine::kPi; // (r * 180) / pi, as the GUI always showed it
}

} // namespace spine::widgets
