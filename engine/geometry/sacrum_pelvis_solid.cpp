// Sacrum (with the coccyx) and pelvis (both hip bones).
#include "engine/document/units.h"
#include "engine/geometry/level_solid.h"
#include "engine/geometry/level_solid_parts.h"
#include "engine/geometry/pelvis_shapes.h"
#include "engine/geometry/sdf_primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace spine::engine::detail {

namespace {

using Eigen::Vector3d;

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

/// Smoothstep of t in [0, 1].
double smooth01(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

} // namespace

ImplicitSolid sacrumSolid(const Vertebra& v) {
    // Builder frame: origin at the sacral centroid, Y along the S1 endplate normal; A the S1
    // endplate centre, B the apex, C/D the lateral tips of the alae, E the median sacral crest.
    // The sacrum is a curved, tapering plate (kyphotic, concave in front): the fused bodies in
    // the middle, the lateral masses (alae above, auricular surfaces beside S1-S3) on both sides,
    // the dorsal roof of the sacral canal with the median crest behind.
    const VertebraDimensions& d = v.dims;
    const Landmarks& L = v.landmarksLocal;
    const double W1 = d.endplateWidthUpper, D1 = d.endplateDepthUpper;
    const double T = d.sacrumThickness;
    const double halfW = 0.5 * d.sacrumWidth;
    const Vector3d A = L.A, B = L.B;
    const Vector3d n1 = v.upperLocal.normal.normalized();
    const Vector3d chord = B - A;
    const double len = chord.norm();
    // Posterior normal of the chord (in the sagittal plane): the curve bows that way.
    Vector3d back = Vector3d(chord.y(), -chord.x(), 0).normalized();
    if (back.x() > 0)
        back = -back;
    const double bow = 0.09 * len;
    auto curve = [&](double t) { return Vector3d(A + t * chord + bow * 4 * t * (1 - t) * back); };
    // Anterior unit normal of the curve at t (perpendicular to its tangent, in the sagittal plane).
    auto anterior = [&](double t) {
        const Vector3d tan = (curve(std::min(t + 0.01, 1.0)) - curve(std::max(t - 0.01, 0.0)));
        Vector3d n(-tan.y(), tan.x(), 0);
        if (n.x() < 0)
            n = -n;
        return Vector3d(n.normalized());
    };
    const Vector3d Z = Vector3d::UnitZ();

    ImplicitSolid s;
    // Fused bodies S1..S5, from the S1 endplate (cut flat at A) to the apex.
    {
        std::vector<SweepNode> nodes;
        nodes.push_back({A + 6 * kMPerMm * n1, 0.5 * W1, 0.5 * D1, Z});
        for (double t : {0.25, 0.5, 0.75, 1.0})
            nodes.push_back(
                {curve(t), 0.5 * W1 * lerp(1.0, 0.32, t), 0.5 * D1 * lerp(0.85, 0.4, t), Z});
        ImplicitSolid column;
        column.unite(sweptBar(nodes, 0.8));
        column.intersect(sdf::halfSpace(A, n1, column.bounds()), 1.0 * kMPerMm);
        s.unite(column.asPart());
    }
    // Lateral masses: a broad plate behind the bodies' front, widest at the alae (C, D), its
    // lateral borders (auricular surfaces) converging to the apex.
    const double tC = std::clamp((A.y() - L.C.y()) / std::max(A.y() - B.y(), 1e-9), 0.02, 0.3);
    auto massOffset = [&](double t) {
        // Mid-plane of the lateral masses relative to the curve (negative: posterior).
        return lerp(L.C.x() - curve(tC).x(), -0.08 * T, (t - tC) / (1 - tC));
    };
    {
        std::vector<SweepNode> nodes;
        const double ts[] = {tC, 0.3, 0.5, 0.72, 0.98};
        const double widths[] = {1.0, 0.86, 0.64, 0.38, 0.2};
        const double thick[] = {0.25, 0.22, 0.17, 0.12, 0.09};
        for (int k = 0; k < 5; ++k) {
            const double t = ts[k];
            nodes.push_back(
                {curve(t) + massOffset(t) * Vector3d::UnitX(), widths[k] * halfW, thick[k] * T, Z});
        }
        s.unite(sweptBar(nodes, 1.0), 4.0 * kMPerMm);
    }
    // Dorsal roof of the canal (fused laminae), ending at the hiatus.
    auto roofOffset = [&](double t) { return lerp(-(T - 0.5 * D1 - 0.11 * T), -0.2 * T, t / 0.8); };
    {
        std::vector<SweepNode> nodes;
        for (double t : {0.0, 0.2, 0.45, 0.8})
            nodes.push_back({curve(t) + roofOffset(t) * anterior(t),
                             lerp(0.45 * W1, 0.22 * W1, t / 0.8), lerp(0.11 * T, 0.07 * T, t / 0.8),
                             Z});
        ImplicitSolid roof;
        roof.unite(sweptBar(nodes, 1.0));
        roof.intersect(sdf::halfSpace(A - 0.19 * d.sacrumLength * n1, n1, roof.bounds()),
                       2.0 * kMPerMm);
        s.unite(roof.asPart(), 5.0 * kMPerMm);
    }
    // Alae: the superior surfaces from the S1 body out to the lateral tips C and D.
    for (double sd : {-1.0, 1.0}) {
        const Vector3d tip = sd < 0 ? L.C : L.D;
        const Vector3d root(A.x() - 0.25 * D1, tip.y() + 2 * kMPerMm, sd * 0.3 * W1);
        const double r = 0.11 * d.sacrumLength;
        const Vector3d dir = (tip - root).normalized();
        s.unite(sdf::ellipsoid(0.5 * (root + tip - r * dir),
                               sdf::frameFrom(tip - root, Vector3d::UnitY()),
                               Vector3d(0.5 * (tip - root).norm() + 0.5 * r, r, 0.9 * r)),
                5.0 * kMPerMm);
        // Superior articular processes of S1, for L5's inferior facets (lumbar joint geometry).
        const double psi = 35 * kRadPerDeg;
        const Vector3d nF(-std::sin(psi), 0, -sd * std::cos(psi));
        const double zF = 0.5 * W1 + 0.5 * kMPerMm;
        const Vector3d Js(A.x() - 0.5 * D1 - 0.42 * W1,
                          A.y() + 0.5 * assumedDiscHeight(Region::Lumbar), sd * zF);
        const Vector3d cs = Js - (1.7 * kMPerMm + 2.5 * kMPerMm) * nF;
        const Vector3d bottom = cs - Vector3d(0, 16 * kMPerMm, 0);
        const Vector3d top = cs - Vector3d(0, 4.5 * kMPerMm, 0);
        s.unite(sdf::taperedPlate(bottom, top, 5.5 * kMPerMm, 4.0 * kMPerMm, nF, 2.5 * kMPerMm),
                3.0 * kMPerMm);
    }
    // Median sacral crest along the roof, its tubercle at E.
    {
        const Vector3d tuber = L.E + 4.0 * kMPerMm * Vector3d::UnitX();
        const Vector3d up = curve(0.3) + (roofOffset(0.3) - 0.09 * T) * anterior(0.3);
        const Vector3d low = curve(0.62) + (roofOffset(0.62) - 0.07 * T) * anterior(0.62);
        s.unite(
            sdf::tube({up, tuber, low}, {3.0 * kMPerMm, 4.0 * kMPerMm, 2.5 * kMPerMm}, false, 0),
            3.0 * kMPerMm);
        s.unite(sdf::sphere(tuber, 4.0 * kMPerMm), 3.0 * kMPerMm);
    }
    // Coccyx: three small segments curving forward below the apex.
    {
        const Vector3d down = (chord.normalized() + 0.6 * anterior(1.0)).normalized();
        const Vector3d fwd = anterior(1.0);
        const double l = 0.07 * d.sacrumLength;
        const Vector3d c1 = B + l * down, c2 = c1 + l * (down + 0.5 * fwd).normalized(),
                       c3 = c2 + 0.8 * l * (down + 1.2 * fwd).normalized();
        s.unite(sdf::tube({B, c1, c2, c3}, {0.07 * W1, 0.06 * W1, 0.045 * W1, 0.03 * W1}, false, 0),
                3.0 * kMPerMm);
    }

    // Sacral canal (open at S1 behind the body, closed below at the hiatus) and four pairs of
    // anterior sacral foramina.
    {
        std::vector<SweepNode> nodes;
        for (double t : {-0.06, 0.25, 0.55, 0.86})
            nodes.push_back({curve(t) + lerp(-(0.5 * D1 + 0.13 * T), -0.11 * T, t / 0.86) *
                                            anterior(std::max(t, 0.0)),
                             lerp(0.3 * W1, 0.1 * W1, t / 0.86), lerp(0.13 * T, 0.05 * T, t / 0.86),
                             Z});
        s.subtract(sweptBar(nodes, 1.0), 1.5 * kMPerMm);
    }
    for (int k = 1; k <= 4; ++k) {
        const double t = 0.12 + 0.17 * k;
        const Vector3d c = curve(t);
        const Vector3d n = anterior(t);
        const double z = 0.5 * W1 * lerp(1.0, 0.32, t) + 3.5 * kMPerMm;
        const double r = lerp(5.5, 3.0, t) * kMPerMm;
        for (double sd : {-1.0, 1.0})
            s.subtract(sdf::capsule(c + 0.6 * D1 * n + sd * z * Z,
                                    c + (massOffset(t) - 0.3 * T) * n + sd * z * Z, r),
                       1.0 * kMPerMm);
    }
    return s;
}

ImplicitSolid pelvisSolid(const Vertebra& v) {
    // Builder frame: origin at the hip-axis centre, anterior pelvic plane vertical. A = S1 endplate
    // centre (on the sacrum), B = pubic symphysis, C/D = ASIS, E = midpoint of the PSIS. The
    // numbers below are millimetres of a reference pelvis (depth 155, height 220, crest width
    // 280) scaled to this one's dimensions.
    const VertebraDimensions& d = v.dims;
    const Landmarks& L = v.landmarksLocal;
    const double hip = 0.5 * d.hipWidth;
    const double sx = d.pelvisDepth / 0.155, sy = d.pelvisHeight / 0.220;
    const double sz = d.iliacCrestWidth / 0.280;
    const double sizeScale = std::cbrt(sx * sy * sz);
    // Reference millimetres to metres in the pelvis frame (z on the right side).
    auto R = [&](double x, double y, double z) {
        return Vector3d(x * kMPerMm * sx, y * kMPerMm * sy, z * kMPerMm * sz);
    };
    auto mm = [&](double x) { return x * kMPerMm * sizeScale; };
    const double sacrumHalf = 0.205 * d.iliacCrestWidth; // room left for the sacrum
    const double rHead = 0.145 * d.hipWidth;             // femoral head radius
    // S1 frame (the sacrum's): origin A, y along the S1 endplate normal, x anterior.
    const Vector3d n1 = v.upperLocal.normal.normalized();
    const Vector3d s1x(n1.y(), -n1.x(), 0);
    auto S1 = [&](double x, double y, double z) {
        return Vector3d(L.A + mm(x) * s1x + mm(y) * n1 + Vector3d(0, 0, z));
    };

    ImplicitSolid s;
    for (double sd : {-1.0, 1.0}) {
        auto P = [&](double x, double y, double z) {
            const Vector3d p = R(x, y, z);
            return Vector3d(p.x(), p.y(), sd * p.z());
        };
        auto mirror = [sd](const Vector3d& p) { return Vector3d(p.x(), p.y(), sd * p.z()); };
        const Vector3d asis = sd < 0 ? L.C : L.D;
        const Vector3d acet(0, 0, sd * hip);
        const double crestTop = 150, wingBottom = 12;

        // Iliac wing: a curved plate, the mid-surface z = Z(x, y) in reference mm on the right
        // side: a bowl flaring from the body of the ilium to the crest in front (concave iliac
        // fossa, convex gluteal surface), turning medially behind to the sacroiliac joint and the
        // PSIS.
        auto Zref = [=](double x, double y) {
            const double t = std::min((y - wingBottom) / (crestTop - wingBottom), 1.0);
            const double F = 1 - std::pow(1 - t, 2.1);
            const double zTop = 138 - 0.0045 * (x + 15) * (x + 15);
            const double zFront = 72 + 0.08 * x + (zTop - 72 - 0.08 * x) * F;
            const double zBack = 62 + 0.3 * (x + 70);
            const double ty = std::clamp((y - 125) / 25, 0.0, 1.0);
            const double xPost = lerp(-58, -105, ty), xFront = lerp(4, 10, ty);
            const double w = smooth01((x - xPost) / (xFront - xPost));
            return zBack + (zFront - zBack) * w;
        };
        auto thick = [=](double x, double y) {
            // Thin in the fossa, thick in the body of the ilium and the posterior (tuberosity).
            const double body = smooth01((40 - y) / 35);
            const double postr = smooth01((-55 - x) / 30);
            return 7.0 + 9.0 * body + 10.0 * postr;
        };
        const std::vector<Eigen::Vector2d> outlineRef = {
            {asis.x() / kMPerMm / sx + 2, asis.y() / kMPerMm / sy + 2},
            {30, 112},
            {12, 136},
            {-15, 149},
            {-45, 151},
            {-75, 140},
            {-100, 120},
            {-114, 100},
            {-119, 84},
            {-116, 68},
            {-100, 60},
            {-80, 52},
            {-62, 40},
            {-48, 24},
            {-30, 5},
            {0, -5},
            {25, 5},
            {32, 30},
            {34, 48},
            {30, 60},
            {33, 72}};
        std::vector<Eigen::Vector2d> outline;
        for (const auto& q : outlineRef)
            outline.emplace_back(q.x() * kMPerMm * sx, q.y() * kMPerMm * sy);
        Eigen::AlignedBox3d wingBox(mirror(R(-125, -15, 40)), mirror(R(45, 160, 150)));
        s.unite(
            heightFieldPlate(
                [=](double x, double y) {
                    return sd * Zref(x / kMPerMm / sx, y / kMPerMm / sy) * kMPerMm * sz;
                },
                [=](double x, double y) { return mm(thick(x / kMPerMm / sx, y / kMPerMm / sy)); },
                outline, mm(3.0), wingBox),
            mm(4.0));
        auto onWing = [&](double x, double y, double inward) {
            return P(x, y, Zref(x, y) - inward);
        };

        // Iliac crest: a thick rounded rim from the ASIS over the tubercle to the PSIS.
        const std::vector<Vector3d> crestLine = {asis + mirror(Vector3d(-mm(6), 0, -mm(4))),
                                                 onWing(24, 118, 0),
                                                 onWing(8, 138, 0),
                                                 onWing(-18, 147, 0),
                                                 onWing(-48, 148, 0),
                                                 onWing(-76, 137, 0),
                                                 onWing(-98, 118, 0),
                                                 onWing(-112, 98, 0),
                                                 onWing(-114, 84, -2)};
        s.unite(sdf::tube(catmullRom(crestLine, 4),
                          std::vector<double>(catmullRom(crestLine, 4).size(), mm(6.5)), false, 0),
                mm(4.0));
        // ASIS (its surface through C/D) and PSIS knobs.
        const Vector3d asisDir = mirror(Vector3d(1.0, 0.2, 0.3).normalized());
        s.unite(sdf::sphere(asis - mm(7) * asisDir, mm(7)), mm(4.0));
        const Vector3d psis = onWing(-114, L.E.y() / kMPerMm / sy + 4, -2);
        s.unite(sdf::sphere(psis, mm(8)), mm(5.0));
        // Posterior inferior iliac spine and the thick border of the greater sciatic notch.
        const std::vector<Vector3d> notch = {psis,
                                             onWing(-113, 70, 0),
                                             onWing(-98, 60, 0),
                                             onWing(-76, 50, 0),
                                             onWing(-58, 34, 0),
                                             onWing(-44, 14, 0),
                                             P(-40, -12, 64)};
        s.unite(sdf::tube(catmullRom(notch, 3),
                          std::vector<double>(catmullRom(notch, 3).size(), mm(5.5)), false, 0),
                mm(4.0));

        // Auricular part and iliac tuberosity: a thick pad facing the sacrum's auricular
        // surface across a thin joint gap.
        {
            std::vector<SweepNode> pad;
            const double ys[] = {-8, -32, -58};
            const double xs[] = {-20, -24, -28};
            const double half[] = {1.0, 0.88, 0.72};
            for (int k = 0; k < 3; ++k) {
                const double hz = mm(9);
                const double zm = sacrumHalf * half[k] + mm(2.5) + hz;
                Vector3d c = S1(xs[k], ys[k], 0);
                c.z() = sd * zm;
                pad.push_back({c, mm(lerp(15, 11, k / 2.0)), hz, s1x});
            }
            s.unite(sweptBar(pad, 0.9), mm(8.0));
        }

        // Arcuate line (pelvic brim): from the front of the sacroiliac joint along the inner
        // surface to the pubic pecten.
        {
            Vector3d si = S1(-8, -14, 0);
            si.z() = sd * (sacrumHalf + mm(9));
            auto inner = [&](double x, double y) { return onWing(x, y, 0.5 * thick(x, y)); };
            const std::vector<Vector3d> brim =
                catmullRom({si, inner(-32, 88), inner(-10, 55), inner(6, 30), P(16, 12, 58),
                            P(28, -2, 44), P(37, -18, 24)},
                           3);
            s.unite(sdf::tube(brim, std::vector<double>(brim.size(), mm(4.5)), false, 0), mm(5.0));
        }

        // Acetabulum: a hemispherical socket around the femoral head, opening laterally,
        // anteriorly and inferiorly, its rim thick, the acetabular notch below.
        {
            const Vector3d axis = mirror(Vector3d(0.32, -0.62, 0.72).normalized());
            ImplicitSolid cup;
            cup.unite(sdf::sphere(acet, rHead + mm(9)));
            cup.intersect(sdf::halfSpace(acet + 0.18 * rHead * axis, axis, cup.bounds()), mm(4));
            cup.subtract(sdf::sphere(acet, rHead + mm(0.5)), mm(1.5));
            cup.subtract(sdf::capsule(acet + (rHead + mm(2)) * mirror(Vector3d(0.1, -1, 0.2)),
                                      acet + (rHead + mm(12)) * mirror(Vector3d(0.1, -1, 0.2)),
                                      mm(8)),
                         mm(2));
            s.unite(cup.asPart(), mm(5.0));
        }

        // Ischium: body behind and below the acetabulum to the tuberosity; ischial spine.
        const Vector3d tuber = P(-28, -68, 58);
        s.unite(sweptBar({{P(-18, -10, 70), mm(15), mm(10), mirror(Vector3d(1, 0, 0.4))},
                          {P(-26, -40, 64), mm(13), mm(9), mirror(Vector3d(1, 0, 0.3))},
                          {tuber + P(0, 6, 0) - P(0, 0, 0), mm(12), mm(9), Vector3d::UnitX()}},
                         0.9),
                mm(6.0));
        s.unite(sdf::ellipsoid(tuber, sdf::frameFrom(Vector3d(0.3, -1, 0), Vector3d::UnitX()),
                               Vector3d(mm(17), mm(14), mm(10))),
                mm(6.0));
        s.unite(sdf::roundCone(P(-38, -18, 60), P(-52, -26, 44), mm(7), mm(2.5)), mm(4.0));

        // Pubis: superior ramus from the acetabulum to the body beside the symphysis; the
        // inferior pubic and ischial rami below the obturator foramen.
        const Vector3d pubBody(L.B.x(), L.B.y(), sd * mm(11));
        s.unite(sweptBar({{P(8, 0, 68), mm(17), mm(10), mirror(Vector3d(-0.5, 1, 0))},
                          {P(28, -10, 44), mm(12), mm(7), mirror(Vector3d(-0.6, 1, 0))},
                          {pubBody + mirror(Vector3d(-mm(2), mm(14), mm(6))), mm(10), mm(7),
                           mirror(Vector3d(-0.3, 1, 0))}},
                         0.9),
                mm(6.0));
        s.unite(sdf::ellipsoid(pubBody + mirror(Vector3d(0, 0, mm(3))),
                               sdf::frameFrom(Vector3d(0.25, 1, 0), Vector3d(1, 0, 0)),
                               Vector3d(mm(21), mm(8.5), mm(13))),
                mm(5.0));
        s.unite(sweptBar({{pubBody + mirror(Vector3d(-mm(3), -mm(16), mm(4))), mm(9), mm(5.5),
                           mirror(Vector3d(0.8, 0.3, -0.3))},
                          {P(18, -70, 36), mm(9), mm(5.5), mirror(Vector3d(0.6, 0.6, -0.3))},
                          {P(-8, -74, 52), mm(10), mm(6), mirror(Vector3d(0.3, 0.9, -0.2))},
                          {tuber, mm(10), mm(7), Vector3d::UnitY()}},
                         0.9),
                mm(6.0));
    }
    // Pubic symphysis (the fibrocartilage shown as bone) at B.
    s.unite(sdf::ellipsoid(L.B, sdf::frameFrom(Vector3d(0.25, 1, 0), Vector3d(1, 0, 0)),
                           Vector3d(mm(19), mm(7.5), mm(8))),
            mm(4.0));
    return s;
}

} // namespace spine::engine::detail
