// The rules a patient's spine description must follow, in one place: the spine file reader, subject
// scaling, `spinelab-cli customise` and the workstation's Patient panel and dimension table all ask
// these functions, so a value is refused or accepted alike everywhere. A violation carries the rule
// and the numbers, so the workstation can word it in its own language; message() words it in
// English for the command line.
#pragma once

#include "engine/anatomy/spine_spec.h"
#include "engine/anatomy/vertebra_dimensions.h"

#include <optional>
#include <string>
#include <vector>

namespace spine::engine {

/// The subject sizes the template can be scaled to (bounds included).
inline constexpr double kMinSubjectHeight = 0.5; ///< m
inline constexpr double kMaxSubjectHeight = 2.5; ///< m
inline constexpr double kMinSubjectMass = 10;    ///< kg
inline constexpr double kMaxSubjectMass = 300;   ///< kg

/// The curves a spine can be built with (degrees; bounds included): spine_builder refuses
/// anything outside, and the workstation's Patient panel and curve dialog offer only these.
inline constexpr double kMaxCurveCobbDeg = 100;          ///< a coronal curve's Cobb angle, > 0
inline constexpr double kMaxApicalRotationDeg = 45;      ///< a curve's apical rotation, >= 0
inline constexpr double kMaxCervicalLordosisDeg = 80;    ///< |cervical lordosis C2-C7|
inline constexpr double kMaxThoracolumbarCurveDeg = 120; ///< |thoracic kyphosis|, |lumbar lordosis|
inline constexpr double kMinPelvicIncidenceDeg = 20;
inline constexpr double kMaxPelvicIncidenceDeg = 90;
inline constexpr double kMaxSacralSlopeDeg = 70; ///< pelvic incidence minus pelvic tilt, > 0

/// What is wrong with a subject's height (m) or mass (kg), in English ("2.6 m must lie between
/// 0.5 and 2.5 m"), or nothing.
std::optional<std::string> subjectHeightProblem(double metres);
std::optional<std::string> subjectMassProblem(double kilograms);
/// The first of those of a subject, prefixed "subject height " / "subject mass ".
std::optional<std::string> subjectProblem(const SubjectSpec& subject);

/// A typed dimension must lie within the template value (the published normal, scaled to the
/// subject) +/- this share of it ...
inline constexpr double kNormalRangeShare = 0.30;
/// ... and an angle at least within +/- this (rad), 5 degrees, for angles near zero. (Written out:
/// Qt's moc reads this header and cannot parse <numbers>.)
inline constexpr double kMinAngleHalfRange = 5.0 * 3.141592653589793 / 180.0;

/// The normal range of one dimension of one level (SI: m or rad).
struct DimensionRange {
    double templateValue = 0;
    double low = 0;
    double high = 0;
};

/// The reference of the normal ranges for `spec`: the default template scaled to spec's subject
/// (the published normal values at this patient's size), or `spec` itself if the template's data
/// cannot be read or has other levels.
SpineSpec normalReference(const SpineSpec& spec);

/// The normal range of `param` at level `level` of `reference` (normalReference), or nothing if
/// the dimension is not used at that level (a zero length in the template).
std::optional<DimensionRange> normalRange(const SpineSpec& reference, std::size_t level,
                                          const DimensionParameter& param);

enum class DimensionRule {
    NotANumber,              ///< NaN or infinite
    NotPositive,             ///< a length <= 0
    OutsideNormalRange,      ///< outside normalRange
    CanalNotNarrowerThanSpan ///< spinal canal width >= transverse process span
};

struct DimensionViolation {
    DimensionRule rule = DimensionRule::NotANumber;
    std::string level;        ///< e.g. "L3"
    DimensionParameter param; ///< the dimension
    double value = 0;         ///< SI
    DimensionRange range;     ///< the normal range (OutsideNormalRange)
    double other = 0;         ///< CanalNotNarrowerThanSpan: the transverse process span (m)
    /// In English, e.g. "L3: Pedicle width 20.0 mm is outside the normal range 7.0-13.0 mm
    /// (template +/-30 %)".
    std::string message() const;
};

/// Setting `param` of level `level` of `spec` to `value` (SI), checked against the normal range
/// of `reference` (normalReference(spec)): the first rule it breaks, or nothing.
std::optional<DimensionViolation> checkDimensionValue(const SpineSpec& reference,
                                                      const SpineSpec& spec, std::size_t level,
                                                      const DimensionParameter& param,
                                                      double value);

/// Every dimension of every level of `spec` outside its normal range (or otherwise breaking a
/// rule of checkDimensionValue), level by level.
std::vector<DimensionViolation> checkDimensions(const SpineSpec& spec);

} // namespace spine::engine
