#include "app/radiograph_tools.h"

#include "app/main_window.h"
#include "app/spine_document.h"
#include "widgets/radiograph_panel.h"
#include "widgets/scan_import_dialog.h"
#include "widgets/spine_view.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QStatusBar>

namespace spine::app {

RadiographTools::RadiographTools(MainWindow* window) : QObject(window), m_window(window) {
    setObjectName(QStringLiteral("radiographTools"));
    m_panel = new widgets::RadiographPanel(window->document());
    m_panel->setObjectName(QStringLiteral("radiographPanel"));
    m_dock = new QDockWidget(tr("Radiographs"), window);
    m_dock->setObjectName(QStringLiteral("radiographDock"));
    m_dock->setWidget(m_panel);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);
    // Reading films needs room: the dock starts hidden and floats large when first shown.
    m_dock->setFloating(true);
    m_dock->resize(1400, 860);
    m_dock->hide();
    if (QMenu* panels = window->panelsMenu())
        panels->addAction(m_dock->toggleViewAction());

    connect(window->document(), &SpineDocument::specChanged, m_panel,
            &widgets::RadiographPanel::refresh);

    m_loadAp = new QAction(tr("Load AP Radiograph…"), this);
    m_loadAp->setObjectName(QStringLiteral("loadApRadiographAction"));
    m_loadAp->setStatusTip(tr("Load a coronal (AP or PA) radiograph: PNG, JPEG, TIFF or DICOM"));
    connect(m_loadAp, &QAction::triggered, this, [this] {
        showPanel();
        m_panel->loadInteractively(widgets::RadiographPanel::Side::Coronal);
    });
    m_loadLateral = new QAction(tr("Load Lateral Radiograph…"), this);
    m_loadLateral->setObjectName(QStringLiteral("loadLateralRadiographAction"));
    m_loadLateral->setStatusTip(tr("Load a sagittal (lateral) radiograph"));
    connect(m_loadLateral, &QAction::triggered, this, [this] {
        showPanel();
        m_panel->loadInteractively(widgets::RadiographPanel::Side::Sagittal);
    });
    m_importScan = new QAction(tr("Import Scanned Vertebra…"), this);
    m_importScan->setObjectName(QStringLiteral("importScannedVertebraAction"));
    m_importScan->setStatusTip(tr("Register a scanned vertebra surface (STL, OBJ, PLY, OFF, …) "
                                  "onto a level and take its landmarks"));
    connect(m_importScan, &QAction::triggered, this, &RadiographTools::importScannedVertebra);
    m_useTemplate = new QAction(tr("Use Template Surface"), this);
    m_useTemplate->setObjectName(QStringLiteral("useTemplateSurfaceAction"));
    m_useTemplate->setStatusTip(
        tr("Draw the selected level with its template mesh again instead of its scanned surface"));
    connect(m_useTemplate, &QAction::triggered, this, [this] { useTemplateSurfaceForSelection(); });

    if (QMenu* file = window->fileMenu()) {
        QAction* before = window->importInsertionPoint();
        file->insertAction(before, m_loadAp);
        file->insertAction(before, m_loadLateral);
        file->insertAction(before, m_importScan);
        file->insertAction(before, m_useTemplate);
        connect(file, &QMenu::aboutToShow, this, &RadiographTools::updateUseTemplateAction);
    }
    connect(window, &MainWindow::selectionChanged, this, &RadiographTools::updateUseTemplateAction);
    connect(window->document(), &SpineDocument::surfacesChanged, this,
            &RadiographTools::updateUseTemplateAction);
    updateUseTemplateAction();
}

void RadiographTools::updateUseTemplateAction() {
    const widgets::SpineSelection s = m_window->view()->selection();
    const engine::SpineAnatomy& spine = m_window->document()->anatomy();
    const engine::ScannedSurfaceRef* ref = nullptr;
    if (s.kind == widgets::SpineSelection::Kind::Level && s.index >= 0 &&
        s.index < static_cast<int>(spine.vertebrae.size()))
        ref = engine::findScannedSurface(m_window->document()->project(),
                                         spine.vertebrae[static_cast<std::size_t>(s.index)].name);
    m_useTemplate->setEnabled(ref != nullptr);
    m_useTemplate->setText(
        ref != nullptr ? tr("Use Template Surface for %1").arg(QString::fromStdString(ref->level))
                       : tr("Use Template Surface"));
}

bool RadiographTools::useTemplateSurfaceForSelection() {
    updateUseTemplateAction();
    const widgets::SpineSelection s = m_window->view()->selection();
    const engine::SpineAnatomy& spine = m_window->document()->anatomy();
    if (s.kind != widgets::SpineSelection::Kind::Level || s.index < 0 ||
        s.index >= static_cast<int>(spine.vertebrae.size())) {
        m_window->statusBar()->showMessage(tr("Select a level drawn with a scanned surface first."),
                                           6000);
        return false;
    }
    const QString level =
        QString::fromStdString(spine.vertebrae[static_cast<std::size_t>(s.index)].name);
    QString error;
    if (!m_window->document()->removeScannedSurface(level, &error)) {
        m_window->statusBar()->showMessage(error, 6000);
        return false;
    }
    m_window->statusBar()->showMessage(
        tr("%1 is drawn with its template surface again (Edit ▸ Undo brings the scan back).")
            .arg(level),
        6000);
    updateUseTemplateAction();
    return true;
}

void RadiographTools::showPanel() {
    m_dock->show();
    m_dock->raise();
}

void RadiographTools::importScannedVertebra() {
    widgets::ScanImportDialog dialog(m_window->document(), m_window);
    dialog.exec();
}

} // namespace spine::app
