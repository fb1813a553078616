// The display layers of SpineView, after 3D Slicer's displayable managers: the view hosts the
// renderer, camera and interaction; each layer owns the props of one kind of content (anatomy,
// boundary conditions and loads, results, ...), builds them from the view's scene and takes part
// in picking and mouse interaction.
#pragma once

#include "widgets/view_layers/spine_view_scene.h"

#include <QObject>
#include <QPoint>
#include <QPointF>

#include <functional>
#include <vector>

class vtkRenderer;
class vtkRenderWindow;

namespace spine::widgets {

/// What a layer draws into, and the services of the view it may call.
struct SpineViewLayerContext {
    /// The scene renderer (layer 0) with the view's camera.
    vtkRenderer* renderer = nullptr;
    /// The window of `renderer`, for a layer that adds a renderer of its own (an overlay).
    vtkRenderWindow* renderWindow = nullptr;
    /// What to draw; owned by the view, alive while the layer is attached.
    const SpineViewScene* scene = nullptr;
    /// Device pixels per logical pixel; null: 1.
    std::function<double()> devicePixelRatio;
    /// VTK display position (device pixels, origin bottom-left) to widget (logical) position;
    /// null: the display position with y counted from the top of the window.
    std::function<QPointF(double, double)> displayToWidget;
    /// Asks the view for a new frame; null: nothing.
    std::function<void()> requestRender;

    double dpr() const;
    QPointF toWidget(double displayX, double displayY) const;
    void render() const;
};

/// A mouse event as the view hands it to its layers.
struct SpineViewPointerEvent {
    QPointF position; ///< widget (logical) pixels, origin top-left
    QPoint display;   ///< VTK display (device) pixels, origin bottom-left
    Qt::MouseButton button = Qt::NoButton;
    Qt::KeyboardModifiers modifiers;
};

/// One display layer of a SpineView. The view attaches its layers in drawing order and tells them
/// when its scene changed; it offers clicks, hovering and drags to them in the reverse order (the
/// layer drawn last, on top, first) until one takes the event. A layer adds props only to the
/// renderers of its context and removes all of them when detached. Content of its own (glyphs, a
/// probe pose, a solid mesh with its stresses) reaches a layer through setters of the layer, called
/// by the application at most once per displayed frame; the layer draws it where the scene draws
/// the levels (SpineViewScene::displayedPose). Layers other than the view's own are attached with
/// SpineView::addLayer().
class SpineViewLayer : public QObject {
    Q_OBJECT
public:
    explicit SpineViewLayer(QObject* parent = nullptr);
    ~SpineViewLayer() override;

    /// Adds the layer's props (built from the context's scene) to the context's renderers.
    void attach(const SpineViewLayerContext& context);
    /// Removes every prop and observer the layer added.
    void detach();
    bool isAttached() const { return m_attached; }

    /// Shows or hides everything the layer draws (shown by default). A hidden layer is not
    /// picked and takes no mouse events.
    void setVisible(bool visible);
    bool isVisible() const { return m_visible; }

    // --- Scene changes (called by the view while attached) ---

    /// The spine was replaced (with its meshes): rebuild from the scene. The display state
    /// (poses, colours) is that of the undeformed spine.
    virtual void spineChanged() = 0;
    /// The meshes of these levels were replaced (e.g. by scanned surfaces); poses did not change.
    virtual void levelMeshesChanged(const std::vector<int>& levels);
    /// The displayed poses or the in-model flags of the scene changed.
    virtual void posesChanged();
    /// The per-level colours of the scene changed.
    virtual void coloursChanged();

    /// Grows bounds (mm, world: xmin, xmax, ymin, ymax, zmin, zmax) by the visible props the
    /// standard views should fit.
    virtual void growCameraBounds(double bounds[6]) const;

    // --- Interaction (display positions in the event; true: taken, later layers not asked) ---

    /// A click (press and release without drag).
    virtual bool click(const SpineViewPointerEvent& event);
    /// The mouse rests over the view with no button pressed.
    virtual bool hover(const SpineViewPointerEvent& event);
    /// A button press; true if the layer takes the drag that follows (move events, and the
    /// release of that button, then go to it alone instead of the camera).
    virtual bool press(const SpineViewPointerEvent& event);
    /// A move or the release during a drag the layer took; false if it no longer holds the drag
    /// (the event then goes to the camera, and so do the rest of the drag's events).
    virtual bool drag(const SpineViewPointerEvent& event);
    virtual bool release(const SpineViewPointerEvent& event);

protected:
    const SpineViewLayerContext& context() const { return m_context; }
    const SpineViewScene& scene() const;
    vtkRenderer* renderer() const { return m_context.renderer; }

    /// Add the props for the current scene / remove all of them.
    virtual void onAttach() = 0;
    virtual void onDetach() = 0;
    /// isVisible() changed.
    virtual void onVisibilityChanged() = 0;

private:
    SpineViewLayerContext m_context;
    bool m_attached = false;
    bool m_visible = true;
};

} // namespace spine::widgets
