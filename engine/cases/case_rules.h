// The rules a load case's numbers must follow, in one place: the case parser, validateCase (and so
// `spinelab-cli cases/run/solve`) and the workstation's load and boundary-condition tables all ask
// these functions, so an input is refused or accepted alike everywhere. A violation carries the
// rule, the value and the limit, so the workstation can word it in its own language; message()
// words it in English for the command line.
#pragma once

#include <optional>
#include <string>

namespace spine::engine {

/// At most this much per component of a force (N) or a moment (N m): far beyond any
/// physiological load, a typing error.
inline constexpr double kMaxLoadComponent = 1e5;
/// At most this prescribed displacement per component (m): larger than the spine itself allows.
inline constexpr double kMaxPrescribedDisplacement = 0.2;
/// At most this prescribed rotation per component (rad), 90 degrees: the beam model represents no
/// more. (Written out: Qt's moc reads this header and cannot parse <numbers>.)
inline constexpr double kMaxPrescribedRotation = 1.5707963267948966;

enum class CaseRule {
    NotANumber,              ///< the value is NaN or infinite
    LoadBeyondPhysiology,    ///< |force or moment component| > kMaxLoadComponent
    FollowerNotCompressive,  ///< a follower load's force is not a positive compression
    DisplacementBeyondSpine, ///< |prescribed displacement| > kMaxPrescribedDisplacement
    RotationBeyondModel,     ///< |prescribed rotation| > kMaxPrescribedRotation
};

struct CaseRuleViolation {
    CaseRule rule = CaseRule::NotANumber;
    double value = 0; ///< as given (SI: N, N m, rad)
    double limit = 0; ///< the bound it breaks (SI)
    /// In English, e.g. "200000 N is far beyond any physiological load (at most 100000 N or
    /// N m)".
    std::string message() const;
};

/// A component of a force (N) or a moment (N m): finite, |v| <= kMaxLoadComponent.
std::optional<CaseRuleViolation> checkLoadComponent(double value);
/// A follower load's compression (N): finite and > 0.
std::optional<CaseRuleViolation> checkFollowerForce(double newtons);
/// A prescribed displacement component (m): finite, |v| <= kMaxPrescribedDisplacement.
std::optional<CaseRuleViolation> checkPrescribedDisplacement(double metres);
/// A prescribed rotation component (rad): finite, |v| <= kMaxPrescribedRotation.
std::optional<CaseRuleViolation> checkPrescribedRotation(double radians);

} // namespace spine::engine
