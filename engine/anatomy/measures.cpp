#include "engine/anatomy/measures.h"

#include "engine/anatomy/spine_builder.h"
#include "engine/document/units.h"

#include <cmath>
#include <numbers>

namespace spine::engine {

namespace {

/// Superior-facing normal of an endplate in the world.
Eigen::Vector3d superiorNormal(const Vertebra& v, EndplateSide side) {
    return side == EndplateSide::Upper ? v.upperWorld().normal
                                       : Eigen::Vector3d(-v.lowerWorld().normal);
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

} // namespace

double sagittalCobb(const SpineAnatomy& spine, std::string_view upper, EndplateSide upperSide,
                    std::string_view lower, EndplateSide lowerSide) {
    const double a = sagittalTilt(superiorNormal(spine.vertebra(upper), upperSide));
    const double b = sagittalTilt(superiorNormal(spine.vertebra(lower), lowerSide));
    return a - b;
}

SagittalMeasures measureSagittal(const SpineAnatomy& spine) {
    SagittalMeasures m;
    m.cervicalLordosis = -sagittalCobb(spine, "C2", EndplateSide::Lower, "C7", EndplateSide::Lower);
    m.thoracicKyphosis = sagittalCobb(spine, "T1", EndplateSide::Upper, "T12", EndplateSide::Lower);
    m.lumbarLordosis =
        -sagittalCobb(spine, "T12", EndplateSide::Lower, "Sacrum", EndplateSide::Upper);

    const Vertebra& sacrum = spine.vertebra("Sacrum");
    const Vertebra& pelvis = spine.vertebra("Pelvis");
    const Endplate s1 = sacrum.upperWorld();
    m.sacralSlope = sagittalTilt(s1.normal);
    const Eigen::Vector3d hip = pelvis.X_WV.translation();
    const Eigen::Vector3d toS1 = s1.centre - hip;
    m.pelvicTilt = std::atan2(-toS1.x(), toS1.y());
    m.pelvicIncidence = angleBetween(-s1.normal, -toS1);

    // Posterior-superior corner of S1: from the endplate centre, half the depth posteriorly along
    // the endplate.
    const Eigen::Vector3d posteriorInPlane =
        sacrum.X_WV.linear() * Eigen::Vector3d(-sacrum.dims.endplateDepthUpper / 2, 0, 0);
    const Eigen::Vector3d corner = s1.centre + posteriorInPlane;
    m.sagittalVerticalAxis = spine.vertebra("C7").X_WV.translation().x() - corner.x();
    return m;
}

} // namespace spine::engine

namespace spine::engine {

namespace {

double coronalTiltOf(const Eigen::Vector3d& d) {
    return std::atan2(d.z(), d.y());
}

/// Index range [first, last] of the vertebrae curves are measured on: C2..L5.
std::pair<int, int> measuredRange(const SpineAnatomy& spine) {
    return {spine.indexOf("C2"), spine.indexOf("L5")};
}

} // namespace

double coronalCobb(const SpineAnatomy& spine, std::string_view upper, EndplateSide upperSide,
                   std::string_view lower, EndplateSide lowerSide) {
    return coronalTiltOf(superiorNormal(spine.vertebra(upper), upperSide)) -
           coronalTiltOf(superiorNormal(spine.vertebra(lower), lowerSide));
}

double axialRotation(const Vertebra& vertebra) {
    const Eigen::Quaterniond q(vertebra.X_WV.linear());
    double twist = 2.0 * std::atan2(q.y(), q.w());
    if (twist > std::numbers::pi)
        twist -= 2 * std::numbers::pi;
    if (twist < -std::numbers::pi)
        twist += 2 * std::numbers::pi;
    return -twist; // Ry(-a) turns +X (anterior) towards +Z (right)
}

std::vector<CoronalCurveMeasure> measureCoronalCurves(const SpineAnatomy& spine,
                                                      double minimumCobb) {
    const auto [first, last] = measuredRange(spine);
    // The endplates from the top down: upper of C2, lower of C2, upper of C3, ... (superior-facing
    // normals' coronal tilts). A curve runs between two turning points of this sequence, and its
    // Cobb angle is the angle between those most tilted endplates.
    std::vector<double> tilt;
    for (int i = first; i <= last; ++i) {
        const Vertebra& v = spine.vertebrae[static_cast<std::size_t>(i)];
        tilt.push_back(coronalTiltOf(superiorNormal(v, EndplateSide::Upper)));
        tilt.push_back(coronalTiltOf(superiorNormal(v, EndplateSide::Lower)));
    }
    const int n = static_cast<int>(tilt.size());
    // Turning points of the vertebral tilt (zig-zag with a hysteresis of the minimum Cobb angle).
    // Each keeps its plateau [from, to]: vertebrae within half a degree of the extreme. Beyond a
    // curve's end the column's tilt is not perfectly constant (a coronally tilted column with
    // sagittal curves projects a slow drift of a few tenths of a degree), so as a clinician does,
    // the end vertebra is the most tilted one next to the curve within that tolerance.
    struct Turn {
        int from, to;
    };
    constexpr double kPlateau = 0.5 * kRadPerDeg;
    std::vector<Turn> turns;
    // A running extreme with its plateau; `sign` +1 tracks a maximum, -1 a minimum.
    struct Tracker {
        int sign;
        int extreme;
        Turn plateau;
        void update(const std::vector<double>& t, int i) {
            const double e = t[static_cast<std::size_t>(extreme)];
            const double v = t[static_cast<std::size_t>(i)];
            if (sign * (v - e) > kPlateau) {
                extreme = i;
                plateau = {i, i};
            } else if (std::abs(v - e) <= kPlateau) {
                plateau.to = i;
            }
        }
    };
    Tracker maximum{+1, 0, {0, 0}};
    Tracker minimum{-1, 0, {0, 0}};
    Tracker* active = nullptr; // the extreme being looked for once the first turn is known
    for (int i = 1; i < n; ++i) {
        const double t = tilt[static_cast<std::size_t>(i)];
        if (!active) {
            maximum.update(tilt, i);
            minimum.update(tilt, i);
            if (t - tilt[static_cast<std::size_t>(minimum.extreme)] >= minimumCobb / 2) {
                turns.push_back(minimum.plateau); // rose from a minimum: look for a maximum
                maximum = {+1, i, {i, i}};
                active = &maximum;
            } else if (tilt[static_cast<std::size_t>(maximum.extreme)] - t >= minimumCobb / 2) {
                turns.push_back(maximum.plateau);
                minimum = {-1, i, {i, i}};
                active = &minimum;
            }
            continue;
        }
        const double e = tilt[static_cast<std::size_t>(active->extreme)];
        if (active->sign * (e - t) >= minimumCobb / 2) {
            turns.push_back(active->plateau);
            Tracker* next = active == &maximum ? &minimum : &maximum;
            *next = {-active->sign, i, {i, i}};
            active = next;
        } else {
            active->update(tilt, i);
        }
    }
    if (active)
        turns.push_back(active->plateau);

    std::vector<CoronalCurveMeasure> curves;
    for (std::size_t k = 0; k + 1 < turns.size(); ++k) {
        // Ends next to the curve: the top turn's lowest plateau vertebra, the bottom turn's
        // highest.
        // Ends next to the curve: the top turn's lowest plateau vertebra, the bottom turn's
        // highest.
        int a = turns[k].to / 2; // vertebra of the endplate
        int b = turns[k + 1].from / 2;
        // Beyond a curve's end the column's coronal tilt still drifts slowly (a coronally tilted
        // column with sagittal curves projects a few tenths of a degree per level), so the turning
        // point may lie a few levels out. Walk each end in towards the apex while the next
        // vertebra is tilted by less than a quarter degree more: the end vertebra is the last one
        // tilted into the curve.
        constexpr double kStep = 0.25 * kRadPerDeg;
        auto up = [&](int i) { return tilt[static_cast<std::size_t>(2 * i)]; };
        auto down = [&](int i) { return tilt[static_cast<std::size_t>(2 * i + 1)]; };
        while (a + 2 < b && std::abs(up(a + 1) - up(a)) < kStep)
            ++a;
        while (b - 2 > a && std::abs(down(b - 1) - down(b)) < kStep)
            --b;
        if (b <= a + 1)
            continue;
        const double signedCobb = up(a) - down(b);
        if (std::abs(signedCobb) < minimumCobb)
            continue;
        const Vertebra& top = spine.vertebrae[static_cast<std::size_t>(first + a)];
        const Vertebra& bottom = spine.vertebrae[static_cast<std::size_t>(first + b)];
        const Eigen::Vector2d p0(top.X_WV.translation().y(), top.X_WV.translation().z());
        const Eigen::Vector2d p1(bottom.X_WV.translation().y(), bottom.X_WV.translation().z());
        const Eigen::Vector2d axis = (p0 - p1).normalized();
        int apex = a + 1;
        double farthest = -1;
        for (int i = a + 1; i < b; ++i) {
            const Vertebra& v = spine.vertebrae[static_cast<std::size_t>(first + i)];
            const Eigen::Vector2d p(v.X_WV.translation().y(), v.X_WV.translation().z());
            const Eigen::Vector2d d = p - p1;
            const double dist = std::abs(d.x() * axis.y() - d.y() * axis.x());
            if (dist > farthest) {
                farthest = dist;
                apex = i;
            }
        }
        CoronalCurveMeasure m;
        m.upperEnd = top.name;
        m.lowerEnd = bottom.name;
        m.apex = spine.vertebrae[static_cast<std::size_t>(first + apex)].name;
        m.cobb = std::abs(signedCobb);
        m.convexity = signedCobb < 0 ? CurveSide::Right : CurveSide::Left;
        const double rotation = axialRotation(spine.vertebra(m.apex));
        m.apicalRotation = m.convexity == CurveSide::Right ? rotation : -rotation;
        for (int i = a; i <= b; ++i) {
            const Vertebra& v = spine.vertebrae[static_cast<std::size_t>(first + i)];
            const double r = m.convexity == CurveSide::Right ? axialRotation(v) : -axialRotation(v);
            if (m.mostRotated.empty() || std::abs(r) > std::abs(m.maxRotation)) {
                m.mostRotated = v.name;
                m.maxRotation = r;
            }
        }
        curves.push_back(m);
    }
    return curves;
}

std::string LenkeClassification::label() const {
    if (!defined)
        return "";
    return std::to_string(curveType) + lumbarModifier + sagittalModifier;
}

LenkeClassification classifyLenke(const SpineAnatomy& spine,
                                  const std::vector<CoronalCurveMeasure>& curves,
                                  const BendingCobbs& bending) {
    LenkeClassification result;
    auto index = [&](const std::string& name) { return spine.indexOf(name); };
    const int t2 = index("T2"), t5 = index("T5"), t6 = index("T6"), t11 = index("T11"),
              t12 = index("T12"), l4 = index("L4");
    // Regions by apex (Lenke et al. 2001): proximal thoracic T2-T5, main thoracic T6-T11,
    // thoracolumbar/lumbar T12-L4. The largest curve of each region counts.
    const CoronalCurveMeasure* pt = nullptr;
    const CoronalCurveMeasure* mt = nullptr;
    const CoronalCurveMeasure* tl = nullptr;
    for (const auto& c : curves) {
        const int a = index(c.apex);
        const CoronalCurveMeasure** slot = nullptr;
        if (a >= t2 && a <= t5)
            slot = &pt;
        else if (a >= t6 && a <= t11)
            slot = &mt;
        else if (a >= t12 && a <= l4)
            slot = &tl;
        if (slot && (!*slot || c.cobb > (*slot)->cobb))
            *slot = &c;
    }
    constexpr double kScoliosis = 10 * kRadPerDeg;
    if ((!mt || mt->cobb < kScoliosis) && (!tl || tl->cobb < kScoliosis)) {
        result.reason = "no thoracic or lumbar curve of 10 degrees or more: not a scoliosis";
        return result;
    }
    const double kyphT2T5 =
        sagittalCobb(spine, "T2", EndplateSide::Upper, "T5", EndplateSide::Lower);
    const double kyphT10L2 =
        sagittalCobb(spine, "T10", EndplateSide::Upper, "L2", EndplateSide::Lower);
    const double kyphT5T12 =
        sagittalCobb(spine, "T5", EndplateSide::Upper, "T12", EndplateSide::Lower);
    const bool mtMajor = mt && (!tl || mt->cobb >= tl->cobb);

    // Structural: the major curve always; a minor curve whose side-bending Cobb is 25 degrees or
    // more, or with regional kyphosis of +20 degrees or more (T2-T5 for PT, T10-L2 for MT, TL/L).
    std::string missing;
    auto structural = [&](const CoronalCurveMeasure* c, bool isMajor,
                          const std::optional<double>& bend, double kyphosis,
                          const char* name) -> bool {
        if (!c || c->cobb < kScoliosis)
            return false;
        if (isMajor || kyphosis >= 20 * kRadPerDeg)
            return true;
        if (bend)
            return *bend >= 25 * kRadPerDeg;
        if (c->cobb < 25 * kRadPerDeg)
            return false; // bending only reduces a curve: it cannot reach 25 degrees
        missing += missing.empty() ? name : std::string(", ") + name;
        return false;
    };
    const bool sPT = structural(pt, false, bending.proximalThoracic, kyphT2T5, "proximal thoracic");
    const bool sMT = structural(mt, mtMajor, bending.mainThoracic, kyphT10L2, "main thoracic");
    const bool sTL =
        structural(tl, !mtMajor, bending.thoracolumbarLumbar, kyphT10L2, "thoracolumbar/lumbar");
    if (!missing.empty()) {
        result.reason = "side-bending Cobb angles are needed for the " + missing +
                        " curve (25 degrees or more standing)";
        return result;
    }
    if (mtMajor) {
        if (sPT && sTL)
            result.curveType = 4;
        else if (sPT)
            result.curveType = 2;
        else if (sTL)
            result.curveType = 3;
        else
            result.curveType = 1;
    } else {
        if (sPT && sMT)
            result.curveType = 4;
        else if (sMT)
            result.curveType = 6;
        else
            result.curveType = 5;
    }

    // Lumbar modifier: the centre sacral vertical line (through the S1 endplate centre) against the
    // lumbar apical vertebra (apex of the TL/L curve, else the most deviated of T12..L5).
    const double csvl = spine.vertebra("Sacrum").upperWorld().centre.z();
    const Vertebra* apex = tl ? &spine.vertebra(tl->apex) : nullptr;
    if (!apex) {
        double worst = -1;
        for (int i = t12; i <= index("L5"); ++i) {
            const Vertebra& v = spine.vertebrae[static_cast<std::size_t>(i)];
            const double d = std::abs(v.X_WV.translation().z() - csvl);
            if (d > worst) {
                worst = d;
                apex = &v;
            }
        }
    }
    const double offset = std::abs(apex->X_WV.translation().z() - csvl);
    if (offset < apex->dims.canalWidth / 2)
        result.lumbarModifier = 'A';
    else if (offset <= apex->dims.meanEndplateWidth() / 2)
        result.lumbarModifier = 'B';
    else
        result.lumbarModifier = 'C';
    result.sagittalModifier =
        kyphT5T12 < 10 * kRadPerDeg ? '-' : (kyphT5T12 > 40 * kRadPerDeg ? '+' : 'N');
    result.defined = true;
    result.reason = "Lenke et al. 2001: regions by apex, structural minor curves by side-bending "
                    "Cobb >= 25 deg or regional kyphosis >= +20 deg";
    return result;
}

ClinicalMeasures measureClinical(const SpineAnatomy& spine, const BendingCobbs& bending) {
    ClinicalMeasures m;
    m.sagittal = measureSagittal(spine);
    m.kyphosisT2T5 = sagittalCobb(spine, "T2", EndplateSide::Upper, "T5", EndplateSide::Lower);
    m.kyphosisT5T12 = sagittalCobb(spine, "T5", EndplateSide::Upper, "T12", EndplateSide::Lower);
    m.kyphosisT10L2 = sagittalCobb(spine, "T10", EndplateSide::Upper, "L2", EndplateSide::Lower);
    m.coronalCurves = measureCoronalCurves(spine, 5 * kRadPerDeg);
    m.lenke = classifyLenke(spine, m.coronalCurves, bending);
    return m;
}

} // namespace spine::engine
