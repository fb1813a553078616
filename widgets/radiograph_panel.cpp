#include "widgets/radiograph_panel.h"

#include "engine/anatomy/measures.h"
#include "engine/io/radiograph_calibration.h"
#include "engine/io/radiograph_error.h"
#include "engine/io/radiograph_loader.h"
#include "widgets/units.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QPolygonF>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <filesystem>

namespace spine::widgets {

namespace {

const QColor kUpperColour(255, 150, 40);
const QColor kLowerColour(60, 200, 255);
const QColor kMarkerColour(255, 230, 0);
const QColor kCobbColour(255, 80, 220);
const QColor kFitColour(70, 230, 110);

int levelOrder(const QString& level) {
    const auto& all = RadiographPanel::markableLevels();
    const auto it = std::find(all.begin(), all.end(), level);
    return it == all.end() ? 1000 : static_cast<int>(it - all.begin());
}

QString levelTitle(const QString& level) {
    return level == QLatin1String("Sacrum")
               ? QCoreApplication::translate("spine::widgets::RadiographPanel", "S1 (sacrum)")
               : level;
}

QPointF toQ(const Eigen::Vector2d& p) {
    return {p.x(), p.y()};
}
Eigen::Vector2d toE(const QPointF& p) {
    return {p.x(), p.y()};
}

} // namespace

const std::vector<QString>& RadiographPanel::markableLevels() {
    static const std::vector<QString> levels = [] {
        std::vector<QString> out;
        for (const auto& name : engine::templateLevelNames()) {
            if (name == "C1" || name == "Pelvis")
                continue;
            out.push_back(QString::fromStdString(name));
        }
        return out;
    }();
    return levels;
}

RadiographPanel::RadiographPanel(SpecEditor* editor, QWidget* parent)
    : QWidget(parent), m_editor(editor) {
    m_sides[0].image = &m_study.coronal;
    m_sides[1].image = &m_study.sagittal;

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);

    // Tool row: what a click does, the marker length, the snap radius, fit and apply.
    auto* tools = new QHBoxLayout;
    tools->addWidget(new QLabel(tr("Left click:")));
    m_modeGroup = new QButtonGroup(this);
    const std::pair<Mode, QString> modes[] = {
        {Mode::Navigate, tr("&Navigate (drag to pan)")},
        {Mode::Calibrate, tr("&Calibrate (click both ends of the marker)")},
        {Mode::Mark, tr("&Mark endplates (two corners each)")}};
    for (const auto& [mode, text] : modes) {
        auto* b = new QRadioButton(text);
        b->setObjectName(QStringLiteral("mode%1").arg(static_cast<int>(mode)));
        m_modeGroup->addButton(b, static_cast<int>(mode));
        tools->addWidget(b);
    }
    m_modeGroup->button(static_cast<int>(Mode::Mark))->setChecked(true);
    connect(m_modeGroup, &QButtonGroup::idClicked, this,
            [this](int id) { setMode(static_cast<Mode>(id)); });
    tools->addSpacing(12);
    tools->addWidget(new QLabel(tr("Marker length:")));
    m_markerLength = new QDoubleSpinBox;
    m_markerLength->setObjectName(QStringLiteral("markerLength"));
    m_markerLength->setRange(5, 1000);
    m_markerLength->setDecimals(1);
    m_markerLength->setValue(100);
    m_markerLength->setSuffix(tr(" mm"));
    m_markerLength->setToolTip(
        tr("Known length of the calibration marker (ruler, ball diameter) you click"));
    tools->addWidget(m_markerLength);
    tools->addWidget(new QLabel(tr("Snap within:")));
    m_snapRadius = new QDoubleSpinBox;
    m_snapRadius->setRange(0, 40);
    m_snapRadius->setDecimals(0);
    m_snapRadius->setValue(6);
    m_snapRadius->setSuffix(tr(" px"));
    m_snapRadius->setToolTip(tr("Clicks snap to the strongest bone edge within this distance "
                                "(0: no snapping)"));
    tools->addWidget(m_snapRadius);
    tools->addStretch(1);
    m_fitButton = new QPushButton(tr("&Fit Spine"));
    m_fitButton->setObjectName(QStringLiteral("fitButton"));
    m_fitButton->setToolTip(tr("Fit the template's vertebrae to the marks of both radiographs "
                               "(biplanar reconstruction)"));
    connect(m_fitButton, &QPushButton::clicked, this, [this] { fit(); });
    tools->addWidget(m_fitButton);
    m_applyButton = new QPushButton(tr("&Apply to Patient"));
    m_applyButton->setObjectName(QStringLiteral("applyButton"));
    m_applyButton->setToolTip(tr("Set the patient's curves (coronal Cobb angles, kyphosis, "
                                 "lordosis) to those of the fitted spine, as one undoable edit"));
    connect(m_applyButton, &QPushButton::clicked, this, [this] { applyToPatient(); });
    tools->addWidget(m_applyButton);
    layout->addLayout(tools);

    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(buildSide(Side::Coronal));
    splitter->addWidget(buildSide(Side::Sagittal));

    // Results: Cobb angles of the marks and the fit.
    auto* results = new QWidget;
    results->setMinimumWidth(360);
    auto* rl = new QVBoxLayout(results);
    rl->setContentsMargins(0, 0, 0, 0);
    auto* cobbBox = new QGroupBox(tr("Cobb angles from the marks"));
    auto* cl = new QVBoxLayout(cobbBox);
    m_cobbTable = new QTableWidget(0, 5);
    m_cobbTable->setObjectName(QStringLiteral("cobbTable"));
    m_cobbTable->setHorizontalHeaderLabels(
        {tr("View"), tr("End vertebrae"), tr("Apex"), tr("Cobb"), tr("Convexity")});
    m_cobbTable->verticalHeader()->hide();
    m_cobbTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_cobbTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_cobbTable->horizontalHeader()->setStretchLastSection(true);
    cl->addWidget(m_cobbTable);
    auto* cobbNote = new QLabel(tr("Curves of 10° or more; end vertebrae are the most tilted "
                                   "endplates, as measured on the film."));
    cobbNote->setWordWrap(true);
    cl->addWidget(cobbNote);
    rl->addWidget(cobbBox, 1);
    auto* fitBox = new QGroupBox(tr("Biplanar fit"));
    auto* fl = new QVBoxLayout(fitBox);
    m_fitLabel = new QLabel(tr("Mark the endplates of the same vertebrae on both radiographs, "
                               "then Fit Spine. The fitted vertebrae are drawn in green over "
                               "the images."));
    m_fitLabel->setObjectName(QStringLiteral("fitLabel"));
    m_fitLabel->setWordWrap(true);
    m_fitLabel->setTextFormat(Qt::RichText);
    m_fitLabel->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    fl->addWidget(m_fitLabel);
    m_fitPicture = new QLabel;
    m_fitPicture->setObjectName(QStringLiteral("fitPicture"));
    m_fitPicture->setAlignment(Qt::AlignCenter);
    m_fitPicture->setMinimumHeight(200);
    fl->addWidget(m_fitPicture, 1);
    rl->addWidget(fitBox, 1);
    splitter->addWidget(results);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 3);
    splitter->setStretchFactor(2, 2);
    layout->addWidget(splitter, 1);

    m_message = new QLabel;
    m_message->setObjectName(QStringLiteral("radiographMessage"));
    m_message->setWordWrap(true);
    layout->addWidget(m_message);

    setMode(Mode::Mark);
    for (Side s : {Side::Coronal, Side::Sagittal}) {
        updateInfo(s);
        updatePrompt(s);
    }
    updateCobbTable();
    updateButtons();
}

RadiographPanel::~RadiographPanel() = default;

QString RadiographPanel::sideName(Side side) const {
    return side == Side::Coronal ? tr("AP (coronal) radiograph")
                                 : tr("lateral (sagittal) radiograph");
}

QWidget* RadiographPanel::buildSide(Side side) {
    SideState& s = m_sides[index(side)];
    auto* w = new QWidget;
    auto* l = new QVBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    auto* header = new QHBoxLayout;
    auto* title = new QLabel(side == Side::Coronal ? tr("<b>AP (coronal)</b>")
                                                   : tr("<b>Lateral (sagittal)</b>"));
    header->addWidget(title);
    auto* load = new QPushButton(side == Side::Coronal ? tr("Load AP…") : tr("Load Lateral…"));
    load->setObjectName(side == Side::Coronal ? QStringLiteral("loadAp")
                                              : QStringLiteral("loadLateral"));
    load->setToolTip(tr("PNG, JPEG, TIFF or DICOM"));
    connect(load, &QPushButton::clicked, this, [this, side] { loadInteractively(side); });
    header->addWidget(load);
    s.orientation = new QComboBox;
    if (side == Side::Coronal) {
        s.orientation->addItem(tr("AP: patient's right on the left"),
                               static_cast<int>(engine::ImageOrientation::CoronalAp));
        s.orientation->addItem(tr("PA: patient's right on the right"),
                               static_cast<int>(engine::ImageOrientation::CoronalPa));
    } else {
        s.orientation->addItem(tr("Facing right (anterior on the right)"),
                               static_cast<int>(engine::ImageOrientation::LateralFacingRight));
        s.orientation->addItem(tr("Facing left (anterior on the left)"),
                               static_cast<int>(engine::ImageOrientation::LateralFacingLeft));
    }
    connect(s.orientation, &QComboBox::currentIndexChanged, this, [this, side](int) {
        SideState& st = m_sides[index(side)];
        st.image->orientation =
            static_cast<engine::ImageOrientation>(st.orientation->currentData().toInt());
        marksChanged(side);
    });
    header->addWidget(s.orientation, 1);
    l->addLayout(header);
    s.info = new QLabel;
    s.info->setWordWrap(true);
    s.info->setObjectName(side == Side::Coronal ? QStringLiteral("apInfo")
                                                : QStringLiteral("lateralInfo"));
    l->addWidget(s.info);
    s.view = new RadiographImageView;
    s.view->setObjectName(side == Side::Coronal ? QStringLiteral("apView")
                                                : QStringLiteral("lateralView"));
    connect(s.view, &RadiographImageView::imageClicked, this,
            [this, side](const QPointF& p) { clickAt(side, p); });
    connect(s.view, &RadiographImageView::clickedOutside, this, [this, side](const QPointF&) {
        report(tr("That click is outside the %1: click on the image.").arg(sideName(side)), false);
    });
    l->addWidget(s.view, 1);
    auto* target = new QHBoxLayout;
    target->addWidget(new QLabel(tr("Next:")));
    s.level = new QComboBox;
    for (const QString& level : markableLevels())
        s.level->addItem(levelTitle(level), level);
    s.level->setCurrentIndex(s.level->findData(QStringLiteral("T1")));
    s.endplate = new QComboBox;
    s.endplate->addItem(tr("upper endplate"));
    s.endplate->addItem(tr("lower endplate"));
    connect(s.level, &QComboBox::currentIndexChanged, this, [this, side](int) {
        SideState& st = m_sides[index(side)];
        st.pending.clear();
        if (st.level->currentData().toString() == QLatin1String("Sacrum"))
            st.endplate->setCurrentIndex(0);
        updatePrompt(side);
        updateOverlay(side);
    });
    connect(s.endplate, &QComboBox::currentIndexChanged, this, [this, side](int) {
        m_sides[index(side)].pending.clear();
        updatePrompt(side);
        updateOverlay(side);
    });
    target->addWidget(s.level);
    target->addWidget(s.endplate);
    auto* undo = new QPushButton(tr("Undo Mark"));
    undo->setToolTip(tr("Remove the last endplate marked on this radiograph"));
    connect(undo, &QPushButton::clicked, this, [this, side] { undoLastMark(side); });
    target->addWidget(undo);
    auto* clear = new QPushButton(tr("Clear"));
    clear->setToolTip(tr("Remove every mark on this radiograph"));
    connect(clear, &QPushButton::clicked, this, [this, side] {
        if (m_messageBoxes && !m_sides[index(side)].image->marks.empty() &&
            QMessageBox::question(this, tr("Clear Marks"),
                                  tr("Remove every mark on the %1?").arg(sideName(side))) !=
                QMessageBox::Yes)
            return;
        clearMarks(side);
    });
    target->addWidget(clear);
    target->addStretch(1);
    l->addLayout(target);
    s.prompt = new QLabel;
    s.prompt->setObjectName(side == Side::Coronal ? QStringLiteral("apPrompt")
                                                  : QStringLiteral("lateralPrompt"));
    s.prompt->setWordWrap(true);
    l->addWidget(s.prompt);
    return w;
}

void RadiographPanel::report(const QString& message, bool error) {
    m_lastMessage = message;
    m_message->setText(message);
    m_message->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold;")
                                   : QString());
    if (error && m_messageBoxes) {
        auto* box = new QMessageBox(QMessageBox::Warning, tr("Radiographs"), message,
                                    QMessageBox::Ok, this);
        box->setObjectName(QStringLiteral("radiographErrorBox"));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->show();
    }
}

engine::RadiographView RadiographPanel::viewOf(Side side) const {
    return engine::studyView(*m_sides[index(side)].image, m_study.topRowHeight);
}

void RadiographPanel::setMode(Mode mode) {
    m_mode = mode;
    if (QAbstractButton* b = m_modeGroup->button(static_cast<int>(mode)))
        b->setChecked(true);
    for (Side side : {Side::Coronal, Side::Sagittal}) {
        SideState& s = m_sides[index(side)];
        s.pending.clear();
        s.view->setClicksWanted(mode != Mode::Navigate);
        updatePrompt(side);
        updateOverlay(side);
    }
}

void RadiographPanel::setMarkerLength(double mm) {
    m_markerLength->setValue(mm);
}

void RadiographPanel::setTarget(Side side, const QString& level, Endplate endplate) {
    SideState& s = m_sides[index(side)];
    const int i = s.level->findData(level);
    if (i >= 0)
        s.level->setCurrentIndex(i);
    s.endplate->setCurrentIndex(
        endplate == Endplate::Upper || level == QLatin1String("Sacrum") ? 0 : 1);
    s.pending.clear();
    updatePrompt(side);
}

QString RadiographPanel::targetLevel(Side side) const {
    return m_sides[index(side)].level->currentData().toString();
}

RadiographPanel::Endplate RadiographPanel::targetEndplate(Side side) const {
    return m_sides[index(side)].endplate->currentIndex() == 0 ? Endplate::Upper : Endplate::Lower;
}

bool RadiographPanel::loadImage(Side side, const QString& path) {
    return loadInto(side, path, false);
}

void RadiographPanel::loadInteractively(Side side) {
    SideState& s = m_sides[index(side)];
    const QString path = QFileDialog::getOpenFileName(
        this, side == Side::Coronal ? tr("Load AP Radiograph") : tr("Load Lateral Radiograph"),
        QString(),
        tr("Radiographs (*.png *.jpg *.jpeg *.tif *.tiff *.dcm *.dicom);;DICOM (*.dcm *.dicom "
           "*);;All files (*)"));
    if (path.isEmpty())
        return;
    if (!s.image->marks.empty() &&
        QMessageBox::question(this, tr("Replace Radiograph"),
                              tr("The %1 has %2 marked endplates. Loading another image removes "
                                 "them. Load it anyway?")
                                  .arg(sideName(side))
                                  .arg(s.history.empty() ? static_cast<int>(s.image->marks.size())
                                                         : static_cast<int>(s.history.size()))) !=
            QMessageBox::Yes)
        return;
    loadImage(side, path);
}

bool RadiographPanel::loadInto(Side side, const QString& path, bool keepMarks) {
    SideState& s = m_sides[index(side)];
    engine::Radiograph radiograph;
    try {
        radiograph = engine::loadRadiograph(std::filesystem::path(path.toStdString()));
    } catch (const engine::RadiographError& e) {
        report(tr("The %1 could not be loaded: %2")
                   .arg(sideName(side), QString::fromStdString(e.what())),
               true);
        return false;
    } catch (const std::exception& e) {
        report(tr("The %1 could not be loaded: %2")
                   .arg(sideName(side), QString::fromStdString(e.what())),
               true);
        return false;
    }
    auto snapper = std::make_unique<engine::EdgeSnapper>(radiograph.image);
    s.radiograph = std::move(radiograph);
    s.snapper = std::move(snapper);
    s.pending.clear();
    engine::StudyImage& im = *s.image;
    im.path = path.toStdString();
    im.width = s.radiograph->image.width;
    im.height = s.radiograph->image.height;
    const bool markerKept =
        keepMarks && im.spacingSource == engine::SpacingSource::Marker && im.calibrated();
    if (markerKept) {
        s.radiograph->image.pixelSpacingX = im.pixelSpacingX;
        s.radiograph->image.pixelSpacingY = im.pixelSpacingY;
        s.radiograph->spacingSource = engine::SpacingSource::Marker;
    } else {
        im.pixelSpacingX = s.radiograph->image.pixelSpacingX;
        im.pixelSpacingY = s.radiograph->image.pixelSpacingY;
        im.spacingSource = s.radiograph->spacingSource;
        im.marker.reset();
    }
    if (!keepMarks) {
        im.marks.clear();
        s.history.clear();
    }
    s.view->setImage(s.radiograph->image);
    invalidateFit();
    updateInfo(side);
    marksChanged(side);
    QString message = tr("Loaded %1 (%2 × %3 pixels).")
                          .arg(QFileInfo(path).fileName())
                          .arg(im.width)
                          .arg(im.height);
    if (!im.calibrated()) {
        message += QLatin1Char(' ') +
                   (s.radiograph->format == engine::RadiographFormat::Dicom
                        ? tr("This DICOM file carries no usable pixel spacing: calibrate it "
                             "with a marker of known length before fitting.")
                        : tr("The image has no pixel spacing: calibrate it with a marker of "
                             "known length before fitting."));
    }
    for (const std::string& note : s.radiograph->notes)
        message += QLatin1Char(' ') + tr("(%1)").arg(QString::fromStdString(note));
    report(message, false);
    emit studyChanged();
    return true;
}

bool RadiographPanel::clickAt(Side side, const QPointF& imagePx) {
    SideState& s = m_sides[index(side)];
    if (!s.radiograph) {
        report(tr("Load the %1 first.").arg(sideName(side)), false);
        return false;
    }
    if (imagePx.x() < -0.5 || imagePx.y() < -0.5 || imagePx.x() > s.image->width - 0.5 ||
        imagePx.y() > s.image->height - 0.5) {
        report(tr("That click is outside the %1: click on the image.").arg(sideName(side)), false);
        return false;
    }
    if (m_mode == Mode::Navigate)
        return false;
    s.pending.push_back(imagePx);
    if (s.pending.size() < 2) {
        updatePrompt(side);
        updateOverlay(side);
        return true;
    }
    const engine::EndplateLine clicks{toE(s.pending[0]), toE(s.pending[1])};
    s.pending.clear();
    if (m_mode == Mode::Calibrate)
        calibrateWith(side, clicks);
    else
        markLine(side, clicks);
    updatePrompt(side);
    updateOverlay(side);
    return true;
}

void RadiographPanel::calibrateWith(Side side, const engine::EndplateLine& clicks) {
    SideState& s = m_sides[index(side)];
    const engine::CalibrationMarker marker{clicks.p0, clicks.p1, m_markerLength->value() * 1e-3};
    engine::Radiograph calibrated = *s.radiograph;
    try {
        engine::calibrateFromMarker(calibrated, marker);
    } catch (const std::exception& e) {
        report(tr("Calibration refused: %1").arg(QString::fromStdString(e.what())), true);
        return;
    }
    s.radiograph = std::move(calibrated);
    s.image->pixelSpacingX = s.radiograph->image.pixelSpacingX;
    s.image->pixelSpacingY = s.radiograph->image.pixelSpacingY;
    s.image->spacingSource = engine::SpacingSource::Marker;
    s.image->marker = marker;
    invalidateFit();
    updateInfo(side);
    report(tr("%1 calibrated: %2 mm per pixel from a %3 mm marker (%4 pixels).")
               .arg(side == Side::Coronal ? tr("AP radiograph") : tr("Lateral radiograph"))
               .arg(toMm(s.image->pixelSpacingX), 0, 'f', 3)
               .arg(m_markerLength->value(), 0, 'f', 1)
               .arg(clicks.length(), 0, 'f', 1),
           false);
    setMode(Mode::Mark);
    emit studyChanged();
}

void RadiographPanel::markLine(Side side, const engine::EndplateLine& clicks) {
    SideState& s = m_sides[index(side)];
    const QString level = targetLevel(side);
    const Endplate which = targetEndplate(side);
    engine::EndplateLine line = clicks;
    bool snapped = false;
    const double radius = m_snapRadius->value();
    if (radius > 0 && s.snapper) {
        const engine::SnappedLine sl =
            s.snapper->snapLine(clicks, radius,
                                which == Endplate::Upper ? engine::EdgePolarity::BrightBelow
                                                         : engine::EdgePolarity::BrightAbove);
        if (sl.snapped) {
            line = sl.line;
            snapped = true;
        }
    }
    auto& marks = s.image->marks;
    auto it = std::find_if(marks.begin(), marks.end(), [&](const engine::VertebraMarks& m) {
        return m.level == level.toStdString();
    });
    if (it == marks.end()) {
        marks.push_back({level.toStdString(), std::nullopt, std::nullopt});
        it = marks.end() - 1;
    }
    (which == Endplate::Upper ? it->upper : it->lower) = line;
    std::sort(marks.begin(), marks.end(),
              [](const engine::VertebraMarks& a, const engine::VertebraMarks& b) {
                  return levelOrder(QString::fromStdString(a.level)) <
                         levelOrder(QString::fromStdString(b.level));
              });
    s.history.emplace_back(level, which);
    const QString what =
        tr("%1 %2 endplate")
            .arg(levelTitle(level), which == Endplate::Upper ? tr("upper") : tr("lower"));
    report(snapped ? tr("%1 marked, snapped to the bone edge.").arg(what)
                   : tr("%1 marked where you clicked (no strong edge nearby).").arg(what),
           false);
    advanceTarget(side);
    marksChanged(side);
    emit studyChanged();
}

void RadiographPanel::advanceTarget(Side side) {
    SideState& s = m_sides[index(side)];
    const QString level = targetLevel(side);
    if (targetEndplate(side) == Endplate::Upper && level != QLatin1String("Sacrum")) {
        s.endplate->setCurrentIndex(1);
        return;
    }
    const int next = s.level->currentIndex() + 1;
    if (next < s.level->count()) {
        s.level->setCurrentIndex(next);
        s.endplate->setCurrentIndex(0);
    }
}

void RadiographPanel::undoLastMark(Side side) {
    SideState& s = m_sides[index(side)];
    if (!s.pending.empty()) {
        s.pending.clear();
        updateOverlay(side);
        updatePrompt(side);
        return;
    }
    if (s.history.empty()) {
        report(tr("No mark to undo on the %1.").arg(sideName(side)), false);
        return;
    }
    const auto [level, which] = s.history.back();
    s.history.pop_back();
    auto& marks = s.image->marks;
    for (auto it = marks.begin(); it != marks.end(); ++it)
        if (it->level == level.toStdString()) {
            (which == Endplate::Upper ? it->upper : it->lower).reset();
            if (!it->upper && !it->lower)
                marks.erase(it);
            break;
        }
    setTarget(side, level, which);
    report(tr("Removed the %1 %2 endplate.")
               .arg(levelTitle(level), which == Endplate::Upper ? tr("upper") : tr("lower")),
           false);
    marksChanged(side);
    emit studyChanged();
}

void RadiographPanel::clearMarks(Side side) {
    SideState& s = m_sides[index(side)];
    s.image->marks.clear();
    s.history.clear();
    s.pending.clear();
    setTarget(side, QStringLiteral("T1"), Endplate::Upper);
    marksChanged(side);
    emit studyChanged();
}

void RadiographPanel::marksChanged(Side side) {
    SideState& s = m_sides[index(side)];
    s.curves.clear();
    if (s.image->loaded() && s.image->marks.size() >= 2) {
        try {
            s.curves = engine::cobbAnglesFromMarks(s.image->marks, viewOf(side));
        } catch (const std::exception& e) {
            report(
                tr("Cobb angles could not be measured: %1").arg(QString::fromStdString(e.what())),
                false);
        }
    }
    invalidateFit();
    updatePrompt(side);
    updateOverlay(side);
    updateCobbTable();
}

void RadiographPanel::invalidateFit() {
    if (m_fit) {
        m_fit.reset();
        m_fitted.reset();
        m_fitLabel->setText(tr("The marks changed: Fit Spine again."));
        m_fitPicture->clear();
        for (Side s : {Side::Coronal, Side::Sagittal})
            updateOverlay(s);
    }
    updateButtons();
}

void RadiographPanel::updateInfo(Side side) {
    const SideState& s = m_sides[index(side)];
    const engine::StudyImage& im = *s.image;
    if (!s.radiograph) {
        s.info->setText(im.path.empty()
                            ? tr("No image. Load a PNG, JPEG, TIFF or DICOM radiograph.")
                            : tr("<span style='color:#c0392b'>Image not found: %1</span> (its "
                                 "%2 marks are kept)")
                                  .arg(QString::fromStdString(im.path).toHtmlEscaped())
                                  .arg(im.marks.size()));
        return;
    }
    QString spacing;
    if (!im.calibrated()) {
        spacing = tr("<span style='color:#c0392b'>not calibrated</span> — use Calibrate");
    } else {
        QString source;
        switch (im.spacingSource) {
        case engine::SpacingSource::DicomPixelSpacing:
            source = tr("DICOM Pixel Spacing");
            break;
        case engine::SpacingSource::DicomImagerSpacing:
            source = tr("DICOM Imager Pixel Spacing (at the detector)");
            break;
        case engine::SpacingSource::DicomImagerMagnified:
            source = tr("DICOM Imager Pixel Spacing ÷ magnification");
            break;
        case engine::SpacingSource::DicomNominalScanned:
            source = tr("DICOM Nominal Scanned Pixel Spacing");
            break;
        case engine::SpacingSource::Marker:
            source =
                tr("marker of %1 mm").arg(im.marker ? toMm(im.marker->length) : 0.0, 0, 'f', 1);
            break;
        case engine::SpacingSource::None:
            source = tr("file");
            break;
        }
        spacing = tr("%1 mm/pixel (%2)").arg(toMm(im.pixelSpacingX), 0, 'f', 3).arg(source);
    }
    s.info->setText(tr("%1 — %2 × %3 px — %4")
                        .arg(QFileInfo(QString::fromStdString(im.path)).fileName().toHtmlEscaped())
                        .arg(im.width)
                        .arg(im.height)
                        .arg(spacing));
}

void RadiographPanel::updatePrompt(Side side) {
    SideState& s = m_sides[index(side)];
    if (!s.radiograph) {
        s.prompt->setText(tr("Load the radiograph to mark it."));
        return;
    }
    switch (m_mode) {
    case Mode::Navigate:
        s.prompt->setText(tr("Wheel: zoom — drag: pan — double-click: whole image."));
        return;
    case Mode::Calibrate:
        s.prompt->setText(s.pending.empty() ? tr("Calibrate: click one end of the %1 mm marker.")
                                                  .arg(m_markerLength->value(), 0, 'f', 1)
                                            : tr("Calibrate: click the other end of the marker."));
        return;
    case Mode::Mark:
        break;
    }
    const QString what =
        tr("%1 %2 endplate")
            .arg(levelTitle(targetLevel(side)),
                 targetEndplate(side) == Endplate::Upper ? tr("upper") : tr("lower"));
    s.prompt->setText(s.pending.empty() ? tr("Click the first corner of the <b>%1</b>.").arg(what)
                                        : tr("Click the other corner of the <b>%1</b>.").arg(what));
}

void RadiographPanel::updateOverlay(Side side) {
    SideState& s = m_sides[index(side)];
    if (!s.radiograph)
        return;
    RadiographImageView::Overlay o;
    for (const auto& m : s.image->marks) {
        const QString name = levelTitle(QString::fromStdString(m.level));
        if (m.upper)
            o.lines.push_back({toQ(m.upper->p0), toQ(m.upper->p1), kUpperColour, name, false});
        if (m.lower)
            o.lines.push_back({toQ(m.lower->p0), toQ(m.lower->p1), kLowerColour,
                               m.upper ? QString() : name, false});
    }
    // The Cobb lines: the end endplates extended, as drawn on a film.
    for (const auto& c : s.curves) {
        auto endLine = [&](const std::string& level,
                           bool upper) -> std::optional<engine::EndplateLine> {
            for (const auto& m : s.image->marks)
                if (m.level == level)
                    return upper ? m.upper : m.lower;
            return std::nullopt;
        };
        const std::optional<engine::EndplateLine> ends[2] = {endLine(c.upperEndVertebra, true),
                                                             endLine(c.lowerEndVertebra, false)};
        for (int k = 0; k < 2; ++k) {
            if (!ends[k])
                continue;
            const Eigen::Vector2d mid = ends[k]->midpoint();
            const Eigen::Vector2d half = 1.6 * (ends[k]->p1 - ends[k]->p0);
            o.lines.push_back(
                {toQ(mid - half), toQ(mid + half), kCobbColour,
                 k == 0 ? QStringLiteral("%1°").arg(toDeg(c.angle), 0, 'f', 1) : QString(), true});
        }
    }
    if (s.image->marker && m_mode != Mode::Calibrate)
        o.lines.push_back({toQ(s.image->marker->p0), toQ(s.image->marker->p1), kMarkerColour,
                           tr("%1 mm").arg(toMm(s.image->marker->length), 0, 'f', 0), true});
    if (m_fitted && m_fit) {
        const engine::RadiographView view = viewOf(side);
        for (const auto& lf : m_fit->levels) {
            const engine::Vertebra& v = m_fitted->vertebrae[static_cast<std::size_t>(lf.index)];
            const auto up = engine::endplateCornersLocal(v, true, view.plane);
            const auto lo = engine::endplateCornersLocal(v, false, view.plane);
            RadiographImageView::Overlay::Polygon p;
            p.colour = kFitColour;
            try {
                for (const Eigen::Vector3d& c : {up.first, up.second, lo.second, lo.first})
                    p.points.push_back(toQ(view.project(v.X_WV * c)));
            } catch (const std::exception&) {
                continue;
            }
            o.polygons.push_back(p);
        }
    }
    o.pending = QVector<QPointF>(s.pending.begin(), s.pending.end());
    if (m_mode == Mode::Calibrate)
        o.pendingColour = kMarkerColour;
    s.view->setOverlay(o);
}

void RadiographPanel::updateCobbTable() {
    m_cobbTable->setRowCount(0);
    for (Side side : {Side::Coronal, Side::Sagittal}) {
        for (const auto& c : m_sides[index(side)].curves) {
            const int row = m_cobbTable->rowCount();
            m_cobbTable->insertRow(row);
            QString convexity;
            switch (c.convexity) {
            case engine::CurveConvexity::Right:
                convexity = tr("right");
                break;
            case engine::CurveConvexity::Left:
                convexity = tr("left");
                break;
            case engine::CurveConvexity::Posterior:
                convexity = tr("kyphosis");
                break;
            case engine::CurveConvexity::Anterior:
                convexity = tr("lordosis");
                break;
            }
            const QStringList cells = {
                side == Side::Coronal ? tr("AP") : tr("Lateral"),
                tr("%1–%2").arg(levelTitle(QString::fromStdString(c.upperEndVertebra)),
                                levelTitle(QString::fromStdString(c.lowerEndVertebra))),
                levelTitle(QString::fromStdString(c.apex)),
                QStringLiteral("%1°").arg(toDeg(c.angle), 0, 'f', 1), convexity};
            for (int col = 0; col < cells.size(); ++col)
                m_cobbTable->setItem(row, col, new QTableWidgetItem(cells[col]));
        }
    }
}

void RadiographPanel::updateButtons() {
    const bool both = m_sides[0].radiograph && m_sides[1].radiograph;
    m_fitButton->setEnabled(both);
    m_applyButton->setEnabled(m_fitted.has_value());
}

bool RadiographPanel::fit() {
    for (Side side : {Side::Coronal, Side::Sagittal}) {
        const SideState& s = m_sides[index(side)];
        if (!s.radiograph) {
            report(tr("Load both an AP and a lateral radiograph before fitting (the %1 is "
                      "missing).")
                       .arg(sideName(side)),
                   true);
            return false;
        }
        if (!s.image->calibrated()) {
            report(tr("The %1 is not calibrated: choose Calibrate and click both ends of a "
                      "marker of known length.")
                       .arg(sideName(side)),
                   true);
            return false;
        }
    }
    int inBoth = 0;
    for (const auto& a : m_study.coronal.marks)
        for (const auto& b : m_study.sagittal.marks)
            if (a.level == b.level && (a.upper || a.lower) && (b.upper || b.lower))
                ++inBoth;
    constexpr int kMinimumLevels = 3;
    if (inBoth < kMinimumLevels) {
        report(tr("Too few marks for a fit: mark at least %1 vertebrae on both radiographs "
                  "(%2 so far are marked on both).")
                   .arg(kMinimumLevels)
                   .arg(inBoth),
               true);
        return false;
    }
    engine::BiplanarFitResult result;
    try {
        result =
            engine::fitBiplanar(m_editor->anatomy(), m_study.coronal.marks, viewOf(Side::Coronal),
                                m_study.sagittal.marks, viewOf(Side::Sagittal));
    } catch (const std::exception& e) {
        report(tr("The fit failed: %1").arg(QString::fromStdString(e.what())), true);
        return false;
    }
    if (result.levels.empty()) {
        report(tr("No vertebra could be fitted."), true);
        return false;
    }
    m_fitted = engine::applyBiplanarFit(m_editor->anatomy(), result);
    m_fit = std::move(result);
    QString text = tr("<b>%1 vertebrae fitted</b> (%2 to %3); corner residual RMS %4 mm.")
                       .arg(m_fit->levels.size())
                       .arg(levelTitle(QString::fromStdString(m_fit->levels.front().level)),
                            levelTitle(QString::fromStdString(m_fit->levels.back().level)))
                       .arg(toMm(m_fit->residualRms), 0, 'f', 2);
    double worst = 0;
    QString worstLevel;
    for (const auto& l : m_fit->levels)
        if (l.residualRms > worst) {
            worst = l.residualRms;
            worstLevel = QString::fromStdString(l.level);
        }
    text += QLatin1Char(' ') +
            tr("Worst level %1 (%2 mm).").arg(levelTitle(worstLevel)).arg(toMm(worst), 0, 'f', 2);
    if (!m_fit->skipped.empty()) {
        QStringList skipped;
        for (const auto& sk : m_fit->skipped)
            skipped << QString::fromStdString(sk).toHtmlEscaped();
        text +=
            QStringLiteral("<br>") + tr("Not fitted: %1.").arg(skipped.join(QStringLiteral("; ")));
    }
    const engine::ClinicalMeasures measures = engine::measureClinical(*m_fitted);
    text += QStringLiteral("<br><br>") + tr("<b>Fitted spine:</b>");
    text += QStringLiteral("<br>") + tr("Thoracic kyphosis T1–T12 %1°, lumbar lordosis T12–S1 %2°")
                                         .arg(toDeg(measures.sagittal.thoracicKyphosis), 0, 'f', 1)
                                         .arg(toDeg(measures.sagittal.lumbarLordosis), 0, 'f', 1);
    for (const auto& c : measures.coronalCurves)
        text += QStringLiteral("<br>") +
                tr("Coronal curve %1–%2 (apex %3): %4° %5")
                    .arg(levelTitle(QString::fromStdString(c.upperEnd)),
                         levelTitle(QString::fromStdString(c.lowerEnd)),
                         levelTitle(QString::fromStdString(c.apex)))
                    .arg(toDeg(c.cobb), 0, 'f', 1)
                    .arg(c.convexity == engine::CurveSide::Right ? tr("right") : tr("left"));
    text += QStringLiteral("<br><br>") +
            tr("Green outlines over the images: the fitted vertebrae. Apply to Patient sets the "
               "patient's curves to these.");
    m_fitLabel->setText(text);
    drawFittedSpine();
    for (Side s : {Side::Coronal, Side::Sagittal})
        updateOverlay(s);
    updateButtons();
    report(tr("Fitted %1 vertebrae.").arg(m_fit->levels.size()), false);
    return true;
}

void RadiographPanel::drawFittedSpine() {
    if (!m_fitted || !m_fit)
        return;
    const engine::SpineAnatomy& templ = m_editor->anatomy();
    // Front view as on the AP film (patient's right on the left), side view facing right.
    struct Panel {
        engine::ViewPlane plane;
        Eigen::Vector3d u;
        QString title;
    };
    const Panel panels[2] = {
        {engine::ViewPlane::Coronal, -Eigen::Vector3d::UnitZ(), tr("Front (as the AP film)")},
        {engine::ViewPlane::Sagittal, Eigen::Vector3d::UnitX(), tr("Side (anterior right)")}};
    auto outline = [](const engine::Vertebra& v, engine::ViewPlane plane) {
        const auto up = engine::endplateCornersLocal(v, true, plane);
        const auto lo = engine::endplateCornersLocal(v, false, plane);
        return std::array<Eigen::Vector3d, 4>{v.X_WV * up.first, v.X_WV * up.second,
                                              v.X_WV * lo.second, v.X_WV * lo.first};
    };
    const int width = 340, height = 300, half = width / 2;
    QPixmap pixmap(width, height);
    pixmap.fill(QColor(24, 26, 30));
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    std::vector<bool> fitted(m_fitted->vertebrae.size(), false);
    for (const auto& l : m_fit->levels)
        fitted[static_cast<std::size_t>(l.index)] = true;
    for (int k = 0; k < 2; ++k) {
        const Panel& p = panels[k];
        // Bounds over the fitted spine and the template, C1 to L5.
        double uMin = 1e9, uMax = -1e9, yMin = 1e9, yMax = -1e9;
        for (const engine::SpineAnatomy* spine :
             std::array<const engine::SpineAnatomy*, 2>{&m_fitted.value(), &templ})
            for (const auto& v : spine->vertebrae) {
                if (v.region == engine::Region::Sacrum || v.region == engine::Region::Pelvis)
                    continue;
                for (const auto& c : outline(v, p.plane)) {
                    uMin = std::min(uMin, c.dot(p.u));
                    uMax = std::max(uMax, c.dot(p.u));
                    yMin = std::min(yMin, c.y());
                    yMax = std::max(yMax, c.y());
                }
            }
        const double scale = std::min((half - 20) / std::max(uMax - uMin, 1e-3),
                                      (height - 40) / std::max(yMax - yMin, 1e-3));
        const double uMid = 0.5 * (uMin + uMax);
        auto toPixel = [&](const Eigen::Vector3d& c) {
            return QPointF(k * half + half / 2.0 + (c.dot(p.u) - uMid) * scale,
                           26 + (yMax - c.y()) * scale);
        };
        auto draw = [&](const engine::SpineAnatomy& spine, bool isFit) {
            for (std::size_t i = 0; i < spine.vertebrae.size(); ++i) {
                const engine::Vertebra& v = spine.vertebrae[i];
                if (v.region == engine::Region::Sacrum || v.region == engine::Region::Pelvis)
                    continue;
                QPolygonF poly;
                for (const auto& c : outline(v, p.plane))
                    poly << toPixel(c);
                if (!isFit) {
                    painter.setPen(QPen(QColor(120, 124, 130), 1));
                    painter.setBrush(Qt::NoBrush);
                } else {
                    const QColor c = fitted[i] ? kFitColour : QColor(150, 190, 160);
                    painter.setPen(QPen(c, 1.2));
                    QColor fill = c;
                    fill.setAlpha(fitted[i] ? 110 : 40);
                    painter.setBrush(fill);
                }
                painter.drawPolygon(poly);
            }
        };
        draw(templ, false);
        draw(*m_fitted, true);
        painter.setPen(QColor(220, 222, 226));
        painter.drawText(QRectF(k * half, 2, half, 20), Qt::AlignCenter, p.title);
    }
    painter.setPen(QColor(150, 154, 160));
    painter.drawText(QRectF(0, height - 18, width, 16), Qt::AlignCenter,
                     tr("green: fitted — pale: interpolated — grey: template"));
    painter.end();
    m_fitPicture->setPixmap(pixmap);
}

bool RadiographPanel::applyToPatient() {
    if (!m_fitted || !m_fit) {
        report(tr("Fit the spine first."), true);
        return false;
    }
    std::vector<std::string> names;
    for (const auto& l : m_fit->levels)
        names.push_back(l.level);
    const engine::SpineSpec& current = m_editor->spec();
    const engine::FittedSpec fs = engine::specFromFittedSpine(current, *m_fitted, names);
    QString error;
    if (!m_editor->submitEdit(tr("Apply Radiograph Fit"), fs.spec, QString(), &error)) {
        report(tr("The fitted spine could not be applied: %1").arg(error), true);
        return false;
    }
    QStringList what;
    if (fs.spec.sagittal.thoracicKyphosis != current.sagittal.thoracicKyphosis)
        what << tr("kyphosis %1°").arg(toDeg(fs.spec.sagittal.thoracicKyphosis), 0, 'f', 1);
    else
        what << tr("kyphosis kept (mark T1 and T12 on both)");
    if (fs.spec.sagittal.lumbarLordosis != current.sagittal.lumbarLordosis)
        what << tr("lordosis %1°").arg(toDeg(fs.spec.sagittal.lumbarLordosis), 0, 'f', 1);
    else
        what << tr("lordosis kept (mark T12 and S1 on both)");
    for (const auto& c : fs.spec.coronalCurves)
        what << tr("curve %1–%2 %3° %4")
                    .arg(levelTitle(QString::fromStdString(c.upperEnd)),
                         levelTitle(QString::fromStdString(c.lowerEnd)))
                    .arg(toDeg(c.cobb), 0, 'f', 1)
                    .arg(c.convexity == engine::CurveSide::Right ? tr("right") : tr("left"));
    report(tr("Applied to the patient (Edit ▸ Undo reverts it): %1.")
               .arg(what.join(QStringLiteral(", "))),
           false);
    return true;
}

bool RadiographPanel::setStudy(const engine::RadiographStudy& study) {
    m_study = study;
    bool ok = true;
    for (Side side : {Side::Coronal, Side::Sagittal}) {
        SideState& s = m_sides[index(side)];
        s.radiograph.reset();
        s.snapper.reset();
        s.pending.clear();
        s.history.clear();
        s.view->clearImage();
        {
            const QSignalBlocker block(s.orientation);
            s.orientation->setCurrentIndex(
                s.orientation->findData(static_cast<int>(s.image->orientation)));
        }
        if (!s.image->path.empty())
            ok = loadInto(side, QString::fromStdString(s.image->path), true) && ok;
        updateInfo(side);
        marksChanged(side);
    }
    return ok;
}

void RadiographPanel::refresh() {
    // The fit was made on the previous spine; its outlines stay until the next fit.
    updateButtons();
}

} // namespace spine::widgets
