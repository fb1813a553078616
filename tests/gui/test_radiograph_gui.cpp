// GUI tests of the radiograph panel and the scanned-vertebra import under Xvfb. The truth is a
// known scoliotic spine (tests/engine/io_radiograph/synthetic_radiograph): its radiographs are
// drawn with OpenCV, the test clicks the endplate corners (with a hand's error) through QTest, and
// checks the Cobb angles shown and the fitted spine against the known spine.
#include "app/main_window.h"
#include "app/radiograph_tools.h"
#include "app/spine_document.h"
#include "engine/anatomy/measures.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/io/dicom_writer.h"
#include "engine/io/radiograph_loader.h"
#include "engine/io/radiograph_study.h"
#include "gui_test_window.h"
#include "synthetic_radiograph.h"
#include "widgets/clinical_measures_view.h"
#include "widgets/patient_panel.h"
#include "widgets/radiograph_panel.h"
#include "widgets/scan_import_dialog.h"

#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

using spine::app::MainWindow;
using spine::app::RadiographTools;
using spine::widgets::RadiographPanel;
using Side = spine::widgets::RadiographPanel::Side;
namespace eng = spine::engine;
namespace st = spine::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSpacing = 0.4e-3;
constexpr int kWidth = 750, kHeight = 2000;
constexpr double kTopRow = 0.75; // the study's default

/// Where screenshots go: $SPINELAB_SHOTS or the temporary directory.
QString shotPath(const QString& name) {
    const QByteArray dir = qgetenv("SPINELAB_SHOTS");
    return (dir.isEmpty() ? QDir::tempPath() : QString::fromLocal8Bit(dir)) + QLatin1Char('/') +
           name;
}

struct Case {
    eng::SpineAnatomy templ;
    eng::SpineAnatomy truth;
    eng::RadiographView ap, lateral;
    QString apPath, latPath;
};

eng::StudyImage studyImage(eng::ImageOrientation o) {
    eng::StudyImage im;
    im.orientation = o;
    im.width = kWidth;
    im.height = kHeight;
    im.pixelSpacingX = im.pixelSpacingY = kSpacing;
    return im;
}

/// The known spine's radiographs, in the study's geometry: an AP PNG without spacing (to be
/// calibrated by the marker drawn on it: two bright 9 px squares 250 px = 100 mm apart) and a
/// lateral DICOM with its pixel spacing.
Case makeCase(const QString& dir) {
    Case c;
    c.templ = eng::buildSpine(eng::defaultSpineSpec());
    c.truth = st::makeScoliotic(c.templ);
    c.ap = eng::studyView(studyImage(eng::ImageOrientation::CoronalAp), kTopRow);
    c.lateral = eng::studyView(studyImage(eng::ImageOrientation::LateralFacingRight), kTopRow);
    eng::GrayImage ap = st::renderRadiograph(c.truth, c.ap, kWidth, kHeight, 31);
    for (int y = 1896; y <= 1904; ++y)
        for (int x = 96; x <= 104; ++x) {
            ap.at(x, y) = 60000.0f;
            ap.at(x + 250, y) = 60000.0f;
        }
    ap.pixelSpacingX = ap.pixelSpacingY = 0; // the PNG carries no spacing
    c.apPath = dir + QStringLiteral("/patient_ap.png");
    eng::saveRadiographPng16(ap, c.apPath.toStdString());
    const eng::GrayImage lat = st::renderRadiograph(c.truth, c.lateral, kWidth, kHeight, 32);
    c.latPath = dir + QStringLiteral("/patient_lateral.dcm");
    eng::writeDicomSecondaryCapture(lat, c.latPath.toStdString());
    return c;
}

/// One left click on an image position, zoomed in around it as a clinician would.
void clickImage(RadiographPanel* panel, Side side, const Eigen::Vector2d& p) {
    auto* view = panel->imageView(side);
    view->showAt(QPointF(p.x(), p.y()), 3.0);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->viewportPointOf({p.x(), p.y()}));
}

/// Clicks the endplates of `levels` (upper then lower, both corners, with up to 3 px error),
/// in the order the panel prompts for them.
void markLevels(RadiographPanel* panel, Side side, const eng::ViewMarks& truth, unsigned seed) {
    const eng::ViewMarks clicks = st::simulateClicks(truth, 3.0, seed);
    panel->setTarget(side, QString::fromStdString(clicks.front().level),
                     RadiographPanel::Endplate::Upper);
    for (const auto& m : clicks) {
        QCOMPARE(panel->targetLevel(side), QString::fromStdString(m.level));
        QCOMPARE(panel->targetEndplate(side), RadiographPanel::Endplate::Upper);
        clickImage(panel, side, m.upper->p0);
        clickImage(panel, side, m.upper->p1);
        QCOMPARE(panel->targetEndplate(side), RadiographPanel::Endplate::Lower);
        clickImage(panel, side, m.lower->p0);
        clickImage(panel, side, m.lower->p1);
    }
}

struct Window {
    std::unique_ptr<MainWindow> window;
    RadiographTools* tools = nullptr;
    RadiographPanel* panel = nullptr;
};

Window makeWindow(const spine::app::LoadedSpine& spine) {
    Window w;
    w.window = spine::tests::showMainWindow(spine);
    w.tools = w.window->radiographTools(); // MainWindow creates its radiograph tools
    w.panel = w.tools->panel();
    w.panel->setMessageBoxesEnabled(false);
    w.tools->showPanel();
    w.tools->dock()->resize(1500, 900);
    return w;
}

} // namespace

class RadiographGuiTest : public QObject, public spine::tests::MainWindowTest {
    Q_OBJECT
private slots:
    void initTestCase();
    void toolsAddMenuActionsAndDock();
    void markedRadiographsGiveKnownCobbAndFit();
    void badInputsAreRefusedAndNothingIsLost();
    void studySavesAndReloadsWithMarks();
    void scannedVertebraImportAppliesOneUndoableEdit();
    void scanImportRefusesBadFiles();
    void patientPanelShowsNormalRangesAndBending();
};

void RadiographGuiTest::initTestCase() {
    initMainWindowTests(); // the default spine, loaded once for every window
}

void RadiographGuiTest::toolsAddMenuActionsAndDock() {
    Window w = makeWindow(*m_spine);
    const QList<QAction*> actions = w.window->fileMenu()->actions();
    const qsizetype scan = actions.indexOf(w.tools->importScanAction());
    const qsizetype ap = actions.indexOf(w.tools->loadApAction());
    const qsizetype point = actions.indexOf(w.window->importInsertionPoint());
    QVERIFY(scan >= 0 && ap >= 0);
    QVERIFY2(point < 0 || (ap < point && scan < point), "imports go before the insertion point");
    QVERIFY(w.window->panelsMenu()->actions().contains(w.tools->dock()->toggleViewAction()));
    QVERIFY(w.tools->dock()->isVisible());
}

void RadiographGuiTest::markedRadiographsGiveKnownCobbAndFit() {
    QTemporaryDir dir;
    const Case c = makeCase(dir.path());
    Window w = makeWindow(*m_spine);
    RadiographPanel* panel = w.panel;
    const std::string before = eng::specToJson(w.window->document()->spec());
    const int undoBefore = w.window->document()->undoStack()->count();

    QVERIFY2(panel->loadImage(Side::Coronal, c.apPath), qPrintable(panel->lastMessage()));
    QVERIFY(panel->lastMessage().contains(QStringLiteral("calibrate")));
    QVERIFY(!panel->study().coronal.calibrated());
    QVERIFY2(panel->loadImage(Side::Sagittal, c.latPath), qPrintable(panel->lastMessage()));
    // The DICOM's spacing is taken from the file.
    QCOMPARE(panel->study().sagittal.spacingSource, eng::SpacingSource::DicomPixelSpacing);
    QVERIFY(std::abs(panel->study().sagittal.pixelSpacingX - kSpacing) < 1e-9);
    QVERIFY(panel->infoLabel(Side::Sagittal)->text().contains(QStringLiteral("0.400")));

    // Calibrate the AP on its marker: click the centres of the two squares, 100 mm apart.
    panel->setMode(RadiographPanel::Mode::Calibrate);
    panel->setMarkerLength(100);
    clickImage(panel, Side::Coronal, {100, 1900});
    clickImage(panel, Side::Coronal, {350, 1900});
    QVERIFY2(panel->study().coronal.calibrated(), qPrintable(panel->lastMessage()));
    QVERIFY(std::abs(panel->study().coronal.pixelSpacingX - kSpacing) < 0.002 * kSpacing);
    QCOMPARE(panel->mode(), RadiographPanel::Mode::Mark);

    // Too few marks: a clear refusal.
    QVERIFY(!panel->fit());
    QVERIFY(panel->lastMessage().contains(QStringLiteral("Too few marks")));

    const auto levels = st::markedLevels();
    markLevels(panel, Side::Coronal, st::trueMarks(c.truth, levels, c.ap), 33);
    markLevels(panel, Side::Sagittal, st::trueMarks(c.truth, levels, c.lateral), 34);
    QCOMPARE(panel->study().coronal.marks.size(), levels.size());
    QCOMPARE(panel->study().sagittal.marks.size(), levels.size());

    // Cobb angles shown: against the known spine's own endplates between the same vertebrae.
    const auto& curves = panel->cobbCurves(Side::Coronal);
    QVERIFY(curves.size() >= 2);
    double largest = 0;
    for (const auto& cc : curves) {
        const double known =
            std::abs(eng::coronalCobb(c.truth, cc.upperEndVertebra, eng::EndplateSide::Upper,
                                      cc.lowerEndVertebra, eng::EndplateSide::Lower));
        qInfo("[figures] AP curve %s-%s: shown %.2f deg, known spine %.2f deg",
              cc.upperEndVertebra.c_str(), cc.lowerEndVertebra.c_str(), cc.angle / kDeg,
              known / kDeg);
        QVERIFY2(std::abs(cc.angle - known) < 2 * kDeg, cc.upperEndVertebra.c_str());
        largest = std::max(largest, cc.angle);
    }
    QVERIFY(std::abs(largest - 35 * kDeg) < 2 * kDeg); // the main thoracic curve
    // ... and the table shows them.
    QTableWidget* table = panel->cobbTable();
    bool shown = false;
    for (int r = 0; r < table->rowCount(); ++r)
        shown |= table->item(r, 3)->text() == QStringLiteral("%1°").arg(largest / kDeg, 0, 'f', 1);
    QVERIFY(shown);

    // The fit: every marked vertebra within 2 mm of the known spine.
    QTest::mouseClick(panel->fitButton(), Qt::LeftButton);
    QVERIFY2(panel->fitResult().has_value(), qPrintable(panel->lastMessage()));
    QCOMPARE(panel->fitResult()->levels.size(), levels.size());
    double worst = 0;
    for (const auto& l : panel->fitResult()->levels) {
        const double d = (panel->fittedSpine()->vertebra(l.level).X_WV.translation() -
                          c.truth.vertebra(l.level).X_WV.translation())
                             .norm();
        worst = std::max(worst, d);
    }
    qInfo("[figures] fitted vertebra centres within %.2f mm of the known spine", worst * 1e3);
    QVERIFY(worst < 2e-3);
    QVERIFY(panel->fitLabel()->text().contains(QStringLiteral("17 vertebrae fitted")));
    QVERIFY(!panel->fitPicture()->pixmap().isNull());
    panel->imageView(Side::Coronal)->fitImage();
    panel->imageView(Side::Sagittal)->fitImage();
    QCoreApplication::processEvents();
    panel->grab().save(shotPath(QStringLiteral("radiograph_panel.png")));
    panel->imageView(Side::Coronal)->showAt({375, 700}, 1.0);
    QCoreApplication::processEvents();
    panel->grab().save(shotPath(QStringLiteral("radiograph_panel_zoomed.png")));

    // Apply: one undoable edit; the patient's spine now has the known curves.
    QVERIFY(panel->applyButton()->isEnabled());
    QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
    QCOMPARE(w.window->document()->undoStack()->count(), undoBefore + 1);
    const auto measured = eng::measureCoronalCurves(w.window->document()->anatomy(), 10 * kDeg);
    QVERIFY(!measured.empty());
    double main = 0;
    for (const auto& m : measured)
        main = std::max(main, m.cobb);
    qInfo("[figures] patient after Apply: largest coronal curve %.2f deg (known 35)", main / kDeg);
    QVERIFY(std::abs(main - largest) < 2 * kDeg);
    QCoreApplication::processEvents();
    w.window->grab().save(shotPath(QStringLiteral("radiograph_applied_window.png")));
    w.window->document()->undoStack()->undo();
    QCOMPARE(eng::specToJson(w.window->document()->spec()), before);
}

void RadiographGuiTest::badInputsAreRefusedAndNothingIsLost() {
    QTemporaryDir dir;
    const Case c = makeCase(dir.path());
    Window w = makeWindow(*m_spine);
    RadiographPanel* panel = w.panel;
    // Nothing loaded: fitting says what is missing.
    QVERIFY(!panel->fit());
    QVERIFY(panel->lastMessage().contains(QStringLiteral("Load both")));
    QVERIFY(panel->loadImage(Side::Coronal, c.apPath));
    // A click before calibration still marks (angles need no spacing).
    panel->setTarget(Side::Coronal, QStringLiteral("T8"), RadiographPanel::Endplate::Upper);
    const eng::ViewMarks truth = st::trueMarks(c.truth, {"T8"}, c.ap);
    clickImage(panel, Side::Coronal, truth[0].upper->p0);
    clickImage(panel, Side::Coronal, truth[0].upper->p1);
    QCOMPARE(panel->study().coronal.marks.size(), std::size_t(1));

    // A missing file, a corrupt file: refused with the reason, image and marks kept.
    QVERIFY(!panel->loadImage(Side::Coronal, dir.path() + QStringLiteral("/missing.png")));
    QVERIFY(panel->lastMessage().contains(QStringLiteral("could not be loaded")));
    QFile junk(dir.path() + QStringLiteral("/junk.png"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("\x89PNG\r\n\x1a\n this is not an image");
    junk.close();
    QVERIFY(!panel->loadImage(Side::Coronal, junk.fileName()));
    QVERIFY(panel->lastMessage().contains(QStringLiteral("junk.png")));
    QCOMPARE(panel->study().coronal.marks.size(), std::size_t(1));
    QVERIFY(panel->imageView(Side::Coronal)->hasImage());
    QCOMPARE(QString::fromStdString(panel->study().coronal.path), c.apPath);

    // A click outside the image: a message, no mark.
    auto* view = panel->imageView(Side::Coronal);
    view->showAt(QPointF(0, 0), 2.0);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->viewportPointOf({-20, -20}));
    QVERIFY(panel->lastMessage().contains(QStringLiteral("outside")));
    QCOMPARE(panel->study().coronal.marks.size(), std::size_t(1));

    // A DICOM without a usable pixel spacing (10 mm per pixel: no radiograph has that) loads,
    // and says it must be calibrated; fitting is refused.
    eng::GrayImage lat = st::renderRadiograph(c.truth, c.lateral, kWidth, kHeight, 5);
    lat.pixelSpacingX = lat.pixelSpacingY = 10e-3;
    const QString noSpacing = dir.path() + QStringLiteral("/no_spacing.dcm");
    eng::writeDicomSecondaryCapture(lat, noSpacing.toStdString());
    QVERIFY(panel->loadImage(Side::Sagittal, noSpacing));
    QVERIFY2(panel->lastMessage().contains(QStringLiteral("DICOM file carries no usable pixel "
                                                          "spacing")),
             qPrintable(panel->lastMessage()));
    QVERIFY(!panel->fit());
    QVERIFY(panel->lastMessage().contains(QStringLiteral("not calibrated")));
    // A marker too short to calibrate is refused; the image stays uncalibrated.
    panel->setMode(RadiographPanel::Mode::Calibrate);
    clickImage(panel, Side::Sagittal, {300, 300});
    clickImage(panel, Side::Sagittal, {301, 301});
    QVERIFY(panel->lastMessage().contains(QStringLiteral("Calibration refused")));
    QVERIFY(!panel->study().sagittal.calibrated());
    // Undo of the one mark.
    panel->undoLastMark(Side::Coronal);
    QVERIFY(panel->study().coronal.marks.empty());
    QCOMPARE(panel->targetLevel(Side::Coronal), QStringLiteral("T8"));
}

void RadiographGuiTest::studySavesAndReloadsWithMarks() {
    QTemporaryDir dir;
    const Case c = makeCase(dir.path());
    Window w = makeWindow(*m_spine);
    RadiographPanel* panel = w.panel;
    QVERIFY(panel->loadImage(Side::Coronal, c.apPath));
    QVERIFY(panel->loadImage(Side::Sagittal, c.latPath));
    panel->setMode(RadiographPanel::Mode::Calibrate);
    clickImage(panel, Side::Coronal, {100, 1900});
    clickImage(panel, Side::Coronal, {350, 1900});
    markLevels(panel, Side::Coronal, st::trueMarks(c.truth, {"T6", "T7", "T8"}, c.ap), 3);
    const std::string saved = eng::radiographStudyToJson(panel->study());

    Window other = makeWindow(*m_spine);
    QVERIFY(other.panel->setStudy(eng::radiographStudyFromJson(saved, "project")));
    QCOMPARE(eng::radiographStudyToJson(other.panel->study()), saved);
    QVERIFY(other.panel->imageView(Side::Coronal)->hasImage());
    QCOMPARE(other.panel->cobbCurves(Side::Coronal).size(),
             panel->cobbCurves(Side::Coronal).size());
    // The images moved away: the marks and calibration are kept, the reason is shown.
    QVERIFY(QFile::remove(c.apPath));
    Window third = makeWindow(*m_spine);
    QVERIFY(!third.panel->setStudy(eng::radiographStudyFromJson(saved, "project")));
    QCOMPARE(third.panel->study().coronal.marks.size(), std::size_t(3));
    QVERIFY(third.panel->study().coronal.calibrated());
    QVERIFY(third.panel->infoLabel(Side::Coronal)->text().contains(QStringLiteral("not found")));
}

void RadiographGuiTest::scannedVertebraImportAppliesOneUndoableEdit() {
    QTemporaryDir dir;
    Window w = makeWindow(*m_spine);
    auto* doc = w.window->document();
    // The "scan": the template's L3 surface 8 % larger, moved and turned, written in millimetres.
    const eng::Vertebra& l3 = doc->anatomy().vertebra("L3");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.rotate(Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
    pose.translation() = Eigen::Vector3d(0.01, -0.005, 0.008);
    eng::TriMesh scan = eng::levelMesh(l3, eng::MeshResolution::coarse())
                            .transformed(pose * Eigen::Isometry3d(Eigen::Scaling(1.08)));
    const QString path = dir.path() + QStringLiteral("/l3_scan.stl");
    eng::writeStl(scan, path.toStdString(), 1000.0);
    const std::string before = eng::specToJson(doc->spec());
    const int undoBefore = doc->undoStack()->count();

    spine::widgets::ScanImportDialog dialog(doc, w.window.get());
    dialog.show();
    dialog.setFile(path);
    dialog.setLevel(QStringLiteral("L3"));
    QVERIFY2(dialog.readFile(), qPrintable(dialog.lastMessage()));
    QVERIFY2(dialog.unitsText().contains(QStringLiteral("millimetres")),
             qPrintable(dialog.unitsText()));
    QVERIFY(dialog.reportText().contains(QStringLiteral("STL"), Qt::CaseInsensitive));
    QVERIFY2(dialog.registerScan(), qPrintable(dialog.lastMessage()));
    QVERIFY(dialog.changesTable()->rowCount() > 0);
    QVERIFY(dialog.applyButton()->isEnabled());
    QCoreApplication::processEvents();
    dialog.grab().save(shotPath(QStringLiteral("scan_import_dialog.png")));
    const double heightBefore = doc->spec().level("L3").dims.meanBodyHeight();
    QVERIFY2(dialog.apply(), qPrintable(dialog.lastMessage()));
    QCOMPARE(doc->undoStack()->count(), undoBefore + 1);
    const double ratio = doc->spec().level("L3").dims.meanBodyHeight() / heightBefore;
    qInfo("[figures] scanned L3 (template x 1.08): body height x %.3f, span x %.3f", ratio,
          doc->spec().level("L3").dims.transverseProcessSpan /
              eng::defaultSpineSpec().level("L3").dims.transverseProcessSpan);
    QVERIFY(std::abs(ratio - 1.08) < 0.03);
    // Other levels untouched.
    QCOMPARE(doc->spec().level("L2").dims.bodyHeightAnterior,
             eng::defaultSpineSpec().level("L2").dims.bodyHeightAnterior);
    doc->undoStack()->undo();
    QCOMPARE(eng::specToJson(doc->spec()), before);
}

void RadiographGuiTest::scanImportRefusesBadFiles() {
    QTemporaryDir dir;
    Window w = makeWindow(*m_spine);
    auto* doc = w.window->document();
    const std::string before = eng::specToJson(doc->spec());
    spine::widgets::ScanImportDialog dialog(doc, w.window.get());
    // Corrupt file.
    const QString bad = dir.path() + QStringLiteral("/broken.stl");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("solid broken\n facet normal 0 0 1\n outer loop\n vertex 1 2");
    f.close();
    dialog.setFile(bad);
    QVERIFY(!dialog.readFile());
    QVERIFY2(dialog.lastMessage().contains(QStringLiteral("refused")),
             qPrintable(dialog.lastMessage()));
    QVERIFY(!dialog.applyButton()->isEnabled());
    QVERIFY(!dialog.apply());
    // A mesh in metres whose size fits no unit once the user forces millimetres: refused; the
    // detected units are right.
    const eng::TriMesh l3 =
        eng::levelMesh(doc->anatomy().vertebra("L3"), eng::MeshResolution::coarse());
    const QString metres = dir.path() + QStringLiteral("/l3_metres.obj");
    eng::writeObj(l3, metres.toStdString(), 1.0);
    dialog.setFile(metres);
    QVERIFY(dialog.readFile());
    QVERIFY2(dialog.unitsText().contains(QStringLiteral("Detected <b>metres</b>")),
             qPrintable(dialog.unitsText()));
    // Forcing millimetres on it makes a 0.1 mm "vertebra": refused, saying why.
    dialog.setUnits(eng::MeshUnits::Millimetres);
    QVERIFY(!dialog.readFile());
    QVERIFY2(dialog.unitsText().contains(QStringLiteral("chosen")), qPrintable(dialog.unitsText()));
    QVERIFY2(dialog.lastMessage().contains(QStringLiteral("Choose the units")),
             qPrintable(dialog.lastMessage()));
    QVERIFY(!dialog.registerScan());
    QCOMPARE(eng::specToJson(doc->spec()), before);
}

void RadiographGuiTest::patientPanelShowsNormalRangesAndBending() {
    using PP = spine::widgets::PatientPanel;
    Window w = makeWindow(*m_spine);
    PP* panel = w.window->patientPanel();
    panel->setMessageBoxesEnabled(false);
    // Normal ranges beside the sagittal angles, with their sources in the tooltip.
    QCOMPARE(panel->normalLabel(PP::SagittalField::ThoracicKyphosis)->text(),
             QStringLiteral("20–50°"));
    const QString tip = panel->normalLabel(PP::SagittalField::ThoracicKyphosis)->toolTip();
    QVERIFY2(tip.contains(QStringLiteral("T5–T12")) && tip.contains(QStringLiteral("Lenke")),
             qPrintable(tip));
    QVERIFY(panel->normalRange(PP::SagittalField::LumbarLordosis).has_value());
    QVERIFY(panel->normalLabel(PP::SagittalField::PelvicIncidence)
                ->text()
                .contains(QStringLiteral("32")));
    // A kyphosis of 70 degrees is flagged as outside the range; 40 is not.
    QVERIFY(panel->setSagittal(PP::SagittalField::ThoracicKyphosis, 70));
    QVERIFY(panel->measuredLabel(PP::SagittalField::ThoracicKyphosis)
                ->toolTip()
                .contains(QStringLiteral("Outside")));
    QVERIFY(panel->setSagittal(PP::SagittalField::ThoracicKyphosis, 40));
    QVERIFY(panel->measuredLabel(PP::SagittalField::ThoracicKyphosis)
                ->toolTip()
                .contains(QStringLiteral("Within")));

    // A right main thoracic curve (major) and a left lumbar curve of 35 degrees: whether the
    // lumbar curve is structural depends on its side-bending Cobb angle (Lenke 2001: >= 25).
    eng::CoronalCurve mt{"T5", "T8", "T12", 50 * kDeg, eng::CurveSide::Right, 0, 0};
    eng::CoronalCurve tl{"T12", "L2", "L4", 35 * kDeg, eng::CurveSide::Left, 0, 0};
    QVERIFY(panel->addCurve(mt));
    QVERIFY(panel->addCurve(tl));
    const QString lenke = QStringLiteral("Lenke type");
    QVERIFY2(panel->measuresView()->valueOf(lenke).contains(QStringLiteral("side-bending")),
             qPrintable(panel->measuresView()->valueOf(lenke)));
    panel->bendingSpin(PP::BendingCurve::ThoracolumbarLumbar)->setValue(15);
    QVERIFY2(panel->measuresView()->valueOf(lenke).startsWith(QLatin1Char('1')),
             qPrintable(panel->measuresView()->valueOf(lenke)));
    panel->bendingSpin(PP::BendingCurve::ThoracolumbarLumbar)->setValue(30);
    QVERIFY2(panel->measuresView()->valueOf(lenke).startsWith(QLatin1Char('3')),
             qPrintable(panel->measuresView()->valueOf(lenke)));
    QVERIFY(panel->bendingCobbs().thoracolumbarLumbar.has_value());
    QVERIFY(!panel->bendingCobbs().mainThoracic.has_value()); // "not measured"
    panel->resize(520, 1500);
    panel->grab().save(shotPath(QStringLiteral("patient_panel.png")));
}

int main(int argc, char** argv) {
    return spine::tests::runGuiTests<RadiographGuiTest>("spinelab_radiograph_tests", argc, argv);
}
#include "test_radiograph_gui.moc"
