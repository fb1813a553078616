#include "widgets/view_layers/boundary_condition_layer.h"

#include "widgets/units.h"
#include "widgets/view_layers/layer_props.h"

#include <QCoreApplication>
#include <QLineF>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace spine::widgets {

namespace {

// Glyph colours: supports in a grounded teal, forces red, moments violet, the selected load yellow.
const QColor kSupportColor = QColor::fromRgbF(0.10f, 0.72f, 0.62f);
const QColor kSupportDarkColor = QColor::fromRgbF(0.04f, 0.30f, 0.26f);
const QColor kForceColor = QColor::fromRgbF(0.92f, 0.18f, 0.14f);
const QColor kMomentColor = QColor::fromRgbF(0.62f, 0.30f, 0.92f);
const QColor kSelectedLoadColor = QColor::fromRgbF(1.0f, 0.86f, 0.12f);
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
    auto a = makeSurfaceActor(poly);
    setActorColor(a, c);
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

/// Bounds (mm, in V: xmin, xmax, ...) of the vertices of a level mesh its triangles use, as
/// vtkPolyData computes them.
std::array<double, 6> meshBoundsMm(const engine::TriMesh& mesh) {
    std::array<double, 6> b{};
    b[0] = b[2] = b[4] = std::numeric_limits<double>::max();
    b[1] = b[3] = b[5] = -std::numeric_limits<double>::max();
    auto grow = [&b, &mesh](std::size_t i) {
        const Eigen::Vector3d p = mesh.vertices[i] * kMmPerM;
        for (int k = 0; k < 3; ++k) {
            b[2 * k] = std::min(b[2 * k], p(k));
            b[2 * k + 1] = std::max(b[2 * k + 1], p(k));
        }
    };
    if (mesh.triangles.empty()) {
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            grow(i);
    } else {
        for (const auto& t : mesh.triangles)
            for (int k = 0; k < 3; ++k)
                grow(static_cast<std::size_t>(t[k]));
    }
    return b;
}

} // namespace

BoundaryConditionLayer::BoundaryConditionLayer(QObject* parent) : SpineViewLayer(parent) {}

BoundaryConditionLayer::~BoundaryConditionLayer() {
    // The glyph renderer stays with the window (it releases the graphics resources); its
    // observers would call a dead layer.
    if (m_glyphRenderer)
        m_glyphRenderer->RemoveAllObservers();
}

void BoundaryConditionLayer::onAttach() {
    rebuildConstraintGlyphs();
    rebuildLoadGlyphs();
}

void BoundaryConditionLayer::onDetach() {
    m_dragIndex = -1;
    removeGlyphProps(m_constraintProps);
    removeGlyphProps(m_loadProps);
    m_loadLabelBase.clear();
    if (!m_glyphRenderer)
        return;
    m_glyphRenderer->RemoveAllObservers();
    if (context().renderWindow != nullptr)
        context().renderWindow->RemoveRenderer(m_glyphRenderer);
    m_glyphRenderer = nullptr;
    m_glyphPicker = nullptr;
}

void BoundaryConditionLayer::onVisibilityChanged() {
    for (PropGroups* groups : {&m_constraintProps, &m_loadProps})
        for (auto& group : *groups)
            for (auto& p : group)
                p->SetVisibility(isVisible());
    if (!isVisible())
        m_dragIndex = -1;
}

vtkRenderer* BoundaryConditionLayer::glyphRenderer() {
    if (!m_glyphRenderer && isAttached() && context().renderWindow != nullptr) {
        // Supports and loads are drawn over the bones (as FE pre-processors do): an arrow into a
        // body centre would otherwise be hidden inside the vertebra. Same camera, layer 1.
        vtkRenderWindow* window = context().renderWindow;
        m_glyphRenderer = vtkSmartPointer<vtkRenderer>::New();
        m_glyphRenderer->SetLayer(1);
        m_glyphRenderer->SetActiveCamera(renderer()->GetActiveCamera());
        m_glyphRenderer->InteractiveOff();
        m_glyphRenderer->SetUseFXAA(false);
        if (window->GetNumberOfLayers() < 2)
            window->SetNumberOfLayers(2);
        window->AddRenderer(m_glyphRenderer);
        vtkNew<vtkCallbackCommand> onStart;
        onStart->SetCallback(&BoundaryConditionLayer::onGlyphRenderStart);
        onStart->SetClientData(this);
        m_glyphRenderer->AddObserver(vtkCommand::StartEvent, onStart);
        vtkNew<vtkCallbackCommand> onEnd;
        onEnd->SetCallback(&BoundaryConditionLayer::onGlyphRenderEnd);
        onEnd->SetClientData(this);
        m_glyphRenderer->AddObserver(vtkCommand::EndEvent, onEnd);
        m_glyphPicker = vtkSmartPointer<vtkCellPicker>::New();
        m_glyphPicker->SetTolerance(0.002);
        m_glyphPicker->PickFromListOn();
    }
    return m_glyphRenderer;
}

void BoundaryConditionLayer::onGlyphRenderStart(vtkObject*, unsigned long, void* clientData,
                                                void*) {
    // The shared camera's clipping range fits the bones: widen it to the glyphs for this layer.
    auto* self = static_cast<BoundaryConditionLayer*>(clientData);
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

void BoundaryConditionLayer::onGlyphRenderEnd(vtkObject*, unsigned long, void* clientData, void*) {
    auto* self = static_cast<BoundaryConditionLayer*>(clientData);
    self->m_glyphRenderer->GetActiveCamera()->SetClippingRange(self->m_savedClipping.data());
}

void BoundaryConditionLayer::removeGlyphProps(PropGroups& groups) {
    for (auto& group : groups)
        for (auto& p : group) {
            glyphRenderer()->RemoveViewProp(p);
            m_propToLoad.erase(p.Get());
            m_glyphPicker->DeletePickList(p);
        }
    groups.clear();
}

void BoundaryConditionLayer::spineChanged() {
    rebuildConstraintGlyphs();
    rebuildLoadGlyphs();
}

void BoundaryConditionLayer::posesChanged() {
    applyShifts();
}

void BoundaryConditionLayer::setConstraintGlyphs(std::vector<ConstraintGlyph> glyphs) {
    m_constraintGlyphs = std::move(glyphs);
    if (!isAttached())
        return;
    rebuildConstraintGlyphs();
    context().render();
}

void BoundaryConditionLayer::rebuildConstraintGlyphs() {
    removeGlyphProps(m_constraintProps);
    const SpineViewScene& s = scene();
    const int n = static_cast<int>(s.levelCount());
    const int meshed = s.meshes != nullptr ? static_cast<int>(s.meshes->levels.size()) : 0;
    for (const ConstraintGlyph& g : m_constraintGlyphs) {
        std::vector<vtkSmartPointer<vtkProp>> group;
        if (g.level < 0 || g.level >= n || g.level >= meshed) {
            m_constraintProps.push_back(group);
            continue;
        }
        const engine::Vertebra& v = s.spine.vertebrae[static_cast<std::size_t>(g.level)];
        // Extent of the level at its initial pose (world, mm).
        const std::array<double, 6> lb =
            meshBoundsMm(*s.meshes->levels[static_cast<std::size_t>(g.level)]);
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
        for (auto& p : group) {
            p->SetVisibility(isVisible());
            glyphRenderer()->AddViewProp(p);
        }
        m_constraintProps.push_back(std::move(group));
    }
    applyShifts();
}

double BoundaryConditionLayer::forceArrowLengthMm(double newtons) const {
    return std::clamp(std::abs(newtons) * m_forceScaleMmPerN, kMinArrowMm, kMaxArrowMm);
}

void BoundaryConditionLayer::setForceScale(double mmPerN) {
    if (!(mmPerN > 0))
        return;
    m_forceScaleMmPerN = mmPerN;
    if (!isAttached())
        return;
    rebuildLoadGlyphs();
    context().render();
}

std::optional<Eigen::Vector3d> BoundaryConditionLayer::forceTail_W(int index) const {
    if (index < 0 || index >= static_cast<int>(m_loadGlyphs.size()))
        return std::nullopt;
    const LoadGlyph& g = m_loadGlyphs[static_cast<std::size_t>(index)];
    if (g.kind != LoadGlyph::Kind::Force || g.vector.norm() <= 0)
        return std::nullopt;
    // Drawn where the level is drawn (the glyph follows its level's displayed motion).
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    const SpineViewScene& s = scene();
    if (g.level >= 0 && g.level < static_cast<int>(s.levelCount())) {
        const Eigen::Isometry3d X0 = s.restPose(g.level);
        shift = s.displayedPose(g.level) * (X0.inverse() * g.point_W) - g.point_W;
    }
    const double L = forceArrowLengthMm(g.vector.norm()) / kMmPerM;
    return Eigen::Vector3d(g.point_W + shift - g.vector.normalized() * L);
}

void BoundaryConditionLayer::setLoadGlyphs(std::vector<LoadGlyph> glyphs) {
    m_loadGlyphs = std::move(glyphs);
    if (m_dragIndex >= static_cast<int>(m_loadGlyphs.size()))
        m_dragIndex = -1;
    if (!isAttached())
        return;
    rebuildLoadGlyphs();
    context().render();
}

void BoundaryConditionLayer::rebuildLoadGlyphs() {
    removeGlyphProps(m_loadProps);
    m_loadProps.resize(m_loadGlyphs.size());
    m_loadLabelBase.assign(m_loadGlyphs.size(), Eigen::Vector3d::Zero());
    for (int i = 0; i < static_cast<int>(m_loadGlyphs.size()); ++i)
        rebuildLoadGlyph(i);
    applyShifts();
}

void BoundaryConditionLayer::rebuildLoadGlyph(int index) {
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
    glyphRenderer(); // creates the glyph renderer and its picker on first use
    const Eigen::Vector3d P = g.point_W * kMmPerM;
    const Eigen::Vector3d dir = g.vector / magnitude;
    const double dpr = context().dpr();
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
            vtkNew<vtkSphereSource> sphere;
            sphere->SetCenter(tail.x(), tail.y(), tail.z());
            sphere->SetRadius(3.0);
            sphere->SetThetaResolution(18);
            sphere->SetPhiResolution(12);
            sphere->Update();
            addPickable(sphere->GetOutput());
        }
        const Eigen::Vector3d labelAt =
            tail - dir * 12.0 + Eigen::Vector3d::UnitY() * (std::abs(dir.y()) < 0.7 ? 9.0 : 0.0);
        m_loadLabelBase[static_cast<std::size_t>(index)] = labelAt;
        group.push_back(glyphLabel(
            magnitudeText(magnitude, QCoreApplication::translate("spine::widgets::SpineView", "N")),
            labelAt, col, dpr));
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
        group.push_back(glyphLabel(
            magnitudeText(magnitude,
                          QCoreApplication::translate("spine::widgets::SpineView", "N·m")),
            labelAt, col, dpr));
    }
    for (auto& p : group) {
        p->SetVisibility(isVisible());
        glyphRenderer()->AddViewProp(p);
    }
}

void BoundaryConditionLayer::applyShifts() {
    // Glyphs follow the displayed motion of their level (translation only: supports and world
    // loads keep their directions).
    const SpineViewScene& s = scene();
    const std::size_t n = s.levelCount();
    const bool deformed = s.deformed;
    auto shiftOf = [&](int level, const Eigen::Vector3d& p_W) {
        if (level < 0 || static_cast<std::size_t>(level) >= n || !deformed)
            return Eigen::Vector3d(Eigen::Vector3d::Zero());
        const Eigen::Isometry3d motion = s.displayedPose(level) * s.restPose(level).inverse();
        return Eigen::Vector3d((motion * p_W - p_W) * kMmPerM);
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
            c = s.restPose(level).translation();
        shiftGroup(m_constraintProps[i], shiftOf(level, c), deformed, nullptr);
    }
    for (std::size_t i = 0; i < m_loadProps.size() && i < m_loadGlyphs.size(); ++i)
        shiftGroup(m_loadProps[i], shiftOf(m_loadGlyphs[i].level, m_loadGlyphs[i].point_W),
                   deformed, i < m_loadLabelBase.size() ? &m_loadLabelBase[i] : nullptr);
}

std::vector<vtkActor*> BoundaryConditionLayer::constraintGlyphActors(int index) const {
    std::vector<vtkActor*> out;
    if (index < 0 || index >= static_cast<int>(m_constraintProps.size()))
        return out;
    for (const auto& p : m_constraintProps[static_cast<std::size_t>(index)])
        if (auto* a = vtkActor::SafeDownCast(p))
            out.push_back(a);
    return out;
}

std::vector<vtkProp*> BoundaryConditionLayer::loadGlyphProps(int index) const {
    std::vector<vtkProp*> out;
    if (index < 0 || index >= static_cast<int>(m_loadProps.size()))
        return out;
    for (const auto& p : m_loadProps[static_cast<std::size_t>(index)])
        out.push_back(p);
    return out;
}

void BoundaryConditionLayer::growCameraBounds(double bounds[6]) const {
    // Supports (e.g. the ground plate under a fixed pelvis) are part of the picture.
    for (const auto& group : m_constraintProps)
        for (const auto& p : group) {
            auto* a = vtkActor::SafeDownCast(p);
            if (a == nullptr || !a->GetVisibility())
                continue;
            const double* b = a->GetBounds();
            for (int k = 0; k < 3; ++k) {
                bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
                bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
            }
        }
}

bool BoundaryConditionLayer::click(const SpineViewPointerEvent& event) {
    if (!isVisible() || m_propToLoad.empty() || !m_glyphPicker)
        return false;
    if (m_glyphPicker->Pick(event.display.x(), event.display.y(), 0.0, glyphRenderer()) == 0)
        return false;
    const auto it = m_propToLoad.find(m_glyphPicker->GetActor());
    if (it == m_propToLoad.end())
        return false;
    emit loadGlyphPicked(it->second);
    return true;
}

Eigen::Vector3d BoundaryConditionLayer::dragPoint(const QPoint& display) const {
    // The mouse ray meets the plane through the tail at the press, normal to the view direction.
    vtkRenderer* ren = renderer();
    double w0[4];
    double w1[4];
    ren->SetDisplayPoint(display.x(), display.y(), 0.0);
    ren->DisplayToWorld();
    ren->GetWorldPoint(w0);
    ren->SetDisplayPoint(display.x(), display.y(), 1.0);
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

bool BoundaryConditionLayer::press(const SpineViewPointerEvent& event) {
    if (!isVisible() || event.button != Qt::LeftButton ||
        (event.modifiers & (Qt::ShiftModifier | Qt::ControlModifier)))
        return false;
    vtkRenderer* ren = renderer();
    for (int i = 0; i < static_cast<int>(m_loadGlyphs.size()); ++i) {
        if (!m_loadGlyphs[static_cast<std::size_t>(i)].selected)
            continue;
        const std::optional<Eigen::Vector3d> tail = forceTail_W(i);
        if (!tail)
            continue;
        const Eigen::Vector3d p = *tail * kMmPerM;
        ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
        ren->WorldToDisplay();
        double d[3];
        ren->GetDisplayPoint(d);
        const QPointF screen = context().toWidget(d[0], d[1]);
        if (QLineF(screen, event.position).length() > kDragHandlePx)
            continue;
        m_dragIndex = i;
        m_dragPlanePoint = p;
        m_dragOffset = m_dragPlanePoint - dragPoint(event.display);
        return true;
    }
    return false;
}

bool BoundaryConditionLayer::drag(const SpineViewPointerEvent& event) {
    if (m_dragIndex < 0)
        return false;
    LoadGlyph& g = m_loadGlyphs[static_cast<std::size_t>(m_dragIndex)];
    const std::optional<Eigen::Vector3d> oldTail = forceTail_W(m_dragIndex);
    const Eigen::Vector3d tip =
        oldTail ? Eigen::Vector3d(*oldTail * kMmPerM +
                                  g.vector.normalized() * forceArrowLengthMm(g.vector.norm()))
                : Eigen::Vector3d(g.point_W * kMmPerM);
    const Eigen::Vector3d tail = dragPoint(event.display) + m_dragOffset;
    const Eigen::Vector3d arrow = tip - tail; // mm
    if (arrow.norm() > 1e-6) {
        g.vector = arrow / m_forceScaleMmPerN;
        rebuildLoadGlyph(m_dragIndex);
        applyShifts();
        emit loadGlyphDragged(m_dragIndex, g.vector, false);
    }
    context().render();
    return true;
}

bool BoundaryConditionLayer::release(const SpineViewPointerEvent&) {
    if (m_dragIndex < 0)
        return false;
    const int index = m_dragIndex;
    m_dragIndex = -1;
    emit loadGlyphDragged(index, m_loadGlyphs[static_cast<std::size_t>(index)].vector, true);
    context().render();
    return true;
}

} // namespace spine::widgets
