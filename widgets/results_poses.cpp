#include "widgets/results_poses.h"

#include "engine/fe/so3.h"

#include <string>
#include <unordered_map>

namespace spine::widgets {

namespace {

std::unordered_map<std::string, const engine::VertebraResult*>
byName(const engine::SpineResults& results) {
    std::unordered_map<std::string, const engine::VertebraResult*> map;
    for (const engine::VertebraResult& v : results.vertebrae)
        map.emplace(v.name, &v);
    return map;
}

} // namespace

std::vector<Eigen::Isometry3d> deformedLevelPoses(const engine::SpineAnatomy& anatomy,
                                                  const engine::SpineResults& results) {
    const auto map = byName(results);
    std::vector<Eigen::Isometry3d> poses;
    poses.reserve(anatomy.vertebrae.size());
    for (const engine::Vertebra& v : anatomy.vertebrae) {
        const auto it = map.find(v.name);
        if (it == map.end()) {
            poses.push_back(v.X_WV);
            continue;
        }
        const engine::VertebraResult& r = *it->second;
        const Eigen::Vector3d c0 = r.position - r.translation;
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = engine::expSo3(r.rotation);
        T.translation() = c0 + r.translation - T.linear() * c0;
        poses.push_back(T * v.X_WV);
    }
    return poses;
}

Eigen::Isometry3d magnifiedPose(const Eigen::Isometry3d& X0, const Eigen::Isometry3d& X1,
                                double scale) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d theta = engine::logSo3(X1.linear() * X0.linear().transpose());
    X.linear() = engine::expSo3(scale * theta) * X0.linear();
    X.translation() = X0.translation() + scale * (X1.translation() - X0.translation());
    return X;
}

std::vector<bool> levelsInResults(const engine::SpineAnatomy& anatomy,
                                  const engine::SpineResults& results) {
    const auto map = byName(results);
    std::vector<bool> out;
    out.reserve(anatomy.vertebrae.size());
    for (const engine::Vertebra& v : anatomy.vertebrae)
        out.push_back(map.count(v.name) > 0);
    return out;
}

std::vector<double> levelDisplacements(const engine::SpineAnatomy& anatomy,
                                       const engine::SpineResults& results) {
    const auto map = byName(results);
    std::vector<double> out;
    out.reserve(anatomy.vertebrae.size());
    for (const engine::Vertebra& v : anatomy.vertebrae) {
        const auto it = map.find(v.name);
        out.push_back(it == map.end() ? 0.0 : it->second->translation.norm());
    }
    return out;
}

} // namespace spine::widgets
