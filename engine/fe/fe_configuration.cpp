#include "engine/fe/fe_configuration.h"

#include "engine/fe/so3.h"

namespace spine::engine {

void FeConfiguration::applyIncrement(const FeModel& model, FeState& state,
                                     const Eigen::VectorXd& delta, double alpha) {
    const std::size_t nn = state.x.size();
    for (std::size_t n = 0; n < nn; ++n) {
        Eigen::Vector3d dx = Eigen::Vector3d::Zero();
        Eigen::Vector3d dth = Eigen::Vector3d::Zero();
        bool any = false;
        for (int k = 0; k < 6; ++k) {
            const int f = model.dofToFree[6 * n + static_cast<std::size_t>(k)];
            if (f >= 0) {
                any = true;
                if (k < 3) {
                    dx(k) = alpha * delta(f);
                } else {
                    dth(k - 3) = alpha * delta(f);
                }
            }
        }
        if (any) {
            state.u[n] += dx;
            state.x[n] = model.X0[n] + state.u[n];
            if (dth.squaredNorm() > 0) {
                state.R[n] = expSo3(dth) * state.R[n];
                orthonormalize(state.R[n]);
            }
        }
    }
}

void FeConfiguration::applyIncrement6n(const FeModel& model, FeState& state,
                                       const Eigen::VectorXd& delta6n, double alpha) {
    const FeBlockStructure& bs = model.blocks;
    for (int p = 0; p < bs.positions; ++p) {
        const auto n = static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)]);
        const auto i = static_cast<Eigen::Index>(6 * n);
        Eigen::Vector3d dx = alpha * delta6n.segment<3>(i);
        Eigen::Vector3d dth = alpha * delta6n.segment<3>(i + 3);
        if (bs.partialIndex[static_cast<std::size_t>(p)] >= 0) {
            for (int k = 0; k < 3; ++k) {
                if (model.fixed[n][static_cast<std::size_t>(k)]) {
                    dx(k) = 0;
                }
                if (model.fixed[n][static_cast<std::size_t>(k) + 3]) {
                    dth(k) = 0;
                }
            }
        }
        state.u[n] += dx;
        state.x[n] = model.X0[n] + state.u[n];
        if (dth.squaredNorm() > 0) {
            state.R[n] = expSo3(dth) * state.R[n];
            orthonormalize(state.R[n]);
        }
    }
}

void FeConfiguration::maskFixed(const FeModel& model, Eigen::VectorXd& v6n) {
    for (const int d : model.fixedDofs) {
        v6n(d) = 0;
    }
}

void FeConfiguration::imposeConstraints(const FeModel& model, FeState& state) {
    const double lambda = state.loadScale;
    for (std::size_t i = 0; i < model.constrainedNodes.size(); ++i) {
        const auto n = static_cast<std::size_t>(model.constrainedNodes[i]);
        const auto& fx = model.fixed[n];
        const auto& val = state.prescribed[i];
        for (int k = 0; k < 3; ++k) {
            if (fx[static_cast<std::size_t>(k)]) {
                state.u[n](k) = lambda * val[static_cast<std::size_t>(k)];
                state.x[n](k) = model.X0[n](k) + state.u[n](k);
            }
        }
        if (fx[3] && fx[4] && fx[5]) {
            const Eigen::Vector3d th(val[3], val[4], val[5]);
            state.R[n] = expSo3(lambda * th) * model.R0[n];
        }
    }
}

void FeConfiguration::gatherResidual(const FeModel& model, const Eigen::VectorXd& full6n,
                                     Eigen::VectorXd& free) {
    for (std::size_t f = 0; f < model.freeToDof.size(); ++f) {
        free(static_cast<Eigen::Index>(f)) = full6n(model.freeToDof[f]);
    }
}

} // namespace spine::engine
