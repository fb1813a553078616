#include "app/spine_document.h"

#include "app/spec_change_command.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <utility>

namespace spine::app {

namespace {

std::filesystem::path toPath(const QString& path) {
    return std::filesystem::path(path.toStdU16String());
}

QString what(const std::exception& e) {
    return QString::fromLocal8Bit(e.what());
}

int clampCase(const engine::Project& p, int index) {
    if (p.cases.empty())
        return 0;
    return std::clamp(index, 0, static_cast<int>(p.cases.size()) - 1);
}

} // namespace

SpineDocument::SpineDocument(engine::Project project, engine::SpineAnatomy anatomy,
                             QString filePath, QString convertedFrom, QObject* parent)
    : QObject(parent), m_project(std::move(project)), m_anatomy(std::move(anatomy)),
      m_filePath(std::move(filePath)), m_convertedFrom(std::move(convertedFrom)),
      m_undoStack(new QUndoStack(this)) {
    connect(m_undoStack, &QUndoStack::cleanChanged, this, &SpineDocument::titleChanged);
    loadSurfaces(!m_filePath.isEmpty() ? QFileInfo(m_filePath).absolutePath() : QString());
}

SpineDocument::~SpineDocument() = default;

QString SpineDocument::displayName() const {
    if (!m_filePath.isEmpty())
        return QFileInfo(m_filePath).fileName();
    if (!m_convertedFrom.isEmpty())
        return tr("%1 (converted)").arg(QFileInfo(m_convertedFrom).completeBaseName());
    return tr("Untitled project");
}

QString SpineDocument::suggestedPath() const {
    if (!m_filePath.isEmpty())
        return m_filePath;
    if (!m_convertedFrom.isEmpty()) {
        const QFileInfo old(m_convertedFrom);
        return old.dir().filePath(old.completeBaseName() + QStringLiteral(".spinelab"));
    }
    return {};
}

bool SpineDocument::isModified() const {
    return !m_undoStack->isClean() || m_untrackedModified;
}

void SpineDocument::setRadiographs(const engine::RadiographStudy& study) {
    m_project.radiographs = study;
    m_untrackedModified = true;
    emit titleChanged();
}

void SpineDocument::setBending(const engine::BendingCobbs& bending) {
    m_project.bending = bending;
    m_untrackedModified = true;
    emit titleChanged();
}

bool SpineDocument::submitEdit(const QString& text, const engine::SpineSpec& newSpec,
                               const QString& mergeKey, QString* error) {
    engine::SpineAnatomy built;
    try {
        built = engine::buildSpine(newSpec);
    } catch (const std::exception& e) {
        const QString message = tr("The change \"%1\" was refused: %2").arg(text, what(e));
        if (error != nullptr)
            *error = message;
        emit editRefused(message);
        return false;
    }
    engine::Project after = m_project;
    after.spine = newSpec;
    m_undoStack->push(new SpecChangeCommand(this, text, {m_project, m_anatomy},
                                            {std::move(after), std::move(built)}, mergeKey));
    return true;
}

bool SpineDocument::submitScannedSurface(const QString& text, const engine::SpineSpec& newSpec,
                                         const engine::ScannedSurfaceRef& surface,
                                         std::shared_ptr<const engine::TriMesh> meshLocal,
                                         QString* error) {
    auto refuse = [&](const QString& why) {
        const QString message = tr("The change \"%1\" was refused: %2").arg(text, why);
        if (error != nullptr)
            *error = message;
        emit editRefused(message);
        return false;
    };
    if (!meshLocal || meshLocal->empty())
        return refuse(tr("the scanned surface is empty."));
    if (newSpec.indexOf(surface.level) < 0)
        return refuse(
            tr("%1 is not a level of this spine.").arg(QString::fromStdString(surface.level)));
    engine::SpineAnatomy built;
    try {
        built = engine::buildSpine(newSpec);
    } catch (const std::exception& e) {
        return refuse(what(e));
    }
    m_surfaceMeshes[surfaceKey(surface)] = std::move(meshLocal);
    engine::Project after = m_project;
    after.spine = newSpec;
    auto& refs = after.scannedSurfaces;
    const auto same = std::find_if(refs.begin(), refs.end(),
                                   [&](const auto& r) { return r.level == surface.level; });
    if (same != refs.end())
        *same = surface;
    else
        refs.push_back(surface);
    m_undoStack->push(new SpecChangeCommand(this, text, {m_project, m_anatomy},
                                            {std::move(after), std::move(built)}, QString()));
    return true;
}

bool SpineDocument::removeScannedSurface(const QString& level, QString* error) {
    engine::Project after = m_project;
    auto& refs = after.scannedSurfaces;
    const auto found = std::find_if(refs.begin(), refs.end(),
                                    [&](const auto& r) { return r.level == level.toStdString(); });
    if (found == refs.end()) {
        if (error != nullptr)
            *error = tr("%1 has no scanned surface.").arg(level);
        return false;
    }
    refs.erase(found);
    return submitProjectEdit(tr("Use template surface for %1").arg(level), after, QString(), error);
}

std::map<std::string, std::shared_ptr<const engine::TriMesh>> SpineDocument::levelSurfaces() const {
    std::map<std::string, std::shared_ptr<const engine::TriMesh>> out;
    for (const engine::ScannedSurfaceRef& ref : m_project.scannedSurfaces) {
        const auto it = m_surfaceMeshes.find(surfaceKey(ref));
        if (it != m_surfaceMeshes.end() && it->second)
            out[ref.level] = it->second;
    }
    return out;
}

std::string SpineDocument::surfaceKey(const engine::ScannedSurfaceRef& ref) {
    // Everything that decides the mesh: the file (by name and content) and its placement.
    std::string key = ref.level + '\n' + ref.file.generic_string() + '\n' +
                      std::to_string(ref.contentHash) + '/' + std::to_string(ref.fileBytes) + '/' +
                      engine::unitsName(ref.units) + (ref.repaired ? "/r" : "/-");
    char buf[40];
    const auto put = [&](double x) {
        std::snprintf(buf, sizeof buf, " %a", x);
        key += buf;
    };
    for (int k = 0; k < 9; ++k)
        put(ref.fileToLevel.rotation(k / 3, k % 3));
    for (int k = 0; k < 3; ++k)
        put(ref.fileToLevel.translation(k));
    put(ref.fileToLevel.scale);
    return key;
}

void SpineDocument::loadSurfaces(const QString& baseDir) {
    m_surfaceProblems.clear();
    for (const engine::ScannedSurfaceRef& ref : m_project.scannedSurfaces) {
        const std::string key = surfaceKey(ref);
        if (m_surfaceMeshes.count(key) != 0)
            continue;
        const engine::ScannedSurfaceLoad load = engine::loadScannedSurface(ref, toPath(baseDir));
        if (load.ok()) {
            m_surfaceMeshes[key] = load.meshLocal;
            continue;
        }
        const QString level = QString::fromStdString(ref.level);
        const QString file = QDir::toNativeSeparators(QString::fromStdString(
            (ref.file.is_absolute() || baseDir.isEmpty() ? ref.file : toPath(baseDir) / ref.file)
                .string()));
        QString why;
        switch (load.problem) {
        case engine::ScannedSurfaceProblem::FileMissing:
            why = tr("%1: the scanned surface \"%2\" is not there any more (moved or deleted)")
                      .arg(level, file);
            break;
        case engine::ScannedSurfaceProblem::FileChanged:
            why = tr("%1: the scanned surface \"%2\" has changed since it was registered")
                      .arg(level, file);
            break;
        default:
            // The importer's own reason (technical, in English) is kept for the details.
            why = tr("%1: the scanned surface \"%2\" cannot be read (%3)")
                      .arg(level, file, QString::fromStdString(load.message));
            break;
        }
        m_surfaceProblems << tr("%1. The template surface of %2 is drawn instead; the project "
                                "keeps the reference (import the scan again, or File ▸ Use "
                                "Template Surface).")
                                 .arg(why, level);
    }
}

bool SpineDocument::submitProjectEdit(const QString& text, const engine::Project& newProject,
                                      const QString& mergeKey, QString* error) {
    if (newProject.spine != m_project.spine) {
        const QString message =
            tr("The change \"%1\" was refused: a load-case edit cannot change the spine.")
                .arg(text);
        if (error != nullptr)
            *error = message;
        emit editRefused(message);
        return false;
    }
    engine::Project after = newProject;
    after.activeCase = clampCase(after, m_project.activeCase);
    m_undoStack->push(new SpecChangeCommand(this, text, {m_project, m_anatomy},
                                            {std::move(after), m_anatomy}, mergeKey));
    return true;
}

void SpineDocument::setActiveCase(int index) {
    const int clamped = clampCase(m_project, index);
    if (clamped == m_project.activeCase)
        return;
    m_project.activeCase = clamped;
    emit activeCaseChanged(clamped);
}

void SpineDocument::applyState(const engine::Project& project,
                               const engine::SpineAnatomy& anatomy) {
    const bool spineChanged = project.spine != m_project.spine;
    const bool surfaces = project.scannedSurfaces != m_project.scannedSurfaces;
    const int active = m_project.activeCase;
    m_project = project;
    // Selecting a case is not an edit: undo keeps the case the user is looking at.
    m_project.activeCase = clampCase(m_project, active);
    if (surfaces)
        emit surfacesChanged();
    if (spineChanged) {
        m_anatomy = anatomy;
        emit specChanged();
    }
    emit casesChanged();
    if (m_project.activeCase != active)
        emit activeCaseChanged(m_project.activeCase);
}

void SpineDocument::replaceAll(engine::Project project, engine::SpineAnatomy anatomy,
                               QString filePath, QString convertedFrom) {
    m_project = std::move(project);
    m_project.activeCase = clampCase(m_project, m_project.activeCase);
    m_anatomy = std::move(anatomy);
    m_filePath = std::move(filePath);
    m_convertedFrom = std::move(convertedFrom);
    m_untrackedModified = false;
    m_undoStack->clear();
    m_undoStack->setClean();
    m_surfaceMeshes.clear();
    const QString base = !m_filePath.isEmpty()        ? QFileInfo(m_filePath).absolutePath()
                         : !m_convertedFrom.isEmpty() ? QFileInfo(m_convertedFrom).absolutePath()
                                                      : QString();
    loadSurfaces(base);
    emit surfacesChanged();
    emit specChanged();
    emit casesChanged();
    emit activeCaseChanged(m_project.activeCase);
    emit documentReplaced();
    emit titleChanged();
}

bool SpineDocument::newFromTemplate(QString* error) {
    try {
        engine::Project project = engine::defaultProject();
        engine::SpineAnatomy anatomy = engine::buildSpine(project.spine);
        replaceAll(std::move(project), std::move(anatomy), QString());
        return true;
    } catch (const std::exception& e) {
        if (error != nullptr)
            *error = tr("The default spine template could not be loaded: %1").arg(what(e));
        return false;
    }
}

bool SpineDocument::open(const QString& path, QString* error, QString* notice) {
    auto fail = [&](const QString& message) {
        if (error != nullptr)
            *error = message;
        return false;
    };
    const QFileInfo info(path);
    if (!info.exists())
        return fail(tr("The file \"%1\" does not exist.").arg(path));
    if (!info.isFile() || !info.isReadable())
        return fail(tr("The file \"%1\" cannot be read.").arg(path));
    try {
        engine::ProjectLoadInfo load;
        engine::Project project = engine::loadProject(toPath(path), &load);
        engine::SpineAnatomy anatomy = engine::buildSpine(project.spine);
        if (load.migrated) {
            replaceAll(std::move(project), std::move(anatomy), QString(), info.absoluteFilePath());
            if (notice != nullptr)
                *notice = tr("\"%1\" is an older SpineLab document (%2). It was converted to a "
                             "project; saving asks for a new file name, so the original file "
                             "stays as it is.")
                              .arg(info.fileName(), QString::fromStdString(load.migratedFrom));
        } else {
            replaceAll(std::move(project), std::move(anatomy), info.absoluteFilePath());
        }
        if (notice != nullptr && !m_surfaceProblems.isEmpty())
            *notice += (notice->isEmpty() ? QString() : QStringLiteral("\n\n")) +
                       m_surfaceProblems.join(QStringLiteral("\n"));
        return true;
    } catch (const std::exception& e) {
        return fail(tr("\"%1\" could not be opened, and the file was left as it is: %2")
                        .arg(QDir::toNativeSeparators(path), what(e)));
    }
}

bool SpineDocument::recover(const QString& autosavePath, const QString& originalPath,
                            QString* error) {
    try {
        engine::Project project = engine::loadProject(toPath(autosavePath));
        engine::SpineAnatomy anatomy = engine::buildSpine(project.spine);
        replaceAll(std::move(project), std::move(anatomy), originalPath);
        // The recovered state is not on disk under its name: it is unsaved work.
        m_undoStack->resetClean();
        emit titleChanged();
        return true;
    } catch (const std::exception& e) {
        if (error != nullptr)
            *error = tr("The recovered project \"%1\" could not be read: %2")
                         .arg(QDir::toNativeSeparators(autosavePath), what(e));
        return false;
    }
}

bool SpineDocument::save(QString* error) {
    if (m_filePath.isEmpty()) {
        if (error != nullptr)
            *error = tr("The project has no file yet: use Save As.");
        return false;
    }
    return saveAs(m_filePath, error);
}

bool SpineDocument::writeCopy(const QString& path, QString* error) const {
    try {
        engine::saveProject(toPath(path), m_project);
        return true;
    } catch (const std::exception& e) {
        if (error != nullptr)
            *error = tr("The project could not be saved to \"%1\": %2")
                         .arg(QDir::toNativeSeparators(path), what(e));
        return false;
    }
}

bool SpineDocument::saveAs(const QString& path, QString* error) {
    if (!writeCopy(path, error))
        return false;
    m_filePath = QFileInfo(path).absoluteFilePath();
    m_convertedFrom.clear();
    m_untrackedModified = false;
    m_undoStack->setClean();
    emit titleChanged();
    return true;
}

} // namespace spine::app
