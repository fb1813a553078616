#include "synthetic_radiograph.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

namespace spine::test {

namespace {

Eigen::Matrix3d rotX(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix();
}
Eigen::Matrix3d rotY(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix();
}

} // namespace

std::vector<std::string> markedLevels() {
    return {"T1",  "T2",  "T3",  "T4", "T5", "T6", "T7", "T8", "T9",
            "T10", "T11", "T12", "L1", "L2", "L3", "L4", "L5"};
}

SpineAnatomy makeScoliotic(const SpineAnatomy& base, const ScoliosisSpec& spec) {
    SpineAnatomy s = base;
    const double yT = base.vertebra("T3").X_WV.translation().y();
    const double yB = base.vertebra("L1").X_WV.translation().y();
    const double yS = (base.vertebra("Sacrum").X_WV * base.vertebra("Sacrum").landmarksLocal.A).y();
    const double Lt = yT - yB, Ll = yB - yS;
    const double Dt = std::tan(spec.thoracicCobbTarget / 2) * Lt / std::numbers::pi;
    const double Dl = std::tan(spec.lumbarCobbTarget / 2) * Ll / std::numbers::pi;
    auto z = [&](double y) {
        if (y <= yT && y >= yB)
            return Dt * std::sin(std::numbers::pi * (yT - y) / Lt);
        if (y < yB && y >= yS)
            return -Dl * std::sin(std::numbers::pi * (yB - y) / Ll);
        return 0.0;
    };
    auto dz = [&](double y) {
        if (y <= yT && y >= yB)
            return -Dt * std::numbers::pi / Lt * std::cos(std::numbers::pi * (yT - y) / Lt);
        if (y < yB && y >= yS)
            return Dl * std::numbers::pi / Ll * std::cos(std::numbers::pi * (yB - y) / Ll);
        return 0.0;
    };
    for (auto& v : s.vertebrae) {
        if (v.region == Region::Sacrum || v.region == Region::Pelvis)
            continue;
        const Eigen::Vector3d c = v.X_WV.translation();
        // Superior axis along the curve's tangent (0, 1, dz/dy): a rotation about X by atan.
        const double tilt = std::atan(dz(c.y()));
        const double axial = spec.maxAxialRotation * z(c.y()) / Dt;
        Eigen::Isometry3d X = v.X_WV;
        X.linear() = rotX(tilt) * v.X_WV.linear() * rotY(axial);
        X.translation() = c + Eigen::Vector3d(0, 0, z(c.y()));
        v.X_WV = X;
    }
    return s;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> trueCorners(const Vertebra& v, bool upper,
                                                        bool coronal) {
    const Endplate& e = upper ? v.upperLocal : v.lowerLocal;
    Eigen::Vector3d dir;
    double half;
    if (coronal) {
        dir = Eigen::Vector3d::UnitZ(); // the template endplates' normals lie in the X-Y plane
        half = 0.5 * (upper ? v.dims.endplateWidthUpper : v.dims.endplateWidthLower);
    } else {
        dir = Eigen::Vector3d(e.normal.y(), -e.normal.x(), 0).normalized();
        half = 0.5 * (upper ? v.dims.endplateDepthUpper : v.dims.endplateDepthLower);
    }
    return {v.X_WV * (e.centre + half * dir), v.X_WV * (e.centre - half * dir)};
}

ViewMarks trueMarks(const SpineAnatomy& spine, const std::vector<std::string>& levels,
                    const RadiographView& view) {
    ViewMarks marks;
    const bool coronal = view.plane == ViewPlane::Coronal;
    for (const auto& name : levels) {
        const Vertebra& v = spine.vertebra(name);
        VertebraMarks m;
        m.level = name;
        const auto [u0, u1] = trueCorners(v, true, coronal);
        const auto [l0, l1] = trueCorners(v, false, coronal);
        m.upper = EndplateLine{view.project(u0), view.project(u1)};
        m.lower = EndplateLine{view.project(l0), view.project(l1)};
        marks.push_back(m);
    }
    return marks;
}

GrayImage renderRadiograph(const SpineAnatomy& spine, const RadiographView& view, int width,
                           int height, unsigned seed, double noiseSigma) {
    constexpr int kSuper = 4;
    cv::Mat big(height * kSuper, width * kSuper, CV_32F, cv::Scalar(0));
    const bool coronal = view.plane == ViewPlane::Coronal;
    for (const auto& v : spine.vertebrae) {
        if (v.region == Region::Sacrum || v.region == Region::Pelvis || v.name == "C1" ||
            v.name == "C2")
            continue;
        const auto [u0, u1] = trueCorners(v, true, coronal);
        const auto [l0, l1] = trueCorners(v, false, coronal);
        // The body's outline: the upper corners, then the lower ones in the opposite order. On
        // the lateral film the lower endplate's corners come posterior first (its normal points
        // down), so the lower pair is ordered to face the upper one: no crossed quadrilateral.
        const bool lowerReversed = (view.project(u0) - view.project(l0)).norm() >
                                   (view.project(u0) - view.project(l1)).norm();
        const Eigen::Vector3d& lowFirst = lowerReversed ? l0 : l1;
        const Eigen::Vector3d& lowSecond = lowerReversed ? l1 : l0;
        std::vector<cv::Point> poly;
        for (const Eigen::Vector3d& p : {u0, u1, lowFirst, lowSecond}) {
            const Eigen::Vector2d q = view.project(p);
            // Small-image pixel centres sit at integers; big pixel K covers (K + 0.5)/4 - 0.5.
            const double bx = kSuper * q.x() + 1.5, by = kSuper * q.y() + 1.5;
            poly.emplace_back(static_cast<int>(std::lround(bx * 16)),
                              static_cast<int>(std::lround(by * 16)));
        }
        const std::vector<std::vector<cv::Point>> polys{poly};
        cv::fillPoly(big, polys, cv::Scalar(1.0), cv::LINE_8, 4);
    }
    cv::Mat small;
    cv::resize(big, small, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    cv::GaussianBlur(small, small, cv::Size(0, 0), 1.0);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseSigma);
    GrayImage im(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double background = 6000.0 + 4000.0 * x / width + 2000.0 * y / height;
            const double value = background + 26000.0 * small.at<float>(y, x) + noise(rng);
            im.at(x, y) = static_cast<float>(std::clamp(std::round(value), 0.0, 65535.0));
        }
    im.pixelSpacingX = view.pixelSpacingX;
    im.pixelSpacingY = view.pixelSpacingY;
    return im;
}

ViewMarks simulateClicks(const ViewMarks& truth, double offsetPx, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> off(-offsetPx, offsetPx);
    ViewMarks clicks = truth;
    auto jitter = [&](Eigen::Vector2d& p) { p += Eigen::Vector2d(off(rng), off(rng)); };
    for (auto& m : clicks) {
        for (auto* line : {&m.upper, &m.lower})
            if (*line) {
                jitter((*line)->p0);
                jitter((*line)->p1);
            }
    }
    return clicks;
}

SyntheticViews makeViews(const SpineAnatomy& spine, double spacing) {
    // Extent of C3..L5 bodies in the world.
    double yMin = 1e9, yMax = -1e9;
    for (const auto& v : spine.vertebrae) {
        if (v.region == Region::Sacrum || v.region == Region::Pelvis)
            continue;
        yMin = std::min(yMin, v.X_WV.translation().y());
        yMax = std::max(yMax, v.X_WV.translation().y());
    }
    const double margin = 0.04;
    SyntheticViews s;
    const int rows = static_cast<int>(std::ceil((yMax - yMin + 2 * margin) / spacing));
    const double rowOfOrigin = (yMax + margin) / spacing; // world Y = 0 lies this far down
    s.ap = RadiographView::coronalAp({0.15 / spacing, rowOfOrigin}, spacing);
    s.apWidth = static_cast<int>(std::ceil(0.30 / spacing));
    s.apHeight = rows;
    // Lateral: X from -0.12 (posterior, left) to +0.18 (anterior, right).
    s.lateral = RadiographView::lateral({0.12 / spacing, rowOfOrigin}, spacing);
    s.latWidth = static_cast<int>(std::ceil(0.30 / spacing));
    s.latHeight = rows;
    return s;
}

} // namespace spine::test
