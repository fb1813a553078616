#include "app/main_window.h"

#include "app/autosave.h"
#include "app/radiograph_tools.h"
#include "app/solve_runner.h"
#include "widgets/radiograph_panel.h"

#include "app/language.h"
#include "app/spine_document.h"
#include "widgets/dimension_table.h"
#include "widgets/model_tree.h"
#include "widgets/patient_panel.h"
#include "widgets/properties_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#ifndef SPINELAB_VERSION
#define SPINELAB_VERSION "0.0.0"
#endif

namespace spine::app {

using widgets::SpineSelection;
using widgets::StandardView;

namespace {

constexpr const char* kGeometryKey = "mainWindow/geometry";
constexpr const char* kStateKey = "mainWindow/state";
constexpr const char* kLandmarksKey = "view/showLandmarks";
constexpr const char* kDiscsKey = "view/showDiscs";
constexpr const char* kAxesKey = "view/showOrientationAxes";
constexpr const char* kLabelsKey = "view/showLevelLabels";
constexpr int kStateVersion = 1;

} // namespace

MainWindow::MainWindow(const LoadedSpine& loaded, QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("SpineLabMainWindow"));
    m_document = new SpineDocument(loaded.project, loaded.anatomy, loaded.filePath,
                                   loaded.convertedFrom, this);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    m_view = new widgets::SpineView(this);
    m_view->setObjectName(QStringLiteral("spineView"));
    setCentralWidget(m_view);

    createDocks();
    createDocumentActions();
    createActions();
    createCaseTools();
    createResultsTools();
    createMenus();
    // Radiographs and scanned vertebrae: their dock and File-menu imports.
    m_radiographTools = new RadiographTools(this);
    // The radiograph study and the side-bending angles are saved with the project (outside the
    // undo stack: a change marks the project modified).
    connect(m_radiographTools->panel(), &widgets::RadiographPanel::studyChanged, this,
            [this] { m_document->setRadiographs(m_radiographTools->panel()->study()); });
    connect(m_patientPanel, &widgets::PatientPanel::bendingChanged, this,
            [this] { m_document->setBending(m_patientPanel->bendingCobbs()); });
    connect(m_document, &SpineDocument::documentReplaced, this, &MainWindow::loadUntrackedState);
    loadUntrackedState();

    m_selectionLabel = new QLabel(this);
    m_selectionLabel->setObjectName(QStringLiteral("selectionLabel"));
    m_hoverLabel = new QLabel(this);
    statusBar()->addWidget(m_hoverLabel, 1);
    statusBar()->addPermanentWidget(m_selectionLabel);

    const engine::SpineAnatomy& spine = m_document->anatomy();
    m_view->setLevelSurfaces(m_document->levelSurfaces());
    m_view->setSpine(spine);
    m_tree->setSpine(spine);
    m_properties->setSpine(spine);
    m_properties->setScannedSurfaces(scannedSurfaceSources());
    // Scanned surfaces are drawn as soon as they change (before the spine is rebuilt when both do).
    connect(m_document, &SpineDocument::surfacesChanged, this, [this] {
        m_view->setLevelSurfaces(m_document->levelSurfaces());
        const SpineSelection selection = m_properties->selection();
        m_properties->setScannedSurfaces(scannedSurfaceSources());
        m_properties->setSelection(selection);
    });
    connect(m_document, &SpineDocument::specChanged, this, &MainWindow::onSpecChanged);
    connect(m_document, &SpineDocument::titleChanged, this, &MainWindow::updateTitle);
    connect(m_document, &SpineDocument::casesChanged, this, &MainWindow::onCasesChanged);
    connect(m_document, &SpineDocument::activeCaseChanged, this, &MainWindow::onCasesChanged);
    connect(m_document, &SpineDocument::editRefused, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    updateTitle();

    connect(m_view, &widgets::SpineView::picked, this, &MainWindow::select);
    connect(m_tree, &widgets::ModelTree::selectionChanged, this, &MainWindow::select);
    connect(m_view, &widgets::SpineView::hoveredOver, this, [this](SpineSelection s) {
        m_hoverLabel->setText(
            s.kind == SpineSelection::Kind::None
                ? tr("Left drag: rotate · Shift+left or middle drag: pan · Wheel or "
                     "right drag: zoom · Click: select")
                : tr("Under the cursor: %1 (click to select)").arg(selectionName(s)));
    });
    m_hoverLabel->setText(tr("Left drag: rotate · Shift+left or middle drag: pan · "
                             "Wheel or right drag: zoom · Click: select"));
    updateSelectionStatus();
    onCasesChanged();
    if (!loaded.notice.isEmpty())
        statusBar()->showMessage(loaded.notice, 15000);
    resize(1400, 900);
}

MainWindow::~MainWindow() = default;

void MainWindow::loadUntrackedState() {
    const engine::Project& p = m_document->project();
    {
        const QSignalBlocker block(m_patientPanel);
        m_patientPanel->setBendingCobbs(p.bending);
    }
    const QSignalBlocker block(m_radiographTools->panel());
    if (!m_radiographTools->panel()->setStudy(p.radiographs))
        statusBar()->showMessage(tr("Some radiographs of the project could not be loaded (see the "
                                    "Radiographs panel); their marks are kept."),
                                 10000);
}

void MainWindow::createDocks() {
    m_tree = new widgets::ModelTree(this);
    m_tree->setObjectName(QStringLiteral("modelTree"));
    m_modelDock = new QDockWidget(tr("Model"), this);
    m_modelDock->setObjectName(QStringLiteral("modelDock"));
    m_modelDock->setWidget(m_tree);
    addDockWidget(Qt::LeftDockWidgetArea, m_modelDock);

    m_properties = new widgets::PropertiesPanel(this);
    m_properties->setObjectName(QStringLiteral("propertiesPanel"));
    m_propertiesDock = new QDockWidget(tr("Properties"), this);
    m_propertiesDock->setObjectName(QStringLiteral("propertiesDock"));
    m_propertiesDock->setWidget(m_properties);
    addDockWidget(Qt::RightDockWidgetArea, m_propertiesDock);

    m_patientPanel = new widgets::PatientPanel(m_document, this);
    m_patientPanel->setObjectName(QStringLiteral("patientPanel"));
    m_patientDock = new QDockWidget(tr("Patient"), this);
    m_patientDock->setObjectName(QStringLiteral("patientDock"));
    m_patientDock->setWidget(m_patientPanel);
    addDockWidget(Qt::RightDockWidgetArea, m_patientDock);
    tabifyDockWidget(m_propertiesDock, m_patientDock);

    m_undoView = new QUndoView(m_document->undoStack(), this);
    m_undoView->setObjectName(QStringLiteral("undoView"));
    m_undoView->setEmptyLabel(tr("<opened spine>"));
    m_undoDock = new QDockWidget(tr("Undo History"), this);
    m_undoDock->setObjectName(QStringLiteral("undoDock"));
    m_undoDock->setWidget(m_undoView);
    addDockWidget(Qt::RightDockWidgetArea, m_undoDock);
    tabifyDockWidget(m_patientDock, m_undoDock);
    m_propertiesDock->raise();

    m_dimensionTable = new widgets::DimensionTable(m_document, this);
    m_dimensionTable->setObjectName(QStringLiteral("dimensionTable"));
    m_dimensionDock = new QDockWidget(tr("Dimensions (mm, degrees)"), this);
    m_dimensionDock->setObjectName(QStringLiteral("dimensionDock"));
    m_dimensionDock->setWidget(m_dimensionTable);
    addDockWidget(Qt::BottomDockWidgetArea, m_dimensionDock);
    m_dimensionDock->hide(); // View > Panels shows it; it needs the width of the window
    resizeDocks({m_modelDock, m_propertiesDock}, {250, 400}, Qt::Horizontal);
}

void MainWindow::createDocumentActions() {
    m_newAction = new QAction(tr("&New"), this);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setStatusTip(
        tr("Start a new project on the default spine template with the example load cases"));
    connect(m_newAction, &QAction::triggered, this, &MainWindow::newDocument);

    m_openAction = new QAction(tr("&Open…"), this);
    m_openAction->setShortcut(QKeySequence::Open);
    m_openAction->setStatusTip(tr("Open a SpineLab project (or an older spine file)"));
    connect(m_openAction, &QAction::triggered, this, &MainWindow::openInteractively);

    m_saveAction = new QAction(tr("&Save"), this);
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAction->setStatusTip(tr("Save the project to its file"));
    connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);

    m_saveAsAction = new QAction(tr("Save &As…"), this);
    m_saveAsAction->setShortcut(QKeySequence::SaveAs);
    m_saveAsAction->setStatusTip(tr("Save the project to a new file"));
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveAsInteractively);

    m_undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcut(QKeySequence::Redo);
}

void MainWindow::onSpecChanged() {
    const SpineSelection selection = m_view->selection();
    const engine::SpineAnatomy& spine = m_document->anatomy();
    m_view->setSpine(spine, true);
    m_tree->setSpine(spine);
    m_properties->setSpine(spine);
    m_dimensionTable->refresh();
    m_patientPanel->refresh();
    select(selection);
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — SpineLab").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
    m_saveAction->setEnabled(true);
}

void MainWindow::showError(const QString& title, const QString& message) {
    m_lastError = message;
    statusBar()->showMessage(message, 10000);
    auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("errorBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

bool MainWindow::maybeSave() {
    if (!m_document->isModified())
        return true;
    QMessageBox box(
        QMessageBox::Warning, tr("Unsaved Changes"),
        tr("The project \"%1\" has unsaved changes. Save them?").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

void MainWindow::newDocument() {
    if (!maybeSave())
        return;
    QString error;
    if (!m_document->newFromTemplate(&error))
        showError(tr("New Project"), error);
}

static QString lastSpineDirectory() {
    QString dir = QSettings().value(QStringLiteral("document/lastDir")).toString();
    if (dir.isEmpty())
        dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return dir;
}

void MainWindow::openInteractively() {
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Project"), lastSpineDirectory(),
        tr("SpineLab projects (*.spinelab);;Older spine files (*.json);;All files (*)"));
    if (!path.isEmpty())
        openFile(path);
}

std::map<std::string, QString> MainWindow::scannedSurfaceSources() const {
    std::map<std::string, QString> out;
    const auto drawn = m_document->levelSurfaces();
    for (const engine::ScannedSurfaceRef& ref : m_document->project().scannedSurfaces) {
        const QString file = QFileInfo(QString::fromStdString(ref.file.string())).fileName();
        out[ref.level] =
            drawn.count(ref.level) != 0
                ? file
                : tr("%1 (not shown: the file is missing or changed; the template is drawn)")
                      .arg(file);
    }
    return out;
}

void MainWindow::showSurfaceProblems() {
    const QStringList problems = m_document->surfaceProblems();
    if (problems.isEmpty())
        return;
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Scanned Surfaces Not Shown"),
                                problems.join(QStringLiteral("\n\n")), QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("surfaceProblemsBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

bool MainWindow::openFile(const QString& path) {
    QString error;
    QString notice;
    if (!m_document->open(path, &error, &notice)) {
        showError(tr("Cannot Open Project"), error);
        return false;
    }
    QSettings().setValue(QStringLiteral("document/lastDir"), QFileInfo(path).absolutePath());
    addRecentFile(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(notice.isEmpty() ? tr("Opened %1").arg(QDir::toNativeSeparators(path))
                                              : notice,
                             notice.isEmpty() ? 5000 : 15000);
    showSurfaceProblems();
    return true;
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty())
        return saveAsInteractively();
    QString error;
    if (!m_document->save(&error)) {
        showError(tr("Project Not Saved"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(m_document->filePath())),
                             5000);
    return true;
}

bool MainWindow::saveAsInteractively() {
    const QString suggested =
        m_document->suggestedPath().isEmpty()
            ? QDir(lastSpineDirectory()).filePath(tr("patient") + QStringLiteral(".spinelab"))
            : m_document->suggestedPath();
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), suggested,
                                                tr("SpineLab projects (*.spinelab)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QLatin1String(".spinelab"), Qt::CaseInsensitive) &&
        !path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive))
        path += QStringLiteral(".spinelab");
    return saveFileAs(path);
}

bool MainWindow::saveFileAs(const QString& path) {
    QString error;
    if (!m_document->saveAs(path, &error)) {
        showError(tr("Project Not Saved"), error);
        return false;
    }
    QSettings().setValue(QStringLiteral("document/lastDir"), QFileInfo(path).absolutePath());
    addRecentFile(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

void MainWindow::createActions() {
    m_screenshotAction = new QAction(tr("Save &Screenshot…"), this);
    m_screenshotAction->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
    m_screenshotAction->setStatusTip(tr("Save the 3D view as a PNG image"));
    connect(m_screenshotAction, &QAction::triggered, this,
            &MainWindow::saveScreenshotInteractively);

    m_quitAction = new QAction(tr("&Quit"), this);
    m_quitAction->setShortcut(QKeySequence::Quit);
    m_quitAction->setMenuRole(QAction::QuitRole);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);

    m_copyAction = new QAction(tr("&Copy Properties"), this);
    m_copyAction->setShortcut(QKeySequence::Copy);
    m_copyAction->setStatusTip(
        tr("Copy the selected level's dimensions and landmarks to the clipboard"));
    connect(m_copyAction, &QAction::triggered, this, &MainWindow::copyProperties);

    m_clearSelectionAction = new QAction(tr("C&lear Selection"), this);
    m_clearSelectionAction->setShortcut(QKeySequence(Qt::Key_Escape));
    connect(m_clearSelectionAction, &QAction::triggered, this,
            [this] { select(SpineSelection::none()); });

    const struct {
        StandardView view;
        const char* text;
        const char* tip;
    } kViews[5] = {
        {StandardView::Anterior, QT_TR_NOOP("&Anterior"),
         QT_TR_NOOP("Look at the front of the patient")},
        {StandardView::Posterior, QT_TR_NOOP("&Posterior"),
         QT_TR_NOOP("Look at the back of the patient")},
        {StandardView::Left, QT_TR_NOOP("&Left Lateral"),
         QT_TR_NOOP("Look at the patient's left side")},
        {StandardView::Right, QT_TR_NOOP("&Right Lateral"),
         QT_TR_NOOP("Look at the patient's right side")},
        {StandardView::Superior, QT_TR_NOOP("&Superior"),
         QT_TR_NOOP("Look down the spine from above")},
    };
    for (int i = 0; i < 5; ++i) {
        auto* a = new QAction(tr(kViews[i].text), this);
        a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
        a->setStatusTip(tr(kViews[i].tip));
        const StandardView v = kViews[i].view;
        connect(a, &QAction::triggered, this, [this, v] { m_view->setStandardView(v); });
        m_viewActions[i] = a;
    }
    m_resetViewAction = new QAction(tr("Reset &View"), this);
    m_resetViewAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    m_resetViewAction->setStatusTip(tr("Fit the whole spine in the view"));
    connect(m_resetViewAction, &QAction::triggered, m_view, &widgets::SpineView::resetView);

    m_landmarksAction = new QAction(tr("Show &Landmarks A–E"), this);
    m_landmarksAction->setCheckable(true);
    m_landmarksAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    m_landmarksAction->setStatusTip(
        tr("Show the landmark points A–E of every vertebra, with a colour key"));
    connect(m_landmarksAction, &QAction::toggled, m_view, &widgets::SpineView::setLandmarksVisible);

    m_discsAction = new QAction(tr("Show &Discs"), this);
    m_discsAction->setCheckable(true);
    m_discsAction->setChecked(true);
    m_discsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    connect(m_discsAction, &QAction::toggled, m_view, &widgets::SpineView::setDiscsVisible);

    m_axesAction = new QAction(tr("Show &Orientation Axes"), this);
    m_axesAction->setCheckable(true);
    m_axesAction->setChecked(true);
    connect(m_axesAction, &QAction::toggled, m_view,
            &widgets::SpineView::setOrientationAxesVisible);

    m_labelsAction = new QAction(tr("Show Level &Names"), this);
    m_labelsAction->setCheckable(true);
    m_labelsAction->setChecked(true);
    m_labelsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
    m_labelsAction->setStatusTip(tr("Label every level (C1–L5, sacrum) beside the spine"));
    connect(m_labelsAction, &QAction::toggled, m_view, &widgets::SpineView::setLevelLabelsVisible);

    m_helpAction = new QAction(tr("SpineLab &Help"), this);
    m_helpAction->setShortcut(QKeySequence::HelpContents);
    connect(m_helpAction, &QAction::triggered, this, &MainWindow::showHelp);
    m_aboutAction = new QAction(tr("&About SpineLab"), this);
    m_aboutAction->setMenuRole(QAction::AboutRole);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
    m_aboutQtAction = new QAction(tr("About &Qt"), this);
    m_aboutQtAction->setMenuRole(QAction::AboutQtRole);
    connect(m_aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    m_fileMenu = file;
    file->addAction(m_newAction);
    file->addAction(m_openAction);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addSeparator();
    m_importSeparator = file->addSeparator();
    file->addAction(m_screenshotAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    edit->addAction(m_copyAction);
    edit->addAction(m_clearSelectionAction);
    edit->addSeparator();
    addSnapshotActions(edit);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    for (QAction* a : m_viewActions)
        m_viewMenu->addAction(a);
    m_viewMenu->addAction(m_resetViewAction);
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(m_landmarksAction);
    m_viewMenu->addAction(m_discsAction);
    m_viewMenu->addAction(m_labelsAction);
    m_viewMenu->addAction(m_axesAction);
    m_viewMenu->addSeparator();
    QMenu* panels = m_viewMenu->addMenu(tr("&Panels"));
    m_panelsMenu = panels;
    for (QDockWidget* dock : {m_modelDock, m_propertiesDock, m_patientDock, m_undoDock,
                              m_dimensionDock, m_caseDock, m_resultsDock})
        panels->addAction(dock->toggleViewAction());

    QMenu* language = m_viewMenu->addMenu(tr("&Language"));
    m_languageGroup = new QActionGroup(this);
    m_languageGroup->setExclusive(true);
    const QString current = languageOverride();
    auto* system = language->addAction(tr("System Default"));
    system->setCheckable(true);
    system->setChecked(current.isEmpty());
    system->setData(QString());
    m_languageGroup->addAction(system);
    language->addSeparator();
    for (const QString& lang : availableLanguages()) {
        QAction* a = language->addAction(languageDisplayName(lang));
        a->setCheckable(true);
        a->setChecked(current == lang);
        a->setData(lang);
        m_languageGroup->addAction(a);
    }
    connect(m_languageGroup, &QActionGroup::triggered, this,
            [this](QAction* a) { chooseLanguage(a->data().toString()); });

    createCaseMenus();

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_helpAction);
    help->addSeparator();
    help->addAction(m_aboutAction);
    help->addAction(m_aboutQtAction);

    QToolBar* bar = addToolBar(tr("Views"));
    bar->setObjectName(QStringLiteral("viewToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    for (QAction* a : m_viewActions)
        bar->addAction(a);
    bar->addAction(m_resetViewAction);
    bar->addSeparator();
    bar->addAction(m_landmarksAction);
    bar->addAction(m_discsAction);
    bar->addAction(m_labelsAction);
}

QString MainWindow::selectionName(SpineSelection s) const {
    const engine::SpineAnatomy& spine = m_view->spine();
    if (s.kind == SpineSelection::Kind::Level && s.index >= 0 &&
        s.index < static_cast<int>(spine.vertebrae.size())) {
        const engine::Vertebra& v = spine.vertebrae[static_cast<std::size_t>(s.index)];
        if (v.region == engine::Region::Sacrum)
            return tr("Sacrum");
        if (v.region == engine::Region::Pelvis)
            return tr("Pelvis");
        return tr("%1 (%2)").arg(QString::fromStdString(v.name),
                                 widgets::ModelTree::regionTitle(v.region));
    }
    if (s.kind == SpineSelection::Kind::Disc && s.index >= 0 &&
        s.index < static_cast<int>(spine.discs.size())) {
        const engine::Disc& d = spine.discs[static_cast<std::size_t>(s.index)];
        return d.isJoint ? tr("Joint %1").arg(QString::fromStdString(d.name))
                         : tr("Disc %1").arg(QString::fromStdString(d.name));
    }
    return {};
}

void MainWindow::select(SpineSelection selection) {
    m_view->setSelection(selection);
    if (selection.kind == SpineSelection::Kind::Level)
        m_dimensionTable->showLevel(selection.index);
    m_tree->setSelection(selection);
    m_properties->setSelection(selection);
    updateSelectionStatus();
    emit selectionChanged(selection);
}

void MainWindow::updateSelectionStatus() {
    const SpineSelection s = m_view->selection();
    const QString name = selectionName(s);
    m_selectionLabel->setText(name.isEmpty() ? tr("Nothing selected")
                                             : tr("Selected: %1").arg(name));
    m_copyAction->setEnabled(s.kind != SpineSelection::Kind::None);
    m_clearSelectionAction->setEnabled(s.kind != SpineSelection::Kind::None);
}

void MainWindow::saveScreenshotInteractively() {
    QSettings settings;
    QString dir = settings.value(QStringLiteral("screenshot/lastDir")).toString();
    if (dir.isEmpty())
        dir = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
    const QString suggested = QDir(dir).filePath(
        QStringLiteral("spinelab-%1.png")
            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
    QString path = QFileDialog::getSaveFileName(this, tr("Save Screenshot"), suggested,
                                                tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        path += QStringLiteral(".png");
    settings.setValue(QStringLiteral("screenshot/lastDir"), QFileInfo(path).absolutePath());
    QString error;
    if (!m_view->saveScreenshot(path, &error)) {
        QMessageBox::critical(this, tr("Screenshot Not Saved"), error);
        return;
    }
    statusBar()->showMessage(tr("Screenshot saved to %1").arg(QDir::toNativeSeparators(path)),
                             5000);
}

void MainWindow::copyProperties() {
    const QString text = m_properties->toPlainText();
    if (text.isEmpty())
        return;
    QApplication::clipboard()->setText(text);
    statusBar()->showMessage(
        tr("Properties of %1 copied to the clipboard").arg(selectionName(m_view->selection())),
        4000);
}

QString MainWindow::helpText() {
    return tr(
        "<h2>Finding your way in SpineLab</h2>"
        "<p>The 3D view shows the patient's spine from C1 to the pelvis. Bones are coloured by "
        "region: cervical <i>pale ivory</i>, thoracic <i>warm beige</i>, lumbar <i>sand</i>, "
        "sacrum and pelvis <i>ochre</i>; intervertebral discs are <i>light blue</i>; the "
        "selected structure is <i>orange</i>.</p>"
        "<h3>Moving the view</h3><ul>"
        "<li><b>Rotate</b>: drag with the left mouse button.</li>"
        "<li><b>Pan</b>: drag with the middle button, or Shift + left button.</li>"
        "<li><b>Zoom</b>: turn the mouse wheel, or drag with the right button.</li>"
        "<li><b>Standard views</b>: Ctrl+1 anterior, Ctrl+2 posterior, Ctrl+3 left lateral, "
        "Ctrl+4 right lateral, Ctrl+5 superior. Ctrl+0 fits the whole spine again.</li>"
        "</ul>"
        "<p>The small axes in the corner show the patient's directions: <b>A</b> anterior, "
        "<b>S</b> superior, <b>R</b> the patient's right.</p>"
        "<h3>Selecting a level</h3>"
        "<p>Click a vertebra, the sacrum, the pelvis or a disc in the 3D view, or choose it in "
        "the <b>Model</b> panel. The <b>Properties</b> panel then lists its dimensions (mm and "
        "degrees) and the world coordinates of its landmarks (mm). Edit ▸ Copy Properties "
        "(Ctrl+C) puts them on the clipboard; Esc clears the selection.</p>"
        "<h3>Landmarks</h3>"
        "<p>View ▸ Show Landmarks (Ctrl+L) marks on every vertebra: <b>A</b> the centre of "
        "the upper endplate (red), <b>B</b> the centre of the lower endplate (blue), <b>C</b> "
        "the left transverse process tip (green), <b>D</b> the right transverse process tip "
        "(magenta), <b>E</b> the spinous process tip (yellow).</p>"
        "<p>View ▸ Show Level Names (Ctrl+Shift+L) labels the levels beside the spine.</p>"
        "<h3>Coordinates</h3>"
        "<p>World coordinates follow the ISB convention: X anterior, Y superior, Z to the "
        "patient's right, origin at the centre of the hip axis (midway between the femoral "
        "heads). Lengths are shown in millimetres, angles in degrees.</p>"
        "<h3>Screenshots</h3>"
        "<p>File ▸ Save Screenshot (Ctrl+Shift+S) writes the 3D view as a PNG image. "
        "From a terminal: <tt>spinelab --screenshot spine.png --view left</tt>.</p>"
        "<h3>Projects</h3>"
        "<p>A project (<tt>.spinelab</tt>) holds the patient's spine, the load cases with "
        "their boundary conditions and loads, snapshots and references to offline results. "
        "File ▸ New starts from the default template with the example load cases; File ▸ Open "
        "Recent lists the last projects. Older spine files (<tt>.json</tt>) open as converted "
        "projects: saving asks for a new name, so the old file stays as it was. Every change "
        "can be undone (Edit ▸ Undo, Ctrl+Z; the Undo History panel lists them). Unsaved work "
        "is autosaved every few minutes; after a crash SpineLab offers to recover it at the "
        "next start.</p>"
        "<h3>Radiographs</h3>"
        "<p>File ▸ Load AP Radiograph / Load Lateral Radiograph opens the Radiographs panel "
        "(PNG, JPEG, TIFF or DICOM). A DICOM file carries its pixel size; otherwise choose "
        "Calibrate, "
        "type the marker's length and click both ends of the marker. Choose Mark endplates and "
        "click the two corners of each endplate in the order the panel asks; clicks snap to the "
        "nearest bone edge. The Cobb angles are drawn on the films and listed. Fit Spine fits "
        "the template to both films; Apply to Patient makes the fit the patient's spine (one "
        "undoable change).</p>"
        "<h3>Scanned vertebrae</h3>"
        "<p>File ▸ Import Scanned Vertebra reads a surface (STL, OBJ, PLY, OFF, …) for one "
        "level: Read shows the units found from its size and what was repaired, Register places "
        "it onto the template vertebra and lists the dimensions its landmarks give, Apply sets "
        "them and draws the scan instead of the template (its label reads \"(scan)\"). The "
        "project refers to the file: if it is moved or changed, opening the project says so and "
        "draws the template, keeping the reference. File ▸ Use Template Surface (level "
        "selected) goes back to the template mesh. File ▸ Export Surfaces writes every "
        "vertebra (scans included) and disc as STL files in millimetres, for solid meshing or "
        "CAD.</p>"
        "<h3>Load cases</h3>"
        "<p>The Load Cases panel lists the project's cases (New, Duplicate, Remove, and "
        "Examples: the chapter's 40 N push on T1, the prone press on T12 and the force sweep "
        "on T1). For the selected case:</p><ul>"
        "<li><b>Boundary Conditions</b>: one row per vertebra of the model, one column per "
        "degree of freedom (X, Y, Z in mm; RX, RY, RZ in degrees; world axes). Tick a cell to "
        "fix it, double-click it to prescribe a value. Presets: pelvis fixed (6 DOF), T1 held "
        "in the horizontal plane (prone), seated (pelvis on the seat; pelvic tilt free), free. "
        "Constraints are drawn on the vertebrae in the 3D view.</li>"
        "<li><b>Loads</b>: Add Force / Add Moment put a load on the selected vertebra; type "
        "its components (N, N m) in the table, choose the point (body centre or landmark "
        "A–E), or drag the tail of the selected force arrow in the 3D view. A follower load "
        "compresses the spine along its curve. Gravity is a check box.</li>"
        "<li><b>Checks</b>: what must be fixed before solving (an under-constrained spine with "
        "its free motion named, a contradictory constraint, an unknown level).</li></ul>"
        "<h3>Solving and results</h3>"
        "<p>Analysis ▸ Solve Load Case (F5) runs the solve in the background: the progress "
        "bar in the status bar shows the steps, Cancel Solve (Ctrl+.) stops it. The Results "
        "panel then shows the deformed spine over the initial one (magnification, ghost, "
        "colour by displacement), tables of the vertebrae's translations and rotations, disc "
        "forces and moments and the reactions, and plots of translation versus force and of "
        "the disc axial force per level; tables export as CSV, plots as PNG or SVG. From a "
        "terminal: <tt>spinelab-cli run PROJECT --case NAME</tt>.</p>"
        "<p>Analysis ▸ Material Parameters shows the disc and ligament stiffnesses and the "
        "model constants every solve of the project uses. They are saved with the project (with "
        "the data files they were read from), so its results can be reproduced; Use the Data "
        "Files' Values takes the current data files' values instead (one undoable change).</p>");
}

void MainWindow::showHelp() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("SpineLab Help"));
    auto* layout = new QVBoxLayout(&dialog);
    auto* browser = new QTextBrowser(&dialog);
    browser->setHtml(helpText());
    browser->setOpenExternalLinks(false);
    layout->addWidget(browser);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.resize(620, 640);
    dialog.exec();
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About SpineLab"),
        tr("<h3>SpineLab %1</h3>"
           "<p>A planning workstation for whole-spine biomechanics with a haptic interface, for "
           "spine surgeons, seating specialists and physiotherapy teachers.</p>"
           "<p><b>Default spine template</b>: a male subject of 1.78 m and 70 kg. Vertebral "
           "dimensions from Panjabi et al., <i>Spine</i> 1991 (thoracic), 1992 (lumbar) and "
           "1993 (articular facets), with published cervical, disc-height, segment-mass and "
           "sagittal-alignment data; every value and its citation is listed in the data files "
           "(resources/data/README.md).</p>"
           "<p>Built with Qt %2 and VTK %3.</p>"
           "<p><b>Not a medical device.</b> For planning, research and teaching.</p>")
            .arg(QStringLiteral(SPINELAB_VERSION), QString::fromLatin1(qVersion()),
                 QStringLiteral(SPINELAB_VTK_VERSION)));
}

void MainWindow::chooseLanguage(const QString& language) {
    if (language == languageOverride())
        return;
    setLanguageOverride(language);
    QMessageBox::information(this, tr("Language"),
                             tr("The new language will be used the next time SpineLab starts."));
}

void MainWindow::setLandmarksShown(bool shown) {
    m_landmarksAction->setChecked(shown);
}

void MainWindow::restoreSettings() {
    QSettings settings;
    restoreGeometry(settings.value(QLatin1String(kGeometryKey)).toByteArray());
    restoreState(settings.value(QLatin1String(kStateKey)).toByteArray(), kStateVersion);
    m_landmarksAction->setChecked(settings.value(QLatin1String(kLandmarksKey), false).toBool());
    m_discsAction->setChecked(settings.value(QLatin1String(kDiscsKey), true).toBool());
    m_axesAction->setChecked(settings.value(QLatin1String(kAxesKey), true).toBool());
    m_labelsAction->setChecked(settings.value(QLatin1String(kLabelsKey), true).toBool());
}

void MainWindow::saveSettings() const {
    QSettings settings;
    settings.setValue(QLatin1String(kGeometryKey), saveGeometry());
    settings.setValue(QLatin1String(kStateKey), saveState(kStateVersion));
    settings.setValue(QLatin1String(kLandmarksKey), m_landmarksAction->isChecked());
    settings.setValue(QLatin1String(kDiscsKey), m_discsAction->isChecked());
    settings.setValue(QLatin1String(kAxesKey), m_axesAction->isChecked());
    settings.setValue(QLatin1String(kLabelsKey), m_labelsAction->isChecked());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (m_solveRunner->isRunning()) {
        m_solveRunner->cancel();
        m_solveRunner->wait(-1);
    }
    m_autosave->removeCopy();
    saveSettings();
    QMainWindow::closeEvent(event);
}

} // namespace spine::app
