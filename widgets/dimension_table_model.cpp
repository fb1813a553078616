#include "widgets/dimension_table_model.h"

#include "widgets/properties_panel.h"
#include "widgets/units.h"

#include <QBrush>
#include <QColor>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

namespace spine::widgets {

namespace {

const auto& params() {
    return engine::dimensionParameters();
}

bool isAngle(int column) {
    return params()[static_cast<std::size_t>(column)].unit == engine::DimensionUnit::Angle;
}

double toDisplay(int column, double si) {
    return isAngle(column) ? toDeg(si) : toMm(si);
}

double fromDisplay(int column, double shown) {
    return isAngle(column) ? shown * std::numbers::pi / 180.0 : shown / kMmPerM;
}

QString number(double v) {
    return QLocale().toString(v, 'f', 1);
}

bool sameSubject(const engine::SubjectSpec& a, const engine::SubjectSpec& b) {
    return a.height == b.height && a.mass == b.mass && a.sex == b.sex;
}

} // namespace

DimensionTableModel::DimensionTableModel(SpecEditor* editor, QObject* parent)
    : QAbstractTableModel(parent), m_editor(editor) {
    refresh();
}

void DimensionTableModel::updateReference() {
    const engine::SpineSpec& spec = m_editor->spec();
    if (m_referenceSubject && sameSubject(*m_referenceSubject, spec.subject) &&
        m_reference.levels.size() == spec.levels.size())
        return;
    m_referenceSubject = spec.subject;
    m_reference = engine::normalReference(spec);
}

void DimensionTableModel::refresh() {
    updateReference();
    std::vector<int> levels;
    const engine::SpineSpec& spec = m_editor->spec();
    for (std::size_t i = 0; i < spec.levels.size(); ++i) {
        const auto& dims = m_reference.levels[i].dims;
        const bool any = std::any_of(params().begin(), params().end(),
                                     [&](const auto& p) { return dims.*(p.member) != 0.0; });
        if (any && spec.levels[i].region != engine::Region::Pelvis)
            levels.push_back(static_cast<int>(i));
    }
    if (levels == m_levels) {
        // Same rows (an edit, undo or redo): update the values in place, keeping the current cell.
        if (!m_levels.empty())
            emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
        return;
    }
    beginResetModel();
    m_levels = std::move(levels);
    endResetModel();
}

int DimensionTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_levels.size());
}

int DimensionTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(params().size());
}

int DimensionTableModel::levelOfRow(int row) const {
    return row >= 0 && row < rowCount() ? m_levels[static_cast<std::size_t>(row)] : -1;
}

int DimensionTableModel::rowOfLevel(int specLevel) const {
    const auto it = std::find(m_levels.begin(), m_levels.end(), specLevel);
    return it == m_levels.end() ? -1 : static_cast<int>(it - m_levels.begin());
}

int DimensionTableModel::rowOf(const QString& name) const {
    return rowOfLevel(m_editor->spec().indexOf(name.toStdString()));
}

int DimensionTableModel::columnOf(const QString& key) {
    for (std::size_t c = 0; c < params().size(); ++c)
        if (QString::fromUtf8(params()[c].key.data(),
                              static_cast<qsizetype>(params()[c].key.size())) == key)
            return static_cast<int>(c);
    return -1;
}

QString DimensionTableModel::levelName(int row) const {
    const engine::LevelSpec& level =
        m_editor->spec().levels[static_cast<std::size_t>(levelOfRow(row))];
    return level.region == engine::Region::Sacrum ? tr("Sacrum (S1)")
                                                  : QString::fromStdString(level.name);
}

QString DimensionTableModel::unitOf(int column) {
    return isAngle(column) ? tr("°") : tr("mm");
}

QString DimensionTableModel::labelOf(int column) {
    const auto& p = params()[static_cast<std::size_t>(column)];
    return PropertiesPanel::dimensionLabel(p.key, p.label);
}

double DimensionTableModel::displayValue(int row, int column) const {
    const auto& level = m_editor->spec().levels[static_cast<std::size_t>(levelOfRow(row))];
    return toDisplay(column, level.dims.*(params()[static_cast<std::size_t>(column)].member));
}

std::optional<double> DimensionTableModel::templateValue(int row, int column) const {
    const auto& level = m_reference.levels[static_cast<std::size_t>(levelOfRow(row))];
    const double t = level.dims.*(params()[static_cast<std::size_t>(column)].member);
    if (t == 0.0 && !isAngle(column))
        return std::nullopt;
    return toDisplay(column, t);
}

std::optional<std::pair<double, double>> DimensionTableModel::range(int row, int column) const {
    const auto r = engine::normalRange(m_reference, static_cast<std::size_t>(levelOfRow(row)),
                                       params()[static_cast<std::size_t>(column)]);
    if (!r)
        return std::nullopt;
    return std::make_pair(toDisplay(column, r->low), toDisplay(column, r->high));
}

QString DimensionTableModel::describe(int row, int column) const {
    if (row < 0 || column < 0 || row >= rowCount() || column >= columnCount())
        return {};
    const QString unit = unitOf(column);
    const auto t = templateValue(row, column);
    if (!t)
        return tr("%1 · %2: not used at this level").arg(levelName(row), labelOf(column));
    const auto r = range(row, column);
    const QString rangeLabel = isAngle(column) ? tr("normal range (template ±30 %, at least ±5°)")
                                               : tr("normal range (template ±30 %)");
    return tr("%1 · %2: %3 %4 · template (published normal, scaled to the subject): "
              "%5 %4 · %6: %7–%8 %4")
        .arg(levelName(row), labelOf(column), number(displayValue(row, column)), unit, number(*t),
             rangeLabel, number(r->first), number(r->second));
}

QVariant DimensionTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const int row = index.row();
    const int column = index.column();
    const auto t = templateValue(row, column);
    switch (role) {
    case Qt::DisplayRole:
        return t ? number(displayValue(row, column)) : QStringLiteral("—");
    case Qt::EditRole:
        return displayValue(row, column);
    case Qt::ToolTipRole:
        return describe(row, column).replace(QStringLiteral(" · "), QStringLiteral("\n"));
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole:
        // Cells changed from the template are tinted, so a patient's customisation stands out.
        if (t && std::abs(displayValue(row, column) - *t) > 0.05)
            return QBrush(QColor(255, 236, 179));
        return {};
    case kTemplateRole:
        return t ? QVariant(*t) : QVariant();
    case kRangeLowRole:
        if (const auto r = range(row, column))
            return r->first;
        return {};
    case kRangeHighRole:
        if (const auto r = range(row, column))
            return r->second;
        return {};
    default:
        return {};
    }
}

QVariant DimensionTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation == Qt::Vertical) {
        if (role == Qt::DisplayRole && section >= 0 && section < rowCount())
            return levelName(section);
        return {};
    }
    if (section < 0 || section >= columnCount())
        return {};
    if (role == Qt::DisplayRole) {
        // Two lines for the name (QHeaderView does not wrap), one for the unit.
        const QString label = labelOf(section);
        int split = -1;
        for (int i = 0; i < label.size(); ++i)
            if (label[i] == QLatin1Char(' ') &&
                (split < 0 || std::abs(i - label.size() / 2) < std::abs(split - label.size() / 2)))
                split = i;
        const QString name =
            split < 0 ? label : label.left(split) + QLatin1Char('\n') + label.mid(split + 1);
        return tr("%1\n(%2)").arg(name, unitOf(section));
    }
    if (role == Qt::ToolTipRole)
        return tr("%1 in %2. Hover over a cell for the template value and the normal range.")
            .arg(labelOf(section), unitOf(section));
    return {};
}

Qt::ItemFlags DimensionTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
    if (templateValue(index.row(), index.column()))
        f |= Qt::ItemIsEditable;
    return f;
}

bool DimensionTableModel::refuse(const QString& message) {
    emit valueRefused(message);
    return false;
}

bool DimensionTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable))
        return false;
    const int row = index.row();
    const int column = index.column();
    const QString where = tr("%1, %2").arg(levelName(row), labelOf(column));
    const QString unit = unitOf(column);

    bool ok = false;
    double shown = 0;
    if (value.userType() == QMetaType::Double || value.userType() == QMetaType::Int) {
        shown = value.toDouble(&ok);
    } else {
        QString text = value.toString().trimmed();
        text.remove(QStringLiteral("mm")).remove(QStringLiteral("°")).remove(QLatin1Char(' '));
        shown = QLocale().toDouble(text, &ok);
        if (!ok)
            shown = QLocale::c().toDouble(text, &ok);
    }
    m_lastViolation.reset();
    if (!ok || !std::isfinite(shown))
        return refuse(tr("%1: \"%2\" is not a number. Enter the value in %3.")
                          .arg(where, value.toString(), unit));

    const int specLevel = levelOfRow(row);
    engine::SpineSpec spec = m_editor->spec();
    engine::LevelSpec& level = spec.levels[static_cast<std::size_t>(specLevel)];
    const auto& p = params()[static_cast<std::size_t>(column)];
    const double si = fromDisplay(column, shown);
    if (std::abs(level.dims.*(p.member) - si) < 1e-12)
        return true;
    // The engine's rules (engine/anatomy/anatomy_rules.h), worded here in the interface's language.
    m_lastViolation =
        engine::checkDimensionValue(m_reference, spec, static_cast<std::size_t>(specLevel), p, si);
    if (m_lastViolation) {
        const engine::DimensionViolation& v = *m_lastViolation;
        switch (v.rule) {
        case engine::DimensionRule::NotANumber:
            return refuse(tr("%1: \"%2\" is not a number. Enter the value in %3.")
                              .arg(where, value.toString(), unit));
        case engine::DimensionRule::NotPositive:
            return refuse(tr("%1: %2 %3 is impossible: a length must be positive.")
                              .arg(where, number(shown), unit));
        case engine::DimensionRule::OutsideNormalRange:
            return refuse(tr("%1: %2 %3 is outside the normal range %4–%5 %3 (template ±30 "
                             "%). The value was not changed.")
                              .arg(where, number(shown), unit,
                                   number(toDisplay(column, v.range.low)),
                                   number(toDisplay(column, v.range.high))));
        case engine::DimensionRule::CanalNotNarrowerThanSpan:
            return refuse(tr("%1: the spinal canal (%2 mm) must be narrower than the transverse "
                             "process span (%3 mm). The value was not changed.")
                              .arg(where, number(toMm(v.value)), number(toMm(v.other))));
        }
    }
    level.dims.*(p.member) = si;

    QString error;
    const QString text = tr("Set %1 to %2 %3").arg(where, number(shown), unit);
    if (!m_editor->submitEdit(text, spec, QStringLiteral("dim/%1/%2").arg(specLevel).arg(column),
                              &error))
        return refuse(tr("%1: %2").arg(where, error));
    return true;
}

} // namespace spine::widgets
