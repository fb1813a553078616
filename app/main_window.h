// The SpineLab workstation window: 3D view, model tree and properties docks, menus, status bar.
#pragma once

#include "app/spine_loading.h"
#include "engine/anatomy/spine_anatomy.h"
#include "widgets/spine_view.h"

#include <QMainWindow>
#include <QString>

class QAction;
class QActionGroup;
class QCloseEvent;
class QLabel;
class QMenu;
class QUndoView;

namespace spine::widgets {
class DimensionTable;
class ModelTree;
class PatientPanel;
class PropertiesPanel;
} // namespace spine::widgets

namespace spine::app {

class SpineDocument;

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

    /// File > Open without the file dialog: false (and an error message) if it cannot be opened;
    /// the current document and the file on disk are then unchanged.
    bool openFile(const QString& path);
    /// File > Save As without the file dialog.
    bool saveFileAs(const QString& path);
    /// Asks whether to save unsaved changes. True if it is fine to go on (saved or discarded).
    bool maybeSave();
    /// The last error shown in a message box (empty if none yet).
    QString lastError() const { return m_lastError; }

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
    void saveSettings() const;
    void updateSelectionStatus();
    void saveScreenshotInteractively();
    void copyProperties();
    void showHelp();
    void showAbout();
    void chooseLanguage(const QString& language);
    QString selectionName(widgets::SpineSelection selection) const;

    SpineDocument* m_document = nullptr;
    QString m_lastError;
    widgets::SpineView* m_view = nullptr;
    widgets::DimensionTable* m_dimensionTable = nullptr;
    widgets::PatientPanel* m_patientPanel = nullptr;
    QUndoView* m_undoView = nullptr;
    widgets::ModelTree* m_tree = nullptr;
    widgets::PropertiesPanel* m_properties = nullptr;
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
    QMenu* m_viewMenu = nullptr;
    QMenu* m_fileMenu = nullptr;
    QMenu* m_panelsMenu = nullptr;
    QAction* m_importSeparator = nullptr;
};

} // namespace spine::app
