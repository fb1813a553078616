// Exact decimals: the one rule by which every SpineLab document writes a value that it shows in
// millimetres or degrees but holds in SI (m, rad).
//
// A reader converts a shown value v back as v * kMPerMm (mm) or v * kRadPerDeg (degrees). The
// writer therefore writes, among the doubles within kExactSearch steps (std::nextafter) of the
// naive conversion (si * kMmPerM, si / kRadPerDeg), the one whose conversion back gives exactly
// `si`, with the shortest decimal text (the shortest text that reads back the same double, as
// JSON serialisation writes it); between texts of equal length the one nearest the naive
// conversion wins, then the larger. When no double converts back exactly (the conversion can skip
// values) the naive conversion is written for the reader's eye and the exact SI value beside it
// under the key with the suffix "_si" (kSiSuffix): "pedicle_width": 11.1, "pedicle_width_si":
// 0.0111. A vector is shown component-wise and gets one "_si" array when any component needs it.
// Zero, and values that are not finite, are written as they are (no "_si" key).
//
// Reading (DocumentReader::shown): a "_si" key, when present, gives the value; it must agree with
// the shown value beside it (within 1e-12 relative) and cannot stand without it.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace spine::engine {

/// How a value is shown in a document.
enum class ShownUnit { Mm, Deg };

inline constexpr std::string_view kSiSuffix = "_si";

/// Neighbouring doubles tried on each side of the naive conversion.
inline constexpr int kExactSearch = 8;

/// The SI value of a shown value (v * kMPerMm, v * kRadPerDeg).
double siOfShown(ShownUnit unit, double shown);

/// The naive shown value of an SI value (si * kMmPerM, si / kRadPerDeg).
double shownOfSi(ShownUnit unit, double si);

/// The length of the text JSON serialisation writes for `v` (e.g. 4 for 11.1, 5 for 100.0).
std::size_t decimalLength(double v);

/// The shown value whose conversion back is exactly `si`, with the shortest text (see above);
/// nullopt when none is. Zero and non-finite values are returned as they are.
std::optional<double> exactShown(ShownUnit unit, double si);

/// key + "_si".
std::string siKey(std::string_view key);

/// True for a key ending in "_si" (and longer than the suffix).
bool isSiKey(std::string_view key);

/// Writes `si` shown in `unit` under `key` of `object`, and under key + "_si" when no shown value
/// is exact.
template <class Json>
void putShown(Json& object, const std::string& key, ShownUnit unit, double si) {
    if (const std::optional<double> v = exactShown(unit, si)) {
        object[key] = *v;
    } else {
        object[key] = shownOfSi(unit, si);
        object[siKey(key)] = si;
    }
}

/// putShown for a vector: the shown components under `key`, and all three SI components under
/// key + "_si" when any component has no exact shown value.
template <class Json>
void putShown(Json& object, const std::string& key, ShownUnit unit, const Eigen::Vector3d& si) {
    Json shown = Json::array();
    bool exact = true;
    for (int k = 0; k < 3; ++k) {
        const std::optional<double> v = exactShown(unit, si(k));
        exact = exact && v.has_value();
        shown.push_back(v ? *v : shownOfSi(unit, si(k)));
    }
    object[key] = shown;
    if (!exact) {
        object[siKey(key)] = Json::array({si.x(), si.y(), si.z()});
    }
}

} // namespace spine::engine
