#include "widgets/case_panel.h"

#include "widgets/case_editor.h"
#include "widgets/units.h"

#include <QAbstractItemView>
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTabWidget>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spine::widgets {

namespace {

constexpr double kMm = engine::kMPerMm;
constexpr double kDeg = engine::kRadPerDeg;

QString dofName(int dof) {
    static const char* const names[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    return QString::fromLatin1(names[dof]);
}

QString fromStd(const std::string& s) {
    return QString::fromStdString(s);
}

engine::SpineCase* activeCaseOf(engine::Project& p, int index) {
    if (index < 0 || index >= static_cast<int>(p.cases.size()))
        return nullptr;
    return &p.cases[static_cast<std::size_t>(index)];
}

const engine::SpineCase* activeCaseOf(const engine::Project& p, int index) {
    if (index < 0 || index >= static_cast<int>(p.cases.size()))
        return nullptr;
    return &p.cases[static_cast<std::size_t>(index)];
}

/// Replaces every constraint of `level` in `c` by `k` (dropped if it fixes nothing).
void setLevelConstraint(engine::SpineCase& c, const std::string& level,
                        const engine::CaseConstraint& k) {
    auto& list = c.constraints;
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const engine::CaseConstraint& x) { return x.level == level; }),
               list.end());
    if (std::any_of(k.fixed.begin(), k.fixed.end(), [](bool f) { return f; })) {
        engine::CaseConstraint n = k;
        n.level = level;
        n.field = "boundary_conditions[" + std::to_string(list.size()) + "]";
        list.push_back(n);
    }
    for (std::size_t i = 0; i < list.size(); ++i)
        list[i].field = "boundary_conditions[" + std::to_string(i) + "]";
}

engine::CaseConstraint mergedConstraint(const engine::SpineCase& c, const std::string& level) {
    engine::CaseConstraint k;
    k.level = level;
    for (const engine::CaseConstraint& x : c.constraints) {
        if (x.level != level)
            continue;
        for (std::size_t d = 0; d < 6; ++d) {
            if (x.fixed[d]) {
                k.fixed[d] = true;
                k.value[d] = x.value[d];
            }
        }
    }
    return k;
}

void renumberLoads(engine::SpineCase& c) {
    for (std::size_t i = 0; i < c.loads.size(); ++i)
        c.loads[i].field = "loads[" + std::to_string(i) + "]";
}

/// A combo-box editor for the columns whose model offers choices.
class ChoiceDelegate : public QStyledItemDelegate {
public:
    ChoiceDelegate(LoadTableModel* model, QObject* parent)
        : QStyledItemDelegate(parent), m_model(model) {}

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override {
        const QStringList choices = m_model->choices(index.column(), index.row());
        if (choices.isEmpty())
            return QStyledItemDelegate::createEditor(parent, option, index);
        auto* combo = new QComboBox(parent);
        combo->addItems(choices);
        return combo;
    }
    void setEditorData(QWidget* editor, const QModelIndex& index) const override {
        if (auto* combo = qobject_cast<QComboBox*>(editor)) {
            combo->setCurrentText(index.data(Qt::EditRole).toString());
            return;
        }
        QStyledItemDelegate::setEditorData(editor, index);
    }
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override {
        if (auto* combo = qobject_cast<QComboBox*>(editor)) {
            model->setData(index, combo->currentText(), Qt::EditRole);
            return;
        }
        QStyledItemDelegate::setModelData(editor, model, index);
    }

private:
    LoadTableModel* m_model;
};

} // namespace

void applyConstraintPreset(engine::SpineCase& c, ConstraintPreset preset) {
    engine::CaseConstraint k;
    switch (preset) {
    case ConstraintPreset::PelvisFixed:
        k.fixed.fill(true);
        setLevelConstraint(c, "Pelvis", k);
        break;
    case ConstraintPreset::SeatedPelvis:
        // Ischial tuberosities on the seat: the seat holds the pelvis up (Y), friction holds it in
        // X and Z, the two contacts hold lateral tilt (RX) and axial rotation (RY); pelvic tilt
        // (RZ) rolls on the tuberosities and is left free (a backrest or a fixed tilt holds it).
        k.fixed = {true, true, true, true, true, false};
        setLevelConstraint(c, "Pelvis", k);
        break;
    case ConstraintPreset::ProneT1: {
        k = mergedConstraint(c, "T1");
        k.fixed[0] = true;
        k.fixed[2] = true;
        k.value[0] = 0;
        k.value[2] = 0;
        setLevelConstraint(c, "T1", k);
        break;
    }
    case ConstraintPreset::Free:
        c.constraints.clear();
        break;
    }
}

QStringList modelLevels(const engine::SpineAnatomy& anatomy, const engine::SpineCase& c) {
    QStringList levels;
    const int top = anatomy.indexOf(c.model.topLevel);
    for (std::size_t i = static_cast<std::size_t>(std::max(top, 0)); i < anatomy.vertebrae.size();
         ++i)
        levels << fromStd(anatomy.vertebrae[i].name);
    return levels;
}

// ---------------------------------------------------------------------------------------------
// BoundaryConditionModel

BoundaryConditionModel::BoundaryConditionModel(CaseEditor* editor, QObject* parent)
    : QAbstractTableModel(parent), m_editor(editor) {
    refresh();
}

void BoundaryConditionModel::refresh() {
    QStringList levels;
    std::vector<engine::CaseConstraint> rows;
    if (const engine::SpineCase* c = activeCaseOf(m_editor->project(), m_editor->activeCase())) {
        levels = modelLevels(m_editor->anatomy(), *c);
        // Constraints on levels outside the model (e.g. above its top level) still show, so the
        // checks' message can be acted on here.
        for (const engine::CaseConstraint& k : c->constraints)
            if (!levels.contains(fromStd(k.level)))
                levels << fromStd(k.level);
        for (const QString& level : levels)
            rows.push_back(mergedConstraint(*c, level.toStdString()));
    }
    // Same rows: update in place, so an open cell editor and the selection survive the edit it
    // just committed.
    if (levels == m_levels && !rows.empty()) {
        m_rows = std::move(rows);
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
        return;
    }
    beginResetModel();
    m_levels = std::move(levels);
    m_rows = std::move(rows);
    endResetModel();
}

int BoundaryConditionModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int BoundaryConditionModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : 6;
}

engine::CaseConstraint BoundaryConditionModel::rowConstraint(int row) const {
    return m_rows.at(static_cast<std::size_t>(row));
}

int BoundaryConditionModel::rowOfLevel(const QString& level) const {
    return static_cast<int>(m_levels.indexOf(level));
}

QVariant BoundaryConditionModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const auto& k = m_rows[static_cast<std::size_t>(index.row())];
    const auto d = static_cast<std::size_t>(index.column());
    const bool rotation = index.column() >= 3;
    const double shown = rotation ? toDeg(k.value[d]) : toMm(k.value[d]);
    switch (role) {
    case Qt::CheckStateRole:
        return k.fixed[d] ? Qt::Checked : Qt::Unchecked;
    case Qt::DisplayRole:
        if (!k.fixed[d])
            return QString();
        if (shown == 0)
            return tr("fixed");
        return rotation ? tr("%1°").arg(shown, 0, 'g', 4) : tr("%1 mm").arg(shown, 0, 'g', 4);
    case Qt::EditRole:
        return shown;
    case Qt::ToolTipRole:
        if (!k.fixed[d])
            return tr("%1 %2 is free. Tick to fix it; type a value to prescribe a %3.")
                .arg(m_levels[index.row()], dofName(index.column()),
                     rotation ? tr("rotation (degrees)") : tr("displacement (mm)"));
        return tr("%1 %2 is fixed at %3 %4.")
            .arg(m_levels[index.row()], dofName(index.column()))
            .arg(shown)
            .arg(rotation ? tr("degrees") : tr("mm"));
    case Qt::TextAlignmentRole:
        return int(Qt::AlignCenter);
    default:
        return {};
    }
}

void BoundaryConditionModel::submit(int row, const engine::CaseConstraint& k, const QString& text,
                                    const QString& mergeKey) {
    engine::Project p = m_editor->project();
    engine::SpineCase* c = activeCaseOf(p, m_editor->activeCase());
    if (c == nullptr)
        return;
    setLevelConstraint(*c, m_levels[row].toStdString(), k);
    QString error;
    if (!m_editor->submitProjectEdit(text, p, mergeKey, &error))
        emit editRefused(error);
}

bool BoundaryConditionModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid())
        return false;
    engine::CaseConstraint k = m_rows[static_cast<std::size_t>(index.row())];
    const auto d = static_cast<std::size_t>(index.column());
    const QString where = m_levels[index.row()] + QLatin1Char(' ') + dofName(index.column());
    if (role == Qt::CheckStateRole) {
        const bool fix = value.toInt() == Qt::Checked;
        k.fixed[d] = fix;
        k.value[d] = 0;
        // A prescribed rotation needs all three rotations fixed: freeing one clears the others'
        // values rather than leaving an impossible set.
        if (!fix && d >= 3)
            for (std::size_t r = 3; r < 6; ++r)
                k.value[r] = 0;
        submit(index.row(), k, fix ? tr("Fix %1").arg(where) : tr("Free %1").arg(where), {});
        return true;
    }
    if (role == Qt::EditRole) {
        bool ok = false;
        const double v = value.toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            emit editRefused(tr("%1: \"%2\" is not a number.").arg(where, value.toString()));
            return false;
        }
        const bool rotation = d >= 3;
        // The engine's rules (engine/cases/case_rules.h), worded here in the interface's language.
        m_lastViolation = rotation ? engine::checkPrescribedRotation(v * kDeg)
                                   : engine::checkPrescribedDisplacement(v * kMm);
        if (m_lastViolation && m_lastViolation->rule == engine::CaseRule::RotationBeyondModel) {
            emit editRefused(tr("%1: a prescribed rotation of %2° is beyond what the beam model "
                                "represents (at most 90°).")
                                 .arg(where)
                                 .arg(v));
            return false;
        }
        if (m_lastViolation && m_lastViolation->rule == engine::CaseRule::DisplacementBeyondSpine) {
            emit editRefused(
                tr("%1: a prescribed displacement of %2 mm is larger than the spine itself "
                   "allows (at most 200 mm).")
                    .arg(where)
                    .arg(v));
            return false;
        }
        k.fixed[d] = true;
        k.value[d] = rotation ? v * kDeg : v * kMm;
        if (rotation && v != 0)
            for (std::size_t r = 3; r < 6; ++r)
                k.fixed[r] = true; // the engine needs all three rotations for a prescribed one
        submit(index.row(), k, tr("Prescribe %1").arg(where), QStringLiteral("bc-") + where);
        return true;
    }
    return false;
}

Qt::ItemFlags BoundaryConditionModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable | Qt::ItemIsEditable;
}

QVariant BoundaryConditionModel::headerData(int section, Qt::Orientation orientation,
                                            int role) const {
    if (role == Qt::DisplayRole) {
        if (orientation == Qt::Vertical)
            return section < m_levels.size() ? m_levels[section] : QString();
        static const char* const headers[6] = {
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel", "X (mm)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel", "Y (mm)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel", "Z (mm)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel", "RX (°)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel", "RY (°)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel", "RZ (°)")};
        return tr(headers[section]);
    }
    if (role == Qt::ToolTipRole && orientation == Qt::Horizontal) {
        static const char* const tips[6] = {
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel",
                              "Translation along X (anterior)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel",
                              "Translation along Y (superior)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel",
                              "Translation along Z (right)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel",
                              "Rotation about X (lateral bending)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel",
                              "Rotation about Y (axial rotation)"),
            QT_TRANSLATE_NOOP("spine::widgets::BoundaryConditionModel",
                              "Rotation about Z (flexion-extension)")};
        return tr(tips[section]);
    }
    return {};
}

// ---------------------------------------------------------------------------------------------
// LoadTableModel

LoadTableModel::LoadTableModel(CaseEditor* editor, QObject* parent)
    : QAbstractTableModel(parent), m_editor(editor) {
    refresh();
}

void LoadTableModel::refresh() {
    std::vector<engine::CaseLoad> loads;
    QStringList levels;
    if (const engine::SpineCase* c = activeCaseOf(m_editor->project(), m_editor->activeCase())) {
        loads = c->loads;
        levels = modelLevels(m_editor->anatomy(), *c);
    }
    // Same rows: update in place (an open editor and the selection survive).
    if (loads.size() == m_loads.size() && !loads.empty()) {
        m_loads = std::move(loads);
        m_levels = std::move(levels);
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
        return;
    }
    beginResetModel();
    m_loads = std::move(loads);
    m_levels = std::move(levels);
    endResetModel();
}

int LoadTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_loads.size());
}

int LoadTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString LoadTableModel::typeName(engine::CaseLoad::Kind kind) {
    switch (kind) {
    case engine::CaseLoad::Kind::Force:
        return tr("Force");
    case engine::CaseLoad::Kind::Moment:
        return tr("Moment");
    case engine::CaseLoad::Kind::FollowerLoad:
        return tr("Follower load");
    }
    return {};
}

QString LoadTableModel::pointName(char point) {
    return point == 0 ? tr("centre") : QString(QLatin1Char(point));
}

QStringList LoadTableModel::choices(int column, int row) const {
    if (row < 0 || row >= static_cast<int>(m_loads.size()))
        return {};
    const engine::CaseLoad& l = m_loads[static_cast<std::size_t>(row)];
    switch (column) {
    case Type:
        return {typeName(engine::CaseLoad::Kind::Force), typeName(engine::CaseLoad::Kind::Moment),
                typeName(engine::CaseLoad::Kind::FollowerLoad)};
    case Level:
        return m_levels;
    case Point:
        if (l.kind == engine::CaseLoad::Kind::FollowerLoad)
            return m_levels;
        if (l.kind == engine::CaseLoad::Kind::Force)
            return {pointName(0),        QStringLiteral("A"), QStringLiteral("B"),
                    QStringLiteral("C"), QStringLiteral("D"), QStringLiteral("E")};
        return {};
    default:
        return {};
    }
}

QVariant LoadTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const engine::CaseLoad& l = m_loads[static_cast<std::size_t>(index.row())];
    const bool follower = l.kind == engine::CaseLoad::Kind::FollowerLoad;
    if (role == Qt::CheckStateRole && index.column() == Follower && !follower)
        return l.follower ? Qt::Checked : Qt::Unchecked;
    if (role == Qt::ToolTipRole) {
        if (follower)
            return tr("A compressive follower load (N) along the line of the vertebral body "
                      "centres from %1 to %2 (Patwardhan).")
                .arg(fromStd(l.from), fromStd(l.to));
        if (index.column() == Follower)
            return tr("Ticked: the load turns with the vertebra (fixed in its frame). Unticked: "
                      "it keeps its direction in the world.");
        return l.kind == engine::CaseLoad::Kind::Force
                   ? tr("Force in newtons (world axes: X anterior, Y superior, Z right) at a "
                        "point of the vertebra: its body centre or landmark A-E.")
                   : tr("Moment in newton metres about the world axes (X anterior, Y superior, Z "
                        "right).");
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (index.column()) {
    case Type:
        return typeName(l.kind);
    case Level:
        return fromStd(follower ? l.from : l.level);
    case Point:
        if (follower)
            return fromStd(l.to);
        if (l.kind != engine::CaseLoad::Kind::Force)
            return QString();
        if (role == Qt::DisplayRole && l.offset.squaredNorm() > 0)
            return tr("%1 + (%2, %3, %4) mm")
                .arg(pointName(l.point))
                .arg(toMm(l.offset.x()), 0, 'f', 1)
                .arg(toMm(l.offset.y()), 0, 'f', 1)
                .arg(toMm(l.offset.z()), 0, 'f', 1);
        return pointName(l.point);
    case X:
        return follower ? l.magnitude : l.vector.x();
    case Y:
        return follower ? QVariant() : QVariant(l.vector.y());
    case Z:
        return follower ? QVariant() : QVariant(l.vector.z());
    default:
        return {};
    }
}

bool LoadTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid())
        return false;
    engine::Project p = m_editor->project();
    engine::SpineCase* c = activeCaseOf(p, m_editor->activeCase());
    if (c == nullptr || index.row() >= static_cast<int>(c->loads.size()))
        return false;
    engine::CaseLoad& l = c->loads[static_cast<std::size_t>(index.row())];
    const QString what = tr("load %1").arg(index.row() + 1);
    QString text = tr("Edit %1").arg(what);
    QString mergeKey;
    if (role == Qt::CheckStateRole && index.column() == Follower) {
        l.follower = value.toInt() == Qt::Checked;
    } else if (role == Qt::EditRole) {
        const QString s = value.toString();
        switch (index.column()) {
        case Type: {
            engine::CaseLoad::Kind kind = l.kind;
            for (auto k : {engine::CaseLoad::Kind::Force, engine::CaseLoad::Kind::Moment,
                           engine::CaseLoad::Kind::FollowerLoad})
                if (s == typeName(k))
                    kind = k;
            if (kind == l.kind)
                return false;
            if (kind == engine::CaseLoad::Kind::FollowerLoad) {
                l.from = l.level.empty()
                             ? (m_levels.isEmpty() ? std::string() : m_levels.first().toStdString())
                             : l.level;
                l.to = "Sacrum";
                l.magnitude = l.magnitude > 0 ? l.magnitude : 400;
            } else if (l.kind == engine::CaseLoad::Kind::FollowerLoad) {
                l.level = l.from;
                l.vector.setZero();
            }
            l.kind = kind;
            text = tr("Change %1 to a %2").arg(what, s);
            break;
        }
        case Level:
            if (!m_levels.contains(s)) {
                emit editRefused(tr("%1: \"%2\" is not a level of the model.").arg(what, s));
                return false;
            }
            (l.kind == engine::CaseLoad::Kind::FollowerLoad ? l.from : l.level) = s.toStdString();
            break;
        case Point:
            if (l.kind == engine::CaseLoad::Kind::FollowerLoad) {
                if (!m_levels.contains(s)) {
                    emit editRefused(tr("%1: \"%2\" is not a level of the model.").arg(what, s));
                    return false;
                }
                l.to = s.toStdString();
            } else if (s == pointName(0)) {
                l.point = 0;
                l.offset.setZero();
            } else if (s.size() == 1 && s[0] >= QLatin1Char('A') && s[0] <= QLatin1Char('E')) {
                l.point = static_cast<char>(s[0].toLatin1());
                l.offset.setZero();
            } else {
                emit editRefused(tr("%1: the point must be the centre or a landmark A-E, not "
                                    "\"%2\".")
                                     .arg(what, s));
                return false;
            }
            break;
        case X:
        case Y:
        case Z: {
            bool ok = false;
            const double v = s.toDouble(&ok);
            const double v2 = ok ? v : QLocale().toDouble(s, &ok);
            if (!ok || !std::isfinite(v2)) {
                emit editRefused(tr("%1: \"%2\" is not a number.").arg(what, s));
                return false;
            }
            // The engine's rules (engine/cases/case_rules.h), worded here in the interface's
            // language.
            const bool followerLoad = l.kind == engine::CaseLoad::Kind::FollowerLoad;
            m_lastViolation =
                followerLoad ? engine::checkFollowerForce(v2) : engine::checkLoadComponent(v2);
            if (m_lastViolation &&
                m_lastViolation->rule == engine::CaseRule::LoadBeyondPhysiology) {
                emit editRefused(tr("%1: %2 is far beyond any physiological load (at most "
                                    "100 000 N or N m).")
                                     .arg(what)
                                     .arg(v2));
                return false;
            }
            if (followerLoad) {
                if (index.column() != X)
                    return false;
                if (m_lastViolation) {
                    emit editRefused(
                        tr("%1: a follower load is a compression: give a positive force (N).")
                            .arg(what));
                    return false;
                }
                l.magnitude = v2;
            } else {
                l.vector[index.column() - X] = v2;
            }
            mergeKey = QStringLiteral("load-%1-%2").arg(index.row()).arg(index.column());
            break;
        }
        default:
            return false;
        }
    } else {
        return false;
    }
    QString error;
    if (!m_editor->submitProjectEdit(text, p, mergeKey, &error)) {
        emit editRefused(error);
        return false;
    }
    return true;
}

Qt::ItemFlags LoadTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    const engine::CaseLoad& l = m_loads[static_cast<std::size_t>(index.row())];
    const bool follower = l.kind == engine::CaseLoad::Kind::FollowerLoad;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == Follower)
        return follower ? Qt::ItemFlags(Qt::ItemIsSelectable) : f | Qt::ItemIsUserCheckable;
    if (follower && (index.column() == Y || index.column() == Z))
        return Qt::ItemIsSelectable;
    if (l.kind == engine::CaseLoad::Kind::Moment && index.column() == Point)
        return Qt::ItemIsSelectable;
    return f | Qt::ItemIsEditable;
}

QVariant LoadTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case Type:
        return tr("Type");
    case Level:
        return tr("Level / from");
    case Point:
        return tr("Point / to");
    case X:
        return tr("X (N, N m)");
    case Y:
        return tr("Y");
    case Z:
        return tr("Z");
    case Follower:
        return tr("Follows vertebra");
    default:
        return {};
    }
}

// ---------------------------------------------------------------------------------------------
// CasePanel

CasePanel::CasePanel(CaseEditor* editor, QWidget* parent)
    : QWidget(parent), m_editor(editor), m_bcModel(new BoundaryConditionModel(editor, this)),
      m_loadModel(new LoadTableModel(editor, this)) {
    auto* layout = new QVBoxLayout(this);

    auto* caseRow = new QHBoxLayout;
    m_caseList = new QListWidget;
    m_caseList->setMaximumHeight(92);
    m_caseList->setToolTip(tr("The project's load cases. The selected one is edited below and "
                              "solved with Analysis ▸ Solve (F5)."));
    caseRow->addWidget(m_caseList, 1);
    auto* caseButtons = new QVBoxLayout;
    auto button = [&](const QString& text, const QString& tip) {
        auto* b = new QToolButton;
        b->setText(text);
        b->setToolTip(tip);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        caseButtons->addWidget(b);
        return b;
    };
    m_newCase = button(tr("New"), tr("A new load case with the pelvis fixed and no loads"));
    m_newCase->setObjectName(QStringLiteral("newCaseButton"));
    m_duplicateCase = button(tr("Duplicate"), tr("A copy of the selected load case"));
    m_removeCase = button(tr("Remove"), tr("Removes the selected load case"));
    m_shippedCases = button(tr("Examples"), tr("Adds one of the load cases shipped with "
                                               "SpineLab (from the chapter)"));
    m_shippedCases->setPopupMode(QToolButton::InstantPopup);
    auto* shippedMenu = new QMenu(m_shippedCases);
    m_shippedCases->setMenu(shippedMenu);
    connect(shippedMenu, &QMenu::aboutToShow, this, [this, shippedMenu] {
        shippedMenu->clear();
        try {
            for (const engine::SpineCase& c : engine::defaultLoadCases()) {
                QAction* a = shippedMenu->addAction(fromStd(c.name));
                a->setToolTip(fromStd(c.description));
                connect(a, &QAction::triggered, this, [this, c] { addCase(c); });
            }
        } catch (const std::exception& e) {
            QAction* a = shippedMenu->addAction(tr("The shipped load cases could not be read: %1")
                                                    .arg(QString::fromLocal8Bit(e.what())));
            a->setEnabled(false);
        }
    });
    caseButtons->addStretch();
    caseRow->addLayout(caseButtons);
    layout->addLayout(caseRow);

    auto* form = new QFormLayout;
    m_name = new QLineEdit;
    form->addRow(tr("Name:"), m_name);
    m_description = new QLabel;
    m_description->setWordWrap(true);
    m_description->setStyleSheet(QStringLiteral("color: palette(mid);"));
    form->addRow(m_description);
    auto* analysisRow = new QHBoxLayout;
    m_analysis = new QComboBox;
    m_analysis->addItem(tr("Static (load steps)"), int(engine::CaseAnalysis::Static));
    m_analysis->addItem(tr("Dynamic, implicit"), int(engine::CaseAnalysis::Implicit));
    m_analysis->addItem(tr("Dynamic, explicit"), int(engine::CaseAnalysis::Explicit));
    analysisRow->addWidget(m_analysis, 1);
    analysisRow->addWidget(new QLabel(tr("Steps:")));
    m_loadSteps = new QSpinBox;
    m_loadSteps->setRange(1, 10000);
    m_loadSteps->setToolTip(tr("Static analysis: the loads are applied in this many equal "
                               "steps; each step is one result frame (a force sweep)."));
    analysisRow->addWidget(m_loadSteps);
    form->addRow(tr("Analysis:"), analysisRow);
    auto* modelRow = new QHBoxLayout;
    m_topLevel = new QComboBox;
    m_topLevel->setToolTip(tr("The most cranial vertebra of the beam model; the model runs from "
                              "it down to the pelvis."));
    modelRow->addWidget(m_topLevel, 1);
    m_gravity = new QCheckBox(tr("Gravity"));
    m_gravity->setToolTip(tr("The weight of each segment (9.81 m/s² downwards) acts on the "
                             "vertebrae."));
    modelRow->addWidget(m_gravity);
    form->addRow(tr("Model from:"), modelRow);
    layout->addLayout(form);

    m_tabs = new QTabWidget;
    // Boundary conditions.
    auto* bcPage = new QWidget;
    auto* bcLayout = new QVBoxLayout(bcPage);
    auto* presetRow = new QHBoxLayout;
    m_preset = new QComboBox;
    m_preset->addItem(tr("Pelvis fixed (6 DOF)"), int(ConstraintPreset::PelvisFixed));
    m_preset->addItem(tr("T1 constrained in the horizontal plane (prone)"),
                      int(ConstraintPreset::ProneT1));
    m_preset->addItem(tr("Seated: pelvis on seat"), int(ConstraintPreset::SeatedPelvis));
    m_preset->addItem(tr("Free (no constraints)"), int(ConstraintPreset::Free));
    m_preset->setItemData(2,
                          tr("The seat holds the pelvis up, friction holds it in X and Z, the "
                             "ischial tuberosities hold lateral tilt and axial rotation; pelvic "
                             "tilt (RZ) stays free: add a backrest or fix RZ."),
                          Qt::ToolTipRole);
    presetRow->addWidget(new QLabel(tr("Preset:")));
    presetRow->addWidget(m_preset, 1);
    auto* applyPresetButton = new QPushButton(tr("Apply"));
    presetRow->addWidget(applyPresetButton);
    bcLayout->addLayout(presetRow);
    m_bcView = new QTableView;
    m_bcView->setModel(m_bcModel);
    m_bcView->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_bcView->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_bcView->setMinimumHeight(150);
    m_bcView->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                              QAbstractItemView::AnyKeyPressed);
    bcLayout->addWidget(m_bcView);
    auto* bcHint = new QLabel(tr("Tick a cell to fix that DOF of the vertebra; double-click to "
                                 "prescribe a displacement (mm) or rotation (°). World axes: X "
                                 "anterior, Y superior, Z right."));
    bcHint->setWordWrap(true);
    bcLayout->addWidget(bcHint);
    m_tabs->addTab(bcPage, tr("Boundary Conditions"));

    // Loads.
    auto* loadPage = new QWidget;
    auto* loadLayout = new QVBoxLayout(loadPage);
    auto* loadButtons = new QHBoxLayout;
    auto* addForceButton = new QPushButton(tr("Add Force"));
    addForceButton->setToolTip(tr("A force on the selected vertebra (or T1)"));
    auto* addMomentButton = new QPushButton(tr("Add Moment"));
    auto* addFollowerButton = new QPushButton(tr("Add Follower Load"));
    m_removeLoad = new QPushButton(tr("Remove"));
    m_pickPoint = new QPushButton(tr("Pick Point"));
    m_pickPoint->setObjectName(QStringLiteral("pickPointButton"));
    m_pickPoint->setToolTip(tr("Then click on a vertebra in the 3D view: the selected force acts "
                               "at that point of its surface"));
    loadButtons->addWidget(addForceButton);
    loadButtons->addWidget(addMomentButton);
    loadButtons->addWidget(addFollowerButton);
    loadButtons->addStretch();
    loadButtons->addWidget(m_pickPoint);
    loadButtons->addWidget(m_removeLoad);
    loadLayout->addLayout(loadButtons);
    m_loadView = new QTableView;
    m_loadView->setModel(m_loadModel);
    m_loadView->setItemDelegate(new ChoiceDelegate(m_loadModel, m_loadView));
    m_loadView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_loadView->setSelectionMode(QAbstractItemView::SingleSelection);
    m_loadView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_loadView->horizontalHeader()->setStretchLastSection(true);
    m_loadView->setMinimumHeight(100);
    loadLayout->addWidget(m_loadView);
    auto* loadHint = new QLabel(tr("Forces in N, moments in N m, world axes. In the 3D view, "
                                   "drag the tail of the selected force arrow to change it."));
    loadHint->setWordWrap(true);
    loadLayout->addWidget(loadHint);
    m_tabs->addTab(loadPage, tr("Loads"));

    // Checks.
    auto* checkPage = new QWidget;
    auto* checkLayout = new QVBoxLayout(checkPage);
    m_checkSummary = new QLabel;
    m_checkSummary->setWordWrap(true);
    checkLayout->addWidget(m_checkSummary);
    m_checks = new QListWidget;
    m_checks->setWordWrap(true);
    checkLayout->addWidget(m_checks);
    m_tabs->addTab(checkPage, tr("Checks"));
    layout->addWidget(m_tabs, 1);

    m_solve = new QPushButton(tr("Solve"));
    m_solve->setToolTip(tr("Solves the selected load case (F5)"));
    layout->addWidget(m_solve);

    connect(m_caseList, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_refreshing && row >= 0 && row != m_editor->activeCase())
            m_editor->setActiveCase(row);
    });
    connect(m_newCase, &QToolButton::clicked, this, [this] {
        engine::SpineCase c;
        c.name = tr("Load case %1").arg(m_editor->project().cases.size() + 1).toStdString();
        c.spine = m_editor->project().spine;
        applyConstraintPreset(c, ConstraintPreset::PelvisFixed);
        addCase(c);
    });
    connect(m_duplicateCase, &QToolButton::clicked, this,
            [this] { duplicateCase(m_editor->activeCase()); });
    connect(m_removeCase, &QToolButton::clicked, this,
            [this] { removeCase(m_editor->activeCase()); });
    connect(m_name, &QLineEdit::editingFinished, this,
            [this] { renameCase(m_editor->activeCase(), m_name->text()); });
    connect(m_analysis, &QComboBox::activated, this, [this](int i) {
        setAnalysis(static_cast<engine::CaseAnalysis>(m_analysis->itemData(i).toInt()));
    });
    connect(m_loadSteps, &QSpinBox::editingFinished, this,
            [this] { setLoadSteps(m_loadSteps->value()); });
    connect(m_topLevel, &QComboBox::activated, this,
            [this](int i) { setTopLevel(m_topLevel->itemText(i)); });
    connect(m_gravity, &QCheckBox::clicked, this, [this](bool on) { setGravity(on); });
    connect(applyPresetButton, &QPushButton::clicked, this, [this] {
        applyPreset(static_cast<ConstraintPreset>(m_preset->currentData().toInt()));
    });
    connect(addForceButton, &QPushButton::clicked, this, [this] { addForce(m_currentLevel); });
    connect(addMomentButton, &QPushButton::clicked, this, [this] { addMoment(m_currentLevel); });
    connect(addFollowerButton, &QPushButton::clicked, this, [this] { addFollowerLoad(); });
    connect(m_removeLoad, &QPushButton::clicked, this, [this] {
        const QModelIndexList rows = m_loadView->selectionModel()->selectedRows();
        if (!rows.isEmpty())
            removeLoad(rows.first().row());
    });
    connect(m_pickPoint, &QPushButton::clicked, this, [this] {
        const QModelIndex current = m_loadView->currentIndex();
        if (current.isValid())
            emit pickPointRequested(current.row());
    });
    connect(m_loadView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (!m_refreshing)
                    emit loadSelected(current.isValid() ? current.row() : -1);
                updateEnabled();
            });
    connect(m_solve, &QPushButton::clicked, this, &CasePanel::solveRequested);
    connect(m_bcModel, &BoundaryConditionModel::editRefused, this, &CasePanel::editRefused);
    connect(m_loadModel, &LoadTableModel::editRefused, this, &CasePanel::editRefused);
    refresh();
}

void CasePanel::refresh() {
    m_refreshing = true;
    const engine::Project& p = m_editor->project();
    const int active = m_editor->activeCase();
    {
        const QSignalBlocker block(m_caseList);
        m_caseList->clear();
        for (const engine::SpineCase& c : p.cases)
            m_caseList->addItem(fromStd(c.name));
        m_caseList->setCurrentRow(active);
    }
    const engine::SpineCase* c = activeCaseOf(p, active);
    const int loadRow =
        m_loadView->currentIndex().isValid() ? m_loadView->currentIndex().row() : -1;
    m_bcModel->refresh();
    m_loadModel->refresh();
    // After a reset the selection is gone: select the same row again (an in-place update keeps
    // it, and re-selecting would close the cell editor that just committed).
    if (loadRow >= 0 && loadRow < m_loadModel->rowCount() &&
        m_loadView->currentIndex().row() != loadRow)
        m_loadView->selectRow(loadRow);
    {
        const QSignalBlocker b1(m_name), b2(m_analysis), b3(m_loadSteps), b4(m_topLevel),
            b5(m_gravity);
        m_name->setText(c ? fromStd(c->name) : QString());
        m_description->setText(c ? fromStd(c->description) : QString());
        m_description->setVisible(c != nullptr && !c->description.empty());
        if (c) {
            m_analysis->setCurrentIndex(m_analysis->findData(int(c->analysis)));
            m_loadSteps->setValue(c->loadSteps);
            m_topLevel->clear();
            for (const engine::Vertebra& v : m_editor->anatomy().vertebrae) {
                if (v.name == "Sacrum" || v.name == "Pelvis")
                    break;
                m_topLevel->addItem(fromStd(v.name));
            }
            m_topLevel->setCurrentText(fromStd(c->model.topLevel));
            m_gravity->setChecked(c->gravity.squaredNorm() > 0);
        }
    }
    refreshChecks();
    updateEnabled();
    m_refreshing = false;
}

void CasePanel::refreshChecks() {
    m_problems.clear();
    m_checks->clear();
    const engine::Project& p = m_editor->project();
    const int active = m_editor->activeCase();
    if (activeCaseOf(p, active) == nullptr) {
        m_checkSummary->setText(tr("No load case: add one with New or Examples."));
        m_tabs->setTabText(2, tr("Checks"));
        return;
    }
    try {
        m_problems = engine::validateCase(engine::caseForSolve(p, active), &m_editor->anatomy());
    } catch (const std::exception& e) {
        engine::CaseProblem problem;
        problem.severity = engine::CaseProblem::Severity::Error;
        problem.message = e.what();
        m_problems.push_back(problem);
    }
    int errors = 0;
    int warnings = 0;
    for (const engine::CaseProblem& problem : m_problems) {
        const bool error = problem.severity == engine::CaseProblem::Severity::Error;
        (error ? errors : warnings)++;
        QString text = fromStd(problem.message);
        if (!problem.level.empty() && !text.contains(fromStd(problem.level)))
            text = fromStd(problem.level) + QStringLiteral(": ") + text;
        auto* item =
            new QListWidgetItem(style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                                            : QStyle::SP_MessageBoxWarning),
                                text);
        item->setData(Qt::UserRole, fromStd(problem.level));
        item->setData(Qt::UserRole + 1, problem.dof);
        m_checks->addItem(item);
    }
    if (errors == 0 && warnings == 0)
        m_checkSummary->setText(tr("The load case is complete: it can be solved."));
    else if (errors == 0)
        m_checkSummary->setText(tr("%n warning(s); the load case can be solved.", "", warnings));
    else
        m_checkSummary->setText(tr("%n problem(s) to fix before solving:", "", errors) +
                                (warnings > 0
                                     ? QStringLiteral(" ") + tr("(and %n warning(s))", "", warnings)
                                     : QString()));
    m_tabs->setTabText(2, errors + warnings == 0 ? tr("Checks")
                                                 : tr("Checks (%1)").arg(errors + warnings));
    m_tabs->setTabIcon(2,
                       errors > 0 ? style()->standardIcon(QStyle::SP_MessageBoxCritical) : QIcon());
}

bool CasePanel::canSolve() const {
    if (activeCaseOf(m_editor->project(), m_editor->activeCase()) == nullptr)
        return false;
    return std::none_of(m_problems.begin(), m_problems.end(), [](const engine::CaseProblem& p) {
        return p.severity == engine::CaseProblem::Severity::Error;
    });
}

void CasePanel::updateEnabled() {
    const bool hasCase = activeCaseOf(m_editor->project(), m_editor->activeCase()) != nullptr;
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_duplicateCase, m_removeCase, m_name, m_analysis,
                                         m_loadSteps, m_topLevel, m_gravity, m_tabs})
        w->setEnabled(hasCase);
    m_loadSteps->setEnabled(hasCase &&
                            m_analysis->currentData().toInt() == int(engine::CaseAnalysis::Static));
    m_removeLoad->setEnabled(hasCase && m_loadView->currentIndex().isValid());
    const engine::SpineCase* c = activeCaseOf(m_editor->project(), m_editor->activeCase());
    const int row = m_loadView->currentIndex().isValid() ? m_loadView->currentIndex().row() : -1;
    m_pickPoint->setEnabled(c != nullptr && row >= 0 && row < static_cast<int>(c->loads.size()) &&
                            c->loads[static_cast<std::size_t>(row)].kind ==
                                engine::CaseLoad::Kind::Force);
    m_solve->setEnabled(canSolve());
    m_solve->setToolTip(canSolve() ? tr("Solves the selected load case (F5)")
                                   : tr("Fix the problems listed under Checks first"));
}

bool CasePanel::editProject(const QString& text, const engine::Project& p) {
    QString error;
    if (!m_editor->submitProjectEdit(text, p, {}, &error)) {
        emit editRefused(error);
        return false;
    }
    return true;
}

bool CasePanel::editCase(const QString& text, const std::function<void(engine::SpineCase&)>& change,
                         const QString& mergeKey) {
    engine::Project p = m_editor->project();
    engine::SpineCase* c = activeCaseOf(p, m_editor->activeCase());
    if (c == nullptr)
        return false;
    change(*c);
    QString error;
    if (!m_editor->submitProjectEdit(text, p, mergeKey, &error)) {
        emit editRefused(error);
        return false;
    }
    return true;
}

void CasePanel::applyPreset(ConstraintPreset preset) {
    const int i = m_preset->findData(int(preset));
    editCase(tr("Apply preset \"%1\"").arg(m_preset->itemText(i)),
             [&](engine::SpineCase& c) { applyConstraintPreset(c, preset); });
}

void CasePanel::addForce(const QString& level) {
    editCase(tr("Add force"), [&](engine::SpineCase& c) {
        engine::CaseLoad l;
        l.kind = engine::CaseLoad::Kind::Force;
        const QStringList levels = modelLevels(m_editor->anatomy(), c);
        l.level = levels.contains(level)
                      ? level.toStdString()
                      : (levels.isEmpty() ? c.model.topLevel : levels.first().toStdString());
        l.vector = Eigen::Vector3d(10, 0, 0);
        c.loads.push_back(l);
        renumberLoads(c);
    });
    m_loadView->selectRow(m_loadModel->rowCount() - 1);
}

void CasePanel::addMoment(const QString& level) {
    editCase(tr("Add moment"), [&](engine::SpineCase& c) {
        engine::CaseLoad l;
        l.kind = engine::CaseLoad::Kind::Moment;
        const QStringList levels = modelLevels(m_editor->anatomy(), c);
        l.level = levels.contains(level)
                      ? level.toStdString()
                      : (levels.isEmpty() ? c.model.topLevel : levels.first().toStdString());
        l.vector = Eigen::Vector3d(0, 0, 1);
        c.loads.push_back(l);
        renumberLoads(c);
    });
    m_loadView->selectRow(m_loadModel->rowCount() - 1);
}

void CasePanel::addFollowerLoad() {
    editCase(tr("Add follower load"), [&](engine::SpineCase& c) {
        engine::CaseLoad l;
        l.kind = engine::CaseLoad::Kind::FollowerLoad;
        const QStringList levels = modelLevels(m_editor->anatomy(), c);
        l.from = levels.isEmpty() ? c.model.topLevel : levels.first().toStdString();
        l.to = "Sacrum";
        l.magnitude = 400; // N, Patwardhan et al. 1999 applied up to 1200 N to lumbar spines
        c.loads.push_back(l);
        renumberLoads(c);
    });
    m_loadView->selectRow(m_loadModel->rowCount() - 1);
}

void CasePanel::removeLoad(int row) {
    editCase(tr("Remove load %1").arg(row + 1), [&](engine::SpineCase& c) {
        if (row >= 0 && row < static_cast<int>(c.loads.size()))
            c.loads.erase(c.loads.begin() + row);
        renumberLoads(c);
    });
}

bool CasePanel::setLoadPoint(int row, const QString& level, const Eigen::Vector3d& point_W) {
    const engine::SpineCase* current = activeCaseOf(m_editor->project(), m_editor->activeCase());
    if (current == nullptr || row < 0 || row >= static_cast<int>(current->loads.size()) ||
        current->loads[static_cast<std::size_t>(row)].kind != engine::CaseLoad::Kind::Force)
        return false;
    if (!modelLevels(m_editor->anatomy(), *current).contains(level)) {
        emit editRefused(tr("%1 is not in the beam model of this load case (it starts at %2): "
                            "pick a vertebra of the model.")
                             .arg(level, fromStd(current->model.topLevel)));
        return false;
    }
    const int index = m_editor->anatomy().indexOf(level.toStdString());
    const Eigen::Vector3d centre =
        m_editor->anatomy().vertebrae[static_cast<std::size_t>(index)].X_WV.translation();
    return editCase(tr("Put load %1 on the surface of %2").arg(row + 1).arg(level),
                    [&](engine::SpineCase& c) {
                        engine::CaseLoad& l = c.loads[static_cast<std::size_t>(row)];
                        l.level = level.toStdString();
                        l.point = 0;
                        l.offset = point_W - centre;
                    });
}

void CasePanel::addCase(const engine::SpineCase& newCase) {
    engine::Project p = m_editor->project();
    engine::SpineCase c = newCase;
    c.spine = p.spine;
    p.cases.push_back(c);
    if (editProject(tr("Add load case \"%1\"").arg(fromStd(c.name)), p))
        m_editor->setActiveCase(static_cast<int>(m_editor->project().cases.size()) - 1);
}

void CasePanel::duplicateCase(int index) {
    const engine::SpineCase* c = activeCaseOf(m_editor->project(), index);
    if (c == nullptr)
        return;
    engine::SpineCase copy = *c;
    copy.name = tr("%1 (copy)").arg(fromStd(c->name)).toStdString();
    addCase(copy);
}

void CasePanel::removeCase(int index) {
    engine::Project p = m_editor->project();
    if (activeCaseOf(p, index) == nullptr)
        return;
    const QString name = fromStd(p.cases[static_cast<std::size_t>(index)].name);
    p.cases.erase(p.cases.begin() + index);
    if (editProject(tr("Remove load case \"%1\"").arg(name), p))
        m_editor->setActiveCase(std::min(index, static_cast<int>(p.cases.size()) - 1));
}

void CasePanel::renameCase(int index, const QString& name) {
    const engine::SpineCase* current = activeCaseOf(m_editor->project(), index);
    const QString trimmed = name.trimmed();
    if (current == nullptr || trimmed.toStdString() == current->name)
        return;
    if (trimmed.isEmpty()) {
        emit editRefused(tr("A load case needs a name."));
        refresh();
        return;
    }
    editCase(tr("Rename load case to \"%1\"").arg(trimmed),
             [&](engine::SpineCase& c) { c.name = trimmed.toStdString(); });
}

void CasePanel::setAnalysis(engine::CaseAnalysis analysis) {
    editCase(tr("Change analysis"), [&](engine::SpineCase& c) {
        c.analysis = analysis;
        if (analysis == engine::CaseAnalysis::Explicit)
            c.dt = 0; // the stable step estimate
        else if (c.dt <= 0)
            c.dt = 1e-3;
    });
}

void CasePanel::setLoadSteps(int steps) {
    const engine::SpineCase* c = activeCaseOf(m_editor->project(), m_editor->activeCase());
    if (c == nullptr || c->loadSteps == steps)
        return;
    editCase(tr("Set %n load step(s)", "", steps),
             [&](engine::SpineCase& x) { x.loadSteps = steps; });
}

void CasePanel::setTopLevel(const QString& level) {
    editCase(tr("Model from %1 to the pelvis").arg(level),
             [&](engine::SpineCase& c) { c.model.topLevel = level.toStdString(); });
}

void CasePanel::setGravity(bool on) {
    editCase(on ? tr("Gravity on") : tr("Gravity off"), [&](engine::SpineCase& c) {
        c.gravity = on ? Eigen::Vector3d(0, -9.81, 0) : Eigen::Vector3d::Zero();
    });
}

} // namespace spine::widgets
