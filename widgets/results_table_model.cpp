#include "widgets/results_table_model.h"

#include <QLocale>

#include <cmath>
#include <utility>

namespace spine::widgets {

namespace {

/// CSV field: quoted when it holds a separator, a quote or a line break.
QString csvField(const QString& s) {
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) &&
        !s.contains(QLatin1Char('\n')))
        return s;
    QString q = s;
    q.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

} // namespace

ResultsTableModel::ResultsTableModel(QString rowTitle, QStringList columns,
                                     std::vector<int> decimals, QObject* parent)
    : QAbstractTableModel(parent), m_rowTitle(std::move(rowTitle)), m_columns(std::move(columns)),
      m_decimals(std::move(decimals)) {
    m_decimals.resize(static_cast<std::size_t>(m_columns.size()), 2);
}

void ResultsTableModel::setRows(QStringList names, std::vector<std::vector<double>> values) {
    beginResetModel();
    m_names = std::move(names);
    m_values = std::move(values);
    m_values.resize(static_cast<std::size_t>(m_names.size()));
    for (auto& row : m_values)
        row.resize(static_cast<std::size_t>(m_columns.size()), 0.0);
    endResetModel();
}

void ResultsTableModel::clear() {
    setRows({}, {});
}

int ResultsTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_names.size());
}

int ResultsTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_columns.size()) + 1;
}

double ResultsTableModel::value(int row, int column) const {
    if (row < 0 || row >= rowCount() || column < 0 || column >= valueColumnCount())
        return 0.0;
    return m_values[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
}

QString ResultsTableModel::rowName(int row) const {
    return row >= 0 && row < rowCount() ? m_names[row] : QString();
}

QString ResultsTableModel::columnTitle(int column) const {
    return column >= 0 && column < valueColumnCount() ? m_columns[column] : QString();
}

QVariant ResultsTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int c = index.column() - 1;
    if (c < 0) {
        if (role == Qt::DisplayRole || role == kValueRole)
            return m_names[index.row()];
        return {};
    }
    const double v = value(index.row(), c);
    switch (role) {
    case Qt::DisplayRole: {
        const int d = m_decimals[static_cast<std::size_t>(c)];
        // No "-0.00": a value that rounds to zero shows as zero.
        const double shown = std::abs(v) < 0.5 * std::pow(10.0, -d) ? 0.0 : v;
        return QLocale().toString(shown, 'f', d);
    }
    case Qt::ToolTipRole:
        return QStringLiteral("%1: %2").arg(m_columns[c], QLocale().toString(v, 'g', 10));
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case kValueRole:
        return v;
    default:
        return {};
    }
}

QVariant ResultsTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    if (section == 0)
        return m_rowTitle;
    return columnTitle(section - 1);
}

QString ResultsTableModel::toCsv() const {
    QStringList lines;
    QStringList header{csvField(m_rowTitle)};
    for (const QString& c : m_columns)
        header << csvField(c);
    lines << header.join(QLatin1Char(','));
    for (int r = 0; r < rowCount(); ++r) {
        QStringList fields{csvField(m_names[r])};
        for (int c = 0; c < valueColumnCount(); ++c)
            fields << QString::number(value(r, c), 'g', 15); // C locale: '.' decimal point
        lines << fields.join(QLatin1Char(','));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

} // namespace spine::widgets
