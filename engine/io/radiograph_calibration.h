// Pixel-size calibration of a radiograph: checks on a spacing, and a marker of known length.
#pragma once

#include "engine/io/radiograph.h"

#include <Eigen/Core>

#include <string>

namespace spine::engine {

/// Range of pixel spacings accepted as a radiograph's (m per pixel): 10 um to 5 mm. Detectors
/// have 0.1-0.2 mm pixels, digitised films down to 0.05 mm, EOS about 0.18 mm.
inline constexpr double kMinPixelSpacing = 1e-5;
inline constexpr double kMaxPixelSpacing = 5e-3;

/// True when both spacings lie in [kMinPixelSpacing, kMaxPixelSpacing] and their ratio in [0.2, 5].
bool isPlausiblePixelSpacing(double spacingX, double spacingY);

/// Throws RadiographError(AbsurdSpacing) naming `what` and the spacing in mm if implausible.
void requirePlausiblePixelSpacing(double spacingX, double spacingY, const std::string& what);

/// A user-drawn calibration marker: two points in pixels (column, row) and the known physical
/// distance between them (m), e.g. a calibration ball's diameter or a ruler's 100 mm.
struct CalibrationMarker {
    Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
    double length = 0; ///< m

    bool operator==(const CalibrationMarker&) const = default;
};

/// Pixel spacing (X, Y in m/pixel) that makes the marker `length` long. The pixel aspect ratio
/// spacingY/spacingX is kept (1 for square pixels, the usual case).
/// Throws RadiographError(InvalidInput) for a marker shorter than 5 pixels or a non-positive
/// length, and RadiographError(AbsurdSpacing) when the result is implausible.
Eigen::Vector2d spacingFromMarker(const CalibrationMarker& marker, double aspectYOverX = 1.0);

/// Calibrates the radiograph in place from the marker (keeping a known pixel aspect ratio) and
/// records SpacingSource::Marker and a note with the old and new spacing.
void calibrateFromMarker(Radiograph& radiograph, const CalibrationMarker& marker);

} // namespace spine::engine
