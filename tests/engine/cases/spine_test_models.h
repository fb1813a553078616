// Spine models the engine/cases tests share.
#pragma once

#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_fe_model.h"

namespace spine::engine {

/// The default spine, pelvis fixed, with the chapter's 40 N posterior->anterior force on T1
/// (fixed in the T1 frame if `follower`).
inline SpineFeModel spineWithT1Force(int elementsPerDisc, bool follower = false) {
    SpineFeOptions opt;
    opt.elementsPerDisc = elementsPerDisc;
    SpineFeModel m =
        buildSpineFeModel(buildSpine(defaultSpineSpec()), SpineFeParameters::loadDefault(), opt);
    m.fixPelvis();
    FeForceSpec f;
    f.at.node = m.nodeOf("T1");
    f.force = Eigen::Vector3d(40.0, 0, 0);
    f.follower = follower;
    m.spec.forces.push_back(f);
    return m;
}

} // namespace spine::engine
