// The 3D view of the spine: the host of its display layers (anatomy, boundary conditions and loads,
// results), with the camera, standard views, picking dispatch and screenshots.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_mesh_cache.h"
#include "widgets/view_layers/boundary_condition_layer.h"
#include "widgets/view_layers/spine_view_layer.h"
#include "widgets/view_layers/spine_view_scene.h"
#include "widgets/vtk_view_widget.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class vtkActor;
class vtkOrientationMarkerWidget;
class vtkProp;
class vtkRenderer;
class vtkScalarBarActor;

namespace spine::widgets {

/// Camera presets along the ISB axes (X anterior, Y superior, Z right).
enum class StandardView { Anterior, Posterior, Left, Right, Superior };

/// "anterior", "posterior", "left", "right", "superior" (untranslated: command-line names).
QString standardViewName(StandardView view);
/// Parses a command-line view name (case-insensitive); empty if unknown.
std::optional<StandardView> standardViewFromName(const QString& name);
/// Translated, human-readable name, e.g. "Anterior view".
QString standardViewTitle(StandardView view);

class AnatomyLayer;
class ResultsLayer;

/// Renders a SpineAnatomy: every level's surface mesh in its frame V posed by X_WV, the discs
/// in the world frame, region colours, landmarks A-E on demand, the selected level highlighted,
/// a click picks a level or disc. The scene is in millimetres (world frame W).
///
/// The view hosts display layers (SpineViewLayer): it owns the scene they draw from, the
/// renderer, camera, orientation axes and screenshots, and hands clicks, hovering and drags to
/// the layers, the last attached first. Its own layers, in drawing order: anatomy (bones, discs,
/// landmarks, labels, selection), results (deformation, ghost, colour map) and boundary
/// conditions (constraint and load glyphs, dragging a force). addLayer() attaches more (e.g. a
/// haptic probe, a solid-results view) over them.
class SpineView : public VtkViewWidget {
    Q_OBJECT
public:
    explicit SpineView(QWidget* parent = nullptr);
    ~SpineView() override;

    /// Replaces the displayed spine (meshes are generated from the anatomy). Keeps the camera if
    /// keepCamera and a spine was shown before; otherwise shows the anterior view.
    void setSpine(const engine::SpineAnatomy& spine, bool keepCamera = false);
    const engine::SpineAnatomy& spine() const { return m_scene.spine; }
    bool hasSpine() const;

    /// Draws a scanned surface (in the level's frame V, m) instead of the template mesh for each
    /// level named in `surfaces` (absent or null: the template), now and for later spines; such a
    /// level's name label reads "L4 (scan)".
    void setLevelSurfaces(std::map<std::string, std::shared_ptr<const engine::TriMesh>> surfaces);
    /// True if level `index` of the shown spine is drawn with a scanned surface.
    bool showsScannedSurface(int level) const;
    /// For tests: the mesh drawn for a level (in V), null if out of range.
    std::shared_ptr<const engine::TriMesh> shownLevelMesh(int level) const;

    void setStandardView(StandardView view);
    std::optional<StandardView> lastStandardView() const { return m_lastView; }
    /// Shows the whole spine in the current view direction.
    void resetView();

    void setLandmarksVisible(bool visible);
    bool landmarksVisible() const;
    void setDiscsVisible(bool visible);
    bool discsVisible() const;
    void setOrientationAxesVisible(bool visible);
    /// Level names (C1..L5, sacrum) beside the spine, kept on the anterior side as the camera
    /// turns.
    void setLevelLabelsVisible(bool visible);
    bool levelLabelsVisible() const;

    SpineSelection selection() const;
    /// Highlights a level or disc (no signal is emitted).
    void setSelection(SpineSelection selection);

    /// The level or disc under a VTK display position (device pixels, origin bottom-left).
    SpineSelection pickAt(int displayX, int displayY);

    /// Projects a world point (m, engine frame W) to widget (logical) coordinates.
    QPointF projectToWidget(const Eigen::Vector3d& p_W);

    /// Renders the view now and returns it (RGB, device pixels).
    QImage renderImage();
    /// Renders and writes a PNG. On failure returns false and sets *error (translated).
    bool saveScreenshot(const QString& path, QString* error = nullptr);

    /// Region colour of a level (bone tones), and the colours of discs, highlight and landmarks.
    static QColor regionColor(engine::Region region);
    static QColor discColor();
    static QColor highlightColor();
    static QColor landmarkColor(int landmark); ///< 0..4 = A..E

    /// For tests and tools: the actor of a level / disc (nullptr if out of range), and its colour.
    vtkActor* levelActor(int level) const;
    vtkActor* discActor(int disc) const;
    static QColor actorColor(vtkActor* actor);

    // --- Boundary conditions and loads (off until set; drawn at the initial configuration) ---

    /// Replaces the constraint glyphs: a cone with a bar (roller support) per fixed translation
    /// axis, a ring per fixed rotation, a hatched ground plate under a fully fixed level.
    void setConstraintGlyphs(std::vector<ConstraintGlyph> glyphs);
    const std::vector<ConstraintGlyph>& constraintGlyphs() const;
    /// Replaces the load glyphs. Force arrows end at their point and are forceScaleMmPerN() long
    /// (clamped to [kMinArrowMm, kMaxArrowMm]) with the magnitude as a label ("40 N"); moments
    /// are a curved arrow (right-hand sense) with a double-headed axis arrow and a label ("5 N·m").
    void setLoadGlyphs(std::vector<LoadGlyph> glyphs);
    const std::vector<LoadGlyph>& loadGlyphs() const;
    /// Arrow length per newton (mm/N, default 1) and the drawn length of a force (mm).
    void setForceScale(double mmPerN);
    double forceScaleMmPerN() const;
    double forceArrowLengthMm(double newtons) const;
    static constexpr double kMinArrowMm = BoundaryConditionLayer::kMinArrowMm;
    static constexpr double kMaxArrowMm = BoundaryConditionLayer::kMaxArrowMm;
    /// World position (m) of the tail of force glyph `index` as drawn (its drag handle).
    std::optional<Eigen::Vector3d> forceTail_W(int index) const;

    /// For tests and tools: the actors drawing constraint glyph `index` / load glyph `index`.
    std::vector<vtkActor*> constraintGlyphActors(int index) const;
    std::vector<vtkProp*> loadGlyphProps(int index) const;
    /// The renderer (layer 1, same camera) the glyphs are drawn in, over the bones (created on
    /// first use).
    vtkRenderer* glyphRenderer();

    // --- Results ---

    /// Shows the spine deformed: X_WV per level (m, world; empty = undeformed), magnified
    /// (origin X0 + scale (X - X0), rotation exp(scale log(R R0^T)) R0), discs re-drawn between
    /// the moved bodies (each disc vertex blends the motions of its upper and lower vertebrae by
    /// its height), and the initial spine as a translucent grey ghost if showGhost. `inModel`
    /// (per level, optional, see levelsInResults()): levels outside the FE model (e.g. cervical
    /// levels above its top) are drawn faded while deformed, and the discs that join them to the
    /// model are hidden (their deformation is unknown).
    void setDeformedPoses(const std::vector<Eigen::Isometry3d>& X_WV, double scale, bool showGhost,
                          const std::vector<bool>& inModel = {});
    bool isDeformed() const;
    /// The pose a level is drawn at (m), after magnification.
    Eigen::Isometry3d displayedPose(int level) const;
    /// Colours the levels by a value per level (m, e.g. |translation|; empty = off) on a colour
    /// map from 0 to the largest value, with a scalar bar in mm.
    void setColourByDisplacement(const std::vector<double>& perLevel_m);
    bool colouredByDisplacement() const;
    /// For tests: the ghost actors (levels then discs; empty when no ghost) and the scalar bar.
    std::vector<vtkActor*> ghostActors() const;
    vtkScalarBarActor* scalarBar() const;
    /// The colour map of setColourByDisplacement() at a value (m).
    QColor displacementColor(double value_m) const;

    // --- Display layers ---

    /// The scene the layers draw from.
    const SpineViewScene& scene() const { return m_scene; }
    AnatomyLayer* anatomyLayer() const { return m_anatomy; }
    ResultsLayer* resultsLayer() const { return m_results; }
    BoundaryConditionLayer* boundaryConditionLayer() const { return m_boundaryConditions; }
    /// Attaches a layer over the others (it is asked for clicks, hovering and drags first) and
    /// keeps it until the view is destroyed; returns it.
    SpineViewLayer* addLayer(std::unique_ptr<SpineViewLayer> layer);
    /// Every layer, in drawing order.
    std::vector<SpineViewLayer*> layers() const;

signals:
    /// The user clicked a level or disc (or empty space: Kind::None).
    void picked(spine::widgets::SpineSelection selection);
    /// The mouse is over a level or disc (Kind::None: over nothing).
    void hoveredOver(spine::widgets::SpineSelection selection);
    /// The user clicked on the surface of a level: where (m, world, at the initial configuration
    /// of the level even when the spine is drawn deformed).
    void surfacePicked(spine::widgets::SpineSelection selection, Eigen::Vector3d point_W);
    /// The user clicked a load glyph.
    void loadGlyphPicked(int index);
    /// The user drags the tail of the selected force arrow: the force that the arrow now shows
    /// (N, world; same scale as drawn, the component along the view direction kept);
    /// finished on release of the mouse button.
    void loadGlyphDragged(int index, Eigen::Vector3d newVector, bool finished);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    SpineViewLayerContext layerContext();
    SpineViewPointerEvent pointerEvent(const QMouseEvent* event) const;
    /// Takes the deformation and colours of the results layer into the scene and tells the
    /// layers (poses and/or colours changed).
    void updateSceneDisplay(bool poses, bool colours);
    void updateScannedLevels();
    void placeCamera(const Eigen::Vector3d& direction, const Eigen::Vector3d& up);
    void visibleBounds(double bounds[6]) const;
    void onClicked(int displayX, int displayY, Qt::MouseButton button);
    void onHovered(int displayX, int displayY);

    SpineViewScene m_scene;
    engine::SpineMeshCache m_meshCache;
    std::map<std::string, std::shared_ptr<const engine::TriMesh>> m_levelSurfaces;
    std::vector<std::unique_ptr<SpineViewLayer>> m_layers; ///< in drawing order
    AnatomyLayer* m_anatomy = nullptr;
    ResultsLayer* m_results = nullptr;
    BoundaryConditionLayer* m_boundaryConditions = nullptr;
    SpineViewLayer* m_dragLayer = nullptr; ///< the layer that took the current drag
    Qt::MouseButton m_dragButton = Qt::NoButton;
    vtkSmartPointer<vtkOrientationMarkerWidget> m_orientationWidget;
    std::optional<StandardView> m_lastView;
};

} // namespace spine::widgets
