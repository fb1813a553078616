// A QOpenGLWidget hosting a VTK render window (Debian's VTK Qt module is Qt5-only; see
// docs/architecture.md, Toolchain facts).
#pragma once

#include <QOpenGLWidget>
#include <QPoint>
#include <QString>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyleTrackballCamera;
class vtkRenderer;

namespace spine::widgets {

/// Hosts a vtkGenericOpenGLRenderWindow in a QOpenGLWidget: VTK renders into the widget's
/// framebuffer inside paintGL(); Qt mouse, wheel and key events drive a trackball camera
/// (left drag rotates, middle or Shift+left drag pans, wheel or right drag zooms). Sizes are in
/// device pixels, so HiDPI screens render sharp. A click (press and release without dragging)
/// emits clicked() with the position in VTK display coordinates.
class VtkViewWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    /// Lowest OpenGL version VTK's OpenGL2 backend can use.
    static constexpr int kMinGlMajor = 3;
    static constexpr int kMinGlMinor = 2;

    explicit VtkViewWidget(QWidget* parent = nullptr);
    ~VtkViewWidget() override;

    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    vtkGenericRenderWindowInteractor* interactor() const;

    /// True once initializeGL() ran with a usable context; false before or after a failure.
    bool isRenderingReady() const { return m_ready; }
    /// Why rendering is unavailable (empty while it is fine).
    QString renderingError() const { return m_error; }

    /// Widget (logical) position -> VTK display position (device pixels, origin bottom-left).
    QPoint toDisplay(const QPointF& widgetPos) const;
    /// VTK display position (device pixels, origin bottom-left) -> widget (logical) position.
    QPointF fromDisplay(double x, double y) const;

    /// Requests a repaint (VTK renders in the next paintGL()).
    void requestRender() { update(); }

signals:
    /// No usable OpenGL (>= 3.2) context: the message says what was found.
    void renderingUnavailable(const QString& message);
    /// A click without drag, in VTK display coordinates (device pixels, origin bottom-left).
    void clicked(int displayX, int displayY, Qt::MouseButton button);
    /// The mouse moved over the view (VTK display coordinates), with no button pressed.
    void hovered(int displayX, int displayY);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;

    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void fail(const QString& message);
    void setInteractorState(const QPointF& pos, Qt::KeyboardModifiers mods, bool repeat = false);
    void updateVtkSize();

    vtkNew<vtkGenericOpenGLRenderWindow> m_renderWindow;
    vtkNew<vtkRenderer> m_renderer;
    vtkNew<vtkGenericRenderWindowInteractor> m_interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> m_style;
    bool m_ready = false;
    bool m_failed = false;
    QString m_error;
    QPoint m_pressPos;
    Qt::MouseButton m_pressButton = Qt::NoButton;
    bool m_dragged = false;
};

} // namespace spine::widgets
