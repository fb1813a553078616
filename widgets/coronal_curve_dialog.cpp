#include "widgets/coronal_curve_dialog.h"

#include "engine/anatomy/anatomy_rules.h"

#include "widgets/units.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <string>

namespace spine::widgets {

namespace {}

CoronalCurveDialog::CoronalCurveDialog(const std::vector<std::string>& levels, QWidget* parent)
    : QDialog(parent), m_levels(levels) {
    setObjectName(QStringLiteral("coronalCurveDialog"));
    setWindowTitle(tr("Coronal Curve"));
    auto makeLevelBox = [this](const char* name) {
        auto* box = new QComboBox(this);
        box->setObjectName(QLatin1String(name));
        for (const std::string& l : m_levels)
            box->addItem(QString::fromStdString(l));
        return box;
    };
    m_upper = makeLevelBox("upperEndCombo");
    m_apex = makeLevelBox("apexCombo");
    m_lower = makeLevelBox("lowerEndCombo");
    auto makeAngle = [this](const char* name, double lo, double hi, double value,
                            const QString& suffix) {
        auto* spin = new QDoubleSpinBox(this);
        spin->setObjectName(QLatin1String(name));
        spin->setRange(lo, hi);
        spin->setDecimals(1);
        spin->setValue(value);
        spin->setSuffix(suffix);
        return spin;
    };
    // Up to what the engine builds (engine/anatomy/anatomy_rules.h); a curve of less than 5° is
    // not a scoliosis.
    m_cobb = makeAngle("cobbSpin", 5.0, engine::kMaxCurveCobbDeg, 30.0, tr(" °"));
    m_rotation = makeAngle("rotationSpin", 0.0, engine::kMaxApicalRotationDeg, 10.0, tr(" °"));
    m_wedge = makeAngle("wedgeSpin", 0.0, 90.0, 0.0, tr(" %"));
    m_convexity = new QComboBox(this);
    m_convexity->setObjectName(QStringLiteral("convexityCombo"));
    m_convexity->addItem(tr("Right (dextro)"));
    m_convexity->addItem(tr("Left (levo)"));

    auto* form = new QFormLayout;
    form->addRow(tr("Upper end vertebra:"), m_upper);
    form->addRow(tr("Apical vertebra:"), m_apex);
    form->addRow(tr("Lower end vertebra:"), m_lower);
    form->addRow(tr("Cobb angle:"), m_cobb);
    form->addRow(tr("Convex to the patient's:"), m_convexity);
    form->addRow(tr("Apical axial rotation:"), m_rotation);
    form->addRow(tr("Share taken by body wedging:"), m_wedge);
    m_wedge->setToolTip(tr("Part of the Cobb angle taken by wedge-shaped vertebral bodies; the "
                           "rest is taken by the discs."));
    m_rotation->setToolTip(tr("Axial rotation of the apical vertebra towards the convexity."));

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("curveError"));
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setWordWrap(true);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &CoronalCurveDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &CoronalCurveDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);

    setCurve(engine::CoronalCurve{std::string("T5"), std::string("T8"), std::string("T11"),
                                  30 * kRadPerDeg, engine::CurveSide::Right, 10 * kRadPerDeg, 0.0});
}

void CoronalCurveDialog::setCurve(const engine::CoronalCurve& c) {
    m_upper->setCurrentText(QString::fromStdString(c.upperEnd));
    m_apex->setCurrentText(QString::fromStdString(c.apex));
    m_lower->setCurrentText(QString::fromStdString(c.lowerEnd));
    m_cobb->setValue(toDeg(c.cobb));
    m_convexity->setCurrentIndex(c.convexity == engine::CurveSide::Right ? 0 : 1);
    m_rotation->setValue(toDeg(c.apicalRotation));
    m_wedge->setValue(100.0 * c.bodyWedgeShare);
}

engine::CoronalCurve CoronalCurveDialog::curve() const {
    engine::CoronalCurve c;
    c.upperEnd = m_upper->currentText().toStdString();
    c.apex = m_apex->currentText().toStdString();
    c.lowerEnd = m_lower->currentText().toStdString();
    c.cobb = m_cobb->value() * kRadPerDeg;
    c.convexity =
        m_convexity->currentIndex() == 0 ? engine::CurveSide::Right : engine::CurveSide::Left;
    c.apicalRotation = m_rotation->value() * kRadPerDeg;
    c.bodyWedgeShare = m_wedge->value() / 100.0;
    return c;
}

int CoronalCurveDialog::levelIndex(const QComboBox* box) const {
    return box->currentIndex();
}

QString CoronalCurveDialog::validationError() const {
    const int u = levelIndex(m_upper);
    const int a = levelIndex(m_apex);
    const int l = levelIndex(m_lower);
    if (!(u < a && a < l))
        return tr("The apex must lie between the upper and the lower end vertebrae (upper end "
                  "above the apex, apex above the lower end).");
    return {};
}

void CoronalCurveDialog::accept() {
    const QString error = validationError();
    m_error->setText(error);
    if (error.isEmpty())
        QDialog::accept();
}

} // namespace spine::widgets
