#include "app/spine_document.h"

#include "app/spec_change_command.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>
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

bool SpineDocument::submitProjectEdit(const QString& text, const engine::Project& newProject,
                                      const QString& mergeKey, QString* error) {
    if (engine::specToJson(newProject.spine) != engine::specToJson(m_project.spine)) {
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
    const bool spineChanged =
        engine::specToJson(project.spine) != engine::specToJson(m_project.spine);
    const int active = m_project.activeCase;
    m_project = project;
    // Selecting a case is not an edit: undo keeps the case the user is looking at.
    m_project.activeCase = clampCase(m_project, active);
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
