#include "engine/cases/case_rules.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace spine::engine {
namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

} // namespace

std::string CaseRuleViolation::message() const {
    switch (rule) {
    case CaseRule::NotANumber:
        return "not a finite number";
    case CaseRule::LoadBeyondPhysiology:
        return number(value) + " is far beyond any physiological load (at most " + number(limit) +
               " N or N m)";
    case CaseRule::FollowerNotCompressive:
        return number(value) + " N: a follower load is a compression: give a positive force (N)";
    case CaseRule::DisplacementBeyondSpine:
        return "a prescribed displacement of " + number(value * 1e3) +
               " mm is larger than the spine itself allows (at most " + number(limit * 1e3) +
               " mm)";
    case CaseRule::RotationBeyondModel:
        return "a prescribed rotation of " + number(value * kToDeg) +
               " deg is beyond what the beam model represents (at most " + number(limit * kToDeg) +
               " deg)";
    }
    return {};
}

std::optional<CaseRuleViolation> checkLoadComponent(double value) {
    if (!std::isfinite(value))
        return CaseRuleViolation{CaseRule::NotANumber, value, 0};
    if (std::abs(value) > kMaxLoadComponent)
        return CaseRuleViolation{CaseRule::LoadBeyondPhysiology, value, kMaxLoadComponent};
    return std::nullopt;
}

std::optional<CaseRuleViolation> checkFollowerForce(double newtons) {
    if (!std::isfinite(newtons))
        return CaseRuleViolation{CaseRule::NotANumber, newtons, 0};
    if (newtons <= 0)
        return CaseRuleViolation{CaseRule::FollowerNotCompressive, newtons, 0};
    if (newtons > kMaxLoadComponent)
        return CaseRuleViolation{CaseRule::LoadBeyondPhysiology, newtons, kMaxLoadComponent};
    return std::nullopt;
}

std::optional<CaseRuleViolation> checkPrescribedDisplacement(double metres) {
    if (!std::isfinite(metres))
        return CaseRuleViolation{CaseRule::NotANumber, metres, 0};
    if (std::abs(metres) > kMaxPrescribedDisplacement + 1e-15)
        return CaseRuleViolation{CaseRule::DisplacementBeyondSpine, metres,
                                 kMaxPrescribedDisplacement};
    return std::nullopt;
}

std::optional<CaseRuleViolation> checkPrescribedRotation(double radians) {
    if (!std::isfinite(radians))
        return CaseRuleViolation{CaseRule::NotANumber, radians, 0};
    if (std::abs(radians) > kMaxPrescribedRotation + 1e-12)
        return CaseRuleViolation{CaseRule::RotationBeyondModel, radians, kMaxPrescribedRotation};
    return std::nullopt;
}

} // namespace spine::engine
