#include "engine/fe/fe_model.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_workspace.h"
#include "engine/fe/so3.h"
#include "engine/fe/sparse_ldlt.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::string where(const std::string& kind, std::size_t i, const std::string& name) {
    std::ostringstream s;
    s << kind << "[" << i << "]";
    if (!name.empty()) {
        s << " '" << name << "'";
    }
    return s.str();
}

bool finite(const Vector3d& v) {
    return v.allFinite();
}

FeEnd makeEnd(const FeModelSpec& spec, const FeAttachment& at, const std::string& what) {
    if (at.node < 0 || at.node >= static_cast<int>(spec.nodes.size())) {
        throw FeModelError(what + ": node index " + std::to_string(at.node) + " out of range");
    }
    const FeNodeSpec& n = spec.nodes[static_cast<std::size_t>(at.node)];
    FeEnd e;
    e.node = at.node;
    if (finite(at.point)) {
        e.offset = n.orientation.transpose() * (at.point - n.position);
    }
    return e;
}

Vector3d pointOf(const FeModelSpec& spec, const FeEnd& e) {
    const FeNodeSpec& n = spec.nodes[static_cast<std::size_t>(e.node)];
    return n.position + n.orientation * e.offset;
}

const char* kDofNames[6] = {"translation X",    "translation Y",    "translation Z",
                            "rotation about X", "rotation about Y", "rotation about Z"};

} // namespace

std::shared_ptr<const FeModel> FeModel::compile(const FeModelSpec& spec) {
    auto model = std::shared_ptr<FeModel>(new FeModel());
    model->m_spec = spec;
    model->build();
    model->checkConstrained();
    return model;
}

int FeModel::valueIndex(int dofI, int dofJ) const {
    const int i = dofToFree[static_cast<std::size_t>(dofI)];
    const int j = dofToFree[static_cast<std::size_t>(dofJ)];
    if (i < 0 || j < 0 || i > j) {
        return -1;
    }
    const int* outer = pattern.outerIndexPtr();
    const int* inner = pattern.innerIndexPtr();
    const int* b = inner + outer[j];
    const int* e = inner + outer[j + 1];
    const int* it = std::lower_bound(b, e, i);
    if (it == e || *it != i) {
        return -1;
    }
    return static_cast<int>(it - inner);
}

void FeModel::build() {
    const FeModelSpec& spec = m_spec;
    const std::size_t nn = spec.nodes.size();
    if (nn == 0) {
        throw FeModelError("nodes: the model has no node");
    }
    X0.resize(nn);
    R0.resize(nn);
    mass.assign(nn, 0.0);
    inertiaBody.assign(nn, Matrix3d::Zero());
    for (std::size_t i = 0; i < nn; ++i) {
        const FeNodeSpec& n = spec.nodes[i];
        if (!finite(n.position)) {
            throw FeModelError(where("nodes", i, n.name) + ".position is not finite");
        }
        const Matrix3d& R = n.orientation;
        if (!R.allFinite() || (R.transpose() * R - Matrix3d::Identity()).norm() > 1e-6 ||
            R.determinant() < 0) {
            throw FeModelError(where("nodes", i, n.name) + ".orientation is not a rotation");
        }
        if (!(n.mass >= 0)) {
            throw FeModelError(where("nodes", i, n.name) + ".mass must be >= 0");
        }
        X0[i] = n.position;
        R0[i] = R;
        mass[i] = n.mass;
        inertiaBody[i] = 0.5 * (n.inertia + n.inertia.transpose());
    }

    // Beams.
    for (std::size_t e = 0; e < spec.beams.size(); ++e) {
        const FeBeamSpec& b = spec.beams[e];
        const std::string w = where("beams", e, b.name);
        FeBeam fb;
        fb.spec = static_cast<int>(e);
        fb.end[0] = makeEnd(spec, b.a, w + ".a");
        fb.end[1] = makeEnd(spec, b.b, w + ".b");
        const Vector3d pa = pointOf(spec, fb.end[0]);
        const Vector3d pb = pointOf(spec, fb.end[1]);
        const double L = (pb - pa).norm();
        if (!(L > 1e-9)) {
            throw FeModelError(w + ": zero length");
        }
        for (const auto& [v, n] :
             {std::pair{b.E, "E"}, std::pair{b.G, "G"}, std::pair{b.A, "A"}, std::pair{b.Iy, "Iy"},
              std::pair{b.Iz, "Iz"}, std::pair{b.J, "J"}}) {
            if (!(v > 0) || !std::isfinite(v)) {
                throw FeModelError(w + "." + n + " must be > 0");
            }
        }
        if (!(b.shearCoefficient >= 0) || !std::isfinite(b.shearCoefficient)) {
            throw FeModelError(w + ".shearCoefficient must be >= 0 (0: Euler-Bernoulli)");
        }
        const Vector3d refChord = X0[static_cast<std::size_t>(fb.end[1].node)] -
                                  X0[static_cast<std::size_t>(fb.end[0].node)] +
                                  R0[static_cast<std::size_t>(fb.end[1].node)] * fb.end[1].offset -
                                  R0[static_cast<std::size_t>(fb.end[0].node)] * fb.end[0].offset;
        const Vector3d e1 = refChord.normalized();
        Vector3d e2 = b.axis2 - b.axis2.dot(e1) * e1;
        if (e2.norm() < 1e-6) {
            e2 = e1.unitOrthogonal();
        }
        e2.normalize();
        Matrix3d T;
        T.col(0) = e1;
        T.col(1) = e2;
        T.col(2) = e1.cross(e2);
        fb.Q[0] = R0[static_cast<std::size_t>(fb.end[0].node)].transpose() * T;
        fb.Q[1] = R0[static_cast<std::size_t>(fb.end[1].node)].transpose() * T;
        fb.nodeChord0 = X0[static_cast<std::size_t>(fb.end[1].node)] -
                        X0[static_cast<std::size_t>(fb.end[0].node)];
        // The reference chord as the assembler computes it (stress-free to round-off of l, not of
        // the absolute coordinates).
        const Vector3d chord = fb.nodeChord0 +
                               R0[static_cast<std::size_t>(fb.end[1].node)] * fb.end[1].offset -
                               R0[static_cast<std::size_t>(fb.end[0].node)] * fb.end[0].offset;
        fb.section.L0 = chord.norm();
        fb.section.EA = b.E * b.A;
        fb.section.GJ = b.G * b.J;
        fb.section.EIy = b.E * b.Iy;
        fb.section.EIz = b.E * b.Iz;
        if (b.shearCoefficient > 0) {
            const double kGAL2 = b.shearCoefficient * b.G * b.A * fb.section.L0 * fb.section.L0;
            fb.section.phi2 = 12.0 * fb.section.EIy / kGAL2;
            fb.section.phi3 = 12.0 * fb.section.EIz / kGAL2;
        }
        fb.stiffness = beamStiffness(fb.section);
        for (int k = 0; k < 2; ++k) {
            // A triad that is the node frame to round-off is taken as exactly the node frame (the
            // assembler then skips the product R Q).
            if ((fb.Q[k] - Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14) {
                fb.Q[k].setIdentity();
                fb.identityQ[k] = true;
            }
            fb.offset[k] = fb.end[k].offset.squaredNorm() > 0;
        }
        beams.push_back(fb);
        if (b.density > 0) {
            const double m = b.density * b.A * L;
            for (int k = 0; k < 2; ++k) {
                const auto n = static_cast<std::size_t>(fb.end[k].node);
                mass[n] += 0.5 * m;
                // Lumped rotational inertia: half-element rotary inertia about the node, isotropic.
                const double j = 0.5 * m * (L * L / 12.0 + (b.Iy + b.Iz) / b.A);
                inertiaBody[n] += j * Matrix3d::Identity();
            }
        }
    }

    for (std::size_t e = 0; e < spec.trusses.size(); ++e) {
        const FeTrussSpec& t = spec.trusses[e];
        const std::string w = where("trusses", e, t.name);
        FeTruss ft;
        ft.spec = static_cast<int>(e);
        ft.end[0] = makeEnd(spec, t.a, w + ".a");
        ft.end[1] = makeEnd(spec, t.b, w + ".b");
        ft.nodeChord0 = X0[static_cast<std::size_t>(ft.end[1].node)] -
                        X0[static_cast<std::size_t>(ft.end[0].node)];
        const double L =
            (ft.nodeChord0 + R0[static_cast<std::size_t>(ft.end[1].node)] * ft.end[1].offset -
             R0[static_cast<std::size_t>(ft.end[0].node)] * ft.end[0].offset)
                .norm();
        ft.L0 = t.restLength > 0 ? t.restLength : L;
        if (!(ft.L0 > 1e-9)) {
            throw FeModelError(w + ": zero rest length");
        }
        if (!(t.pretension >= 0) || !std::isfinite(t.pretension)) {
            throw FeModelError(w + ".pretension must be >= 0");
        }
        if (!(t.EA > 0 || (t.EA == 0 && t.pretension > 0)) || !std::isfinite(t.EA)) {
            throw FeModelError(w + ".EA must be > 0");
        }
        ft.pretension = t.pretension;
        ft.EA = t.EA;
        ft.tensionOnly = t.tensionOnly;
        ft.toeStrain = std::max(0.0, t.toeStrain);
        trusses.push_back(ft);
    }

    for (std::size_t i = 0; i < spec.forces.size(); ++i) {
        const FeForceSpec& f = spec.forces[i];
        FeForce ff;
        ff.at = makeEnd(spec, f.at, where("forces", i, ""));
        if (!finite(f.force)) {
            throw FeModelError(where("forces", i, "") + ".force is not finite");
        }
        ff.follower = f.follower;
        ff.force = f.follower
                       ? Vector3d(R0[static_cast<std::size_t>(ff.at.node)].transpose() * f.force)
                       : f.force;
        forces.push_back(ff);
    }
    for (std::size_t i = 0; i < spec.moments.size(); ++i) {
        const FeMomentSpec& m = spec.moments[i];
        if (m.node < 0 || m.node >= static_cast<int>(nn)) {
            throw FeModelError(where("moments", i, "") + ".node out of range");
        }
        if (!finite(m.moment)) {
            throw FeModelError(where("moments", i, "") + ".moment is not finite");
        }
        FeMoment fm;
        fm.node = m.node;
        fm.follower = m.follower;
        fm.moment = m.follower
                        ? Vector3d(R0[static_cast<std::size_t>(m.node)].transpose() * m.moment)
                        : m.moment;
        moments.push_back(fm);
    }
    for (std::size_t i = 0; i < spec.springs.size(); ++i) {
        FeSpring s;
        s.at = makeEnd(spec, spec.springs[i].at, where("springs", i, spec.springs[i].name));
        springs.push_back(s);
    }

    // Constraints.
    fixed.assign(nn, std::array<bool, 6>{});
    prescribed.assign(nn, std::array<double, 6>{});
    for (std::size_t i = 0; i < spec.constraints.size(); ++i) {
        const FeConstraintSpec& c = spec.constraints[i];
        if (c.node < 0 || c.node >= static_cast<int>(nn)) {
            throw FeModelError(where("constraints", i, "") + ".node out of range");
        }
        const auto n = static_cast<std::size_t>(c.node);
        bool rotValue = false;
        bool allRot = true;
        for (int k = 0; k < 6; ++k) {
            if (c.fixed[static_cast<std::size_t>(k)]) {
                fixed[n][static_cast<std::size_t>(k)] = true;
                prescribed[n][static_cast<std::size_t>(k)] = c.value[static_cast<std::size_t>(k)];
                if (k >= 3 && c.value[static_cast<std::size_t>(k)] != 0.0) {
                    rotValue = true;
                }
            } else if (k >= 3) {
                allRot = false;
            }
        }
        if (rotValue && !allRot) {
            throw FeModelError(where("constraints", i, "") +
                               ": a prescribed non-zero rotation needs all three rotations fixed");
        }
    }
    for (int k = 0; k < 6; ++k) {
        if (!std::isfinite(spec.gravity[k % 3]) && k < 3) {
            throw FeModelError("gravity is not finite");
        }
    }
    if (spec.rayleighAlpha < 0 || spec.rayleighBeta < 0) {
        throw FeModelError("rayleighAlpha/rayleighBeta must be >= 0");
    }

    // Free DOFs and node adjacency.
    const int ndof = 6 * static_cast<int>(nn);
    std::vector<int> natural(static_cast<std::size_t>(ndof), -1);
    int nfree = 0;
    std::vector<int> freeDofs;
    for (int d = 0; d < ndof; ++d) {
        if (!fixed[static_cast<std::size_t>(d / 6)][static_cast<std::size_t>(d % 6)]) {
            natural[static_cast<std::size_t>(d)] = nfree++;
            freeDofs.push_back(d);
        }
    }
    m_freeCount = nfree;
    if (nfree == 0) {
        throw FeModelError("constraints: every DOF is fixed; nothing to solve");
    }
    std::vector<std::pair<int, int>> nodePairs;
    for (std::size_t n = 0; n < nn; ++n) {
        nodePairs.emplace_back(static_cast<int>(n), static_cast<int>(n));
    }
    for (const FeBeam& b : beams) {
        nodePairs.emplace_back(b.end[0].node, b.end[1].node);
    }
    for (const FeTruss& t : trusses) {
        nodePairs.emplace_back(t.end[0].node, t.end[1].node);
    }
    std::vector<Eigen::Triplet<double, int>> trip;
    for (const auto& [a, b] : nodePairs) {
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 6; ++j) {
                const int fi = natural[static_cast<std::size_t>(6 * a + i)];
                const int fj = natural[static_cast<std::size_t>(6 * b + j)];
                if (fi >= 0 && fj >= 0) {
                    trip.emplace_back(fi, fj, 1.0);
                    trip.emplace_back(fj, fi, 1.0);
                }
            }
        }
    }
    SparseMatrix full(nfree, nfree);
    full.setFromTriplets(trip.begin(), trip.end());
    full.makeCompressed();
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    amd(full, pinv);
    std::vector<int> perm(static_cast<std::size_t>(nfree));
    if (pinv.size() == nfree) {
        const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p = pinv.inverse();
        for (int i = 0; i < nfree; ++i) {
            perm[static_cast<std::size_t>(i)] = p.indices()(i);
        }
    } else {
        for (int i = 0; i < nfree; ++i) {
            perm[static_cast<std::size_t>(i)] = i;
        }
    }
    dofToFree.assign(static_cast<std::size_t>(ndof), -1);
    freeToDof.assign(static_cast<std::size_t>(nfree), -1);
    for (int d = 0; d < ndof; ++d) {
        const int f = natural[static_cast<std::size_t>(d)];
        if (f >= 0) {
            dofToFree[static_cast<std::size_t>(d)] = perm[static_cast<std::size_t>(f)];
            freeToDof[static_cast<std::size_t>(perm[static_cast<std::size_t>(f)])] = d;
        }
    }
    std::vector<Eigen::Triplet<double, int>> upper;
    for (const auto& t : trip) {
        const int i = perm[static_cast<std::size_t>(t.row())];
        const int j = perm[static_cast<std::size_t>(t.col())];
        if (i <= j) {
            upper.emplace_back(i, j, 0.0);
        }
    }
    pattern = SparseMatrix(nfree, nfree);
    pattern.setFromTriplets(upper.begin(), upper.end());
    pattern.makeCompressed();
    std::fill(pattern.valuePtr(), pattern.valuePtr() + pattern.nonZeros(), 0.0);

    auto fillMap = [&](int n0, int n1, std::vector<int>& map) {
        for (int i = 0; i < 12; ++i) {
            const int di = 6 * (i < 6 ? n0 : n1) + i % 6;
            for (int j = 0; j < 12; ++j) {
                const int dj = 6 * (j < 6 ? n0 : n1) + j % 6;
                map.push_back(valueIndex(di, dj));
            }
        }
    };
    for (const FeBeam& b : beams) {
        fillMap(b.end[0].node, b.end[1].node, beamMap);
    }
    for (const FeTruss& t : trusses) {
        fillMap(t.end[0].node, t.end[1].node, trussMap);
    }
    for (std::size_t n = 0; n < nn; ++n) {
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 6; ++j) {
                nodeMap.push_back(
                    valueIndex(static_cast<int>(6 * n) + i, static_cast<int>(6 * n) + j));
            }
        }
    }
    nonSymmetricTangent = !moments.empty();
    for (const FeForce& f : forces) {
        nonSymmetricTangent = nonSymmetricTangent || f.follower;
    }
    buildBlockStructure();
    std::vector<char> laneBeam(beams.size(), 0);
    buildLaneAssembly(laneBeam);
    // Batches in beam order (consecutive beams of a chain side by side), without offsets first:
    // all beams for the forces alone, the beams but the lane beams with the tangent.
    auto batchesOf = [this](const std::vector<char>& skip) {
        std::vector<FeBeamBatch> out;
        for (const bool withOffsets : {false, true}) {
            bool open = false;
            for (std::size_t e = 0; e < beams.size(); ++e) {
                const FeBeam& b = beams[e];
                if ((b.offset[0] || b.offset[1]) != withOffsets || skip[e]) {
                    continue;
                }
                if (!open || out.back().count == 4) {
                    out.emplace_back();
                    open = true;
                }
                FeBeamBatch& batch = out.back();
                batch.beam[static_cast<std::size_t>(batch.count++)] = static_cast<int>(e);
            }
        }
        return out;
    };
    beamBatches = batchesOf(laneBeam);
    forceBatches = laneBeamBatches.empty() ? std::vector<FeBeamBatch>()
                                           : batchesOf(std::vector<char>(beams.size(), 0));
    auto fillBatch = [this](FeBeamBatch& batch) {
        for (int l = 0; l < 4; ++l) {
            const int e = batch.beam[static_cast<std::size_t>(std::min(l, batch.count - 1))];
            batch.beam[static_cast<std::size_t>(l)] = e;
            const BeamStiffness& k = beams[static_cast<std::size_t>(e)].stiffness;
            const double v[7] = {k.L0, k.axial, k.torsion, k.y11, k.y12, k.z11, k.z12};
            for (int q = 0; q < 7; ++q) {
                batch.stiffness[static_cast<std::size_t>(q)][static_cast<std::size_t>(l)] = v[q];
            }
        }
    };
    for (FeBeamBatch& batch : beamBatches) {
        fillBatch(batch);
    }
    for (FeLaneBeamBatch& lb : laneBeamBatches) {
        fillBatch(lb.batch);
    }
    for (FeBeamBatch& batch : forceBatches) {
        fillBatch(batch);
    }
    // First writes of the assembly (in its order: the batches lane by lane, then the trusses):
    // a beam that first touches a block stores into it (every beam scatters through the chord
    // path, offset beams too); every other block (fill, first touched by a truss, which may be
    // slack) is zeroed before the assembly.
    {
        std::vector<char> touched(static_cast<std::size_t>(blocks.blockCount), 0);
        zeroBlocks.clear();
        auto touch = [&](int block, bool canStore, bool& first) {
            first = false;
            if (block < 0 || touched[static_cast<std::size_t>(block)]) {
                return;
            }
            touched[static_cast<std::size_t>(block)] = 1;
            if (canStore) {
                first = true;
            } else {
                zeroBlocks.push_back(block);
            }
        };
        for (const FeBeamBatch& batch : beamBatches) {
            for (int l = 0; l < batch.count; ++l) {
                const auto e = static_cast<std::size_t>(batch.beam[static_cast<std::size_t>(l)]);
                FeElementBlocks& eb = beamBlocks[e];
                touch(eb.diag0, true, eb.first0);
                touch(eb.diag1, true, eb.first1);
                touch(eb.off, true, eb.firstOff);
            }
        }
        for (FeElementBlocks& eb : trussBlocks) {
            touch(eb.diag0, false, eb.first0);
            touch(eb.diag1, false, eb.first1);
            touch(eb.off, false, eb.firstOff);
        }
        for (int b = 0; b < blocks.blockCount; ++b) {
            if (!touched[static_cast<std::size_t>(b)]) {
                zeroBlocks.push_back(b);
            }
        }
        std::sort(zeroBlocks.begin(), zeroBlocks.end());
    }
    fixedDofs.clear();
    freeMask.assign(static_cast<std::size_t>(ndof), 1.0);
    for (int d = 0; d < ndof; ++d) {
        if (dofToFree[static_cast<std::size_t>(d)] < 0) {
            fixedDofs.push_back(d);
            freeMask[static_cast<std::size_t>(d)] = 0.0;
        }
    }
    isotropicInertia.assign(nn, -1.0);
    for (std::size_t n = 0; n < nn; ++n) {
        const Matrix3d& J = inertiaBody[n];
        if ((J - J(0, 0) * Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0) {
            isotropicInertia[n] = J(0, 0);
        }
    }
    constrainedNodes.clear();
    for (std::size_t n = 0; n < nn; ++n) {
        if (std::any_of(fixed[n].begin(), fixed[n].end(), [](bool f) { return f; })) {
            constrainedNodes.push_back(static_cast<int>(n));
        }
    }
    massDiagonal.assign(6 * nn, 0.0);
    anisotropicNodes.clear();
    for (std::size_t n = 0; n < nn; ++n) {
        const double j = isotropicInertia[n];
        for (std::size_t k = 0; k < 3; ++k) {
            massDiagonal[6 * n + k] = mass[n];
            massDiagonal[6 * n + 3 + k] = j >= 0 ? j : 0.0;
        }
        if (j < 0) {
            anisotropicNodes.push_back(static_cast<int>(n));
        }
    }
    // Masses by step (isotropic rotational inertias: the disc nodes).
    laneMasses.clear();
    massInLanes.assign(static_cast<std::size_t>(blocks.positions), 0);
    for (const FeBlockStructure::LaneGroup& g : blocks.laneGroups) {
        for (int k = 0; k < g.steps && g.assembled; ++k) {
            LaneMass lm;
            lm.step = g.firstStep + k;
            bool isotropic = true;
            for (int l = 0; l < g.lanes; ++l) {
                const auto n = static_cast<std::size_t>(
                    blocks.order[static_cast<std::size_t>(g.first + k * g.lanes + l)]);
                lm.mass[static_cast<std::size_t>(l)] = mass[n];
                lm.inertia[static_cast<std::size_t>(l)] = isotropicInertia[n];
                isotropic = isotropic && isotropicInertia[n] >= 0;
            }
            if (isotropic) {
                laneMasses.push_back(lm);
                for (int l = 0; l < g.lanes; ++l) {
                    massInLanes[static_cast<std::size_t>(g.first + k * g.lanes + l)] = 1;
                }
            }
        }
    }
    // The lane groups' fill blocks with their anchors are never read nor written by the
    // symmetric factorisation (it carries them in vectors): they stay zero, not zeroed per step;
    // so do the node blocks of an assembled group's pivots that only its beams and masses touch
    // (those go to the group's input) and their blocks with the next pivot.
    if (!nonSymmetricTangent) {
        std::vector<char> laneFill(static_cast<std::size_t>(blocks.blockCount), 0);
        for (int p = 0; p < blocks.lanePositions; ++p) {
            if (blocks.laneAnchorBlock[static_cast<std::size_t>(p)] < 0) {
                const int s0 = blocks.nbrStart[static_cast<std::size_t>(p)];
                laneFill[static_cast<std::size_t>(blocks.nbrBlock[static_cast<std::size_t>(
                    s0 + blocks.laneAnchorSlot[static_cast<std::size_t>(p)])])] = 1;
            }
        }
        for (const FeBlockStructure::LaneGroup& g : blocks.laneGroups) {
            if (!g.assembled) {
                continue;
            }
            for (int k = 0; k < g.steps; ++k) {
                for (int l = 0; l < g.lanes; ++l) {
                    const int p = g.first + k * g.lanes + l;
                    if (!blocks.laneDiagTerms[static_cast<std::size_t>(p)]) {
                        laneFill[static_cast<std::size_t>(p)] = 1;
                    }
                    if (k + 1 < g.steps) {
                        laneFill[static_cast<std::size_t>(
                            blocks.laneNextBlock[static_cast<std::size_t>(p)])] = 1;
                    }
                }
            }
        }
        zeroBlocks.erase(
            std::remove_if(zeroBlocks.begin(), zeroBlocks.end(),
                           [&](int b) { return laneFill[static_cast<std::size_t>(b)] != 0; }),
            zeroBlocks.end());
    }
    inertiaBodyInv.resize(nn);
    for (std::size_t n = 0; n < nn; ++n) {
        const double d = inertiaBody[n].determinant();
        inertiaBodyInv[n] = d > 0 ? Matrix3d(inertiaBody[n].inverse()) : Matrix3d::Zero();
    }
}

void FeModel::buildLaneAssembly(std::vector<char>& laneBeam) {
    FeBlockStructure& bs = blocks;
    laneBeamBatches.clear();
    bs.laneDiagTerms.assign(static_cast<std::size_t>(bs.lanePositions), 0);
    const std::size_t nn = X0.size();
    // Per node: the beams and trusses at it.
    std::vector<std::vector<int>> beamsAt(nn), trussesAt(nn);
    for (std::size_t e = 0; e < beams.size(); ++e) {
        for (const FeEnd& end : beams[e].end) {
            beamsAt[static_cast<std::size_t>(end.node)].push_back(static_cast<int>(e));
        }
    }
    for (std::size_t e = 0; e < trusses.size(); ++e) {
        for (const FeEnd& end : trusses[e].end) {
            trussesAt[static_cast<std::size_t>(end.node)].push_back(static_cast<int>(e));
        }
    }
    std::vector<char> loaded(nn, 0);
    for (const FeSpring& sp : springs) {
        loaded[static_cast<std::size_t>(sp.at.node)] = 1;
    }
    for (const FeForce& f : forces) {
        loaded[static_cast<std::size_t>(f.at.node)] = 1;
    }
    for (const FeMoment& m : moments) {
        loaded[static_cast<std::size_t>(m.node)] = 1;
    }
    int step = 0;
    for (FeBlockStructure::LaneGroup& g : bs.laneGroups) {
        g.firstStep = step;
        step += g.steps;
        g.assembled = false;
        if (nonSymmetricTangent) {
            continue;
        }
        auto nodeAt = [&](int k, int l) {
            return bs.order[static_cast<std::size_t>(g.first + k * g.lanes + l)];
        };
        // The one beam from pivot (k, l) to pivot (k + 1, l): no offsets, end 0 at (k, l), no
        // other element between the two nodes. -1 if there is none such.
        auto laneBeamOf = [&](int k, int l) {
            const int n0 = nodeAt(k, l);
            const int n1 = nodeAt(k + 1, l);
            int found = -1;
            for (const int e : beamsAt[static_cast<std::size_t>(n0)]) {
                const FeBeam& b = beams[static_cast<std::size_t>(e)];
                const bool joins = (b.end[0].node == n0 && b.end[1].node == n1) ||
                                   (b.end[0].node == n1 && b.end[1].node == n0);
                if (!joins) {
                    continue;
                }
                if (found >= 0 || b.end[0].node != n0 || b.offset[0] || b.offset[1]) {
                    return -1;
                }
                found = e;
            }
            for (const int t : trussesAt[static_cast<std::size_t>(n0)]) {
                const FeTruss& tr = trusses[static_cast<std::size_t>(t)];
                if (tr.end[0].node == n1 || tr.end[1].node == n1) {
                    return -1;
                }
            }
            return found;
        };
        bool ok = g.steps >= 2; // (every pivot's input is then first written by a beam)
        for (int p = g.first; p < g.first + g.lanes * g.steps && ok; ++p) {
            ok = bs.partialIndex[static_cast<std::size_t>(p)] < 0;
        }
        for (int k = 0; k + 1 < g.steps && ok; ++k) {
            for (int l = 0; l < g.lanes && ok; ++l) {
                ok = laneBeamOf(k, l) >= 0;
            }
        }
        if (!ok) {
            continue;
        }
        g.assembled = true;
        for (int k = 0; k + 1 < g.steps; ++k) {
            for (int h = 0; 4 * h < g.lanes; ++h) {
                FeLaneBeamBatch lb;
                lb.step = g.firstStep + k;
                lb.half = h;
                lb.firstOfRun = k == 0;
                for (int l = 4 * h; l < std::min(g.lanes, 4 * h + 4); ++l) {
                    const int e = laneBeamOf(k, l);
                    laneBeam[static_cast<std::size_t>(e)] = 1;
                    lb.batch.beam[static_cast<std::size_t>(lb.batch.count)] = e;
                    lb.laneMask[static_cast<std::size_t>(lb.batch.count)] = 1.0;
                    ++lb.batch.count;
                }
                laneBeamBatches.push_back(lb);
            }
        }
    }
    // The other terms of the assembled groups' pivot blocks.
    for (const FeBlockStructure::LaneGroup& g : bs.laneGroups) {
        if (!g.assembled) {
            continue;
        }
        for (int p = g.first; p < g.first + g.lanes * g.steps; ++p) {
            const auto n = static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)]);
            bool terms = loaded[n] != 0 || !trussesAt[n].empty();
            for (const int e : beamsAt[n]) {
                terms = terms || !laneBeam[static_cast<std::size_t>(e)];
            }
            bs.laneDiagTerms[static_cast<std::size_t>(p)] = terms ? 1 : 0;
        }
    }
}

void FeModel::buildBlockStructure(bool withLaneGroups) {
    const std::size_t nn = X0.size();
    FeBlockStructure& bs = blocks;
    bs = FeBlockStructure();
    bs.nodes = static_cast<int>(nn);
    std::vector<char> inSystem(nn, 0);
    for (std::size_t n = 0; n < nn; ++n) {
        for (int k = 0; k < 6; ++k) {
            inSystem[n] = inSystem[n] || !fixed[n][static_cast<std::size_t>(k)];
        }
    }
    // Node graph of the element couplings.
    std::vector<std::set<int>> adj(nn);
    auto couple = [&](int a, int b) {
        if (a != b && inSystem[static_cast<std::size_t>(a)] &&
            inSystem[static_cast<std::size_t>(b)]) {
            adj[static_cast<std::size_t>(a)].insert(b);
            adj[static_cast<std::size_t>(b)].insert(a);
        }
    };
    for (const FeBeam& b : beams) {
        couple(b.end[0].node, b.end[1].node);
    }
    for (const FeTruss& t : trusses) {
        couple(t.end[0].node, t.end[1].node);
    }
    const std::vector<std::set<int>> graph = adj;
    std::vector<char> done(nn, 0);
    for (std::size_t n = 0; n < nn; ++n) {
        done[n] = inSystem[n] ? 0 : 1;
    }
    // Eliminates v symbolically from adj (its neighbours become a clique).
    auto eliminateNode = [](std::vector<std::set<int>>& g, int v) {
        const std::vector<int> nb(g[static_cast<std::size_t>(v)].begin(),
                                  g[static_cast<std::size_t>(v)].end());
        for (const int a : nb) {
            auto& sa = g[static_cast<std::size_t>(a)];
            sa.erase(v);
            for (const int b : nb) {
                if (b != a) {
                    sa.insert(b);
                }
            }
        }
        return nb;
    };
    // Lane groups (FeBlockStructure::LaneGroup) first: the paths of nodes with exactly two
    // neighbours between two other nodes in the system (a disc's chain of beam nodes between
    // its vertebrae), each eliminated from one end (its anchor; no fill but the coupling of each
    // pivot's successor with the anchor), up to kLanes paths of one length side by side.
    std::vector<int> laneOrder;
    std::vector<int> groupLanes, groupSteps;
    if (withLaneGroups) {
        struct Run {
            std::vector<int> nodes; // from the anchor's end
        };
        std::vector<Run> runs;
        std::vector<char> seen(nn, 0);
        std::vector<char> plain(nn, 1); // only beams without offsets at the node
        for (const FeBeam& b : beams) {
            for (int k = 0; k < 2; ++k) {
                if (b.offset[static_cast<std::size_t>(k)]) {
                    plain[static_cast<std::size_t>(b.end[static_cast<std::size_t>(k)].node)] = 0;
                }
            }
        }
        for (const FeTruss& t : trusses) {
            plain[static_cast<std::size_t>(t.end[0].node)] = 0;
            plain[static_cast<std::size_t>(t.end[1].node)] = 0;
        }
        auto plainBeamNode = [&plain](int v) { return plain[static_cast<std::size_t>(v)] != 0; };
        auto interior = [&](int v) {
            return inSystem[static_cast<std::size_t>(v)] &&
                   graph[static_cast<std::size_t>(v)].size() == 2;
        };
        for (std::size_t v0 = 0; v0 < nn; ++v0) {
            const int v = static_cast<int>(v0);
            if (seen[v0] || !interior(v)) {
                continue;
            }
            // Walk to both ends of v's path.
            std::vector<int> path{v};
            seen[v0] = 1;
            std::array<int, 2> ends{-1, -1};
            for (int side = 0; side < 2; ++side) {
                int prev = v;
                int cur = *std::next(graph[v0].begin(), side);
                std::vector<int> part;
                while (interior(cur) && !seen[static_cast<std::size_t>(cur)]) {
                    seen[static_cast<std::size_t>(cur)] = 1;
                    part.push_back(cur);
                    const auto& nb = graph[static_cast<std::size_t>(cur)];
                    const int next = *nb.begin() == prev ? *std::next(nb.begin()) : *nb.begin();
                    prev = cur;
                    cur = next;
                }
                ends[static_cast<std::size_t>(side)] = interior(cur) ? -1 : cur; // -1: a cycle
                if (side == 0) {
                    path.insert(path.begin(), part.rbegin(), part.rend());
                } else {
                    path.insert(path.end(), part.begin(), part.end());
                }
            }
            if (ends[0] < 0 || ends[1] < 0) {
                continue; // a cycle
            }
            if (ends[0] == ends[1]) { // a loop through one node: an end node of the path opens it
                if (path.size() < 2) {
                    continue;
                }
                // Preferably the one with more than plain beams (the vertebra, with its
                // ligaments and offset disc beams), so the rest is a chain of beam nodes.
                if (!plainBeamNode(path.front())) {
                    ends[0] = path.front();
                    path.erase(path.begin());
                } else {
                    ends[1] = path.back();
                    path.pop_back();
                }
            }
            if (ends[1] < ends[0]) { // from the end at the lower node number
                std::reverse(path.begin(), path.end());
            }
            runs.push_back(Run{std::move(path)});
        }
        // Groups of up to kLanes runs of one length; a group of fewer than three runs is left
        // to the node-by-node elimination (an 8-wide step costs about three single pivots).
        std::stable_sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) {
            return x.nodes.size() > y.nodes.size();
        });
        constexpr std::size_t kMinLanes = 3;
        for (std::size_t i = 0; i < runs.size();) {
            std::size_t j = i;
            while (j < runs.size() && runs[j].nodes.size() == runs[i].nodes.size() &&
                   j - i < static_cast<std::size_t>(FeBlockStructure::kLanes)) {
                ++j;
            }
            if (j - i >= kMinLanes) {
                for (std::size_t k = 0; k < runs[i].nodes.size(); ++k) {
                    for (std::size_t r = i; r < j; ++r) {
                        laneOrder.push_back(runs[r].nodes[k]);
                    }
                }
                groupLanes.push_back(static_cast<int>(j - i));
                groupSteps.push_back(static_cast<int>(runs[i].nodes.size()));
            }
            i = j;
        }
        for (const int v : laneOrder) {
            eliminateNode(adj, v);
            done[static_cast<std::size_t>(v)] = 1;
        }
    }
    // Minimum-degree elimination of the rest (exact degrees with fill; ties: alternately the
    // highest and the lowest node index, so that chains of beam nodes go before the nodes they
    // join and are eliminated from both ends at once: two independent halves meeting in the
    // middle, same fill, which halves the dependency chain of their factorisation and solve).
    std::vector<int> mdOrder;
    for (bool highest = true;; highest = !highest) {
        std::size_t best = nn;
        for (std::size_t k = 0; k < nn; ++k) {
            const std::size_t v = highest ? nn - 1 - k : k;
            if (!done[v] && (best == nn || adj[v].size() < adj[best].size())) {
                best = v;
            }
        }
        if (best == nn) {
            break;
        }
        done[best] = 1;
        mdOrder.push_back(static_cast<int>(best));
        eliminateNode(adj, static_cast<int>(best));
    }
    // An equivalent order of the rest (same fill): its nodes sorted by their level in the
    // elimination tree (leaves 0, a parent above all its children), ties by the minimum-degree
    // position. Nodes of one level are independent, so consecutive eliminations (and solve
    // steps) of independent chains interleave and the CPU overlaps their dependency chains.
    {
        std::vector<int> full = laneOrder;
        full.insert(full.end(), mdOrder.begin(), mdOrder.end());
        std::vector<int> pos(nn, -1);
        for (std::size_t p = 0; p < full.size(); ++p) {
            pos[static_cast<std::size_t>(full[p])] = static_cast<int>(p);
        }
        std::vector<std::set<int>> g = graph;
        std::vector<int> level(nn, 0);
        for (const int v : full) {
            const std::vector<int> nb = eliminateNode(g, v);
            int parent = -1; // the first-eliminated later neighbour
            for (const int a : nb) {
                if (parent < 0 ||
                    pos[static_cast<std::size_t>(a)] < pos[static_cast<std::size_t>(parent)]) {
                    parent = a;
                }
            }
            if (parent >= 0) {
                level[static_cast<std::size_t>(parent)] =
                    std::max(level[static_cast<std::size_t>(parent)],
                             level[static_cast<std::size_t>(v)] + 1);
            }
        }
        std::stable_sort(mdOrder.begin(), mdOrder.end(), [&](int x, int y) {
            return level[static_cast<std::size_t>(x)] < level[static_cast<std::size_t>(y)];
        });
    }
    bs.order = laneOrder;
    bs.order.insert(bs.order.end(), mdOrder.begin(), mdOrder.end());
    // Symbolic elimination in that order: each node's later neighbours, fill included.
    std::vector<std::vector<int>> later; // per position
    {
        std::vector<std::set<int>> g = graph;
        for (const int v : bs.order) {
            later.push_back(eliminateNode(g, v));
        }
    }
    bs.positions = static_cast<int>(bs.order.size());
    bs.position.assign(nn, -1);
    for (int p = 0; p < bs.positions; ++p) {
        bs.position[static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)])] = p;
    }
    // Off-diagonal blocks (rows: the later-eliminated node), numbered after the diagonal ones.
    std::map<std::pair<int, int>, int> blockOf; // (later position, earlier position) -> block
    int next = bs.positions;
    bs.nbrStart.assign(1, 0);
    for (int p = 0; p < bs.positions; ++p) {
        std::vector<int> nbPos;
        for (const int a : later[static_cast<std::size_t>(p)]) {
            nbPos.push_back(bs.position[static_cast<std::size_t>(a)]);
        }
        std::sort(nbPos.begin(), nbPos.end());
        for (const int q : nbPos) {
            bs.nbrPos.push_back(q);
            bs.nbrBlock.push_back(next);
            blockOf[{q, p}] = next++;
        }
        bs.nbrStart.push_back(static_cast<int>(bs.nbrPos.size()));
        bs.maxNeighbours = std::max(bs.maxNeighbours, static_cast<int>(nbPos.size()));
    }
    bs.blockCount = next;
    // Schur-complement updates: eliminating p subtracts L_a V_b^T from block (a, b), a later
    // than or equal to b.
    bs.updStart.assign(1, 0);
    for (int p = 0; p < bs.positions; ++p) {
        const int s0 = bs.nbrStart[static_cast<std::size_t>(p)];
        const int cnt = bs.nbrStart[static_cast<std::size_t>(p) + 1] - s0;
        for (int ka = 0; ka < cnt; ++ka) {
            for (int kb = 0; kb <= ka; ++kb) {
                const int a = bs.nbrPos[static_cast<std::size_t>(s0 + ka)];
                const int b = bs.nbrPos[static_cast<std::size_t>(s0 + kb)];
                const int target = a == b ? a : blockOf.at({a, b}); // sorted: a > b
                bs.upd.insert(bs.upd.end(), {ka, kb, target});
            }
        }
        bs.updStart.push_back(static_cast<int>(bs.upd.size()));
    }
    auto elementBlocks = [&](int n0, int n1) {
        FeElementBlocks eb;
        const int p0 = bs.position[static_cast<std::size_t>(n0)];
        const int p1 = bs.position[static_cast<std::size_t>(n1)];
        eb.diag0 = p0;
        eb.diag1 = p1;
        if (p0 >= 0 && p1 >= 0 && p0 != p1) {
            eb.offRowsEnd1 = p1 > p0;
            eb.off = eb.offRowsEnd1 ? blockOf.at({p1, p0}) : blockOf.at({p0, p1});
        }
        return eb;
    };
    beamBlocks.clear();
    for (const FeBeam& b : beams) {
        beamBlocks.push_back(elementBlocks(b.end[0].node, b.end[1].node));
    }
    trussBlocks.clear();
    for (const FeTruss& t : trusses) {
        trussBlocks.push_back(elementBlocks(t.end[0].node, t.end[1].node));
    }
    // Partially fixed nodes and the blocks to mask.
    bs.maskStart.assign(1, 0);
    bs.partialIndex.assign(static_cast<std::size_t>(bs.positions), -1);
    for (int p = 0; p < bs.positions; ++p) {
        const auto& fx = fixed[static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)])];
        if (std::none_of(fx.begin(), fx.end(), [](bool f) { return f; })) {
            continue;
        }
        bs.partialIndex[static_cast<std::size_t>(p)] = static_cast<int>(bs.partialNodes.size());
        bs.partialNodes.push_back(p);
        bs.partialFixed.push_back(fx);
        for (const auto& [key, block] : blockOf) {
            if (key.first == p || key.second == p) {
                bs.maskBlock.push_back(block);
                bs.maskRow.push_back(key.first == p ? 1 : 0);
            }
        }
        bs.maskStart.push_back(static_cast<int>(bs.maskBlock.size()));
    }
    // The lane groups' positions, checked against the structure (any mismatch: no groups).
    int first = 0;
    bs.laneAnchorSlot.clear();
    bs.laneAnchorEdge.clear();
    for (std::size_t g = 0; g < groupLanes.size(); ++g) {
        FeBlockStructure::LaneGroup group;
        group.first = first;
        group.lanes = groupLanes[g];
        group.steps = groupSteps[g];
        bs.laneGroups.push_back(group);
        first += group.lanes * group.steps;
    }
    bs.lanePositions = first;
    // A lane pivot's only earlier neighbour is its run's previous pivot (the first has none).
    std::vector<int> earlierNeighbours(static_cast<std::size_t>(bs.positions), 0);
    for (const int q : bs.nbrPos) {
        ++earlierNeighbours[static_cast<std::size_t>(q)];
    }
    bool lanesValid = true;
    for (const FeBlockStructure::LaneGroup& g : bs.laneGroups) {
        for (int p = g.first; p < g.first + g.lanes * g.steps; ++p) {
            lanesValid = lanesValid && earlierNeighbours[static_cast<std::size_t>(p)] ==
                                           (p < g.first + g.lanes ? 0 : 1);
        }
    }
    for (const FeBlockStructure::LaneGroup& g : bs.laneGroups) {
        for (int k = 0; k < g.steps && lanesValid; ++k) {
            for (int l = 0; l < g.lanes && lanesValid; ++l) {
                const int p = g.first + k * g.lanes + l;
                const int s0 = bs.nbrStart[static_cast<std::size_t>(p)];
                if (bs.nbrStart[static_cast<std::size_t>(p) + 1] - s0 != 2) {
                    lanesValid = false;
                    break;
                }
                const int q0 = bs.nbrPos[static_cast<std::size_t>(s0)];
                const int q1 = bs.nbrPos[static_cast<std::size_t>(s0) + 1];
                int slot = 1; // for the last pivot: the run's anchor, found from the previous
                if (k + 1 < g.steps) {
                    lanesValid = q0 == p + g.lanes && q1 >= bs.lanePositions;
                } else {
                    lanesValid = q0 >= bs.lanePositions && q1 >= bs.lanePositions;
                }
                if (k > 0 && lanesValid) {
                    const int prev = p - g.lanes;
                    const int anchor = bs.nbrPos[static_cast<std::size_t>(
                        bs.nbrStart[static_cast<std::size_t>(prev)] +
                        bs.laneAnchorSlot[static_cast<std::size_t>(prev)])];
                    slot = anchor == q0 ? 0 : anchor == q1 ? 1 : -1;
                    lanesValid = slot >= 0 && (k + 1 == g.steps || slot == 1);
                }
                if (!lanesValid) {
                    break;
                }
                bs.laneAnchorSlot.push_back(slot);
                const int anchorNode = bs.order[static_cast<std::size_t>(slot == 0 ? q0 : q1)];
                bs.laneAnchorEdge.push_back(
                    graph[static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)])].count(
                        anchorNode) != 0
                        ? 1
                        : 0);
            }
        }
    }
    if (!lanesValid) {
        buildBlockStructure(false);
        return;
    }
    for (int p = 0; p < bs.lanePositions; ++p) {
        const int s0 = bs.nbrStart[static_cast<std::size_t>(p)];
        const int slot = bs.laneAnchorSlot[static_cast<std::size_t>(p)];
        bs.laneNextBlock.push_back(bs.nbrBlock[static_cast<std::size_t>(s0 + 1 - slot)]);
        bs.laneAnchorBlock.push_back(bs.laneAnchorEdge[static_cast<std::size_t>(p)] != 0
                                         ? bs.nbrBlock[static_cast<std::size_t>(s0 + slot)]
                                         : -1);
    }
}

void FeModel::checkConstrained() const {
    // Rigid-body motions not prevented by the constraints: null space of the fixed-DOF rows of the
    // six rigid modes (about the centroid of the nodes).
    const std::size_t nn = X0.size();
    Vector3d c = Vector3d::Zero();
    for (const Vector3d& x : X0) {
        c += x;
    }
    c /= static_cast<double>(nn);
    std::vector<Eigen::Matrix<double, 1, 6>> rows;
    for (std::size_t n = 0; n < nn; ++n) {
        const Vector3d r = X0[n] - c;
        for (int k = 0; k < 6; ++k) {
            if (!fixed[n][static_cast<std::size_t>(k)]) {
                continue;
            }
            Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
            if (k < 3) {
                row(k) = 1.0;
                // translation of node from rotation w about c: w x r -> component k
                const Matrix3d S = -skew(r); // w x r = -[r]x w
                row.tail<3>() = S.row(k);
            } else {
                row(k) = 1.0;
            }
            rows.push_back(row);
        }
    }
    std::ostringstream msg;
    Eigen::MatrixXd A(static_cast<Eigen::Index>(std::max<std::size_t>(rows.size(), 1)), 6);
    A.setZero();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        A.row(static_cast<Eigen::Index>(i)) = rows[i];
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::VectorXd sv = svd.singularValues();
    double scale = 1.0;
    for (const Vector3d& x : X0) {
        scale = std::max(scale, (x - c).norm());
    }
    std::vector<std::string> freeMotions;
    for (int k = 0; k < 6; ++k) {
        const double s = k < sv.size() && rows.size() > static_cast<std::size_t>(k) ? sv(k) : 0.0;
        if (s < 1e-9 * scale) {
            const Eigen::Matrix<double, 6, 1> mode = svd.matrixV().col(k);
            std::ostringstream m;
            const Vector3d t = mode.head<3>();
            const Vector3d w = mode.tail<3>();
            if (w.norm() < 1e-9) {
                int i = 0;
                t.cwiseAbs().maxCoeff(&i);
                m << "rigid translation along (" << t.x() << ", " << t.y() << ", " << t.z() << ")";
                if (t.cwiseAbs()(i) > 0.999) {
                    m.str("");
                    m << "rigid " << kDofNames[i];
                }
            } else {
                const Vector3d axis = w.normalized();
                // point on the axis: c + (w x t)/|w|^2
                const Vector3d p = c + w.cross(t) / w.squaredNorm();
                m << "rigid rotation about axis (" << axis.x() << ", " << axis.y() << ", "
                  << axis.z() << ") through (" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
            }
            freeMotions.push_back(m.str());
        }
    }
    if (!freeMotions.empty()) {
        msg << "under-constrained model: free motions: ";
        for (std::size_t i = 0; i < freeMotions.size(); ++i) {
            msg << (i ? "; " : "") << freeMotions[i];
        }
        throw FeModelError(msg.str());
    }

    // Mechanisms: zero pivots of the reference tangent.
    FeState state = FeState::initial(*this, 0.0);
    for (double& k : state.springStiffness) {
        k = 0;
    }
    FeWorkspace ws(*this);
    FeAssembler::Options opt;
    opt.sparseTangent = true;
    FeAssembler::assemble(*this, state, ws, opt);
    Eigen::VectorXd diag(ws.K.cols());
    for (int j = 0; j < ws.K.cols(); ++j) {
        diag(j) = std::abs(ws.K.coeff(j, j));
    }
    SparseLdlt solver;
    solver.analyze(ws.K);
    const bool ok = solver.factorize(ws.K);
    const Eigen::VectorXd& d = solver.pivots();
    std::vector<std::string> mech;
    for (Eigen::Index i = 0; i < d.size(); ++i) {
        if (!ok || std::abs(d(i)) <= 1e-13 * diag(i)) {
            const int dof = freeToDof[static_cast<std::size_t>(i)];
            const std::string& name = m_spec.nodes[static_cast<std::size_t>(dof / 6)].name;
            mech.push_back("node " + std::to_string(dof / 6) +
                           (name.empty() ? "" : " '" + name + "'") + " " + kDofNames[dof % 6]);
            if (mech.size() >= 6 || !ok) {
                break;
            }
        }
    }
    if (!mech.empty()) {
        msg << "under-constrained model: free motions (mechanism) at ";
        for (std::size_t i = 0; i < mech.size(); ++i) {
            msg << (i ? "; " : "") << mech[i];
        }
        throw FeModelError(msg.str());
    }
}

} // namespace spine::engine
