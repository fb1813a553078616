// ResultsLayer on a real renderer (Xvfb): magnified displayed poses, the ghost of what moved (with
// the anatomy layer's meshes at rest), the displacement colour map and its scalar bar, visibility.
#include "layer_test_scene.h"

#include "widgets/results_poses.h"
#include "widgets/view_layers/anatomy_layer.h"
#include "widgets/view_layers/layer_props.h"
#include "widgets/view_layers/results_layer.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include <memory>

using spine::tests::actorPose;
using spine::tests::LayerTestScene;
using spine::widgets::AnatomyLayer;
using spine::widgets::ResultsLayer;

namespace {

/// The anatomy and results layers attached to one scene, as SpineView attaches them.
struct Layers {
    explicit Layers(LayerTestScene& t) : results(anatomy) {
        anatomy.attach(t.context());
        results.attach(t.context());
    }
    AnatomyLayer anatomy;
    ResultsLayer results;
};

/// The rest poses with level `level` moved by `d_m` and turned by `angle` about Z.
std::vector<Eigen::Isometry3d> movedPoses(const LayerTestScene& t, int level,
                                          const Eigen::Vector3d& d_m, double angle = 0.0) {
    std::vector<Eigen::Isometry3d> X;
    for (const auto& v : t.scene.spine.vertebrae)
        X.push_back(v.X_WV);
    Eigen::Isometry3d& Xl = X[static_cast<std::size_t>(level)];
    Xl.translation() += d_m;
    Xl.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * Xl.linear();
    return X;
}

} // namespace

TEST(ResultsLayer, DisplayedPosesAreMagnified) {
    LayerTestScene t;
    Layers l(t);
    const int t1 = t.level("T1");
    EXPECT_FALSE(l.results.isDeformed());
    const auto X = movedPoses(t, t1, {0.004, 0, 0}, 0.01);
    l.results.setDeformation(X, 3.0, false);
    EXPECT_TRUE(l.results.isDeformed());
    const auto shown = l.results.displayedPoses();
    ASSERT_EQ(shown.size(), t.scene.levelCount());
    const Eigen::Isometry3d expected =
        spine::widgets::magnifiedPose(t.scene.restPose(t1), X[static_cast<std::size_t>(t1)], 3.0);
    EXPECT_LT((shown[static_cast<std::size_t>(t1)].matrix() - expected.matrix()).norm(), 1e-15);
    EXPECT_LT((shown[0].matrix() - t.scene.restPose(0).matrix()).norm(), 1e-15);
    // Poses for another spine (another count): not deformed.
    l.results.setDeformation({Eigen::Isometry3d::Identity()}, 1.0, true);
    EXPECT_FALSE(l.results.isDeformed());
    EXPECT_FALSE(l.results.ghostShown());
    l.results.setDeformation(X, std::nan(""), false);
    EXPECT_EQ(l.results.magnification(), 1.0);
}

TEST(ResultsLayer, GhostOfWhatMovedAtRest) {
    LayerTestScene t;
    Layers l(t);
    const int t1 = t.level("T1");
    l.results.setDeformation(movedPoses(t, t1, {0.004, 0, 0}), 1.0, true);
    t.scene.displayedPoses = l.results.displayedPoses();
    t.scene.deformed = true;
    l.anatomy.posesChanged();
    l.results.posesChanged();
    // T1 and its two discs.
    const auto ghosts = l.results.ghostActors();
    ASSERT_EQ(ghosts.size(), 3u);
    EXPECT_LT((actorPose(ghosts.front()).matrix() - t.scene.restPose(t1).matrix()).norm(), 1e-12);
    for (vtkActor* g : ghosts) {
        EXPECT_TRUE(t.renderer()->HasViewProp(g));
        EXPECT_LT(g->GetProperty()->GetOpacity(), 0.5);
        EXPECT_FALSE(g->GetPickable());
    }
    EXPECT_TRUE(t.renderer()->GetUseDepthPeeling());
    // Discs hidden: no disc ghosts.
    l.anatomy.setDiscsVisible(false);
    l.results.posesChanged();
    EXPECT_EQ(l.results.ghostActors().size(), 1u);
    // Hidden layer: the ghost is hidden.
    l.results.setVisible(false);
    EXPECT_FALSE(l.results.ghostActors().front()->GetVisibility());
    l.results.setVisible(true);
    EXPECT_TRUE(l.results.ghostActors().front()->GetVisibility());
    t.render();
    // No ghost asked: none, and depth peeling off again.
    l.results.setDeformation(movedPoses(t, t1, {0.004, 0, 0}), 1.0, false);
    l.results.posesChanged();
    EXPECT_TRUE(l.results.ghostActors().empty());
    EXPECT_FALSE(t.renderer()->GetUseDepthPeeling());
    // A new spine forgets the results.
    l.results.setDeformation(movedPoses(t, t1, {0.004, 0, 0}), 1.0, true);
    l.results.setDisplacement(std::vector<double>(t.scene.levelCount(), 0.001));
    l.results.spineChanged();
    EXPECT_FALSE(l.results.isDeformed());
    EXPECT_FALSE(l.results.colouredByDisplacement());
    EXPECT_TRUE(l.results.ghostActors().empty());
    EXPECT_FALSE(l.results.scalarBar()->GetVisibility());
}

TEST(ResultsLayer, ColourMapAndScalarBar) {
    LayerTestScene t;
    Layers l(t);
    vtkScalarBarActor* bar = l.results.scalarBar();
    EXPECT_TRUE(t.renderer()->HasViewProp(bar));
    EXPECT_FALSE(bar->GetVisibility());
    EXPECT_TRUE(l.results.levelColours().empty());
    const int t1 = t.level("T1");
    const int c7 = t.level("C7");
    std::vector<double> disp(t.scene.levelCount(), 0.0);
    disp[static_cast<std::size_t>(t1)] = 0.004;
    disp[static_cast<std::size_t>(c7)] = 0.002;
    l.results.setDisplacement(disp);
    EXPECT_TRUE(bar->GetVisibility());
    EXPECT_STREQ(bar->GetLabelFormat(), "%.1f"); // up to 4 mm
    const auto colours = l.results.levelColours();
    ASSERT_EQ(colours.size(), t.scene.levelCount());
    const QColor top = *colours[static_cast<std::size_t>(t1)];
    const QColor bottom = *colours[0];
    EXPECT_GT(top.red(), 200);
    EXPECT_LT(top.blue(), 80);
    EXPECT_GT(bottom.blue(), 200);
    EXPECT_LT(bottom.red(), 80);
    EXPECT_EQ(top, l.results.displacementColor(0.004));
    // Levels outside the model while deformed keep their bone colour.
    std::vector<bool> inModel(t.scene.levelCount(), true);
    inModel[static_cast<std::size_t>(c7)] = false;
    l.results.setDeformation(movedPoses(t, t1, {0.004, 0, 0}), 1.0, false, inModel);
    EXPECT_FALSE(l.results.levelColours()[static_cast<std::size_t>(c7)].has_value());
    EXPECT_TRUE(l.results.levelColours()[static_cast<std::size_t>(t1)].has_value());
    // The anatomy layer paints them from the scene.
    t.scene.levelColours = l.results.levelColours();
    l.anatomy.coloursChanged();
    EXPECT_EQ(spine::widgets::actorColorOf(l.anatomy.levelActor(t1)), top);
    EXPECT_EQ(spine::widgets::actorColorOf(l.anatomy.levelActor(c7)),
              AnatomyLayer::regionColor(spine::engine::Region::Cervical));
    // Hidden layer: no scalar bar; off: no colours.
    l.results.setVisible(false);
    EXPECT_FALSE(bar->GetVisibility());
    l.results.setVisible(true);
    EXPECT_TRUE(bar->GetVisibility());
    t.render();
    l.results.setDisplacement({});
    EXPECT_FALSE(bar->GetVisibility());
    EXPECT_TRUE(l.results.levelColours().empty());
}

TEST(ResultsLayer, DetachRemovesGhostAndScalarBar) {
    LayerTestScene t;
    Layers l(t);
    l.results.setDeformation(movedPoses(t, t.level("L1"), {0.004, 0, 0}), 1.0, true);
    l.results.posesChanged();
    ASSERT_FALSE(l.results.ghostActors().empty());
    vtkActor* ghost = l.results.ghostActors().front();
    l.results.detach();
    EXPECT_FALSE(t.renderer()->HasViewProp(ghost));
    EXPECT_FALSE(t.renderer()->HasViewProp(l.results.scalarBar()));
    EXPECT_FALSE(t.renderer()->GetUseDepthPeeling());
    // Attached again: the ghost of the kept deformation is back.
    l.results.attach(t.context());
    EXPECT_FALSE(l.results.ghostActors().empty());
}
