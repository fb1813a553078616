// The "Load Cases" panel: the project's named load cases, and for the selected one its analysis
// settings, a boundary-condition table (per level, six DOFs: free / fixed / prescribed value), the
// loads (forces and moments at a landmark of a vertebra, follower load, gravity) and the checks
// the engine runs before a solve. Every change is one undoable edit through CaseEditor.
#pragma once

#include "engine/cases/case_rules.h"
#include "engine/cases/case_validation.h"
#include "engine/cases/spine_case.h"
#include "engine/project/project.h"

#include <QAbstractTableModel>
#include <QStringList>
#include <QWidget>

#include <array>
#include <functional>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTableView;
class QToolButton;

namespace spine::widgets {

class CaseEditor;

/// The boundary-condition presets offered in the panel.
enum class ConstraintPreset {
    PelvisFixed,  ///< pelvis fixed in 6 DOF
    ProneT1,      ///< T1 held in the horizontal plane (X and Z translations)
    SeatedPelvis, ///< pelvis on a seat: translations, lateral and axial tilt held; tilt free
    Free,         ///< no constraints at all
};

/// Applies a preset to a case (PelvisFixed / SeatedPelvis replace the pelvis row, ProneT1 adds
/// T1's horizontal DOFs, Free removes every constraint).
void applyConstraintPreset(engine::SpineCase& c, ConstraintPreset preset);

/// The levels of the beam model of a case (its top level down to the pelvis) in the anatomy.
QStringList modelLevels(const engine::SpineAnatomy& anatomy, const engine::SpineCase& c);

/// One row per model level, one column per DOF (X, Y, Z translations in mm, RX, RY, RZ rotations
/// in degrees, world axes). Check a cell to fix the DOF; type a value to prescribe it.
class BoundaryConditionModel : public QAbstractTableModel {
    Q_OBJECT
public:
    explicit BoundaryConditionModel(CaseEditor* editor, QObject* parent = nullptr);

    /// Re-reads the active case (after any change of the document).
    void refresh();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    /// The combined constraint of a row (all constraints of that level merged).
    engine::CaseConstraint rowConstraint(int row) const;
    int rowOfLevel(const QString& level) const;

    /// The engine rule the last refused value broke (none if the last edit broke no rule).
    const std::optional<engine::CaseRuleViolation>& lastRuleViolation() const {
        return m_lastViolation;
    }

signals:
    void editRefused(const QString& message);

private:
    void submit(int row, const engine::CaseConstraint& k, const QString& text,
                const QString& mergeKey);

    CaseEditor* m_editor;
    std::optional<engine::CaseRuleViolation> m_lastViolation;
    QStringList m_levels;
    std::vector<engine::CaseConstraint> m_rows;
};

/// One row per load of the active case: type, level, point (or the caudal level of a follower
/// load), the vector's X, Y, Z components (N or N m; a follower load's compression in X), follower.
class LoadTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Type, Level, Point, X, Y, Z, Follower, ColumnCount };

    explicit LoadTableModel(CaseEditor* editor, QObject* parent = nullptr);
    void refresh();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    /// The names offered for a column's editor (types, levels, points); empty: a number.
    QStringList choices(int column, int row) const;

    static QString typeName(engine::CaseLoad::Kind kind);
    static QString pointName(char point);

    /// The engine rule the last refused value broke (none if the last edit broke no rule).
    const std::optional<engine::CaseRuleViolation>& lastRuleViolation() const {
        return m_lastViolation;
    }

signals:
    void editRefused(const QString& message);

private:
    CaseEditor* m_editor;
    std::optional<engine::CaseRuleViolation> m_lastViolation;
    std::vector<engine::CaseLoad> m_loads;
    QStringList m_levels;
};

class CasePanel : public QWidget {
    Q_OBJECT
public:
    explicit CasePanel(CaseEditor* editor, QWidget* parent = nullptr);

    /// Re-reads the document (call after any change of the project or of the active case).
    void refresh();

    BoundaryConditionModel* boundaryConditions() const { return m_bcModel; }
    LoadTableModel* loads() const { return m_loadModel; }
    QTableView* boundaryConditionView() const { return m_bcView; }
    QTableView* loadView() const { return m_loadView; }
    QListWidget* caseList() const { return m_caseList; }
    QListWidget* checksList() const { return m_checks; }
    QPushButton* solveButton() const { return m_solve; }
    /// The tabs: boundary conditions, loads, checks.
    QTabWidget* tabs() const { return m_tabs; }

    /// The checks of the active case, as last computed by refresh().
    const std::vector<engine::CaseProblem>& problems() const { return m_problems; }
    /// True if the active case has no error (warnings allowed).
    bool canSolve() const;

    /// Panel actions, also used by tests and menus. Each is one undoable edit.
    void applyPreset(ConstraintPreset preset);
    void addForce(const QString& level);
    void addMoment(const QString& level);
    void addFollowerLoad();
    void removeLoad(int row);
    /// Puts force `row` on `level` at a surface point (m, world, reference configuration): the
    /// body centre plus an offset. One undoable edit; false (editRefused) if the level is not in
    /// the model or the row is not a force.
    bool setLoadPoint(int row, const QString& level, const Eigen::Vector3d& point_W);
    void addCase(const engine::SpineCase& c);
    void duplicateCase(int index);
    void removeCase(int index);
    void renameCase(int index, const QString& name);
    void setAnalysis(engine::CaseAnalysis analysis);
    void setLoadSteps(int steps);
    void setTopLevel(const QString& level);
    void setGravity(bool on);

    /// The level used for new loads (the selected level in the workstation).
    void setCurrentLevel(const QString& level) { m_currentLevel = level; }

signals:
    void solveRequested();
    /// "Pick Point" was pressed for force `row`: the next click on a vertebra in the 3D view sets
    /// where the force acts.
    void pickPointRequested(int row);
    /// A load row was selected (-1: none), for highlighting its arrow.
    void loadSelected(int row);
    void editRefused(const QString& message);

private:
    bool editCase(const QString& text, const std::function<void(engine::SpineCase&)>& change,
                  const QString& mergeKey = {});
    bool editProject(const QString& text, const engine::Project& p);
    void refreshChecks();
    void updateEnabled();

    CaseEditor* m_editor;
    BoundaryConditionModel* m_bcModel;
    LoadTableModel* m_loadModel;
    std::vector<engine::CaseProblem> m_problems;
    QString m_currentLevel;
    bool m_refreshing = false;

    QListWidget* m_caseList = nullptr;
    QToolButton* m_newCase = nullptr;
    QToolButton* m_duplicateCase = nullptr;
    QToolButton* m_removeCase = nullptr;
    QToolButton* m_shippedCases = nullptr;
    QLineEdit* m_name = nullptr;
    QLabel* m_description = nullptr;
    QComboBox* m_analysis = nullptr;
    QSpinBox* m_loadSteps = nullptr;
    QComboBox* m_topLevel = nullptr;
    QCheckBox* m_gravity = nullptr;
    QTabWidget* m_tabs = nullptr;
    QComboBox* m_preset = nullptr;
    QTableView* m_bcView = nullptr;
    QTableView* m_loadView = nullptr;
    QPushButton* m_removeLoad = nullptr;
    QPushButton* m_pickPoint = nullptr;
    QListWidget* m_checks = nullptr;
    QLabel* m_checkSummary = nullptr;
    QPushButton* m_solve = nullptr;
};

} // namespace spine::widgets
