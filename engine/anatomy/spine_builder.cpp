#include "engine/anatomy/spine_builder.h"

#include "engine/anatomy/anatomy_rules.h"

#include "engine/anatomy/measures.h"
#include "engine/document/units.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace spine::engine {

namespace {

using Eigen::Vector3d;

Vector3d sagittalDirection(double tilt) {
    return {std::sin(tilt), std::cos(tilt), 0.0};
}

Eigen::Matrix3d rotationZ(double angle) {
    return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
}

std::string mm(double v) {
    return std::to_string(static_cast<int>(std::lround(v * kMmPerM))) + " mm";
}

void require(bool ok, const std::string& message) {
    if (!ok)
        throw SpecError(message);
}

/// The region whose sagittal curve a disc (named by its upper level) belongs to, or -1.
int curveOfDisc(const std::vector<LevelSpec>& levels, std::size_t upper) {
    const std::string& n = levels[upper].name;
    if (n == "C2" || n == "C3" || n == "C4" || n == "C5" || n == "C6")
        return 0;
    if (levels[upper].region == Region::Thoracic && n != "T12")
        return 1;
    if (n == "T12" || levels[upper].region == Region::Lumbar)
        return 2;
    return -1;
}

/// Is the body of `level` inside curve `c`'s Cobb range?
bool bodyInCurve(const LevelSpec& level, int c) {
    const std::string& n = level.name;
    switch (c) {
    case 0:
        return level.region == Region::Cervical && n != "C1" && n != "C2";
    case 1:
        return level.region == Region::Thoracic;
    case 2:
        return level.region == Region::Lumbar;
    default:
        return false;
    }
}

void validateLevel(const LevelSpec& level) {
    const auto& d = level.dims;
    if (level.region == Region::Sacrum) {
        require(d.endplateWidthUpper > 0 && d.endplateDepthUpper > 0 && d.sacrumLength > 0 &&
                    d.sacrumWidth > d.endplateWidthUpper && d.sacrumThickness > 0,
                "Sacrum: S1 endplate, length, width (wider than S1) and thickness must be "
                "positive");
        return;
    }
    if (level.region == Region::Pelvis) {
        require(d.pelvicRadius > 0.04 && d.pelvicRadius < 0.25,
                "Pelvis: pelvic radius " + mm(d.pelvicRadius) + " is outside 40-250 mm");
        require(d.hipWidth > 0 && d.iliacCrestWidth > d.hipWidth && d.pelvisHeight > 0 &&
                    d.pelvisDepth > 0,
                "Pelvis: hip width, crest width (wider than the hips), height and depth must be "
                "positive");
        return;
    }
    for (const auto& p : dimensionParameters()) {
        double v = d.*(p.member);
        if (p.unit == DimensionUnit::Length)
            require(v > 0 && v < 0.2, level.name + ": " + std::string(p.label) + " = " + mm(v) +
                                          " is impossible (must lie in 0-200 mm)");
        else
            require(std::abs(v) < 85 * kRadPerDeg,
                    level.name + ": " + std::string(p.label) + " must lie within +/-85 degrees");
    }
    require(d.canalWidth < d.transverseProcessSpan,
            level.name + ": the spinal canal (" + mm(d.canalWidth) +
                ") must be narrower than the transverse process span (" +
                mm(d.transverseProcessSpan) + ")");
    require(std::abs(bodyWedge(d)) < 30 * kRadPerDeg,
            level.name + ": anterior and posterior body heights differ too much for the depth");
}

Landmarks vertebraLandmarks(const LevelSpec& level) {
    const auto& d = level.dims;
    const double h = d.meanBodyHeight();
    const double depth = d.meanEndplateDepth();
    Landmarks l;
    l.A = {0, h / 2, 0};
    l.B = {0, -h / 2, 0};
    if (level.name == "C1") {
        // The atlas frame sits over the dens; its ring reaches forward to the anterior arch
        // (a quarter of the ring depth ahead) and back to the posterior tubercle.
        const double front = 0.25 * depth;
        const double tpX = front - 0.35 * depth;
        l.C = {tpX, 0, -d.transverseProcessSpan / 2};
        l.D = {tpX, 0, d.transverseProcessSpan / 2};
        const double back = front - depth;
        l.E = {back - d.spinousProcessLength * std::cos(d.spinousProcessAngle),
               -d.spinousProcessLength * std::sin(d.spinousProcessAngle), 0};
        return l;
    }
    const double posteriorWall = -depth / 2;
    const double pedicleEnd = posteriorWall - d.pedicleLength;
    const double laminaBack = posteriorWall - d.canalDepth - d.laminaThickness;
    const double root = d.canalWidth / 2 + d.pedicleWidth / 2;
    const double reach = d.transverseProcessSpan / 2 - root;
    const double tpY = level.region == Region::Cervical ? 0.0 : 0.2 * h;
    const double tpX = pedicleEnd - reach * std::tan(d.transverseProcessAngle);
    l.C = {tpX, tpY, -d.transverseProcessSpan / 2};
    l.D = {tpX, tpY, d.transverseProcessSpan / 2};
    l.E = {laminaBack - d.spinousProcessLength * std::cos(d.spinousProcessAngle),
           -d.spinousProcessLength * std::sin(d.spinousProcessAngle), 0};
    return l;
}

/// Sacrum landmarks in its frame (origin at the sacral centroid, Y along the S1 endplate normal):
/// A the S1 endplate centre, B the apex, C/D the lateral tips of the alae, E the median crest.
Landmarks sacrumLandmarks(const VertebraDimensions& d) {
    const double L = d.sacrumLength;
    const double T = d.sacrumThickness;
    Landmarks l;
    l.A = {0, 0.4 * L, 0};
    l.B = {-0.45 * T, -0.6 * L, 0};
    l.C = {-0.35 * T, 0.3 * L, -d.sacrumWidth / 2};
    l.D = {-0.35 * T, 0.3 * L, d.sacrumWidth / 2};
    l.E = {-0.5 * d.endplateDepthUpper - 0.6 * T, 0.15 * L, 0};
    return l;
}

/// Pelvis landmarks in the pelvis frame (origin at the hip-axis centre, anterior pelvic plane
/// vertical): A the S1 endplate centre, B the pubic symphysis, C/D the left/right anterior superior
/// iliac spines, E the midpoint of the posterior superior iliac spines.
Landmarks pelvisLandmarks(const VertebraDimensions& d) {
    const double r = d.pelvicRadius;
    const Vector3d s1 = rotationZ(kReferencePelvicTilt) * Vector3d(0, r, 0);
    const double asisX = 0.25 * d.pelvisDepth;
    Landmarks l;
    l.A = s1;
    l.B = {asisX, -0.22 * d.pelvisHeight, 0};
    l.C = {asisX, 0.38 * d.pelvisHeight, -0.42 * d.iliacCrestWidth};
    l.D = {asisX, 0.38 * d.pelvisHeight, 0.42 * d.iliacCrestWidth};
    l.E = {asisX - d.pelvisDepth, 0.38 * d.pelvisHeight, 0};
    return l;
}

} // namespace

double sagittalTilt(const Vector3d& superiorDirection) {
    return std::atan2(superiorDirection.x(), superiorDirection.y());
}

double bodyWedge(const VertebraDimensions& dims) {
    const double depth = dims.meanEndplateDepth();
    if (!(depth > 0))
        return 0.0;
    return std::atan2(dims.bodyHeightPosterior - dims.bodyHeightAnterior, depth);
}

namespace {

/// The curve targets the assembler realises: sagittal kyphosis per region (cervical, thoracic,
/// lumbar; kyphosis positive) and each coronal curve's Cobb magnitude.
struct CurveTargets {
    std::array<double, 3> sagittal{};
    std::vector<double> coronal;
};

Eigen::Matrix3d rotationX(double angle) {
    return Eigen::AngleAxisd(angle, Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotationY(double angle) {
    return Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
}

/// Twist of a rotation about its own Y axis (swing-twist decomposition R = S * Ry(twist)).
double twistAboutY(const Eigen::Matrix3d& R) {
    const Eigen::Quaterniond q(R);
    return 2.0 * std::atan2(q.y(), q.w());
}

/// Coronal tilt of a superior-facing direction: from +Y towards +Z (the patient's right).
double coronalTilt(const Vector3d& d) {
    return std::atan2(d.z(), d.y());
}

/// Per-level coronal shape of the requested curves: disc and body coronal wedges (rad, positive
/// tilting the column above towards +Z) and absolute axial rotations (rad, about the body axis).
struct CoronalShape {
    std::vector<double> discWedge; ///< disc below level i
    std::vector<double> bodyWedge;
    std::vector<double> twist;
};

CoronalShape coronalShape(const SpineSpec& spec, const std::vector<double>& cobb) {
    const std::size_t n = spec.levels.size();
    CoronalShape shape{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                       std::vector<double>(n, 0.0)};
    for (std::size_t c = 0; c < spec.coronalCurves.size(); ++c) {
        const CoronalCurve& curve = spec.coronalCurves[c];
        const double u = spec.indexOf(curve.upperEnd);
        const double a = spec.indexOf(curve.apex);
        const double l = spec.indexOf(curve.lowerEnd);
        // Going up from the lower end vertebra a convex-right curve tilts the column to the left.
        const double sign = curve.convexity == CurveSide::Right ? -1.0 : 1.0;
        auto weight = [&](double p) {
            const double reach = (p <= a ? a - u : l - a) + 0.5;
            return std::max(0.0, 1.0 - std::abs(p - a) / reach);
        };
        double discWeights = 0;
        double bodyWeights = 0;
        for (std::size_t i = static_cast<std::size_t>(u); i < static_cast<std::size_t>(l); ++i)
            discWeights += weight(static_cast<double>(i) + 0.5);
        for (std::size_t i = static_cast<std::size_t>(u); i <= static_cast<std::size_t>(l); ++i)
            bodyWeights += weight(static_cast<double>(i));
        const double bodyPart = curve.bodyWedgeShare * cobb[c];
        const double discPart = cobb[c] - bodyPart;
        for (std::size_t i = static_cast<std::size_t>(u); i <= static_cast<std::size_t>(l); ++i) {
            const double p = static_cast<double>(i);
            if (i < static_cast<std::size_t>(l))
                shape.discWedge[i] += sign * discPart * weight(p + 0.5) / discWeights;
            shape.bodyWedge[i] += sign * bodyPart * weight(p) / bodyWeights;
            // Axial rotation towards the convexity, largest at the apex, none at the end vertebrae.
            const double span = p <= a ? a - u : l - a;
            const double profile = span > 0 ? std::cos(0.5 * std::numbers::pi * (p - a) / span) : 1;
            // Ry(-angle) turns the body (+X) towards +Z.
            shape.twist[i] += (curve.convexity == CurveSide::Right ? -1.0 : 1.0) *
                              curve.apicalRotation * std::max(0.0, profile);
        }
    }
    return shape;
}

void validateCurves(const SpineSpec& spec) {
    std::vector<std::pair<int, int>> ranges;
    for (const CoronalCurve& c : spec.coronalCurves) {
        const std::string label = "coronal curve " + c.upperEnd + "-" + c.lowerEnd;
        const int u = spec.indexOf(c.upperEnd);
        const int a = spec.indexOf(c.apex);
        const int l = spec.indexOf(c.lowerEnd);
        const int c2 = spec.indexOf("C2");
        const int l5 = spec.indexOf("L5");
        require(u >= c2 && u <= l5 && l >= c2 && l <= l5 && a >= 0,
                label + ": end vertebrae and apex must be levels C2..L5");
        require(u < a && a < l,
                label + ": the apex " + c.apex + " must lie between the end vertebrae");
        require(c.cobb > 0 && c.cobb <= kMaxCurveCobbDeg * kRadPerDeg,
                label + ": the Cobb angle must be more than 0 and at most 100 degrees");
        require(c.apicalRotation >= 0 && c.apicalRotation <= kMaxApicalRotationDeg * kRadPerDeg,
                label + ": apical rotation must lie between 0 and 45 degrees");
        require(c.bodyWedgeShare >= 0 && c.bodyWedgeShare < 1,
                label + ": the body wedging share must lie in [0, 1)");
        for (const auto& [ou, ol] : ranges)
            require(l <= ou || u >= ol, label + " overlaps another curve (they may share only an "
                                                "end vertebra)");
        ranges.emplace_back(u, l);
    }
}

SpineAnatomy assemble(const SpineSpec& spec, const CurveTargets& targets) {
    const std::size_t n = spec.levels.size();
    const std::size_t iSacrum = n - 2;
    const std::size_t iPelvis = n - 1;
    const SagittalProfile& sag = spec.sagittal;

    // Sagittal disc wedges (kyphotic positive): each curve's target minus its body wedges.
    double bodySum[3] = {0, 0, 0};
    double shareSum[3] = {0, 0, 0};
    for (std::size_t i = 0; i < iSacrum; ++i) {
        for (int c = 0; c < 3; ++c)
            if (bodyInCurve(spec.levels[i], c))
                bodySum[c] += bodyWedge(spec.levels[i].dims);
        int c = curveOfDisc(spec.levels, i);
        if (c >= 0)
            shareSum[c] += spec.levels[i].discShareBelow;
    }
    std::vector<double> discWedge(n, 0.0);
    for (std::size_t i = 0; i < iSacrum; ++i) {
        int c = curveOfDisc(spec.levels, i);
        if (c >= 0)
            discWedge[i] = spec.levels[i].discShareBelow / shareSum[c] *
                           (targets.sagittal[static_cast<std::size_t>(c)] - bodySum[c]);
    }
    const CoronalShape coronal = coronalShape(spec, targets.coronal);

    for (std::size_t i = 0; i < iSacrum; ++i) {
        const double h = spec.levels[i].discHeightBelow;
        const auto& up = spec.levels[i].dims;
        const auto& lo = spec.levels[i + 1].dims;
        const double depth = 0.5 * (up.endplateDepthLower + lo.endplateDepthUpper);
        const double width = 0.5 * (up.endplateWidthLower + lo.endplateWidthUpper);
        // A disc may not close up at any edge: the wedges' closure at the rim stays below its
        // height.
        const double closure = std::abs(std::tan(discWedge[i])) * depth / 2 +
                               std::abs(std::tan(coronal.discWedge[i])) * width / 2;
        require(
            closure < 0.95 * h,
            "the " + discName(spec.levels[i].name, spec.levels[i + 1].name) +
                " disc cannot take a " +
                std::to_string(static_cast<int>(std::lround(discWedge[i] / kRadPerDeg))) +
                " degree sagittal and " +
                std::to_string(static_cast<int>(std::lround(coronal.discWedge[i] / kRadPerDeg))) +
                " degree coronal wedge with a height of " + mm(h) + ": reduce the curve");
    }

    SpineAnatomy spine;
    spine.subject = spec.subject;
    spine.vertebrae.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vertebra& v = spine.vertebrae[i];
        v.name = spec.levels[i].name;
        v.region = spec.levels[i].region;
        v.dims = spec.levels[i].dims;
        v.mass = spec.levels[i].mass;
        v.inertia = spec.levels[i].inertia;
    }

    // Pelvis: frame at the hip-axis centre, rotated back by the tilt beyond the reference.
    Vertebra& pelvis = spine.vertebrae[iPelvis];
    pelvis.landmarksLocal = pelvisLandmarks(pelvis.dims);
    pelvis.X_WV = Eigen::Isometry3d::Identity();
    pelvis.X_WV.linear() = rotationZ(sag.pelvicTilt - kReferencePelvicTilt);
    // S1 endplate centre in the world: at the pelvic tilt behind the vertical through the hips.
    const Vector3d s1Centre = rotationZ(sag.pelvicTilt) * Vector3d(0, pelvis.dims.pelvicRadius, 0);
    const double s1Tilt = sag.sacralSlope();
    pelvis.upperLocal = {pelvis.landmarksLocal.A,
                         pelvis.X_WV.linear().transpose() * sagittalDirection(s1Tilt)};
    pelvis.lowerLocal = {pelvis.landmarksLocal.B, -Vector3d::UnitY()};

    // Sacrum: Y along the S1 endplate normal, A on the S1 endplate centre.
    Vertebra& sacrum = spine.vertebrae[iSacrum];
    sacrum.landmarksLocal = sacrumLandmarks(sacrum.dims);
    sacrum.X_WV = Eigen::Isometry3d::Identity();
    sacrum.X_WV.linear() = rotationZ(-s1Tilt);
    sacrum.X_WV.translation() = s1Centre - sacrum.X_WV.linear() * sacrum.landmarksLocal.A;
    sacrum.upperLocal = {sacrum.landmarksLocal.A, Vector3d::UnitY()};
    sacrum.lowerLocal = {sacrum.landmarksLocal.B, -Vector3d::UnitY()};

    // Stack discs and bodies from L5 up to C1. `below` is the centre and `frameBelow` the frame
    // (Y = superior normal) of the endplate under the current disc; disc wedges act in that frame.
    Vector3d below = s1Centre;
    Eigen::Matrix3d frameBelow = sacrum.X_WV.linear();
    for (std::size_t k = iSacrum; k-- > 0;) {
        const LevelSpec& level = spec.levels[k];
        Vertebra& v = spine.vertebrae[k];
        const double discH = level.discHeightBelow;
        const Eigen::Matrix3d halfDisc =
            rotationZ(-discWedge[k] / 2) * rotationX(coronal.discWedge[k] / 2);
        const Vector3d lowerCentre = below + discH * (frameBelow * halfDisc).col(1);
        const Eigen::Matrix3d lowerFrame = frameBelow * halfDisc * halfDisc;
        const Eigen::Matrix3d halfBody =
            rotationZ(-bodyWedge(level.dims) / 2) * rotationX(coronal.bodyWedge[k] / 2);
        const Eigen::Matrix3d axisFrame = lowerFrame * halfBody;
        // The vertebra's orientation: the swing of its axis, then its own axial rotation.
        const Eigen::Matrix3d R = axisFrame * rotationY(coronal.twist[k] - twistAboutY(axisFrame));
        const double h = level.dims.meanBodyHeight();
        v.X_WV = Eigen::Isometry3d::Identity();
        v.X_WV.linear() = R;
        v.X_WV.translation() = lowerCentre + (h / 2) * R.col(1);
        v.landmarksLocal = vertebraLandmarks(level);
        v.upperLocal = {v.landmarksLocal.A, halfBody * Vector3d::UnitY()};
        v.lowerLocal = {v.landmarksLocal.B, -(halfBody.transpose() * Vector3d::UnitY())};
        below = v.X_WV * v.landmarksLocal.A;
        frameBelow = R * halfBody;
    }

    for (std::size_t i = 0; i < iSacrum; ++i) {
        Disc d;
        d.name = discName(spec.levels[i].name, spec.levels[i + 1].name);
        d.upper = static_cast<int>(i);
        d.lower = static_cast<int>(i + 1);
        d.height = spec.levels[i].discHeightBelow;
        d.width = 0.5 * (spec.levels[i].dims.endplateWidthLower +
                         spec.levels[i + 1].dims.endplateWidthUpper);
        d.depth = 0.5 * (spec.levels[i].dims.endplateDepthLower +
                         spec.levels[i + 1].dims.endplateDepthUpper);
        d.isJoint = spec.levels[i].name == "C1";
        spine.discs.push_back(d);
    }
    return spine;
}

/// Signed coronal Cobb of a requested curve in a built spine: upper endplate of the upper end
/// vertebra to the lower endplate of the lower end vertebra, positive for a convex-left curve.
double signedCoronalCobb(const SpineAnatomy& spine, const CoronalCurve& curve) {
    const Vector3d upper = spine.vertebra(curve.upperEnd).upperWorld().normal;
    const Vector3d lower = -spine.vertebra(curve.lowerEnd).lowerWorld().normal;
    return coronalTilt(upper) - coronalTilt(lower);
}

} // namespace

SpineAnatomy buildSpine(const SpineSpec& spec) {
    const auto& names = templateLevelNames();
    require(spec.levels.size() == names.size(),
            "the spine spec must hold the " + std::to_string(names.size()) + " levels C1..Pelvis");
    for (std::size_t i = 0; i < names.size(); ++i) {
        require(spec.levels[i].name == names[i], "level " + std::to_string(i) + " must be " +
                                                     names[i] + ", not " + spec.levels[i].name);
        validateLevel(spec.levels[i]);
        require(spec.levels[i].mass > 0, spec.levels[i].name + ": mass must be positive");
    }
    const SagittalProfile& sag = spec.sagittal;
    require(sag.pelvicIncidence >= kMinPelvicIncidenceDeg * kRadPerDeg &&
                sag.pelvicIncidence <= kMaxPelvicIncidenceDeg * kRadPerDeg,
            "pelvic incidence must lie between 20 and 90 degrees");
    require(sag.sacralSlope() > 0 && sag.sacralSlope() <= kMaxSacralSlopeDeg * kRadPerDeg,
            "sacral slope (pelvic incidence minus pelvic tilt) must be more than 0 and at most 70 "
            "degrees");
    require(std::abs(sag.cervicalLordosis) <= kMaxCervicalLordosisDeg * kRadPerDeg &&
                std::abs(sag.thoracicKyphosis) <= kMaxThoracolumbarCurveDeg * kRadPerDeg &&
                std::abs(sag.lumbarLordosis) <= kMaxThoracolumbarCurveDeg * kRadPerDeg,
            "sagittal curves must lie within +/-80 (cervical) and +/-120 (thoracic, lumbar) "
            "degrees");
    {
        double shareSum[3] = {0, 0, 0};
        for (std::size_t i = 0; i + 2 < spec.levels.size(); ++i) {
            int c = curveOfDisc(spec.levels, i);
            if (c >= 0)
                shareSum[c] += spec.levels[i].discShareBelow;
        }
        const char* curveNames[3] = {"cervical (C2-C3..C6-C7)", "thoracic (T1-T2..T11-T12)",
                                     "lumbar (T12-L1..L5-S1)"};
        for (int c = 0; c < 3; ++c)
            require(std::abs(shareSum[c] - 1.0) < 0.02,
                    std::string("the sagittal shares of the ") + curveNames[c] +
                        " discs must add up to 1, not " + std::to_string(shareSum[c]));
    }
    validateCurves(spec);

    // The requested angles are clinical measures of the finished spine; with coronal curves and
    // axial rotations the regions interact (a rotated wedge projects into the other plane), so the
    // targets are corrected until the built spine measures what was asked (fixed-point iteration).
    const CurveTargets requested{{-sag.cervicalLordosis, sag.thoracicKyphosis, -sag.lumbarLordosis},
                                 [&] {
                                     std::vector<double> c;
                                     for (const auto& curve : spec.coronalCurves)
                                         c.push_back(curve.cobb);
                                     return c;
                                 }()};
    // Newton's method on the residual (measured - requested), with a finite-difference Jacobian:
    // the map is smooth and nearly the identity, but large curves couple the planes strongly.
    const std::size_t nc = spec.coronalCurves.size();
    const std::size_t dim = 3 + nc;
    auto pack = [&](const CurveTargets& t) {
        Eigen::VectorXd x(static_cast<Eigen::Index>(dim));
        for (std::size_t r = 0; r < 3; ++r)
            x[static_cast<Eigen::Index>(r)] = t.sagittal[r];
        for (std::size_t c = 0; c < nc; ++c)
            x[static_cast<Eigen::Index>(3 + c)] = t.coronal[c];
        return x;
    };
    auto unpack = [&](const Eigen::VectorXd& x) {
        CurveTargets t;
        for (std::size_t r = 0; r < 3; ++r)
            t.sagittal[r] = x[static_cast<Eigen::Index>(r)];
        for (std::size_t c = 0; c < nc; ++c)
            t.coronal.push_back(x[static_cast<Eigen::Index>(3 + c)]);
        return t;
    };
    auto measure = [&](const SpineAnatomy& spine) {
        const SagittalMeasures m = measureSagittal(spine);
        Eigen::VectorXd y(static_cast<Eigen::Index>(dim));
        y[0] = -m.cervicalLordosis;
        y[1] = m.thoracicKyphosis;
        y[2] = -m.lumbarLordosis;
        for (std::size_t c = 0; c < nc; ++c) {
            const CoronalCurve& curve = spec.coronalCurves[c];
            const double sign = curve.convexity == CurveSide::Right ? -1.0 : 1.0;
            y[static_cast<Eigen::Index>(3 + c)] = sign * signedCoronalCobb(spine, curve);
        }
        return y;
    };
    const Eigen::VectorXd wanted = pack(requested);
    Eigen::VectorXd x = wanted;
    constexpr int kMaxIterations = 30;
    constexpr double kTolerance = 1e-4 * kRadPerDeg;
    constexpr double kStep = 1e-6;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        SpineAnatomy spine = assemble(spec, unpack(x));
        const Eigen::VectorXd residual = measure(spine) - wanted;
        if (residual.cwiseAbs().maxCoeff() < kTolerance)
            return spine;
        if (nc == 0 && iteration == 0) {
            // Without coronal curves the regions do not interact: one correction is exact.
            x -= residual;
            continue;
        }
        Eigen::MatrixXd J(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(dim));
        for (std::size_t k = 0; k < dim; ++k) {
            Eigen::VectorXd xk = x;
            xk[static_cast<Eigen::Index>(k)] += kStep;
            J.col(static_cast<Eigen::Index>(k)) =
                (measure(assemble(spec, unpack(xk))) - wanted - residual) / kStep;
        }
        const Eigen::VectorXd step = J.fullPivLu().solve(-residual);
        // Keep each step moderate so a wedge never jumps past what the discs can take.
        const double largest = step.cwiseAbs().maxCoeff();
        x += largest > 10 * kRadPerDeg ? Eigen::VectorXd(step * (10 * kRadPerDeg / largest)) : step;
    }
    throw SpecError("the requested curves cannot be reproduced together (the sagittal and coronal "
                    "targets did not converge): reduce the curves or the apical rotations");
}

} // namespace spine::engine
