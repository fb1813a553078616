// Load cases in the workstation: projects, the case panel (presets, boundary-condition
// table, loads typed in), checks before solving, solving on a worker thread, undo/redo, save and
// reopen, older and broken files, autosave and recovery. Under Xvfb.
#include "app/autosave.h"
#include "app/main_window.h"
#include "app/solve_runner.h"
#include "app/spine_document.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_validation.h"
#include "engine/project/project.h"
#include "gui_test_window.h"
#include "widgets/case_panel.h"
#include "widgets/fe_parameters_dialog.h"
#include "widgets/patient_panel.h"
#include "widgets/results_panel.h"
#include "widgets/results_table_model.h"
#include "widgets/spine_view.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QUuid>

#include <cmath>
#include <numbers>
#include <optional>

using spine::app::MainWindow;
using spine::tests::closeMessageBoxes;
using spine::tests::readFile;
using spine::tests::writeFile;
using spine::widgets::CasePanel;
using spine::widgets::ConstraintPreset;
using spine::widgets::LoadTableModel;

class CasesGuiTest : public QObject, public spine::tests::MainWindowTest {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();

    void shippedCasesAndPresets();
    void underConstrainedCaseIsExplainedNotSolved();
    void buildSolveUndoSaveReopen();
    void solveCanBeCancelled();
    void olderSpineFileIsConverted();
    void brokenFilesRefusedAndUntouched();
    void autosaveAndRecovery();
    void draggingAForceIsOneUndoStep();
    void snapshotsRestoreTheSpine();
    void pickedSurfacePointSetsTheForcePoint();
    void sideBendingIsSavedWithTheProject();
    void materialParametersBelongToTheProject();

private:
    CasePanel* panel() const { return m_window->casePanel(); }
    spine::app::SpineDocument* doc() const { return m_window->document(); }
    const spine::engine::SpineCase& activeCase() const {
        return doc()->project().cases.at(static_cast<std::size_t>(doc()->activeCase()));
    }
    bool waitForSolve() const {
        return QTest::qWaitFor([this] { return !m_window->solveRunner()->isRunning(); }, 120000);
    }
    void newEmptyCase();
};

void CasesGuiTest::initTestCase() {
    initMainWindowTests();
}

void CasesGuiTest::init() {
    openMainWindow(Wait::Exposed);
}

void CasesGuiTest::cleanup() {
    closeMainWindow();
}

void CasesGuiTest::newEmptyCase() {
    const int before = panel()->caseList()->count();
    auto* newButton = panel()->findChild<QToolButton*>(QStringLiteral("newCaseButton"));
    QVERIFY(newButton != nullptr);
    QVERIFY(newButton->text().contains(QStringLiteral("New")));
    QTest::mouseClick(newButton, Qt::LeftButton);
    QCOMPARE(panel()->caseList()->count(), before + 1);
    QCOMPARE(doc()->activeCase(), before);
    panel()->applyPreset(ConstraintPreset::Free);
    QVERIFY(activeCase().constraints.empty());
    QVERIFY(activeCase().loads.empty());
}

void CasesGuiTest::shippedCasesAndPresets() {
    // A new project carries the chapter's cases, and they check clean.
    const auto shipped = spine::engine::defaultLoadCases();
    QCOMPARE(doc()->project().cases.size(), shipped.size());
    QVERIFY(shipped.size() >= 3);
    QCOMPARE(panel()->caseList()->count(), static_cast<int>(shipped.size()));
    for (int i = 0; i < static_cast<int>(shipped.size()); ++i) {
        doc()->setActiveCase(i);
        QVERIFY2(panel()->canSolve(), qPrintable(QString::fromStdString(
                                          spine::engine::formatProblems(panel()->problems()))));
    }
    doc()->setActiveCase(0);
    // The first case fixes the pelvis in 6 DOF: the table and the view show it.
    auto* bc = panel()->boundaryConditions();
    const int pelvis = bc->rowOfLevel(QStringLiteral("Pelvis"));
    QVERIFY(pelvis >= 0);
    for (int d = 0; d < 6; ++d)
        QCOMPARE(bc->index(pelvis, d).data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
    const auto& glyphs = m_window->view()->constraintGlyphs();
    QCOMPARE(glyphs.size(), std::size_t{1});
    QCOMPARE(glyphs[0].level, doc()->anatomy().indexOf("Pelvis"));
    QVERIFY(glyphs[0].fullyFixed());
    QCOMPARE(m_window->view()->loadGlyphs().size(), activeCase().loads.size());

    // Presets, each one undoable step.
    newEmptyCase();
    QUndoStack* undo = doc()->undoStack();
    const int steps = undo->count();
    panel()->applyPreset(ConstraintPreset::ProneT1);
    const int t1 = bc->rowOfLevel(QStringLiteral("T1"));
    QCOMPARE(bc->index(t1, 0).data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
    QCOMPARE(bc->index(t1, 1).data(Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
    QCOMPARE(bc->index(t1, 2).data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
    panel()->applyPreset(ConstraintPreset::SeatedPelvis);
    const int p = bc->rowOfLevel(QStringLiteral("Pelvis"));
    for (int d = 0; d < 5; ++d)
        QCOMPARE(bc->index(p, d).data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
    QCOMPARE(bc->index(p, 5).data(Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
    QCOMPARE(undo->count(), steps + 2);
    undo->undo();
    QCOMPARE(bc->rowConstraint(bc->rowOfLevel(QStringLiteral("Pelvis"))).fixed[0], false);
}

void CasesGuiTest::underConstrainedCaseIsExplainedNotSolved() {
    newEmptyCase();
    panel()->addForce(QStringLiteral("T1"));
    // Nothing holds the spine: the checks name the free motions and the solve does not start.
    QVERIFY(!panel()->canSolve());
    QVERIFY(panel()->checksList()->count() >= 1);
    QVERIFY(!panel()->solveButton()->isEnabled());
    QVERIFY(!m_window->solveActiveCase());
    QVERIFY(!m_window->solveRunner()->isRunning());
    QVERIFY(m_window->lastError().contains(QStringLiteral("cannot be solved")));
    closeMessageBoxes();

    // The seated preset alone leaves pelvic tilt free: the check says which rotation.
    panel()->applyPreset(ConstraintPreset::SeatedPelvis);
    QVERIFY(!panel()->canSolve());
    bool namesRz = false;
    for (const auto& problem : panel()->problems())
        if (problem.severity == spine::engine::CaseProblem::Severity::Error && problem.dof == 5)
            namesRz = true;
    QVERIFY2(namesRz, qPrintable(QString::fromStdString(
                          spine::engine::formatProblems(panel()->problems()))));
    // The engine's own solver agrees that this case cannot be solved.
    const auto c = spine::engine::caseForSolve(doc()->project(), doc()->activeCase());
    bool solverRefused = false;
    try {
        const auto outcome = spine::engine::solveSpineCase(c);
        solverRefused = !outcome.report.ok();
    } catch (const std::exception&) {
        solverRefused = true;
    }
    QVERIFY(solverRefused);

    // Fixing RZ by ticking the cell makes it solvable.
    auto* bc = panel()->boundaryConditions();
    const int pelvis = bc->rowOfLevel(QStringLiteral("Pelvis"));
    QVERIFY(bc->setData(bc->index(pelvis, 5), Qt::Checked, Qt::CheckStateRole));
    QVERIFY2(panel()->canSolve(), qPrintable(QString::fromStdString(
                                      spine::engine::formatProblems(panel()->problems()))));
    QVERIFY(panel()->solveButton()->isEnabled());
}

void CasesGuiTest::buildSolveUndoSaveReopen() {
    newEmptyCase();
    panel()->applyPreset(ConstraintPreset::PelvisFixed);
    panel()->addForce(QStringLiteral("T1"));
    // Type the force into the table as a user does: 40 N anterior, 5 N to the right.
    QTableView* view = panel()->loadView();
    auto* model = panel()->loads();
    QCOMPARE(model->rowCount(), 1);
    auto type = [&](int column, const QString& text) {
        QTest::qWait(50); // the previous editor is deleted later
        const QModelIndex index = model->index(0, column);
        view->setCurrentIndex(index);
        view->edit(index);
        // The delegate's editor (a spin box for numbers) inside the view.
        QWidget* editor = nullptr;
        for (QWidget* w : view->viewport()->findChildren<QWidget*>()) {
            if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) {
                spin->selectAll();
                editor = spin;
                break;
            }
            if (auto* line = qobject_cast<QLineEdit*>(w)) {
                line->selectAll();
                editor = line;
                break;
            }
        }
        QVERIFY(editor != nullptr);
        QTest::keyClicks(editor, text);
        QTest::keyClick(editor, Qt::Key_Return);
        QTest::qWait(50); // the delegate commits on Return through a queued call
    };
    type(LoadTableModel::X, QStringLiteral("40"));
    type(LoadTableModel::Z, QStringLiteral("5"));
    QCOMPARE(activeCase().loads.at(0).vector.x(), 40.0);
    QCOMPARE(activeCase().loads.at(0).vector.z(), 5.0);
    QCOMPARE(activeCase().loads.at(0).level, std::string("T1"));
    panel()->renameCase(doc()->activeCase(), QStringLiteral("T1 40 N with lateral push"));
    QVERIFY(panel()->canSolve());

    // Solve on the worker thread; the window keeps processing events meanwhile.
    QVERIFY(m_window->solveActiveCase());
    QVERIFY(m_window->findChild<QProgressBar*>(QStringLiteral("solveProgress"))->isVisible());
    QVERIFY(waitForSolve());
    QTRY_VERIFY(m_window->lastOutcome() != nullptr);
    const auto outcome = m_window->lastOutcome();
    QVERIFY2(outcome->report.ok(), outcome->report.message.c_str());
    // The same case solved by the engine directly gives the same numbers.
    const auto reference = spine::engine::solveSpineCase(
        spine::engine::caseForSolve(doc()->project(), doc()->activeCase()));
    QCOMPARE(outcome->frames.size(), reference.frames.size());
    const auto& a = outcome->frames.back().results.vertebrae;
    const auto& b = reference.frames.back().results.vertebrae;
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].name, b[i].name);
        QVERIFY((a[i].translation - b[i].translation).norm() < 1e-12);
        QVERIFY((a[i].rotation - b[i].rotation).norm() < 1e-12);
    }
    // T1 moves forward and to the right under the push; the pelvis does not move.
    const auto t1 = std::find_if(a.begin(), a.end(), [](const auto& v) { return v.name == "T1"; });
    QVERIFY(t1 != a.end());
    QVERIFY(t1->translation.x() > 0.005);
    QVERIFY(t1->translation.z() > 0);
    QVERIFY(m_window->view()->isDeformed());
    // The results table shows the engine's numbers (mm) for every vertebra of the last frame.
    spine::widgets::ResultsTableModel* table =
        m_window->resultsPanel()->tableModel(spine::widgets::ResultsPanel::Table::Levels);
    QCOMPARE(table->rowCount(), static_cast<int>(b.size()));
    QVERIFY(table->columnTitle(0).contains(QStringLiteral("Translation X")));
    for (int row = 0; row < table->rowCount(); ++row) {
        const auto& v = b[static_cast<std::size_t>(row)];
        QCOMPARE(table->rowName(row), QString::fromStdString(v.name));
        for (int k = 0; k < 3; ++k)
            QVERIFY(std::abs(table->value(row, k) - 1000.0 * v.translation[k]) < 1e-9);
    }
    if (qEnvironmentVariableIsSet("SPINELAB_SCREENSHOT_DIR")) {
        // For looking at: the case panel and the results after the solve.
        if (auto* dock = m_window->findChild<QDockWidget*>(QStringLiteral("caseDock")))
            dock->raise();
        panel()->loadView()->selectRow(0);
        QTest::qWait(300);
        m_window->grab().save(qEnvironmentVariable("SPINELAB_SCREENSHOT_DIR") +
                              QStringLiteral("/cases_solved.png"));
    }

    // Undo the rename and the force, redo them: the document comes back exactly.
    const std::string solvedJson = spine::engine::projectToJson(doc()->project());
    QUndoStack* undo = doc()->undoStack();
    undo->undo(); // rename
    undo->undo(); // Z
    QCOMPARE(activeCase().loads.at(0).vector.z(), 0.0);
    undo->redo();
    undo->redo();
    QCOMPARE(spine::engine::projectToJson(doc()->project()), solvedJson);

    // Save, reopen in a new window, compare.
    const QString path = m_tmp.filePath(QStringLiteral("case_build.spinelab"));
    QVERIFY(m_window->saveFileAs(path));
    QVERIFY(!doc()->isModified());
    MainWindow reopened(*m_spine);
    QVERIFY(reopened.openFile(path));
    QCOMPARE(spine::engine::projectToJson(reopened.document()->project()),
             spine::engine::projectToJson(doc()->project()));
    QCOMPARE(reopened.casePanel()->caseList()->currentItem()->text(),
             QStringLiteral("T1 40 N with lateral push"));
}

void CasesGuiTest::solveCanBeCancelled() {
    newEmptyCase();
    panel()->applyPreset(ConstraintPreset::PelvisFixed);
    panel()->addForce(QStringLiteral("T1"));
    panel()->setLoadSteps(400);
    // Cancel once two steps are done, from the worker thread's own progress report: the engine is
    // fast enough that a cancel sent after the GUI has shown the progress can come too late.
    spine::app::SolveRunner* runner = m_window->solveRunner();
    const QMetaObject::Connection cancelAtTwo = connect(
        runner, &spine::app::SolveRunner::progress, runner,
        [runner](int done, int, const QString&) {
            if (done >= 2)
                runner->cancel();
        },
        Qt::DirectConnection);
    QVERIFY(m_window->solveActiveCase());
    QVERIFY(waitForSolve());
    disconnect(cancelAtTwo);
    QTRY_VERIFY(m_window->lastOutcome() != nullptr);
    const auto outcome = m_window->lastOutcome();
    QCOMPARE(outcome->report.status, spine::engine::FeStatus::Cancelled);
    QVERIFY(outcome->frames.size() >= 3);
    QVERIFY(outcome->frames.size() < 401);
    QVERIFY(!m_window->findChild<QProgressBar*>(QStringLiteral("solveProgress"))->isVisible());
}

void CasesGuiTest::olderSpineFileIsConverted() {
    // What SpineLab saved before projects existed: a spine file.
    spine::engine::SpineSpec spec = spine::engine::defaultSpineSpec();
    spec.sagittal.thoracicKyphosis += 0.05;
    const QString path = m_tmp.filePath(QStringLiteral("old_spine.json"));
    spine::engine::saveSpecJson(std::filesystem::path(path.toStdString()), spec);
    const QByteArray before = readFile(path);
    QVERIFY(m_window->openFile(path));
    QVERIFY(doc()->filePath().isEmpty()); // Save asks for a new name
    QVERIFY(doc()->displayName().contains(QStringLiteral("old_spine")));
    QVERIFY(doc()->suggestedPath().endsWith(QStringLiteral("old_spine.spinelab")));
    QCOMPARE(spine::engine::specToJson(doc()->spec()), spine::engine::specToJson(spec));
    QCOMPARE(doc()->project().cases.size(), spine::engine::defaultLoadCases().size());
    const QString converted = m_tmp.filePath(QStringLiteral("old_spine.spinelab"));
    QVERIFY(m_window->saveFileAs(converted));
    QCOMPARE(readFile(path), before);
    spine::engine::ProjectLoadInfo info;
    spine::engine::loadProject(std::filesystem::path(converted.toStdString()), &info);
    QVERIFY(!info.migrated);
}

void CasesGuiTest::brokenFilesRefusedAndUntouched() {
    const std::string good = spine::engine::projectToJson(doc()->project());
    const std::string before = spine::engine::projectToJson(doc()->project());
    struct Bad {
        const char* name;
        QByteArray bytes;
        QString expect;
    };
    QByteArray newer = QByteArray::fromStdString(good);
    const qsizetype v = newer.indexOf("\"version\"");
    QVERIFY(v >= 0);
    newer.replace(v, newer.indexOf(',', v) - v, "\"version\": 99");
    QByteArray wrongType = QByteArray::fromStdString(good);
    const qsizetype c = wrongType.indexOf("\"cases\"");
    QVERIFY(c >= 0);
    wrongType.replace(c, 7, "\"cases\": 3, \"unused_cases\"");
    const Bad bads[] = {
        {"truncated.spinelab", QByteArray::fromStdString(good.substr(0, good.size() / 2)),
         QStringLiteral("JSON")},
        {"newer.spinelab", newer, QStringLiteral("newer")},
        {"wrong_type.spinelab", wrongType, QStringLiteral("cases")},
    };
    for (const Bad& bad : bads) {
        const QString path = m_tmp.filePath(QString::fromLatin1(bad.name));
        QVERIFY(writeFile(path, bad.bytes));
        QVERIFY2(!m_window->openFile(path), bad.name);
        QVERIFY2(m_window->lastError().contains(bad.expect, Qt::CaseInsensitive),
                 qPrintable(m_window->lastError()));
        QVERIFY(m_window->lastError().contains(QString::fromLatin1(bad.name)));
        QCOMPARE(readFile(path), bad.bytes);
        QCOMPARE(spine::engine::projectToJson(doc()->project()), before);
        closeMessageBoxes();
    }
}

void CasesGuiTest::autosaveAndRecovery() {
    spine::app::Autosave* autosave = m_window->autosave();
    QVERIFY(autosave->saveNow()); // unmodified: nothing written
    QVERIFY(!QFile::exists(autosave->copyPath()));
    panel()->setLoadSteps(17);
    QVERIFY(doc()->isModified());
    QVERIFY(autosave->saveNow());
    QVERIFY(QFile::exists(autosave->copyPath()));
    // This instance is alive: its own copy is not offered for recovery.
    for (const auto& r : spine::app::Autosave::findRecoverable())
        QVERIFY(r.autosavePath != autosave->copyPath());

    // A crashed instance leaves a copy without a live lock: offered, and recovered as unsaved.
    const QString crashed = QDir(spine::app::Autosave::directory())
                                .filePath(QUuid::createUuid().toString(QUuid::WithoutBraces) +
                                          QStringLiteral(".spinelab"));
    QVERIFY(QFile::copy(autosave->copyPath(), crashed));
    QVERIFY(QFile::copy(autosave->copyPath() + QStringLiteral(".info"),
                        crashed + QStringLiteral(".info")));
    const std::string edited = spine::engine::projectToJson(doc()->project());
    std::optional<spine::app::RecoverableProject> found;
    for (const auto& r : spine::app::Autosave::findRecoverable())
        if (r.autosavePath == crashed)
            found = r;
    QVERIFY(found.has_value());
    QVERIFY(found->displayName.contains(QStringLiteral("Untitled")));

    MainWindow other(*m_spine);
    QVERIFY(other.recover(*found));
    QVERIFY(other.document()->isModified());
    QCOMPARE(spine::engine::projectToJson(other.document()->project()), edited);
    QVERIFY(!QFile::exists(crashed));

    // Saving makes the document clean: its autosave copy goes.
    QVERIFY(m_window->saveFileAs(m_tmp.filePath(QStringLiteral("autosaved.spinelab"))));
    QVERIFY(!QFile::exists(autosave->copyPath()));
}

void CasesGuiTest::draggingAForceIsOneUndoStep() {
    doc()->setActiveCase(0); // T1 40 N posterior-anterior
    QCOMPARE(m_window->view()->loadGlyphs().size(), std::size_t{1});
    const Eigen::Vector3d start = activeCase().loads.at(0).vector;
    QUndoStack* undo = doc()->undoStack();
    const int steps = undo->count();
    spine::widgets::SpineView* view = m_window->view();
    emit view->loadGlyphDragged(0, Eigen::Vector3d(42.04, 3, 0), false);
    emit view->loadGlyphDragged(0, Eigen::Vector3d(45, 6.02, 0), false);
    emit view->loadGlyphDragged(0, Eigen::Vector3d(50, 10, 0), true);
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(activeCase().loads.at(0).vector, Eigen::Vector3d(50, 10, 0));
    QCOMPARE(view->loadGlyphs().at(0).vector, Eigen::Vector3d(50, 10, 0));
    // A second drag is a second step.
    emit view->loadGlyphDragged(0, Eigen::Vector3d(30, 0, 0), true);
    QCOMPARE(undo->count(), steps + 2);
    undo->undo();
    undo->undo();
    QCOMPARE(activeCase().loads.at(0).vector, start);
}

void CasesGuiTest::snapshotsRestoreTheSpine() {
    const std::string original = spine::engine::specToJson(doc()->spec());
    QVERIFY(m_window->takeSnapshot(QStringLiteral("before correction")));
    QCOMPARE(doc()->project().snapshots.size(), std::size_t{1});
    QCOMPARE(doc()->project().snapshots[0].name, std::string("before correction"));
    QVERIFY(!doc()->project().snapshots[0].created.empty());
    spine::engine::SpineSpec changed = doc()->spec();
    changed.sagittal.lumbarLordosis += 0.1;
    QString error;
    QVERIFY2(doc()->submitEdit(QStringLiteral("more lordosis"), changed, {}, &error),
             qPrintable(error));
    const std::string edited = spine::engine::specToJson(doc()->spec());
    QVERIFY(edited != original);
    QVERIFY(m_window->restoreSnapshot(0));
    QCOMPARE(spine::engine::specToJson(doc()->spec()), original);
    doc()->undoStack()->undo();
    QCOMPARE(spine::engine::specToJson(doc()->spec()), edited);
    // Saved with the project.
    const QString path = m_tmp.filePath(QStringLiteral("snapshots.spinelab"));
    QVERIFY(m_window->saveFileAs(path));
    const auto reread = spine::engine::loadProject(std::filesystem::path(path.toStdString()));
    QCOMPARE(reread.snapshots.size(), std::size_t{1});
    QCOMPARE(spine::engine::specToJson(reread.snapshots[0].spine), original);
}

void CasesGuiTest::pickedSurfacePointSetsTheForcePoint() {
    QVERIFY(spine::tests::waitRendered(m_window->view()));
    doc()->setActiveCase(0); // T1 40 N posterior-anterior
    panel()->loadView()->selectRow(0);
    auto* pick = panel()->findChild<QPushButton*>(QStringLiteral("pickPointButton"));
    QVERIFY(pick != nullptr);
    QVERIFY(pick->isEnabled());
    QTest::mouseClick(pick, Qt::LeftButton);
    // Click the anterior surface of L1 in the anterior view.
    spine::widgets::SpineView* view = m_window->view();
    view->setStandardView(spine::widgets::StandardView::Anterior);
    QCoreApplication::processEvents();
    const int l1 = doc()->anatomy().indexOf("L1");
    const Eigen::Vector3d centre =
        doc()->anatomy().vertebrae[static_cast<std::size_t>(l1)].X_WV.translation();
    const QPointF p = view->projectToWidget(centre);
    QUndoStack* undo = doc()->undoStack();
    const int steps = undo->count();
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QCOMPARE(undo->count(), steps + 1);
    const auto& load = activeCase().loads.at(0);
    QCOMPARE(load.level, std::string("L1"));
    QCOMPARE(load.point, char(0));
    // The point is on the front of the body: anterior of the centre, within its half-depth, and
    // on the ray through the centre (no lateral or vertical offset beyond a pixel's worth).
    QVERIFY2(load.offset.x() > 0.005 && load.offset.x() < 0.03,
             qPrintable(QString::number(load.offset.x())));
    QVERIFY(std::abs(load.offset.y()) < 0.002);
    QVERIFY(std::abs(load.offset.z()) < 0.002);
    // The view's arrow now ends at that point; the engine applies the force there.
    QVERIFY((view->loadGlyphs().at(0).point_W - (centre + load.offset)).norm() < 1e-12);
    const auto model = spine::engine::buildCaseModel(
        spine::engine::caseForSolve(doc()->project(), doc()->activeCase()));
    QCOMPARE(model.spec.forces.size(), std::size_t{1});
    QVERIFY((model.spec.forces[0].at.point - (centre + load.offset)).norm() < 1e-12);
    // A click beside the spine does not move it again.
    QTest::mouseClick(pick, Qt::LeftButton);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(5, view->height() / 2));
    QCOMPARE(undo->count(), steps + 1);
}

void CasesGuiTest::sideBendingIsSavedWithTheProject() {
    using spine::widgets::PatientPanel;
    QDoubleSpinBox* spin =
        m_window->patientPanel()->bendingSpin(PatientPanel::BendingCurve::MainThoracic);
    QVERIFY(!doc()->isModified());
    spin->setValue(30.0);
    QVERIFY(doc()->isModified());
    QVERIFY(m_window->isWindowModified());
    QVERIFY(doc()->project().bending.mainThoracic.has_value());
    const QString path = m_tmp.filePath(QStringLiteral("bending.spinelab"));
    QVERIFY(m_window->saveFileAs(path));
    QVERIFY(!doc()->isModified());
    MainWindow reopened(*m_spine);
    QVERIFY(reopened.openFile(path));
    QVERIFY(!reopened.document()->isModified());
    QVERIFY(std::abs(reopened.patientPanel()
                         ->bendingSpin(PatientPanel::BendingCurve::MainThoracic)
                         ->value() -
                     30.0) < 1e-9);
    QCOMPARE(reopened.document()->project().bending.mainThoracic,
             doc()->project().bending.mainThoracic);
}

void CasesGuiTest::materialParametersBelongToTheProject() {
    using spine::engine::SpineFeParameters;
    const SpineFeParameters defaults = SpineFeParameters::loadDefault();
    QVERIFY(doc()->project().feParameters == defaults);

    // A calibrated set (what the beam-solid calibration will write): one undoable project edit.
    spine::engine::Project p = doc()->project();
    const double k = p.feParameters.discs.at("T8-T9").flexionExtension * 2;
    p.feParameters.discs.at("T8-T9").flexionExtension = k;
    QString error;
    QVERIFY2(doc()->submitProjectEdit(QStringLiteral("Calibrate T8-T9"), p, {}, &error),
             qPrintable(error));

    // Analysis > Material Parameters shows the project's set and offers the data files' values.
    // (Read in the dialog, checked after it closed: a failed check must not leave it open.)
    bool shown = false, offered = false;
    QString firstDisc, t8t9;
    QTimer::singleShot(0, this, [&] {
        auto* dialog = m_window->findChild<spine::widgets::FeParametersDialog*>();
        if (dialog == nullptr)
            return;
        shown = true;
        QTableWidget* discs = dialog->discTable();
        firstDisc = discs->verticalHeaderItem(0)->text();
        for (int r = 0; r < discs->rowCount(); ++r)
            if (discs->verticalHeaderItem(r)->text() == QStringLiteral("T8-T9") &&
                discs->item(r, 0))
                t8t9 = discs->item(r, 0)->text();
        if (const QString shots = qEnvironmentVariable("SPINELAB_GUI_SHOTS"); !shots.isEmpty())
            dialog->grab().save(shots + QStringLiteral("/material_parameters.png"));
        auto* use = dialog->findChild<QPushButton*>(QStringLiteral("useDataFilesButton"));
        offered = use != nullptr;
        if (offered)
            use->click();
        else
            dialog->reject();
    });
    m_window->showMaterialParameters();
    QVERIFY(shown);
    QCOMPARE(firstDisc, QStringLiteral("C1-C2"));                             // cranial to caudal
    QCOMPARE(t8t9, QLocale().toString(k * std::numbers::pi / 180.0, 'f', 3)); // N m/deg
    QVERIFY(offered);
    QVERIFY(doc()->project().feParameters == defaults);
    doc()->undoStack()->undo();
    QCOMPARE(doc()->project().feParameters.discs.at("T8-T9").flexionExtension, k);

    // Saved with the project and read back bit for bit; the solve of the case uses it.
    const QString file = m_tmp.filePath(QStringLiteral("calibrated.spinelab"));
    spine::engine::saveProject(file.toStdString(), doc()->project());
    const auto back = spine::engine::loadProject(file.toStdString());
    QVERIFY(back.feParameters == doc()->project().feParameters);
    const auto c = spine::engine::caseForSolve(back, 0);
    QVERIFY(c.parameters.has_value());
    QCOMPARE(c.parameters->discs.at("T8-T9").flexionExtension, k);
}

int main(int argc, char** argv) {
    return spine::tests::runGuiTests<CasesGuiTest>("spinelab_cases_tests", argc, argv);
}

#include "test_cases_gui.moc"
