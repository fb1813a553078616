// The results layer of SpineView: the deformed spine (magnified poses of a solved case), the
// undeformed spine as a translucent ghost, colour by displacement with its scalar bar.
#pragma once

#include "widgets/view_layers/spine_view_layer.h"

#include <QColor>

#include <Eigen/Geometry>

#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

class vtkActor;
class vtkLookupTable;
class vtkScalarBarActor;

namespace spine::widgets {

class AnatomyLayer;

/// Holds the deformation shown by the view and draws what goes with it. The view takes the
/// displayed poses, in-model flags and level colours from this layer into its scene (the anatomy
/// and glyph layers then draw at them); the layer itself draws the ghost of the levels that moved
/// (and of their discs, when discs are shown) with the anatomy layer's meshes at their initial
/// poses, and the scalar bar of the colour map. Hiding the layer hides the ghost and the scalar
/// bar; the scene stays deformed.
class ResultsLayer : public SpineViewLayer {
    Q_OBJECT
public:
    /// `anatomy` provides the meshes of the ghost; it must outlive this layer.
    explicit ResultsLayer(const AnatomyLayer& anatomy, QObject* parent = nullptr);
    ~ResultsLayer() override;

    void spineChanged() override;
    void levelMeshesChanged(const std::vector<int>& levels) override;
    void posesChanged() override;

    /// Forgets the deformation and the displacement colours (e.g. for a new spine).
    void clearResults();

    /// The deformation: X_WV per level of the scene's spine (m, world; another count: none),
    /// magnified (origin X0 + scale (X - X0), rotation exp(scale log(R R0^T)) R0), with the ghost
    /// if showGhost; inModel per level (another count: every level in the model).
    void setDeformation(const std::vector<Eigen::Isometry3d>& X_WV, double scale, bool showGhost,
                        const std::vector<bool>& inModel = {});
    bool isDeformed() const { return !m_deformedPoses.empty(); }
    bool ghostShown() const { return m_ghostVisible; }
    double magnification() const { return m_deformScale; }
    /// Per level of the scene's spine: the pose it is drawn at (after magnification).
    std::vector<Eigen::Isometry3d> displayedPoses() const;
    Eigen::Isometry3d displayedPose(int level) const;
    /// Per level while deformed: in the model (empty: all).
    const std::vector<bool>& inModel() const { return m_inModel; }

    /// Colours the levels by a value per level (m, e.g. |translation|; empty = off) on a colour
    /// map from 0 to the largest value, with a scalar bar in mm.
    void setDisplacement(const std::vector<double>& perLevel_m);
    bool colouredByDisplacement() const { return !m_displacement.empty(); }
    /// Per level: its colour-map colour (nullopt where not coloured: no value, or outside the
    /// model while deformed).
    std::vector<std::optional<QColor>> levelColours() const;
    /// The colour map at a value (m).
    QColor displacementColor(double value_m) const;

    /// The ghost actors (levels then discs; empty when no ghost) and the scalar bar.
    std::vector<vtkActor*> ghostActors() const;
    vtkScalarBarActor* scalarBar() const;

protected:
    void onAttach() override;
    void onDetach() override;
    void onVisibilityChanged() override;

private:
    void removeGhost();
    void rebuildGhost();

    const AnatomyLayer& m_anatomy;
    std::vector<Eigen::Isometry3d> m_deformedPoses; ///< per level, as given (m)
    std::vector<bool> m_inModel;                    ///< per level (empty: all)
    double m_deformScale = 1.0;
    bool m_ghostVisible = false;
    std::vector<vtkSmartPointer<vtkActor>> m_ghostActors;
    std::vector<double> m_displacement; ///< per level, m (empty: off)
    vtkSmartPointer<vtkLookupTable> m_lut;
    vtkSmartPointer<vtkScalarBarActor> m_scalarBar;
};

} // namespace spine::widgets
