// Read-only properties of the selected level or disc: dimensions (mm, deg), landmarks A-E (mm).
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "widgets/spine_view.h"

#include <QString>
#include <QTreeWidget>

#include <map>
#include <string>

namespace spine::widgets {

/// Shows the selected level's identity, mass, body centre, dimensions (mm and degrees) and the
/// world coordinates of its landmarks A-E (mm); for a disc, its heights and neighbours. Read-only.
class PropertiesPanel : public QTreeWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(QWidget* parent = nullptr);

    void setSpine(const engine::SpineAnatomy& spine);
    void setSelection(SpineSelection selection);
    /// Levels drawn with a scanned surface: level name -> where it came from (shown as the level's
    /// "Surface"; every other level shows the template).
    void setScannedSurfaces(std::map<std::string, QString> sources);
    SpineSelection selection() const { return m_selection; }

    /// The shown properties as tab-separated text (for the clipboard); empty with no selection.
    QString toPlainText() const;
    /// The value text of a row by its (translated) label, searching all sections; empty if absent.
    QString valueOf(const QString& label) const;

    /// Translated label of a dimension parameter (by its data-file key).
    static QString dimensionLabel(std::string_view key, std::string_view fallback);

private:
    void rebuild();

    engine::SpineAnatomy m_spine;
    SpineSelection m_selection;
    std::map<std::string, QString> m_scanSources;
};

} // namespace spine::widgets
