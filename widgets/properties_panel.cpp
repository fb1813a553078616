#include "widgets/properties_panel.h"

#include "engine/anatomy/vertebra_dimensions.h"
#include "widgets/units.h"

#include <QCoreApplication>
#include <QHeaderView>

#include <array>
#include <utility>

namespace spine::widgets {

namespace {

// Translatable labels of the engine's dimension parameters (the engine has no Qt).
constexpr std::array<std::pair<const char*, const char*>, 18> kDimensionLabels{{
    {"endplate_width_upper",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Upper endplate width")},
    {"endplate_depth_upper",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Upper endplate depth")},
    {"endplate_width_lower",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Lower endplate width")},
    {"endplate_depth_lower",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Lower endplate depth")},
    {"body_height_anterior",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Anterior body height")},
    {"body_height_posterior",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Posterior body height")},
    {"pedicle_width", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Pedicle width")},
    {"pedicle_height", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Pedicle height")},
    {"pedicle_length", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Pedicle length")},
    {"canal_width", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Spinal canal width")},
    {"canal_depth", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Spinal canal depth")},
    {"lamina_thickness", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Lamina thickness")},
    {"transverse_process_span",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Transverse process span")},
    {"transverse_process_angle",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Transverse process sweep")},
    {"spinous_process_length",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Spinous process length")},
    {"spinous_process_angle",
     QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Spinous process inclination")},
    {"facet_width", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Facet width")},
    {"facet_height", QT_TRANSLATE_NOOP("spine::widgets::PropertiesPanel", "Facet height")},
}};

QString mm(double metres) {
    return QCoreApplication::translate("spine::widgets::PropertiesPanel", "%1 mm")
        .arg(toMm(metres), 0, 'f', 1);
}

QString deg(double radians) {
    return QCoreApplication::translate("spine::widgets::PropertiesPanel", "%1\u00B0")
        .arg(toDeg(radians), 0, 'f', 1);
}

QString point(const Eigen::Vector3d& p) {
    return QCoreApplication::translate("spine::widgets::PropertiesPanel", "%1 / %2 / %3")
        .arg(toMm(p.x()), 0, 'f', 1)
        .arg(toMm(p.y()), 0, 'f', 1)
        .arg(toMm(p.z()), 0, 'f', 1);
}

} // namespace

QString PropertiesPanel::dimensionLabel(std::string_view key, std::string_view fallback) {
    for (const auto& [k, label] : kDimensionLabels)
        if (key == k)
            return tr(label);
    return QString::fromUtf8(fallback.data(), static_cast<qsizetype>(fallback.size()));
}

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(2);
    setHeaderLabels({tr("Property"), tr("Value")});
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    header()->setStretchLastSection(true);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setAlternatingRowColors(true);
    setRootIsDecorated(true);
    rebuild();
}

void PropertiesPanel::setSpine(const engine::SpineAnatomy& spine) {
    m_spine = spine;
    m_selection = SpineSelection::none();
    rebuild();
}

void PropertiesPanel::setSelection(SpineSelection selection) {
    m_selection = selection;
    rebuild();
}

void PropertiesPanel::setScannedSurfaces(std::map<std::string, QString> sources) {
    m_scanSources = std::move(sources);
    rebuild();
}

void PropertiesPanel::rebuild() {
    clear();
    auto section = [this](const QString& title) {
        auto* item = new QTreeWidgetItem(this, {title});
        QFont f = item->font(0);
        f.setBold(true);
        item->setFont(0, f);
        item->setFirstColumnSpanned(true);
        item->setExpanded(true);
        return item;
    };
    auto row = [](QTreeWidgetItem* parent, const QString& label, const QString& value,
                  const QString& tip = {}) {
        auto* item = new QTreeWidgetItem(parent, {label, value});
        if (!tip.isEmpty()) {
            item->setToolTip(0, tip);
            item->setToolTip(1, tip);
        }
        return item;
    };

    const int n = m_selection.index;
    if (m_selection.kind == SpineSelection::Kind::Level && n >= 0 &&
        n < static_cast<int>(m_spine.vertebrae.size())) {
        const engine::Vertebra& v = m_spine.vertebrae[static_cast<std::size_t>(n)];
        QTreeWidgetItem* id = section(tr("Level"));
        row(id, tr("Name"), QString::fromStdString(v.name));
        row(id, tr("Mass"), tr("%1 kg").arg(v.mass, 0, 'f', 3),
            tr("Segment mass carried by this level"));
        row(id, tr("Body centre X / Y / Z (mm)"), point(v.X_WV.translation()),
            tr("Origin of the level frame in the world frame (X anterior, Y superior, Z right)"));
        const auto scan = m_scanSources.find(v.name);
        if (scan != m_scanSources.end())
            row(id, tr("Surface"), tr("Scanned: %1").arg(scan->second),
                tr("Drawn with the registered scan instead of the template mesh (File ▸ Use "
                   "Template Surface goes back)"));
        else
            row(id, tr("Surface"), tr("Template (from the dimensions)"));

        QTreeWidgetItem* dims = section(tr("Dimensions"));
        for (const engine::DimensionParameter& p : engine::dimensionParameters()) {
            const double value = v.dims.*(p.member);
            row(dims, dimensionLabel(p.key, p.label),
                p.unit == engine::DimensionUnit::Angle ? deg(value) : mm(value));
        }

        QTreeWidgetItem* lms = section(tr("Landmarks, world X / Y / Z (mm)"));
        lms->setToolTip(0, tr("World frame: X anterior, Y superior, Z to the patient's right; "
                              "origin at the centre of the hip axis"));
        static const char* const kLandmarkNames[5] = {
            QT_TR_NOOP("A  upper endplate centre"), QT_TR_NOOP("B  lower endplate centre"),
            QT_TR_NOOP("C  left transverse process tip"),
            QT_TR_NOOP("D  right transverse process tip"), QT_TR_NOOP("E  spinous process tip")};
        const engine::Landmarks lw = v.landmarksWorld();
        for (int k = 0; k < 5; ++k) {
            QTreeWidgetItem* item = row(lms, tr(kLandmarkNames[k]), point(lw[k]));
            item->setForeground(0, SpineView::landmarkColor(k).darker(130));
        }
    } else if (m_selection.kind == SpineSelection::Kind::Disc && n >= 0 &&
               n < static_cast<int>(m_spine.discs.size())) {
        const engine::Disc& d = m_spine.discs[static_cast<std::size_t>(n)];
        QTreeWidgetItem* id = section(d.isJoint ? tr("Joint") : tr("Disc"));
        row(id, tr("Name"), QString::fromStdString(d.name));
        const auto levelName = [this](int i) {
            return i >= 0 && i < static_cast<int>(m_spine.vertebrae.size())
                       ? QString::fromStdString(m_spine.vertebrae[static_cast<std::size_t>(i)].name)
                       : QString();
        };
        row(id, tr("Upper level"), levelName(d.upper));
        row(id, tr("Lower level"), levelName(d.lower));
        QTreeWidgetItem* dims = section(tr("Dimensions"));
        row(dims, tr("Mid-height"), mm(d.height));
        row(dims, tr("Width"), mm(d.width));
        row(dims, tr("Depth"), mm(d.depth));
    } else {
        auto* hint = new QTreeWidgetItem(this, {tr("No level selected")});
        hint->setToolTip(0, tr("Click a vertebra in the 3D view, or choose a level in the Model "
                               "panel, to see its dimensions and landmarks."));
        hint->setFirstColumnSpanned(true);
        hint->setFlags(Qt::ItemIsEnabled);
    }
}

QString PropertiesPanel::toPlainText() const {
    if (m_selection.kind == SpineSelection::Kind::None)
        return {};
    QString out;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        const QTreeWidgetItem* s = topLevelItem(i);
        out += s->text(0) + QLatin1Char('\n');
        for (int j = 0; j < s->childCount(); ++j)
            out +=
                s->child(j)->text(0) + QLatin1Char('\t') + s->child(j)->text(1) + QLatin1Char('\n');
    }
    return out;
}

QString PropertiesPanel::valueOf(const QString& label) const {
    for (int i = 0; i < topLevelItemCount(); ++i) {
        const QTreeWidgetItem* s = topLevelItem(i);
        for (int j = 0; j < s->childCount(); ++j)
            if (s->child(j)->text(0) == label)
                return s->child(j)->text(1);
    }
    return {};
}

} // namespace spine::widgets
