// The layer interface and SpineView as the host of its layers (Xvfb): attaching, the view's own
// layers in drawing order, scene changes reaching every layer, a layer added over the others
// taking clicks and drags first, its bounds in the camera fit, hidden layers left out.
#include "layer_test_scene.h"

#include "widgets/spine_view.h"
#include "widgets/view_layers/anatomy_layer.h"
#include "widgets/view_layers/results_layer.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

using spine::tests::LayerTestScene;
using spine::widgets::SpineSelection;
using spine::widgets::SpineView;
using spine::widgets::SpineViewLayer;
using spine::widgets::SpineViewPointerEvent;

namespace {

/// A layer that draws nothing and records what it is told; it takes clicks and presses when
/// asked to and grows the camera bounds by a box of its own.
class RecordingLayer : public SpineViewLayer {
public:
    void spineChanged() override { ++spines; }
    void levelMeshesChanged(const std::vector<int>&) override { ++meshes; }
    void posesChanged() override { ++poses; }
    void coloursChanged() override { ++colours; }
    void growCameraBounds(double b[6]) const override {
        if (!box)
            return;
        for (int k = 0; k < 3; ++k) {
            b[2 * k] = std::min(b[2 * k], (*box)[2 * k]);
            b[2 * k + 1] = std::max(b[2 * k + 1], (*box)[2 * k + 1]);
        }
    }
    bool click(const SpineViewPointerEvent& e) override {
        ++clicks;
        lastClick = e;
        return takeClicks;
    }
    bool press(const SpineViewPointerEvent&) override { return takePresses; }
    bool drag(const SpineViewPointerEvent&) override {
        ++drags;
        return true;
    }
    bool release(const SpineViewPointerEvent&) override {
        ++releases;
        return true;
    }

    int attaches = 0, detaches = 0, visibilityChanges = 0;
    int spines = 0, meshes = 0, poses = 0, colours = 0, clicks = 0, drags = 0, releases = 0;
    bool takeClicks = false;
    bool takePresses = false;
    std::optional<std::array<double, 6>> box;
    SpineViewPointerEvent lastClick;

protected:
    void onAttach() override { ++attaches; }
    void onDetach() override { ++detaches; }
    void onVisibilityChanged() override { ++visibilityChanges; }
};

std::unique_ptr<SpineView> shownView() {
    auto view = std::make_unique<SpineView>();
    view->resize(600, 800);
    view->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(view.get()));
    EXPECT_TRUE(QTest::qWaitFor([&view] { return view->isRenderingReady(); }, 20000));
    view->setSpine(spine::tests::defaultSpine());
    view->renderImage();
    return view;
}

} // namespace

TEST(SpineViewLayer, AttachNeedsARendererAndAScene) {
    RecordingLayer layer;
    EXPECT_THROW(layer.attach({}), std::invalid_argument);
    EXPECT_FALSE(layer.isAttached());
    LayerTestScene t;
    layer.attach(t.context());
    EXPECT_TRUE(layer.isAttached());
    EXPECT_EQ(layer.attaches, 1);
    layer.attach(t.context()); // again: detached first
    EXPECT_EQ(layer.detaches, 1);
    EXPECT_EQ(layer.attaches, 2);
    layer.setVisible(false);
    layer.setVisible(false);
    EXPECT_EQ(layer.visibilityChanges, 1);
    EXPECT_FALSE(layer.isVisible());
    layer.detach();
    layer.detach();
    EXPECT_EQ(layer.detaches, 2);
    layer.setVisible(true); // detached: remembered, nothing to redraw
    EXPECT_EQ(layer.visibilityChanges, 1);
    EXPECT_TRUE(layer.isVisible());
}

TEST(SpineViewLayer, ContextDefaults) {
    LayerTestScene t;
    spine::widgets::SpineViewLayerContext c = t.context();
    EXPECT_EQ(c.dpr(), 1.0);
    const QPointF w = c.toWidget(10, 0); // bottom row of the 900-pixel window
    EXPECT_EQ(w, QPointF(10, 899));
    c.render(); // no view: nothing
}

TEST(SpineViewLayer, ViewHostsItsLayersInDrawingOrder) {
    auto view = shownView();
    const auto layers = view->layers();
    ASSERT_EQ(layers.size(), 3u);
    EXPECT_EQ(layers[0], view->anatomyLayer());
    EXPECT_EQ(layers[1], view->resultsLayer());
    EXPECT_EQ(layers[2], view->boundaryConditionLayer());
    for (SpineViewLayer* l : layers)
        EXPECT_TRUE(l->isAttached());
    EXPECT_EQ(&view->scene().spine, &view->spine());
    EXPECT_EQ(view->scene().displayedPoses.size(), view->spine().vertebrae.size());
    EXPECT_EQ(view->levelActor(0), view->anatomyLayer()->levelActor(0));
}

TEST(SpineViewLayer, SceneChangesReachAnAddedLayer) {
    auto view = shownView();
    auto* layer = static_cast<RecordingLayer*>(view->addLayer(std::make_unique<RecordingLayer>()));
    EXPECT_TRUE(layer->isAttached());
    EXPECT_EQ(layer->attaches, 1);
    EXPECT_EQ(view->layers().back(), layer);
    view->setSpine(spine::tests::defaultSpine(), true);
    EXPECT_EQ(layer->spines, 1);
    // A deformation: poses and colours; colours alone: colours.
    std::vector<Eigen::Isometry3d> X;
    for (const auto& v : view->spine().vertebrae)
        X.push_back(v.X_WV);
    const int l1 = view->spine().indexOf("L1");
    X[static_cast<std::size_t>(l1)].translation().x() += 0.003;
    view->setDeformedPoses(X, 2.0, true);
    EXPECT_EQ(layer->poses, 1);
    EXPECT_EQ(layer->colours, 1);
    EXPECT_TRUE(view->scene().deformed);
    EXPECT_NEAR(view->scene().displayedPose(l1).translation().x() -
                    view->spine().vertebrae[static_cast<std::size_t>(l1)].X_WV.translation().x(),
                0.006, 1e-12);
    view->setColourByDisplacement(std::vector<double>(X.size(), 0.001));
    EXPECT_EQ(layer->poses, 1);
    EXPECT_EQ(layer->colours, 2);
    EXPECT_EQ(view->scene().levelColours.size(), X.size());
    view->setLevelSurfaces({});
    EXPECT_EQ(layer->meshes, 1);
}

TEST(SpineViewLayer, TopLayerTakesClicksFirst) {
    auto view = shownView();
    auto* layer = static_cast<RecordingLayer*>(view->addLayer(std::make_unique<RecordingLayer>()));
    QSignalSpy picked(view.get(), &SpineView::picked);
    const int l3 = view->spine().indexOf("L3");
    const QPoint body =
        view->projectToWidget(
                view->spine().vertebrae[static_cast<std::size_t>(l3)].X_WV.translation())
            .toPoint();
    // Not taken by the top layer: the anatomy below picks L3.
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, body);
    EXPECT_EQ(layer->clicks, 1);
    EXPECT_EQ(layer->lastClick.display, view->toDisplay(QPointF(body)));
    ASSERT_EQ(picked.size(), 1);
    EXPECT_EQ(picked.front().at(0).value<SpineSelection>(), SpineSelection::level(l3));
    // Taken: the anatomy is not asked.
    layer->takeClicks = true;
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, body);
    EXPECT_EQ(layer->clicks, 2);
    EXPECT_EQ(picked.size(), 1);
    // Hidden: not asked.
    layer->setVisible(false);
    QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, body);
    EXPECT_EQ(layer->clicks, 2);
    EXPECT_EQ(picked.size(), 2);
}

TEST(SpineViewLayer, ALayerThatTakesAPressGetsTheDragNotTheCamera) {
    auto view = shownView();
    auto* layer = static_cast<RecordingLayer*>(view->addLayer(std::make_unique<RecordingLayer>()));
    layer->takePresses = true;
    vtkCamera* cam = view->renderer()->GetActiveCamera();
    double before[3];
    cam->GetPosition(before);
    const QPoint p(200, 300);
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, p);
    QTest::mouseMove(view.get(), p + QPoint(40, 10));
    QTest::mouseMove(view.get(), p + QPoint(80, 20));
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, p + QPoint(80, 20));
    EXPECT_EQ(layer->drags, 2);
    EXPECT_EQ(layer->releases, 1);
    double after[3];
    cam->GetPosition(after);
    for (int k = 0; k < 3; ++k)
        EXPECT_EQ(after[k], before[k]);
    // Not taken: the camera turns.
    layer->takePresses = false;
    QTest::mousePress(view.get(), Qt::LeftButton, Qt::NoModifier, p);
    QTest::mouseMove(view.get(), p + QPoint(40, 10));
    QTest::mouseMove(view.get(), p + QPoint(80, 20));
    QTest::mouseRelease(view.get(), Qt::LeftButton, Qt::NoModifier, p + QPoint(80, 20));
    EXPECT_EQ(layer->drags, 2);
    cam->GetPosition(after);
    EXPECT_GT(std::abs(after[0] - before[0]) + std::abs(after[2] - before[2]), 1.0);
}

TEST(SpineViewLayer, StandardViewsFitWhatTheVisibleLayersShow) {
    auto view = shownView();
    view->setStandardView(spine::widgets::StandardView::Anterior);
    double near[3];
    view->renderer()->GetActiveCamera()->GetFocalPoint(near);
    auto* layer = static_cast<RecordingLayer*>(view->addLayer(std::make_unique<RecordingLayer>()));
    layer->box = std::array<double, 6>{-100, 100, 1500, 1600, -100, 100}; // far above the head
    view->setStandardView(spine::widgets::StandardView::Anterior);
    double far[3];
    view->renderer()->GetActiveCamera()->GetFocalPoint(far);
    EXPECT_GT(far[1], near[1] + 300.0);
    layer->setVisible(false);
    view->setStandardView(spine::widgets::StandardView::Anterior);
    double again[3];
    view->renderer()->GetActiveCamera()->GetFocalPoint(again);
    EXPECT_NEAR(again[1], near[1], 1e-9);
    // A hidden anatomy layer: nothing to fit but the added box.
    layer->setVisible(true);
    view->anatomyLayer()->setVisible(false);
    view->setStandardView(spine::widgets::StandardView::Anterior);
    view->renderer()->GetActiveCamera()->GetFocalPoint(again);
    EXPECT_NEAR(again[1], 1550.0, 1e-6);
}
