#include "widgets/view_layers/spine_view_scene.h"

namespace spine::widgets {

Eigen::Isometry3d SpineViewScene::displayedPose(int level) const {
    if (level < 0 || level >= static_cast<int>(spine.vertebrae.size()))
        return Eigen::Isometry3d::Identity();
    if (static_cast<std::size_t>(level) >= displayedPoses.size())
        return spine.vertebrae[static_cast<std::size_t>(level)].X_WV;
    return displayedPoses[static_cast<std::size_t>(level)];
}

Eigen::Isometry3d SpineViewScene::restPose(int level) const {
    if (level < 0 || level >= static_cast<int>(spine.vertebrae.size()))
        return Eigen::Isometry3d::Identity();
    return spine.vertebrae[static_cast<std::size_t>(level)].X_WV;
}

bool SpineViewScene::outsideModel(int level) const {
    return deformed && level >= 0 && static_cast<std::size_t>(level) < inModel.size() &&
           !inModel[static_cast<std::size_t>(level)];
}

bool SpineViewScene::isScanned(int level) const {
    return level >= 0 && static_cast<std::size_t>(level) < scanned.size() &&
           scanned[static_cast<std::size_t>(level)];
}

void SpineViewScene::resetDisplay() {
    displayedPoses.clear();
    for (const engine::Vertebra& v : spine.vertebrae)
        displayedPoses.push_back(v.X_WV);
    deformed = false;
    inModel.clear();
    levelColours.clear();
}

} // namespace spine::widgets
