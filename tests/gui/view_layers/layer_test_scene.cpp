#include "layer_test_scene.h"

#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

namespace spine::tests {

const engine::SpineAnatomy& defaultSpine() {
    static const engine::SpineAnatomy spine = engine::buildSpine(engine::defaultSpineSpec());
    return spine;
}

const engine::SpineMeshes& defaultMeshes() {
    static engine::SpineMeshCache cache;
    static const engine::SpineMeshes meshes = cache.update(defaultSpine());
    return meshes;
}

LayerTestScene::LayerTestScene() {
    scene.spine = defaultSpine();
    scene.meshes = &defaultMeshes();
    scene.scanned.assign(scene.spine.vertebrae.size(), false);
    scene.resetDisplay();

    m_window = vtkRenderWindow::New();
    m_window->SetOffScreenRendering(1);
    m_window->SetMultiSamples(0);
    m_window->SetSize(600, 900);
    m_window->AddRenderer(m_renderer);
    m_renderer->SetBackground(0.1, 0.12, 0.16);
    // From the patient's left, the whole spine in view.
    vtkCamera* cam = m_renderer->GetActiveCamera();
    cam->SetFocalPoint(0, 330, 0);
    cam->SetPosition(0, 330, -1500);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(30);
    m_renderer->ResetCameraClippingRange(-200, 200, -150, 800, -200, 200);
}

LayerTestScene::~LayerTestScene() {
    m_window->Finalize();
    m_window->Delete();
}

vtkRenderWindow* LayerTestScene::window() const {
    return m_window;
}

widgets::SpineViewLayerContext LayerTestScene::context() {
    widgets::SpineViewLayerContext c;
    c.renderer = m_renderer;
    c.renderWindow = m_window;
    c.scene = &scene;
    return c;
}

void LayerTestScene::render() {
    m_window->Render();
}

void LayerTestScene::translateLevel(int level, const Eigen::Vector3d& d_m) {
    Eigen::Isometry3d& X = scene.displayedPoses.at(static_cast<std::size_t>(level));
    X.translation() += d_m;
    scene.deformed = true;
}

Eigen::Vector2d LayerTestScene::toDisplay(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d p = p_W * 1000.0;
    m_renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    m_renderer->WorldToDisplay();
    double d[3];
    m_renderer->GetDisplayPoint(d);
    return {d[0], d[1]};
}

QPointF LayerTestScene::toWidget(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector2d d = toDisplay(p_W);
    return {d.x(), m_window->GetSize()[1] - 1.0 - d.y()};
}

widgets::SpineViewPointerEvent LayerTestScene::eventAtWidget(const QPointF& position,
                                                             Qt::MouseButton button) const {
    widgets::SpineViewPointerEvent e;
    e.position = position;
    e.display = QPoint(static_cast<int>(std::lround(position.x())),
                       m_window->GetSize()[1] - 1 - static_cast<int>(std::lround(position.y())));
    e.button = button;
    return e;
}

widgets::SpineViewPointerEvent LayerTestScene::eventAt(const Eigen::Vector3d& p_W,
                                                       Qt::MouseButton button) const {
    return eventAtWidget(toWidget(p_W), button);
}

Eigen::Isometry3d actorPose(vtkActor* actor) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    vtkMatrix4x4* m = actor->GetUserMatrix();
    if (m == nullptr)
        return X;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            X.linear()(r, c) = m->GetElement(r, c);
        X.translation()(r) = m->GetElement(r, 3) / 1000.0;
    }
    return X;
}

int propCount(vtkRenderer* renderer) {
    return renderer->GetViewProps()->GetNumberOfItems();
}

} // namespace spine::tests
