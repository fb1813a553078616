// BoundaryConditionLayer on a real renderer (Xvfb): its own renderer over the bones only once a
// glyph is drawn, support and load glyph shapes, following the displayed motion, picking a load,
// dragging a force arrow, visibility and detaching.
#include "layer_test_scene.h"

#include "widgets/view_layers/boundary_condition_layer.h"
#include "widgets/view_layers/layer_props.h"

#include <gtest/gtest.h>

#include <QLineF>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <cmath>

using spine::tests::LayerTestScene;
using spine::tests::propCount;
using spine::widgets::BoundaryConditionLayer;
using spine::widgets::ConstraintGlyph;
using spine::widgets::LoadGlyph;

namespace {

LoadGlyph forceOn(const LayerTestScene& t, const char* level, const Eigen::Vector3d& vector,
                  bool selected = false) {
    LoadGlyph g;
    g.kind = LoadGlyph::Kind::Force;
    g.level = t.level(level);
    g.point_W = t.scene.restPose(g.level).translation();
    g.vector = vector;
    g.selected = selected;
    return g;
}

/// Bounds (mm) of level `level`'s mesh at its rest pose.
std::array<double, 6> levelBounds(const LayerTestScene& t, int level) {
    std::array<double, 6> b{1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
    const auto& mesh = *t.scene.meshes->levels[static_cast<std::size_t>(level)];
    const Eigen::Isometry3d X = t.scene.restPose(level);
    for (const auto& v : mesh.vertices) {
        const Eigen::Vector3d p = X * v * 1000.0;
        for (int k = 0; k < 3; ++k) {
            b[2 * k] = std::min(b[2 * k], p(k));
            b[2 * k + 1] = std::max(b[2 * k + 1], p(k));
        }
    }
    return b;
}

} // namespace

TEST(BoundaryConditionLayer, OwnRendererOverTheBonesOnlyOnceAGlyphIsDrawn) {
    LayerTestScene t;
    BoundaryConditionLayer layer;
    layer.attach(t.context());
    layer.spineChanged();
    EXPECT_EQ(t.window()->GetRenderers()->GetNumberOfItems(), 1);
    layer.setConstraintGlyphs({{t.level("Pelvis"), {true, true, true, true, true, true}}});
    EXPECT_EQ(t.window()->GetRenderers()->GetNumberOfItems(), 2);
    vtkRenderer* glyphs = layer.glyphRenderer();
    ASSERT_NE(glyphs, nullptr);
    EXPECT_EQ(glyphs->GetLayer(), 1);
    EXPECT_EQ(glyphs->GetActiveCamera(), t.renderer()->GetActiveCamera());
    EXPECT_GE(t.window()->GetNumberOfLayers(), 2);
    for (vtkActor* a : layer.constraintGlyphActors(0))
        EXPECT_TRUE(glyphs->HasViewProp(a));
    EXPECT_EQ(propCount(t.renderer()), 0); // nothing in the scene renderer
    t.render();
}

TEST(BoundaryConditionLayer, SupportGlyphsOutsideTheirLevel) {
    LayerTestScene t;
    BoundaryConditionLayer layer;
    layer.attach(t.context());
    const int pelvis = t.level("Pelvis");
    const int t1 = t.level("T1");
    layer.setConstraintGlyphs({{pelvis, {true, true, true, true, true, true}},
                               {t1, {true, false, true, false, false, false}},
                               {t.level("L3"), {false, false, false, false, true, false}},
                               {9999, {true, true, true, true, true, true}}});
    // Fixed pelvis: a plate and its ground hatch below the pelvis, in the support colour.
    const auto plate = layer.constraintGlyphActors(0);
    ASSERT_EQ(plate.size(), 2u);
    const auto pb = levelBounds(t, pelvis);
    for (vtkActor* a : plate)
        EXPECT_LE(a->GetBounds()[3], pb[2] + 1e-6);
    EXPECT_EQ(spine::widgets::actorColorOf(plate.front()), QColor::fromRgbF(0.10f, 0.72f, 0.62f));
    // T1 held in X and Z: a cone and two bars each, behind the posterior elements and on the right.
    const auto t1Actors = layer.constraintGlyphActors(1);
    EXPECT_EQ(t1Actors.size(), 6u);
    const auto tb = levelBounds(t, t1);
    bool posterior = false;
    bool right = false;
    for (vtkActor* a : t1Actors) {
        posterior = posterior || a->GetBounds()[1] < tb[0];
        right = right || a->GetBounds()[4] > tb[5];
    }
    EXPECT_TRUE(posterior);
    EXPECT_TRUE(right);
    EXPECT_EQ(layer.constraintGlyphActors(2).size(), 1u); // one ring
    EXPECT_TRUE(layer.constraintGlyphActors(3).empty());  // no such level
    // Supports are part of the camera fit.
    double b[6] = {1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
    layer.growCameraBounds(b);
    EXPECT_LT(b[2], pb[2]);
    layer.setConstraintGlyphs({});
    EXPECT_TRUE(layer.constraintGlyphActors(0).empty());
    EXPECT_EQ(propCount(layer.glyphRenderer()), 0);
}

TEST(BoundaryConditionLayer, ForceAndMomentGlyphs) {
    LayerTestScene t;
    BoundaryConditionLayer layer;
    layer.attach(t.context());
    LoadGlyph moment;
    moment.kind = LoadGlyph::Kind::Moment;
    moment.level = t.level("L1");
    moment.point_W = t.scene.restPose(moment.level).translation();
    moment.vector = Eigen::Vector3d(0, 0, 5);
    layer.setLoadGlyphs({forceOn(t, "T1", {40, 0, 0}), moment});
    // 40 N at 1 mm/N: an arrow 40 mm long ending at the point, in red, labelled "40 N".
    const auto force = layer.loadGlyphProps(0);
    ASSERT_EQ(force.size(), 2u);
    auto* arrow = vtkActor::SafeDownCast(force.front());
    ASSERT_NE(arrow, nullptr);
    const Eigen::Vector3d p = layer.loadGlyphs().front().point_W * 1000.0;
    EXPECT_NEAR(arrow->GetBounds()[1], p.x(), 1e-3);
    EXPECT_NEAR(arrow->GetBounds()[1] - arrow->GetBounds()[0], 40.0, 1e-3);
    EXPECT_EQ(spine::widgets::actorColorOf(arrow), QColor::fromRgbF(0.92f, 0.18f, 0.14f));
    auto* label = vtkBillboardTextActor3D::SafeDownCast(force.back());
    ASSERT_NE(label, nullptr);
    EXPECT_STREQ(label->GetInput(), "40 N");
    // The moment: arc, its head, the axis arrow and its second head, and "5.0 N·m".
    const auto m = layer.loadGlyphProps(1);
    ASSERT_EQ(m.size(), 5u);
    EXPECT_EQ(QString::fromUtf8(vtkBillboardTextActor3D::SafeDownCast(m.back())->GetInput()),
              QStringLiteral("5.0 N·m"));
    // Arrow lengths: 1 mm/N, clamped; a new scale redraws.
    EXPECT_EQ(layer.forceArrowLengthMm(1.0), BoundaryConditionLayer::kMinArrowMm);
    EXPECT_EQ(layer.forceArrowLengthMm(5000.0), BoundaryConditionLayer::kMaxArrowMm);
    layer.setForceScale(2.0);
    arrow = vtkActor::SafeDownCast(layer.loadGlyphProps(0).front());
    EXPECT_NEAR(arrow->GetBounds()[1] - arrow->GetBounds()[0], 80.0, 1e-3);
    layer.setForceScale(-1.0); // ignored
    EXPECT_EQ(layer.forceScaleMmPerN(), 2.0);
    // Selected: yellow, with a drag handle at the tail.
    layer.setForceScale(1.0);
    layer.setLoadGlyphs({forceOn(t, "T1", {40, 0, 0}, true)});
    const auto selected = layer.loadGlyphProps(0);
    EXPECT_EQ(selected.size(), 3u);
    EXPECT_EQ(spine::widgets::actorColorOf(vtkActor::SafeDownCast(selected.front())),
              QColor::fromRgbF(1.0f, 0.86f, 0.12f));
    // A zero force draws nothing; clearing removes the props.
    vtkProp* old = selected.front();
    layer.setLoadGlyphs({forceOn(t, "T1", {0, 0, 0})});
    EXPECT_TRUE(layer.loadGlyphProps(0).empty());
    EXPECT_FALSE(layer.glyphRenderer()->HasViewProp(old));
}

TEST(BoundaryConditionLayer, GlyphsFollowTheirLevelsDisplayedMotion) {
    LayerTestScene t;
    BoundaryConditionLayer layer;
    layer.attach(t.context());
    const int t1 = t.level("T1");
    layer.setConstraintGlyphs({{t1, {true, false, true, false, false, false}}});
    layer.setLoadGlyphs({forceOn(t, "T1", {40, 0, 0})});
    const Eigen::Vector3d tail0 = *layer.forceTail_W(0);
    EXPECT_LT((tail0 - (layer.loadGlyphs().front().point_W - Eigen::Vector3d(0.040, 0, 0))).norm(),
              1e-12);
    const Eigen::Vector3d d(0.005, 0.002, 0);
    t.translateLevel(t1, d);
    layer.posesChanged();
    for (vtkActor* a : layer.constraintGlyphActors(0)) {
        ASSERT_NE(a->GetUserMatrix(), nullptr);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(a->GetUserMatrix()->GetElement(k, 3), d(k) * 1000.0, 1e-9);
    }
    EXPECT_LT((*layer.forceTail_W(0) - (tail0 + d)).norm(), 1e-12);
    t.scene.resetDisplay();
    layer.posesChanged();
    EXPECT_EQ(layer.constraintGlyphActors(0).front()->GetUserMatrix(), nullptr);
}

TEST(BoundaryConditionLayer, ClickPicksALoadAndTheTailDragsIt) {
    LayerTestScene t;
    BoundaryConditionLayer layer;
    layer.attach(t.context());
    layer.setLoadGlyphs({forceOn(t, "T1", {40, 0, 0}, true)});
    t.render();
    std::vector<int> picked;
    QObject::connect(&layer, &BoundaryConditionLayer::loadGlyphPicked,
                     [&picked](int i) { picked.push_back(i); });
    const Eigen::Vector3d point = layer.loadGlyphs().front().point_W;
    EXPECT_TRUE(layer.click(t.eventAt(point - Eigen::Vector3d(0.020, 0, 0))));
    ASSERT_EQ(picked.size(), 1u);
    EXPECT_EQ(picked.front(), 0);
    EXPECT_FALSE(layer.click(t.eventAtWidget(QPointF(5, 5)))); // nothing there

    // Press on the tail, drag it up the screen: the force turns down, in the view plane.
    std::vector<std::pair<Eigen::Vector3d, bool>> dragged;
    QObject::connect(&layer, &BoundaryConditionLayer::loadGlyphDragged,
                     [&dragged](int i, Eigen::Vector3d v, bool finished) {
                         EXPECT_EQ(i, 0);
                         dragged.emplace_back(v, finished);
                     });
    const QPointF start = t.toWidget(*layer.forceTail_W(0));
    EXPECT_FALSE(layer.press(t.eventAtWidget(start, Qt::RightButton)));
    EXPECT_FALSE(layer.press(t.eventAtWidget(start + QPointF(40, 0))));
    ASSERT_TRUE(layer.press(t.eventAtWidget(start)));
    EXPECT_EQ(layer.draggedGlyph(), 0);
    const QPointF end = start + QPointF(0, -60);
    EXPECT_TRUE(layer.drag(t.eventAtWidget(start + QPointF(0, -30))));
    EXPECT_TRUE(layer.drag(t.eventAtWidget(end)));
    EXPECT_TRUE(layer.release(t.eventAtWidget(end)));
    EXPECT_EQ(layer.draggedGlyph(), -1);
    EXPECT_FALSE(layer.drag(t.eventAtWidget(end)));
    ASSERT_EQ(dragged.size(), 3u);
    EXPECT_FALSE(dragged.front().second);
    EXPECT_TRUE(dragged.back().second);
    const Eigen::Vector3d v = dragged.back().first;
    EXPECT_LT(v.y(), -5.0);
    EXPECT_NEAR(v.x(), 40.0, 1.0);
    EXPECT_NEAR(v.z(), 0.0, 1e-6);
    EXPECT_LT((layer.loadGlyphs().front().vector - v).norm(), 1e-12);
    // Same scale as drawn: the new tail is under the mouse.
    const QPointF tailNow = t.toWidget(*layer.forceTail_W(0));
    EXPECT_LT(QLineF(tailNow, end).length(), 1.5);
}

TEST(BoundaryConditionLayer, HiddenLayerDrawsAndTakesNothing) {
    LayerTestScene t;
    BoundaryConditionLayer layer;
    layer.attach(t.context());
    layer.setConstraintGlyphs({{t.level("Pelvis"), {true, true, true, true, true, true}}});
    layer.setLoadGlyphs({forceOn(t, "T1", {40, 0, 0}, true)});
    t.render();
    const QPointF tail = t.toWidget(*layer.forceTail_W(0));
    layer.setVisible(false);
    for (vtkProp* p : layer.loadGlyphProps(0))
        EXPECT_FALSE(p->GetVisibility());
    for (vtkActor* a : layer.constraintGlyphActors(0))
        EXPECT_FALSE(a->GetVisibility());
    EXPECT_FALSE(layer.press(t.eventAtWidget(tail)));
    EXPECT_FALSE(
        layer.click(t.eventAt(layer.loadGlyphs().front().point_W - Eigen::Vector3d(0.020, 0, 0))));
    double b[6] = {1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
    layer.growCameraBounds(b);
    EXPECT_GT(b[0], b[1]);
    layer.setVisible(true);
    EXPECT_TRUE(layer.loadGlyphProps(0).front()->GetVisibility());

    // Detached: its renderer leaves the window.
    layer.detach();
    EXPECT_EQ(t.window()->GetRenderers()->GetNumberOfItems(), 1);
    EXPECT_EQ(layer.glyphRenderer(), nullptr);
    t.render();
}
