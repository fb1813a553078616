#include "engine/fe/fe_state.h"

#include "engine/fe/fe_simd.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace spine::engine {
namespace {

bool sameBits(const void* a, const void* b, std::size_t bytes) {
    return bytes == 0 || std::memcmp(a, b, bytes) == 0;
}

template <class T>
bool sameVectors(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && sameBits(a.data(), b.data(), a.size() * sizeof(T));
}

bool sameEnds(const std::vector<FeEnd>& a, const std::vector<FeEnd>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) { // member by member (FeEnd has padding)
        if (a[i].node != b[i].node || !sameBits(a[i].offset.data(), b[i].offset.data(), 24)) {
            return false;
        }
    }
    return true;
}

} // namespace

void FeLoadInputs::assignLoads(const FeLoadInputs& other) {
    loadScale = other.loadScale;
    std::copy(other.forceAt.begin(), other.forceAt.end(), forceAt.begin());
    std::copy(other.force.begin(), other.force.end(), force.begin());
    std::copy(other.momentNode.begin(), other.momentNode.end(), momentNode.begin());
    std::copy(other.moment.begin(), other.moment.end(), moment.begin());
    std::copy(other.springAt.begin(), other.springAt.end(), springAt.begin());
    std::copy(other.springTarget.begin(), other.springTarget.end(), springTarget.begin());
    std::copy(other.springStiffness.begin(), other.springStiffness.end(), springStiffness.begin());
}

bool FeLoadInputs::sameLoads(const FeLoadInputs& other) const {
    return sameBits(&loadScale, &other.loadScale, sizeof(double)) &&
           sameVectors(springStiffness, other.springStiffness) &&
           sameVectors(springTarget, other.springTarget) && sameEnds(springAt, other.springAt) &&
           sameVectors(force, other.force) && sameEnds(forceAt, other.forceAt) &&
           sameVectors(moment, other.moment) && sameVectors(momentNode, other.momentNode);
}

FeState FeState::initial(const FeModel& model, double loadScale) {
    FeState s;
    s.x = model.X0;
    s.u.assign(model.X0.size(), Eigen::Vector3d::Zero());
    s.R = model.R0;
    s.v = Eigen::VectorXd::Zero(model.dofCount());
    s.a = Eigen::VectorXd::Zero(model.dofCount());
    s.loadScale = loadScale;
    for (const FeForce& f : model.forces) {
        s.forceAt.push_back(f.at);
        s.force.push_back(f.force);
    }
    for (const FeMoment& m : model.moments) {
        s.momentNode.push_back(m.node);
        s.moment.push_back(m.moment);
    }
    for (std::size_t i = 0; i < model.springs.size(); ++i) {
        const FeSpringSpec& sp = model.spec().springs[i];
        s.springAt.push_back(model.springs[i].at);
        s.springTarget.push_back(sp.target);
        s.springStiffness.push_back(sp.stiffness);
    }
    for (const int n : model.constrainedNodes) {
        s.prescribed.push_back(model.prescribed[static_cast<std::size_t>(n)]);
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
    assignLoads(other);
    std::copy(other.prescribed.begin(), other.prescribed.end(), prescribed.begin());
}

FeEnd FeState::attachment(int node, const Eigen::Vector3d& p) const {
    FeEnd e;
    e.node = node;
    const auto n = static_cast<std::size_t>(node);
    e.offset = R[n].transpose() * (p - x[n]);
    return e;
}

std::array<double, 6>* FeState::prescribedOf(const FeModel& model, int node) {
    const auto it =
        std::lower_bound(model.constrainedNodes.begin(), model.constrainedNodes.end(), node);
    if (it == model.constrainedNodes.end() || *it != node) {
        return nullptr;
    }
    return &prescribed[static_cast<std::size_t>(it - model.constrainedNodes.begin())];
}

std::string FeState::checkInputs(const FeModel& model) const {
    const int nn = model.nodeCount();
    auto count = [](const char* what, std::size_t have, std::size_t want) {
        return have == want ? std::string()
                            : std::string(what) + ": " + std::to_string(have) +
                                  " entries for the model's " + std::to_string(want);
    };
    for (const std::string& e :
         {count("forceAt", forceAt.size(), model.forces.size()),
          count("force", force.size(), model.forces.size()),
          count("momentNode", momentNode.size(), model.moments.size()),
          count("moment", moment.size(), model.moments.size()),
          count("springAt", springAt.size(), model.springs.size()),
          count("springTarget", springTarget.size(), model.springs.size()),
          count("springStiffness", springStiffness.size(), model.springs.size()),
          count("prescribed", prescribed.size(), model.constrainedNodes.size())}) {
        if (!e.empty()) {
            return e;
        }
    }
    auto node = [nn](const char* what, std::size_t i, int n) {
        return n == -1 || (n >= 0 && n < nn)
                   ? std::string()
                   : std::string(what) + "[" + std::to_string(i) + "].node " + std::to_string(n) +
                         " is not a node of the model";
    };
    auto finite = [](const char* what, std::size_t i, const Eigen::Vector3d& value) {
        return value.allFinite() ? std::string()
                                 : std::string(what) + "[" + std::to_string(i) + "] is not finite";
    };
    for (std::size_t i = 0; i < forceAt.size(); ++i) {
        for (const std::string& e :
             {node("forceAt", i, forceAt[i].node), finite("forceAt.offset", i, forceAt[i].offset),
              finite("force", i, force[i])}) {
            if (!e.empty()) {
                return e;
            }
        }
    }
    for (std::size_t i = 0; i < momentNode.size(); ++i) {
        const int n = momentNode[i];
        if (n != -1 && (n < 0 || n >= nn)) {
            return "momentNode[" + std::to_string(i) + "] " + std::to_string(n) +
                   " is not a node of the model";
        }
        if (const std::string e = finite("moment", i, moment[i]); !e.empty()) {
            return e;
        }
    }
    for (std::size_t i = 0; i < springAt.size(); ++i) {
        for (const std::string& e : {node("springAt", i, springAt[i].node),
                                     finite("springAt.offset", i, springAt[i].offset),
                                     finite("springTarget", i, springTarget[i])}) {
            if (!e.empty()) {
                return e;
            }
        }
        if (!(springStiffness[i] >= 0) || !std::isfinite(springStiffness[i])) {
            return "springStiffness[" + std::to_string(i) + "] must be >= 0";
        }
    }
    for (std::size_t i = 0; i < prescribed.size(); ++i) {
        for (const double value : prescribed[i]) {
            if (!std::isfinite(value)) {
                return "prescribed[" + std::to_string(i) + "] is not finite";
            }
        }
    }
    if (!std::isfinite(loadScale)) {
        return "loadScale is not finite";
    }
    return {};
}

} // namespace spine::engine
