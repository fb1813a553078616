// What the workstation's GUI tests share (under Xvfb): the default spine loaded once per test
// program, a main window on it per test (shown, exposed and, where asked, rendered), message boxes
// closed after each test, file helpers, and the QApplication set-up of each test program's main().
#pragma once

#include "app/main_window.h"
#include "app/spine_loading.h"
#include "widgets/gl_check.h"

#include <QApplication>
#include <QByteArray>
#include <QString>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <optional>

namespace spine::widgets {
class SpineView;
}

namespace spine::tests {

/// Waits (at most 20 s) until `view` has made its OpenGL context and drawn the spine.
bool waitRendered(widgets::SpineView* view);

/// Closes (Cancel) every message box that is shown (errors are shown without blocking), then
/// lets the events of closing run.
void closeMessageBoxes();

/// The text of a message box that is shown; empty if none is.
QString openMessageBoxText();

/// The bytes of a file; empty if it cannot be read.
QByteArray readFile(const QString& path);

/// Writes `bytes` to a file (replacing it); false if it cannot be opened or written whole.
bool writeFile(const QString& path, const QByteArray& bytes);

/// A main window on `spine`, 1400 x 900 and shown (not yet exposed: see MainWindowTest).
std::unique_ptr<app::MainWindow> showMainWindow(const app::LoadedSpine& spine);

/// A test class's fixture for tests of the main window, used as a second base after QObject:
///   initTestCase() calls initMainWindowTests(), init() openMainWindow(), cleanup()
///   closeMainWindow(). Failures are recorded with QVERIFY (QTest then skips the test function).
class MainWindowTest {
protected:
    enum class Wait {
        Exposed, ///< until the window is exposed
        Rendered ///< and until its 3D view has rendered
    };

    /// QSettings and standard paths in test mode, the default spine loaded into m_spine, an
    /// OpenGL context that works (checkOpenGL) and a usable m_tmp.
    void initMainWindowTests();
    /// m_window: a new main window on m_spine (showMainWindow), waited for as asked.
    void openMainWindow(Wait wait);
    /// Closes the message boxes, waits for a solve that is still running and deletes m_window
    /// (no close event: nothing asks to save).
    void closeMainWindow();

    std::optional<app::LoadedSpine> m_spine;
    std::unique_ptr<app::MainWindow> m_window;
    QTemporaryDir m_tmp;
};

/// The main() of a GUI test program: the views' default OpenGL surface format (before the
/// QApplication), the organisation and application names QSettings use, then the test functions
/// named on the command line (all without arguments).
template <class Test>
int runGuiTests(const char* applicationName, int argc, char** argv) {
    widgets::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("SpineLabTests"));
    QApplication::setApplicationName(QString::fromLatin1(applicationName));
    Test test;
    return QTest::qExec(&test, argc, argv);
}

} // namespace spine::tests
