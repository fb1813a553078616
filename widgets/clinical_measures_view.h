// Read-out of the clinical measures of a spine state (measureClinical): sagittal Cobb angles,
// kyphosis, lordosis, pelvic parameters, coronal curves with their end vertebrae and apical
// rotation, and the Lenke type (or why it is undefined).
#pragma once

#include "engine/anatomy/measures.h"
#include "engine/anatomy/spine_anatomy.h"

#include <QTreeWidget>

namespace spine::widgets {

class ClinicalMeasuresView : public QTreeWidget {
    Q_OBJECT
public:
    explicit ClinicalMeasuresView(QWidget* parent = nullptr);

    /// Measures `spine` (with the side-bending Cobb angles, when known) and shows the result.
    void setSpine(const engine::SpineAnatomy& spine, const engine::BendingCobbs& bending = {});
    const engine::ClinicalMeasures& measures() const { return m_measures; }
    /// The value text of a row by its (translated) label; empty if absent.
    QString valueOf(const QString& label) const;

private:
    engine::ClinicalMeasures m_measures;
};

} // namespace spine::widgets
