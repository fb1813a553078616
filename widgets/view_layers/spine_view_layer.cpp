#include "widgets/view_layers/spine_view_layer.h"

#include <vtkRenderWindow.h>

#include <stdexcept>

namespace spine::widgets {

double SpineViewLayerContext::dpr() const {
    return devicePixelRatio ? devicePixelRatio() : 1.0;
}

QPointF SpineViewLayerContext::toWidget(double displayX, double displayY) const {
    if (displayToWidget)
        return displayToWidget(displayX, displayY);
    const int* size = renderWindow != nullptr ? renderWindow->GetSize() : nullptr;
    const double h = size != nullptr ? size[1] : 0.0;
    return {displayX, h - 1.0 - displayY};
}

void SpineViewLayerContext::render() const {
    if (requestRender)
        requestRender();
}

SpineViewLayer::SpineViewLayer(QObject* parent) : QObject(parent) {}

SpineViewLayer::~SpineViewLayer() = default;

void SpineViewLayer::attach(const SpineViewLayerContext& context) {
    if (context.renderer == nullptr || context.scene == nullptr)
        throw std::invalid_argument("SpineViewLayer::attach: no renderer or scene");
    if (m_attached)
        detach();
    m_context = context;
    m_attached = true;
    onAttach();
}

void SpineViewLayer::detach() {
    if (!m_attached)
        return;
    onDetach();
    m_attached = false;
    m_context = {};
}

void SpineViewLayer::setVisible(bool visible) {
    if (visible == m_visible)
        return;
    m_visible = visible;
    if (m_attached) {
        onVisibilityChanged();
        m_context.render();
    }
}

const SpineViewScene& SpineViewLayer::scene() const {
    static const SpineViewScene kEmpty;
    return m_context.scene != nullptr ? *m_context.scene : kEmpty;
}

void SpineViewLayer::levelMeshesChanged(const std::vector<int>&) {}
void SpineViewLayer::posesChanged() {}
void SpineViewLayer::coloursChanged() {}
void SpineViewLayer::growCameraBounds(double[6]) const {}
bool SpineViewLayer::click(const SpineViewPointerEvent&) {
    return false;
}
bool SpineViewLayer::hover(const SpineViewPointerEvent&) {
    return false;
}
bool SpineViewLayer::press(const SpineViewPointerEvent&) {
    return false;
}
bool SpineViewLayer::drag(const SpineViewPointerEvent&) {
    return false;
}
bool SpineViewLayer::release(const SpineViewPointerEvent&) {
    return false;
}

} // namespace spine::widgets
