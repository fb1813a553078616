// GUI tests of patient template customisation under Xvfb: the document and its undo
// stack, the dimension table, the patient panel, saving and opening spine files, quitting.
#include "app/main_window.h"
#include "app/spine_document.h"
#include "app/spine_loading.h"
#include "engine/anatomy/measures.h"
#include "engine/anatomy/spec_json.h"
#include "gui_test_window.h"
#include "widgets/clinical_measures_view.h"
#include "widgets/coronal_curve_dialog.h"
#include "widgets/dimension_table.h"
#include "widgets/dimension_table_model.h"
#include "widgets/patient_panel.h"
#include "widgets/spine_view.h"

#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <vtkActor.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using spine::app::MainWindow;
using spine::tests::closeMessageBoxes;
using spine::tests::openMessageBoxText;
using spine::tests::readFile;
using spine::tests::writeFile;
using spine::widgets::DimensionTableModel;
using spine::widgets::PatientPanel;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Same JSON structure and strings, numbers equal to 1e-12 relative. (spec_json writes mm and
/// degrees and converts back to SI on reading, which can move a value by one unit in the last
/// place; exact text equality is therefore not reachable through a file.)
bool sameJson(const QJsonValue& a, const QJsonValue& b, QString path, QString* where) {
    if (a.type() != b.type()) {
        *where = path + QStringLiteral(": type differs");
        return false;
    }
    if (a.isObject()) {
        const QJsonObject oa = a.toObject();
        const QJsonObject ob = b.toObject();
        if (oa.keys() != ob.keys()) {
            *where = path + QStringLiteral(": keys differ");
            return false;
        }
        for (const QString& k : oa.keys())
            if (!sameJson(oa[k], ob[k], path + QLatin1Char('/') + k, where))
                return false;
        return true;
    }
    if (a.isArray()) {
        const QJsonArray aa = a.toArray();
        const QJsonArray ab = b.toArray();
        if (aa.size() != ab.size()) {
            *where = path + QStringLiteral(": array sizes differ");
            return false;
        }
        for (qsizetype i = 0; i < aa.size(); ++i)
            if (!sameJson(aa[i], ab[i], path + QStringLiteral("[%1]").arg(i), where))
                return false;
        return true;
    }
    if (a.isDouble()) {
        const double x = a.toDouble();
        const double y = b.toDouble();
        if (std::abs(x - y) > 1e-12 * std::max({1.0, std::abs(x), std::abs(y)})) {
            *where = path + QStringLiteral(": %1 != %2").arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
            return false;
        }
        return true;
    }
    if (a != b) {
        *where = path + QStringLiteral(": differs");
        return false;
    }
    return true;
}

QJsonValue parsed(const std::string& text) {
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

std::string json(const MainWindow& w) {
    return spine::engine::specToJson(w.document()->spec());
}

} // namespace

class CustomisationGuiTest : public QObject, public spine::tests::MainWindowTest {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void dimensionEditChangesSpineAndView();
    void impossibleDimensionRefused();
    void undoRedoRestoresExactly();
    void coronalCurveThroughPanelIsMeasured();
    void sagittalRequestedAndMeasured();
    void saveAndReopenGiveIdenticalSpec();
    void corruptFileRefusedAndUntouched();
    void quitWithUnsavedChangesAsks();

private:
    QModelIndex cell(const char* level, const char* key) const;
};

void CustomisationGuiTest::initTestCase() {
    initMainWindowTests();
}

void CustomisationGuiTest::init() {
    openMainWindow(Wait::Rendered);
}

void CustomisationGuiTest::cleanup() {
    closeMainWindow(); // no close event: nothing asks
}

QModelIndex CustomisationGuiTest::cell(const char* level, const char* key) const {
    const DimensionTableModel* model = m_window->dimensionTable()->model();
    return model->index(model->rowOf(QString::fromLatin1(level)),
                        DimensionTableModel::columnOf(QString::fromLatin1(key)));
}

void CustomisationGuiTest::dimensionEditChangesSpineAndView() {
    DimensionTableModel* model = m_window->dimensionTable()->model();
    QCOMPARE(model->rowCount(), 25); // C1..L5 and the sacrum's S1 endplate
    QCOMPARE(model->columnCount(), 18);
    const QModelIndex index = cell("L4", "transverse_process_span");
    QVERIFY(index.isValid());
    QVERIFY(model->headerData(index.column(), Qt::Horizontal, Qt::DisplayRole)
                .toString()
                .contains(QStringLiteral("(mm)")));
    const double templateMm = index.data(DimensionTableModel::kTemplateRole).toDouble();
    QVERIFY(templateMm > 50 && templateMm < 120);
    QVERIFY(index.data(Qt::ToolTipRole).toString().contains(QStringLiteral("template")));

    const int l4 = m_window->document()->spec().indexOf("L4");
    double before[6];
    m_window->view()->levelActor(l4)->GetBounds(before);

    const double newMm = std::round(templateMm * 1.2 * 10) / 10;
    QVERIFY(model->setData(index, QString::number(newMm), Qt::EditRole));
    QCOMPARE(m_window->document()
                 ->spec()
                 .levels[static_cast<std::size_t>(l4)]
                 .dims.transverseProcessSpan,
             newMm / 1000.0);
    QCOMPARE(m_window->view()
                 ->spine()
                 .vertebrae[static_cast<std::size_t>(l4)]
                 .dims.transverseProcessSpan,
             newMm / 1000.0);
    QCOMPARE(index.data(Qt::EditRole).toDouble(), newMm);
    QVERIFY(m_window->isWindowModified());
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("[*]")) ||
            m_window->isWindowModified());

    // The L4 mesh in the view spans wider (Z, transverse) than before.
    double after[6];
    m_window->view()->levelActor(l4)->GetBounds(after);
    const double widthBefore = before[5] - before[4];
    const double widthAfter = after[5] - after[4];
    QVERIFY2(widthAfter > widthBefore + 1.0,
             qPrintable(QStringLiteral("L4 width %1 -> %2 mm").arg(widthBefore).arg(widthAfter)));

    // To look at the panels: SPINELAB_SHOTS_DIR=/some/dir writes images of them there.
    const QString shots = qEnvironmentVariable("SPINELAB_SHOTS_DIR");
    if (!shots.isEmpty()) {
        spine::engine::CoronalCurve c{std::string("T5"),
                                      std::string("T8"),
                                      std::string("T12"),
                                      40 * kDeg,
                                      spine::engine::CurveSide::Right,
                                      12 * kDeg,
                                      0.2};
        QVERIFY(m_window->patientPanel()->addCurve(c));
        for (QDockWidget* dock : m_window->findChildren<QDockWidget*>())
            if (dock->objectName() == QLatin1String("dimensionDock"))
                dock->show();
            else if (dock->objectName() == QLatin1String("patientDock"))
                dock->raise();
        m_window->resize(1600, 1000);
        QTest::qWait(1500);
        QVERIFY(m_window->grab().save(shots + QStringLiteral("/window.png")));
        QVERIFY(m_window->patientPanel()->grab().save(shots + QStringLiteral("/patient.png")));
        QVERIFY(m_window->dimensionTable()->grab().save(shots + QStringLiteral("/table.png")));
    }
}

void CustomisationGuiTest::impossibleDimensionRefused() {
    DimensionTableModel* model = m_window->dimensionTable()->model();
    const QModelIndex index = cell("T8", "pedicle_width");
    const double original = index.data(Qt::EditRole).toDouble();
    const std::string spec0 = json(*m_window);

    struct Case {
        QString input;
        QString expect;
    };
    const Case cases[] = {{QStringLiteral("-3"), QStringLiteral("positive")},
                          {QStringLiteral("wide"), QStringLiteral("not a number")},
                          {QString::number(original * 3), QStringLiteral("normal range")}};
    for (const Case& c : cases) {
        QVERIFY(!model->setData(index, c.input, Qt::EditRole));
        const QString message = m_window->dimensionTable()->lastMessage();
        QVERIFY2(message.contains(QStringLiteral("T8")), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("edicle width")), qPrintable(message));
        QVERIFY2(message.contains(c.expect), qPrintable(message));
        QCOMPARE(openMessageBoxText(), message);
        closeMessageBoxes();
        QCOMPARE(index.data(Qt::EditRole).toDouble(), original);
    }
    // Nothing changed, nothing to undo.
    QCOMPARE(json(*m_window), spec0);
    QCOMPARE(m_window->document()->undoStack()->count(), 0);
    QVERIFY(!m_window->isWindowModified());
}

void CustomisationGuiTest::undoRedoRestoresExactly() {
    DimensionTableModel* model = m_window->dimensionTable()->model();
    QUndoStack* stack = m_window->document()->undoStack();
    const std::string spec0 = json(*m_window);
    const QModelIndex index = cell("T12", "body_height_anterior");
    const double t = index.data(Qt::EditRole).toDouble();
    QVERIFY(model->setData(index, QString::number(t * 1.1, 'f', 1), Qt::EditRole));
    QVERIFY(model->setData(index, QString::number(t * 1.15, 'f', 1), Qt::EditRole));
    QCOMPARE(stack->count(), 1); // consecutive edits of one cell merge
    QVERIFY(
        m_window->patientPanel()->setSagittal(PatientPanel::SagittalField::ThoracicKyphosis, 50.0));
    QCOMPARE(stack->count(), 2);
    const std::string spec2 = json(*m_window);
    QVERIFY(spec2 != spec0);
    const spine::engine::SpineAnatomy anatomy2 = m_window->document()->anatomy();

    stack->undo();
    stack->undo();
    QCOMPARE(json(*m_window), spec0);
    QCOMPARE(index.data(Qt::EditRole).toDouble(), t);
    QCOMPARE(m_window->patientPanel()
                 ->sagittalSpin(PatientPanel::SagittalField::ThoracicKyphosis)
                 ->value(),
             m_spine->project.spine.sagittal.thoracicKyphosis / kDeg);
    for (std::size_t i = 0; i < m_spine->anatomy.vertebrae.size(); ++i)
        QVERIFY(m_window->view()->spine().vertebrae[i].X_WV.isApprox(
            m_spine->anatomy.vertebrae[i].X_WV, 1e-12));
    QVERIFY(!m_window->isWindowModified());

    stack->redo();
    stack->redo();
    QCOMPARE(json(*m_window), spec2);
    for (std::size_t i = 0; i < anatomy2.vertebrae.size(); ++i)
        QVERIFY(m_window->view()->spine().vertebrae[i].X_WV.isApprox(anatomy2.vertebrae[i].X_WV,
                                                                     1e-12));
    QVERIFY(m_window->isWindowModified());
}

void CustomisationGuiTest::coronalCurveThroughPanelIsMeasured() {
    PatientPanel* panel = m_window->patientPanel();
    bool dialogSeen = false;
    QTimer::singleShot(200, this, [&] {
        auto* dialog =
            qobject_cast<spine::widgets::CoronalCurveDialog*>(QApplication::activeModalWidget());
        if (dialog == nullptr)
            return;
        dialogSeen = true;
        spine::engine::CoronalCurve c;
        c.upperEnd = std::string("T5");
        c.apex = std::string("T8");
        c.lowerEnd = std::string("T12");
        c.cobb = 40 * kDeg;
        c.convexity = spine::engine::CurveSide::Right;
        c.apicalRotation = 12 * kDeg;
        dialog->setCurve(c);
        dialog->accept();
    });
    QTest::mouseClick(panel->addCurveButton(), Qt::LeftButton);
    QVERIFY(dialogSeen);
    QCOMPARE(m_window->document()->spec().coronalCurves.size(), std::size_t(1));
    QCOMPARE(panel->curveTable()->rowCount(), 1);
    QCOMPARE(panel->curveTable()->item(0, 1)->text(), QStringLiteral("T8"));

    const auto measures = spine::engine::measureClinical(m_window->document()->anatomy());
    QCOMPARE(measures.coronalCurves.size(), std::size_t(1));
    const auto& c = measures.coronalCurves.front();
    QVERIFY2(std::abs(c.cobb / kDeg - 40.0) <= 0.5,
             qPrintable(QStringLiteral("measured Cobb %1").arg(c.cobb / kDeg)));
    QCOMPARE(c.convexity, spine::engine::CurveSide::Right);
    // The read-out shows the same curve.
    const auto& shown = panel->measuresView()->measures();
    QCOMPARE(shown.coronalCurves.size(), std::size_t(1));
    QCOMPARE(shown.coronalCurves.front().cobb, c.cobb);

    QVERIFY(panel->removeCurve(0));
    QCOMPARE(panel->curveTable()->rowCount(), 0);
}

void CustomisationGuiTest::sagittalRequestedAndMeasured() {
    PatientPanel* panel = m_window->patientPanel();
    QDoubleSpinBox* spin = panel->sagittalSpin(PatientPanel::SagittalField::LumbarLordosis);
    spin->setValue(50.0); // as Enter or an arrow step does (no keyboard tracking)
    QCOMPARE(m_window->document()->spec().sagittal.lumbarLordosis, 50.0 * kDeg);
    const auto measures = spine::engine::measureClinical(m_window->document()->anatomy());
    QVERIFY(std::abs(measures.sagittal.lumbarLordosis / kDeg - 50.0) <= 0.5);
    QCOMPARE(panel->measuredLabel(PatientPanel::SagittalField::LumbarLordosis)->text(),
             QStringLiteral("%1°").arg(
                 QLocale().toString(measures.sagittal.lumbarLordosis / kDeg, 'f', 1)));

    // Scaling to a smaller subject shrinks the spine and is one undo step.
    spine::engine::SubjectSpec small{1.55, 50.0, spine::engine::Sex::Female};
    const double l4Before = m_window->document()->spec().level("L4").dims.endplateWidthUpper;
    QVERIFY(panel->scaleToSubject(small));
    QCOMPARE(m_window->document()->spec().subject.height, 1.55);
    QVERIFY(m_window->document()->spec().level("L4").dims.endplateWidthUpper < l4Before * 0.9);
    QCOMPARE(panel->heightSpin()->value(), 155.0);
    // An impossible subject is refused with a message.
    panel->setMessageBoxesEnabled(false);
    QVERIFY(!panel->scaleToSubject({3.1, 70.0, spine::engine::Sex::Male}));
    QVERIFY2(panel->lastMessage().contains(QStringLiteral("height")),
             qPrintable(panel->lastMessage()));
    QCOMPARE(m_window->document()->spec().subject.height, 1.55);
}

void CustomisationGuiTest::saveAndReopenGiveIdenticalSpec() {
    DimensionTableModel* model = m_window->dimensionTable()->model();
    const QModelIndex index = cell("C5", "canal_depth");
    QVERIFY(model->setData(
        index, QString::number(index.data(Qt::EditRole).toDouble() * 1.2, 'f', 1), Qt::EditRole));
    spine::engine::CoronalCurve curve{std::string("T10"),
                                      std::string("L1"),
                                      std::string("L4"),
                                      25 * kDeg,
                                      spine::engine::CurveSide::Left,
                                      8 * kDeg,
                                      0.2};
    QVERIFY(m_window->patientPanel()->addCurve(curve));
    const QString path = m_tmp.filePath(QStringLiteral("patient.json"));
    QVERIFY(m_window->saveFileAs(path));
    QVERIFY(!m_window->isWindowModified());
    QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("patient.json")));

    MainWindow reopened(*m_spine);
    QVERIFY(reopened.openFile(path));
    QString where;
    QVERIFY2(sameJson(parsed(json(reopened)), parsed(json(*m_window)), QString(), &where),
             qPrintable(where));
    QCOMPARE(reopened.document()->spec().coronalCurves.size(), std::size_t(1));
    QCOMPARE(reopened.document()->filePath(), m_window->document()->filePath());
    QVERIFY(!reopened.isWindowModified());
}

void CustomisationGuiTest::corruptFileRefusedAndUntouched() {
    const std::string spec0 = json(*m_window);
    const QString corrupt = m_tmp.filePath(QStringLiteral("corrupt.json"));
    const QByteArray bytes("{\"format\": \"spinelab-spine\", \"levels\": {\"L4\": [1, 2");
    QVERIFY(writeFile(corrupt, bytes));
    QVERIFY(!m_window->openFile(corrupt));
    QVERIFY2(m_window->lastError().contains(QStringLiteral("corrupt.json")),
             qPrintable(m_window->lastError()));
    QCOMPARE(openMessageBoxText(), m_window->lastError());
    closeMessageBoxes();
    QCOMPARE(readFile(corrupt), bytes);
    QCOMPARE(json(*m_window), spec0);
    QVERIFY(m_window->document()->filePath().isEmpty());

    const QString newer = m_tmp.filePath(QStringLiteral("newer.json"));
    const QByteArray newerBytes("{\"format\": \"spinelab-spine\", \"version\": 99}\n");
    QVERIFY(writeFile(newer, newerBytes));
    QVERIFY(!m_window->openFile(newer));
    QVERIFY2(m_window->lastError().contains(QStringLiteral("version")),
             qPrintable(m_window->lastError()));
    closeMessageBoxes();
    QCOMPARE(readFile(newer), newerBytes);
    QVERIFY(m_window->document()->filePath().isEmpty()); // Save cannot overwrite it
}

void CustomisationGuiTest::quitWithUnsavedChangesAsks() {
    QVERIFY(m_window->patientPanel()->setSagittal(PatientPanel::SagittalField::PelvicTilt, 15.0));
    QVERIFY(m_window->isWindowModified());
    int asked = 0;
    auto answer = [&](QMessageBox::StandardButton button) {
        QTimer::singleShot(200, this, [&, button] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (box == nullptr || box->objectName() != QLatin1String("unsavedChangesBox"))
                return;
            ++asked;
            box->button(button)->click();
        });
    };
    answer(QMessageBox::Cancel);
    QVERIFY(!m_window->close());
    QCOMPARE(asked, 1);
    QVERIFY(m_window->isVisible());

    answer(QMessageBox::Discard);
    QVERIFY(m_window->close());
    QCOMPARE(asked, 2);

    // Unmodified: closing does not ask.
    MainWindow clean(*m_spine);
    clean.show();
    QVERIFY(QTest::qWaitForWindowExposed(&clean));
    answer(QMessageBox::Cancel);
    QVERIFY(clean.close());
    QTest::qWait(300);
    QCOMPARE(asked, 2);
}

int main(int argc, char** argv) {
    return spine::tests::runGuiTests<CustomisationGuiTest>("spinelab_customisation_tests", argc,
                                                           argv);
}

#include "test_customisation_gui.moc"
