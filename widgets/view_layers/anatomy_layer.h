// The anatomy layer of SpineView: bones, discs, landmarks A-E with their legend, level labels,
// selection and hover highlight, picking of levels and discs.
#pragma once

#include "widgets/view_layers/spine_view_layer.h"

#include <QColor>
#include <QString>

#include <Eigen/Core>

#include <vtkSmartPointer.h>

#include <unordered_map>
#include <vector>

class vtkActor;
class vtkCellPicker;
class vtkObject;
class vtkPoints;
class vtkPolyData;
class vtkProp;
class vtkTextActor;

namespace spine::widgets {

/// Draws every level's mesh in its frame V at its displayed pose, the discs in the world frame
/// (each disc vertex blends the motions of its upper and lower vertebrae by its height), the
/// landmarks A-E following their level, level names beside the spine (kept on the anterior side
/// as the camera turns), the selected level or disc highlighted. Levels take the scene's colour
/// where it has one (unless selected); levels outside the model are faded and the discs joining
/// them to it hidden while the scene is deformed. A click picks a level or disc.
class AnatomyLayer : public SpineViewLayer {
    Q_OBJECT
public:
    explicit AnatomyLayer(QObject* parent = nullptr);
    ~AnatomyLayer() override;

    void spineChanged() override;
    void levelMeshesChanged(const std::vector<int>& levels) override;
    void posesChanged() override;
    void coloursChanged() override;
    void growCameraBounds(double bounds[6]) const override;
    bool click(const SpineViewPointerEvent& event) override;
    bool hover(const SpineViewPointerEvent& event) override;

    bool hasSpine() const { return !m_levelActors.empty(); }

    void setLandmarksVisible(bool visible);
    bool landmarksVisible() const { return m_landmarksVisible; }
    void setDiscsVisible(bool visible);
    bool discsVisible() const { return m_discsVisible; }
    void setLevelLabelsVisible(bool visible);
    bool levelLabelsVisible() const { return m_labelsVisible; }

    SpineSelection selection() const { return m_selection; }
    /// Highlights a level or disc (no signal is emitted); out of range: nothing.
    void setSelection(SpineSelection selection);
    SpineSelection hovered() const { return m_hover; }
    /// The level or disc under a VTK display position; *point_mm (if given) is where it was hit
    /// (world, mm, as drawn).
    SpineSelection pickAt(int displayX, int displayY, Eigen::Vector3d* point_mm = nullptr);

    /// The actors of a level / disc (nullptr if out of range), of the landmarks (5 per level,
    /// A-E), of the level labels (per level, null for the pelvis) and of the landmark legend.
    vtkActor* levelActor(int level) const;
    vtkActor* discActor(int disc) const;
    std::vector<vtkActor*> landmarkActors() const;
    vtkTextActor* levelLabel(int level) const;
    std::vector<vtkTextActor*> legendActors() const;
    /// The polydata a level is drawn with (mm, in V) and the rest points of a disc (mm, world;
    /// null for a disc without a mesh), e.g. for a ghost of the undeformed spine.
    vtkPolyData* levelPolyData(int level) const;
    vtkPolyData* discPolyData(int disc) const;
    vtkPoints* discRestPoints(int disc) const;

    /// The text of a level's label: "L4", "Sacrum", "L4 (scan)".
    QString levelLabelText(int level) const;

    /// Region colour of a level (bone tones), and the colours of discs, highlight and landmarks.
    static QColor regionColor(engine::Region region);
    static QColor discColor();
    static QColor highlightColor();
    static QColor landmarkColor(int landmark); ///< 0..4 = A..E

signals:
    /// A click on a level or disc (or on nothing: Kind::None); the selection follows it.
    void picked(spine::widgets::SpineSelection selection);
    /// The mouse rests over a level or disc (Kind::None: over nothing).
    void hoveredOver(spine::widgets::SpineSelection selection);
    /// A click on the surface of a level: where (m, world, at the initial configuration of the
    /// level even when it is drawn deformed).
    void surfacePicked(spine::widgets::SpineSelection selection, Eigen::Vector3d point_W);

protected:
    void onAttach() override;
    void onDetach() override;
    void onVisibilityChanged() override;

private:
    void buildLegend();
    void clearSpine();
    void applyPoses();
    void applyColors();
    void applyVisibility();
    bool discShown(std::size_t disc) const;
    void updateLabelPositions();
    static void onRenderStart(vtkObject*, unsigned long, void* clientData, void*);

    std::vector<vtkSmartPointer<vtkActor>> m_levelActors;
    std::vector<vtkSmartPointer<vtkActor>> m_discActors;
    std::vector<vtkSmartPointer<vtkActor>> m_landmarkActors;
    std::vector<vtkSmartPointer<vtkTextActor>> m_legendActors;
    std::vector<vtkSmartPointer<vtkTextActor>> m_labelActors; ///< per level, or null
    std::vector<vtkSmartPointer<vtkPoints>> m_discRestPoints; ///< per disc, mm (world)
    std::vector<std::vector<double>> m_discHeightWeights;     ///< per disc vertex: 1 upper, 0 lower
    std::vector<bool> m_discHasMesh;                          ///< per disc
    std::vector<bool> m_discHiddenByResults;                  ///< per disc
    std::unordered_map<vtkProp*, SpineSelection> m_propToSelection;
    vtkSmartPointer<vtkCellPicker> m_picker;
    unsigned long m_renderObserver = 0;
    SpineSelection m_selection;
    SpineSelection m_hover;
    bool m_landmarksVisible = false;
    bool m_discsVisible = true;
    bool m_labelsVisible = true;
};

} // namespace spine::widgets
