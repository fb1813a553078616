#include "widgets/view_layers/results_layer.h"

#include "widgets/results_poses.h"
#include "widgets/units.h"
#include "widgets/view_layers/anatomy_layer.h"
#include "widgets/view_layers/layer_props.h"

#include <QCoreApplication>

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace spine::widgets {

namespace {

const QColor kGhostColor = QColor::fromRgbF(0.72f, 0.74f, 0.78f);
constexpr double kGhostOpacity = 0.22;

} // namespace

ResultsLayer::ResultsLayer(const AnatomyLayer& anatomy, QObject* parent)
    : SpineViewLayer(parent), m_anatomy(anatomy) {
    m_lut = vtkSmartPointer<vtkLookupTable>::New();
    m_lut->SetHueRange(0.667, 0.0); // blue (no motion) to red (largest)
    m_lut->SetSaturationRange(0.85, 0.85);
    m_lut->SetValueRange(0.95, 0.95);
    m_lut->SetNumberOfTableValues(256);
    m_lut->SetTableRange(0.0, 1.0);
    m_lut->Build();
    m_scalarBar = vtkSmartPointer<vtkScalarBarActor>::New();
    m_scalarBar->SetLookupTable(m_lut);
    m_scalarBar->SetTitle(
        QCoreApplication::translate("spine::widgets::SpineView", "Displacement\n(mm)")
            .toUtf8()
            .constData());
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
}

ResultsLayer::~ResultsLayer() = default;

void ResultsLayer::onAttach() {
    renderer()->AddActor2D(m_scalarBar);
    m_scalarBar->SetVisibility(isVisible() && colouredByDisplacement());
    rebuildGhost();
}

void ResultsLayer::onDetach() {
    removeGhost();
    renderer()->SetUseDepthPeeling(false);
    renderer()->RemoveActor2D(m_scalarBar);
}

void ResultsLayer::onVisibilityChanged() {
    m_scalarBar->SetVisibility(isVisible() && colouredByDisplacement());
    for (auto& a : m_ghostActors)
        a->SetVisibility(isVisible());
}

void ResultsLayer::clearResults() {
    m_deformedPoses.clear();
    m_inModel.clear();
    m_displacement.clear();
    m_ghostVisible = false;
    m_scalarBar->SetVisibility(false);
}

void ResultsLayer::spineChanged() {
    clearResults();
    rebuildGhost();
}

void ResultsLayer::levelMeshesChanged(const std::vector<int>& levels) {
    if (!levels.empty() && m_ghostVisible)
        rebuildGhost();
}

void ResultsLayer::posesChanged() {
    rebuildGhost();
}

void ResultsLayer::setDeformation(const std::vector<Eigen::Isometry3d>& X_WV, double scale,
                                  bool showGhost, const std::vector<bool>& inModel) {
    const std::size_t n = scene().levelCount();
    m_deformedPoses = X_WV.size() == n ? X_WV : std::vector<Eigen::Isometry3d>{};
    m_inModel = inModel.size() == n ? inModel : std::vector<bool>{};
    m_deformScale = std::isfinite(scale) ? scale : 1.0;
    m_ghostVisible = showGhost && !m_deformedPoses.empty();
}

Eigen::Isometry3d ResultsLayer::displayedPose(int level) const {
    const SpineViewScene& s = scene();
    if (level < 0 || level >= static_cast<int>(s.levelCount()))
        return Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d& X0 = s.spine.vertebrae[static_cast<std::size_t>(level)].X_WV;
    if (m_deformedPoses.size() != s.levelCount())
        return X0;
    return magnifiedPose(X0, m_deformedPoses[static_cast<std::size_t>(level)], m_deformScale);
}

std::vector<Eigen::Isometry3d> ResultsLayer::displayedPoses() const {
    std::vector<Eigen::Isometry3d> out;
    const int n = static_cast<int>(scene().levelCount());
    out.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        out.push_back(displayedPose(i));
    return out;
}

void ResultsLayer::setDisplacement(const std::vector<double>& perLevel_m) {
    m_displacement = perLevel_m;
    double top = 0;
    for (double v : m_displacement)
        if (std::isfinite(v))
            top = std::max(top, toMm(v));
    m_lut->SetTableRange(0.0, top > 0 ? top : 1.0);
    m_lut->Build();
    m_scalarBar->SetLabelFormat(top >= 10 ? "%.0f" : (top >= 1 ? "%.1f" : "%.2f"));
    m_scalarBar->SetVisibility(isVisible() && !m_displacement.empty());
}

std::vector<std::optional<QColor>> ResultsLayer::levelColours() const {
    std::vector<std::optional<QColor>> out;
    if (m_displacement.empty())
        return out;
    const std::size_t n = scene().levelCount();
    out.resize(n);
    for (std::size_t i = 0; i < n && i < m_displacement.size(); ++i) {
        const bool outside = isDeformed() && i < m_inModel.size() && !m_inModel[i];
        if (!outside)
            out[i] = displacementColor(m_displacement[i]);
    }
    return out;
}

QColor ResultsLayer::displacementColor(double value_m) const {
    double rgb[3];
    m_lut->GetColor(toMm(value_m), rgb);
    return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                            static_cast<float>(rgb[2]));
}

void ResultsLayer::removeGhost() {
    if (renderer() != nullptr)
        for (auto& a : m_ghostActors)
            renderer()->RemoveActor(a);
    m_ghostActors.clear();
}

void ResultsLayer::rebuildGhost() {
    if (!isAttached())
        return;
    vtkRenderer* ren = renderer();
    removeGhost();
    // Translucent ghost behind opaque bones: depth peeling sorts it (on only while shown, so the
    // opaque scene renders as before).
    ren->SetUseDepthPeeling(m_ghostVisible);
    ren->SetMaximumNumberOfPeels(6);
    ren->SetOcclusionRatio(0.05);
    if (!m_ghostVisible)
        return;
    auto ghostOf = [this](vtkPolyData* poly) {
        auto a = makeSurfaceActor(poly);
        setActorColor(a, kGhostColor);
        vtkProperty* p = a->GetProperty();
        p->SetOpacity(kGhostOpacity);
        p->SetSpecular(0.0);
        p->SetAmbient(0.25);
        a->PickableOff();
        a->SetVisibility(isVisible());
        return a;
    };
    // Only what moved has a ghost: a ghost on a level drawn where it was (the fixed pelvis, levels
    // outside the model) would only fight with it for the same pixels.
    const SpineViewScene& s = scene();
    const std::size_t levels = s.levelCount();
    std::vector<bool> moved(levels, false);
    for (std::size_t i = 0; i < levels; ++i) {
        vtkPolyData* mesh = m_anatomy.levelPolyData(static_cast<int>(i));
        if (mesh == nullptr)
            continue;
        const Eigen::Isometry3d X = displayedPose(static_cast<int>(i));
        const Eigen::Isometry3d& X0 = s.spine.vertebrae[i].X_WV;
        constexpr double kMovedM = 2e-5;   // 0.02 mm
        constexpr double kMovedRad = 3e-4; // 0.02 degree
        moved[i] = (X.translation() - X0.translation()).norm() > kMovedM ||
                   Eigen::AngleAxisd(X.linear() * X0.linear().transpose()).angle() > kMovedRad;
        if (!moved[i])
            continue;
        auto a = ghostOf(mesh);
        a->SetUserMatrix(toVtkMatrix(X0));
        ren->AddActor(a);
        m_ghostActors.push_back(a);
    }
    for (std::size_t i = 0; i < s.spine.discs.size(); ++i) {
        const engine::Disc& d = s.spine.discs[i];
        vtkPolyData* disc = m_anatomy.discPolyData(static_cast<int>(i));
        vtkPoints* restPoints = m_anatomy.discRestPoints(static_cast<int>(i));
        const bool discMoved = (d.upper >= 0 && static_cast<std::size_t>(d.upper) < levels &&
                                moved[static_cast<std::size_t>(d.upper)]) ||
                               (d.lower >= 0 && static_cast<std::size_t>(d.lower) < levels &&
                                moved[static_cast<std::size_t>(d.lower)]);
        if (!m_anatomy.discsVisible() || disc == nullptr || restPoints == nullptr || !discMoved)
            continue;
        vtkNew<vtkPolyData> rest;
        rest->ShallowCopy(disc);
        rest->SetPoints(restPoints);
        auto a = ghostOf(rest);
        ren->AddActor(a);
        m_ghostActors.push_back(a);
    }
}

vtkScalarBarActor* ResultsLayer::scalarBar() const {
    return m_scalarBar;
}

std::vector<vtkActor*> ResultsLayer::ghostActors() const {
    std::vector<vtkActor*> out;
    for (const auto& a : m_ghostActors)
        out.push_back(a);
    return out;
}

} // namespace spine::widgets
