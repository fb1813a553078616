#include "widgets/view_layers/anatomy_layer.h"

#include "widgets/units.h"
#include "widgets/view_layers/layer_props.h"

#include <QCoreApplication>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace spine::widgets {

namespace {

constexpr double kLandmarkRadiusMm = 1.6;

} // namespace

QColor AnatomyLayer::regionColor(engine::Region region) {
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

QColor AnatomyLayer::discColor() {
    return QColor::fromRgbF(0.55f, 0.72f, 0.88f);
}

QColor AnatomyLayer::highlightColor() {
    return QColor::fromRgbF(1.0f, 0.50f, 0.10f);
}

QColor AnatomyLayer::landmarkColor(int landmark) {
    static const std::array<QColor, 5> colors{{
        QColor::fromRgbF(0.90f, 0.16f, 0.16f), // A: upper endplate centre - red
        QColor::fromRgbF(0.15f, 0.45f, 0.95f), // B: lower endplate centre - blue
        QColor::fromRgbF(0.15f, 0.75f, 0.25f), // C: left transverse tip - green
        QColor::fromRgbF(0.85f, 0.20f, 0.85f), // D: right transverse tip - magenta
        QColor::fromRgbF(0.98f, 0.85f, 0.10f), // E: spinous tip - yellow
    }};
    return colors.at(static_cast<std::size_t>(std::clamp(landmark, 0, 4)));
}

AnatomyLayer::AnatomyLayer(QObject* parent) : SpineViewLayer(parent) {
    m_picker = vtkSmartPointer<vtkCellPicker>::New();
    m_picker->SetTolerance(0.0005);
    m_picker->PickFromListOn();
}

AnatomyLayer::~AnatomyLayer() {
    // The props stay with the renderer (it releases their graphics resources); the observer
    // would call a dead layer.
    if (isAttached())
        renderer()->RemoveObserver(m_renderObserver);
}

void AnatomyLayer::onAttach() {
    buildLegend();
    vtkNew<vtkCallbackCommand> onStart;
    onStart->SetCallback(&AnatomyLayer::onRenderStart);
    onStart->SetClientData(this);
    m_renderObserver = renderer()->AddObserver(vtkCommand::StartEvent, onStart);
    if (scene().meshes != nullptr && !scene().spine.vertebrae.empty())
        spineChanged();
}

void AnatomyLayer::onDetach() {
    clearSpine();
    for (auto& t : m_legendActors)
        renderer()->RemoveActor2D(t);
    m_legendActors.clear();
    renderer()->RemoveObserver(m_renderObserver);
    m_renderObserver = 0;
}

void AnatomyLayer::buildLegend() {
    static const char* const kLabels[5] = {
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "A  upper endplate centre"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "B  lower endplate centre"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "C  left transverse process tip"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "D  right transverse process tip"),
        QT_TRANSLATE_NOOP("spine::widgets::SpineView", "E  spinous process tip"),
    };
    for (int i = 0; i < 5; ++i) {
        auto text = vtkSmartPointer<vtkTextActor>::New();
        text->SetInput((QStringLiteral("\u25CF ") +
                        QCoreApplication::translate("spine::widgets::SpineView", kLabels[i]))
                           .toUtf8()
                           .constData());
        vtkTextProperty* tp = text->GetTextProperty();
        tp->SetFontSize(15);
        tp->BoldOn();
        tp->ShadowOn();
        const QColor c = landmarkColor(i);
        tp->SetColor(c.redF(), c.greenF(), c.blueF());
        text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        text->GetPositionCoordinate()->SetValue(0.015, 0.97 - 0.04 * (i + 1));
        text->SetVisibility(isVisible() && m_landmarksVisible);
        renderer()->AddActor2D(text);
        m_legendActors.push_back(text);
    }
}

void AnatomyLayer::clearSpine() {
    vtkRenderer* ren = renderer();
    if (ren != nullptr) {
        for (auto& a : m_levelActors)
            ren->RemoveActor(a);
        for (auto& a : m_discActors)
            ren->RemoveActor(a);
        for (auto& a : m_landmarkActors)
            ren->RemoveActor(a);
        for (auto& a : m_labelActors)
            if (a)
                ren->RemoveActor(a);
    }
    m_labelActors.clear();
    m_levelActors.clear();
    m_discActors.clear();
    m_landmarkActors.clear();
    m_discRestPoints.clear();
    m_discHeightWeights.clear();
    m_discHasMesh.clear();
    m_discHiddenByResults.clear();
    m_propToSelection.clear();
    m_picker->InitializePickList();
    m_selection = SpineSelection::none();
    m_hover = SpineSelection::none();
}

QString AnatomyLayer::levelLabelText(int level) const {
    const auto& vertebrae = scene().spine.vertebrae;
    if (level < 0 || level >= static_cast<int>(vertebrae.size()))
        return {};
    const engine::Vertebra& v = vertebrae[static_cast<std::size_t>(level)];
    const QString name = v.region == engine::Region::Sacrum
                             ? QCoreApplication::translate("spine::widgets::SpineView", "Sacrum")
                             : QString::fromStdString(v.name);
    return scene().isScanned(level)
               ? QCoreApplication::translate("spine::widgets::SpineView", "%1 (scan)").arg(name)
               : name;
}

void AnatomyLayer::spineChanged() {
    clearSpine();
    const SpineViewScene& s = scene();
    if (s.meshes == nullptr)
        return;
    const engine::SpineAnatomy& spine = s.spine;
    const engine::SpineMeshes& meshes = *s.meshes;
    vtkRenderer* ren = renderer();
    const double dpr = context().dpr();
    for (std::size_t i = 0; i < spine.vertebrae.size() && i < meshes.levels.size(); ++i) {
        const engine::Vertebra& v = spine.vertebrae[i];
        auto actor = makeSurfaceActor(toPolyData(*meshes.levels[i]));
        actor->SetUserMatrix(toVtkMatrix(v.X_WV));
        actor->SetVisibility(isVisible());
        ren->AddActor(actor);
        m_picker->AddPickList(actor);
        m_propToSelection[actor.Get()] = SpineSelection::level(static_cast<int>(i));
        m_levelActors.push_back(actor);

        vtkSmartPointer<vtkTextActor> label;
        if (v.region != engine::Region::Pelvis) {
            label = vtkSmartPointer<vtkTextActor>::New();
            label->SetInput(levelLabelText(static_cast<int>(i)).toUtf8().constData());
            vtkTextProperty* tp = label->GetTextProperty();
            tp->SetFontSize(static_cast<int>(std::lround(13 * dpr)));
            tp->BoldOn();
            tp->ShadowOff();
            tp->SetColor(0.95, 0.96, 0.98);
            tp->SetBackgroundColor(0.08, 0.10, 0.14);
            tp->SetBackgroundOpacity(0.55);
            tp->SetFrame(false);
            tp->SetJustificationToRight();
            tp->SetVerticalJustificationToCentered();
            label->PickableOff();
            label->SetVisibility(isVisible() && m_labelsVisible);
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
            auto la = makeSurfaceActor(sphere->GetOutput());
            setActorColor(la, landmarkColor(k));
            la->GetProperty()->SetAmbient(0.3);
            la->SetVisibility(isVisible() && m_landmarksVisible);
            la->PickableOff();
            ren->AddActor(la);
            m_landmarkActors.push_back(la);
        }
    }
    for (std::size_t i = 0; i < spine.discs.size() && i < meshes.discs.size(); ++i) {
        const engine::Disc& d = spine.discs[i];
        const engine::TriMesh& mesh = *meshes.discs[i];
        auto actor = makeSurfaceActor(toPolyData(mesh));
        actor->GetProperty()->SetSpecular(0.35);
        actor->GetProperty()->SetOpacity(1.0);
        m_discHasMesh.push_back(!mesh.empty());
        m_discHiddenByResults.push_back(false);
        actor->SetVisibility(discShown(i));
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
                spine.vertebrae[static_cast<std::size_t>(d.upper)].lowerWorld().centre * kMmPerM;
            const Eigen::Vector3d bottom =
                spine.vertebrae[static_cast<std::size_t>(d.lower)].upperWorld().centre * kMmPerM;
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
    applyPoses();
    applyColors();
}

void AnatomyLayer::levelMeshesChanged(const std::vector<int>& levels) {
    const SpineViewScene& s = scene();
    if (s.meshes == nullptr)
        return;
    for (int i : levels) {
        const auto k = static_cast<std::size_t>(i);
        if (i < 0 || k >= m_levelActors.size() || k >= s.meshes->levels.size())
            continue;
        vtkPolyDataMapper::SafeDownCast(m_levelActors[k]->GetMapper())
            ->SetInputData(toPolyData(*s.meshes->levels[k]));
        if (k < m_labelActors.size() && m_labelActors[k])
            m_labelActors[k]->SetInput(levelLabelText(i).toUtf8().constData());
    }
}

void AnatomyLayer::posesChanged() {
    applyPoses();
}

void AnatomyLayer::coloursChanged() {
    applyColors();
}

bool AnatomyLayer::discShown(std::size_t disc) const {
    return isVisible() && m_discsVisible && disc < m_discHasMesh.size() && m_discHasMesh[disc] &&
           !(disc < m_discHiddenByResults.size() && m_discHiddenByResults[disc]);
}

void AnatomyLayer::applyPoses() {
    const SpineViewScene& s = scene();
    const bool deformed = s.deformed;
    const std::size_t n = std::min(m_levelActors.size(), s.spine.vertebrae.size());
    std::vector<Eigen::Isometry3d> motion(n, Eigen::Isometry3d::Identity()); // X' X0^-1 (m)
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Isometry3d X = s.displayedPose(static_cast<int>(i));
        m_levelActors[i]->SetUserMatrix(toVtkMatrix(X));
        m_levelActors[i]->GetProperty()->SetOpacity(s.outsideModel(static_cast<int>(i)) ? 0.35
                                                                                        : 1.0);
        motion[i] = X * s.spine.vertebrae[i].X_WV.inverse();
        const auto relative = toVtkMatrix(motion[i]);
        for (std::size_t k = 0; k < 5; ++k) {
            const std::size_t a = 5 * i + k;
            if (a < m_landmarkActors.size())
                m_landmarkActors[a]->SetUserMatrix(deformed ? relative.Get() : nullptr);
        }
    }
    // Discs: each vertex blends the motions of the vertebrae above and below by its height.
    for (std::size_t i = 0; i < m_discActors.size() && i < m_discRestPoints.size(); ++i) {
        vtkPolyData* poly = vtkPolyData::SafeDownCast(m_discActors[i]->GetMapper()->GetInput());
        vtkPoints* rest = m_discRestPoints[i];
        if (rest == nullptr || poly == nullptr) // no mesh (the C1-C2 joint)
            continue;
        const engine::Disc& d = s.spine.discs[i];
        const bool outside =
            d.upper >= 0 && d.lower >= 0 && (s.outsideModel(d.upper) || s.outsideModel(d.lower));
        if (outside != m_discHiddenByResults[i]) {
            m_discHiddenByResults[i] = outside;
            m_discActors[i]->SetVisibility(discShown(i));
        }
        if (!deformed || d.upper < 0 || d.lower < 0 || static_cast<std::size_t>(d.upper) >= n ||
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
}

void AnatomyLayer::applyColors() {
    const SpineViewScene& s = scene();
    for (std::size_t i = 0; i < m_levelActors.size() && i < s.spine.vertebrae.size(); ++i) {
        const bool selected = m_selection == SpineSelection::level(static_cast<int>(i));
        const bool hovered = !selected && m_hover == SpineSelection::level(static_cast<int>(i));
        QColor c = selected ? highlightColor() : regionColor(s.spine.vertebrae[i].region);
        if (!selected && i < s.levelColours.size() && s.levelColours[i])
            c = *s.levelColours[i];
        vtkActor* a = m_levelActors[i];
        setActorColor(a, c);
        a->GetProperty()->SetAmbient(selected ? 0.35 : (hovered ? 0.28 : 0.12));
    }
    for (std::size_t i = 0; i < m_discActors.size(); ++i) {
        const bool selected = m_selection == SpineSelection::disc(static_cast<int>(i));
        setActorColor(m_discActors[i], selected ? highlightColor() : discColor());
        m_discActors[i]->GetProperty()->SetAmbient(selected ? 0.35 : 0.12);
    }
}

void AnatomyLayer::applyVisibility() {
    const bool shown = isVisible();
    for (auto& a : m_levelActors)
        a->SetVisibility(shown);
    for (std::size_t i = 0; i < m_discActors.size(); ++i)
        m_discActors[i]->SetVisibility(discShown(i));
    for (auto& a : m_landmarkActors)
        a->SetVisibility(shown && m_landmarksVisible);
    for (auto& t : m_legendActors)
        t->SetVisibility(shown && m_landmarksVisible);
    for (auto& a : m_labelActors)
        if (a)
            a->SetVisibility(shown && m_labelsVisible);
}

void AnatomyLayer::onVisibilityChanged() {
    applyVisibility();
}

void AnatomyLayer::setSelection(SpineSelection selection) {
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
    context().render();
}

void AnatomyLayer::setLandmarksVisible(bool visible) {
    m_landmarksVisible = visible;
    for (auto& a : m_landmarkActors)
        a->SetVisibility(isVisible() && visible);
    for (auto& t : m_legendActors)
        t->SetVisibility(isVisible() && visible);
    context().render();
}

void AnatomyLayer::setDiscsVisible(bool visible) {
    m_discsVisible = visible;
    for (std::size_t i = 0; i < m_discActors.size(); ++i)
        m_discActors[i]->SetVisibility(discShown(i));
    context().render();
}

void AnatomyLayer::setLevelLabelsVisible(bool visible) {
    m_labelsVisible = visible;
    for (auto& a : m_labelActors)
        if (a)
            a->SetVisibility(isVisible() && visible);
    context().render();
}

void AnatomyLayer::onRenderStart(vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<AnatomyLayer*>(clientData)->updateLabelPositions();
}

void AnatomyLayer::updateLabelPositions() {
    // Text sizes are in device pixels: follow the screen's pixel ratio (HiDPI).
    const double dpr = context().dpr();
    for (auto& t : m_legendActors)
        t->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(15 * dpr)));
    for (auto& a : m_labelActors)
        if (a)
            a->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(13 * dpr)));
    if (!isVisible() || !m_labelsVisible || m_labelActors.empty())
        return;
    vtkRenderer* ren = renderer();
    vtkCamera* cam = ren->GetActiveCamera();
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
    const SpineViewScene& s = scene();
    for (std::size_t i = 0; i < m_labelActors.size() && i < s.spine.vertebrae.size(); ++i) {
        vtkTextActor* label = m_labelActors[i];
        if (label == nullptr)
            continue;
        const engine::Vertebra& v = s.spine.vertebrae[i];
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
            s.displayedPose(static_cast<int>(i)).translation() * kMmPerM + side * reach;
        ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
        ren->WorldToDisplay();
        double dp[3];
        ren->GetDisplayPoint(dp);
        label->SetDisplayPosition(static_cast<int>(std::lround(dp[0])),
                                  static_cast<int>(std::lround(dp[1])));
    }
}

void AnatomyLayer::growCameraBounds(double bounds[6]) const {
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
}

SpineSelection AnatomyLayer::pickAt(int displayX, int displayY, Eigen::Vector3d* point_mm) {
    if (!isAttached() || !isVisible() || m_propToSelection.empty())
        return SpineSelection::none();
    if (m_picker->Pick(displayX, displayY, 0.0, renderer()) == 0)
        return SpineSelection::none();
    const auto it = m_propToSelection.find(m_picker->GetActor());
    if (it == m_propToSelection.end())
        return SpineSelection::none();
    if (point_mm != nullptr) {
        double p[3];
        m_picker->GetPickPosition(p);
        *point_mm = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    return it->second;
}

bool AnatomyLayer::click(const SpineViewPointerEvent& event) {
    if (!isVisible())
        return false;
    Eigen::Vector3d hit = Eigen::Vector3d::Zero();
    const SpineSelection s = pickAt(event.display.x(), event.display.y(), &hit);
    setSelection(s);
    emit picked(s);
    if (s.kind == SpineSelection::Kind::Level) {
        // Back to the level's initial configuration (the drawn pose may be deformed).
        const Eigen::Vector3d drawn = hit / kMmPerM;
        const Eigen::Isometry3d X0 = scene().restPose(s.index);
        emit surfacePicked(s, X0 * (scene().displayedPose(s.index).inverse() * drawn));
    }
    return true;
}

bool AnatomyLayer::hover(const SpineViewPointerEvent& event) {
    if (!isVisible())
        return false;
    const SpineSelection s = pickAt(event.display.x(), event.display.y());
    if (s == m_hover)
        return true;
    m_hover = s;
    applyColors();
    context().render();
    emit hoveredOver(s);
    return true;
}

vtkActor* AnatomyLayer::levelActor(int level) const {
    if (level < 0 || level >= static_cast<int>(m_levelActors.size()))
        return nullptr;
    return m_levelActors[static_cast<std::size_t>(level)];
}

vtkActor* AnatomyLayer::discActor(int disc) const {
    if (disc < 0 || disc >= static_cast<int>(m_discActors.size()))
        return nullptr;
    return m_discActors[static_cast<std::size_t>(disc)];
}

std::vector<vtkActor*> AnatomyLayer::landmarkActors() const {
    std::vector<vtkActor*> out;
    for (const auto& a : m_landmarkActors)
        out.push_back(a);
    return out;
}

vtkTextActor* AnatomyLayer::levelLabel(int level) const {
    if (level < 0 || level >= static_cast<int>(m_labelActors.size()))
        return nullptr;
    return m_labelActors[static_cast<std::size_t>(level)];
}

std::vector<vtkTextActor*> AnatomyLayer::legendActors() const {
    std::vector<vtkTextActor*> out;
    for (const auto& t : m_legendActors)
        out.push_back(t);
    return out;
}

vtkPolyData* AnatomyLayer::levelPolyData(int level) const {
    vtkActor* a = levelActor(level);
    return a != nullptr ? vtkPolyData::SafeDownCast(a->GetMapper()->GetInput()) : nullptr;
}

vtkPolyData* AnatomyLayer::discPolyData(int disc) const {
    vtkActor* a = discActor(disc);
    return a != nullptr ? vtkPolyData::SafeDownCast(a->GetMapper()->GetInput()) : nullptr;
}

vtkPoints* AnatomyLayer::discRestPoints(int disc) const {
    if (disc < 0 || disc >= static_cast<int>(m_discRestPoints.size()))
        return nullptr;
    return m_discRestPoints[static_cast<std::size_t>(disc)];
}

} // namespace spine::widgets
