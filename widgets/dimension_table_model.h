// The per-level dimension table: every level x every dimension of dimensionParameters(), in mm and
// degrees, editable cell by cell through a SpecEditor (so every edit is undoable).
#pragma once

#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/spine_spec.h"
#include "widgets/spec_editor.h"

#include <QAbstractTableModel>
#include <QString>

#include <optional>
#include <vector>

namespace spine::widgets {

/// Rows: the levels with per-vertebra dimensions (C1..L5, and the sacrum's S1 endplate); columns:
/// the dimension parameters. Each cell shows the value (mm or degrees); its tool tip shows the
/// template (published normal) value and the accepted range. Values outside that range, negative
/// or non-numeric values and impossible combinations are refused by the engine's rules
/// (engine/anatomy/anatomy_rules.h, the same that `spinelab-cli customise` applies):
/// valueRefused() says why in the interface's language and the cell keeps its value.
class DimensionTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kTemplateRole = Qt::UserRole + 1; ///< template value (mm / deg)
    static constexpr int kRangeLowRole = Qt::UserRole + 2;
    static constexpr int kRangeHighRole = Qt::UserRole + 3;

    explicit DimensionTableModel(SpecEditor* editor, QObject* parent = nullptr);

    /// Re-reads the editor's spec (call after every change of the document).
    void refresh();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    /// The spec index of a row's level, and the row of a spec level (-1 if not shown).
    int levelOfRow(int row) const;
    int rowOfLevel(int specLevel) const;
    /// The row / column of a level name and a parameter key (-1 if unknown).
    int rowOf(const QString& levelName) const;
    static int columnOf(const QString& key);

    /// Value in display units (mm or degrees) of a cell, and of the template.
    double displayValue(int row, int column) const;
    std::optional<double> templateValue(int row, int column) const;
    /// Accepted range (display units) of a cell; nothing if the cell is not editable.
    std::optional<std::pair<double, double>> range(int row, int column) const;

    /// The engine rule the last refused value broke (none if the last edit broke no rule).
    const std::optional<engine::DimensionViolation>& lastViolation() const {
        return m_lastViolation;
    }

    /// One line describing a cell: level, dimension, value, template value and range.
    QString describe(int row, int column) const;

    /// "mm" or "°" for a column.
    static QString unitOf(int column);
    /// Translated name of a column's dimension.
    static QString labelOf(int column);

signals:
    /// An edit was refused; `message` names the level and dimension and says why.
    void valueRefused(const QString& message);

private:
    void updateReference();
    QString levelName(int row) const;
    bool refuse(const QString& message);

    SpecEditor* m_editor;
    std::vector<int> m_levels;     ///< spec level index of each row
    engine::SpineSpec m_reference; ///< engine::normalReference of the spec
    std::optional<engine::DimensionViolation> m_lastViolation;
    std::optional<engine::SubjectSpec> m_referenceSubject;
};

} // namespace spine::widgets
