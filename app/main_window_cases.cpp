// MainWindow: load cases, solving on a worker thread, results, autosave and recent files.
#include "app/autosave.h"
#include "app/main_window.h"
#include "app/solve_runner.h"
#include "app/spine_document.h"
#include "engine/anatomy/template_data.h"
#include "widgets/case_panel.h"
#include "widgets/fe_parameters_dialog.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolButton>

#include <algorithm>

namespace spine::app {

namespace {

constexpr const char* kRecentKey = "document/recentFiles";
constexpr int kMaxRecent = 8;

} // namespace

void MainWindow::createCaseTools() {
    m_casePanel = new widgets::CasePanel(m_document, this);
    m_casePanel->setObjectName(QStringLiteral("casePanel"));
    m_caseDock = new QDockWidget(tr("Load Cases"), this);
    m_caseDock->setObjectName(QStringLiteral("caseDock"));
    // In a scroll area: the panel's tables keep a usable height on small screens without forcing
    // the window taller than the screen.
    auto* scroll = new QScrollArea(m_caseDock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(m_casePanel);
    m_caseDock->setWidget(scroll);
    addDockWidget(Qt::RightDockWidgetArea, m_caseDock);
    tabifyDockWidget(m_patientDock, m_caseDock);
    m_propertiesDock->raise();

    connect(m_casePanel, &widgets::CasePanel::solveRequested, this, [this] { solveActiveCase(); });
    connect(m_casePanel, &widgets::CasePanel::editRefused, this, [this](const QString& message) {
        m_lastError = message;
        statusBar()->showMessage(message, 10000);
    });
    connect(m_casePanel, &widgets::CasePanel::loadSelected, this,
            [this](int) { updateCaseGlyphs(); });
    connect(m_view, &widgets::SpineView::picked, this, [this](widgets::SpineSelection s) {
        const auto& levels = m_document->anatomy().vertebrae;
        if (s.kind == widgets::SpineSelection::Kind::Level && s.index >= 0 &&
            s.index < static_cast<int>(levels.size()))
            m_casePanel->setCurrentLevel(
                QString::fromStdString(levels[static_cast<std::size_t>(s.index)].name));
    });

    m_solveRunner = new SolveRunner(this);
    connect(m_solveRunner, &SolveRunner::progress, this, &MainWindow::onSolveProgress);
    connect(m_solveRunner, &SolveRunner::finished, this, &MainWindow::onSolveFinished);

    m_solveAction = new QAction(tr("&Solve Load Case"), this);
    m_solveAction->setObjectName(QStringLiteral("solveAction"));
    m_solveAction->setShortcut(QKeySequence(Qt::Key_F5));
    m_solveAction->setStatusTip(tr("Check and solve the selected load case on the spine model"));
    connect(m_solveAction, &QAction::triggered, this, [this] { solveActiveCase(); });
    m_cancelSolveAction = new QAction(tr("&Cancel Solve"), this);
    m_cancelSolveAction->setObjectName(QStringLiteral("cancelSolveAction"));
    m_cancelSolveAction->setShortcut(QKeySequence(tr("Ctrl+.")));
    m_cancelSolveAction->setStatusTip(tr("Stop the running solve after the current step"));
    connect(m_cancelSolveAction, &QAction::triggered, this, &MainWindow::cancelSolve);

    m_solveProgress = new QProgressBar(this);
    m_solveProgress->setObjectName(QStringLiteral("solveProgress"));
    m_solveProgress->setMaximumWidth(220);
    m_solveProgress->setFormat(tr("Solving… %p%"));
    m_solveProgress->hide();
    m_cancelSolveButton = new QToolButton(this);
    m_cancelSolveButton->setDefaultAction(m_cancelSolveAction);
    m_cancelSolveButton->hide();
    statusBar()->addPermanentWidget(m_solveProgress);
    statusBar()->addPermanentWidget(m_cancelSolveButton);

    m_autosave = new Autosave(m_document, this);
    connect(m_autosave, &Autosave::failed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 10000);
    });
    updateSolveActions();
}

void MainWindow::createCaseMenus() {
    m_analysisMenu = menuBar()->addMenu(tr("&Analysis"));
    m_analysisMenu->addAction(m_solveAction);
    m_analysisMenu->addAction(m_cancelSolveAction);
    m_analysisMenu->addSeparator();
    m_materialParametersAction = m_analysisMenu->addAction(tr("Material &Parameters…"));
    m_materialParametersAction->setObjectName(QStringLiteral("materialParametersAction"));
    m_materialParametersAction->setStatusTip(
        tr("Show the disc and ligament stiffnesses every solve of this project uses"));
    connect(m_materialParametersAction, &QAction::triggered, this,
            &MainWindow::showMaterialParameters);
    QAction* showCases = m_analysisMenu->addAction(tr("Show &Load Cases"));
    connect(showCases, &QAction::triggered, this, [this] {
        m_caseDock->show();
        m_caseDock->raise();
    });
}

void MainWindow::showMaterialParameters() {
    const engine::SpineFeParameters& current = m_document->project().feParameters;
    const std::filesystem::path dir = engine::defaultDataDirectory() / "fe";
    QStringList changed;
    for (const std::string& f : current.changedSources(dir))
        changed << QString::fromStdString(f);
    std::optional<engine::SpineFeParameters> fromFiles;
    try {
        fromFiles = engine::SpineFeParameters::load(dir);
    } catch (const std::exception&) {
        // No data files: nothing to offer instead.
    }
    std::vector<std::string> order;
    for (const engine::Disc& d : m_document->anatomy().discs)
        order.push_back(d.name);
    widgets::FeParametersDialog dialog(current, order, changed,
                                       fromFiles && !(*fromFiles == current), this);
    if (dialog.exec() != QDialog::Accepted || !dialog.useDataFiles() || !fromFiles)
        return;
    engine::Project p = m_document->project();
    p.feParameters = *fromFiles;
    QString error;
    if (!m_document->submitProjectEdit(tr("Use the data files' material parameters"), p, {},
                                       &error))
        showError(tr("Material Parameters"), error);
}

void MainWindow::onCasesChanged() {
    m_casePanel->refresh();
    updateCaseGlyphs();
    updateSolveActions();
}

void MainWindow::updateSolveActions() {
    const bool running = m_solveRunner->isRunning();
    m_solveAction->setEnabled(!running && !m_document->project().cases.empty());
    m_cancelSolveAction->setEnabled(running);
    m_casePanel->solveButton()->setEnabled(!running && m_casePanel->canSolve());
}

bool MainWindow::solveActiveCase() {
    if (m_solveRunner->isRunning()) {
        statusBar()->showMessage(tr("A solve is already running."), 5000);
        return false;
    }
    const engine::Project& p = m_document->project();
    const int active = m_document->activeCase();
    if (active < 0 || active >= static_cast<int>(p.cases.size())) {
        showError(tr("Nothing to Solve"),
                  tr("The project has no load case. Add one in the Load Cases panel."));
        return false;
    }
    m_casePanel->refresh();
    if (!m_casePanel->canSolve()) {
        QStringList errors;
        for (const engine::CaseProblem& problem : m_casePanel->problems())
            if (problem.severity == engine::CaseProblem::Severity::Error)
                errors << QString::fromStdString(problem.message);
        m_caseDock->show();
        m_caseDock->raise();
        m_casePanel->tabs()->setCurrentIndex(2);
        showError(tr("Load Case Not Ready"),
                  tr("The load case \"%1\" cannot be solved yet:\n\n• %2")
                      .arg(QString::fromStdString(p.cases[static_cast<std::size_t>(active)].name),
                           errors.join(QStringLiteral("\n• "))));
        return false;
    }
    engine::SpineCase c;
    try {
        c = engine::caseForSolve(p, active, m_document->displayName().toStdString());
    } catch (const std::exception& e) {
        showError(tr("Load Case Not Ready"), QString::fromLocal8Bit(e.what()));
        return false;
    }
    // The document's spine is the case's (caseForSolve): the solve does not build it again.
    if (!m_solveRunner->start(c,
                              std::make_shared<const engine::SpineAnatomy>(m_document->anatomy())))
        return false;
    m_solveProgress->setRange(0, 0); // busy until the first step reports
    m_solveProgress->show();
    m_cancelSolveButton->show();
    statusBar()->showMessage(tr("Solving \"%1\"…").arg(QString::fromStdString(c.name)));
    updateSolveActions();
    return true;
}

void MainWindow::cancelSolve() {
    if (!m_solveRunner->isRunning())
        return;
    m_solveRunner->cancel();
    statusBar()->showMessage(tr("Cancelling after the current step…"));
}

void MainWindow::onSolveProgress(int done, int total, const QString& stage) {
    m_solveProgress->setRange(0, std::max(total, 1));
    m_solveProgress->setValue(done);
    if (!stage.isEmpty())
        m_solveProgress->setToolTip(stage);
}

void MainWindow::onSolveFinished() {
    m_solveProgress->hide();
    m_cancelSolveButton->hide();
    updateSolveActions();
    const auto outcome = m_solveRunner->outcome();
    const auto solved = m_solveRunner->solvedCase();
    if (!outcome) {
        showError(tr("Load Case Not Solved"), m_solveRunner->error());
        return;
    }
    m_lastOutcome = outcome;
    m_lastSolvedCase = solved;
    const engine::FeSolveReport& r = outcome->report;
    const QString name = QString::fromStdString(solved->name);
    if (r.status == engine::FeStatus::Cancelled)
        statusBar()->showMessage(
            tr("\"%1\" cancelled: %2").arg(name, QString::fromStdString(r.message)), 10000);
    else if (!r.ok())
        showError(tr("Solve Failed"),
                  tr("The solve of \"%1\" did not converge: %2\nThe results up to the last "
                     "converged step are shown.")
                      .arg(name, QString::fromStdString(r.message)));
    else
        statusBar()->showMessage(
            tr("\"%1\" solved: %n step(s), %2 Newton iterations.", "", r.increments)
                .arg(name)
                .arg(r.iterations),
            10000);
    showResults();
}

void MainWindow::updateCaseGlyphs() {
    showCaseGlyphs();
}

void MainWindow::addSnapshotActions(QMenu* edit) {
    QAction* take = edit->addAction(tr("Take &Snapshot of the Spine…"));
    take->setObjectName(QStringLiteral("takeSnapshotAction"));
    take->setStatusTip(tr("Keep a named copy of the spine as it is now in the project (e.g. "
                          "\"before correction\")"));
    connect(take, &QAction::triggered, this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(
            this, tr("Take Snapshot"), tr("Name of the snapshot:"), QLineEdit::Normal,
            tr("Snapshot %1").arg(m_document->project().snapshots.size() + 1), &ok);
        if (ok)
            takeSnapshot(name);
    });
    QMenu* restore = edit->addMenu(tr("&Restore Snapshot"));
    restore->setObjectName(QStringLiteral("restoreSnapshotMenu"));
    connect(restore, &QMenu::aboutToShow, this, [this, restore] {
        restore->clear();
        const auto& snapshots = m_document->project().snapshots;
        if (snapshots.empty())
            restore->addAction(tr("(no snapshots)"))->setEnabled(false);
        for (std::size_t i = 0; i < snapshots.size(); ++i) {
            const QDateTime when =
                QDateTime::fromString(QString::fromStdString(snapshots[i].created), Qt::ISODate);
            QAction* a = restore->addAction(
                tr("%1 (%2)").arg(QString::fromStdString(snapshots[i].name),
                                  QLocale().toString(when.toLocalTime(), QLocale::ShortFormat)));
            connect(a, &QAction::triggered, this,
                    [this, i] { restoreSnapshot(static_cast<int>(i)); });
        }
    });
}

bool MainWindow::takeSnapshot(const QString& name) {
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty()) {
        showError(tr("Take Snapshot"), tr("A snapshot needs a name."));
        return false;
    }
    engine::Project p = m_document->project();
    engine::ProjectSnapshot snapshot;
    snapshot.name = trimmed.toStdString();
    snapshot.created = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    snapshot.spine = p.spine;
    p.snapshots.push_back(std::move(snapshot));
    QString error;
    if (!m_document->submitProjectEdit(tr("Take snapshot \"%1\"").arg(trimmed), p, {}, &error)) {
        showError(tr("Take Snapshot"), error);
        return false;
    }
    statusBar()->showMessage(tr("Snapshot \"%1\" taken.").arg(trimmed), 5000);
    return true;
}

bool MainWindow::restoreSnapshot(int index) {
    const auto& snapshots = m_document->project().snapshots;
    if (index < 0 || index >= static_cast<int>(snapshots.size()))
        return false;
    const auto& s = snapshots[static_cast<std::size_t>(index)];
    QString error;
    if (!m_document->submitEdit(tr("Restore snapshot \"%1\"").arg(QString::fromStdString(s.name)),
                                s.spine, {}, &error)) {
        showError(tr("Restore Snapshot"), error);
        return false;
    }
    return true;
}

QStringList MainWindow::recentFiles() {
    return QSettings().value(QLatin1String(kRecentKey)).toStringList();
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent)
        files.removeLast();
    QSettings().setValue(QLatin1String(kRecentKey), files);
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    if (files.isEmpty()) {
        m_recentMenu->addAction(tr("(no recent projects)"))->setEnabled(false);
        return;
    }
    int n = 0;
    for (const QString& path : files) {
        ++n;
        QAction* a = m_recentMenu->addAction(
            tr("&%1 %2").arg(n).arg(QDir::toNativeSeparators(QFileInfo(path).fileName())));
        a->setToolTip(QDir::toNativeSeparators(path));
        a->setStatusTip(QDir::toNativeSeparators(path));
        connect(a, &QAction::triggered, this, [this, path] {
            if (!QFileInfo::exists(path)) {
                QStringList rest = recentFiles();
                rest.removeAll(path);
                QSettings().setValue(QLatin1String(kRecentKey), rest);
                showError(tr("Cannot Open Project"),
                          tr("\"%1\" no longer exists; it was removed from the recent projects.")
                              .arg(QDir::toNativeSeparators(path)));
                return;
            }
            if (maybeSave())
                openFile(path);
        });
    }
    m_recentMenu->addSeparator();
    connect(m_recentMenu->addAction(tr("Clear List")), &QAction::triggered, this,
            [] { QSettings().remove(QLatin1String(kRecentKey)); });
}

void MainWindow::offerRecovery() {
    for (const RecoverableProject& r : Autosave::findRecoverable()) {
        QMessageBox box(QMessageBox::Question, tr("Recover Unsaved Work"),
                        tr("SpineLab did not close normally. Unsaved changes to \"%1\" were "
                           "kept from %2.\n\nRecover them? (Recovered work opens as unsaved; the "
                           "project file on disk is not changed until you save.)")
                            .arg(r.displayName,
                                 QLocale().toString(r.saved.toLocalTime(), QLocale::ShortFormat)),
                        QMessageBox::NoButton, this);
        box.setObjectName(QStringLiteral("recoveryBox"));
        QPushButton* recoverButton = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
        QPushButton* discardButton = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
        box.addButton(tr("Later"), QMessageBox::RejectRole);
        box.setDefaultButton(recoverButton);
        box.exec();
        if (box.clickedButton() == recoverButton) {
            if (recover(r))
                return; // one document per window: the others stay for the next start
        } else if (box.clickedButton() == discardButton) {
            Autosave::discard(r);
        }
    }
}

bool MainWindow::recover(const RecoverableProject& r) {
    if (!maybeSave())
        return false;
    QString error;
    if (!m_document->recover(r.autosavePath, r.originalPath, &error)) {
        showError(tr("Cannot Recover"), error);
        return false;
    }
    Autosave::discard(r);
    // Written again under this instance's own name at the next autosave.
    QString ignored;
    m_autosave->saveNow(&ignored);
    statusBar()->showMessage(
        tr("Recovered unsaved work of \"%1\". Save it to keep it.").arg(r.displayName), 10000);
    return true;
}

} // namespace spine::app
