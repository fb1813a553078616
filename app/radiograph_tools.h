// The radiograph and scanned-vertebra tools of the workstation: the Radiographs dock and the
// File menu's import actions (Load AP / Lateral Radiograph…, Import Scanned Vertebra…).
#pragma once

#include "engine/project/surface_export.h"

#include <QObject>
#include <QString>

class QAction;
class QDockWidget;

namespace spine::widgets {
class RadiographPanel;
}

namespace spine::app {

class MainWindow;

/// Adds its dock and actions to `window` (owned by it). One line in MainWindow's constructor:
/// `new RadiographTools(this);`.
class RadiographTools : public QObject {
    Q_OBJECT
public:
    explicit RadiographTools(MainWindow* window);

    widgets::RadiographPanel* panel() const { return m_panel; }
    QDockWidget* dock() const { return m_dock; }
    QAction* loadApAction() const { return m_loadAp; }
    QAction* loadLateralAction() const { return m_loadLateral; }
    QAction* importScanAction() const { return m_importScan; }
    QAction* useTemplateSurfaceAction() const { return m_useTemplate; }
    QAction* exportSurfacesAction() const { return m_exportSurfaces; }

    /// Opens the scanned-vertebra import dialog (File ▸ Import Scanned Vertebra…).
    void importScannedVertebra();
    /// File ▸ Use Template Surface: the selected level goes back to its template mesh (one
    /// undoable edit). Returns false, with a message in the status bar, if the selection is not a
    /// level with a scanned surface.
    bool useTemplateSurfaceForSelection();
    /// File ▸ Export Surfaces…: asks for a folder and writes every level's surface (the scan where
    /// there is one) and every disc as STL, world frame, mm (engine exportSpineSurfaces); asks
    /// before replacing files and before writing the template for a scan that cannot be read.
    void exportSurfacesInteractively();
    /// The export without questions; false with *message (translated) if nothing was written.
    /// *problem says why, for the questions.
    bool exportSurfacesTo(const QString& folder, bool replace, bool templateIfScanMissing,
                          QString* message,
                          engine::SurfaceExportResult::Problem* problem = nullptr);
    /// Shows and raises the Radiographs dock.
    void showPanel();

private:
    MainWindow* m_window;
    widgets::RadiographPanel* m_panel = nullptr;
    QDockWidget* m_dock = nullptr;
    QAction* m_loadAp = nullptr;
    QAction* m_loadLateral = nullptr;
    QAction* m_importScan = nullptr;
    QAction* m_useTemplate = nullptr;
    QAction* m_exportSurfaces = nullptr;

    void updateUseTemplateAction();
};

} // namespace spine::app
