#include "widgets/clinical_measures_view.h"

#include "widgets/units.h"

#include <QHeaderView>
#include <QLocale>

#include <cmath>

namespace spine::widgets {

namespace {

QString deg(double rad) {
    return ClinicalMeasuresView::tr("%1°").arg(QLocale().toString(toDeg(rad), 'f', 1));
}

QString side(engine::CurveSide s) {
    return s == engine::CurveSide::Right ? ClinicalMeasuresView::tr("right")
                                         : ClinicalMeasuresView::tr("left");
}

} // namespace

ClinicalMeasuresView::ClinicalMeasuresView(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(2);
    setHeaderLabels({tr("Measure"), tr("Value")});
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    header()->setStretchLastSection(true);
    setRootIsDecorated(false);
    setAlternatingRowColors(true);
    setSelectionMode(QAbstractItemView::NoSelection);
}

void ClinicalMeasuresView::setSpine(const engine::SpineAnatomy& spine,
                                    const engine::BendingCobbs& bending) {
    clear();
    try {
        m_measures = engine::measureClinical(spine, bending);
    } catch (const std::exception& e) {
        auto* item = new QTreeWidgetItem(
            this, {tr("Measures unavailable"), QString::fromLocal8Bit(e.what())});
        Q_UNUSED(item);
        return;
    }
    auto section = [this](const QString& title) {
        auto* item = new QTreeWidgetItem(this, {title});
        QFont f = item->font(0);
        f.setBold(true);
        item->setFont(0, f);
        item->setFirstColumnSpanned(true);
        return item;
    };
    auto row = [this](const QString& label, const QString& value, const QString& tip = {}) {
        auto* item = new QTreeWidgetItem(this, {label, value});
        item->setToolTip(0, tip);
        item->setToolTip(1, tip);
    };
    const engine::SagittalMeasures& s = m_measures.sagittal;
    section(tr("Sagittal (Cobb angles)"));
    row(tr("Cervical lordosis C2–C7"), deg(s.cervicalLordosis),
        tr("C2 lower to C7 lower endplate"));
    row(tr("Thoracic kyphosis T1–T12"), deg(s.thoracicKyphosis),
        tr("T1 upper to T12 lower endplate"));
    row(tr("Kyphosis T2–T5"), deg(m_measures.kyphosisT2T5));
    row(tr("Kyphosis T5–T12"), deg(m_measures.kyphosisT5T12));
    row(tr("Thoracolumbar T10–L2"), deg(m_measures.kyphosisT10L2));
    row(tr("Lumbar lordosis T12–S1"), deg(s.lumbarLordosis), tr("T12 lower to S1 upper endplate"));
    row(tr("Sacral slope"), deg(s.sacralSlope));
    row(tr("Pelvic tilt"), deg(s.pelvicTilt));
    row(tr("Pelvic incidence"), deg(s.pelvicIncidence));
    row(tr("Sagittal vertical axis (C7–S1)"),
        tr("%1 mm").arg(QLocale().toString(toMm(s.sagittalVerticalAxis), 'f', 1)));

    section(tr("Coronal curves (end vertebrae = most tilted)"));
    if (m_measures.coronalCurves.empty())
        row(tr("Curves"), tr("none of 5° or more"));
    for (const auto& c : m_measures.coronalCurves) {
        row(tr("%1–%2 (apex %3)")
                .arg(QString::fromStdString(c.upperEnd), QString::fromStdString(c.lowerEnd),
                     QString::fromStdString(c.apex)),
            tr("Cobb %1, convex %2, apical rotation %3")
                .arg(deg(c.cobb), side(c.convexity), deg(c.apicalRotation)),
            tr("Most rotated: %1 (%2)")
                .arg(QString::fromStdString(c.mostRotated), deg(c.maxRotation)));
    }

    section(tr("Classification"));
    const engine::LenkeClassification& lenke = m_measures.lenke;
    if (lenke.defined)
        row(tr("Lenke type"), QString::fromStdString(lenke.label()),
            QString::fromStdString(lenke.reason));
    else
        row(tr("Lenke type"), tr("undefined: %1").arg(QString::fromStdString(lenke.reason)));
}

QString ClinicalMeasuresView::valueOf(const QString& label) const {
    for (int i = 0; i < topLevelItemCount(); ++i)
        if (topLevelItem(i)->text(0) == label)
            return topLevelItem(i)->text(1);
    return {};
}

} // namespace spine::widgets
