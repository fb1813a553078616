#include "app/spine_loading.h"

#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <exception>
#include <filesystem>
#include <utility>

namespace spine::app {

namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("spine::app::SpineLoading", text);
}
} // namespace

std::optional<LoadedSpine> loadSpine(const QString& projectPath, QString* error) {
    auto fail = [error](const QString& message) -> std::optional<LoadedSpine> {
        if (error != nullptr)
            *error = message;
        return std::nullopt;
    };
    try {
        if (projectPath.isEmpty()) {
            engine::Project project = engine::defaultProject();
            engine::SpineAnatomy anatomy = engine::buildSpine(project.spine);
            return LoadedSpine{std::move(anatomy), tr("Default spine template"),
                               std::move(project), QString(),
                               QString(),          QString()};
        }
        const QFileInfo info(projectPath);
        if (!info.exists())
            return fail(tr("The project file \"%1\" does not exist.").arg(projectPath));
        if (!info.isFile() || !info.isReadable())
            return fail(tr("The project file \"%1\" cannot be read.").arg(projectPath));
        engine::ProjectLoadInfo load;
        engine::Project project =
            engine::loadProject(std::filesystem::path(projectPath.toStdU16String()), &load);
        engine::SpineAnatomy anatomy = engine::buildSpine(project.spine);
        if (load.migrated) {
            return LoadedSpine{
                std::move(anatomy),
                info.fileName(),
                std::move(project),
                QString(),
                info.absoluteFilePath(),
                tr("\"%1\" is an older SpineLab document (%2). It was converted to a project; "
                   "saving asks for a new file name, so the original file stays as it is.")
                    .arg(info.fileName(), QString::fromStdString(load.migratedFrom))};
        }
        return LoadedSpine{std::move(anatomy),      info.fileName(), std::move(project),
                           info.absoluteFilePath(), QString(),       QString()};
    } catch (const std::exception& e) {
        const QString what = QString::fromLocal8Bit(e.what());
        if (projectPath.isEmpty())
            return fail(tr("The built-in spine template could not be loaded: %1").arg(what));
        return fail(tr("The project \"%1\" could not be opened: %2").arg(projectPath, what));
    }
}

} // namespace spine::app
