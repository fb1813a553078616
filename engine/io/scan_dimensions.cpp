#include "engine/io/scan_dimensions.h"

#include <cmath>

namespace spine::engine {

ScanDimensions dimensionsFromScannedLandmarks(const LevelSpec& level,
                                              const ExtractedLandmarks& extracted) {
    ScanDimensions out{level.dims, {}};
    VertebraDimensions& d = out.dims;
    const Landmarks& l = extracted.landmarks;
    auto set = [&](const char* key, double VertebraDimensions::*member, double value) {
        if (!std::isfinite(value) || value == d.*member)
            return;
        out.changes.push_back({key, d.*member, value});
        d.*member = value;
    };
    if (level.region == Region::Sacrum || level.region == Region::Pelvis)
        return out;
    const bool atlas = level.name == "C1";
    if (extracted.found[0] && extracted.found[1]) {
        const double h = l.A.y() - l.B.y();
        const double mean = d.meanBodyHeight();
        if (h > 0 && mean > 0) {
            const double f = h / mean;
            set("body_height_anterior", &VertebraDimensions::bodyHeightAnterior,
                d.bodyHeightAnterior * f);
            set("body_height_posterior", &VertebraDimensions::bodyHeightPosterior,
                d.bodyHeightPosterior * f);
        }
    }
    if (extracted.found[2] && extracted.found[3]) {
        const double span = l.D.z() - l.C.z();
        if (span > 0) {
            set("transverse_process_span", &VertebraDimensions::transverseProcessSpan, span);
            if (!atlas) {
                const double depth = d.meanEndplateDepth();
                const double pedicleEnd = -depth / 2 - d.pedicleLength;
                const double root = d.canalWidth / 2 + d.pedicleWidth / 2;
                const double reach = span / 2 - root;
                const double tpX = 0.5 * (l.C.x() + l.D.x());
                if (reach > 1e-3)
                    set("transverse_process_angle", &VertebraDimensions::transverseProcessAngle,
                        std::atan((pedicleEnd - tpX) / reach));
            }
        }
    }
    if (extracted.found[4] && !atlas) {
        const double depth = d.meanEndplateDepth();
        const double laminaBack = -depth / 2 - d.canalDepth - d.laminaThickness;
        const double dx = laminaBack - l.E.x(), dy = -l.E.y();
        const double length = std::hypot(dx, dy);
        if (length > 1e-3) {
            set("spinous_process_length", &VertebraDimensions::spinousProcessLength, length);
            set("spinous_process_angle", &VertebraDimensions::spinousProcessAngle,
                std::atan2(dy, dx));
        }
    }
    return out;
}

} // namespace spine::engine
