// The open document: the project (the editable spine spec, the load cases with their boundary
// conditions and loads, snapshots, sessions, offline results), its undo stack, file path and
// modified state.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/anatomy/spine_spec.h"
#include "engine/project/project.h"
#include "widgets/case_editor.h"
#include "widgets/spec_editor.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>
#include <string>

class QUndoStack;

namespace spine::app {

/// Holds the project a clinician edits and the spine built from its spec. Every change is a
/// QUndoCommand on undoStack(); after each change (edit, undo, redo, open, new) specChanged() is
/// emitted if the spine changed (it is rebuilt) and casesChanged() if the load cases changed. A
/// spec that cannot be built is refused: nothing changes.
class SpineDocument : public QObject, public widgets::SpecEditor, public widgets::CaseEditor {
    Q_OBJECT
public:
    /// A document on `project` (its spine already built as `anatomy`), read from `filePath`
    /// ("" = untitled), or converted from the older document `convertedFrom`.
    SpineDocument(engine::Project project, engine::SpineAnatomy anatomy, QString filePath,
                  QString convertedFrom = {}, QObject* parent = nullptr);
    ~SpineDocument() override;

    const engine::SpineSpec& spec() const override { return m_project.spine; }
    const engine::SpineAnatomy& anatomy() const override { return m_anatomy; }
    bool submitEdit(const QString& text, const engine::SpineSpec& newSpec, const QString& mergeKey,
                    QString* error) override;
    bool submitScannedSurface(const QString& text, const engine::SpineSpec& newSpec,
                              const engine::ScannedSurfaceRef& surface,
                              std::shared_ptr<const engine::TriMesh> meshLocal,
                              QString* error) override;
    /// Goes back to the template mesh for `level` (one undoable edit; the level's dimensions stay
    /// as they are). False if the level has no scanned surface.
    bool removeScannedSurface(const QString& level, QString* error);
    /// The scanned surfaces to draw (level name -> mesh in its frame V): those of the project whose
    /// file could be read. A reference whose file is missing or changed stays in the project (and
    /// is saved) but has no mesh here; surfaceProblems() says why.
    std::map<std::string, std::shared_ptr<const engine::TriMesh>> levelSurfaces() const;
    /// Why stored scanned surfaces could not be shown when the project was opened (one translated
    /// line each; empty if all were).
    QStringList surfaceProblems() const { return m_surfaceProblems; }

    const engine::Project& project() const override { return m_project; }
    bool submitProjectEdit(const QString& text, const engine::Project& newProject,
                           const QString& mergeKey, QString* error) override;
    int activeCase() const override { return m_project.activeCase; }
    void setActiveCase(int index) override;

    QUndoStack* undoStack() const { return m_undoStack; }
    QString filePath() const { return m_filePath; }
    /// The file name, or "Untitled project" (translated); a document converted from an older
    /// format is named after its old file with "(converted)".
    QString displayName() const;
    /// Where Save As proposes to save (the file, or for a converted document its new name).
    QString suggestedPath() const;
    bool isModified() const;

    /// Replaces the document by the default template (untitled, unmodified, empty undo stack).
    /// Returns false with *error if the template cannot be loaded (the document is unchanged).
    bool newFromTemplate(QString* error);
    /// Opens a project file, or an older document (a spine file), which is converted: it is then
    /// untitled (Save asks for a new name, so the old file is never overwritten) and *notice says
    /// so. On failure (missing, corrupt, newer version, impossible spine) the document is
    /// unchanged, the file is untouched and *error says why.
    bool open(const QString& path, QString* error, QString* notice = nullptr);
    /// Replaces the document by a recovered autosave of `originalPath` ("" = it was untitled):
    /// the recovered state is shown as modified, to be saved by the user.
    bool recover(const QString& autosavePath, const QString& originalPath, QString* error);
    /// Saves to filePath() (atomically). False with *error if untitled or on failure.
    bool save(QString* error);
    /// Saves to `path` (atomically) and makes it the document's file.
    bool saveAs(const QString& path, QString* error);

    /// Writes the current state to `path` (atomically) without changing the file name or the
    /// modified state (autosave).
    bool writeCopy(const QString& path, QString* error) const;

    /// The parts of the project that panels keep outside the undo stack (the radiograph study with
    /// its marks, the side-bending angles): a change marks the document modified.
    void setRadiographs(const engine::RadiographStudy& study);
    void setBending(const engine::BendingCobbs& bending);

    /// For undo commands: makes `project` (its spine built as `anatomy`) current, without touching
    /// the stack.
    void applyState(const engine::Project& project, const engine::SpineAnatomy& anatomy);

signals:
    /// The spec and spine changed (after an edit, undo, redo, new or open).
    void specChanged();
    /// The load cases changed (after an edit, undo, redo, new or open).
    void casesChanged();
    /// Another load case was selected.
    void activeCaseChanged(int index);
    /// A new, opened or recovered project replaced the document (panels re-read its radiographs
    /// and side-bending angles).
    void documentReplaced();
    /// The scanned surfaces changed (emitted before specChanged() when both did).
    void surfacesChanged();
    /// The file path or modified state changed (for the window title).
    void titleChanged();
    /// An edit was refused; `message` says why (translated).
    void editRefused(const QString& message);

private:
    void replaceAll(engine::Project project, engine::SpineAnatomy anatomy, QString filePath,
                    QString convertedFrom = {});

    /// Reads the meshes of every scanned surface of the project (files relative to `baseDir`).
    void loadSurfaces(const QString& baseDir);
    static std::string surfaceKey(const engine::ScannedSurfaceRef& ref);

    engine::Project m_project;
    /// Meshes of scanned surfaces read or registered in this session, by surfaceKey (kept after
    /// an undo so that redo shows the scan again without re-reading the file).
    std::map<std::string, std::shared_ptr<const engine::TriMesh>> m_surfaceMeshes;
    QStringList m_surfaceProblems;
    engine::SpineAnatomy m_anatomy;
    QString m_filePath;
    QString m_convertedFrom;          ///< the older file a converted document was read from
    bool m_untrackedModified = false; ///< radiographs or bending changed since the last save
    QUndoStack* m_undoStack = nullptr;
};

} // namespace spine::app
