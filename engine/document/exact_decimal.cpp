#include "engine/document/exact_decimal.h"

#include "engine/document/units.h"

#include <cmath>
#include <limits>

namespace spine::engine {

double siOfShown(ShownUnit unit, double shown) {
    return unit == ShownUnit::Mm ? shown * kMPerMm : shown * kRadPerDeg;
}

double shownOfSi(ShownUnit unit, double si) {
    return unit == ShownUnit::Mm ? si * kMmPerM : si / kRadPerDeg;
}

std::size_t decimalLength(double v) {
    return nlohmann::json(v).dump().size();
}

std::optional<double> exactShown(ShownUnit unit, double si) {
    if (si == 0 || !std::isfinite(si)) {
        return si;
    }
    const double naive = shownOfSi(unit, si);
    std::optional<double> best;
    std::size_t bestLength = 0;
    auto consider = [&](double v) {
        if (!std::isfinite(v) || siOfShown(unit, v) != si) {
            return;
        }
        const std::size_t length = decimalLength(v);
        if (!best || length < bestLength) {
            best = v;
            bestLength = length;
        }
    };
    // Nearest first, the larger of two equally near first: on equal lengths the first one stays.
    consider(naive);
    double up = naive;
    double down = naive;
    for (int i = 0; i < kExactSearch; ++i) {
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
        consider(up);
        consider(down);
    }
    return best;
}

std::string siKey(std::string_view key) {
    return std::string(key) + std::string(kSiSuffix);
}

bool isSiKey(std::string_view key) {
    return key.size() > kSiSuffix.size() && key.substr(key.size() - kSiSuffix.size()) == kSiSuffix;
}

} // namespace spine::engine
