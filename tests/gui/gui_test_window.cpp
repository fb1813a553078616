#include "gui_test_window.h"

#include "app/solve_runner.h"
#include "widgets/spine_view.h"

#include <QCoreApplication>
#include <QFile>
#include <QMessageBox>
#include <QStandardPaths>
#include <QWidget>

namespace spine::tests {

bool waitRendered(widgets::SpineView* view) {
    return QTest::qWaitFor([view] { return view->isRenderingReady(); }, 20000);
}

void closeMessageBoxes() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w); box != nullptr && box->isVisible())
            box->done(QMessageBox::Cancel);
    QCoreApplication::processEvents();
}

QString openMessageBoxText() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w); box != nullptr && box->isVisible())
            return box->text();
    return {};
}

QByteArray readFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return f.write(bytes) == bytes.size();
}

std::unique_ptr<app::MainWindow> showMainWindow(const app::LoadedSpine& spine) {
    auto window = std::make_unique<app::MainWindow>(spine);
    window->resize(1400, 900);
    window->show();
    return window;
}

void MainWindowTest::initMainWindowTests() {
    QStandardPaths::setTestModeEnabled(true);
    QString error;
    m_spine = app::loadSpine(QString(), &error);
    QVERIFY2(m_spine.has_value(), qPrintable(error));
    QVERIFY2(widgets::checkOpenGL().isEmpty(), qPrintable(widgets::checkOpenGL()));
    QVERIFY(m_tmp.isValid());
}

void MainWindowTest::openMainWindow(Wait wait) {
    QVERIFY2(m_spine.has_value(), "initMainWindowTests() loads the spine first");
    m_window = showMainWindow(*m_spine);
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    if (wait == Wait::Rendered)
        QVERIFY(waitRendered(m_window->view()));
}

void MainWindowTest::closeMainWindow() {
    closeMessageBoxes();
    if (m_window)
        m_window->solveRunner()->wait(-1);
    m_window.reset();
}

} // namespace spine::tests
