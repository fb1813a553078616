// C1 (atlas) and C2 (axis).
#include "engine/document/units.h"
#include "engine/geometry/level_solid.h"
#include "engine/geometry/level_solid_parts.h"
#include "engine/geometry/sdf_primitives.h"

#include <algorithm>
#include <cmath>

namespace spine::engine::detail {

namespace {

using Eigen::Vector3d;

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

} // namespace

/// Radius of the dens of C2 (m) for a given C2 body depth; the atlas leaves room for it.
double densRadius(double c2Depth) {
    return std::clamp(0.31 * c2Depth, 3.5 * kMPerMm, 6.0 * kMPerMm);
}

ImplicitSolid atlasSolid(const Vertebra& v) {
    // The builder puts the atlas frame over the dens: the anterior arch reaches forward to
    // x = depth/4, the posterior arch back to x = depth/4 - depth, E is the posterior tubercle.
    const VertebraDimensions& d = v.dims;
    const Landmarks& L = v.landmarksLocal;
    const double depth = d.meanEndplateDepth();
    const double front = 0.25 * depth;
    const double back = front - depth;
    const double h = std::max(d.meanBodyHeight(), 6 * kMPerMm); // arch height
    const double rxFront = std::clamp(0.09 * depth, 1.6 * kMPerMm, 2.6 * kMPerMm);
    const double rxBack =
        std::clamp(0.5 * (front - rxFront * 2 - d.canalDepth - back), 2.5 * kMPerMm, 5.0 * kMPerMm);
    const double xFrontC = front - rxFront;
    const double xBackC = back + rxBack;
    const double xc = 0.5 * (xFrontC + xBackC);
    const double A = 0.5 * (xFrontC - xBackC);
    const double zMass = 0.5 * d.canalWidth + 0.45 * std::max(d.facetWidth, 10 * kMPerMm);
    const double B = 0.5 * d.canalWidth + 2.5 * kMPerMm;
    const double ryFront = 0.5 * h, ryBack = 0.42 * h;

    ImplicitSolid s;
    // The ring: an elliptic centreline with an elliptic section thick in front, round behind.
    Eigen::AlignedBox3d ringBox(Vector3d(back - kMPerMm, -0.5 * h - kMPerMm, -B - 6 * kMPerMm),
                                Vector3d(front + kMPerMm, 0.5 * h + kMPerMm, B + 6 * kMPerMm));
    s.unite({[=](const Vector3d& p) {
                 const double x = p.x() - xc;
                 const double c = std::cos(std::atan2(p.z() / B, x / A));
                 const double t = 0.5 * (1 + c); // 1 in front, 0 behind
                 const double rx = lerp(rxBack, rxFront, t);
                 const double ry = lerp(ryBack, ryFront, t);
                 const double dc = sdf::ellipse2d(x, p.z(), A, B);
                 return (std::hypot(dc / rx, p.y() / ry) - 1.0) * std::min(rx, ry);
             },
             ringBox});
    // Anterior and posterior tubercles; E is the tip of the posterior one.
    s.unite(sdf::sphere(Vector3d(front - 2.2 * kMPerMm, 0, 0), 2.8 * kMPerMm), 1.5 * kMPerMm);
    {
        const Vector3d root(xBackC, 0, 0);
        const Vector3d dir = (L.E - root).normalized();
        const double r = std::min(0.42 * h, 4.0 * kMPerMm);
        s.unite(sdf::roundCone(root, L.E - r * dir, ryBack, r), 1.5 * kMPerMm);
    }
    for (double sd : {-1.0, 1.0}) {
        // Lateral mass: from the inferior facet (in B's plane) up to the superior facet cup.
        const double mx = xc + 0.25 * A;
        const double hx = 0.5 * std::max(d.facetHeight, 12 * kMPerMm); // AP length of the facets
        const double hz = 0.35 * std::max(d.facetWidth, 10 * kMPerMm);
        const double yBot = L.B.y(), yTop = L.A.y() + 2.0 * kMPerMm;
        ImplicitSolid mass;
        mass.unite(sdf::roundBox(
            Vector3d(mx, 0.5 * (yTop + yBot), sd * zMass), Eigen::Matrix3d::Identity(),
            Vector3d(hx, 0.5 * (yTop - yBot) + 2 * kMPerMm, hz), 3.0 * kMPerMm));
        mass.intersect(sdf::halfSpace(v.lowerLocal.centre, v.lowerLocal.normal, mass.bounds()),
                       1.0 * kMPerMm);
        // Shallow cup for the occipital condyle.
        const double rc = 3.0 * hx;
        mass.subtract(
            sdf::sphere(Vector3d(mx, yTop + rc - 1.8 * kMPerMm, sd * (zMass - 1.5 * kMPerMm)), rc),
            1.0 * kMPerMm);
        s.unite(mass.asPart(), 2.0 * kMPerMm);

        // Transverse process: two roots around the transverse foramen to C/D.
        const Vector3d tip = sd < 0 ? L.C : L.D;
        const double r = 2.8 * kMPerMm;
        const Vector3d base(mx, 0, sd * (zMass + hz));
        const Vector3d dir = (tip - base).normalized();
        const Vector3d tipC = tip - r * dir;
        s.unite(sdf::roundCone(base + Vector3d(0.6 * hx, -0.15 * h, 0), tipC, 2.6 * kMPerMm, r),
                1.2 * kMPerMm);
        s.unite(sdf::roundCone(base + Vector3d(-0.7 * hx, 0.05 * h, 0), tipC, 2.6 * kMPerMm, r),
                1.2 * kMPerMm);
    }
    return s;
}

ImplicitSolid axisSolid(const Vertebra& v) {
    const VertebraDimensions& d = v.dims;
    const Endplate up = v.upperLocal;
    TypicalOptions o;
    o.superiorFacets = false;
    o.uncinate = false;
    o.extra = [&](ImplicitSolid& s) {
        // Dens: along the upper endplate normal from A (the atlas sits on that axis).
        const double r = densRadius(d.meanEndplateDepth());
        const double height = d.densHeight > 0 ? d.densHeight : 16 * kMPerMm;
        const Vector3d n = up.normal.normalized();
        const Vector3d base = up.centre - 3.0 * kMPerMm * n;
        const Vector3d tip = up.centre + (height - 0.85 * r) * n;
        s.unite(sdf::roundCone(base, tip, r, 0.85 * r), 2.0 * kMPerMm);
        // Superior articular facets: broad, flat, on the body's upper surface beside the dens.
        for (double sd : {-1.0, 1.0}) {
            ImplicitSolid facet;
            const double hz = 0.5 * std::max(d.facetWidth, 10 * kMPerMm);
            const Vector3d c(-0.1 * d.endplateDepthUpper, up.centre.y() - 4.0 * kMPerMm,
                             sd * (0.5 * d.endplateWidthUpper + 0.6 * hz));
            facet.unite(sdf::roundBox(c, Eigen::Matrix3d::Identity(),
                                      Vector3d(0.55 * d.endplateDepthUpper, 5.0 * kMPerMm, hz),
                                      2.5 * kMPerMm));
            facet.intersect(sdf::halfSpace(up.centre, up.normal, facet.bounds()), 1.0 * kMPerMm);
            s.unite(facet.asPart(), 2.0 * kMPerMm);
        }
    };
    return typicalVertebraSolid(v, o);
}

} // namespace spine::engine::detail
