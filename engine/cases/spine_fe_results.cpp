#include "engine/cases/spine_fe_results.h"

#include "engine/fe/beam_element.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/so3.h"
#include "engine/fe/truss_element.h"

namespace spine::engine {

void SpineFeResults::compute(const SpineFeModel& spine, const FeModel& model, const FeState& state,
                             FeWorkspace& ws, SpineResults& out) {
    FeAssembler::Options opt;
    opt.tangent = false;
    FeAssembler::assemble(model, state, ws, opt);
    out.energies = ws.energies;
    out.energies.kinetic = FeAssembler::kineticEnergy(model, state);

    out.vertebrae.clear();
    for (const SpineFeBody& b : spine.bodies) {
        const auto n = static_cast<std::size_t>(b.node);
        VertebraResult v;
        v.name = b.name;
        v.position = state.x[n];
        v.orientation = state.R[n];
        v.translation = state.u[n];
        v.rotation = logSo3(state.R[n] * model.R0[n].transpose());
        out.vertebrae.push_back(v);
    }

    out.discs.clear();
    for (const SpineFeDisc& d : spine.discs) {
        const int e = d.firstBeam + d.beamCount / 2;
        const FeBeam& b = model.beams[static_cast<std::size_t>(e)];
        const auto n0 = static_cast<std::size_t>(b.end[0].node);
        const auto n1 = static_cast<std::size_t>(b.end[1].node);
        const Eigen::Vector3d p0 = state.x[n0] + state.R[n0] * b.end[0].offset;
        const Eigen::Vector3d p1 = state.x[n1] + state.R[n1] * b.end[1].offset;
        const Eigen::Matrix3d T0 = state.R[n0] * b.Q[0];
        const Eigen::Matrix3d T1 = state.R[n1] * b.Q[1];
        Vector12d g;
        evaluateBeam(b.section, p0, T0, p1, T1, g, nullptr);
        // The upper part acts on the element at end a with force g_a, moment g_a(th).
        const Eigen::Vector3d F = g.segment<3>(0);
        const Eigen::Vector3d M = g.segment<3>(3);
        // Disc frame: X = local axis 2 (anterior), Y = -axis 1 (superior), Z = X x Y.
        Eigen::Matrix3d D;
        D.col(0) = T0.col(1);
        D.col(1) = -T0.col(0);
        D.col(2) = D.col(0).cross(D.col(1));
        const Eigen::Vector3d f = D.transpose() * F;
        const Eigen::Vector3d m = D.transpose() * M;
        DiscResult r;
        r.name = d.name;
        // The force on the lower part from the upper part is -F (element end a receives F).
        r.axialForce = f.y();
        r.shearAnterior = -f.x();
        r.shearLateral = -f.z();
        r.torsion = -m.y();
        r.lateralMoment = -m.x();
        r.flexionMoment = -m.z();
        out.discs.push_back(r);
    }

    out.ligaments.clear();
    for (const SpineFeLigament& l : spine.ligaments) {
        const FeTruss& t = model.trusses[static_cast<std::size_t>(l.truss)];
        const Eigen::Vector3d p0 = FeAssembler::pointOf(model, state, t.end[0]);
        const Eigen::Vector3d p1 = FeAssembler::pointOf(model, state, t.end[1]);
        const TrussResult tr = evaluateTrussChord(p1 - p0, t.EA, t.L0, t.tensionOnly, nullptr,
                                                  t.toeStrain, t.pretension);
        out.ligaments.push_back({l.name, tr.force, (tr.length - t.L0) / t.L0});
    }

    out.reactions.clear();
    for (std::size_t n = 0; n < model.fixed.size(); ++n) {
        bool any = false;
        for (bool f : model.fixed[n]) {
            any = any || f;
        }
        if (!any) {
            continue;
        }
        ReactionResult r;
        r.node = model.spec().nodes[n].name;
        const auto i = static_cast<Eigen::Index>(6 * n);
        const Eigen::Matrix<double, 6, 1> rf = ws.fint.segment<6>(i) - ws.fext.segment<6>(i);
        for (int k = 0; k < 6; ++k) {
            const double v = model.fixed[n][static_cast<std::size_t>(k)] ? rf(k) : 0.0;
            if (k < 3) {
                r.force(k) = v;
            } else {
                r.moment(k - 3) = v;
            }
        }
        out.reactions.push_back(r);
    }
}

} // namespace spine::engine
