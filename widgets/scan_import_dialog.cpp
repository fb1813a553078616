#include "widgets/scan_import_dialog.h"

#include "engine/anatomy/vertebra_dimensions.h"
#include "widgets/units.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <exception>

namespace spine::widgets {

namespace {

QString unitsTitle(engine::MeshUnits u) {
    switch (u) {
    case engine::MeshUnits::Metres:
        return QCoreApplication::translate("spine::widgets::ScanImportDialog", "metres");
    case engine::MeshUnits::Millimetres:
        return QCoreApplication::translate("spine::widgets::ScanImportDialog", "millimetres");
    case engine::MeshUnits::Centimetres:
        return QCoreApplication::translate("spine::widgets::ScanImportDialog", "centimetres");
    case engine::MeshUnits::Inches:
        return QCoreApplication::translate("spine::widgets::ScanImportDialog", "inches");
    }
    return {};
}

} // namespace

ScanImportDialog::ScanImportDialog(SpecEditor* editor, QWidget* parent)
    : QDialog(parent), m_editor(editor) {
    setWindowTitle(tr("Import Scanned Vertebra"));
    setObjectName(QStringLiteral("scanImportDialog"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    auto* fileRow = new QHBoxLayout;
    m_file = new QLineEdit;
    m_file->setObjectName(QStringLiteral("scanFile"));
    m_file->setPlaceholderText(tr("STL, OBJ, PLY, OFF or any other surface format"));
    fileRow->addWidget(m_file, 1);
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Scanned Vertebra Surface"), QString(),
            tr("Surfaces (*.stl *.obj *.ply *.off *.3ds *.dae *.fbx *.gltf *.glb);;All files (*)"));
        if (!path.isEmpty())
            setFile(path);
    });
    fileRow->addWidget(browse);
    auto* fileLabel = new QLabel(tr("&File:"));
    fileLabel->setBuddy(m_file);
    form->addRow(fileLabel, fileRow);
    m_level = new QComboBox;
    m_level->setObjectName(QStringLiteral("scanLevel"));
    for (const auto& v : editor->anatomy().vertebrae)
        if (v.region != engine::Region::Sacrum && v.region != engine::Region::Pelvis)
            m_level->addItem(QString::fromStdString(v.name));
    m_level->setCurrentText(QStringLiteral("L3"));
    form->addRow(tr("&Level:"), m_level);
    m_units = new QComboBox;
    m_units->setObjectName(QStringLiteral("scanUnits"));
    m_units->addItem(tr("Detect from the size"), -1);
    for (engine::MeshUnits u : {engine::MeshUnits::Millimetres, engine::MeshUnits::Metres,
                                engine::MeshUnits::Centimetres, engine::MeshUnits::Inches})
        m_units->addItem(unitsTitle(u), static_cast<int>(u));
    form->addRow(tr("File &units:"), m_units);
    m_unitsLabel = new QLabel(tr("Read the file to see its size and units."));
    m_unitsLabel->setWordWrap(true);
    m_unitsLabel->setTextFormat(Qt::RichText);
    form->addRow(QString(), m_unitsLabel);
    layout->addLayout(form);

    auto* steps = new QHBoxLayout;
    m_read = new QPushButton(tr("1. &Read and Check"));
    connect(m_read, &QPushButton::clicked, this, [this] { readFile(); });
    m_register = new QPushButton(tr("2. &Register onto Level"));
    connect(m_register, &QPushButton::clicked, this, [this] { registerScan(); });
    steps->addWidget(m_read);
    steps->addWidget(m_register);
    steps->addStretch(1);
    layout->addLayout(steps);

    auto* reportBox = new QGroupBox(tr("File check and repair"));
    auto* rl = new QVBoxLayout(reportBox);
    m_report = new QLabel(tr("—"));
    m_report->setObjectName(QStringLiteral("scanReport"));
    m_report->setWordWrap(true);
    m_report->setTextFormat(Qt::RichText);
    m_report->setTextInteractionFlags(Qt::TextSelectableByMouse);
    rl->addWidget(m_report);
    layout->addWidget(reportBox);

    auto* regBox = new QGroupBox(tr("Registration and landmarks"));
    auto* gl = new QVBoxLayout(regBox);
    m_registration = new QLabel(tr("—"));
    m_registration->setObjectName(QStringLiteral("scanRegistration"));
    m_registration->setWordWrap(true);
    m_registration->setTextFormat(Qt::RichText);
    m_registration->setTextInteractionFlags(Qt::TextSelectableByMouse);
    gl->addWidget(m_registration);
    m_changes = new QTableWidget(0, 3);
    m_changes->setObjectName(QStringLiteral("scanChanges"));
    m_changes->setHorizontalHeaderLabels({tr("Dimension"), tr("Template"), tr("From the scan")});
    m_changes->verticalHeader()->hide();
    m_changes->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_changes->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_changes->setMinimumHeight(150);
    gl->addWidget(m_changes);
    layout->addWidget(regBox, 1);

    auto* buttons = new QDialogButtonBox;
    m_apply = buttons->addButton(tr("&Apply to Level"), QDialogButtonBox::AcceptRole);
    m_apply->setObjectName(QStringLiteral("scanApply"));
    buttons->addButton(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_apply, &QPushButton::clicked, this, [this] {
        if (apply())
            accept();
    });
    layout->addWidget(buttons);

    connect(m_file, &QLineEdit::textChanged, this, [this] { invalidate(); });
    connect(m_level, &QComboBox::currentIndexChanged, this, [this] {
        m_scanned.reset();
        m_dimensions.reset();
        m_registration->setText(tr("—"));
        m_changes->setRowCount(0);
        m_apply->setEnabled(false);
    });
    connect(m_units, &QComboBox::currentIndexChanged, this, [this] { invalidate(); });
    m_apply->setEnabled(false);
    resize(660, 700);
}

void ScanImportDialog::setFile(const QString& path) {
    m_file->setText(path);
}

void ScanImportDialog::setLevel(const QString& level) {
    m_level->setCurrentText(level);
}

void ScanImportDialog::setUnits(std::optional<engine::MeshUnits> units) {
    m_units->setCurrentIndex(m_units->findData(units ? static_cast<int>(*units) : -1));
}

QString ScanImportDialog::unitsText() const {
    return m_unitsLabel->text();
}

QString ScanImportDialog::reportText() const {
    return m_report->text();
}

void ScanImportDialog::invalidate() {
    m_import.reset();
    m_scanned.reset();
    m_dimensions.reset();
    m_unitsLabel->setText(tr("Read the file to see its size and units."));
    m_report->setText(tr("—"));
    m_registration->setText(tr("—"));
    m_changes->setRowCount(0);
    m_apply->setEnabled(false);
}

void ScanImportDialog::fail(const QString& message) {
    m_lastMessage = message;
}

engine::ScannedVertebraOptions ScanImportDialog::options() const {
    engine::ScannedVertebraOptions o;
    const int u = m_units->currentData().toInt();
    if (u >= 0)
        o.import.units = static_cast<engine::MeshUnits>(u);
    return o;
}

bool ScanImportDialog::readFile() {
    invalidate();
    const QString path = m_file->text().trimmed();
    if (path.isEmpty()) {
        fail(tr("Choose a file first."));
        m_report->setText(m_lastMessage);
        return false;
    }
    m_import =
        engine::importSurfaceMesh(std::filesystem::path(path.toStdString()), options().import);
    m_readFingerprint = engine::fileFingerprint(std::filesystem::path(path.toStdString()));
    const engine::MeshImportReport& r = m_import->report;
    if (r.fileTriangles > 0 || r.fileDiagonal > 0) {
        m_unitsLabel->setText(
            r.unitsDetected
                ? tr("Detected <b>%1</b> from the size: bounding-box diagonal %2 file units = "
                     "%3 mm. If that is wrong, choose the units above.")
                      .arg(unitsTitle(r.units))
                      .arg(r.fileDiagonal, 0, 'g', 4)
                      .arg(toMm(r.fileDiagonal * engine::metresPerUnit(r.units)), 0, 'f', 1)
                : tr("Read as <b>%1</b> (chosen): bounding-box diagonal %2 file units = %3 mm.")
                      .arg(unitsTitle(r.units))
                      .arg(r.fileDiagonal, 0, 'g', 4)
                      .arg(toMm(r.fileDiagonal * engine::metresPerUnit(r.units)), 0, 'f', 1));
    } else {
        m_unitsLabel->setText(tr("Units: not determined."));
    }
    if (!m_import->ok()) {
        fail(tr("The file is refused: %1").arg(QString::fromStdString(m_import->message)));
        m_report->setText(QStringLiteral("<span style='color:#c0392b'><b>%1</b></span>")
                              .arg(m_lastMessage.toHtmlEscaped()));
        if (m_import->error == engine::MeshImportErrorCode::UnknownUnits)
            m_unitsLabel->setText(m_unitsLabel->text() + QLatin1Char(' ') +
                                  tr("Its size fits no vertebra in metres or millimetres: "
                                     "choose the units above."));
        return false;
    }
    if (r.diagonal < engine::kMinVertebraDiagonal || r.diagonal > engine::kMaxVertebraDiagonal) {
        fail(tr("Read as %1, the surface is %2 mm across; a vertebra measures %3–%4 mm. Choose "
                "the units the file was written in.")
                 .arg(unitsTitle(r.units))
                 .arg(toMm(r.diagonal), 0, 'g', 4)
                 .arg(toMm(engine::kMinVertebraDiagonal), 0, 'f', 0)
                 .arg(toMm(engine::kMaxVertebraDiagonal), 0, 'f', 0));
        m_report->setText(QStringLiteral("<span style='color:#c0392b'><b>%1</b></span>")
                              .arg(m_lastMessage.toHtmlEscaped()));
        m_import.reset();
        return false;
    }
    m_lastMessage = tr("The file is a usable surface.");
    m_report->setText(QString::fromStdString(r.summary()).toHtmlEscaped());
    return true;
}

bool ScanImportDialog::registerScan() {
    if ((!m_import || !m_import->ok()) && !readFile())
        return false;
    const engine::SpineAnatomy& spine = m_editor->anatomy();
    const QString levelName = m_level->currentText();
    const int index = spine.indexOf(levelName.toStdString());
    if (index < 0) {
        fail(tr("Unknown level %1.").arg(levelName));
        return false;
    }
    const engine::Vertebra& level = spine.vertebrae[static_cast<std::size_t>(index)];
    try {
        m_scanned = engine::scannedVertebraFromMesh(
            level, *m_import->mesh, engine::levelMesh(level, options().templateResolution),
            options());
        m_scanned->importReport = m_import->report;
    } catch (const std::exception& e) {
        m_scanned.reset();
        fail(tr("Registration failed: %1").arg(QString::fromStdString(e.what())));
        m_registration->setText(m_lastMessage.toHtmlEscaped());
        return false;
    }
    if (!m_scanned->ok) {
        fail(tr("The scan is refused for %1: %2")
                 .arg(levelName, QString::fromStdString(m_scanned->message)));
        m_registration->setText(QStringLiteral("<span style='color:#c0392b'><b>%1</b></span>")
                                    .arg(m_lastMessage.toHtmlEscaped()));
        m_scanned.reset();
        return false;
    }
    const engine::ScannedVertebra& s = *m_scanned;
    static const char* const kNames[] = {"A", "B", "C", "D", "E"};
    QStringList shifts;
    for (int k = 0; k < 5; ++k)
        shifts << (s.extracted.found[static_cast<std::size_t>(k)]
                       ? tr("%1 %2 mm")
                             .arg(QLatin1String(kNames[k]))
                             .arg(toMm(s.landmarkShift[static_cast<std::size_t>(k)]), 0, 'f', 1)
                       : tr("%1 not found").arg(QLatin1String(kNames[k])));
    m_registration->setText(
        tr("Registered onto %1: surface RMS %2 mm after %3 ICP iterations (%4 % of the points "
           "used). Landmarks moved from the template: %5.")
            .arg(levelName)
            .arg(toMm(s.registration.icp.rms), 0, 'f', 2)
            .arg(s.registration.icp.iterations)
            .arg(100.0 * s.registration.icp.inlierFraction, 0, 'f', 0)
            .arg(shifts.join(QStringLiteral(", "))) +
        (s.extracted.message.empty()
             ? QString()
             : QStringLiteral(" ") + QString::fromStdString(s.extracted.message).toHtmlEscaped()));
    const engine::LevelSpec& spec = m_editor->spec().level(levelName.toStdString());
    m_dimensions = engine::dimensionsFromScannedLandmarks(spec, s.extracted);
    m_changes->setRowCount(0);
    for (const auto& c : m_dimensions->changes) {
        const engine::DimensionParameter* p = engine::findDimensionParameter(c.key);
        const bool angle = p && p->unit == engine::DimensionUnit::Angle;
        auto shown = [&](double v) {
            return angle ? QStringLiteral("%1°").arg(toDeg(v), 0, 'f', 1)
                         : tr("%1 mm").arg(toMm(v), 0, 'f', 1);
        };
        const int row = m_changes->rowCount();
        m_changes->insertRow(row);
        m_changes->setItem(
            row, 0, new QTableWidgetItem(p ? tr(p->label.data()) : QString::fromStdString(c.key)));
        m_changes->setItem(row, 1, new QTableWidgetItem(shown(c.before)));
        m_changes->setItem(row, 2, new QTableWidgetItem(shown(c.after)));
    }
    m_apply->setEnabled(!m_dimensions->changes.empty());
    m_lastMessage = m_dimensions->changes.empty()
                        ? tr("The scan's landmarks match the template: nothing to change.")
                        : tr("%n dimension(s) of %1 from the scan.", "",
                             static_cast<int>(m_dimensions->changes.size()))
                              .arg(levelName);
    return true;
}

bool ScanImportDialog::apply() {
    if (!m_dimensions || !m_scanned) {
        fail(tr("Register the scan first."));
        return false;
    }
    const QString levelName = m_level->currentText();
    engine::SpineSpec spec = m_editor->spec();
    const int i = spec.indexOf(levelName.toStdString());
    if (i < 0)
        return false;
    spec.levels[static_cast<std::size_t>(i)].dims = m_dimensions->dims;
    const auto showError = [this] {
        m_registration->setText(m_registration->text() +
                                QStringLiteral("<br><span style='color:#c0392b'><b>%1</b></span>")
                                    .arg(m_lastMessage.toHtmlEscaped()));
    };
    // The project keeps a reference to the file (with its fingerprint and the placement found), so
    // that it can draw the same surface when it is opened again.
    const QString file = QFileInfo(m_file->text().trimmed()).absoluteFilePath();
    std::string refError;
    std::optional<engine::ScannedSurfaceRef> ref = engine::scannedSurfaceRef(
        levelName.toStdString(), std::filesystem::path(file.toStdString()), *m_scanned,
        QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString(), &refError);
    if (ref && (!m_readFingerprint || m_readFingerprint->bytes != ref->fileBytes ||
                m_readFingerprint->hash != ref->contentHash)) {
        ref.reset();
        refError =
            tr("the file changed after it was read: read and register it again").toStdString();
    }
    if (!ref) {
        fail(tr("The scan could not be applied to %1: %2")
                 .arg(levelName, QString::fromStdString(refError)));
        showError();
        return false;
    }
    QString error;
    if (!m_editor->submitScannedSurface(
            tr("Scanned %1 (%2)").arg(levelName, QFileInfo(m_file->text()).fileName()), spec, *ref,
            std::make_shared<const engine::TriMesh>(m_scanned->meshLocal), &error)) {
        fail(tr("The scan's dimensions could not be applied to %1: %2").arg(levelName, error));
        showError();
        return false;
    }
    m_lastMessage =
        tr("Applied the scan to %1: the level now has the scan's dimensions and the 3D view "
           "draws the scanned surface (Edit ▸ Undo reverts it).")
            .arg(levelName);
    return true;
}

} // namespace spine::widgets
