// The SpineLab workstation window: 3D view, model tree and properties docks, menus, status bar.
#pragma once

#include "app/spine_loading.h"
#include "engine/anatomy/spine_anatomy.h"
#include "engine/cases/spine_case.h"
#include "widgets/spine_view.h"

#include <QMainWindow>
#include <QString>

#include <map>
#include <memory>
#include <string>
#include <vector>

class QAction;
class QActionGroup;
class QCloseEvent;
class QDockWidget;
class QLabel;
class QMenu;
class QUndoView;

class QProgressBar;
class QToolButton;

namespace spine::widgets {
class CasePanel;
class DimensionTable;
class ModelTree;
class PatientPanel;
class PropertiesPanel;
class ResultsPanel;
} // namespace spine::widgets

namespace spine::app {

class Autosave;
class RadiographTools;
class SolveRunner;
class SpineDocument;
struct RecoverableProject;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// A window on the loaded spine (a project file, or the default template).
    explicit MainWindow(const LoadedSpine& loaded, QWidget* parent = nullptr);
    ~MainWindow() override;

    widgets::SpineView* view() const { return m_view; }
    widgets::ModelTree* modelTree() const { return m_tree; }
    widgets::PropertiesPanel* propertiesPanel() const { return m_properties; }
    widgets::DimensionTable* dimensionTable() const { return m_dimensionTable; }
    widgets::PatientPanel* patientPanel() const { return m_patientPanel; }
    QUndoView* undoView() const { return m_undoView; }
    SpineDocument* document() const { return m_document; }
    widgets::CasePanel* casePanel() const { return m_casePanel; }
    widgets::ResultsPanel* resultsPanel() const { return m_resultsPanel; }
    SolveRunner* solveRunner() const { return m_solveRunner; }
    Autosave* autosave() const { return m_autosave; }
    RadiographTools* radiographTools() const { return m_radiographTools; }

    /// Analysis > Solve: checks the active load case (problems are listed under Checks and
    /// nothing runs) and solves it on a worker thread. False if it did not start.
    bool solveActiveCase();
    /// Analysis > Cancel Solve.
    void cancelSolve();
    /// Analysis > Material Parameters: shows the project's parameter set and its data files;
    /// offers to take the data files' current values (one undoable change).
    void showMaterialParameters();

    /// Offers to recover projects autosaved by a SpineLab that did not quit normally (asks the
    /// user for each). Called once after the window is shown.
    void offerRecovery();
    /// Replaces the document by a recovered copy (after maybeSave()); false with a message.
    bool recover(const RecoverableProject& r);

    /// The outcome of the last solve (null before any) and the case it solved.
    std::shared_ptr<const engine::CaseOutcome> lastOutcome() const { return m_lastOutcome; }
    std::shared_ptr<const engine::SpineCase> lastSolvedCase() const { return m_lastSolvedCase; }

    /// Edit > Take Snapshot: keeps a named copy of the spine in the project (undoable).
    bool takeSnapshot(const QString& name);
    /// Edit > Restore Snapshot: makes snapshot `index` the spine again (one undoable edit).
    bool restoreSnapshot(int index);

    /// The recent project files (File > Open Recent), newest first.
    static QStringList recentFiles();

    /// File > Open without the file dialog: false (and an error message) if it cannot be opened;
    /// the current document and the file on disk are then unchanged.
    bool openFile(const QString& path);
    /// File > Save As without the file dialog.
    bool saveFileAs(const QString& path);
    /// Asks whether to save unsaved changes. True if it is fine to go on (saved or discarded).
    bool maybeSave();
    /// The last error shown in a message box (empty if none yet).
    QString lastError() const { return m_lastError; }

    /// Warns (non-modal) about scanned surfaces of the project that could not be drawn.
    void showSurfaceProblems();
    /// Selects a level or disc everywhere (view, tree, properties, status bar).
    void select(widgets::SpineSelection selection);

    /// Shows or hides the landmarks A-E (as View > Show Landmarks does).
    void setLandmarksShown(bool shown);

    /// Restores the saved window geometry, dock layout and view toggles (QSettings).
    void restoreSettings();

    /// For tool groups that add their own docks and actions (app/*_tools.cpp): the File menu, the
    /// action before which import actions go (insertAction(importInsertionPoint(), a)), the View
    /// menu and its Panels submenu (add a dock's toggleViewAction() there).
    QMenu* fileMenu() const { return m_fileMenu; }
    QAction* importInsertionPoint() const { return m_importSeparator; }
    QMenu* viewMenu() const { return m_viewMenu; }
    QMenu* panelsMenu() const { return m_panelsMenu; }

    /// The help text shown by Help > SpineLab Help (translated, rich text).
    static QString helpText();

signals:
    /// select() changed the selection (from the view, the tree or code).
    void selectionChanged(spine::widgets::SpineSelection selection);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createDocumentActions();
    void onSpecChanged();
    void updateTitle();
    void newDocument();
    void openInteractively();
    bool save();
    bool saveAsInteractively();
    void showError(const QString& title, const QString& message);
    void createMenus();
    void createDocks();
    // Load cases, solving, results, autosave and recent files (main_window_cases.cpp).
    void createCaseTools();
    void createCaseMenus();
    void onCasesChanged();
    void onSolveProgress(int done, int total, const QString& stage);
    void onSolveFinished();
    void updateCaseGlyphs();
    // The results of the last solve and the case glyphs in the view (main_window_results.cpp).
    void createResultsTools();
    void showResults();
    void showCaseGlyphs();
    void updateSolveActions();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void addSnapshotActions(QMenu* edit);
    /// Puts the project's radiograph study and side-bending angles into their panels.
    void loadUntrackedState();
    void saveSettings() const;
    void updateSelectionStatus();
    void saveScreenshotInteractively();
    void copyProperties();
    void showHelp();
    void showAbout();
    void chooseLanguage(const QString& language);
    QString selectionName(widgets::SpineSelection selection) const;
    /// Level -> file name of its scanned surface, for the properties panel.
    std::map<std::string, QString> scannedSurfaceSources() const;

    SpineDocument* m_document = nullptr;
    QString m_lastError;
    widgets::SpineView* m_view = nullptr;
    widgets::DimensionTable* m_dimensionTable = nullptr;
    widgets::PatientPanel* m_patientPanel = nullptr;
    QUndoView* m_undoView = nullptr;
    widgets::ModelTree* m_tree = nullptr;
    widgets::PropertiesPanel* m_properties = nullptr;
    // The docks (their objectNames key the saved layout).
    QDockWidget* m_modelDock = nullptr;
    QDockWidget* m_propertiesDock = nullptr;
    QDockWidget* m_patientDock = nullptr;
    QDockWidget* m_undoDock = nullptr;
    QDockWidget* m_dimensionDock = nullptr;
    QDockWidget* m_caseDock = nullptr;
    QDockWidget* m_resultsDock = nullptr;
    QLabel* m_selectionLabel = nullptr;
    QLabel* m_hoverLabel = nullptr;

    QAction* m_newAction = nullptr;
    QAction* m_openAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    QAction* m_screenshotAction = nullptr;
    QAction* m_quitAction = nullptr;
    QAction* m_copyAction = nullptr;
    QAction* m_clearSelectionAction = nullptr;
    QAction* m_viewActions[5] = {};
    QAction* m_resetViewAction = nullptr;
    QAction* m_landmarksAction = nullptr;
    QAction* m_discsAction = nullptr;
    QAction* m_axesAction = nullptr;
    QAction* m_labelsAction = nullptr;
    QAction* m_helpAction = nullptr;
    QAction* m_aboutAction = nullptr;
    QAction* m_aboutQtAction = nullptr;
    QActionGroup* m_languageGroup = nullptr;
    widgets::CasePanel* m_casePanel = nullptr;
    SolveRunner* m_solveRunner = nullptr;
    Autosave* m_autosave = nullptr;
    RadiographTools* m_radiographTools = nullptr;
    QProgressBar* m_solveProgress = nullptr;
    QToolButton* m_cancelSolveButton = nullptr;
    QAction* m_solveAction = nullptr;
    QAction* m_materialParametersAction = nullptr;
    QAction* m_cancelSolveAction = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_analysisMenu = nullptr;
    std::shared_ptr<const engine::CaseOutcome> m_lastOutcome;
    std::shared_ptr<const engine::SpineCase> m_lastSolvedCase;
    int m_dragGesture = 0;
    int m_pickingLoadRow = -1; ///< Loads > Pick Point: the force row waiting for a click
    widgets::ResultsPanel* m_resultsPanel = nullptr;
    int m_resultsFrame = 0;
    double m_resultsScale = 1.0;
    bool m_resultsGhost = true;
    bool m_resultsColour = false;
    std::vector<int> m_glyphLoads; ///< load row of each load glyph in the view ///< counts
                                   ///< load-arrow drags, so each drag is one undo step

    QMenu* m_viewMenu = nullptr;
    QMenu* m_fileMenu = nullptr;
    QMenu* m_panelsMenu = nullptr;
    QAction* m_importSeparator = nullptr;
};

} // namespace spine::app
