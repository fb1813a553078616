// GUI tests under Xvfb: the main window renders the spine (and matches stored baselines),
// picking and tree selection are synchronised, screenshots are written.
//
// Regenerate the baselines (then LOOK at them) with:
//   SPINELAB_UPDATE_BASELINES=1 xvfb-run -a -s "-screen 0 1600x1000x24" spinelab_gui_tests
#include "app/main_window.h"
#include "app/screenshot_mode.h"
#include "gui_test_window.h"
#include "image_compare.h"
#include "widgets/gl_check.h"
#include "widgets/model_tree.h"
#include "widgets/properties_panel.h"
#include "widgets/spine_view.h"

#include <QApplication>
#include <QDir>
#include <QImageReader>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

using spine::widgets::SpineSelection;
using spine::widgets::SpineView;
using spine::widgets::StandardView;

namespace {

/// Size of the baseline images (device pixels).
const QSize kBaselineSize(800, 900);
/// Tolerances: llvmpipe is deterministic on one machine; these leave room for small driver or
/// mesh-tessellation changes while catching a missing, moved or recoloured spine.
constexpr double kMaxMeanAbsDiff = 4.0;
constexpr double kMaxFractionDiffering = 0.02;

} // namespace

class SpineGuiTest : public QObject, public spine::tests::MainWindowTest {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase();

    void mainWindowRendersSpine();
    void baselineAnterior() { compareBaseline(StandardView::Anterior); }
    void baselineLeft() { compareBaseline(StandardView::Left); }
    void baselinePosterior() { compareBaseline(StandardView::Posterior); }
    void baselineSuperior() { compareBaseline(StandardView::Superior); }
    void clickSelectsLevelInTree();
    void treeSelectionHighlightsInView();
    void discPickAndProperties();
    void standardViewCameras();
    void mouseRotatesPansAndZooms();
    void screenshotWritesPng();
    void settingsRestoreLayoutAndToggles();
    void openGlCheckExplainsOffscreen();

private:
    void compareBaseline(StandardView view);
    int levelIndex(const char* name) const;
};

void SpineGuiTest::initTestCase() {
    initMainWindowTests();          // QSettings go to a test location
    openMainWindow(Wait::Rendered); // one window for all the tests
}

void SpineGuiTest::cleanupTestCase() {
    m_window.reset();
}

int SpineGuiTest::levelIndex(const char* name) const {
    return m_spine->anatomy.indexOf(name);
}

void SpineGuiTest::mainWindowRendersSpine() {
    SpineView* view = m_window->view();
    QVERIFY(view->hasSpine());
    QCOMPARE(m_window->modelTree()->topLevelItemCount(), 5); // 4 region groups + discs
    view->setStandardView(StandardView::Anterior);
    const QImage image = view->renderImage();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), view->size() * view->devicePixelRatioF());
    // The spine stands in the middle third of the view, top to bottom.
    const int w = image.width();
    const int h = image.height();
    const double centre =
        spine::tests::boneFraction(image, QRect(w / 3, h / 10, w / 3, 8 * h / 10));
    const double leftEdge = spine::tests::boneFraction(image, QRect(0, h / 4, w / 12, h / 4));
    QVERIFY2(centre > 0.08,
             qPrintable(QStringLiteral("bone fraction in the centre %1").arg(centre)));
    QVERIFY2(leftEdge < 0.01, qPrintable(QStringLiteral("bone at the left edge %1").arg(leftEdge)));
    // Bone from top to bottom: the cervical, thoracic and lumbo-sacral thirds of the column.
    for (int third = 0; third < 3; ++third) {
        const QRect band(w / 4, h / 20 + third * 3 * h / 10, w / 2, 3 * h / 10);
        const double f = spine::tests::boneFraction(image, band);
        QVERIFY2(f > 0.02,
                 qPrintable(QStringLiteral("bone fraction %1 in third %2").arg(f).arg(third)));
    }
}

void SpineGuiTest::compareBaseline(StandardView view) {
    const QString name = spine::widgets::standardViewName(view);
    spine::app::ScreenshotRequest req;
    req.view = view;
    req.size = kBaselineSize;
    req.outputPath = m_tmp.filePath(name + QStringLiteral(".png"));
    QString error;
    QCOMPARE(spine::app::runScreenshot(*m_spine, req, &error), 0);
    const QImage actual(req.outputPath);
    QVERIFY(!actual.isNull());
    QCOMPARE(actual.size(), kBaselineSize);

    const QString baselinePath =
        QDir(QStringLiteral(SPINELAB_GUI_BASELINES)).filePath(name + QStringLiteral(".png"));
    if (qEnvironmentVariableIsSet("SPINELAB_UPDATE_BASELINES")) {
        QDir().mkpath(QStringLiteral(SPINELAB_GUI_BASELINES));
        QVERIFY(actual.save(baselinePath, "PNG"));
        QSKIP(qPrintable(QStringLiteral("baseline written: ") + baselinePath));
    }
    const QImage baseline(baselinePath);
    QVERIFY2(!baseline.isNull(), qPrintable(QStringLiteral("missing baseline ") + baselinePath));
    const spine::tests::ImageDifference diff = spine::tests::compareImages(actual, baseline);
    if (!diff.comparable || diff.meanAbsDiff > kMaxMeanAbsDiff ||
        diff.fractionDiffering > kMaxFractionDiffering) {
        const QString kept = QDir::temp().filePath(QStringLiteral("spinelab-failed-") + name +
                                                   QStringLiteral(".png"));
        actual.save(kept, "PNG");
        QFAIL(qPrintable(QStringLiteral("%1 view differs from %2: %3 (rendered image kept at %4)")
                             .arg(name, baselinePath, diff.describe(), kept)));
    }
}

void SpineGuiTest::clickSelectsLevelInTree() {
    SpineView* view = m_window->view();
    m_window->select(SpineSelection::none());
    view->setStandardView(StandardView::Anterior);
    QCoreApplication::processEvents();
    const int l3 = levelIndex("L3");
    QVERIFY(l3 >= 0);
    const QPointF p = view->projectToWidget(m_spine->anatomy.vertebrae[l3].X_WV.translation());
    QVERIFY2(view->rect().contains(p.toPoint()), "L3 body centre projects outside the view");
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QCOMPARE(view->selection(), SpineSelection::level(l3));
    QCOMPARE(m_window->modelTree()->selection(), SpineSelection::level(l3));
    QTreeWidgetItem* current = m_window->modelTree()->currentItem();
    QVERIFY(current != nullptr);
    QCOMPARE(current->text(0), QStringLiteral("L3"));
    QCOMPARE(m_window->propertiesPanel()->valueOf(QStringLiteral("Name")), QStringLiteral("L3"));
    QCOMPARE(SpineView::actorColor(view->levelActor(l3)), SpineView::highlightColor());

    // A click on empty background clears the selection everywhere.
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(5, view->height() / 2));
    QCOMPARE(view->selection(), SpineSelection::none());
    QCOMPARE(m_window->modelTree()->selection(), SpineSelection::none());
    QCOMPARE(SpineView::actorColor(view->levelActor(l3)),
             SpineView::regionColor(spine::engine::Region::Lumbar));
}

void SpineGuiTest::treeSelectionHighlightsInView() {
    SpineView* view = m_window->view();
    spine::widgets::ModelTree* tree = m_window->modelTree();
    const int t8 = levelIndex("T8");
    const int c5 = levelIndex("C5");
    QTreeWidgetItem* item = tree->itemFor(SpineSelection::level(t8));
    QVERIFY(item != nullptr);
    tree->setCurrentItem(item); // as a user clicking the row
    QCOMPARE(view->selection(), SpineSelection::level(t8));
    QCOMPARE(SpineView::actorColor(view->levelActor(t8)), SpineView::highlightColor());
    QCOMPARE(SpineView::actorColor(view->levelActor(c5)),
             SpineView::regionColor(spine::engine::Region::Cervical));
    QCOMPARE(m_window->propertiesPanel()->valueOf(QStringLiteral("Name")), QStringLiteral("T8"));

    tree->setCurrentItem(tree->itemFor(SpineSelection::level(c5)));
    QCOMPARE(SpineView::actorColor(view->levelActor(c5)), SpineView::highlightColor());
    QCOMPARE(SpineView::actorColor(view->levelActor(t8)),
             SpineView::regionColor(spine::engine::Region::Thoracic));

    // The highlight shows in the rendered image: orange pixels near C5's body.
    view->setStandardView(StandardView::Anterior);
    const QImage image = view->renderImage();
    const QPointF p = view->projectToWidget(m_spine->anatomy.vertebrae[c5].X_WV.translation());
    const QPoint d = (p * view->devicePixelRatioF()).toPoint();
    const QColor c = image.pixelColor(d);
    QVERIFY2(c.red() > 150 && c.green() < c.red() - 40 && c.blue() < 90,
             qPrintable(QStringLiteral("pixel at C5 is %1").arg(c.name())));
}

void SpineGuiTest::discPickAndProperties() {
    SpineView* view = m_window->view();
    view->setStandardView(StandardView::Anterior);
    QCoreApplication::processEvents();
    const auto& spine = m_spine->anatomy;
    int disc = -1;
    for (std::size_t i = 0; i < spine.discs.size(); ++i)
        if (spine.discs[i].name == "L3-L4")
            disc = static_cast<int>(i);
    QVERIFY(disc >= 0);
    const auto& d = spine.discs[static_cast<std::size_t>(disc)];
    const Eigen::Vector3d centre = 0.5 * (spine.vertebrae[d.upper].lowerWorld().centre +
                                          spine.vertebrae[d.lower].upperWorld().centre);
    const QPointF p = view->projectToWidget(centre);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QCOMPARE(view->selection(), SpineSelection::disc(disc));
    QCOMPARE(m_window->modelTree()->selection(), SpineSelection::disc(disc));
    QCOMPARE(m_window->propertiesPanel()->valueOf(QStringLiteral("Name")), QStringLiteral("L3-L4"));
    QVERIFY(!m_window->propertiesPanel()->valueOf(QStringLiteral("Mid-height")).isEmpty());
    QCOMPARE(SpineView::actorColor(view->discActor(disc)), SpineView::highlightColor());

    // Level properties list the dimensions in mm and the landmarks in mm.
    m_window->select(SpineSelection::level(levelIndex("L4")));
    const QString text = m_window->propertiesPanel()->toPlainText();
    QVERIFY(text.contains(QStringLiteral("Upper endplate width")));
    QVERIFY(text.contains(QStringLiteral(" mm")));
    QVERIFY(text.contains(QStringLiteral("E  spinous process tip")));
    m_window->select(SpineSelection::none());
}

void SpineGuiTest::standardViewCameras() {
    SpineView* view = m_window->view();
    vtkCamera* cam = view->renderer()->GetActiveCamera();
    const struct {
        StandardView view;
        double dop[3]; // direction of projection: from the camera into the scene
        double up[3];
    } kCases[] = {
        {StandardView::Anterior, {-1, 0, 0}, {0, 1, 0}},
        {StandardView::Posterior, {1, 0, 0}, {0, 1, 0}},
        {StandardView::Left, {0, 0, 1}, {0, 1, 0}},
        {StandardView::Right, {0, 0, -1}, {0, 1, 0}},
        {StandardView::Superior, {0, -1, 0}, {1, 0, 0}},
    };
    for (const auto& c : kCases) {
        view->setStandardView(c.view);
        double dop[3];
        double up[3];
        cam->GetDirectionOfProjection(dop);
        cam->GetViewUp(up);
        for (int k = 0; k < 3; ++k) {
            QVERIFY(std::abs(dop[k] - c.dop[k]) < 1e-6);
            QVERIFY(std::abs(up[k] - c.up[k]) < 1e-6);
        }
    }
    // In the anterior view the patient's right (+Z) is on the viewer's left.
    view->setStandardView(StandardView::Anterior);
    const Eigen::Vector3d hip(0, 0.2, 0);
    const QPointF right = view->projectToWidget(hip + Eigen::Vector3d(0, 0, 0.1));
    const QPointF left = view->projectToWidget(hip - Eigen::Vector3d(0, 0, 0.1));
    QVERIFY(right.x() < left.x());
}

void SpineGuiTest::mouseRotatesPansAndZooms() {
    SpineView* view = m_window->view();
    vtkCamera* cam = view->renderer()->GetActiveCamera();
    auto dop = [cam] {
        double d[3];
        cam->GetDirectionOfProjection(d);
        return Eigen::Vector3d(d[0], d[1], d[2]);
    };
    auto focal = [cam] {
        double f[3];
        cam->GetFocalPoint(f);
        return Eigen::Vector3d(f[0], f[1], f[2]);
    };
    const QPoint c = view->rect().center();
    const auto drag = [view, c](Qt::MouseButton button, Qt::KeyboardModifiers mods, QPoint delta) {
        QTest::mousePress(view, button, mods, c);
        // Moves with the button held (QTest::mouseMove does not carry the button state).
        for (int i = 1; i <= 10; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(c + delta * i / 10),
                             view->mapToGlobal(QPointF(c + delta * i / 10)), Qt::NoButton, button,
                             mods);
            QCoreApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, button, mods, c + delta);
    };

    // Left drag rotates: the view direction turns, and it is not a click (no selection).
    view->setStandardView(StandardView::Anterior);
    m_window->select(SpineSelection::none());
    const Eigen::Vector3d before = dop();
    drag(Qt::LeftButton, Qt::NoModifier, QPoint(120, 0));
    QVERIFY2(dop().dot(before) < 0.99, "left drag did not rotate the camera");
    QCOMPARE(view->selection(), SpineSelection::none());

    // Shift + left drag pans: the focal point moves, the direction stays.
    view->setStandardView(StandardView::Anterior);
    const Eigen::Vector3d f0 = focal();
    drag(Qt::LeftButton, Qt::ShiftModifier, QPoint(0, 80));
    QVERIFY2((focal() - f0).norm() > 1.0, "shift + left drag did not pan");
    QVERIFY(dop().dot(Eigen::Vector3d(-1, 0, 0)) > 0.999);

    // Middle drag pans too.
    view->setStandardView(StandardView::Anterior);
    drag(Qt::MiddleButton, Qt::NoModifier, QPoint(60, 0));
    QVERIFY2((focal() - f0).norm() > 1.0, "middle drag did not pan");

    // The wheel zooms: the camera comes closer to the focal point.
    view->setStandardView(StandardView::Anterior);
    const double d0 = cam->GetDistance();
    QWheelEvent wheel(QPointF(c), view->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(view, &wheel);
    QVERIFY2(cam->GetDistance() < d0 * 0.99, "wheel did not zoom in");
    view->setStandardView(StandardView::Anterior);
}

void SpineGuiTest::screenshotWritesPng() {
    const QString path = m_tmp.filePath(QStringLiteral("window.png"));
    QString error;
    QVERIFY2(m_window->view()->saveScreenshot(path, &error), qPrintable(error));
    QImageReader reader(path);
    QCOMPARE(reader.format(), QByteArray("png"));
    QCOMPARE(reader.size(), m_window->view()->size() * m_window->view()->devicePixelRatioF());
    QVERIFY(!m_window->view()->saveScreenshot(QStringLiteral("/nonexistent-dir/x.png"), &error));
    QVERIFY(!error.isEmpty());
}

void SpineGuiTest::settingsRestoreLayoutAndToggles() {
    {
        spine::app::MainWindow first(*m_spine);
        first.show();
        QVERIFY(QTest::qWaitForWindowExposed(&first));
        first.setLandmarksShown(true);
        first.resize(1111, 777);
        QCoreApplication::processEvents();
        QVERIFY(first.close()); // saves geometry, dock layout and view toggles
    }
    spine::app::MainWindow second(*m_spine);
    QVERIFY(!second.view()->landmarksVisible());
    second.restoreSettings();
    QVERIFY(second.view()->landmarksVisible());
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    QCOMPARE(second.size(), QSize(1111, 777));
    second.setLandmarksShown(false);
    QVERIFY(second.close());
}

void SpineGuiTest::openGlCheckExplainsOffscreen() {
    // Under Xvfb a context exists; the message for a platform without GL is checked by the
    // gui.spinelab_offscreen_says_no_opengl test. Here: a usable context is reported as such.
    QVERIFY(spine::widgets::checkOpenGL().isEmpty());
    QVERIFY(m_window->view()->renderingError().isEmpty());
}

int main(int argc, char** argv) {
    return spine::tests::runGuiTests<SpineGuiTest>("spinelab_gui_tests", argc, argv);
}

#include "test_spine_gui.moc"
