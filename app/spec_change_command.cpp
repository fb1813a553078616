#include "app/spec_change_command.h"

#include "app/spine_document.h"
#include "engine/project/project.h"

#include <utility>

namespace spine::app {

SpecChangeCommand::SpecChangeCommand(SpineDocument* document, const QString& text, State before,
                                     State after, QString mergeKey)
    : QUndoCommand(text), m_document(document), m_before(std::move(before)),
      m_after(std::move(after)), m_mergeKey(std::move(mergeKey)) {}

void SpecChangeCommand::redo() {
    m_document->applyState(m_after.project, m_after.anatomy);
}

void SpecChangeCommand::undo() {
    m_document->applyState(m_before.project, m_before.anatomy);
}

bool SpecChangeCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const SpecChangeCommand*>(other);
    if (o == nullptr || o->m_mergeKey != m_mergeKey || m_mergeKey.isEmpty())
        return false;
    m_after = o->m_after;
    setText(o->text());
    // Back where it started: the merged step does nothing and leaves the stack.
    if (m_after.project == m_before.project)
        setObsolete(true);
    return true;
}

} // namespace spine::app
