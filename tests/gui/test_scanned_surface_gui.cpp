// A scanned vertebra drawn in place of its template mesh: imported through the dialog,
// one undoable edit, saved with the project as a file reference and drawn again when the project
// is opened; a moved or changed file is reported, the template drawn and the reference kept.
#include "app/main_window.h"
#include "app/radiograph_tools.h"
#include "app/spine_document.h"
#include "app/spine_loading.h"
#include "engine/anatomy/spec_json.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/io/mesh_import.h"
#include "engine/project/project.h"
#include "engine/project/surface_export.h"
#include "gui_test_window.h"
#include "widgets/gl_check.h"
#include "widgets/properties_panel.h"
#include "widgets/scan_import_dialog.h"
#include "widgets/spine_view.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>

#include <memory>
#include <numbers>

using spine::app::MainWindow;
namespace eng = spine::engine;
namespace wd = spine::widgets;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

QString shotPath(const QString& name) {
    const QByteArray dir = qgetenv("SPINELAB_SHOTS");
    return (dir.isEmpty() ? QDir::tempPath() : QString::fromLocal8Bit(dir)) + QLatin1Char('/') +
           name;
}

/// A "scan" of L3 as a scanner would write it: the template's surface 6 % larger, turned and moved
/// into the scanner's frame, in millimetres.
QString writeL3Scan(const eng::SpineAnatomy& spine, const QString& dir, double scale = 1.06) {
    const eng::Vertebra& l3 = spine.vertebra("L3");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.rotate(Eigen::AngleAxisd(9 * kDeg, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
    pose.translation() = Eigen::Vector3d(0.008, -0.004, 0.006);
    const eng::TriMesh scan = eng::levelMesh(l3, eng::MeshResolution::coarse())
                                  .transformed(pose * Eigen::Isometry3d(Eigen::Scaling(scale)));
    const QString path = dir + QStringLiteral("/l3_scan.stl");
    eng::writeStl(scan, path.toStdString(), 1000.0);
    return path;
}

/// Runs File ▸ Import Scanned Vertebra… on `path` for L3 and returns the registered mesh.
std::shared_ptr<const eng::TriMesh> importL3(MainWindow* w, const QString& path) {
    wd::ScanImportDialog dialog(w->document(), w);
    dialog.setFile(path);
    dialog.setLevel(QStringLiteral("L3"));
    if (!dialog.readFile() || !dialog.registerScan()) {
        qWarning("%s", qPrintable(dialog.lastMessage()));
        return nullptr;
    }
    auto mesh = std::make_shared<const eng::TriMesh>(dialog.scanned()->meshLocal);
    if (!dialog.apply()) {
        qWarning("%s", qPrintable(dialog.lastMessage()));
        return nullptr;
    }
    return mesh;
}

bool sameMesh(const eng::TriMesh& a, const eng::TriMesh& b) {
    if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles)
        return false;
    for (std::size_t i = 0; i < a.vertices.size(); ++i)
        if (a.vertices[i] != b.vertices[i])
            return false;
    return true;
}

int levelIndex(MainWindow* w, const char* name) {
    return w->document()->anatomy().indexOf(name);
}

} // namespace

class ScannedSurfaceGuiTest : public QObject, public spine::tests::MainWindowTest {
    Q_OBJECT
private slots:
    void initTestCase() { initMainWindowTests(); }
    void init() { openMainWindow(Wait::Exposed); }
    void cleanup() { closeMainWindow(); }
    void scanIsDrawnInPlaceOfTheTemplateAsOneUndoableEdit();
    void scanIsSavedAndDrawnAgainWhenTheProjectOpens();
    void useTemplateSurfaceIsOneUndoableStep();
    void movedOrChangedScanFileIsReportedAndTheReferenceKept();
    void exportSurfacesWritesTheScanAndAsksBeforeReplacing();
};

void ScannedSurfaceGuiTest::scanIsDrawnInPlaceOfTheTemplateAsOneUndoableEdit() {
    QTemporaryDir dir;
    MainWindow* w = m_window.get();
    auto* doc = w->document();
    wd::SpineView* view = w->view();
    const int l3 = levelIndex(w, "L3");
    QVERIFY(l3 >= 0);
    const auto templateMesh = view->shownLevelMesh(l3);
    QVERIFY(!view->showsScannedSurface(l3));
    const int undoBefore = doc->undoStack()->count();

    const auto registered = importL3(w, writeL3Scan(doc->anatomy(), dir.path()));
    QVERIFY(registered != nullptr);
    // One edit: the dimensions and the surface together.
    QCOMPARE(doc->undoStack()->count(), undoBefore + 1);
    QCOMPARE(doc->project().scannedSurfaces.size(), std::size_t{1});
    QCOMPARE(doc->project().scannedSurfaces[0].level, std::string("L3"));
    QVERIFY(view->showsScannedSurface(l3));
    QVERIFY(sameMesh(*view->shownLevelMesh(l3), *registered));
    // Its neighbours keep their template meshes.
    QVERIFY(!view->showsScannedSurface(levelIndex(w, "L2")));
    // The drawn actor is the scan (mm in the view).
    auto* poly = vtkPolyData::SafeDownCast(view->levelActor(l3)->GetMapper()->GetInput());
    QCOMPARE(poly->GetNumberOfPoints(), static_cast<vtkIdType>(registered->vertices.size()));
    // The properties of L3 say where its surface comes from.
    w->select(wd::SpineSelection::level(l3));
    QVERIFY2(w->propertiesPanel()
                 ->valueOf(QStringLiteral("Surface"))
                 .contains(QStringLiteral("l3_scan.stl")),
             qPrintable(w->propertiesPanel()->valueOf(QStringLiteral("Surface"))));
    view->setStandardView(wd::StandardView::Left);
    QCoreApplication::processEvents();
    w->grab().save(shotPath(QStringLiteral("scanned_l3_window.png")));
    // The File menu with L3 selected: the scan tools, enabled as they apply.
    QMenu* file = w->fileMenu();
    file->popup(w->mapToGlobal(QPoint(10, 10)));
    QVERIFY(QTest::qWaitForWindowExposed(file));
    QVERIFY(w->radiographTools()->useTemplateSurfaceAction()->isEnabled());
    file->grab().save(shotPath(QStringLiteral("scanned_l3_file_menu.png")));
    file->hide();

    // Undo: the template mesh again (the same cached mesh, nothing re-generated); redo: the scan.
    doc->undoStack()->undo();
    QVERIFY(!view->showsScannedSurface(l3));
    QVERIFY(doc->project().scannedSurfaces.empty());
    QCOMPARE(view->shownLevelMesh(l3)->vertices.size(), templateMesh->vertices.size());
    QVERIFY(w->propertiesPanel()
                ->valueOf(QStringLiteral("Surface"))
                .contains(QStringLiteral("Template")));
    doc->undoStack()->redo();
    QVERIFY(view->showsScannedSurface(l3));
    QVERIFY(sameMesh(*view->shownLevelMesh(l3), *registered));
}

void ScannedSurfaceGuiTest::scanIsSavedAndDrawnAgainWhenTheProjectOpens() {
    QTemporaryDir dir;
    const QString project = dir.path() + QStringLiteral("/patient.spinelab");
    std::shared_ptr<const eng::TriMesh> registered;
    std::string specAfter;
    {
        auto w = spine::tests::showMainWindow(*m_spine);
        registered = importL3(w.get(), writeL3Scan(w->document()->anatomy(), dir.path()));
        QVERIFY(registered != nullptr);
        specAfter = eng::specToJson(w->document()->spec());
        QString error;
        QVERIFY2(w->document()->saveAs(project, &error), qPrintable(error));
    }
    // The file holds a reference (not the mesh) with the units, placement and fingerprint.
    const eng::Project saved = eng::loadProject(project.toStdString());
    QCOMPARE(saved.scannedSurfaces.size(), std::size_t{1});
    const eng::ScannedSurfaceRef& ref = saved.scannedSurfaces[0];
    QCOMPARE(ref.units, eng::MeshUnits::Millimetres);
    QVERIFY(ref.file.is_absolute());
    QVERIFY(ref.fileBytes > 0);

    // A new window opens it: L3 is drawn with the same surface, bit for bit.
    MainWindow* w = m_window.get();
    QVERIFY2(w->openFile(project), qPrintable(w->lastError()));
    QVERIFY(w->document()->surfaceProblems().isEmpty());
    QCOMPARE(eng::specToJson(w->document()->spec()), specAfter);
    const int l3 = levelIndex(w, "L3");
    QVERIFY(w->view()->showsScannedSurface(l3));
    QVERIFY(sameMesh(*w->view()->shownLevelMesh(l3), *registered));
    QVERIFY(!w->document()->isModified());
    // Saving again writes the same reference.
    QString error;
    QVERIFY2(w->document()->save(&error), qPrintable(error));
    QVERIFY(eng::loadProject(project.toStdString()).scannedSurfaces[0] == ref);
}

void ScannedSurfaceGuiTest::useTemplateSurfaceIsOneUndoableStep() {
    QTemporaryDir dir;
    MainWindow* w = m_window.get();
    auto* doc = w->document();
    auto* tools = w->radiographTools();
    QVERIFY(importL3(w, writeL3Scan(doc->anatomy(), dir.path())) != nullptr);
    const std::string specWithScan = eng::specToJson(doc->spec());
    const int l3 = levelIndex(w, "L3");

    // Nothing selected: refused with a message, nothing changes.
    w->select(wd::SpineSelection::none());
    QVERIFY(!tools->useTemplateSurfaceForSelection());
    QVERIFY(w->view()->showsScannedSurface(l3));
    // A level without a scan: refused.
    w->select(wd::SpineSelection::level(levelIndex(w, "L2")));
    QVERIFY(!tools->useTemplateSurfaceForSelection());

    w->select(wd::SpineSelection::level(l3));
    QCoreApplication::processEvents();
    QVERIFY(tools->useTemplateSurfaceAction()->isEnabled());
    QVERIFY(tools->useTemplateSurfaceAction()->text().contains(QStringLiteral("L3")));
    QVERIFY(w->fileMenu()->actions().contains(tools->useTemplateSurfaceAction()));
    const int undoBefore = doc->undoStack()->count();
    tools->useTemplateSurfaceAction()->trigger();
    QCOMPARE(doc->undoStack()->count(), undoBefore + 1);
    QVERIFY(!w->view()->showsScannedSurface(l3));
    QVERIFY(doc->project().scannedSurfaces.empty());
    // The scan's dimensions stay: only the drawn surface changed.
    QCOMPARE(eng::specToJson(doc->spec()), specWithScan);
    QVERIFY(!tools->useTemplateSurfaceAction()->isEnabled());
    doc->undoStack()->undo();
    QVERIFY(w->view()->showsScannedSurface(l3));
    QCOMPARE(doc->project().scannedSurfaces.size(), std::size_t{1});
}

void ScannedSurfaceGuiTest::movedOrChangedScanFileIsReportedAndTheReferenceKept() {
    QTemporaryDir dir;
    const QString project = dir.path() + QStringLiteral("/patient.spinelab");
    QString scanPath;
    {
        auto w = spine::tests::showMainWindow(*m_spine);
        scanPath = writeL3Scan(w->document()->anatomy(), dir.path());
        QVERIFY(importL3(w.get(), scanPath) != nullptr);
        QString error;
        QVERIFY2(w->document()->saveAs(project, &error), qPrintable(error));
    }
    const eng::ScannedSurfaceRef ref = eng::loadProject(project.toStdString()).scannedSurfaces[0];

    // Another scan written over the file.
    {
        QString error;
        const auto loaded = spine::app::loadSpine(QString(), &error);
        writeL3Scan(loaded->anatomy, dir.path(), 1.1);
    }
    MainWindow* w = m_window.get();
    QVERIFY2(w->openFile(project), qPrintable(w->lastError()));
    const QStringList problems = w->document()->surfaceProblems();
    QCOMPARE(problems.size(), 1);
    QVERIFY2(problems[0].contains(QStringLiteral("L3")) &&
                 problems[0].contains(QStringLiteral("changed")) &&
                 problems[0].contains(QStringLiteral("l3_scan.stl")),
             qPrintable(problems[0]));
    // Said in a warning, the template drawn, the reference still in the project.
    auto* box = w->findChild<QMessageBox*>(QStringLiteral("surfaceProblemsBox"));
    QVERIFY(box != nullptr);
    QVERIFY(box->text().contains(QStringLiteral("L3")));
    box->close();
    const int l3 = levelIndex(w, "L3");
    QVERIFY(!w->view()->showsScannedSurface(l3));
    QCOMPARE(w->document()->project().scannedSurfaces.size(), std::size_t{1});
    w->select(wd::SpineSelection::level(l3));
    QVERIFY(w->propertiesPanel()
                ->valueOf(QStringLiteral("Surface"))
                .contains(QStringLiteral("missing or changed")));
    // Saving keeps it (nothing the user made is lost).
    QString error;
    QVERIFY2(w->document()->save(&error), qPrintable(error));
    QVERIFY(eng::loadProject(project.toStdString()).scannedSurfaces[0] == ref);

    // The file deleted: said as such.
    QVERIFY(QFile::remove(scanPath));
    QVERIFY2(w->openFile(project), qPrintable(w->lastError()));
    QCOMPARE(w->document()->surfaceProblems().size(), 1);
    QVERIFY2(w->document()->surfaceProblems()[0].contains(QStringLiteral("not there")),
             qPrintable(w->document()->surfaceProblems()[0]));
    QVERIFY(!w->view()->showsScannedSurface(l3));
}

void ScannedSurfaceGuiTest::exportSurfacesWritesTheScanAndAsksBeforeReplacing() {
    QTemporaryDir dir;
    MainWindow* w = m_window.get();
    auto* tools = w->radiographTools();
    QVERIFY(w->fileMenu()->actions().contains(tools->exportSurfacesAction()));
    const QString scan = writeL3Scan(w->document()->anatomy(), dir.path());
    const auto registered = importL3(w, scan);
    QVERIFY(registered != nullptr);
    const QString out = dir.path() + QStringLiteral("/surfaces");
    QString message;
    QVERIFY2(tools->exportSurfacesTo(out, false, false, &message), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("1 from scans")), qPrintable(message));
    // L3.stl is the registered scan placed where the spine has L3 (mm).
    eng::MeshImportOptions o;
    o.units = eng::MeshUnits::Millimetres;
    o.repair = false;
    const eng::MeshImportResult l3 =
        eng::importSurfaceMesh((out + QStringLiteral("/L3.stl")).toStdString(), o);
    QVERIFY2(l3.ok(), l3.message.c_str());
    QCOMPARE(l3.mesh->triangles.size(), registered->triangles.size());
    QVERIFY(QFile::exists(out + QStringLiteral("/surfaces.json")));
    // Again: the files exist; nothing is replaced unless asked.
    const QByteArray before = spine::tests::readFile(out + QStringLiteral("/T5.stl"));
    eng::SurfaceExportResult::Problem problem{};
    QVERIFY(!tools->exportSurfacesTo(out, false, false, &message, &problem));
    QCOMPARE(problem, eng::SurfaceExportResult::Problem::FileExists);
    QVERIFY2(message.contains(QStringLiteral("already exists")), qPrintable(message));
    QCOMPARE(spine::tests::readFile(out + QStringLiteral("/T5.stl")), before);
    QVERIFY(tools->exportSurfacesTo(out, true, false, &message));
    // The scan gone: refused naming L3, or the template written when asked.
    QVERIFY(QFile::remove(scan));
    const QString out2 = dir.path() + QStringLiteral("/again");
    QVERIFY(!tools->exportSurfacesTo(out2, false, false, &message, &problem));
    QCOMPARE(problem, eng::SurfaceExportResult::Problem::ScanUnreadable);
    QVERIFY2(message.contains(QStringLiteral("L3")), qPrintable(message));
    QVERIFY(!QFile::exists(out2));
    QVERIFY(tools->exportSurfacesTo(out2, false, true, &message));
    QVERIFY2(message.contains(QStringLiteral("0 from scans")), qPrintable(message));
}

int main(int argc, char** argv) {
    return spine::tests::runGuiTests<ScannedSurfaceGuiTest>("spinelab-scanned-surface-tests", argc,
                                                            argv);
}
#include "test_scanned_surface_gui.moc"
