#include "engine/fe/fe_state.h"

#include "engine/fe/fe_simd.h"

#include <algorithm>

namespace spine::engine {

FeState FeState::initial(const FeModel& model, double loadScale) {
    FeState s;
    s.x = model.X0;
    s.u.assign(model.X0.size(), Eigen::Vector3d::Zero());
    s.R = model.R0;
    s.v = Eigen::VectorXd::Zero(model.dofCount());
    s.a = Eigen::VectorXd::Zero(model.dofCount());
    s.loadScale = loadScale;
    for (const FeSpringSpec& sp : model.spec().springs) {
        s.springTarget.push_back(sp.target);
        s.springStiffness.push_back(sp.stiffness);
    }
    return s;
}

void FeState::assign(const FeState& other) {
    assignConfiguration(other);
    simd::copy(v.data(), other.v.data(), static_cast<std::size_t>(v.size()));
    simd::copy(a.data(), other.a.data(), static_cast<std::size_t>(a.size()));
}

void FeState::assignConfiguration(const FeState& other) {
    const std::size_t n = x.size();
    if (n > 0) { // vector copies (no rep-string memcpy)
        simd::copy(x.front().data(), other.x.front().data(), 3 * n);
        simd::copy(u.front().data(), other.u.front().data(), 3 * n);
        simd::copy(R.front().data(), other.R.front().data(), 9 * n);
    }
    assignInputs(other);
}

void FeState::assignInputs(const FeState& other) {
    time = other.time;
    loadScale = other.loadScale;
    std::copy(other.springTarget.begin(), other.springTarget.end(), springTarget.begin());
    std::copy(other.springStiffness.begin(), other.springStiffness.end(), springStiffness.begin());
}

} // namespace spine::engine
