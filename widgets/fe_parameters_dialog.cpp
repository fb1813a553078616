#include "widgets/fe_parameters_dialog.h"

#include "widgets/units.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace spine::widgets {
namespace {

QTableWidgetItem* cell(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QString number(double v, int decimals) {
    return QLocale().toString(v, 'f', decimals);
}

} // namespace

FeParametersDialog::FeParametersDialog(const engine::SpineFeParameters& p,
                                       const std::vector<std::string>& discOrder,
                                       const QStringList& changedFiles, bool dataFilesDiffer,
                                       QWidget* parent)
    : QDialog(parent) {
    setObjectName(QStringLiteral("feParametersDialog"));
    setWindowTitle(tr("Material Parameters"));
    auto* layout = new QVBoxLayout(this);

    auto* intro = new QLabel(
        tr("Every solve of this project uses these parameters of the beam model. They are saved "
           "with the project, so its results can be reproduced from the project alone."),
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    QStringList sourceLines;
    for (const engine::FeDataSource& s : p.sources) {
        const QString file = QString::fromStdString(s.file);
        const QString state = changedFiles.contains(file) ? tr("the data file has changed since")
                                                          : tr("the same as the data file");
        sourceLines << tr("%1 (%2 bytes): %3").arg(file).arg(s.fingerprint.bytes).arg(state);
    }
    auto* sources = new QLabel(
        sourceLines.isEmpty()
            ? tr("Read from: not from data files.")
            : tr("Read from resources/data/fe: %1.").arg(sourceLines.join(QStringLiteral("; "))),
        this);
    sources->setObjectName(QStringLiteral("feParametersSources"));
    sources->setWordWrap(true);
    layout->addWidget(sources);

    // One row per disc, cranial to caudal.
    std::vector<std::string> names = discOrder;
    for (const auto& [name, d] : p.discs)
        if (std::find(names.begin(), names.end(), name) == names.end())
            names.push_back(name);
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& n) {
                                   return !p.discs.contains(n) && !p.ligaments.contains(n);
                               }),
                names.end());
    m_discs = new QTableWidget(static_cast<int>(names.size()), 6, this);
    m_discs->setObjectName(QStringLiteral("feParametersDiscs"));
    m_discs->setHorizontalHeaderLabels({tr("Flexion–extension\n(N·m/°)"),
                                        tr("Lateral bending\n(N·m/°)"),
                                        tr("Axial rotation\n(N·m/°)"), tr("Ligament C–C\n(N/mm)"),
                                        tr("Ligament D–D\n(N/mm)"), tr("Ligament E–E\n(N/mm)")});
    const double perDeg = 1.0 / toDeg(1.0); // N m/rad -> N m/deg
    for (int row = 0; row < static_cast<int>(names.size()); ++row) {
        const std::string& name = names[static_cast<std::size_t>(row)];
        m_discs->setVerticalHeaderItem(row, new QTableWidgetItem(QString::fromStdString(name)));
        if (const auto it = p.discs.find(name); it != p.discs.end()) {
            m_discs->setItem(row, 0, cell(number(it->second.flexionExtension * perDeg, 3)));
            m_discs->setItem(row, 1, cell(number(it->second.lateralBending * perDeg, 3)));
            m_discs->setItem(row, 2, cell(number(it->second.axialRotation * perDeg, 3)));
        }
        if (const auto it = p.ligaments.find(name); it != p.ligaments.end()) {
            m_discs->setItem(row, 3, cell(number(it->second.cc / kMmPerM, 2)));
            m_discs->setItem(row, 4, cell(number(it->second.dd / kMmPerM, 2)));
            m_discs->setItem(row, 5, cell(number(it->second.ee / kMmPerM, 2)));
        }
    }
    m_discs->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(m_discs, 1);

    const std::pair<QString, QString> constants[] = {
        {tr("Disc density (kg/m³)"), number(p.discDensity, 0)},
        {tr("Disc Poisson's ratio"), number(p.discPoisson, 3)},
        {tr("Disc shear coefficient (Timoshenko κ)"), number(p.discShearCoefficient, 3)},
        {tr("Sacrum–pelvis Young's modulus (MPa)"), number(p.sacropelvicE * 1e-6, 0)},
        {tr("Sacrum–pelvis beam radius (mm)"), number(toMm(p.sacropelvicRadius), 1)},
        {tr("Ligament toe-region strain"), number(p.ligamentToeStrain, 3)},
        {tr("Beam elements per disc"), QString::number(p.elementsPerDisc)},
    };
    m_constants = new QTableWidget(static_cast<int>(std::size(constants)), 1, this);
    m_constants->setObjectName(QStringLiteral("feParametersConstants"));
    m_constants->setHorizontalHeaderLabels({tr("Value")});
    for (int row = 0; row < static_cast<int>(std::size(constants)); ++row) {
        m_constants->setVerticalHeaderItem(
            row, new QTableWidgetItem(constants[static_cast<std::size_t>(row)].first));
        m_constants->setItem(row, 0, cell(constants[static_cast<std::size_t>(row)].second));
    }
    m_constants->horizontalHeader()->setStretchLastSection(true);
    m_constants->setMaximumHeight(240);
    layout->addWidget(m_constants);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    if (dataFilesDiffer) {
        auto* use =
            buttons->addButton(tr("Use the Data Files' Values"), QDialogButtonBox::ActionRole);
        use->setObjectName(QStringLiteral("useDataFilesButton"));
        use->setToolTip(tr("Replace the project's parameters by those of the data files in "
                           "resources/data/fe (one undoable change)."));
        connect(use, &QPushButton::clicked, this, [this] {
            m_useDataFiles = true;
            accept();
        });
    }
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(760, 720);
}

} // namespace spine::widgets
