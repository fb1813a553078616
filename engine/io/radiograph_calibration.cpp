#include "engine/io/radiograph_calibration.h"

#include "engine/document/units.h"
#include "engine/io/radiograph_error.h"

#include <cmath>
#include <cstdio>

namespace spine::engine {

namespace {

std::string mmText(double metres) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g mm", metres * kMmPerM);
    return buf;
}

} // namespace

bool isPlausiblePixelSpacing(double spacingX, double spacingY) {
    auto ok = [](double s) {
        return std::isfinite(s) && s >= kMinPixelSpacing && s <= kMaxPixelSpacing;
    };
    if (!ok(spacingX) || !ok(spacingY))
        return false;
    const double ratio = spacingY / spacingX;
    return ratio >= 0.2 && ratio <= 5.0;
}

void requirePlausiblePixelSpacing(double spacingX, double spacingY, const std::string& what) {
    if (!isPlausiblePixelSpacing(spacingX, spacingY))
        throw RadiographError(RadiographError::Reason::AbsurdSpacing,
                              what + ": pixel spacing " + mmText(spacingX) + " x " +
                                  mmText(spacingY) +
                                  " is not a radiograph's (expected 0.01 to 5 mm per pixel)");
}

Eigen::Vector2d spacingFromMarker(const CalibrationMarker& marker, double aspectYOverX) {
    const Eigen::Vector2d d = marker.p1 - marker.p0;
    if (!(marker.length > 0) || !std::isfinite(marker.length))
        throw RadiographError(RadiographError::Reason::InvalidInput,
                              "calibration marker: the known length must be positive");
    if (!(aspectYOverX > 0) || !std::isfinite(aspectYOverX))
        throw RadiographError(RadiographError::Reason::InvalidInput,
                              "calibration marker: the pixel aspect ratio must be positive");
    // Physical length = sx * sqrt(dx^2 + (aspect dy)^2).
    const double effectivePixels = std::hypot(d.x(), aspectYOverX * d.y());
    if (!(d.norm() >= 5.0))
        throw RadiographError(RadiographError::Reason::InvalidInput,
                              "calibration marker: the two points must be at least 5 pixels "
                              "apart (draw the marker along its whole known length)");
    const double sx = marker.length / effectivePixels;
    const Eigen::Vector2d spacing(sx, aspectYOverX * sx);
    requirePlausiblePixelSpacing(spacing.x(), spacing.y(), "calibration marker");
    return spacing;
}

void calibrateFromMarker(Radiograph& radiograph, const CalibrationMarker& marker) {
    GrayImage& im = radiograph.image;
    const double aspect = im.isCalibrated() ? im.pixelSpacingY / im.pixelSpacingX : 1.0;
    const Eigen::Vector2d s = spacingFromMarker(marker, aspect);
    std::string note = "calibrated from a " + mmText(marker.length) + " marker: " + mmText(s.x()) +
                       " x " + mmText(s.y()) + " per pixel";
    if (im.isCalibrated())
        note += " (was " + mmText(im.pixelSpacingX) + " x " + mmText(im.pixelSpacingY) + ")";
    im.pixelSpacingX = s.x();
    im.pixelSpacingY = s.y();
    radiograph.spacingSource = SpacingSource::Marker;
    radiograph.notes.push_back(note);
}

} // namespace spine::engine
