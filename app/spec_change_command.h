// One undoable change of the document: the project (spine spec and load cases) and the spine built
// from it, before and after.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/anatomy/spine_spec.h"
#include "engine/project/project.h"

#include <QString>
#include <QUndoCommand>

namespace spine::app {

class SpineDocument;

/// Replaces the document's spec by `after` (redo) or `before` (undo). Consecutive commands with
/// the same non-empty merge key (e.g. one dimension cell, one sagittal angle) merge into one.
class SpecChangeCommand : public QUndoCommand {
public:
    static constexpr int kMergeId = 0x5350; // any commands with a merge key may merge

    struct State {
        engine::Project project;
        engine::SpineAnatomy anatomy;
    };

    SpecChangeCommand(SpineDocument* document, const QString& text, State before, State after,
                      QString mergeKey);

    void redo() override;
    void undo() override;
    int id() const override { return m_mergeKey.isEmpty() ? -1 : kMergeId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    SpineDocument* m_document;
    State m_before;
    State m_after;
    QString m_mergeKey;
};

} // namespace spine::app
