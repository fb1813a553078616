// AnatomyLayer on a real renderer (Xvfb): one actor per level and disc at the scene's poses, region
// colours, landmarks and labels, selection and hover, following deformed poses and colours, picking
// and detaching.
#include "layer_test_scene.h"

#include "widgets/view_layers/anatomy_layer.h"
#include "widgets/view_layers/layer_props.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCommand.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <limits>

using spine::tests::actorPose;
using spine::tests::LayerTestScene;
using spine::tests::propCount;
using spine::widgets::AnatomyLayer;
using spine::widgets::SpineSelection;

namespace {

Eigen::Vector3d centroid(vtkActor* actor) {
    vtkPolyData* poly = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k) {
        double p[3];
        poly->GetPoint(k, p);
        c += Eigen::Vector3d(p[0], p[1], p[2]);
    }
    return c / static_cast<double>(poly->GetNumberOfPoints());
}

int discBelow(const spine::engine::SpineAnatomy& spine, int upper) {
    for (int i = 0; i < static_cast<int>(spine.discs.size()); ++i)
        if (spine.discs[static_cast<std::size_t>(i)].upper == upper)
            return i;
    return -1;
}

} // namespace

TEST(AnatomyLayer, BuildsLevelsDiscsLandmarksAndLabelsAtTheAnatomy) {
    LayerTestScene t;
    AnatomyLayer layer;
    layer.attach(t.context());
    ASSERT_TRUE(layer.hasSpine());
    const auto& spine = t.scene.spine;
    const int n = static_cast<int>(spine.vertebrae.size());
    for (int i = 0; i < n; ++i) {
        vtkActor* a = layer.levelActor(i);
        ASSERT_NE(a, nullptr);
        EXPECT_TRUE(t.renderer()->HasViewProp(a));
        EXPECT_LT(
            (actorPose(a).matrix() - spine.vertebrae[static_cast<std::size_t>(i)].X_WV.matrix())
                .norm(),
            1e-12);
        EXPECT_EQ(spine::widgets::actorColorOf(a),
                  AnatomyLayer::regionColor(spine.vertebrae[static_cast<std::size_t>(i)].region));
        EXPECT_EQ(a->GetProperty()->GetOpacity(), 1.0);
    }
    EXPECT_EQ(layer.levelActor(n), nullptr);
    for (int i = 0; i < static_cast<int>(spine.discs.size()); ++i) {
        ASSERT_NE(layer.discActor(i), nullptr);
        EXPECT_EQ(spine::widgets::actorColorOf(layer.discActor(i)), AnatomyLayer::discColor());
    }
    // Landmarks A-E per level (off by default), the legend, a label per level but the pelvis.
    EXPECT_EQ(layer.landmarkActors().size(), 5 * spine.vertebrae.size());
    for (vtkActor* a : layer.landmarkActors())
        EXPECT_FALSE(a->GetVisibility());
    EXPECT_EQ(layer.legendActors().size(), 5u);
    EXPECT_STREQ(layer.levelLabel(t.level("L4"))->GetInput(), "L4");
    EXPECT_EQ(layer.levelLabel(t.level("Pelvis")), nullptr);
    EXPECT_EQ(layer.levelLabelText(t.level("Sacrum")), QStringLiteral("Sacrum"));
    t.scene.scanned[static_cast<std::size_t>(t.level("L4"))] = true;
    EXPECT_EQ(layer.levelLabelText(t.level("L4")), QStringLiteral("L4 (scan)"));

    // The camera fit covers the bones.
    double b[6] = {1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
    layer.growCameraBounds(b);
    const double* pelvis = layer.levelActor(t.level("Pelvis"))->GetBounds();
    EXPECT_LE(b[2], pelvis[2]);
    EXPECT_GT(b[3], 500.0); // up to C1, half a metre above the pelvis
}

TEST(AnatomyLayer, SelectionAndHoverHighlight) {
    LayerTestScene t;
    AnatomyLayer layer;
    layer.attach(t.context());
    const int l3 = t.level("L3");
    layer.setSelection(SpineSelection::level(l3));
    EXPECT_EQ(layer.selection(), SpineSelection::level(l3));
    EXPECT_EQ(spine::widgets::actorColorOf(layer.levelActor(l3)), AnatomyLayer::highlightColor());
    layer.setSelection(SpineSelection::disc(0));
    EXPECT_EQ(spine::widgets::actorColorOf(layer.discActor(0)), AnatomyLayer::highlightColor());
    EXPECT_EQ(spine::widgets::actorColorOf(layer.levelActor(l3)),
              AnatomyLayer::regionColor(spine::engine::Region::Lumbar));
    layer.setSelection(SpineSelection::level(9999)); // out of range: nothing
    EXPECT_EQ(layer.selection(), SpineSelection::none());

    // Hovering over L3's body brightens it and says so.
    t.render();
    std::vector<SpineSelection> hovered;
    QObject::connect(&layer, &AnatomyLayer::hoveredOver,
                     [&hovered](SpineSelection s) { hovered.push_back(s); });
    const Eigen::Vector3d c =
        t.scene.spine.vertebrae[static_cast<std::size_t>(l3)].X_WV.translation();
    EXPECT_TRUE(layer.hover(t.eventAt(c)));
    ASSERT_EQ(hovered.size(), 1u);
    EXPECT_EQ(hovered.front(), SpineSelection::level(l3));
    EXPECT_GT(layer.levelActor(l3)->GetProperty()->GetAmbient(), 0.2);
}

TEST(AnatomyLayer, TogglesAndLayerVisibility) {
    LayerTestScene t;
    AnatomyLayer layer;
    layer.attach(t.context());
    layer.setLandmarksVisible(true);
    for (vtkActor* a : layer.landmarkActors())
        EXPECT_TRUE(a->GetVisibility());
    for (vtkTextActor* a : layer.legendActors())
        EXPECT_TRUE(a->GetVisibility());
    layer.setDiscsVisible(false);
    EXPECT_FALSE(layer.discActor(3)->GetVisibility());
    layer.setDiscsVisible(true);
    EXPECT_TRUE(layer.discActor(3)->GetVisibility());

    layer.setVisible(false);
    EXPECT_FALSE(layer.levelActor(0)->GetVisibility());
    EXPECT_FALSE(layer.discActor(3)->GetVisibility());
    EXPECT_FALSE(layer.landmarkActors().front()->GetVisibility());
    EXPECT_FALSE(layer.legendActors().front()->GetVisibility());
    EXPECT_FALSE(layer.levelLabel(t.level("L4"))->GetVisibility());
    double b[6] = {1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
    layer.growCameraBounds(b);
    EXPECT_GT(b[0], b[1]); // nothing to fit
    t.render();
    EXPECT_EQ(layer.pickAt(300, 450), SpineSelection::none());
    // Shown again: as before, the toggles kept.
    layer.setVisible(true);
    EXPECT_TRUE(layer.levelActor(0)->GetVisibility());
    EXPECT_TRUE(layer.discActor(3)->GetVisibility());
    EXPECT_TRUE(layer.landmarkActors().front()->GetVisibility());
}

TEST(AnatomyLayer, FollowsDisplayedPosesInModelFlagsAndColours) {
    LayerTestScene t;
    AnatomyLayer layer;
    layer.attach(t.context());
    const int t1 = t.level("T1");
    const int c7 = t.level("C7");
    const int discT1T2 = discBelow(t.scene.spine, t1);
    const int discC7T1 = discBelow(t.scene.spine, c7);
    ASSERT_GE(discT1T2, 0);
    ASSERT_GE(discC7T1, 0);
    const Eigen::Vector3d disc0 = centroid(layer.discActor(discT1T2));
    const Eigen::Vector3d d(0.010, 0, 0); // T1 10 mm forward
    t.translateLevel(t1, d);
    t.scene.inModel.assign(t.scene.spine.vertebrae.size(), true);
    for (int i = 0; i <= c7; ++i)
        t.scene.inModel[static_cast<std::size_t>(i)] = false;
    layer.posesChanged();
    EXPECT_LT(
        (actorPose(layer.levelActor(t1)).translation() - (t.scene.restPose(t1).translation() + d))
            .norm(),
        1e-12);
    // Its landmarks move with it; the disc below it moves part of the way.
    EXPECT_LT(
        (actorPose(layer.landmarkActors()[5 * static_cast<std::size_t>(t1)]).translation() - d)
            .norm(),
        1e-12);
    const double moved = centroid(layer.discActor(discT1T2)).x() - disc0.x();
    EXPECT_GT(moved, 1.0);
    EXPECT_LT(moved, 10.0);
    // Outside the model: faded, the disc joining C7 to T1 hidden.
    EXPECT_LT(layer.levelActor(c7)->GetProperty()->GetOpacity(), 1.0);
    EXPECT_EQ(layer.levelActor(t1)->GetProperty()->GetOpacity(), 1.0);
    EXPECT_FALSE(layer.discActor(discC7T1)->GetVisibility());
    EXPECT_TRUE(layer.discActor(discT1T2)->GetVisibility());

    // Colours of the scene, except on the selected level.
    t.scene.levelColours.assign(t.scene.spine.vertebrae.size(), std::nullopt);
    t.scene.levelColours[static_cast<std::size_t>(t1)] = QColor(Qt::red);
    layer.coloursChanged();
    EXPECT_EQ(spine::widgets::actorColorOf(layer.levelActor(t1)), QColor(Qt::red));
    layer.setSelection(SpineSelection::level(t1));
    EXPECT_EQ(spine::widgets::actorColorOf(layer.levelActor(t1)), AnatomyLayer::highlightColor());

    // Back at rest.
    t.scene.resetDisplay();
    layer.posesChanged();
    layer.coloursChanged();
    EXPECT_LT((centroid(layer.discActor(discT1T2)) - disc0).norm(), 1e-12);
    EXPECT_TRUE(layer.discActor(discC7T1)->GetVisibility());
    EXPECT_EQ(layer.levelActor(c7)->GetProperty()->GetOpacity(), 1.0);
    EXPECT_EQ(layer.landmarkActors().front()->GetUserMatrix(), nullptr);
}

TEST(AnatomyLayer, ClickPicksLevelAndReportsThePointAtRest) {
    LayerTestScene t;
    AnatomyLayer layer;
    layer.attach(t.context());
    t.render();
    const int l3 = t.level("L3");
    const Eigen::Vector3d c =
        t.scene.spine.vertebrae[static_cast<std::size_t>(l3)].X_WV.translation();
    std::vector<SpineSelection> picked;
    std::vector<Eigen::Vector3d> points;
    QObject::connect(&layer, &AnatomyLayer::picked,
                     [&picked](SpineSelection s) { picked.push_back(s); });
    QObject::connect(&layer, &AnatomyLayer::surfacePicked,
                     [&points](SpineSelection, Eigen::Vector3d p) { points.push_back(p); });
    EXPECT_TRUE(layer.click(t.eventAt(c)));
    ASSERT_EQ(picked.size(), 1u);
    EXPECT_EQ(picked.front(), SpineSelection::level(l3));
    EXPECT_EQ(layer.selection(), SpineSelection::level(l3));
    ASSERT_EQ(points.size(), 1u);
    const Eigen::Vector3d atRest = points.front();
    EXPECT_LT((atRest - c).norm(), 0.040); // on L3's surface, near its body

    // Drawn 20 mm forward, the same spot on screen is reported at rest, 20 mm behind.
    const Eigen::Vector3d d(0.020, 0, 0);
    t.translateLevel(l3, d);
    layer.posesChanged();
    t.render();
    EXPECT_TRUE(layer.click(t.eventAt(c + d)));
    ASSERT_EQ(points.size(), 2u);
    EXPECT_LT((points.back() - atRest).norm(), 0.002);

    // A click beside the spine picks nothing (and clears the selection).
    EXPECT_TRUE(layer.click(t.eventAtWidget(QPointF(5, 5))));
    EXPECT_EQ(picked.back(), SpineSelection::none());
    EXPECT_EQ(layer.selection(), SpineSelection::none());
}

TEST(AnatomyLayer, LabelsBesideTheSpineWhenRendered) {
    LayerTestScene t;
    AnatomyLayer layer;
    layer.attach(t.context());
    t.render();
    // Seen from the left, anterior is screen-left: labels sit in front of the bodies.
    const int l3 = t.level("L3");
    const Eigen::Vector2d body =
        t.toDisplay(t.scene.spine.vertebrae[static_cast<std::size_t>(l3)].X_WV.translation());
    vtkTextActor* label = layer.levelLabel(l3);
    ASSERT_TRUE(label->GetVisibility());
    const double* pos = label->GetPosition();
    EXPECT_LT(pos[0], body.x() - 10.0);
    EXPECT_NEAR(pos[1], body.y(), 25.0);
    layer.setLevelLabelsVisible(false);
    EXPECT_FALSE(label->GetVisibility());
}

TEST(AnatomyLayer, DetachRemovesItsPropsAndObserver) {
    LayerTestScene t;
    const int before = propCount(t.renderer());
    {
        AnatomyLayer layer;
        layer.attach(t.context());
        EXPECT_GT(propCount(t.renderer()), before);
        EXPECT_TRUE(t.renderer()->HasObserver(vtkCommand::StartEvent));
        layer.detach();
        EXPECT_FALSE(layer.isAttached());
        EXPECT_FALSE(layer.hasSpine());
        EXPECT_EQ(propCount(t.renderer()), before);
        EXPECT_FALSE(t.renderer()->HasObserver(vtkCommand::StartEvent));
        // Attached again: built again.
        layer.attach(t.context());
        EXPECT_TRUE(layer.hasSpine());
    }
    // Destroyed while attached: the renderer still renders.
    t.render();
}
