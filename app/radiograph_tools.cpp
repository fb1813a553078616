#include "app/radiograph_tools.h"

#include "app/main_window.h"
#include "app/spine_document.h"
#include "engine/project/surface_export.h"
#include "widgets/radiograph_panel.h"
#include "widgets/scan_import_dialog.h"
#include "widgets/spine_view.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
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
    m_exportSurfaces = new QAction(tr("Export Surfaces…"), this);
    m_exportSurfaces->setObjectName(QStringLiteral("exportSurfacesAction"));
    m_exportSurfaces->setStatusTip(
        tr("Write the patient's vertebrae (scans included) and discs as STL files in millimetres, "
           "for solid meshing or CAD"));
    connect(m_exportSurfaces, &QAction::triggered, this,
            &RadiographTools::exportSurfacesInteractively);

    if (QMenu* file = window->fileMenu()) {
        QAction* before = window->importInsertionPoint();
        file->insertAction(before, m_loadAp);
        file->insertAction(before, m_loadLateral);
        file->insertAction(before, m_importScan);
        file->insertAction(before, m_useTemplate);
        file->insertAction(before, m_exportSurfaces);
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

bool RadiographTools::exportSurfacesTo(const QString& folder, bool replace,
                                       bool templateIfScanMissing, QString* message,
                                       engine::SurfaceExportResult::Problem* problem) {
    engine::SurfaceExportOptions options;
    options.overwrite = replace;
    options.templateIfScanMissing = templateIfScanMissing;
    const QString file = m_window->document()->filePath();
    const QString base = file.isEmpty() ? QString() : QFileInfo(file).absolutePath();
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const engine::SurfaceExportResult r = engine::exportSpineSurfaces(
        m_window->document()->project(), base.toStdString(), folder.toStdString(), options);
    QApplication::restoreOverrideCursor();
    using Problem = engine::SurfaceExportResult::Problem;
    if (problem != nullptr)
        *problem = r.problem;
    if (!r.ok) {
        const QString subject = QDir::toNativeSeparators(QString::fromStdString(r.subject));
        const QString detail = QString::fromStdString(r.message);
        QString text;
        switch (r.problem) {
        case Problem::FileExists:
            text = tr("%1 already exists.").arg(subject);
            break;
        case Problem::ScanUnreadable:
            text = tr("the scanned surface of %1 cannot be read (%2).").arg(subject, detail);
            break;
        case Problem::WriteFailed:
            text = tr("%1 cannot be written (%2).").arg(subject, detail);
            break;
        default:
            text = detail;
            break;
        }
        if (message != nullptr)
            *message = tr("Nothing was written: %1").arg(text);
        return false;
    }
    int scans = 0;
    for (const engine::ExportedSurface& f : r.files)
        scans += f.source == "scan" ? 1 : 0;
    if (message != nullptr)
        *message = tr("Wrote %n surface file(s) to %1 (%2 from scans; surfaces.json lists them).",
                      nullptr, static_cast<int>(r.files.size()))
                       .arg(QDir::toNativeSeparators(folder))
                       .arg(scans);
    return true;
}

void RadiographTools::exportSurfacesInteractively() {
    const QString folder = QFileDialog::getExistingDirectory(
        m_window, tr("Export Surfaces to Folder"),
        QSettings().value(QStringLiteral("surfaces/lastDir")).toString());
    if (folder.isEmpty())
        return;
    QSettings().setValue(QStringLiteral("surfaces/lastDir"), folder);
    bool replace = false;
    bool useTemplate = false;
    for (;;) {
        QString message;
        using Problem = engine::SurfaceExportResult::Problem;
        Problem problem = Problem::None;
        if (exportSurfacesTo(folder, replace, useTemplate, &message, &problem)) {
            m_window->statusBar()->showMessage(message, 10000);
            return;
        }
        // What can be asked: replace existing files, or write the template for a lost scan.
        const bool exists = problem == Problem::FileExists;
        const bool scanLost = problem == Problem::ScanUnreadable;
        QMessageBox box(QMessageBox::Warning, tr("Export Surfaces"), message, QMessageBox::Cancel,
                        m_window);
        box.setObjectName(QStringLiteral("exportSurfacesBox"));
        QPushButton* retry = nullptr;
        if (exists && !replace)
            retry = box.addButton(tr("Replace Files"), QMessageBox::AcceptRole);
        else if (scanLost && !useTemplate)
            retry = box.addButton(tr("Write the Template Instead"), QMessageBox::AcceptRole);
        box.exec();
        if (retry == nullptr || box.clickedButton() != retry)
            return;
        replace = replace || exists;
        useTemplate = useTemplate || scanLost;
    }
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
