// spinelab: the SpineLab workstation (GUI), and `--screenshot` batch rendering.
#include "app/language.h"
#include "app/main_window.h"
#include "app/screenshot_mode.h"
#include "app/spine_loading.h"
#include "widgets/gl_check.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QMessageBox>
#include <QRegularExpression>
#include <QTextStream>
#include <QTimer>

#include <cstdio>

#ifndef SPINELAB_VERSION
#define SPINELAB_VERSION "0.0.0"
#endif

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

void printError(const QString& message) {
    QTextStream err(stderr);
    err << QStringLiteral("spinelab: ") << message << Qt::endl;
}

/// Linux without a display: Qt would abort when connecting to X. Fall back to the offscreen
/// platform so --help/--version work and the GL check can explain what is missing.
bool noDisplay() {
#if defined(Q_OS_LINUX)
    return qEnvironmentVariableIsEmpty("DISPLAY") &&
           qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
           qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
#else
    return false;
#endif
}

} // namespace

int main(int argc, char* argv[]) {
    const bool headless = noDisplay();
    if (headless)
        qputenv("QT_QPA_PLATFORM", "offscreen");
    spine::widgets::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("SpineLab"));
    QApplication::setOrganizationDomain(QStringLiteral("spinelab.invalid"));
    QApplication::setApplicationName(QStringLiteral("SpineLab"));
    QApplication::setApplicationDisplayName(QStringLiteral("SpineLab"));
    QApplication::setApplicationVersion(QStringLiteral(SPINELAB_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("spinelab"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/spinelab.svg")));
    spine::app::installTranslators(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "SpineLab: whole-spine biomechanics planning workstation.\n"
                "Without options, opens the workstation on PROJECT or on the built-in default "
                "spine template."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"),
        QCoreApplication::translate("main", "Render the spine, write it as a PNG image to <file> "
                                            "and exit."),
        QCoreApplication::translate("main", "file"));
    const QCommandLineOption viewOption(
        QStringLiteral("view"),
        QCoreApplication::translate(
            "main", "Standard view of the screenshot: anterior, posterior, left, right or "
                    "superior (default: anterior)."),
        QCoreApplication::translate("main", "name"), QStringLiteral("anterior"));
    const QCommandLineOption sizeOption(
        QStringLiteral("size"),
        QCoreApplication::translate("main", "Size of the screenshot in pixels (default: "
                                            "1200x1000)."),
        QCoreApplication::translate("main", "WxH"), QStringLiteral("1200x1000"));
    const QCommandLineOption windowOption(
        QStringLiteral("whole-window"),
        QCoreApplication::translate("main", "Capture the whole main window (panels and menus), "
                                            "not only the 3D view."));
    const QCommandLineOption landmarksOption(
        QStringLiteral("landmarks"),
        QCoreApplication::translate("main", "Show the landmarks A-E in the screenshot."));
    const QCommandLineOption selectOption(
        QStringLiteral("select"),
        QCoreApplication::translate("main", "Select (highlight) a level or disc in the "
                                            "screenshot, e.g. L4 or L4-L5."),
        QCoreApplication::translate("main", "level"));
    parser.addOptions(
        {screenshotOption, viewOption, sizeOption, windowOption, landmarksOption, selectOption});
    parser.addPositionalArgument(
        QStringLiteral("PROJECT"),
        QCoreApplication::translate("main", "Spine project file (JSON) to open instead of the "
                                            "default template."),
        QStringLiteral("[PROJECT]"));

    if (!parser.parse(QCoreApplication::arguments())) {
        printError(parser.errorText());
        printError(QCoreApplication::translate("main", "Try 'spinelab --help'."));
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("help")))
        parser.showHelp(0);
    if (parser.isSet(QStringLiteral("version")))
        parser.showVersion();

    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        printError(QCoreApplication::translate("main", "Only one project can be opened; got: %1")
                       .arg(positional.join(QLatin1Char(' '))));
        return kExitUsage;
    }
    const QString project = positional.isEmpty() ? QString() : positional.front();
    const bool screenshot = parser.isSet(screenshotOption);

    spine::app::ScreenshotRequest request;
    if (screenshot) {
        request.outputPath = parser.value(screenshotOption);
        const auto view = spine::widgets::standardViewFromName(parser.value(viewOption));
        if (!view) {
            printError(QCoreApplication::translate(
                           "main", "Unknown view \"%1\": use anterior, posterior, left, right "
                                   "or superior.")
                           .arg(parser.value(viewOption)));
            return kExitUsage;
        }
        request.view = *view;
        const QRegularExpression sizeRe(QStringLiteral("^(\\d{2,5})[xX](\\d{2,5})$"));
        const auto m = sizeRe.match(parser.value(sizeOption));
        const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
        const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
        if (w < 64 || h < 64 || w > 8192 || h > 8192) {
            printError(QCoreApplication::translate(
                           "main", "Invalid size \"%1\": use WIDTHxHEIGHT, e.g. 1200x1000 "
                                   "(64 to 8192 pixels).")
                           .arg(parser.value(sizeOption)));
            return kExitUsage;
        }
        request.size = QSize(w, h);
        request.wholeWindow = parser.isSet(windowOption);
        request.showLandmarks = parser.isSet(landmarksOption);
        request.selectLevel = parser.value(selectOption);
        const QString writable = spine::app::checkWritable(request.outputPath);
        if (!writable.isEmpty()) {
            printError(writable);
            return kExitFailure;
        }
    } else if (parser.isSet(viewOption) || parser.isSet(sizeOption) || parser.isSet(windowOption) ||
               parser.isSet(landmarksOption) || parser.isSet(selectOption)) {
        printError(QCoreApplication::translate(
            "main",
            "--view, --size, --whole-window, --landmarks and --select need --screenshot FILE."));
        return kExitUsage;
    }

    // Report problems in a dialog when a window could be shown, always on stderr.
    const auto report = [screenshot](const QString& title, const QString& message) {
        printError(message);
        if (!screenshot && QGuiApplication::platformName() != QLatin1String("offscreen"))
            QMessageBox::critical(nullptr, title, message);
    };

    QString error;
    const auto loaded = spine::app::loadSpine(project, &error);
    if (!loaded) {
        report(QCoreApplication::translate("main", "Cannot Open Project"), error);
        return kExitFailure;
    }

    const QString glProblem =
        headless
            ? QCoreApplication::translate("main", "No display is available (DISPLAY is not set). "
                                                  "Run SpineLab on a desktop, or on a server "
                                                  "under a virtual display: xvfb-run -a -s "
                                                  "\"-screen 0 1600x1000x24\" spinelab ...")
            : spine::widgets::checkOpenGL();
    if (!glProblem.isEmpty()) {
        report(QCoreApplication::translate("main", "No OpenGL"), glProblem);
        return kExitFailure;
    }

    if (screenshot) {
        const int rc = spine::app::runScreenshot(*loaded, request, &error);
        if (rc != 0)
            printError(error);
        return rc;
    }

    spine::app::MainWindow window(*loaded);
    QObject::connect(window.view(), &spine::widgets::VtkViewWidget::renderingUnavailable, &window,
                     [&](const QString& message) {
                         report(QCoreApplication::translate("main", "No OpenGL"), message);
                         QCoreApplication::exit(kExitFailure);
                     });
    window.restoreSettings();
    window.show();
    // Unsaved work of a SpineLab that did not quit normally: offered once the window is up.
    QTimer::singleShot(0, &window, [&window] {
        window.offerRecovery();
        window.showSurfaceProblems();
    });
    return QApplication::exec();
}
