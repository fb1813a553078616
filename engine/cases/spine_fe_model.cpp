#include "engine/cases/spine_fe_model.h"

#include "engine/document/units.h"
#include "engine/fe/fe_model.h"

#include <cmath>
#include <stdexcept>

namespace spine::engine {
namespace {

using Eigen::Vector3d;

bool defined(const Vector3d& v) {
    return v.allFinite() && v.squaredNorm() > 0;
}

} // namespace

int SpineFeModel::bodyIndex(std::string_view name) const {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
        if (bodies[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

int SpineFeModel::nodeOf(std::string_view levelName) const {
    const int i = bodyIndex(levelName);
    if (i < 0) {
        throw std::out_of_range("level '" + std::string(levelName) + "' is not in the model");
    }
    return bodies[static_cast<std::size_t>(i)].node;
}

Vector3d SpineFeModel::landmark(std::string_view levelName, char point) const {
    const int i = bodyIndex(levelName);
    if (i < 0) {
        throw std::out_of_range("level '" + std::string(levelName) + "' is not in the model");
    }
    if (point >= 'A' && point <= 'E') {
        return landmarksWorld[static_cast<std::size_t>(i)][point - 'A'];
    }
    return spec.nodes[static_cast<std::size_t>(bodies[static_cast<std::size_t>(i)].node)].position;
}

void SpineFeModel::fixPelvis() {
    FeConstraintSpec c;
    c.node = nodeOf("Pelvis");
    c.fixed.fill(true);
    spec.constraints.push_back(c);
}

void SpineFeModel::constrainHorizontal(std::string_view level) {
    FeConstraintSpec c;
    c.node = nodeOf(level);
    c.fixed[0] = true;
    c.fixed[2] = true;
    spec.constraints.push_back(c);
}

SpineFeModel buildSpineFeModel(const SpineAnatomy& anatomy, const SpineFeParameters& parameters,
                               const SpineFeOptions& options) {
    SpineFeModel m;
    const int top = anatomy.indexOf(options.topLevel);
    if (top < 0) {
        throw FeModelError("topLevel: level '" + options.topLevel + "' is not in the anatomy");
    }
    const int pelvis = anatomy.indexOf("Pelvis");
    const int sacrum = anatomy.indexOf("Sacrum");
    if (pelvis < 0 || sacrum < 0 || top >= sacrum) {
        throw FeModelError("topLevel: the model needs levels from '" + options.topLevel +
                           "' down to the sacrum and pelvis");
    }
    const int nPerDisc =
        options.elementsPerDisc > 0 ? options.elementsPerDisc : parameters.elementsPerDisc;
    if (nPerDisc < 1) {
        throw FeModelError("elementsPerDisc must be >= 1");
    }

    // Rigid bodies.
    std::vector<int> bodyOfAnatomy(anatomy.vertebrae.size(), -1);
    for (int i = top; i <= pelvis; ++i) {
        const Vertebra& v = anatomy.vertebrae[static_cast<std::size_t>(i)];
        FeNodeSpec n;
        n.name = v.name;
        n.position = v.X_WV.translation();
        n.orientation = v.X_WV.rotation();
        n.mass = v.mass;
        n.inertia = v.inertia.asDiagonal();
        n.rigidBody = true;
        SpineFeBody b;
        b.name = v.name;
        b.node = m.spec.addNode(n);
        b.anatomyIndex = i;
        bodyOfAnatomy[static_cast<std::size_t>(i)] = static_cast<int>(m.bodies.size());
        m.bodies.push_back(b);
        m.landmarksWorld.push_back(v.landmarksWorld());
    }

    // Discs.
    for (const Disc& d : anatomy.discs) {
        if (d.upper < top || d.lower > pelvis || d.upper < 0 || d.lower < 0) {
            continue;
        }
        const auto it = parameters.discs.find(d.name);
        if (it == parameters.discs.end() || it->second.flexionExtension <= 0 ||
            it->second.axialRotation <= 0) {
            throw FeModelError("disc_stiffness.csv: no stiffness for disc '" + d.name + "'");
        }
        const Vertebra& up = anatomy.vertebrae[static_cast<std::size_t>(d.upper)];
        const Vertebra& lo = anatomy.vertebrae[static_cast<std::size_t>(d.lower)];
        const Vector3d pB = up.X_WV * up.landmarksLocal.B;
        const Vector3d pA = lo.X_WV * lo.landmarksLocal.A;
        const double h = (pA - pB).norm();
        if (!(h > 1e-5)) {
            throw FeModelError("disc '" + d.name + "': zero height between B and A");
        }
        // Elliptical cross-section: semi-axes a (antero-posterior), b (lateral).
        const double a = 0.5 * d.depth;
        const double bb = 0.5 * d.width;
        if (!(a > 0 && bb > 0)) {
            throw FeModelError("disc '" + d.name + "': width/depth must be > 0");
        }
        SpineFeDisc fd;
        fd.name = d.name;
        fd.upperBody = bodyOfAnatomy[static_cast<std::size_t>(d.upper)];
        fd.lowerBody = bodyOfAnatomy[static_cast<std::size_t>(d.lower)];
        fd.height = h;
        fd.A = kPi * a * bb;
        fd.Iy = kPi * a * bb * bb * bb / 4.0; // about the antero-posterior axis (lateral bending)
        fd.Iz = kPi * a * a * a * bb / 4.0;   // about the lateral axis (flexion/extension)
        fd.J = kPi * a * a * a * bb * bb * bb / (a * a + bb * bb);
        fd.E = it->second.flexionExtension * h / fd.Iz;
        fd.G = it->second.axialRotation * h / fd.J;
        fd.firstBeam = static_cast<int>(m.spec.beams.size());
        fd.beamCount = nPerDisc;
        const int upNode = m.bodies[static_cast<std::size_t>(fd.upperBody)].node;
        const int loNode = m.bodies[static_cast<std::size_t>(fd.lowerBody)].node;
        const Vector3d anterior = up.X_WV.rotation().col(0);
        // The disc beams' triad (axis 1 along B->A, axis 2 towards anterior), also the frame of
        // the internal disc nodes: their element triads are then the node frames (Q = I), which
        // spares the assembler two rotations per element. (Their inertia is isotropic, so the
        // choice of node frame changes nothing else.)
        Eigen::Matrix3d discTriad;
        {
            const Vector3d e1 = (pA - pB).normalized();
            Vector3d e2 = anterior - anterior.dot(e1) * e1;
            e2 = e2.norm() < 1e-6 ? Vector3d(e1.unitOrthogonal()) : Vector3d(e2.normalized());
            discTriad.col(0) = e1;
            discTriad.col(1) = e2;
            discTriad.col(2) = e1.cross(e2);
        }
        int prev = upNode;
        Vector3d prevPoint = pB;
        for (int k = 1; k <= nPerDisc; ++k) {
            const Vector3d p = pB + (pA - pB) * (static_cast<double>(k) / nPerDisc);
            int node = loNode;
            if (k < nPerDisc) {
                FeNodeSpec n;
                n.name = d.name + "#" + std::to_string(k);
                n.position = p;
                n.orientation = discTriad;
                node = m.spec.addNode(n);
            }
            FeBeamSpec b;
            b.name = d.name + "/" + std::to_string(k);
            b.a.node = prev;
            b.a.point = prevPoint;
            b.b.node = node;
            b.b.point = p;
            b.E = fd.E;
            b.G = fd.G;
            b.A = fd.A;
            b.Iy = fd.Iy;
            b.Iz = fd.Iz;
            b.J = fd.J;
            b.density = parameters.discDensity;
            b.shearCoefficient = parameters.discShearCoefficient;
            b.axis2 = anterior;
            b.group = static_cast<int>(m.discs.size());
            m.spec.beams.push_back(b);
            prev = node;
            prevPoint = p;
        }
        m.discs.push_back(fd);

        if (options.ligaments) {
            const auto lit = parameters.ligaments.find(d.name);
            if (lit != parameters.ligaments.end()) {
                const Landmarks lu = up.landmarksWorld();
                const Landmarks ll = lo.landmarksWorld();
                const std::pair<int, double> ligs[] = {
                    {2, lit->second.cc}, {3, lit->second.dd}, {4, lit->second.ee}};
                const char* names[] = {"C-C", "D-D", "E-E"};
                for (int q = 0; q < 3; ++q) {
                    const int idx = ligs[q].first;
                    const double k = ligs[q].second;
                    if (!(k > 0) || !defined(lu[idx]) || !defined(ll[idx])) {
                        continue;
                    }
                    const double L0 = (lu[idx] - ll[idx]).norm();
                    if (!(L0 > 1e-4)) {
                        continue;
                    }
                    FeTrussSpec t;
                    t.name = d.name + " " + names[q];
                    t.a.node = upNode;
                    t.a.point = lu[idx];
                    t.b.node = loNode;
                    t.b.point = ll[idx];
                    t.EA = k * L0;
                    t.tensionOnly = true;
                    t.toeStrain = parameters.ligamentToeStrain;
                    t.group = static_cast<int>(m.discs.size()) - 1;
                    m.ligaments.push_back({t.name, static_cast<int>(m.spec.trusses.size())});
                    m.spec.trusses.push_back(t);
                }
            }
        }
    }
    if (m.discs.size() + 2 != m.bodies.size()) {
        throw FeModelError(
            "anatomy: expected one disc between each pair of adjacent levels from '" +
            options.topLevel + "' to the sacrum");
    }

    // Quasi-rigid sacrum-pelvis beam.
    {
        const int sNode = m.nodeOf("Sacrum");
        const int pNode = m.nodeOf("Pelvis");
        FeBeamSpec b;
        b.name = "Sacrum-Pelvis (quasi-rigid)";
        b.a.node = sNode;
        b.b.node = pNode;
        const double r = parameters.sacropelvicRadius;
        b.E = parameters.sacropelvicE;
        b.G = b.E / 2.6;
        b.A = kPi * r * r;
        b.Iy = kPi * std::pow(r, 4) / 4;
        b.Iz = b.Iy;
        b.J = 2 * b.Iy;
        b.axis2 = Vector3d::UnitX();
        m.sacropelvicBeam = static_cast<int>(m.spec.beams.size());
        m.spec.beams.push_back(b);
    }
    return m;
}

} // namespace spine::engine
