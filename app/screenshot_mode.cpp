#include "app/screenshot_mode.h"

#include "app/main_window.h"
#include "engine/io/scanned_surface.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImageWriter>
#include <QThread>
#include <QWindow>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

namespace spine::app {

namespace {

constexpr int kInitTimeoutMs = 20000;

QString tr(const char* text) {
    return QCoreApplication::translate("spine::app::ScreenshotMode", text);
}

/// Processes events until the view's OpenGL is initialised (or failed), or the timeout.
bool waitForView(widgets::SpineView* view) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < kInitTimeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
        if (view->isRenderingReady() || !view->renderingError().isEmpty())
            break;
        QThread::msleep(5);
    }
    // A few more rounds so pending resizes and paints are done.
    for (int i = 0; i < 5; ++i)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return view->isRenderingReady();
}

} // namespace

QString checkWritable(const QString& path) {
    if (path.isEmpty())
        return tr("No output file was given.");
    const QFileInfo info(path);
    const QFileInfo dir(info.absolutePath());
    if (!dir.exists())
        return tr("Cannot write \"%1\": the folder \"%2\" does not exist.")
            .arg(path, QDir::toNativeSeparators(dir.absoluteFilePath()));
    if (!dir.isDir() || !dir.isWritable())
        return tr("Cannot write \"%1\": the folder \"%2\" is not writable.")
            .arg(path, QDir::toNativeSeparators(dir.absoluteFilePath()));
    if (info.exists() && (!info.isFile() || !info.isWritable()))
        return tr("Cannot write \"%1\": the file exists and is not writable.").arg(path);
    return {};
}

int runScreenshot(const LoadedSpine& loaded, const ScreenshotRequest& request, QString* error) {
    const engine::SpineAnatomy& spine = loaded.anatomy;
    auto fail = [error](const QString& message) {
        if (error != nullptr)
            *error = message;
        return 1;
    };
    const QString writable = checkWritable(request.outputPath);
    if (!writable.isEmpty())
        return fail(writable);

    std::unique_ptr<MainWindow> window;
    std::unique_ptr<widgets::SpineView> standalone;
    widgets::SpineView* view = nullptr;
    if (request.wholeWindow) {
        window = std::make_unique<MainWindow>(loaded);
        window->resize(request.size);
        window->show();
        view = window->view();
    } else {
        standalone = std::make_unique<widgets::SpineView>();
        standalone->setWindowTitle(standardViewTitle(request.view));
        // The project's scanned vertebrae, as the workstation draws them.
        std::map<std::string, std::shared_ptr<const engine::TriMesh>> scans;
        const QString base =
            loaded.filePath.isEmpty() ? QString() : QFileInfo(loaded.filePath).absolutePath();
        for (const engine::ScannedSurfaceRef& ref : loaded.project.scannedSurfaces) {
            const engine::ScannedSurfaceLoad load =
                engine::loadScannedSurface(ref, base.toStdString());
            if (load.ok())
                scans[ref.level] = load.meshLocal;
            else
                std::fprintf(stderr, "spinelab: %s; the template surface is drawn instead\n",
                             load.message.c_str());
        }
        standalone->setLevelSurfaces(std::move(scans));
        standalone->setSpine(spine);
        standalone->show();
        const qreal dpr = standalone->devicePixelRatioF();
        standalone->resize(static_cast<int>(std::lround(request.size.width() / dpr)),
                           static_cast<int>(std::lround(request.size.height() / dpr)));
        view = standalone.get();
    }
    if (!waitForView(view))
        return fail(view->renderingError().isEmpty()
                        ? tr("No OpenGL context could be created for the 3D view, so no "
                             "screenshot was written.")
                        : view->renderingError());
    if (window)
        window->setLandmarksShown(request.showLandmarks);
    else
        view->setLandmarksVisible(request.showLandmarks);
    if (!request.selectLevel.isEmpty()) {
        const std::string name = request.selectLevel.toStdString();
        widgets::SpineSelection selection;
        if (const int level = spine.indexOf(name); level >= 0)
            selection = widgets::SpineSelection::level(level);
        for (std::size_t i = 0; i < spine.discs.size(); ++i)
            if (spine.discs[i].name == name)
                selection = widgets::SpineSelection::disc(static_cast<int>(i));
        if (selection.kind == widgets::SpineSelection::Kind::None)
            return fail(tr("Unknown level or disc \"%1\" (use e.g. C2, T8, L4, Sacrum, "
                           "Pelvis or L4-L5).")
                            .arg(request.selectLevel));
        if (window)
            window->select(selection);
        else
            view->setSelection(selection);
    }
    view->setStandardView(request.view);

    QImage image;
    if (window) {
        QCoreApplication::processEvents();
        image = window->grab().toImage().convertToFormat(QImage::Format_RGB888);
    } else {
        image = view->renderImage();
    }
    if (image.isNull())
        return fail(tr("The 3D view could not be rendered."));
    QImageWriter writer(request.outputPath, "png");
    if (!writer.write(image))
        return fail(tr("Could not write \"%1\": %2").arg(request.outputPath, writer.errorString()));
    return 0;
}

} // namespace spine::app
