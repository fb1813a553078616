// Typical vertebrae (C3-C7, T1-T12, L1-L5) and the vertebral body shared with C2.
#include "engine/document/units.h"
#include "engine/geometry/level_solid.h"
#include "engine/geometry/level_solid_parts.h"
#include "engine/geometry/sdf_primitives.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spine::engine::detail {

namespace {

using Eigen::Vector3d;

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

/// 2D rounded rectangle (half sizes a, b; corner radius r).
double roundRect2d(double x, double y, double a, double b, double r) {
    const double qx = std::abs(x) - (a - r);
    const double qy = std::abs(y) - (b - r);
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - r;
}

/// Cross-section distance; x anterior, z lateral; a half depth, b half width.
double profileDistance(BodyProfile profile, double x, double z, double a, double b) {
    switch (profile) {
    case BodyProfile::Kidney: {
        // Between an ellipse and a rounded rectangle, with a shallow posterior concavity.
        const double e = sdf::ellipse2d(x, z, a, b);
        const double r = roundRect2d(x, z, a, b, 0.55 * std::min(a, b));
        const double d = 0.5 * (e + r);
        const double rc = 0.45 * b;
        const double notch = std::hypot(x - (-a - rc + 0.1 * a), z) - rc;
        return smoothMax(d, -notch, 0.25 * a);
    }
    case BodyProfile::Heart: {
        // Narrower in front, broad behind, slightly flattened posteriorly.
        const double f = std::clamp(1.0 - 0.22 * x / a, 0.7, 1.3);
        const double bb = b / 1.1;
        const double e = sdf::ellipse2d(x, z / f, a, bb) * std::min(f, 1.0);
        const double rc = 0.5 * b;
        const double notch = std::hypot(x - (-a - rc + 0.06 * a), z) - rc;
        return smoothMax(e, -notch, 0.25 * a);
    }
    case BodyProfile::Rectangle:
        return roundRect2d(x, z, a, b, 0.35 * std::min(a, b));
    }
    return 0.0;
}

/// Unit vector in the transverse plane at angle psi from the sagittal plane, tilted by tau towards
/// +Y: the outward normal of the right superior facet (medial-posterior when psi < 90 deg).
Vector3d facetNormal(double psi, double tau) {
    const Vector3d horizontal(-std::sin(psi), 0.0, -std::cos(psi));
    return std::cos(tau) * horizontal + std::sin(tau) * Vector3d::UnitY();
}

/// Projects p onto the plane through c with normal n.
Vector3d onPlane(const Vector3d& p, const Vector3d& c, const Vector3d& n) {
    return p - n * n.dot(p - c);
}

struct Style {
    BodyProfile profile = BodyProfile::Kidney;
    double waist = 0.06;
    double laminaHeight = 0.85;        // of body height
    double laminaDrop = 0.2;           // lamina centre below the body centre, of body height
    double facetPsi = 35 * kRadPerDeg; // facet plane from the sagittal plane
    double facetTau = 0;               // facet normal tilt upwards
    double facetThickness = 2.5 * kMPerMm;
    double facetGap = 2.6 * kMPerMm;
    double spinousHalf = 3.0 * kMPerMm; // half thickness
    double facetReach = 0.25;           // of facet height, joint centre to process tip
};

Style styleOf(const Vertebra& v) {
    Style s;
    switch (v.region) {
    case Region::Lumbar:
        s.profile = BodyProfile::Kidney;
        s.waist = 0.09;
        s.laminaHeight = 0.78;
        s.laminaDrop = 0.3;
        s.facetPsi = 35 * kRadPerDeg;
        s.facetGap = 3.4 * kMPerMm;
        s.facetReach = 0.07;
        s.spinousHalf = 3.2 * kMPerMm;
        break;
    case Region::Thoracic:
        s.profile = BodyProfile::Heart;
        s.waist = 0.07;
        s.laminaHeight = 0.85;
        s.laminaDrop = 0.2;
        s.facetPsi = 75 * kRadPerDeg;
        s.facetTau = 22 * kRadPerDeg;
        s.facetThickness = 2.2 * kMPerMm;
        s.facetGap = 3.0 * kMPerMm;
        s.spinousHalf = 2.4 * kMPerMm;
        break;
    default:
        s.profile = BodyProfile::Rectangle;
        s.waist = 0.04;
        s.laminaHeight = 0.75;
        s.laminaDrop = 0.1;
        s.facetPsi = 90 * kRadPerDeg;
        s.facetTau = 45 * kRadPerDeg;
        s.facetThickness = 2.0 * kMPerMm;
        s.facetGap = 3.0 * kMPerMm;
        s.spinousHalf = 2.0 * kMPerMm;
        break;
    }
    return s;
}

bool bifid(const std::string& name) {
    return name == "C2" || name == "C3" || name == "C4" || name == "C5" || name == "C6";
}

} // namespace

SolidPart vertebralBody(const Vertebra& v, BodyProfile profile, double waist, double edgeRadius) {
    const Endplate up = v.upperLocal;
    const Endplate lo = v.lowerLocal;
    const double aU = 0.5 * v.dims.endplateDepthUpper, bU = 0.5 * v.dims.endplateWidthUpper;
    const double aL = 0.5 * v.dims.endplateDepthLower, bL = 0.5 * v.dims.endplateWidthLower;
    const double r = edgeRadius;
    auto field = [=](const Vector3d& p) {
        const double span = up.centre.y() - lo.centre.y();
        const double t = std::clamp((p.y() - lo.centre.y()) / span, 0.0, 1.0);
        const Vector3d c = lo.centre + t * (up.centre - lo.centre);
        const double s = 1.0 - waist * 4.0 * t * (1.0 - t);
        const double a = lerp(aL, aU, t) * s;
        const double b = lerp(bL, bU, t) * s;
        const double d2 = profileDistance(profile, p.x() - c.x(), p.z() - c.z(), a, b);
        const double dp = std::max(up.normal.dot(p - up.centre), lo.normal.dot(p - lo.centre));
        return sdf::roundIntersect(d2, dp, r);
    };
    Eigen::AlignedBox3d box;
    const double a = std::max(aU, aL), b = std::max(bU, bL);
    for (const Endplate* e : {&up, &lo})
        for (double sx : {-1.0, 1.0})
            for (double sz : {-1.0, 1.0}) {
                const Vector3d q = e->centre + Vector3d(sx * a, 0, sz * b);
                // Height of the (tilted) endplate plane over q.
                const double dy = -e->normal.dot(q - e->centre) / e->normal.y();
                box.extend(Vector3d(q.x(), q.y() + dy, q.z()));
            }
    box.extend(box.min() - Vector3d::Constant(kMPerMm));
    box.extend(box.max() + Vector3d::Constant(kMPerMm));
    return {field, box};
}

ImplicitSolid typicalVertebraSolid(const Vertebra& v, const TypicalOptions& options) {
    const VertebraDimensions& d = v.dims;
    const Style st = styleOf(v);
    const Landmarks& L = v.landmarksLocal;
    const double h = d.meanBodyHeight();
    const double depth = d.meanEndplateDepth();
    const double a = 0.5 * depth;
    const double b = 0.5 * d.meanEndplateWidth();
    const double yu = L.A.y(), yl = L.B.y();
    const double xPost = -a;                   // posterior body wall (midline)
    const double xJ = xPost - d.pedicleLength; // pedicle-lamina junction
    const double zPed = 0.5 * (d.canalWidth + d.pedicleWidth);
    const double xLam = xPost - d.canalDepth - 0.5 * d.laminaThickness; // lamina midline
    const bool cervical = v.region == Region::Cervical;
    const bool thoracic = v.region == Region::Thoracic;
    const bool lumbar = v.region == Region::Lumbar;
    const double yPed = cervical ? 0.0 : yu - 0.5 * d.pedicleHeight - 0.12 * h;
    const double yLam = -st.laminaDrop * h;
    const double dA = assumedDiscHeight(v.region);

    ImplicitSolid s;
    s.unite(vertebralBody(v, st.profile, st.waist, std::min(2.5 * kMPerMm, 0.12 * h)));
    if (options.extra)
        options.extra(s);

    // Uncinate processes: lips along the lateral borders of the cervical upper endplate.
    if (cervical && options.uncinate) {
        for (double sd : {-1.0, 1.0}) {
            const double zl = sd * (0.5 * d.endplateWidthUpper - 1.6 * kMPerMm);
            const Vector3d front(0.35 * a, 0, zl), back(-0.75 * a, 0, zl);
            auto lift = [&](const Vector3d& p) {
                const Vector3d q = onPlane(p, v.upperLocal.centre, v.upperLocal.normal);
                return Vector3d(q + 0.2 * kMPerMm * v.upperLocal.normal);
            };
            s.unite(sdf::roundCone(lift(front), lift(back), 1.2 * kMPerMm, 1.7 * kMPerMm),
                    1.2 * kMPerMm);
        }
    }

    for (double sd : {-1.0, 1.0}) {
        // Pedicle: a stadium-section bar from the posterolateral body to the junction.
        const double zStart = std::min(zPed, 0.72 * b);
        const Vector3d S(-0.45 * a, yPed, sd * zStart);
        const Vector3d J(xJ, yPed, sd * zPed);
        const double pw = d.pedicleWidth, ph = std::max(d.pedicleHeight, d.pedicleWidth);
        s.unite(sdf::roundBox(0.5 * (S + J), sdf::frameFrom(J - S, Vector3d::UnitY()),
                              Vector3d(0.5 * (J - S).norm(), 0.5 * ph, 0.5 * pw), 0.48 * pw),
                1.5 * kMPerMm);

        // Lamina: a plate from the junction to the midline, leaning back, bent around the canal.
        const Vector3d Jl(xJ - 0.5 * std::max(d.laminaThickness, 3.5 * kMPerMm), yLam,
                          sd * (zPed - (lumbar ? 0.5 * d.pedicleWidth : 0.0)));
        const Vector3d M(xLam, yLam, 0);
        const double lt = std::max(d.laminaThickness, 3.5 * kMPerMm);
        const double lean = (thoracic ? 25.0 : 15.0) * kRadPerDeg;
        const Vector3d up(std::sin(lean), std::cos(lean), 0); // inferior border behind
        const double xc = xPost - 0.5 * d.canalDepth;
        const double ea = 0.5 * d.canalDepth + 0.5 * lt + 0.3 * kMPerMm;
        const double eb = 0.5 * d.canalWidth + 0.5 * lt + 0.3 * kMPerMm;
        std::vector<Vector3d> arch;
        for (int k = 0; k <= 6; ++k) {
            Vector3d q = Jl + (M - Jl) * (k / 6.0);
            const double rho = std::hypot((q.x() - xc) / ea, q.z() / eb);
            if (rho < 1.0 && k < 6) {
                q.x() = xc + (q.x() - xc) / rho;
                q.z() /= rho;
            }
            arch.push_back(q);
        }
        for (std::size_t k = 0; k + 1 < arch.size(); ++k) {
            const Vector3d& p0 = arch[k];
            const Vector3d& p1 = arch[k + 1];
            if ((p1 - p0).norm() < 1e-5)
                continue;
            s.unite(sdf::roundBox(0.5 * (p0 + p1), sdf::frameFrom(p1 - p0, up),
                                  Vector3d(0.5 * (p1 - p0).norm() + 0.5 * lt,
                                           0.5 * st.laminaHeight * h, 0.5 * lt),
                                  0.45 * lt),
                    1.0 * kMPerMm);
        }

        // Transverse process to C (left) or D (right).
        const Vector3d tip = sd < 0 ? L.C : L.D;
        if (cervical) {
            // Anterior and posterior roots around the transverse foramen, meeting at the tip.
            const double r = 1.9 * kMPerMm;
            const Vector3d dir = (tip - Vector3d(0, 0, sd * b)).normalized();
            const Vector3d tipC = tip - r * dir;
            s.unite(
                sdf::roundCone(Vector3d(0.2 * a, -0.1 * h, sd * 0.8 * b), tipC, 2.2 * kMPerMm, r),
                1.0 * kMPerMm);
            s.unite(sdf::roundCone(Vector3d(xJ + 0.3 * d.pedicleLength, yPed, sd * zPed), tipC,
                                   2.4 * kMPerMm, r),
                    1.0 * kMPerMm);
        } else if (thoracic) {
            const Vector3d root(xJ + 0.2 * d.pedicleLength, yPed,
                                sd * (zPed + 0.2 * d.pedicleWidth));
            const double ra = 4.2 * kMPerMm, rb = 4.6 * kMPerMm;
            const Vector3d dir = (tip - root).normalized();
            s.unite(sdf::roundCone(root, tip - rb * dir, ra, rb), 1.5 * kMPerMm);
        } else {
            const Vector3d root(xJ + 0.3 * d.pedicleLength, yPed,
                                sd * (zPed + 0.2 * d.pedicleWidth));
            const Vector3d dir = (tip - root).normalized();
            const double ra = 0.32 * d.pedicleHeight, rb = 2.8 * kMPerMm;
            Vector3d n = Vector3d::UnitX() - dir * dir.x();
            n.normalize();
            s.unite(sdf::taperedPlate(root, tip - rb * dir, ra, rb, n, 2.4 * kMPerMm),
                    1.5 * kMPerMm);
        }

        // Articular processes. Joints sit mid-disc so neighbouring levels meet; a superior process
        // lies in front of/lateral to the joint plane, the inferior process of the level above
        // behind/medial to it.
        const Vector3d n = side(facetNormal(st.facetPsi, st.facetTau), sd);
        const double t = st.facetThickness;
        const double off = 0.5 * st.facetGap + t;
        const double fr = 0.45 * std::max(d.facetWidth, 8 * kMPerMm);
        const double xF =
            xJ - (lumbar ? 0.5 * d.facetWidth : 0.0); // lumbar joints behind the pedicles
        const Vector3d Js(xF, yu + 0.5 * dA, sd * (zPed + (lumbar ? 0.3 * d.pedicleWidth : 0.0)));
        const Vector3d Ji(xF, yl - 0.5 * dA, Js.z());
        if (cervical) {
            // Articular pillar between the oblique joint planes above and below.
            const double hw = 0.42 * std::max(d.facetWidth, 9 * kMPerMm);
            ImplicitSolid pillar;
            const Vector3d c(xF - 0.5 * kMPerMm, 0.5 * (yu + yl), sd * zPed);
            pillar.unite(sdf::roundBox(
                c, Eigen::Matrix3d::Identity(),
                Vector3d(hw, 0.5 * (yu - yl) + 0.5 * dA + 0.5 * hw, 0.75 * hw), 2.5 * kMPerMm));
            if (options.superiorFacets)
                pillar.intersect(sdf::halfSpace(Js - 0.5 * st.facetGap * n, n, pillar.bounds()),
                                 1.0 * kMPerMm);
            else
                pillar.intersect(sdf::halfSpace(Vector3d(0, yu - 1.0 * kMPerMm, 0),
                                                Vector3d::UnitY(), pillar.bounds()),
                                 1.0 * kMPerMm);
            const Vector3d nLow(-n.x(), -n.y(), -n.z());
            pillar.intersect(sdf::halfSpace(Ji - 0.5 * st.facetGap * nLow, nLow, pillar.bounds()),
                             1.0 * kMPerMm);
            s.unite(pillar.asPart(), 1.5 * kMPerMm);
        } else {
            // T1's superior facets meet C7's articular pillars: cervical orientation, and placed
            // from the canal (C7's short pedicles) rather than from T1's long pedicles.
            const bool transitional = v.name == "T1";
            const Vector3d nS =
                transitional ? side(facetNormal(90 * kRadPerDeg, 45 * kRadPerDeg), sd) : n;
            const Vector3d uS =
                sdf::frameFrom(Vector3d::UnitY() - nS * nS.y(), Vector3d::UnitX()).col(0);
            const Vector3d JsS =
                transitional ? Vector3d(xPost - 0.6 * d.canalDepth, Js.y(), Js.z()) : Js;
            const double offS = transitional ? 0.5 * 3.0 * kMPerMm + t : off;
            const Vector3d cs = JsS - offS * nS; // superior plate mid-plane
            const Vector3d sBottom = onPlane(
                Vector3d(xJ, yPed, sd * (zPed + (lumbar ? 0.3 * d.pedicleWidth : 0.0))), cs, nS);
            const Vector3d sTop = cs + st.facetReach * d.facetHeight * uS;
            s.unite(sdf::taperedPlate(sBottom, sTop, (lumbar ? 0.75 : 1.0) * fr, 0.8 * fr, nS, t),
                    1.5 * kMPerMm);
            // T12's inferior facets are lumbar-like (they meet L1's).
            const bool thoracolumbar = v.name == "T12";
            Style lumbarStyle = st;
            if (thoracolumbar) {
                Vertebra asLumbar = v;
                asLumbar.region = Region::Lumbar;
                lumbarStyle = styleOf(asLumbar);
            }
            const Style& si = thoracolumbar ? lumbarStyle : st;
            const Vector3d nI = side(facetNormal(si.facetPsi, si.facetTau), sd);
            const Vector3d uI =
                sdf::frameFrom(Vector3d::UnitY() - nI * nI.y(), Vector3d::UnitX()).col(0);
            const Vector3d JiI = thoracolumbar ? Vector3d(xJ - 0.5 * d.facetWidth, Ji.y(),
                                                          sd * (zPed + 0.3 * d.pedicleWidth))
                                               : Ji;
            const double offI = 0.5 * si.facetGap + si.facetThickness;
            const Vector3d ci = JiI + offI * nI; // inferior plate mid-plane
            const Vector3d iTop =
                onPlane(Vector3d(xJ - 0.2 * d.pedicleLength,
                                 yLam - (si.facetGap > 3.2 * kMPerMm ? 0.2 * h : 0.0), sd * zPed),
                        ci, nI);
            const Vector3d iBottom = ci - si.facetReach * d.facetHeight * uI;
            s.unite(sdf::taperedPlate(iTop, iBottom, (si.facetGap > 3.2 * kMPerMm ? 0.7 : 1.0) * fr,
                                      0.8 * fr, nI, si.facetThickness),
                    1.5 * kMPerMm);
        }
    }

    // Spinous process from the lamina junction to E.
    {
        const Vector3d root(xLam, yLam, 0);
        const Vector3d E = L.E;
        const Vector3d dir = (E - root).normalized();
        const Vector3d z = Vector3d::UnitZ();
        if (lumbar) {
            // Horizontal hatchet: a tall plate flaring towards the tip.
            const double hr = 0.22 * h, ht = 0.25 * h;
            s.unite(sdf::taperedPlate(root, E - ht * dir, hr, ht, z, st.spinousHalf),
                    2.0 * kMPerMm);
        } else if (thoracic) {
            const double rb = 2.6 * kMPerMm;
            s.unite(sdf::taperedPlate(root, E - rb * dir, 0.26 * h, rb, z, st.spinousHalf),
                    1.5 * kMPerMm);
            s.unite(sdf::sphere(E - 3.2 * kMPerMm * dir, 3.2 * kMPerMm), 1.5 * kMPerMm);
        } else if (bifid(v.name)) {
            const double rb = 2.2 * kMPerMm;
            s.unite(sdf::taperedPlate(root, E - rb * dir, 0.28 * h, rb, z, st.spinousHalf),
                    1.2 * kMPerMm);
            const Vector3d fork = E - 5.0 * kMPerMm * dir;
            for (double sd : {-1.0, 1.0})
                s.unite(sdf::roundCone(fork, E + 1.2 * kMPerMm * dir + sd * 3.2 * kMPerMm * z,
                                       1.9 * kMPerMm, 1.8 * kMPerMm),
                        0.6 * kMPerMm);
        } else { // C7: long, single tubercle
            const double rb = 3.0 * kMPerMm;
            s.unite(sdf::taperedPlate(root, E - rb * dir, 0.28 * h, rb, z, st.spinousHalf),
                    1.5 * kMPerMm);
            s.unite(sdf::sphere(E - 3.0 * kMPerMm * dir, 3.0 * kMPerMm), 1.2 * kMPerMm);
        }
    }

    // Spinal canal.
    const Vector3d cc(xPost - 0.5 * d.canalDepth - 0.3 * kMPerMm, 0, 0);
    Eigen::Matrix3d axes;
    axes.col(0) = Vector3d::UnitX();
    axes.col(1) = Vector3d::UnitZ();
    axes.col(2) = -Vector3d::UnitY();
    s.subtract(sdf::ellipticCylinder(cc, axes, 0.5 * d.canalDepth, 0.5 * d.canalWidth, 2.0 * h),
               1.0 * kMPerMm);
    return s;
}

} // namespace spine::engine::detail
