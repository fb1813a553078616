#include "widgets/patient_panel.h"

#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/subject_scaling.h"
#include "engine/anatomy/template_data.h"
#include "widgets/clinical_measures_view.h"
#include "widgets/coronal_curve_dialog.h"
#include "widgets/units.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>

namespace spine::widgets {

namespace {

QString num(double v, int decimals = 1) {
    return QLocale().toString(v, 'f', decimals);
}

QString sexName(engine::Sex s) {
    return s == engine::Sex::Male ? PatientPanel::tr("male") : PatientPanel::tr("female");
}

/// The measure key and end vertebrae (in sagittal_normal_ranges.csv) of each sagittal field.
struct FieldRange {
    const char* measure;
    const char* definition;
};
constexpr FieldRange kFieldRanges[PatientPanel::kSagittalFieldCount] = {
    {"cervical_lordosis", "C2-C7"},
    {"thoracic_kyphosis", "T1-T12"},
    {"lumbar_lordosis", "T12-S1"},
    {"pelvic_incidence", "PI"},
    {"pelvic_tilt", "PT"}};

struct RangeTable {
    std::vector<std::pair<std::string, PatientPanel::NormalRange>> rows;
    QString error;
};

/// resources/data/sagittal_normal_ranges.csv, read once.
const RangeTable& rangeTable() {
    static const RangeTable table = [] {
        RangeTable t;
        try {
            const engine::CsvTable csv = engine::CsvTable::read(engine::defaultDataDirectory() /
                                                                "sagittal_normal_ranges.csv");
            for (const auto& row : csv.rows()) {
                PatientPanel::NormalRange r;
                r.definition = QString::fromStdString(csv.field(row, "definition"));
                r.low = csv.number(row, "low");
                r.high = csv.number(row, "high");
                r.population = QString::fromStdString(csv.field(row, "population"));
                r.source = QString::fromStdString(csv.field(row, "source"));
                r.note = QString::fromStdString(csv.field(row, "note"));
                t.rows.emplace_back(csv.field(row, "measure"), r);
            }
        } catch (const std::exception& e) {
            t.error = QString::fromLocal8Bit(e.what());
        }
        return t;
    }();
    return table;
}

QString dashed(QString definition) {
    return definition.replace(QLatin1Char('-'), QChar(0x2013));
}

} // namespace

std::vector<PatientPanel::NormalRange> PatientPanel::normalRanges(SagittalField f) const {
    std::vector<NormalRange> out;
    for (const auto& [measure, r] : rangeTable().rows)
        if (measure == kFieldRanges[static_cast<int>(f)].measure)
            out.push_back(r);
    return out;
}

std::optional<PatientPanel::NormalRange> PatientPanel::normalRange(SagittalField f) const {
    for (const NormalRange& r : normalRanges(f))
        if (r.definition == QLatin1String(kFieldRanges[static_cast<int>(f)].definition))
            return r;
    return std::nullopt;
}

QString PatientPanel::bendingTitle(BendingCurve curve) {
    switch (curve) {
    case BendingCurve::ProximalThoracic:
        return tr("Proximal thoracic");
    case BendingCurve::MainThoracic:
        return tr("Main thoracic");
    case BendingCurve::ThoracolumbarLumbar:
        return tr("Thoracolumbar / lumbar");
    }
    return {};
}

engine::BendingCobbs PatientPanel::bendingCobbs() const {
    engine::BendingCobbs b;
    std::optional<double>* fields[] = {&b.proximalThoracic, &b.mainThoracic,
                                       &b.thoracolumbarLumbar};
    for (int i = 0; i < kBendingCurveCount; ++i) {
        const QDoubleSpinBox* spin = m_bending[static_cast<std::size_t>(i)];
        if (spin->value() > spin->minimum())
            *fields[i] = spin->value() * kRadPerDeg;
    }
    return b;
}

void PatientPanel::setBendingCobbs(const engine::BendingCobbs& bending) {
    const std::optional<double> fields[] = {bending.proximalThoracic, bending.mainThoracic,
                                            bending.thoracolumbarLumbar};
    for (int i = 0; i < kBendingCurveCount; ++i) {
        QDoubleSpinBox* spin = m_bending[static_cast<std::size_t>(i)];
        const QSignalBlocker block(spin);
        spin->setValue(fields[i] ? toDeg(*fields[i]) : spin->minimum());
    }
    refresh();
    emit bendingChanged();
}

void PatientPanel::updateNormalRanges(const double measuredDegrees[kSagittalFieldCount]) {
    for (int i = 0; i < kSagittalFieldCount; ++i) {
        const auto f = static_cast<SagittalField>(i);
        QLabel* normal = m_normal[static_cast<std::size_t>(i)];
        QLabel* measured = m_measured[static_cast<std::size_t>(i)];
        const std::optional<NormalRange> range = normalRange(f);
        QStringList tip;
        for (const NormalRange& r : normalRanges(f))
            tip << tr("<b>%1: %2° to %3°</b> (%4)<br>%5<br><i>%6</i>")
                       .arg(dashed(r.definition), num(r.low), num(r.high),
                            r.population.toHtmlEscaped(), r.source.toHtmlEscaped(),
                            r.note.toHtmlEscaped());
        if (!rangeTable().error.isEmpty())
            tip << tr("Normal ranges unavailable: %1").arg(rangeTable().error.toHtmlEscaped());
        normal->setToolTip(tip.join(QStringLiteral("<br><br>")));
        if (!range) {
            normal->setText(tr("—"));
            measured->setStyleSheet(QString());
            measured->setToolTip(QString());
            continue;
        }
        normal->setText(
            tr("%1–%2°").arg(num(range->low, range->low == std::round(range->low) ? 0 : 1),
                             num(range->high, range->high == std::round(range->high) ? 0 : 1)));
        const bool outside =
            measuredDegrees[i] < range->low - 0.05 || measuredDegrees[i] > range->high + 0.05;
        measured->setStyleSheet(outside ? QStringLiteral("color: #d35400; font-weight: bold;")
                                        : QString());
        measured->setToolTip(
            outside ? tr("Outside the normal range %1–%2° (%3)")
                          .arg(num(range->low), num(range->high), dashed(range->definition))
                    : tr("Within the normal range"));
    }
}

QString PatientPanel::sagittalTitle(SagittalField field) {
    switch (field) {
    case SagittalField::CervicalLordosis:
        return tr("Cervical lordosis (C2–C7)");
    case SagittalField::ThoracicKyphosis:
        return tr("Thoracic kyphosis (T1–T12)");
    case SagittalField::LumbarLordosis:
        return tr("Lumbar lordosis (T12–S1)");
    case SagittalField::PelvicIncidence:
        return tr("Pelvic incidence");
    case SagittalField::PelvicTilt:
        return tr("Pelvic tilt");
    }
    return {};
}

double& PatientPanel::sagittalRef(engine::SagittalProfile& p, SagittalField f) {
    switch (f) {
    case SagittalField::CervicalLordosis:
        return p.cervicalLordosis;
    case SagittalField::ThoracicKyphosis:
        return p.thoracicKyphosis;
    case SagittalField::LumbarLordosis:
        return p.lumbarLordosis;
    case SagittalField::PelvicIncidence:
        return p.pelvicIncidence;
    case SagittalField::PelvicTilt:
        break;
    }
    return p.pelvicTilt;
}

PatientPanel::PatientPanel(SpecEditor* editor, QWidget* parent)
    : QWidget(parent), m_editor(editor) {
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);

    // Subject.
    auto* subject = new QGroupBox(tr("Subject"), content);
    auto* sg = new QGridLayout(subject);
    m_height = new QDoubleSpinBox(subject);
    m_height->setObjectName(QStringLiteral("heightSpin"));
    // The sizes the engine can scale the template to (engine/anatomy/anatomy_rules.h).
    m_height->setRange(engine::kMinSubjectHeight * 100.0, engine::kMaxSubjectHeight * 100.0);
    m_height->setDecimals(1);
    m_height->setSuffix(tr(" cm"));
    m_mass = new QDoubleSpinBox(subject);
    m_mass->setObjectName(QStringLiteral("massSpin"));
    m_mass->setRange(engine::kMinSubjectMass, engine::kMaxSubjectMass);
    m_mass->setDecimals(1);
    m_mass->setSuffix(tr(" kg"));
    m_sex = new QComboBox(subject);
    m_sex->setObjectName(QStringLiteral("sexCombo"));
    m_sex->addItem(tr("Male"));
    m_sex->addItem(tr("Female"));
    m_scale = new QPushButton(tr("Scale to Subject"), subject);
    m_scale->setObjectName(QStringLiteral("scaleButton"));
    m_scale->setToolTip(tr("Scale every length of the spine with the stature and the segment "
                           "masses with the body mass (de Leva 1996, by sex). Angles are kept."));
    m_currentSubject = new QLabel(subject);
    sg->addWidget(new QLabel(tr("Height:"), subject), 0, 0);
    sg->addWidget(m_height, 0, 1);
    sg->addWidget(new QLabel(tr("Mass:"), subject), 1, 0);
    sg->addWidget(m_mass, 1, 1);
    sg->addWidget(new QLabel(tr("Sex:"), subject), 2, 0);
    sg->addWidget(m_sex, 2, 1);
    sg->addWidget(m_scale, 3, 0, 1, 2);
    sg->addWidget(m_currentSubject, 4, 0, 1, 2);
    sg->setColumnStretch(1, 1);
    layout->addWidget(subject);
    connect(m_scale, &QPushButton::clicked, this, [this] {
        engine::SubjectSpec s;
        s.height = m_height->value() / 100.0;
        s.mass = m_mass->value();
        s.sex = m_sex->currentIndex() == 0 ? engine::Sex::Male : engine::Sex::Female;
        scaleToSubject(s);
    });

    // Sagittal profile.
    auto* sagittal = new QGroupBox(tr("Sagittal profile"), content);
    auto* grid = new QGridLayout(sagittal);
    grid->addWidget(new QLabel(tr("<b>Cobb angle</b>"), sagittal), 0, 0);
    grid->addWidget(new QLabel(tr("<b>Requested</b>"), sagittal), 0, 1);
    grid->addWidget(new QLabel(tr("<b>Measured</b>"), sagittal), 0, 2);
    auto* normalHeader = new QLabel(tr("<b>Normal</b>"), sagittal);
    normalHeader->setToolTip(tr("Published normal ranges (hover a range for its source)"));
    grid->addWidget(normalHeader, 0, 3);
    for (int i = 0; i < kSagittalFieldCount; ++i) {
        const auto f = static_cast<SagittalField>(i);
        auto* spin = new QDoubleSpinBox(sagittal);
        spin->setObjectName(QStringLiteral("sagittalSpin%1").arg(i));
        // Within what the engine builds (engine/anatomy/anatomy_rules.h).
        switch (f) {
        case SagittalField::CervicalLordosis:
            spin->setRange(-engine::kMaxCervicalLordosisDeg, engine::kMaxCervicalLordosisDeg);
            break;
        case SagittalField::PelvicIncidence:
            spin->setRange(engine::kMinPelvicIncidenceDeg, engine::kMaxPelvicIncidenceDeg);
            break;
        case SagittalField::PelvicTilt:
            spin->setRange(-30.0, 60.0);
            break;
        default:
            spin->setRange(-engine::kMaxThoracolumbarCurveDeg, engine::kMaxThoracolumbarCurveDeg);
        }
        spin->setDecimals(1);
        spin->setSuffix(tr(" °"));
        spin->setKeyboardTracking(false); // one edit per Enter / arrow step, not per keystroke
        auto* measured = new QLabel(sagittal);
        measured->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        measured->setObjectName(QStringLiteral("sagittalMeasured%1").arg(i));
        grid->addWidget(new QLabel(sagittalTitle(f), sagittal), i + 1, 0);
        grid->addWidget(spin, i + 1, 1);
        grid->addWidget(measured, i + 1, 2);
        auto* normal = new QLabel(sagittal);
        normal->setObjectName(QStringLiteral("sagittalNormal%1").arg(i));
        normal->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        grid->addWidget(normal, i + 1, 3);
        m_normal[static_cast<std::size_t>(i)] = normal;
        m_sagittal[static_cast<std::size_t>(i)] = spin;
        m_measured[static_cast<std::size_t>(i)] = measured;
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, f](double v) {
            if (!m_updating)
                setSagittal(f, v);
        });
    }
    auto* note = new QLabel(tr("Sacral slope = pelvic incidence − pelvic tilt."), sagittal);
    note->setWordWrap(true);
    grid->addWidget(note, kSagittalFieldCount + 1, 0, 1, 4);
    grid->setColumnStretch(0, 1);
    layout->addWidget(sagittal);

    // Coronal curves.
    auto* coronal = new QGroupBox(tr("Coronal curves (scoliosis)"), content);
    auto* cl = new QVBoxLayout(coronal);
    m_curves = new QTableWidget(0, 6, coronal);
    m_curves->setObjectName(QStringLiteral("curveTable"));
    m_curves->setHorizontalHeaderLabels({tr("Upper\nend"), tr("Apex"), tr("Lower\nend"),
                                         tr("Cobb\n(°)"), tr("Convex"),
                                         tr("Apical\nrotation (°)")});
    m_curves->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_curves->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_curves->setSelectionMode(QAbstractItemView::SingleSelection);
    m_curves->verticalHeader()->setVisible(false);
    m_curves->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_curves->horizontalHeader()->setStretchLastSection(true);
    m_curves->setMinimumHeight(110);
    cl->addWidget(m_curves);
    auto* buttons = new QHBoxLayout;
    m_addCurve = new QPushButton(tr("Add…"), coronal);
    m_addCurve->setObjectName(QStringLiteral("addCurveButton"));
    m_editCurve = new QPushButton(tr("Edit…"), coronal);
    m_removeCurve = new QPushButton(tr("Remove"), coronal);
    buttons->addWidget(m_addCurve);
    buttons->addWidget(m_editCurve);
    buttons->addWidget(m_removeCurve);
    buttons->addStretch(1);
    cl->addLayout(buttons);
    layout->addWidget(coronal);
    connect(m_addCurve, &QPushButton::clicked, this, &PatientPanel::addCurveInteractively);
    connect(m_editCurve, &QPushButton::clicked, this, &PatientPanel::editCurveInteractively);
    connect(m_curves, &QTableWidget::cellDoubleClicked, this,
            &PatientPanel::editCurveInteractively);
    connect(m_removeCurve, &QPushButton::clicked, this, [this] {
        const int row = m_curves->currentRow();
        if (row >= 0)
            removeCurve(row);
    });
    connect(m_curves, &QTableWidget::itemSelectionChanged, this, [this] {
        const bool any = m_curves->currentRow() >= 0 && !m_curves->selectedItems().isEmpty();
        m_editCurve->setEnabled(any);
        m_removeCurve->setEnabled(any);
    });

    // Side-bending films, for Lenke's structural criteria.
    auto* bending = new QGroupBox(tr("Side-bending Cobb angles (for the Lenke type)"), content);
    auto* bg = new QGridLayout(bending);
    for (int i = 0; i < kBendingCurveCount; ++i) {
        const auto c = static_cast<BendingCurve>(i);
        auto* spin = new QDoubleSpinBox(bending);
        spin->setObjectName(QStringLiteral("bendingSpin%1").arg(i));
        spin->setRange(-1.0, 120.0);
        spin->setDecimals(1);
        spin->setSuffix(tr(" °"));
        spin->setSpecialValueText(tr("not measured"));
        spin->setValue(-1.0);
        spin->setKeyboardTracking(false);
        spin->setToolTip(tr("Cobb angle of this curve on the side-bending radiograph towards "
                            "its convexity; a curve of 25° or more on bending is structural "
                            "(Lenke et al. 2001)"));
        bg->addWidget(new QLabel(bendingTitle(c), bending), i, 0);
        bg->addWidget(spin, i, 1);
        m_bending[static_cast<std::size_t>(i)] = spin;
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this] {
            if (m_updating)
                return;
            refresh();
            emit bendingChanged();
        });
    }
    auto* bendingNote =
        new QLabel(tr("Used only for the classification; not part of the spine."), bending);
    bendingNote->setWordWrap(true);
    bg->addWidget(bendingNote, kBendingCurveCount, 0, 1, 2);
    bg->setColumnStretch(0, 1);
    layout->addWidget(bending);

    // Clinical measures.
    auto* measures = new QGroupBox(tr("Clinical measures (of the current spine)"), content);
    auto* ml = new QVBoxLayout(measures);
    m_measuresView = new ClinicalMeasuresView(measures);
    m_measuresView->setObjectName(QStringLiteral("clinicalMeasures"));
    m_measuresView->setMinimumHeight(330);
    ml->addWidget(m_measuresView);
    layout->addWidget(measures);
    layout->addStretch(1);

    auto* scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
    refresh();
}

void PatientPanel::refresh() {
    m_updating = true;
    const engine::SpineSpec& spec = m_editor->spec();
    m_height->setValue(spec.subject.height * 100.0);
    m_mass->setValue(spec.subject.mass);
    m_sex->setCurrentIndex(spec.subject.sex == engine::Sex::Male ? 0 : 1);
    m_currentSubject->setText(tr("The spine is sized for %1 cm, %2 kg, %3.")
                                  .arg(num(spec.subject.height * 100.0), num(spec.subject.mass),
                                       sexName(spec.subject.sex)));

    m_measuresView->setSpine(m_editor->anatomy(), bendingCobbs());
    const engine::SagittalMeasures& measured = m_measuresView->measures().sagittal;
    const double measuredValues[kSagittalFieldCount] = {
        measured.cervicalLordosis, measured.thoracicKyphosis, measured.lumbarLordosis,
        measured.pelvicIncidence, measured.pelvicTilt};
    engine::SagittalProfile profile = spec.sagittal;
    for (int i = 0; i < kSagittalFieldCount; ++i) {
        const auto f = static_cast<SagittalField>(i);
        m_sagittal[static_cast<std::size_t>(i)]->setValue(toDeg(sagittalRef(profile, f)));
        m_measured[static_cast<std::size_t>(i)]->setText(
            tr("%1°").arg(num(toDeg(measuredValues[i]))));
    }
    double measuredDegrees[kSagittalFieldCount];
    for (int i = 0; i < kSagittalFieldCount; ++i)
        measuredDegrees[i] = toDeg(measuredValues[i]);
    updateNormalRanges(measuredDegrees);

    const int selected = m_curves->currentRow();
    m_curves->setRowCount(static_cast<int>(spec.coronalCurves.size()));
    for (std::size_t i = 0; i < spec.coronalCurves.size(); ++i) {
        const engine::CoronalCurve& c = spec.coronalCurves[i];
        const QStringList cells = {QString::fromStdString(c.upperEnd),
                                   QString::fromStdString(c.apex),
                                   QString::fromStdString(c.lowerEnd),
                                   num(toDeg(c.cobb)),
                                   c.convexity == engine::CurveSide::Right ? tr("right")
                                                                           : tr("left"),
                                   num(toDeg(c.apicalRotation))};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            item->setTextAlignment(col == 3 || col == 5 ? (Qt::AlignRight | Qt::AlignVCenter)
                                                        : Qt::Alignment(Qt::AlignCenter));
            item->setToolTip(tr("Body wedging takes %1 % of the Cobb angle")
                                 .arg(num(100.0 * c.bodyWedgeShare, 0)));
            m_curves->setItem(static_cast<int>(i), col, item);
        }
    }
    if (selected >= 0 && selected < m_curves->rowCount())
        m_curves->selectRow(selected);
    const bool any = m_curves->currentRow() >= 0 && !m_curves->selectedItems().isEmpty();
    m_editCurve->setEnabled(any);
    m_removeCurve->setEnabled(any);
    m_updating = false;
}

void PatientPanel::report(const QString& message) {
    m_lastMessage = message;
    if (!m_messageBoxes)
        return;
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Change Refused"), message, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("patientRefusedBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

bool PatientPanel::submit(const QString& text, const engine::SpineSpec& spec,
                          const QString& mergeKey) {
    QString error;
    if (m_editor->submitEdit(text, spec, mergeKey, &error))
        return true;
    report(error);
    refresh(); // show the unchanged values again
    return false;
}

bool PatientPanel::scaleToSubject(const engine::SubjectSpec& subject) {
    engine::SpineSpec scaled;
    try {
        scaled = engine::scaleToSubject(
            m_editor->spec(), subject,
            engine::loadSegmentMassFractions(engine::defaultDataDirectory()));
    } catch (const std::exception& e) {
        report(tr("The spine could not be scaled to the subject: %1")
                   .arg(QString::fromLocal8Bit(e.what())));
        refresh();
        return false;
    }
    return submit(tr("Scale to subject %1 cm, %2 kg, %3")
                      .arg(num(subject.height * 100.0), num(subject.mass), sexName(subject.sex)),
                  scaled, QString());
}

bool PatientPanel::setSagittal(SagittalField field, double degrees) {
    engine::SpineSpec spec = m_editor->spec();
    double& value = sagittalRef(spec.sagittal, field);
    if (std::abs(value - degrees * kRadPerDeg) < 1e-12)
        return true;
    value = degrees * kRadPerDeg;
    return submit(tr("Set %1 to %2°").arg(sagittalTitle(field), num(degrees)), spec,
                  QStringLiteral("sagittal/%1").arg(static_cast<int>(field)));
}

bool PatientPanel::addCurve(const engine::CoronalCurve& curve) {
    engine::SpineSpec spec = m_editor->spec();
    spec.coronalCurves.push_back(curve);
    std::sort(spec.coronalCurves.begin(), spec.coronalCurves.end(),
              [&spec](const engine::CoronalCurve& a, const engine::CoronalCurve& b) {
                  return spec.indexOf(a.upperEnd) < spec.indexOf(b.upperEnd);
              });
    return submit(
        tr("Add coronal curve %1–%2")
            .arg(QString::fromStdString(curve.upperEnd), QString::fromStdString(curve.lowerEnd)),
        spec, QString());
}

bool PatientPanel::replaceCurve(int index, const engine::CoronalCurve& curve) {
    engine::SpineSpec spec = m_editor->spec();
    if (index < 0 || index >= static_cast<int>(spec.coronalCurves.size()))
        return false;
    spec.coronalCurves[static_cast<std::size_t>(index)] = curve;
    return submit(
        tr("Edit coronal curve %1–%2")
            .arg(QString::fromStdString(curve.upperEnd), QString::fromStdString(curve.lowerEnd)),
        spec, QString());
}

bool PatientPanel::removeCurve(int index) {
    engine::SpineSpec spec = m_editor->spec();
    if (index < 0 || index >= static_cast<int>(spec.coronalCurves.size()))
        return false;
    const engine::CoronalCurve c = spec.coronalCurves[static_cast<std::size_t>(index)];
    spec.coronalCurves.erase(spec.coronalCurves.begin() + index);
    return submit(tr("Remove coronal curve %1–%2")
                      .arg(QString::fromStdString(c.upperEnd), QString::fromStdString(c.lowerEnd)),
                  spec, QString());
}

std::vector<std::string> PatientPanel::curveLevels() const {
    std::vector<std::string> names;
    for (const engine::LevelSpec& l : m_editor->spec().levels)
        if (l.region != engine::Region::Sacrum && l.region != engine::Region::Pelvis &&
            l.name != "C1")
            names.push_back(l.name);
    return names;
}

void PatientPanel::addCurveInteractively() {
    CoronalCurveDialog dialog(curveLevels(), this);
    dialog.setWindowTitle(tr("Add Coronal Curve"));
    if (dialog.exec() == QDialog::Accepted)
        addCurve(dialog.curve());
}

void PatientPanel::editCurveInteractively() {
    const int row = m_curves->currentRow();
    const auto& curves = m_editor->spec().coronalCurves;
    if (row < 0 || row >= static_cast<int>(curves.size()))
        return;
    CoronalCurveDialog dialog(curveLevels(), this);
    dialog.setWindowTitle(tr("Edit Coronal Curve"));
    dialog.setCurve(curves[static_cast<std::size_t>(row)]);
    if (dialog.exec() == QDialog::Accepted)
        replaceCurve(row, dialog.curve());
}

} // namespace spine::widgets
