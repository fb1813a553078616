#include "engine/anatomy/anatomy_rules.h"

#include "engine/anatomy/subject_scaling.h"
#include "engine/anatomy/template_data.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <sstream>

namespace spine::engine {
namespace {

constexpr double kToMm = 1e3;
constexpr double kToDeg = 180.0 / std::numbers::pi;

std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

/// "12.3 mm" or "4.5 deg".
std::string shown(const DimensionParameter& p, double si) {
    char buf[48];
    if (p.unit == DimensionUnit::Angle)
        std::snprintf(buf, sizeof buf, "%.1f deg", si * kToDeg);
    else
        std::snprintf(buf, sizeof buf, "%.1f mm", si * kToMm);
    return buf;
}

std::string shownRange(const DimensionParameter& p, const DimensionRange& r) {
    char buf[64];
    if (p.unit == DimensionUnit::Angle)
        std::snprintf(buf, sizeof buf, "%.1f-%.1f deg", r.low * kToDeg, r.high * kToDeg);
    else
        std::snprintf(buf, sizeof buf, "%.1f-%.1f mm", r.low * kToMm, r.high * kToMm);
    return buf;
}

} // namespace

std::optional<std::string> subjectHeightProblem(double metres) {
    if (!(metres >= kMinSubjectHeight && metres <= kMaxSubjectHeight))
        return number(metres) + " m must lie between " + number(kMinSubjectHeight) + " and " +
               number(kMaxSubjectHeight) + " m";
    return std::nullopt;
}

std::optional<std::string> subjectMassProblem(double kilograms) {
    if (!(kilograms >= kMinSubjectMass && kilograms <= kMaxSubjectMass))
        return number(kilograms) + " kg must lie between " + number(kMinSubjectMass) + " and " +
               number(kMaxSubjectMass) + " kg";
    return std::nullopt;
}

std::optional<std::string> subjectProblem(const SubjectSpec& subject) {
    if (auto p = subjectHeightProblem(subject.height))
        return "subject height " + *p;
    if (auto p = subjectMassProblem(subject.mass))
        return "subject mass " + *p;
    return std::nullopt;
}

SpineSpec normalReference(const SpineSpec& spec) {
    try {
        const SpineSpec base = defaultSpineSpec();
        SpineSpec scaled =
            scaleToSubject(base, spec.subject, loadSegmentMassFractions(defaultDataDirectory()));
        if (scaled.levels.size() == spec.levels.size())
            return scaled;
    } catch (const std::exception&) {
        // No template data or a subject it cannot be scaled to: the spec is its own reference.
    }
    return spec;
}

std::optional<DimensionRange> normalRange(const SpineSpec& reference, std::size_t level,
                                          const DimensionParameter& param) {
    if (level >= reference.levels.size())
        return std::nullopt;
    const double t = reference.levels[level].dims.*(param.member);
    const bool angle = param.unit == DimensionUnit::Angle;
    if (t == 0.0 && !angle)
        return std::nullopt;
    double half = kNormalRangeShare * std::abs(t);
    if (angle)
        half = std::max(half, kMinAngleHalfRange);
    return DimensionRange{t, t - half, t + half};
}

std::string DimensionViolation::message() const {
    const std::string what = level + ": " + std::string(param.label) + " ";
    switch (rule) {
    case DimensionRule::NotANumber:
        return what + "is not a finite number";
    case DimensionRule::NotPositive:
        return what + shown(param, value) + " is impossible: a length must be positive";
    case DimensionRule::OutsideNormalRange:
        return what + shown(param, value) + " is outside the normal range " +
               shownRange(param, range) + " (template +/-30 %)";
    case DimensionRule::CanalNotNarrowerThanSpan:
        return level + ": the spinal canal (" + shown(param, value) +
               ") must be narrower than the transverse process span (" + shown(param, other) + ")";
    }
    return {};
}

namespace {

/// The rules of one value on its own (finite, positive length, normal range).
std::optional<DimensionViolation> valueViolation(const SpineSpec& reference, const LevelSpec& l,
                                                 std::size_t level, const DimensionParameter& param,
                                                 double value) {
    DimensionViolation v{DimensionRule::NotANumber, l.name, param, value, {}, 0};
    if (!std::isfinite(value))
        return v;
    if (param.unit == DimensionUnit::Length && value <= 0) {
        v.rule = DimensionRule::NotPositive;
        return v;
    }
    if (const auto r = normalRange(reference, level, param)) {
        // A tolerance for values typed at the display's 0.1 mm / 0.1 deg on the bounds.
        const double slack = 1e-12;
        if (value < r->low - slack || value > r->high + slack) {
            v.rule = DimensionRule::OutsideNormalRange;
            v.range = *r;
            return v;
        }
    }
    return std::nullopt;
}

/// The rule of a level's dimensions together: the canal narrower than the transverse span.
std::optional<DimensionViolation> levelViolation(const LevelSpec& l, const VertebraDimensions& d) {
    if (l.region == Region::Sacrum || l.region == Region::Pelvis ||
        d.canalWidth < d.transverseProcessSpan)
        return std::nullopt;
    return DimensionViolation{DimensionRule::CanalNotNarrowerThanSpan,
                              l.name,
                              *findDimensionParameter("canal_width"),
                              d.canalWidth,
                              {},
                              d.transverseProcessSpan};
}

} // namespace

std::optional<DimensionViolation> checkDimensionValue(const SpineSpec& reference,
                                                      const SpineSpec& spec, std::size_t level,
                                                      const DimensionParameter& param,
                                                      double value) {
    if (level >= spec.levels.size())
        return std::nullopt;
    const LevelSpec& l = spec.levels[level];
    if (auto v = valueViolation(reference, l, level, param, value))
        return v;
    VertebraDimensions d = l.dims;
    d.*(param.member) = value;
    return levelViolation(l, d);
}

std::vector<DimensionViolation> checkDimensions(const SpineSpec& spec) {
    const SpineSpec reference = normalReference(spec);
    std::vector<DimensionViolation> out;
    for (std::size_t i = 0; i < spec.levels.size(); ++i) {
        const LevelSpec& l = spec.levels[i];
        if (l.region == Region::Pelvis)
            continue;
        for (const DimensionParameter& p : dimensionParameters()) {
            if (!normalRange(reference, i, p))
                continue;
            if (auto v = valueViolation(reference, l, i, p, l.dims.*(p.member)))
                out.push_back(std::move(*v));
        }
        if (auto v = levelViolation(l, l.dims))
            out.push_back(std::move(*v));
    }
    return out;
}

} // namespace spine::engine
