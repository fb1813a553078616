#include "widgets/spine_view.h"

#include "widgets/units.h"
#include "widgets/view_layers/anatomy_layer.h"
#include "widgets/view_layers/layer_props.h"
#include "widgets/view_layers/results_layer.h"

#include <QCoreApplication>
#include <QImageWriter>
#include <QMouseEvent>
#include <QTimer>

#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace spine::widgets {

namespace {

constexpr int kHoverDelayMs = 120;

const char* const kViewNames[] = {"anterior", "posterior", "left", "right", "superior"};

QString tr(const char* text) {
    return QCoreApplication::translate("spine::widgets::SpineView", text);
}

} // namespace

QString standardViewName(StandardView view) {
    return QString::fromLatin1(kViewNames[static_cast<int>(view)]);
}

std::optional<StandardView> standardViewFromName(const QString& name) {
    const QString n = name.trimmed().toLower();
    for (int i = 0; i < 5; ++i)
        if (n == QLatin1String(kViewNames[i]))
            return static_cast<StandardView>(i);
    return std::nullopt;
}

QString standardViewTitle(StandardView view) {
    switch (view) {
    case StandardView::Anterior:
        return tr("Anterior view");
    case StandardView::Posterior:
        return tr("Posterior view");
    case StandardView::Left:
        return tr("Left lateral view");
    case StandardView::Right:
        return tr("Right lateral view");
    case StandardView::Superior:
        return tr("Superior view");
    }
    return {};
}

QColor SpineView::regionColor(engine::Region region) {
    return AnatomyLayer::regionColor(region);
}

QColor SpineView::discColor() {
    return AnatomyLayer::discColor();
}

QColor SpineView::highlightColor() {
    return AnatomyLayer::highlightColor();
}

QColor SpineView::landmarkColor(int landmark) {
    return AnatomyLayer::landmarkColor(landmark);
}

SpineView::SpineView(QWidget* parent) : VtkViewWidget(parent) {
    vtkRenderer* ren = renderer();
    ren->GradientBackgroundOn();
    ren->SetBackground(0.10, 0.12, 0.16);
    ren->SetBackground2(0.34, 0.38, 0.45);
    ren->SetBackgroundAlpha(1.0);
    ren->SetUseFXAA(false);

    // Orientation axes labelled with anatomical directions: X anterior, Y superior, Z right.
    vtkNew<vtkAxesActor> axes;
    axes->SetXAxisLabelText(tr("A").toUtf8().constData());
    axes->SetYAxisLabelText(tr("S").toUtf8().constData());
    axes->SetZAxisLabelText(tr("R").toUtf8().constData());
    axes->SetShaftTypeToCylinder();
    axes->SetCylinderRadius(0.04);
    axes->SetConeRadius(0.3);
    axes->SetTotalLength(1.0, 1.0, 1.0);
    for (vtkCaptionActor2D* cap : {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
                                   axes->GetZAxisCaptionActor2D()}) {
        vtkTextProperty* tp = cap->GetCaptionTextProperty();
        tp->SetFontSize(18);
        tp->BoldOn();
        tp->ItalicOff();
        tp->ShadowOff();
        tp->SetColor(1.0, 1.0, 1.0);
    }
    m_orientationWidget = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
    m_orientationWidget->SetOrientationMarker(axes);
    m_orientationWidget->SetInteractor(interactor());
    m_orientationWidget->SetViewport(0.0, 0.0, 0.16, 0.22);
    m_orientationWidget->SetEnabled(1);
    m_orientationWidget->InteractiveOff();

    // The view's own layers, in drawing order.
    auto anatomy = std::make_unique<AnatomyLayer>();
    m_anatomy = anatomy.get();
    auto results = std::make_unique<ResultsLayer>(*m_anatomy);
    m_results = results.get();
    auto boundaryConditions = std::make_unique<BoundaryConditionLayer>();
    m_boundaryConditions = boundaryConditions.get();
    addLayer(std::move(anatomy));
    addLayer(std::move(results));
    addLayer(std::move(boundaryConditions));
    connect(m_anatomy, &AnatomyLayer::picked, this, &SpineView::picked);
    connect(m_anatomy, &AnatomyLayer::hoveredOver, this, &SpineView::hoveredOver);
    connect(m_anatomy, &AnatomyLayer::surfacePicked, this, &SpineView::surfacePicked);
    connect(m_boundaryConditions, &BoundaryConditionLayer::loadGlyphPicked, this,
            &SpineView::loadGlyphPicked);
    connect(m_boundaryConditions, &BoundaryConditionLayer::loadGlyphDragged, this,
            &SpineView::loadGlyphDragged);

    connect(this, &VtkViewWidget::clicked, this, &SpineView::onClicked);
    auto* hoverTimer = new QTimer(this);
    hoverTimer->setSingleShot(true);
    hoverTimer->setInterval(kHoverDelayMs);
    auto lastHover = std::make_shared<QPoint>();
    connect(this, &VtkViewWidget::hovered, this, [hoverTimer, lastHover](int x, int y) {
        *lastHover = QPoint(x, y);
        hoverTimer->start();
    });
    connect(hoverTimer, &QTimer::timeout, this,
            [this, lastHover] { onHovered(lastHover->x(), lastHover->y()); });
}

SpineView::~SpineView() {
    if (m_orientationWidget)
        m_orientationWidget->SetEnabled(0);
    // Last attached first: a layer may use the ones below it.
    while (!m_layers.empty())
        m_layers.pop_back();
}

SpineViewLayerContext SpineView::layerContext() {
    SpineViewLayerContext c;
    c.renderer = renderer();
    c.renderWindow = renderWindow();
    c.scene = &m_scene;
    c.devicePixelRatio = [this] { return devicePixelRatioF(); };
    c.displayToWidget = [this](double x, double y) { return fromDisplay(x, y); };
    c.requestRender = [this] { requestRender(); };
    return c;
}

SpineViewLayer* SpineView::addLayer(std::unique_ptr<SpineViewLayer> layer) {
    if (!layer)
        return nullptr;
    SpineViewLayer* raw = layer.get();
    m_layers.push_back(std::move(layer));
    raw->attach(layerContext());
    requestRender();
    return raw;
}

std::vector<SpineViewLayer*> SpineView::layers() const {
    std::vector<SpineViewLayer*> out;
    for (const auto& l : m_layers)
        out.push_back(l.get());
    return out;
}

bool SpineView::hasSpine() const {
    return m_anatomy->hasSpine();
}

void SpineView::updateScannedLevels() {
    m_scene.scanned.assign(m_scene.spine.vertebrae.size(), false);
    for (std::size_t i = 0; i < m_scene.spine.vertebrae.size(); ++i)
        m_scene.scanned[i] = showsScannedSurface(static_cast<int>(i));
}

bool SpineView::showsScannedSurface(int level) const {
    if (level < 0 || level >= static_cast<int>(m_scene.spine.vertebrae.size()))
        return false;
    const auto it =
        m_levelSurfaces.find(m_scene.spine.vertebrae[static_cast<std::size_t>(level)].name);
    return it != m_levelSurfaces.end() && it->second != nullptr;
}

std::shared_ptr<const engine::TriMesh> SpineView::shownLevelMesh(int level) const {
    const engine::SpineMeshes& meshes = m_meshCache.meshes();
    if (level < 0 || level >= static_cast<int>(meshes.levels.size()))
        return nullptr;
    return meshes.levels[static_cast<std::size_t>(level)];
}

void SpineView::setLevelSurfaces(
    std::map<std::string, std::shared_ptr<const engine::TriMesh>> surfaces) {
    for (const auto& [name, mesh] : m_levelSurfaces)
        if (surfaces.find(name) == surfaces.end())
            m_meshCache.setLevelReplacement(name, nullptr);
    for (const auto& [name, mesh] : surfaces)
        m_meshCache.setLevelReplacement(name, mesh);
    m_levelSurfaces = std::move(surfaces);
    if (!hasSpine())
        return;
    // Only the levels whose surface changed get a new mesh; poses, colours, glyphs stay.
    m_meshCache.update(m_scene.spine);
    m_scene.meshes = &m_meshCache.meshes();
    updateScannedLevels();
    const std::vector<int> levels = m_meshCache.regeneratedLevels();
    for (const auto& layer : m_layers)
        layer->levelMeshesChanged(levels);
    requestRender();
}

void SpineView::setSpine(const engine::SpineAnatomy& spine, bool keepCamera) {
    const bool hadSpine = hasSpine();
    m_results->clearResults();
    m_scene.spine = spine;
    // Only the levels and discs whose inputs changed are re-meshed (an edit of one level re-meshes
    // that level and its discs).
    m_meshCache.update(m_scene.spine);
    m_scene.meshes = &m_meshCache.meshes();
    updateScannedLevels();
    m_scene.resetDisplay();
    for (const auto& layer : m_layers)
        layer->spineChanged();
    if (!(keepCamera && hadSpine))
        setStandardView(m_lastView.value_or(StandardView::Anterior));
    requestRender();
}

void SpineView::updateSceneDisplay(bool poses, bool colours) {
    m_scene.displayedPoses = m_results->displayedPoses();
    m_scene.deformed = m_results->isDeformed();
    m_scene.inModel = m_results->inModel();
    m_scene.levelColours = m_results->levelColours();
    if (poses)
        for (const auto& layer : m_layers)
            layer->posesChanged();
    if (colours)
        for (const auto& layer : m_layers)
            layer->coloursChanged();
    requestRender();
}

SpineSelection SpineView::selection() const {
    return m_anatomy->selection();
}

void SpineView::setSelection(SpineSelection selection) {
    m_anatomy->setSelection(selection);
}

void SpineView::setLandmarksVisible(bool visible) {
    m_anatomy->setLandmarksVisible(visible);
}

bool SpineView::landmarksVisible() const {
    return m_anatomy->landmarksVisible();
}

void SpineView::setDiscsVisible(bool visible) {
    m_anatomy->setDiscsVisible(visible);
}

bool SpineView::discsVisible() const {
    return m_anatomy->discsVisible();
}

void SpineView::setLevelLabelsVisible(bool visible) {
    m_anatomy->setLevelLabelsVisible(visible);
}

bool SpineView::levelLabelsVisible() const {
    return m_anatomy->levelLabelsVisible();
}

void SpineView::setOrientationAxesVisible(bool visible) {
    m_orientationWidget->SetEnabled(visible ? 1 : 0);
    m_orientationWidget->InteractiveOff();
    requestRender();
}

void SpineView::visibleBounds(double bounds[6]) const {
    bounds[0] = bounds[2] = bounds[4] = std::numeric_limits<double>::max();
    bounds[1] = bounds[3] = bounds[5] = -std::numeric_limits<double>::max();
    for (const auto& layer : m_layers)
        if (layer->isVisible())
            layer->growCameraBounds(bounds);
    if (bounds[0] > bounds[1]) {
        const double fallback[6] = {-100, 100, -100, 700, -100, 100};
        std::copy(std::begin(fallback), std::end(fallback), bounds);
    }
}

void SpineView::placeCamera(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
    vtkCamera* cam = renderer()->GetActiveCamera();
    double b[6];
    visibleBounds(b);
    const Eigen::Vector3d centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    const Eigen::Vector3d back = direction.normalized(); // from the focal point to the camera
    const Eigen::Vector3d screenUp = (up - up.dot(back) * back).normalized();
    const Eigen::Vector3d screenRight = screenUp.cross(back);

    // Extent of the bounding box across and along the view, to fit it (not its bounding sphere).
    double halfW = 0;
    double halfH = 0;
    double halfD = 0;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner(b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]);
        const Eigen::Vector3d r = corner - centre;
        halfW = std::max(halfW, std::abs(r.dot(screenRight)));
        halfH = std::max(halfH, std::abs(r.dot(screenUp)));
        halfD = std::max(halfD, std::abs(r.dot(back)));
    }
    constexpr double kViewAngleDeg = 30.0;
    constexpr double kMargin = 1.06;
    const double tanHalf = std::tan(kViewAngleDeg * std::numbers::pi / 360.0);
    const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
    // Fit the extent across the view at the centre, plus part of the depth so that near parts of
    // the model stay inside too.
    const double distance =
        0.35 * halfD +
        kMargin * std::max(halfH / tanHalf, halfW / (tanHalf * std::max(aspect, 0.1)));

    cam->SetViewAngle(kViewAngleDeg);
    cam->SetFocalPoint(centre.x(), centre.y(), centre.z());
    const Eigen::Vector3d pos = centre + back * std::max(distance, 1.0);
    cam->SetPosition(pos.x(), pos.y(), pos.z());
    cam->SetViewUp(screenUp.x(), screenUp.y(), screenUp.z());
    renderer()->ResetCameraClippingRange(b);
}

void SpineView::setStandardView(StandardView view) {
    m_lastView = view;
    using V = Eigen::Vector3d;
    switch (view) {
    case StandardView::Anterior: // from the front: patient's right on the viewer's left
        placeCamera(V::UnitX(), V::UnitY());
        break;
    case StandardView::Posterior:
        placeCamera(-V::UnitX(), V::UnitY());
        break;
    case StandardView::Left: // from the patient's left side: anterior on the viewer's left
        placeCamera(-V::UnitZ(), V::UnitY());
        break;
    case StandardView::Right:
        placeCamera(V::UnitZ(), V::UnitY());
        break;
    case StandardView::Superior: // from above, anterior at the top of the screen
        placeCamera(V::UnitY(), V::UnitX());
        break;
    }
    requestRender();
}

void SpineView::resetView() {
    vtkCamera* cam = renderer()->GetActiveCamera();
    double dop[3];
    cam->GetDirectionOfProjection(dop);
    double up[3];
    cam->GetViewUp(up);
    placeCamera(-Eigen::Vector3d(dop[0], dop[1], dop[2]), Eigen::Vector3d(up[0], up[1], up[2]));
    requestRender();
}

SpineSelection SpineView::pickAt(int displayX, int displayY) {
    return m_anatomy->pickAt(displayX, displayY);
}

SpineViewPointerEvent SpineView::pointerEvent(const QMouseEvent* event) const {
    SpineViewPointerEvent e;
    e.position = event->position();
    e.display = toDisplay(event->position());
    e.button = event->button();
    e.modifiers = event->modifiers();
    return e;
}

void SpineView::onClicked(int displayX, int displayY, Qt::MouseButton button) {
    if (button != Qt::LeftButton)
        return;
    SpineViewPointerEvent e;
    e.position = fromDisplay(displayX, displayY);
    e.display = QPoint(displayX, displayY);
    e.button = button;
    for (auto it = m_layers.rbegin(); it != m_layers.rend(); ++it)
        if ((*it)->isVisible() && (*it)->click(e))
            return;
}

void SpineView::onHovered(int displayX, int displayY) {
    SpineViewPointerEvent e;
    e.position = fromDisplay(displayX, displayY);
    e.display = QPoint(displayX, displayY);
    for (auto it = m_layers.rbegin(); it != m_layers.rend(); ++it)
        if ((*it)->isVisible() && (*it)->hover(e))
            return;
}

void SpineView::mousePressEvent(QMouseEvent* event) {
    if (isRenderingReady() && m_dragLayer == nullptr) {
        const SpineViewPointerEvent e = pointerEvent(event);
        for (auto it = m_layers.rbegin(); it != m_layers.rend(); ++it) {
            if (!(*it)->isVisible() || !(*it)->press(e))
                continue;
            m_dragLayer = it->get();
            m_dragButton = event->button();
            event->accept();
            return;
        }
    }
    VtkViewWidget::mousePressEvent(event);
}

void SpineView::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragLayer != nullptr && m_dragLayer->drag(pointerEvent(event))) {
        event->accept();
        return;
    }
    m_dragLayer = nullptr;
    VtkViewWidget::mouseMoveEvent(event);
}

void SpineView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_dragLayer == nullptr || event->button() != m_dragButton) {
        VtkViewWidget::mouseReleaseEvent(event);
        return;
    }
    SpineViewLayer* layer = m_dragLayer;
    m_dragLayer = nullptr;
    if (!layer->release(pointerEvent(event))) {
        VtkViewWidget::mouseReleaseEvent(event);
        return;
    }
    event->accept();
}

QPointF SpineView::projectToWidget(const Eigen::Vector3d& p_W) {
    vtkRenderer* ren = renderer();
    const Eigen::Vector3d p = p_W * kMmPerM;
    ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    return fromDisplay(d[0], d[1]);
}

QImage SpineView::renderImage() {
    return grabFramebuffer().convertToFormat(QImage::Format_RGB888);
}

bool SpineView::saveScreenshot(const QString& path, QString* error) {
    auto setError = [error](const QString& e) {
        if (error != nullptr)
            *error = e;
        return false;
    };
    if (!isRenderingReady())
        return setError(renderingError().isEmpty() ? tr("The 3D view could not be rendered.")
                                                   : renderingError());
    const QImage image = renderImage();
    if (image.isNull())
        return setError(tr("The 3D view could not be rendered."));
    QImageWriter writer(path, "png");
    if (!writer.write(image))
        return setError(tr("Could not write \"%1\": %2").arg(path, writer.errorString()));
    return true;
}

vtkActor* SpineView::levelActor(int level) const {
    return m_anatomy->levelActor(level);
}

vtkActor* SpineView::discActor(int disc) const {
    return m_anatomy->discActor(disc);
}

QColor SpineView::actorColor(vtkActor* actor) {
    return actorColorOf(actor);
}

// --- Boundary-condition and load glyphs -------------------------------------------------------

vtkRenderer* SpineView::glyphRenderer() {
    return m_boundaryConditions->glyphRenderer();
}

void SpineView::setConstraintGlyphs(std::vector<ConstraintGlyph> glyphs) {
    m_boundaryConditions->setConstraintGlyphs(std::move(glyphs));
}

const std::vector<ConstraintGlyph>& SpineView::constraintGlyphs() const {
    return m_boundaryConditions->constraintGlyphs();
}

void SpineView::setLoadGlyphs(std::vector<LoadGlyph> glyphs) {
    m_boundaryConditions->setLoadGlyphs(std::move(glyphs));
}

const std::vector<LoadGlyph>& SpineView::loadGlyphs() const {
    return m_boundaryConditions->loadGlyphs();
}

void SpineView::setForceScale(double mmPerN) {
    m_boundaryConditions->setForceScale(mmPerN);
}

double SpineView::forceScaleMmPerN() const {
    return m_boundaryConditions->forceScaleMmPerN();
}

double SpineView::forceArrowLengthMm(double newtons) const {
    return m_boundaryConditions->forceArrowLengthMm(newtons);
}

std::optional<Eigen::Vector3d> SpineView::forceTail_W(int index) const {
    return m_boundaryConditions->forceTail_W(index);
}

std::vector<vtkActor*> SpineView::constraintGlyphActors(int index) const {
    return m_boundaryConditions->constraintGlyphActors(index);
}

std::vector<vtkProp*> SpineView::loadGlyphProps(int index) const {
    return m_boundaryConditions->loadGlyphProps(index);
}

// --- Deformed results -------------------------------------------------------------------------

Eigen::Isometry3d SpineView::displayedPose(int level) const {
    return m_scene.displayedPose(level);
}

void SpineView::setDeformedPoses(const std::vector<Eigen::Isometry3d>& X_WV, double scale,
                                 bool showGhost, const std::vector<bool>& inModel) {
    m_results->setDeformation(X_WV, scale, showGhost, inModel);
    updateSceneDisplay(true, true);
}

bool SpineView::isDeformed() const {
    return m_results->isDeformed();
}

void SpineView::setColourByDisplacement(const std::vector<double>& perLevel_m) {
    m_results->setDisplacement(perLevel_m);
    updateSceneDisplay(false, true);
}

bool SpineView::colouredByDisplacement() const {
    return m_results->colouredByDisplacement();
}

std::vector<vtkActor*> SpineView::ghostActors() const {
    return m_results->ghostActors();
}

vtkScalarBarActor* SpineView::scalarBar() const {
    return m_results->scalarBar();
}

QColor SpineView::displacementColor(double value_m) const {
    return m_results->displacementColor(value_m);
}

} // namespace spine::widgets
