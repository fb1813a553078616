// The unit conversion constants between the engine's SI values and the units files and the GUI
// show (mm, degrees, N mm, MPa). Every conversion factor of the code base is one of these, so a
// value converts the same way (bit for bit) wherever it is converted. Multiply by the constant
// named "<target>Per<source>": metres * kMmPerM = millimetres, degrees * kRadPerDeg = radians.
// The two directions of a unit are separate doubles (1e-3 is not exactly 1 / 1e3), each used
// where the code converted that way before.
#pragma once

#include <numbers>

namespace spine::engine {

inline constexpr double kPi = std::numbers::pi;

/// Millimetres per metre and metres per millimetre.
inline constexpr double kMmPerM = 1e3;
inline constexpr double kMPerMm = 1e-3;

/// Radians per degree (pi / 180) and degrees per radian (180 / pi).
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Newton millimetres per newton metre (CalculiX decks are in mm-N-MPa-tonne-s).
inline constexpr double kNmmPerNm = 1e3;

/// Pascals per megapascal and megapascals per pascal.
inline constexpr double kPaPerMPa = 1e6;
inline constexpr double kMPaPerPa = 1e-6;

} // namespace spine::engine
