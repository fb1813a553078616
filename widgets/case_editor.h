// The editing interface the load-case panels use: they read the project (its load cases, boundary
// conditions and loads) and submit a changed project as one undoable edit. The application's
// document (app/spine_document.h) implements it, so widgets/ never depends on app/.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/project/project.h"

#include <QString>

namespace spine::widgets {

class CaseEditor {
public:
    virtual ~CaseEditor() = default;

    virtual const engine::Project& project() const = 0;
    /// The spine built from project().spine.
    virtual const engine::SpineAnatomy& anatomy() const = 0;

    /// Applies `newProject` (with the same spine: only cases change) as one undoable edit called
    /// `text`. Consecutive edits with the same non-empty `mergeKey` merge into one undo step.
    /// Returns false with a translated reason in *error if the edit is refused.
    virtual bool submitProjectEdit(const QString& text, const engine::Project& newProject,
                                   const QString& mergeKey, QString* error) = 0;

    /// The case shown and solved (not an edit: not on the undo stack).
    virtual int activeCase() const = 0;
    virtual void setActiveCase(int index) = 0;
};

} // namespace spine::widgets
