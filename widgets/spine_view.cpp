#include "widgets/spine_view.h"

#include "engine/geometry/spine_meshes.h"
#include "widgets/results_poses.h"
#include "widgets/units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImageWriter>
#include <QMouseEvent>
#include <QTimer>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkArrowSource.h>
#include <vtkAxesActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace spine::widgets {

namespace {

constexpr double kLandmarkRadiusMm = 1.6;
constexpr int kHoverDelayMs = 120;

const char* const kViewNames[] = {"anterior", "posterior", "left", "right", "superior"};

/// Engine mesh (m) -> VTK polydata (mm), with normals.
vtkSmartPointer<vtkPolyData> toPolyData(const engine::TriMesh& mesh) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3d p = mesh.vertices[i] * kMmPerM;
        points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
    }
    vtkNew<vtkCellArray> polys;
    polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                         static_cast<vtkIdType>(3 * mesh.triangles.size()));
    for (const auto& t : mesh.triangles) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        polys->InsertNextCell(3, ids);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    if (mesh.normals.size() == mesh.vertices.size() && !mesh.normals.empty()) {
        vtkNew<vtkDoubleArray> normals;
        normals->SetNumberOfComponents(3);
        normals->SetName("Normals");
        normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.normals.size()));
        for (std::size_t i = 0; i < mesh.normals.size(); ++i)
            normals->SetTuple3(static_cast<vtkIdType>(i), mesh.normals[i].x(), mesh.normals[i].y(),
                               mesh.normals[i].z());
        poly->GetPointData()->SetNormals(normals);
        return poly;
    }
    vtkNew<vtkPolyDataNormals> normalsFilter;
    normalsFilter->SetInputData(poly);
    normalsFilter->SetFeatureAngle(60.0);
    normalsFilter->SplittingOn();
    normalsFilter->ConsistencyOff();
    normalsFilter->AutoOrientNormalsOff();
    normalsFilter->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(normalsFilter->GetOutput());
    return out;
}

/// X_WV (m) -> VTK matrix (mm).
vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const Eigen::Isometry3d& X) {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            m->SetElement(r, c, X.linear()(r, c));
        m->SetElement(r, 3, X.translation()(r) * kMmPerM);
    }
    return m;
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* poly) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* prop = actor->GetProperty();
    prop->SetInterpolationToPhong();
    prop->SetAmbient(0.12);
    prop->SetDiffuse(0.85);
    prop->SetSpecular(0.18);
    prop->SetSpecularPower(18.0);
    return actor;
}

void setColor(vtkActor* actor, const QColor& c) {
    actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
}

QString tr(const char* text) {
    return QCoreApplication::translate("spine::widgets::SpineView", text);
}

// Glyph colours: supports in a grounded teal, forces red, moments violet, the selected load yellow.
const QColor kSupportColor = QColor::fromRgbF(0.10f, 0.72f, 0.62f);
const QColor kSupportDarkColor = QColor::fromRgbF(0.04f, 0.30f, 0.26f);
const QColor kForceColor = QColor::fromRgbF(0.92f, 0.18f, 0.14f);
const QColor kMomentColor = QColor::fromRgbF(0.62f, 0.30f, 0.92f);
const QColor kSelectedLoadColor = QColor::fromRgbF(1.0f, 0.86f, 0.12f);
const QColor kGhostColor = QColor::fromRgbF(0.72f, 0.74f, 0.78f);
constexpr double kGhostOpacity = 0.22;
constexpr double kDragHandlePx = 12.0;

/// A unit vector perpendicular to a (any).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& a) {
    const Eigen::Vector3d t =
        std::abs(a.x()) < 0.8 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return a.cross(t).normalized();
}

/// Transforms polydata (mm) by a rotation taking the x axis to `axis`, a uniform scale and a
/// translation to `origin`.
vtkSmartPointer<vtkPolyData> placed(vtkPolyData* in, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& axis, double scale) {
    const Eigen::Vector3d x = axis.normalized();
    const Eigen::Vector3d y = perpendicular(x);
    const Eigen::Vector3d z = x.cross(y);
    vtkNew<vtkMatrix4x4> m;
    for (int r = 0; r < 3; ++r) {
        m->SetElement(r, 0, x(r) * scale);
        m->SetElement(r, 1, y(r) * scale);
        m->SetElement(r, 2, z(r) * scale);
        m->SetElement(r, 3, origin(r));
    }
    vtkNew<vtkTransform> t;
    t->SetMatrix(m);
    vtkNew<vtkTransformPolyDataFilter> f;
    f->SetInputData(in);
    f->SetTransform(t);
    f->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(f->GetOutput());
    return out;
}

/// An arrow (mm) from `tail` along `dir` of `length`, with a head of fixed size.
vtkSmartPointer<vtkPolyData> arrowMesh(const Eigen::Vector3d& tail, const Eigen::Vector3d& dir,
                                       double length, double shaftRadius = 1.8,
                                       double headLength = 12.0, double headRadius = 5.0) {
    const double L = std::max(length, 1e-6);
    const double head = std::min(headLength, 0.6 * L);
    vtkNew<vtkArrowSource> arrow;
    arrow->SetTipResolution(24);
    arrow->SetShaftResolution(16);
    arrow->SetTipLength(head / L);
    arrow->SetTipRadius(headRadius / L);
    arrow->SetShaftRadius(shaftRadius / L);
    arrow->Update();
    return placed(arrow->GetOutput(), tail, dir, L);
}

vtkSmartPointer<vtkPolyData> coneMesh(const Eigen::Vector3d& tip, const Eigen::Vector3d& dir,
                                      double height, double radius) {
    vtkNew<vtkConeSource> cone;
    cone->SetResolution(24);
    cone->SetHeight(1.0);
    cone->SetRadius(radius / height);
    cone->SetCenter(-0.5, 0, 0); // tip at the origin, pointing along +x
    cone->SetDirection(1, 0, 0);
    cone->Update();
    return placed(cone->GetOutput(), tip, dir, height);
}

vtkSmartPointer<vtkPolyData> boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
    cube->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(cube->GetOutput());
    return out;
}

/// A tube (mm) along a polyline.
vtkSmartPointer<vtkPolyData> tubeMesh(const std::vector<Eigen::Vector3d>& line, double radius) {
    vtkNew<vtkPoints> pts;
    for (const auto& p : line)
        pts->InsertNextPoint(p.x(), p.y(), p.z());
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(static_cast<int>(line.size()));
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(line.size()); ++i)
        lines->InsertCellPoint(i);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetLines(lines);
    vtkNew<vtkTubeFilter> tube;
    tube->SetInputData(poly);
    tube->SetRadius(radius);
    tube->SetNumberOfSides(12);
    tube->CappingOn();
    tube->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(tube->GetOutput());
    return out;
}

/// A circle (mm) of `radius` about `axis` through `centre`, from angle a0 to a1 (rad).
std::vector<Eigen::Vector3d> arc(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                                 double radius, double a0, double a1, int segments = 48) {
    const Eigen::Vector3d n = axis.normalized();
    const Eigen::Vector3d u = perpendicular(n);
    const Eigen::Vector3d v = n.cross(u);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i <= segments; ++i) {
        const double a = a0 + (a1 - a0) * i / segments;
        pts.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
    }
    return pts;
}

vtkSmartPointer<vtkActor> glyphActor(vtkPolyData* poly, const QColor& c) {
    auto a = makeActor(poly);
    setColor(a, c);
    a->GetProperty()->SetAmbient(0.55);
    a->GetProperty()->SetDiffuse(0.65);
    a->GetProperty()->SetSpecular(0.30);
    return a;
}

vtkSmartPointer<vtkBillboardTextActor3D> glyphLabel(const QString& text, const Eigen::Vector3d& p,
                                                    const QColor& c, double dpr) {
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(text.toUtf8().constData());
    label->SetPosition(p.x(), p.y(), p.z());
    vtkTextProperty* tp = label->GetTextProperty();
    tp->SetFontSize(static_cast<int>(std::lround(17 * dpr)));
    tp->BoldOn();
    tp->SetColor(c.redF(), c.greenF(), c.blueF());
    tp->SetBackgroundColor(0.05, 0.06, 0.09);
    tp->SetBackgroundOpacity(0.6);
    tp->SetJustificationToCentered();
    tp->SetVerticalJustificationToCentered();
    label->PickableOff();
    return label;
}

QString magnitudeText(double value, const QString& unit) {
    const double a = std::abs(value);
    const int decimals = a >= 10 ? 0 : (a >= 1 ? 1 : 2);
    return QStringLiteral("%1 %2").arg(QString::number(a, 'f', decimals), unit);
}

/// Translation-only VTK matrix (mm).
vtkSmartPointer<vtkMatrix4x4> translationMatrix(const Eigen::Vector3d& d_mm) {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r)
        m->SetElement(r, 3, d_mm(r));
    return m;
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
    // Bone tones, distinguishable by region at a glance but all read as bone.
    switch (region) {
    case engine::Region::Cervical:
        return QColor::fromRgbF(0.95f, 0.91f, 0.76f); // pale ivory
    case engine::Region::Thoracic:
        return QColor::fromRgbF(0.93f, 0.81f, 0.69f); // warm beige
    case engine::Region::Lumbar:
        return QColor::fromRgbF(0.86f, 0.77f, 0.58f); // sand
    case engine::Region::Sacrum:
    case engine::Region::Pelvis:
        return QColor::fromRgbF(0.76f, 0.66f, 0.50f); // ochre
    }
    return Qt::lightGray;
}

QColor SpineView::discColor() {
    return QColor::fromRgbF(0.55f, 0.72f, 0.88f);
}

QColor SpineView::highlightColor() {
    return QColor::fromRgbF(1.0f, 0.50f, 0.10f);
}

QColor SpineView::landmarkColor(int landmark) {
    static const std::array<QColor, 5> colors{{
        QColor::fromRgbF(0.90f, 0.16f, 0.16f), // A: upper endplate centre - red
        QColor::fromRgbF(0.15f, 0.45f, 0.95f), // B: lower endplate centre - blue
        QColor::fromRgbF(0.15f, 0.75f, 0.25f), // C: left transverse tip - green
        QColor::fromRgbF(0.85f, 0.20f, 0.85f), // D: right transverse tip - magenta
        QColor::fromRgbF(0.98f, 0.85f, 0.10f), // E: spinous tip - yellow
    }};
    return colors.at(static_cast<std::size_t>(std::clamp(landmark, 0, 4)));
}

SpineView::SpineView(QWidget* parent) : VtkViewWidget(parent) {
    vtkRenderer* ren = renderer();
    ren->GradientBackgroundOn();
    ren->SetBackground(0.10, 0.12, 0.16);
    ren->SetBackground2(0.34, 0.38, 0.45);
    ren->SetBackgroundAlpha(1.0);
    ren->SetUseFXAA(false);

    m_picker = vtkSmartPointer<vtkCellPicker>::New();
    m_picker->SetTolerance(0.0005);
    m_picker->PickFromListOn();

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

    buildLegend();

    m_lut = vtkSmartPointer<vtkLookupTable>::New();
    m_lut->SetHueRange(0.667, 0.0); // blue (no motion) to red (largest)
    m_lut->SetSaturationRange(0.85, 0.85);
    m_lut->SetValueRange(0.95, 0.95);
    m_lut->SetNumberOfTableValues(256);
    m_lut->SetTableRange(0.0, 1.0);
    m_lut->Build();
    m_scalarBar = vtkSmartPointer<vtkScalarBarActor>::New();
    m_scalarBar->SetLookupTable(m_lut);
    m_scalarBar->SetTitle(tr("Displacement\n(mm)").toUtf8().constData());
    m_scalarBar->SetNumberOfLabels(5);
    m_scalarBar->SetLabelFormat("%.1f");
    m_scalarBar->SetMaximumWidthInPixels(90);
    m_scalarBar->SetPosition(0.85, 0.25);
    m_scalarBar->SetWidth(0.1);
    m_scalarBar->SetHeight(0.5);
    m_scalarBar->UnconstrainedFontSizeOn();
    m_scalarBar->GetTitleTextProperty()->SetFontSize(14);
    m_scalarBar->GetTitleTextProperty()->ShadowOn();
    m_scalarBar->GetLabelTextProperty()->SetFontSize(13);
    m_scalarBar->GetLabelTextProperty()->ShadowOn();
    m_scalarBar->SetVisibility(false);
    m_scalarBar->PickableOff();
    renderer()->AddActor2D(m_scalarBar);

    vtkNew<vtkCallbackCommand> onStart;
    onStart->SetCallback(&SpineView::onRenderStart);
    onStart->SetClientData(this);
    renderer()->AddObserver(vtkCommand::StartEvent, onStart);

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
}

void SpineView::buildLegend() {
    static const char* const kLabels[5] = {
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "A  upper endplate centre"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "B  lower endplate centre"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "C  left transverse process tip"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "D  right transverse process tip"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "E  spinous process tip"),
    };
    for (int i = 0; i < 5; ++i) {
        auto text = vtkSmartPointer<vtkTextActor>::New();
        text->SetInput((QStringLiteral("\u25CF ") + tr(kLabels[i])).toUtf8().constData());
        vtkTextProperty* tp = text->GetTextProperty();
        tp->SetFontSize(15);
        tp->BoldOn();
        tp->ShadowOn();
        const QColor c = landmarkColor(i);
        tp->SetColor(c.redF(), c.greenF(), c.blueF());
        text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        text->GetPositionCoordinate()->SetValue(0.015, 0.97 - 0.04 * (i + 1));
        text->SetVisibility(m_landmarksVisible);
        renderer()->AddActor2D(text);
        m_legendActors.push_back(text);
    }
}

void SpineView::clearScene() {
    vtkRenderer* ren = renderer();
    for (auto& a : m_levelActors)
        ren->RemoveActor(a);
    for (auto& a : m_discActors)
        ren->RemoveActor(a);
    for (auto& a : m_landmarkActors)
        ren->RemoveActor(a);
    for (auto& a : m_labelActors)
        if (a)
            ren->RemoveActor(a);
    for (auto& a : m_ghostActors)
        ren->RemoveActor(a);
    m_ghostActors.clear();
    m_labelActors.clear();
    m_levelActors.clear();
    m_discActors.clear();
    m_landmarkActors.clear();
    m_discRestPoints.clear();
    m_discHeightWeights.clear();
    m_discHiddenByResults.clear();
    m_deformedPoses.clear();
    m_inModel.clear();
    m_displacement.clear();
    m_scalarBar->SetVisibility(false);
    m_propToSelection.clear();
    m_picker->InitializePickList();
    m_selection = SpineSelection::none();
    m_hover = SpineSelection::none();
}

QString SpineView::levelLabelText(int level) const {
    const engine::Vertebra& v = m_spine.vertebrae[static_cast<std::size_t>(level)];
    const QString name =
        v.region == engine::Region::Sacrum ? tr("Sacrum") : QString::fromStdString(v.name);
    return showsScannedSurface(level) ? tr("%1 (scan)").arg(name) : name;
}

bool SpineView::showsScannedSurface(int level) const {
    if (level < 0 || level >= static_cast<int>(m_spine.vertebrae.size()))
        return false;
    const auto it = m_levelSurfaces.find(m_spine.vertebrae[static_cast<std::size_t>(level)].name);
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
    const engine::SpineMeshes& meshes = m_meshCache.update(m_spine);
    for (int i : m_meshCache.regeneratedLevels()) {
        const auto k = static_cast<std::size_t>(i);
        if (k >= m_levelActors.size())
            continue;
        vtkPolyDataMapper::SafeDownCast(m_levelActors[k]->GetMapper())
            ->SetInputData(toPolyData(*meshes.levels[k]));
        if (k < m_labelActors.size() && m_labelActors[k])
            m_labelActors[k]->SetInput(levelLabelText(i).toUtf8().constData());
    }
    if (!m_meshCache.regeneratedLevels().empty() && m_ghostVisible)
        rebuildGhost();
    requestRender();
}

void SpineView::setSpine(const engine::SpineAnatomy& spine, bool keepCamera) {
    const bool hadSpine = hasSpine();
    clearScene();
    m_spine = spine;
    vtkRenderer* ren = renderer();
    // Only the levels and discs whose inputs changed are re-meshed (an edit of one level re-meshes
    // that level and its discs).
    const engine::SpineMeshes& meshes = m_meshCache.update(m_spine);

    for (std::size_t i = 0; i < m_spine.vertebrae.size(); ++i) {
        const engine::Vertebra& v = m_spine.vertebrae[i];
        auto actor = makeActor(toPolyData(*meshes.levels[i]));
        actor->SetUserMatrix(toVtkMatrix(v.X_WV));
        ren->AddActor(actor);
        m_picker->AddPickList(actor);
        m_propToSelection[actor.Get()] = SpineSelection::level(static_cast<int>(i));
        m_levelActors.push_back(actor);

        vtkSmartPointer<vtkTextActor> label;
        if (v.region != engine::Region::Pelvis) {
            label = vtkSmartPointer<vtkTextActor>::New();
            label->SetInput(levelLabelText(static_cast<int>(i)).toUtf8().constData());
            vtkTextProperty* tp = label->GetTextProperty();
            tp->SetFontSize(static_cast<int>(std::lround(13 * devicePixelRatioF())));
            tp->BoldOn();
            tp->ShadowOff();
            tp->SetColor(0.95, 0.96, 0.98);
            tp->SetBackgroundColor(0.08, 0.10, 0.14);
            tp->SetBackgroundOpacity(0.55);
            tp->SetFrame(false);
            tp->SetJustificationToRight();
            tp->SetVerticalJustificationToCentered();
            label->PickableOff();
            label->SetVisibility(m_labelsVisible);
            ren->AddActor2D(label);
        }
        m_labelActors.push_back(label);

        const engine::Landmarks lm = v.landmarksWorld();
        for (int k = 0; k < 5; ++k) {
            vtkNew<vtkSphereSource> sphere;
            const Eigen::Vector3d p = lm[k] * kMmPerM;
            sphere->SetCenter(p.x(), p.y(), p.z());
            sphere->SetRadius(kLandmarkRadiusMm);
            sphere->SetThetaResolution(14);
            sphere->SetPhiResolution(10);
            sphere->Update();
            auto la = makeActor(sphere->GetOutput());
            setColor(la, landmarkColor(k));
            la->GetProperty()->SetAmbient(0.3);
            la->SetVisibility(m_landmarksVisible);
            la->PickableOff();
            ren->AddActor(la);
            m_landmarkActors.push_back(la);
        }
    }
    for (std::size_t i = 0; i < m_spine.discs.size(); ++i) {
        const engine::Disc& d = m_spine.discs[i];
        const engine::TriMesh& mesh = *meshes.discs[i];
        auto actor = makeActor(toPolyData(mesh));
        actor->GetProperty()->SetSpecular(0.35);
        actor->GetProperty()->SetOpacity(1.0);
        actor->SetVisibility(m_discsVisible && !mesh.empty());
        ren->AddActor(actor);
        m_picker->AddPickList(actor);
        m_propToSelection[actor.Get()] = SpineSelection::disc(static_cast<int>(i));
        m_discActors.push_back(actor);

        // For the deformed display: the rest points and each vertex's height between the lower
        // endplate of the upper vertebra (weight 1) and the upper endplate of the lower (0).
        vtkPolyData* poly = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
        m_discRestPoints.emplace_back(poly->GetPoints());
        std::vector<double> weights(static_cast<std::size_t>(poly->GetNumberOfPoints()), 0.5);
        if (d.upper >= 0 && d.lower >= 0) {
            const Eigen::Vector3d top =
                m_spine.vertebrae[static_cast<std::size_t>(d.upper)].lowerWorld().centre * kMmPerM;
            const Eigen::Vector3d bottom =
                m_spine.vertebrae[static_cast<std::size_t>(d.lower)].upperWorld().centre * kMmPerM;
            const Eigen::Vector3d axis = top - bottom;
            const double len2 = axis.squaredNorm();
            for (vtkIdType k = 0; k < poly->GetNumberOfPoints() && len2 > 0; ++k) {
                double q[3];
                poly->GetPoint(k, q);
                const double t = (Eigen::Vector3d(q[0], q[1], q[2]) - bottom).dot(axis) / len2;
                weights[static_cast<std::size_t>(k)] = std::clamp(t, 0.0, 1.0);
            }
        }
        m_discHeightWeights.push_back(std::move(weights));
    }
    rebuildConstraintGlyphs();
    rebuildLoadGlyphs();
    applyColors();
    if (!(keepCamera && hadSpine))
        setStandardView(m_lastView.value_or(StandardView::Anterior));
    requestRender();
}

void SpineView::applyColors() {
    for (std::size_t i = 0; i < m_levelActors.size(); ++i) {
        const bool selected = m_selection == SpineSelection::level(static_cast<int>(i));
        const bool hovered = !selected && m_hover == SpineSelection::level(static_cast<int>(i));
        QColor c = selected ? highlightColor() : regionColor(m_spine.vertebrae[i].region);
        const bool outside = isDeformed() && i < m_inModel.size() && !m_inModel[i];
        if (!selected && !outside && i < m_displacement.size())
            c = displacementColor(m_displacement[i]);
        vtkActor* a = m_levelActors[i];
        setColor(a, c);
        a->GetProperty()->SetAmbient(selected ? 0.35 : (hovered ? 0.28 : 0.12));
    }
    for (std::size_t i = 0; i < m_discActors.size(); ++i) {
        const bool selected = m_selection == SpineSelection::disc(static_cast<int>(i));
        setColor(m_discActors[i], selected ? highlightColor() : discColor());
        m_discActors[i]->GetProperty()->SetAmbient(selected ? 0.35 : 0.12);
    }
}

void SpineView::setSelection(SpineSelection selection) {
    if (selection.kind == SpineSelection::Kind::Level &&
        (selection.index < 0 || selection.index >= static_cast<int>(m_levelActors.size())))
        selection = SpineSelection::none();
    if (selection.kind == SpineSelection::Kind::Disc &&
        (selection.index < 0 || selection.index >= static_cast<int>(m_discActors.size())))
        selection = SpineSelection::none();
    if (selection == m_selection)
        return;
    m_selection = selection;
    applyColors();
    requestRender();
}

void SpineView::setLandmarksVisible(bool visible) {
    m_landmarksVisible = visible;
    for (auto& a : m_landmarkActors)
        a->SetVisibility(visible);
    for (auto& t : m_legendActors)
        t->SetVisibility(visible);
    requestRender();
}

void SpineView::setDiscsVisible(bool visible) {
    m_discsVisible = visible;
    for (std::size_t i = 0; i < m_discActors.size(); ++i)
        m_discActors[i]->SetVisibility(
            visible && !(i < m_discHiddenByResults.size() && m_discHiddenByResults[i]));
    requestRender();
}

void SpineView::setLevelLabelsVisible(bool visible) {
    m_labelsVisible = visible;
    for (auto& a : m_labelActors)
        if (a)
            a->SetVisibility(visible);
    requestRender();
}

void SpineView::onRenderStart(vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<SpineView*>(clientData)->updateLabelPositions();
}

void SpineView::updateLabelPositions() {
    // Text sizes are in device pixels: follow the screen's pixel ratio (HiDPI).
    const double dpr = devicePixelRatioF();
    for (auto& t : m_legendActors)
        t->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(15 * dpr)));
    for (auto& a : m_labelActors)
        if (a)
            a->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(13 * dpr)));
    if (!m_labelsVisible || m_labelActors.empty())
        return;
    vtkCamera* cam = renderer()->GetActiveCamera();
    double dop[3];
    double up[3];
    cam->GetDirectionOfProjection(dop);
    cam->GetViewUp(up);
    const Eigen::Vector3d d(dop[0], dop[1], dop[2]);
    const Eigen::Vector3d u(up[0], up[1], up[2]);
    // Looking down (or up) the spine the labels would pile up on each other: hide them.
    const bool axial = std::abs(d.y()) > 0.6;
    for (auto& a : m_labelActors)
        if (a)
            a->SetVisibility(!axial);
    if (axial)
        return;
    // Screen-left in world coordinates; flipped to the anterior side (where the bodies end
    // sooner than the spinous processes) when the view is lateral.
    Eigen::Vector3d side = u.cross(d).normalized();
    bool onScreenLeft = true;
    if (side.x() < -0.2) {
        side = -side;
        onScreenLeft = false;
    }
    constexpr double kGapMm = 6.0;
    for (std::size_t i = 0; i < m_labelActors.size() && i < m_spine.vertebrae.size(); ++i) {
        vtkTextActor* label = m_labelActors[i];
        if (label == nullptr)
            continue;
        const engine::Vertebra& v = m_spine.vertebrae[i];
        if (onScreenLeft)
            label->GetTextProperty()->SetJustificationToRight();
        else
            label->GetTextProperty()->SetJustificationToLeft();
        const Eigen::Vector3d sideLocal = v.X_WV.linear().transpose() * side;
        const double halfSpan = v.region == engine::Region::Sacrum
                                    ? 0.5 * toMm(v.dims.meanEndplateWidth())
                                    : 0.5 * toMm(v.dims.transverseProcessSpan);
        const double halfDepth = 0.5 * toMm(v.dims.meanEndplateDepth());
        const double reach = std::abs(sideLocal.z()) * std::max(halfSpan, halfDepth) +
                             std::abs(sideLocal.x()) * halfDepth + kGapMm;
        const Eigen::Vector3d p =
            displayedPose(static_cast<int>(i)).translation() * kMmPerM + side * reach;
        vtkRenderer* ren = renderer();
        ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
        ren->WorldToDisplay();
        double dp[3];
        ren->GetDisplayPoint(dp);
        label->SetDisplayPosition(static_cast<int>(std::lround(dp[0])),
                                  static_cast<int>(std::lround(dp[1])));
    }
}

void SpineView::setOrientationAxesVisible(bool visible) {
    m_orientationWidget->SetEnabled(visible ? 1 : 0);
    m_orientationWidget->InteractiveOff();
    requestRender();
}

void SpineView::visibleBounds(double bounds[6]) const {
    bounds[0] = bounds[2] = bounds[4] = std::numeric_limits<double>::max();
    bounds[1] = bounds[3] = bounds[5] = -std::numeric_limits<double>::max();
    auto grow = [bounds](vtkActor* a) {
        if (!a->GetVisibility())
            return;
        const double* b = a->GetBounds();
        for (int k = 0; k < 3; ++k) {
            bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
            bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
        }
    };
    for (const auto& a : m_levelActors)
        grow(a);
    for (const auto& a : m_discActors)
        grow(a);
    // Supports (e.g. the ground plate under a fixed pelvis) are part of the picture.
    for (const auto& group : m_constraintProps)
        for (const auto& p : group)
            if (auto* a = vtkActor::SafeDownCast(p))
                grow(a);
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
    if (m_propToSelection.empty())
        return SpineSelection::none();
    if (m_picker->Pick(displayX, displayY, 0.0, renderer()) == 0)
        return SpineSelection::none();
    const auto it = m_propToSelection.find(m_picker->GetActor());
    return it == m_propToSelection.end() ? SpineSelection::none() : it->second;
}

void SpineView::onClicked(int displayX, int displayY, Qt::MouseButton button) {
    if (button != Qt::LeftButton)
        return;
    if (!m_propToLoad.empty() &&
        m_glyphPicker->Pick(displayX, displayY, 0.0, glyphRenderer()) != 0) {
        const auto it = m_propToLoad.find(m_glyphPicker->GetActor());
        if (it != m_propToLoad.end()) {
            emit loadGlyphPicked(it->second);
            return;
        }
    }
    const SpineSelection s = pickAt(displayX, displayY);
    setSelection(s);
    emit picked(s);
    if (s.kind == SpineSelection::Kind::Level) {
        double p[3];
        m_picker->GetPickPosition(p);
        // Back to the level's initial configuration (the drawn pose may be deformed).
        const Eigen::Vector3d drawn = Eigen::Vector3d(p[0], p[1], p[2]) / kMmPerM;
        const Eigen::Isometry3d X0 = m_spine.vertebrae[static_cast<std::size_t>(s.index)].X_WV;
        emit surfacePicked(s, X0 * (displayedPose(s.index).inverse() * drawn));
    }
}

void SpineView::onHovered(int displayX, int displayY) {
    const SpineSelection s = pickAt(displayX, displayY);
    if (s == m_hover)
        return;
    m_hover = s;
    applyColors();
    requestRender();
    emit hoveredOver(s);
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
    if (level < 0 || level >= static_cast<int>(m_levelActors.size()))
        return nullptr;
    return m_levelActors[static_cast<std::size_t>(level)];
}

vtkActor* SpineView::discActor(int disc) const {
    if (disc < 0 || disc >= static_cast<int>(m_discActors.size()))
        return nullptr;
    return m_discActors[static_cast<std::size_t>(disc)];
}

QColor SpineView::actorColor(vtkActor* actor) {
    if (actor == nullptr)
        return {};
    double c[3];
    actor->GetProperty()->GetColor(c);
    return QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]),
                            static_cast<float>(c[2]));
}

// --- Boundary-condition and load glyphs -------------------------------------------------------

vtkRenderer* SpineView::glyphRenderer() {
    if (!m_glyphRenderer) {
        // Supports and loads are drawn over the bones (as FE pre-processors do): an arrow into a
        // body centre would otherwise be hidden inside the vertebra. Same camera, layer 1
        // (created on first use, so views without glyphs render exactly as before).
        m_glyphRenderer = vtkSmartPointer<vtkRenderer>::New();
        m_glyphRenderer->SetLayer(1);
        m_glyphRenderer->SetActiveCamera(renderer()->GetActiveCamera());
        m_glyphRenderer->InteractiveOff();
        m_glyphRenderer->SetUseFXAA(false);
        if (renderWindow()->GetNumberOfLayers() < 2)
            renderWindow()->SetNumberOfLayers(2);
        renderWindow()->AddRenderer(m_glyphRenderer);
        vtkNew<vtkCallbackCommand> onStart;
        onStart->SetCallback(&SpineView::onGlyphRenderStart);
        onStart->SetClientData(this);
        m_glyphRenderer->AddObserver(vtkCommand::StartEvent, onStart);
        vtkNew<vtkCallbackCommand> onEnd;
        onEnd->SetCallback(&SpineView::onGlyphRenderEnd);
        onEnd->SetClientData(this);
        m_glyphRenderer->AddObserver(vtkCommand::EndEvent, onEnd);
        m_glyphPicker = vtkSmartPointer<vtkCellPicker>::New();
        m_glyphPicker->SetTolerance(0.002);
        m_glyphPicker->PickFromListOn();
    }
    return m_glyphRenderer;
}

void SpineView::onGlyphRenderStart(vtkObject*, unsigned long, void* clientData, void*) {
    // The shared camera's clipping range fits the bones: widen it to the glyphs for this layer.
    auto* self = static_cast<SpineView*>(clientData);
    vtkCamera* cam = self->m_glyphRenderer->GetActiveCamera();
    cam->GetClippingRange(self->m_savedClipping.data());
    double b[6];
    self->m_glyphRenderer->ComputeVisiblePropBounds(b);
    if (b[0] > b[1])
        return;
    double pos[3];
    double dop[3];
    cam->GetPosition(pos);
    cam->GetDirectionOfProjection(dop);
    double nearest = self->m_savedClipping[0];
    double farthest = self->m_savedClipping[1];
    for (int i = 0; i < 8; ++i) {
        const double corner[3] = {b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]};
        const double d = (corner[0] - pos[0]) * dop[0] + (corner[1] - pos[1]) * dop[1] +
                         (corner[2] - pos[2]) * dop[2];
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
    }
    cam->SetClippingRange(std::max(nearest * 0.9, 0.01 * farthest), farthest * 1.05);
}

void SpineView::onGlyphRenderEnd(vtkObject*, unsigned long, void* clientData, void*) {
    auto* self = static_cast<SpineView*>(clientData);
    self->m_glyphRenderer->GetActiveCamera()->SetClippingRange(self->m_savedClipping.data());
}

void SpineView::removeGlyphActors(std::vector<std::vector<vtkSmartPointer<vtkProp>>>& actors) {
    for (auto& group : actors)
        for (auto& p : group) {
            glyphRenderer()->RemoveViewProp(p);
            m_propToLoad.erase(p.Get());
            m_glyphPicker->DeletePickList(p);
        }
    actors.clear();
}

void SpineView::setConstraintGlyphs(std::vector<ConstraintGlyph> glyphs) {
    m_constraintGlyphs = std::move(glyphs);
    rebuildConstraintGlyphs();
    requestRender();
}

void SpineView::rebuildConstraintGlyphs() {
    removeGlyphActors(m_constraintProps);
    const int n = static_cast<int>(m_spine.vertebrae.size());
    for (const ConstraintGlyph& g : m_constraintGlyphs) {
        std::vector<vtkSmartPointer<vtkProp>> group;
        if (g.level < 0 || g.level >= n || m_levelActors.empty()) {
            m_constraintProps.push_back(group);
            continue;
        }
        const engine::Vertebra& v = m_spine.vertebrae[static_cast<std::size_t>(g.level)];
        // Extent of the level at its initial pose (world, mm).
        vtkPolyData* mesh = vtkPolyData::SafeDownCast(
            m_levelActors[static_cast<std::size_t>(g.level)]->GetMapper()->GetInput());
        double lb[6];
        mesh->GetBounds(lb);
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
        Eigen::Vector3d hi = -lo;
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3d corner(lb[(k & 1) ? 1 : 0], lb[(k & 2) ? 3 : 2],
                                         lb[(k & 4) ? 5 : 4]);
            const Eigen::Vector3d w = v.X_WV.linear() * corner + v.X_WV.translation() * kMmPerM;
            lo = lo.cwiseMin(w);
            hi = hi.cwiseMax(w);
        }
        const Eigen::Vector3d c = v.X_WV.translation() * kMmPerM;
        // The body's own half-depth and half-width, for the stations in front and at the side.
        const bool isBone =
            v.region != engine::Region::Pelvis && v.region != engine::Region::Sacrum;
        const double halfDepth =
            isBone ? 0.5 * toMm(v.dims.meanEndplateDepth()) : 0.5 * (hi.x() - lo.x());
        auto add = [&](vtkPolyData* poly, const QColor& col) {
            auto a = glyphActor(poly, col);
            a->PickableOff();
            group.push_back(a);
        };
        constexpr double kGap = 4.0;
        constexpr double kCone = 16.0;
        constexpr double kConeR = 7.0;
        constexpr double kBar = 11.0;
        constexpr double kRing = 12.0;
        if (g.fullyFixed()) {
            // Fixed support (clamped): a plate under the level with the ground hatch below it.
            const double y0 = lo.y() - kGap;
            const Eigen::Vector3d pLo(lo.x() - 8, y0 - 5, lo.z() - 8);
            const Eigen::Vector3d pHi(hi.x() + 8, y0, hi.z() + 8);
            add(boxMesh(pLo, pHi), kSupportColor);
            vtkNew<vtkAppendPolyData> hatch;
            constexpr double kStep = 10.0;
            constexpr double kDrop = 16.0;
            const double yb = pLo.y();
            for (double z = pLo.z() + kDrop; z <= pHi.z() + 1e-9; z += kStep)
                for (double x : {pLo.x(), pHi.x()})
                    hatch->AddInputData(tubeMesh(
                        {Eigen::Vector3d(x, yb, z), Eigen::Vector3d(x, yb - kDrop, z - kDrop)},
                        1.4));
            for (double x = pLo.x() + kDrop; x <= pHi.x() + 1e-9; x += kStep)
                for (double z : {pLo.z(), pHi.z()})
                    hatch->AddInputData(tubeMesh(
                        {Eigen::Vector3d(x, yb, z), Eigen::Vector3d(x - kDrop, yb - kDrop, z)},
                        1.4));
            hatch->Update();
            add(hatch->GetOutput(), kSupportColor.lighter(150));
        } else {
            // One station per world axis, outside the bone: X behind the posterior elements
            // (pointing anteriorly), Y beside it (pointing down), Z on the right side. A fixed
            // translation: a cone pointing at the bone on a cross bar (roller support); a fixed
            // rotation: a ring about that axis at the station.
            const std::array<Eigen::Vector3d, 3> axes{
                Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
            const double back = std::min(lo.x(), c.x() - halfDepth) - kGap;
            const std::array<Eigen::Vector3d, 3> tips{
                Eigen::Vector3d(back, c.y(), c.z()),
                Eigen::Vector3d(back - kCone - 2.5 * kConeR, c.y() - 0.5 * kCone, c.z()),
                Eigen::Vector3d(c.x(), c.y(), hi.z() + kGap)};
            const std::array<Eigen::Vector3d, 3> towards{
                Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
            for (std::size_t k = 0; k < 3; ++k) {
                const Eigen::Vector3d& toward = towards[k];
                const Eigen::Vector3d base = tips[k] - toward * kCone;
                if (g.fixed[k]) {
                    add(coneMesh(tips[k], toward, kCone, kConeR), kSupportColor);
                    const Eigen::Vector3d side = perpendicular(toward);
                    const Eigen::Vector3d side2 = toward.cross(side);
                    const Eigen::Vector3d b0 = base - toward * 1.8;
                    add(tubeMesh({b0 - side * kBar, b0 + side * kBar}, 1.7), kSupportDarkColor);
                    add(tubeMesh({b0 - side2 * kBar, b0 + side2 * kBar}, 1.7), kSupportDarkColor);
                }
                if (g.fixed[k + 3]) {
                    const Eigen::Vector3d mid = tips[k] - toward * 0.5 * kCone;
                    add(tubeMesh(arc(mid, axes[k], kRing, 0, 2 * std::numbers::pi), 1.7),
                        kSupportDarkColor.lighter(190));
                }
            }
        }
        for (auto& p : group)
            glyphRenderer()->AddViewProp(p);
        m_constraintProps.push_back(std::move(group));
    }
    applyPoses();
}

double SpineView::forceArrowLengthMm(double newtons) const {
    return std::clamp(std::abs(newtons) * m_forceScaleMmPerN, kMinArrowMm, kMaxArrowMm);
}

void SpineView::setForceScale(double mmPerN) {
    if (!(mmPerN > 0))
        return;
    m_forceScaleMmPerN = mmPerN;
    rebuildLoadGlyphs();
    requestRender();
}

std::optional<Eigen::Vector3d> SpineView::forceTail_W(int index) const {
    if (index < 0 || index >= static_cast<int>(m_loadGlyphs.size()))
        return std::nullopt;
    const LoadGlyph& g = m_loadGlyphs[static_cast<std::size_t>(index)];
    if (g.kind != LoadGlyph::Kind::Force || g.vector.norm() <= 0)
        return std::nullopt;
    // Drawn where the level is drawn (the glyph follows its level's displayed motion).
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    if (g.level >= 0 && g.level < static_cast<int>(m_spine.vertebrae.size())) {
        const Eigen::Isometry3d X0 = m_spine.vertebrae[static_cast<std::size_t>(g.level)].X_WV;
        shift = displayedPose(g.level) * (X0.inverse() * g.point_W) - g.point_W;
    }
    const double L = forceArrowLengthMm(g.vector.norm()) / kMmPerM;
    return Eigen::Vector3d(g.point_W + shift - g.vector.normalized() * L);
}

void SpineView::setLoadGlyphs(std::vector<LoadGlyph> glyphs) {
    m_loadGlyphs = std::move(glyphs);
    if (m_dragIndex >= static_cast<int>(m_loadGlyphs.size()))
        m_dragIndex = -1;
    rebuildLoadGlyphs();
    requestRender();
}

void SpineView::rebuildLoadGlyphs() {
    removeGlyphActors(m_loadProps);
    m_loadProps.resize(m_loadGlyphs.size());
    m_loadLabelBase.assign(m_loadGlyphs.size(), Eigen::Vector3d::Zero());
    for (int i = 0; i < static_cast<int>(m_loadGlyphs.size()); ++i)
        rebuildLoadGlyph(i);
    applyPoses();
}

void SpineView::rebuildLoadGlyph(int index) {
    auto& group = m_loadProps[static_cast<std::size_t>(index)];
    for (auto& p : group) {
        glyphRenderer()->RemoveViewProp(p);
        m_propToLoad.erase(p.Get());
        m_glyphPicker->DeletePickList(p);
    }
    group.clear();
    const LoadGlyph& g = m_loadGlyphs[static_cast<std::size_t>(index)];
    const double magnitude = g.vector.norm();
    if (!(magnitude > 0) || !g.point_W.allFinite())
        return;
    glyphRenderer(); // creates the glyph layer and its picker on first use
    const Eigen::Vector3d P = g.point_W * kMmPerM;
    const Eigen::Vector3d dir = g.vector / magnitude;
    const double dpr = devicePixelRatioF();
    const bool force = g.kind == LoadGlyph::Kind::Force;
    const QColor col = g.selected ? kSelectedLoadColor : (force ? kForceColor : kMomentColor);
    auto addPickable = [&](vtkPolyData* poly) {
        auto a = glyphActor(poly, col);
        m_glyphPicker->AddPickList(a);
        m_propToLoad[a.Get()] = index;
        group.push_back(a);
    };
    if (force) {
        const double L = forceArrowLengthMm(magnitude);
        const Eigen::Vector3d tail = P - dir * L;
        addPickable(arrowMesh(tail, dir, L));
        if (g.selected) {
            // The drag handle at the tail.
            vtkNew<vtkSphereSource> s;
            s->SetCenter(tail.x(), tail.y(), tail.z());
            s->SetRadius(3.0);
            s->SetThetaResolution(18);
            s->SetPhiResolution(12);
            s->Update();
            addPickable(s->GetOutput());
        }
        const Eigen::Vector3d labelAt =
            tail - dir * 12.0 + Eigen::Vector3d::UnitY() * (std::abs(dir.y()) < 0.7 ? 9.0 : 0.0);
        m_loadLabelBase[static_cast<std::size_t>(index)] = labelAt;
        group.push_back(glyphLabel(magnitudeText(magnitude, tr("N")), labelAt, col, dpr));
    } else {
        // Curved arrow (right-hand sense about the moment vector) and a double-headed axis.
        constexpr double kR = 18.0;
        const double a1 = 1.5 * std::numbers::pi;
        addPickable(tubeMesh(arc(P, dir, kR, 0.0, a1 - 0.45), 1.7));
        const std::vector<Eigen::Vector3d> end = arc(P, dir, kR, a1 - 0.45, a1, 1);
        const Eigen::Vector3d tangent = (end[1] - end[0]).normalized();
        addPickable(coneMesh(end[1], tangent, 10.0, 4.6));
        const double axisLen = 2.2 * kR;
        const Eigen::Vector3d a0 = P - dir * 0.4 * kR;
        addPickable(arrowMesh(a0, dir, axisLen, 1.2, 8.0, 3.6));
        addPickable(coneMesh(a0 + dir * (axisLen - 7.0), dir, 8.0, 3.6));
        const Eigen::Vector3d labelAt = P + dir * (axisLen + 4.0) + Eigen::Vector3d::UnitY() * 12.0;
        m_loadLabelBase[static_cast<std::size_t>(index)] = labelAt;
        group.push_back(glyphLabel(magnitudeText(magnitude, tr("N·m")), labelAt, col, dpr));
    }
    for (auto& p : group)
        glyphRenderer()->AddViewProp(p);
}

std::vector<vtkActor*> SpineView::constraintGlyphActors(int index) const {
    std::vector<vtkActor*> out;
    if (index < 0 || index >= static_cast<int>(m_constraintProps.size()))
        return out;
    for (const auto& p : m_constraintProps[static_cast<std::size_t>(index)])
        if (auto* a = vtkActor::SafeDownCast(p))
            out.push_back(a);
    return out;
}

std::vector<vtkProp*> SpineView::loadGlyphProps(int index) const {
    std::vector<vtkProp*> out;
    if (index < 0 || index >= static_cast<int>(m_loadProps.size()))
        return out;
    for (const auto& p : m_loadProps[static_cast<std::size_t>(index)])
        out.push_back(p);
    return out;
}

Eigen::Vector3d SpineView::dragPoint(const QPointF& widgetPos) const {
    // The mouse ray meets the plane through the tail at the press, normal to the view direction.
    const QPoint d = toDisplay(widgetPos);
    vtkRenderer* ren = renderer();
    double w0[4];
    double w1[4];
    ren->SetDisplayPoint(d.x(), d.y(), 0.0);
    ren->DisplayToWorld();
    ren->GetWorldPoint(w0);
    ren->SetDisplayPoint(d.x(), d.y(), 1.0);
    ren->DisplayToWorld();
    ren->GetWorldPoint(w1);
    const Eigen::Vector3d p0 = Eigen::Vector3d(w0[0], w0[1], w0[2]) / w0[3];
    const Eigen::Vector3d p1 = Eigen::Vector3d(w1[0], w1[1], w1[2]) / w1[3];
    double dop[3];
    ren->GetActiveCamera()->GetDirectionOfProjection(dop);
    const Eigen::Vector3d n(dop[0], dop[1], dop[2]);
    const Eigen::Vector3d ray = p1 - p0;
    const double den = ray.dot(n);
    if (std::abs(den) < 1e-12)
        return m_dragPlanePoint;
    const double t = (m_dragPlanePoint - p0).dot(n) / den;
    return p0 + t * ray;
}

void SpineView::mousePressEvent(QMouseEvent* event) {
    if (isRenderingReady() && event->button() == Qt::LeftButton &&
        !(event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier))) {
        for (int i = 0; i < static_cast<int>(m_loadGlyphs.size()); ++i) {
            if (!m_loadGlyphs[static_cast<std::size_t>(i)].selected)
                continue;
            const std::optional<Eigen::Vector3d> tail = forceTail_W(i);
            if (!tail)
                continue;
            const QPointF screen = projectToWidget(*tail);
            if (QLineF(screen, event->position()).length() > kDragHandlePx)
                continue;
            m_dragIndex = i;
            m_dragPlanePoint = *tail * kMmPerM;
            m_dragOffset = m_dragPlanePoint - dragPoint(event->position());
            event->accept();
            return;
        }
    }
    VtkViewWidget::mousePressEvent(event);
}

void SpineView::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragIndex < 0) {
        VtkViewWidget::mouseMoveEvent(event);
        return;
    }
    LoadGlyph& g = m_loadGlyphs[static_cast<std::size_t>(m_dragIndex)];
    const std::optional<Eigen::Vector3d> oldTail = forceTail_W(m_dragIndex);
    const Eigen::Vector3d tip =
        oldTail ? Eigen::Vector3d(*oldTail * kMmPerM +
                                  g.vector.normalized() * forceArrowLengthMm(g.vector.norm()))
                : Eigen::Vector3d(g.point_W * kMmPerM);
    const Eigen::Vector3d tail = dragPoint(event->position()) + m_dragOffset;
    const Eigen::Vector3d arrow = tip - tail; // mm
    if (arrow.norm() > 1e-6) {
        g.vector = arrow / m_forceScaleMmPerN;
        rebuildLoadGlyph(m_dragIndex);
        applyPoses();
        emit loadGlyphDragged(m_dragIndex, g.vector, false);
    }
    event->accept();
    update();
}

void SpineView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_dragIndex < 0 || event->button() != Qt::LeftButton) {
        VtkViewWidget::mouseReleaseEvent(event);
        return;
    }
    const int index = m_dragIndex;
    m_dragIndex = -1;
    event->accept();
    emit loadGlyphDragged(index, m_loadGlyphs[static_cast<std::size_t>(index)].vector, true);
    update();
}

// --- Deformed results -------------------------------------------------------------------------

Eigen::Isometry3d SpineView::displayedPose(int level) const {
    if (level < 0 || level >= static_cast<int>(m_spine.vertebrae.size()))
        return Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d& X0 = m_spine.vertebrae[static_cast<std::size_t>(level)].X_WV;
    if (m_deformedPoses.size() != m_spine.vertebrae.size())
        return X0;
    return magnifiedPose(X0, m_deformedPoses[static_cast<std::size_t>(level)], m_deformScale);
}

void SpineView::setDeformedPoses(const std::vector<Eigen::Isometry3d>& X_WV, double scale,
                                 bool showGhost, const std::vector<bool>& inModel) {
    m_deformedPoses =
        X_WV.size() == m_spine.vertebrae.size() ? X_WV : std::vector<Eigen::Isometry3d>{};
    m_inModel = inModel.size() == m_spine.vertebrae.size() ? inModel : std::vector<bool>{};
    m_deformScale = std::isfinite(scale) ? scale : 1.0;
    m_ghostVisible = showGhost && !m_deformedPoses.empty();
    applyPoses();
    rebuildGhost();
    applyColors();
    requestRender();
}

void SpineView::applyPoses() {
    const std::size_t n = std::min(m_levelActors.size(), m_spine.vertebrae.size());
    std::vector<Eigen::Isometry3d> motion(n, Eigen::Isometry3d::Identity()); // X' X0^-1 (m)
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Isometry3d X = displayedPose(static_cast<int>(i));
        m_levelActors[i]->SetUserMatrix(toVtkMatrix(X));
        const bool faded = isDeformed() && !m_inModel.empty() && !m_inModel[i];
        m_levelActors[i]->GetProperty()->SetOpacity(faded ? 0.35 : 1.0);
        motion[i] = X * m_spine.vertebrae[i].X_WV.inverse();
        const auto relative = toVtkMatrix(motion[i]);
        for (std::size_t k = 0; k < 5; ++k) {
            const std::size_t a = 5 * i + k;
            if (a < m_landmarkActors.size())
                m_landmarkActors[a]->SetUserMatrix(isDeformed() ? relative.Get() : nullptr);
        }
    }
    // Discs: each vertex blends the motions of the vertebrae above and below by its height.
    for (std::size_t i = 0; i < m_discActors.size() && i < m_discRestPoints.size(); ++i) {
        vtkPolyData* poly = vtkPolyData::SafeDownCast(m_discActors[i]->GetMapper()->GetInput());
        vtkPoints* rest = m_discRestPoints[i];
        if (rest == nullptr || poly == nullptr) // no mesh (the C1-C2 joint)
            continue;
        const engine::Disc& d = m_spine.discs[i];
        m_discHiddenByResults.resize(m_discActors.size(), false);
        const bool outside = isDeformed() && !m_inModel.empty() && d.upper >= 0 && d.lower >= 0 &&
                             (!m_inModel[static_cast<std::size_t>(d.upper)] ||
                              !m_inModel[static_cast<std::size_t>(d.lower)]);
        if (outside != m_discHiddenByResults[i]) {
            m_discHiddenByResults[i] = outside;
            m_discActors[i]->SetVisibility(!outside && m_discsVisible);
        }
        if (!isDeformed() || d.upper < 0 || d.lower < 0 || static_cast<std::size_t>(d.upper) >= n ||
            static_cast<std::size_t>(d.lower) >= n) {
            if (poly->GetPoints() != rest) {
                poly->SetPoints(rest);
                poly->Modified();
            }
            continue;
        }
        const Eigen::Isometry3d& up = motion[static_cast<std::size_t>(d.upper)];
        const Eigen::Isometry3d& lo = motion[static_cast<std::size_t>(d.lower)];
        vtkNew<vtkPoints> moved;
        moved->SetDataTypeToDouble();
        moved->SetNumberOfPoints(rest->GetNumberOfPoints());
        const auto& w = m_discHeightWeights[i];
        for (vtkIdType k = 0; k < rest->GetNumberOfPoints(); ++k) {
            double q[3];
            rest->GetPoint(k, q);
            const Eigen::Vector3d p = Eigen::Vector3d(q[0], q[1], q[2]) / kMmPerM;
            const double t = w[static_cast<std::size_t>(k)];
            const Eigen::Vector3d m = ((1.0 - t) * (lo * p) + t * (up * p)) * kMmPerM;
            moved->SetPoint(k, m.x(), m.y(), m.z());
        }
        poly->SetPoints(moved);
        poly->Modified();
    }
    // Glyphs follow the displayed motion of their level (translation only: supports and world
    // loads keep their directions).
    auto shiftOf = [&](int level, const Eigen::Vector3d& p_W) {
        if (level < 0 || static_cast<std::size_t>(level) >= n || !isDeformed())
            return Eigen::Vector3d(Eigen::Vector3d::Zero());
        return Eigen::Vector3d((motion[static_cast<std::size_t>(level)] * p_W - p_W) * kMmPerM);
    };
    auto shiftGroup = [](std::vector<vtkSmartPointer<vtkProp>>& group, const Eigen::Vector3d& d,
                         bool shifted, const Eigen::Vector3d* labelBase) {
        for (auto& p : group) {
            if (auto* a = vtkActor::SafeDownCast(p)) {
                a->SetUserMatrix(shifted ? translationMatrix(d).Get() : nullptr);
            } else if (auto* t = vtkBillboardTextActor3D::SafeDownCast(p); t && labelBase) {
                const Eigen::Vector3d q = *labelBase + (shifted ? d : Eigen::Vector3d::Zero());
                t->SetPosition(q.x(), q.y(), q.z());
            }
        }
    };
    for (std::size_t i = 0; i < m_constraintProps.size() && i < m_constraintGlyphs.size(); ++i) {
        const int level = m_constraintGlyphs[i].level;
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        if (level >= 0 && static_cast<std::size_t>(level) < n)
            c = m_spine.vertebrae[static_cast<std::size_t>(level)].X_WV.translation();
        shiftGroup(m_constraintProps[i], shiftOf(level, c), isDeformed(), nullptr);
    }
    for (std::size_t i = 0; i < m_loadProps.size() && i < m_loadGlyphs.size(); ++i)
        shiftGroup(m_loadProps[i], shiftOf(m_loadGlyphs[i].level, m_loadGlyphs[i].point_W),
                   isDeformed(), i < m_loadLabelBase.size() ? &m_loadLabelBase[i] : nullptr);
}

void SpineView::rebuildGhost() {
    vtkRenderer* ren = renderer();
    for (auto& a : m_ghostActors)
        ren->RemoveActor(a);
    m_ghostActors.clear();
    // Translucent ghost behind opaque bones: depth peeling sorts it (on only while shown, so the
    // opaque scene renders as before).
    ren->SetUseDepthPeeling(m_ghostVisible);
    ren->SetMaximumNumberOfPeels(6);
    ren->SetOcclusionRatio(0.05);
    if (!m_ghostVisible)
        return;
    auto ghostOf = [](vtkPolyData* poly) {
        auto a = makeActor(poly);
        setColor(a, kGhostColor);
        vtkProperty* p = a->GetProperty();
        p->SetOpacity(kGhostOpacity);
        p->SetSpecular(0.0);
        p->SetAmbient(0.25);
        a->PickableOff();
        return a;
    };
    // Only what moved has a ghost: a ghost on a level drawn where it was (the fixed pelvis, levels
    // outside the model) would only fight with it for the same pixels.
    std::vector<bool> moved(m_levelActors.size(), false);
    for (std::size_t i = 0; i < m_levelActors.size(); ++i) {
        const Eigen::Isometry3d X = displayedPose(static_cast<int>(i));
        const Eigen::Isometry3d& X0 = m_spine.vertebrae[i].X_WV;
        constexpr double kMovedM = 2e-5;   // 0.02 mm
        constexpr double kMovedRad = 3e-4; // 0.02 degree
        moved[i] = (X.translation() - X0.translation()).norm() > kMovedM ||
                   Eigen::AngleAxisd(X.linear() * X0.linear().transpose()).angle() > kMovedRad;
        if (!moved[i])
            continue;
        auto a = ghostOf(vtkPolyData::SafeDownCast(m_levelActors[i]->GetMapper()->GetInput()));
        a->SetUserMatrix(toVtkMatrix(X0));
        ren->AddActor(a);
        m_ghostActors.push_back(a);
    }
    for (std::size_t i = 0; i < m_discActors.size() && i < m_discRestPoints.size(); ++i) {
        const engine::Disc& d = m_spine.discs[i];
        const bool discMoved = (d.upper >= 0 && moved[static_cast<std::size_t>(d.upper)]) ||
                               (d.lower >= 0 && moved[static_cast<std::size_t>(d.lower)]);
        if (!m_discsVisible || m_discRestPoints[i] == nullptr || !discMoved)
            continue;
        vtkNew<vtkPolyData> rest;
        rest->ShallowCopy(m_discActors[i]->GetMapper()->GetInput());
        rest->SetPoints(m_discRestPoints[i]);
        auto a = ghostOf(rest);
        ren->AddActor(a);
        m_ghostActors.push_back(a);
    }
}

std::vector<vtkActor*> SpineView::ghostActors() const {
    std::vector<vtkActor*> out;
    for (const auto& a : m_ghostActors)
        out.push_back(a);
    return out;
}

vtkScalarBarActor* SpineView::scalarBar() const {
    return m_scalarBar;
}

QColor SpineView::displacementColor(double value_m) const {
    double rgb[3];
    m_lut->GetColor(toMm(value_m), rgb);
    return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                            static_cast<float>(rgb[2]));
}

void SpineView::setColourByDisplacement(const std::vector<double>& perLevel_m) {
    m_displacement = perLevel_m;
    double top = 0;
    for (double v : m_displacement)
        if (std::isfinite(v))
            top = std::max(top, toMm(v));
    m_lut->SetTableRange(0.0, top > 0 ? top : 1.0);
    m_lut->Build();
    m_scalarBar->SetLabelFormat(top >= 10 ? "%.0f" : (top >= 1 ? "%.1f" : "%.2f"));
    m_scalarBar->SetVisibility(!m_displacement.empty());
    applyColors();
    requestRender();
}

} // namespace spine::widgets
