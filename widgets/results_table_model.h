// A read-only table of result numbers: one row per level, disc or constraint, one column per
// quantity with its unit in the header. Values are kept exactly (display units: mm, degrees, N,
// N m); the cells show them rounded.
#pragma once

#include <QAbstractTableModel>
#include <QString>
#include <QStringList>

#include <vector>

namespace spine::widgets {

class ResultsTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    /// The exact value of a cell (double, display units), for tests and export.
    static constexpr int kValueRole = Qt::UserRole + 1;

    /// `rowTitle` heads the first column (the row names); `columns` are the value columns with
    /// their units, e.g. "Translation X (mm)"; `decimals` the digits shown per value column.
    ResultsTableModel(QString rowTitle, QStringList columns, std::vector<int> decimals,
                      QObject* parent = nullptr);

    /// Replaces the rows: names and values[row][column] (display units).
    void setRows(QStringList names, std::vector<std::vector<double>> values);
    void clear();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    /// Value of row `row`, value column `column` (0-based, the name column excluded).
    double value(int row, int column) const;
    QString rowName(int row) const;
    int valueColumnCount() const { return static_cast<int>(m_columns.size()); }
    /// Header of value column `column` (with its unit).
    QString columnTitle(int column) const;
    QString rowTitle() const { return m_rowTitle; }

    /// The table as CSV: a header line with units, then one line per row (values with enough
    /// digits to read back within 1e-9 of the display unit).
    QString toCsv() const;

private:
    QString m_rowTitle;
    QStringList m_columns;
    std::vector<int> m_decimals;
    QStringList m_names;
    std::vector<std::vector<double>> m_values;
};

} // namespace spine::widgets
