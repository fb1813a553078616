// The 3D view of the spine: bones posed by X_WV, discs, landmarks A-E, picking and standard views.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_mesh_cache.h"
#include "widgets/vtk_view_widget.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vtkSmartPointer.h>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

class vtkActor;
class vtkActor2D;
class vtkObject;
class vtkCellPicker;
class vtkOrientationMarkerWidget;
class vtkPoints;
class vtkProp;
class vtkRenderer;
class vtkScalarBarActor;
class vtkLookupTable;
class vtkTextActor;

namespace spine::widgets {

/// Camera presets along the ISB axes (X anterior, Y superior, Z right).
enum class StandardView { Anterior, Posterior, Left, Right, Superior };

/// "anterior", "posterior", "left", "right", "superior" (untranslated: command-line names).
QString standardViewName(StandardView view);
/// Parses a command-line view name (case-insensitive); empty if unknown.
std::optional<StandardView> standardViewFromName(const QString& name);
/// Translated, human-readable name, e.g. "Anterior view".
QString standardViewTitle(StandardView view);

/// What is selected in the view: nothing, a level (vertebra, sacrum, pelvis) or a disc.
struct SpineSelection {
    enum class Kind { None, Level, Disc };
    Kind kind = Kind::None;
    int index = -1;

    static SpineSelection none() { return {}; }
    static SpineSelection level(int i) { return {Kind::Level, i}; }
    static SpineSelection disc(int i) { return {Kind::Disc, i}; }
    bool operator==(const SpineSelection&) const = default;
};

/// A boundary condition drawn on a level: which of its six DOFs (x, y, z, rx, ry, rz in world
/// axes) are fixed.
struct ConstraintGlyph {
    int level = -1; ///< index into SpineAnatomy::vertebrae
    std::array<bool, 6> fixed{};
    bool fullyFixed() const {
        for (bool f : fixed)
            if (!f)
                return false;
        return true;
    }
};

/// A load drawn on a level: a force (arrow ending at the application point) or a moment (curved
/// arrow about its axis).
struct LoadGlyph {
    enum class Kind { Force, Moment };
    Kind kind = Kind::Force;
    int level = -1;                                    ///< index into SpineAnatomy::vertebrae
    Eigen::Vector3d point_W = Eigen::Vector3d::Zero(); ///< m, application point (world)
    Eigen::Vector3d vector = Eigen::Vector3d::Zero();  ///< N or N m (world)
    bool selected = false; ///< drawn highlighted; a selected force can be dragged by its tail
};

/// Renders a SpineAnatomy: every level's surface mesh in its frame V posed by X_WV, the discs
/// in the world frame, region colours, landmarks A-E on demand, the selected level highlighted,
/// a click picks a level or disc. The scene is in millimetres (world frame W).
class SpineView : public VtkViewWidget {
    Q_OBJECT
public:
    explicit SpineView(QWidget* parent = nullptr);
    ~SpineView() override;

    /// Replaces the displayed spine (meshes are generated from the anatomy). Keeps the camera if
    /// keepCamera and a spine was shown before; otherwise shows the anterior view.
    void setSpine(const engine::SpineAnatomy& spine, bool keepCamera = false);
    const engine::SpineAnatomy& spine() const { return m_spine; }
    bool hasSpine() const { return !m_levelActors.empty(); }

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
    bool landmarksVisible() const { return m_landmarksVisible; }
    void setDiscsVisible(bool visible);
    bool discsVisible() const { return m_discsVisible; }
    void setOrientationAxesVisible(bool visible);
    /// Level names (C1..L5, sacrum) beside the spine, kept on the anterior side as the camera
    /// turns.
    void setLevelLabelsVisible(bool visible);
    bool levelLabelsVisible() const { return m_labelsVisible; }

    SpineSelection selection() const { return m_selection; }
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
    const std::vector<ConstraintGlyph>& constraintGlyphs() const { return m_constraintGlyphs; }
    /// Replaces the load glyphs. Force arrows end at their point and are forceScaleMmPerN() long
    /// (clamped to [kMinArrowMm, kMaxArrowMm]) with the magnitude as a label ("40 N"); moments
    /// are a curved arrow (right-hand sense) with a double-headed axis arrow and a label ("5 N·m").
    void setLoadGlyphs(std::vector<LoadGlyph> glyphs);
    const std::vector<LoadGlyph>& loadGlyphs() const { return m_loadGlyphs; }
    /// Arrow length per newton (mm/N, default 1) and the drawn length of a force (mm).
    void setForceScale(double mmPerN);
    double forceScaleMmPerN() const { return m_forceScaleMmPerN; }
    double forceArrowLengthMm(double newtons) const;
    static constexpr double kMinArrowMm = 12.0;
    static constexpr double kMaxArrowMm = 200.0;
    /// World position (m) of the tail of force glyph `index` as drawn (its drag handle).
    std::optional<Eigen::Vector3d> forceTail_W(int index) const;

    /// For tests and tools: the actors drawing constraint glyph `index` / load glyph `index`.
    std::vector<vtkActor*> constraintGlyphActors(int index) const;
    std::vector<vtkProp*> loadGlyphProps(int index) const;
    /// The renderer (layer 1, same camera) the glyphs are drawn in, over the bones.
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
    bool isDeformed() const { return !m_deformedPoses.empty(); }
    /// The pose a level is drawn at (m), after magnification.
    Eigen::Isometry3d displayedPose(int level) const;
    /// Colours the levels by a value per level (m, e.g. |translation|; empty = off) on a colour
    /// map from 0 to the largest value, with a scalar bar in mm.
    void setColourByDisplacement(const std::vector<double>& perLevel_m);
    bool colouredByDisplacement() const { return !m_displacement.empty(); }
    /// For tests: the ghost actors (levels then discs; empty when no ghost) and the scalar bar.
    std::vector<vtkActor*> ghostActors() const;
    vtkScalarBarActor* scalarBar() const;
    /// The colour map of setColourByDisplacement() at a value (m).
    QColor displacementColor(double value_m) const;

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
    void rebuildConstraintGlyphs();
    void rebuildLoadGlyphs();
    void rebuildLoadGlyph(int index);
    void removeGlyphActors(std::vector<std::vector<vtkSmartPointer<vtkProp>>>& actors);
    void applyPoses();
    void rebuildGhost();
    QString levelLabelText(int level) const;
    Eigen::Vector3d dragPoint(const QPointF& widgetPos) const;
    static void onGlyphRenderStart(vtkObject*, unsigned long, void* clientData, void*);
    static void onGlyphRenderEnd(vtkObject*, unsigned long, void* clientData, void*);
    void clearScene();
    void buildLegend();
    void applyColors();
    void placeCamera(const Eigen::Vector3d& direction, const Eigen::Vector3d& up);
    void visibleBounds(double bounds[6]) const;
    void onClicked(int displayX, int displayY, Qt::MouseButton button);
    void onHovered(int displayX, int displayY);
    void updateLabelPositions();
    static void onRenderStart(vtkObject*, unsigned long, void* clientData, void*);

    engine::SpineAnatomy m_spine;
    engine::SpineMeshCache m_meshCache;
    std::map<std::string, std::shared_ptr<const engine::TriMesh>> m_levelSurfaces;
    std::vector<vtkSmartPointer<vtkActor>> m_levelActors;
    std::vector<vtkSmartPointer<vtkActor>> m_discActors;
    std::vector<vtkSmartPointer<vtkActor>> m_landmarkActors;
    std::vector<vtkSmartPointer<vtkTextActor>> m_legendActors;
    std::vector<vtkSmartPointer<vtkTextActor>> m_labelActors; ///< per level, or null
    std::unordered_map<vtkProp*, SpineSelection> m_propToSelection;
    vtkSmartPointer<vtkCellPicker> m_picker;
    vtkSmartPointer<vtkOrientationMarkerWidget> m_orientationWidget;
    SpineSelection m_selection;
    SpineSelection m_hover;
    std::optional<StandardView> m_lastView;
    bool m_landmarksVisible = false;
    bool m_discsVisible = true;
    bool m_labelsVisible = true;

    std::vector<ConstraintGlyph> m_constraintGlyphs;
    std::vector<LoadGlyph> m_loadGlyphs;
    std::vector<std::vector<vtkSmartPointer<vtkProp>>> m_constraintProps; ///< per glyph
    std::vector<std::vector<vtkSmartPointer<vtkProp>>> m_loadProps;       ///< per glyph
    std::vector<Eigen::Vector3d> m_loadLabelBase; ///< per load glyph, mm (initial configuration)
    std::unordered_map<vtkProp*, int> m_propToLoad;
    vtkSmartPointer<vtkRenderer> m_glyphRenderer;
    vtkSmartPointer<vtkCellPicker> m_glyphPicker;
    std::array<double, 2> m_savedClipping{0.1, 1000.0};
    double m_forceScaleMmPerN = 1.0;
    int m_dragIndex = -1;
    Eigen::Vector3d m_dragPlanePoint = Eigen::Vector3d::Zero(); ///< mm, the tail at the press
    Eigen::Vector3d m_dragOffset = Eigen::Vector3d::Zero();     ///< mm, tail - mouse at the press

    std::vector<Eigen::Isometry3d> m_deformedPoses; ///< per level, as given (m)
    std::vector<bool> m_inModel;                    ///< per level (empty: all)
    std::vector<bool> m_discHiddenByResults;        ///< per disc
    double m_deformScale = 1.0;
    bool m_ghostVisible = false;
    std::vector<vtkSmartPointer<vtkPoints>> m_discRestPoints; ///< per disc, mm (world)
    std::vector<std::vector<double>> m_discHeightWeights;     ///< per disc vertex: 1 upper, 0 lower
    std::vector<vtkSmartPointer<vtkActor>> m_ghostActors;
    std::vector<double> m_displacement; ///< per level, m (empty: off)
    vtkSmartPointer<vtkLookupTable> m_lut;
    vtkSmartPointer<vtkScalarBarActor> m_scalarBar;
};

} // namespace spine::widgets
