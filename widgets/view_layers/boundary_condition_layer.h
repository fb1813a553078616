// The boundary-condition and load layer of SpineView: supports, force and moment glyphs drawn over
// the bones, picking a load and dragging a force arrow by its tail.
#pragma once

#include "widgets/view_layers/spine_view_layer.h"

#include <Eigen/Core>

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <unordered_map>
#include <vector>

class vtkActor;
class vtkCellPicker;
class vtkObject;
class vtkProp;
class vtkRenderer;

namespace spine::widgets {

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

/// Draws constraint and load glyphs at the initial configuration of their level, moved with the
/// level's displayed motion (translation only: supports and world loads keep their directions).
/// They are drawn in a renderer of their own over the bones (layer 1 of the window, the scene's
/// camera, its clipping range widened to the glyphs while it renders), created when the first
/// glyph is drawn so that a view without glyphs renders as if the layer were absent. A click on a
/// load picks it; a press on the tail of a selected force drags it.
class BoundaryConditionLayer : public SpineViewLayer {
    Q_OBJECT
public:
    static constexpr double kMinArrowMm = 12.0;
    static constexpr double kMaxArrowMm = 200.0;

    explicit BoundaryConditionLayer(QObject* parent = nullptr);
    ~BoundaryConditionLayer() override;

    void spineChanged() override;
    void posesChanged() override;
    void growCameraBounds(double bounds[6]) const override;
    bool click(const SpineViewPointerEvent& event) override;
    bool press(const SpineViewPointerEvent& event) override;
    bool drag(const SpineViewPointerEvent& event) override;
    bool release(const SpineViewPointerEvent& event) override;

    /// Replaces the constraint glyphs: a cone with a bar (roller support) per fixed translation
    /// axis, a ring per fixed rotation, a hatched ground plate under a fully fixed level.
    void setConstraintGlyphs(std::vector<ConstraintGlyph> glyphs);
    const std::vector<ConstraintGlyph>& constraintGlyphs() const { return m_constraintGlyphs; }
    /// Replaces the load glyphs. Force arrows end at their point and are forceScaleMmPerN() long
    /// (clamped to [kMinArrowMm, kMaxArrowMm]) with the magnitude as a label ("40 N"); moments
    /// are a curved arrow (right-hand sense) with a double-headed axis arrow and a label ("5 N·m").
    void setLoadGlyphs(std::vector<LoadGlyph> glyphs);
    const std::vector<LoadGlyph>& loadGlyphs() const { return m_loadGlyphs; }
    /// Arrow length per newton (mm/N, default 1; not positive: ignored) and the drawn length of a
    /// force (mm).
    void setForceScale(double mmPerN);
    double forceScaleMmPerN() const { return m_forceScaleMmPerN; }
    double forceArrowLengthMm(double newtons) const;
    /// World position (m) of the tail of force glyph `index` as drawn (its drag handle).
    std::optional<Eigen::Vector3d> forceTail_W(int index) const;
    /// The force glyph being dragged (-1: none).
    int draggedGlyph() const { return m_dragIndex; }

    /// The actors drawing constraint glyph `index` / the props drawing load glyph `index`.
    std::vector<vtkActor*> constraintGlyphActors(int index) const;
    std::vector<vtkProp*> loadGlyphProps(int index) const;
    /// The renderer the glyphs are drawn in (created on first use; null while detached).
    vtkRenderer* glyphRenderer();

signals:
    /// A click on a load glyph.
    void loadGlyphPicked(int index);
    /// The tail of the selected force arrow is dragged: the force the arrow now shows (N, world;
    /// same scale as drawn, the component along the view direction kept); finished on release.
    void loadGlyphDragged(int index, Eigen::Vector3d newVector, bool finished);

protected:
    void onAttach() override;
    void onDetach() override;
    void onVisibilityChanged() override;

private:
    using PropGroups = std::vector<std::vector<vtkSmartPointer<vtkProp>>>;
    void rebuildConstraintGlyphs();
    void rebuildLoadGlyphs();
    void rebuildLoadGlyph(int index);
    void removeGlyphProps(PropGroups& groups);
    void applyShifts();
    Eigen::Vector3d dragPoint(const QPoint& display) const;
    static void onGlyphRenderStart(vtkObject*, unsigned long, void* clientData, void*);
    static void onGlyphRenderEnd(vtkObject*, unsigned long, void* clientData, void*);

    std::vector<ConstraintGlyph> m_constraintGlyphs;
    std::vector<LoadGlyph> m_loadGlyphs;
    PropGroups m_constraintProps;                 ///< per glyph
    PropGroups m_loadProps;                       ///< per glyph
    std::vector<Eigen::Vector3d> m_loadLabelBase; ///< per load glyph, mm (initial configuration)
    std::unordered_map<vtkProp*, int> m_propToLoad;
    vtkSmartPointer<vtkRenderer> m_glyphRenderer;
    vtkSmartPointer<vtkCellPicker> m_glyphPicker;
    std::array<double, 2> m_savedClipping{0.1, 1000.0};
    double m_forceScaleMmPerN = 1.0;
    int m_dragIndex = -1;
    Eigen::Vector3d m_dragPlanePoint = Eigen::Vector3d::Zero(); ///< mm, the tail at the press
    Eigen::Vector3d m_dragOffset = Eigen::Vector3d::Zero();     ///< mm, tail - mouse at the press
};

} // namespace spine::widgets
