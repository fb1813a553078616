#include "widgets/results_panel.h"

#include "widgets/results_table_model.h"
#include "widgets/units.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QFormLayout>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHorizontalBarSeries>
#include <QImage>
#include <QImageWriter>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QLocale>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSaveFile>
#include <QScatterSeries>
#include <QScopeGuard>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QTableView>
#include <QTextStream>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace spine::widgets {

namespace {

constexpr int kExportWidth = 1000;
constexpr int kExportHeight = 650;
const QStringList kDefaultPlotted{QStringLiteral("T1"), QStringLiteral("T6"), QStringLiteral("T12"),
                                  QStringLiteral("L3")};

QTableView* makeTableView(ResultsTableModel* model, QWidget* parent) {
    auto* view = new QTableView(parent);
    view->setModel(model);
    view->setAlternatingRowColors(true);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view->verticalHeader()->setVisible(false);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view->horizontalHeader()->setStretchLastSection(false);
    return view;
}

/// "Axis range" with a little margin around [lo, hi], never empty.
std::pair<double, double> paddedRange(double lo, double hi) {
    if (!(hi > lo)) {
        const double m = std::max(1.0, std::abs(lo)) * 0.5;
        return {lo - m, hi + m};
    }
    const double pad = 0.06 * (hi - lo);
    return {lo - pad, hi + pad};
}

} // namespace

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);

    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);

    // Load step.
    auto* frameRow = new QHBoxLayout;
    frameRow->addWidget(new QLabel(tr("Load step:"), this));
    m_frameSlider = new QSlider(Qt::Horizontal, this);
    m_frameSlider->setToolTip(tr("Load step (frame) shown in the tables, plots and 3D view"));
    m_frameSpin = new QSpinBox(this);
    frameRow->addWidget(m_frameSlider, 1);
    frameRow->addWidget(m_frameSpin);
    layout->addLayout(frameRow);
    m_frameInfo = new QLabel(this);
    layout->addWidget(m_frameInfo);
    connect(m_frameSlider, &QSlider::valueChanged, this, &ResultsPanel::setCurrentFrame);
    connect(m_frameSpin, qOverload<int>(&QSpinBox::valueChanged), this,
            &ResultsPanel::setCurrentFrame);

    // Display options for the 3D view.
    auto* display = new QHBoxLayout;
    display->addWidget(new QLabel(tr("Magnification:"), this));
    m_scale = new QDoubleSpinBox(this);
    m_scale->setRange(0.0, 1000.0);
    m_scale->setDecimals(1);
    m_scale->setSingleStep(1.0);
    m_scale->setValue(1.0);
    m_scale->setSuffix(tr(" ×"));
    m_scale->setToolTip(tr("Displacement magnification of the deformed spine in the 3D view"));
    display->addWidget(m_scale);
    m_ghost = new QCheckBox(tr("Show initial spine"), this);
    m_ghost->setChecked(true);
    m_ghost->setToolTip(tr("Draw the undeformed spine as a translucent ghost"));
    display->addWidget(m_ghost);
    m_colour = new QCheckBox(tr("Colour by displacement"), this);
    display->addWidget(m_colour);
    display->addStretch(1);
    layout->addLayout(display);
    connect(m_scale, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ResultsPanel::emitDisplayOptions);
    connect(m_ghost, &QCheckBox::toggled, this, &ResultsPanel::emitDisplayOptions);
    connect(m_colour, &QCheckBox::toggled, this, &ResultsPanel::emitDisplayOptions);

    m_tabs = new QTabWidget(this);
    layout->addWidget(m_tabs, 1);

    m_levelModel =
        new ResultsTableModel(tr("Level"),
                              {tr("Translation X (mm)"), tr("Translation Y (mm)"),
                               tr("Translation Z (mm)"), tr("Rotation X (°)"), tr("Rotation Y (°)"),
                               tr("Rotation Z (°)"), tr("|Translation| (mm)")},
                              {2, 2, 2, 2, 2, 2, 2}, this);
    m_discModel = new ResultsTableModel(tr("Disc"),
                                        {tr("Axial force (N)"), tr("Shear anterior (N)"),
                                         tr("Shear lateral (N)"), tr("Flexion moment (N·m)"),
                                         tr("Lateral bending moment (N·m)"), tr("Torsion (N·m)")},
                                        {1, 1, 1, 3, 3, 3}, this);
    m_reactionModel =
        new ResultsTableModel(tr("Constrained level"),
                              {tr("Force X (N)"), tr("Force Y (N)"), tr("Force Z (N)"),
                               tr("Moment X (N·m)"), tr("Moment Y (N·m)"), tr("Moment Z (N·m)")},
                              {2, 2, 2, 3, 3, 3}, this);

    auto addTableTab = [this](ResultsTableModel* model, Table table, const QString& title,
                              const QString& note) {
        auto* page = new QWidget(m_tabs);
        auto* v = new QVBoxLayout(page);
        v->setContentsMargins(2, 2, 2, 2);
        if (!note.isEmpty()) {
            auto* label = new QLabel(note, page);
            label->setWordWrap(true);
            v->addWidget(label);
        }
        v->addWidget(makeTableView(model, page), 1);
        auto* button = new QPushButton(tr("Export Table as CSV…"), page);
        connect(button, &QPushButton::clicked, this, [this, table] { onExportTable(table); });
        auto* row = new QHBoxLayout;
        row->addStretch(1);
        row->addWidget(button);
        v->addLayout(row);
        m_tabs->addTab(page, title);
    };
    addTableTab(m_levelModel, Table::Levels, tr("Vertebrae"),
                tr("Motion of each body centre from the initial state (world axes: X anterior, Y "
                   "superior, Z right; rotation vector)."));
    addTableTab(m_discModel, Table::Discs, tr("Discs"),
                tr("Section forces at mid-height in the disc frame (axial: tension positive, "
                   "compression negative; flexion moment positive in extension)."));
    addTableTab(m_reactionModel, Table::Reactions, tr("Reactions"),
                tr("Force and moment on the spine from each support (world axes)."));

    // Translation versus applied force (chapter Figs. 22 and 26).
    {
        auto* page = new QWidget(m_tabs);
        auto* h = new QHBoxLayout(page);
        h->setContentsMargins(2, 2, 2, 2);
        auto* side = new QVBoxLayout;
        side->addWidget(new QLabel(tr("Component:"), page));
        m_component = new QComboBox(page);
        m_component->addItem(tr("X (anterior)"));
        m_component->addItem(tr("Y (superior)"));
        m_component->addItem(tr("Z (right)"));
        m_component->addItem(tr("Magnitude"));
        side->addWidget(m_component);
        side->addWidget(new QLabel(tr("Vertebrae:"), page));
        m_levelList = new QListWidget(page);
        m_levelList->setMaximumWidth(120);
        side->addWidget(m_levelList, 1);
        auto* button = new QPushButton(tr("Export Plot…"), page);
        connect(button, &QPushButton::clicked, this,
                [this] { onExportPlot(Plot::TranslationVersusForce); });
        side->addWidget(button);
        h->addLayout(side);
        m_translationView = new QChartView(new QChart, page);
        m_translationView->setRenderHint(QPainter::Antialiasing);
        m_translationView->setMinimumSize(320, 240);
        h->addWidget(m_translationView, 1);
        m_tabs->addTab(page, tr("Translation vs force"));
        connect(m_component, qOverload<int>(&QComboBox::currentIndexChanged), this,
                &ResultsPanel::updateTranslationPlot);
        connect(m_levelList, &QListWidget::itemChanged, this, &ResultsPanel::updateTranslationPlot);
    }
    // Disc axial force per level.
    {
        auto* page = new QWidget(m_tabs);
        auto* v = new QVBoxLayout(page);
        v->setContentsMargins(2, 2, 2, 2);
        m_discView = new QChartView(new QChart, page);
        m_discView->setRenderHint(QPainter::Antialiasing);
        m_discView->setMinimumSize(320, 240);
        v->addWidget(m_discView, 1);
        auto* button = new QPushButton(tr("Export Plot…"), page);
        connect(button, &QPushButton::clicked, this,
                [this] { onExportPlot(Plot::DiscAxialForce); });
        auto* row = new QHBoxLayout;
        row->addStretch(1);
        row->addWidget(button);
        v->addLayout(row);
        m_tabs->addTab(page, tr("Disc forces"));
    }
    clear();
}

ResultsPanel::~ResultsPanel() = default;

void ResultsPanel::emitDisplayOptions() {
    emit displayOptionsChanged(magnification(), ghostVisible(), colourByDisplacement());
}

double ResultsPanel::magnification() const {
    return m_scale->value();
}
bool ResultsPanel::ghostVisible() const {
    return m_ghost->isChecked();
}
bool ResultsPanel::colourByDisplacement() const {
    return m_colour->isChecked();
}

void ResultsPanel::setDisplayOptions(double scale, bool ghost, bool colourByDisplacement) {
    const QSignalBlocker b1(m_scale);
    const QSignalBlocker b2(m_ghost);
    const QSignalBlocker b3(m_colour);
    m_scale->setValue(scale);
    m_ghost->setChecked(ghost);
    m_colour->setChecked(colourByDisplacement);
    emitDisplayOptions();
}

void ResultsPanel::clear() {
    m_frames.clear();
    m_report = {};
    m_referenceForce = 0;
    m_referenceMoment = 0;
    m_frame = -1;
    m_status->setText(tr("No results: solve a load case to see the spine's response."));
    m_status->setStyleSheet({});
    {
        const QSignalBlocker b1(m_frameSlider);
        const QSignalBlocker b2(m_frameSpin);
        m_frameSlider->setRange(0, 0);
        m_frameSpin->setRange(0, 0);
    }
    m_frameSlider->setEnabled(false);
    m_frameSpin->setEnabled(false);
    m_frameInfo->clear();
    m_levelModel->clear();
    m_discModel->clear();
    m_reactionModel->clear();
    {
        const QSignalBlocker b(m_levelList);
        m_levelList->clear();
    }
    updateTranslationPlot();
    updateDiscPlot();
}

void ResultsPanel::setResults(const engine::SpineCase& c, const engine::CaseOutcome& outcome) {
    m_frames = outcome.frames;
    m_report = outcome.report;
    m_dynamic = c.analysis != engine::CaseAnalysis::Static;
    m_referenceForce = 0;
    m_referenceMoment = 0;
    for (const engine::CaseLoad& l : c.loads) {
        if (l.kind == engine::CaseLoad::Kind::Force)
            m_referenceForce = std::max(m_referenceForce, l.vector.norm());
        else if (l.kind == engine::CaseLoad::Kind::Moment)
            m_referenceMoment = std::max(m_referenceMoment, l.vector.norm());
    }

    const QLocale loc;
    if (m_report.ok()) {
        m_status->setText(tr("Converged: %1 load increments, %2 Newton iterations, final residual "
                             "%3 N.")
                              .arg(m_report.increments)
                              .arg(m_report.iterations)
                              .arg(loc.toString(m_report.residual, 'g', 3)));
        m_status->setStyleSheet(QStringLiteral("QLabel { color: #1b7f3a; font-weight: bold; }"));
    } else {
        m_status->setText(tr("Solve failed: %1 The frames up to the failure are shown.")
                              .arg(QString::fromStdString(m_report.message)));
        m_status->setStyleSheet(QStringLiteral("QLabel { color: #b3261e; font-weight: bold; }"));
    }

    const int last = std::max(0, frameCount() - 1);
    {
        const QSignalBlocker b1(m_frameSlider);
        const QSignalBlocker b2(m_frameSpin);
        m_frameSlider->setRange(0, last);
        m_frameSpin->setRange(0, last);
        m_frameSlider->setValue(last);
        m_frameSpin->setValue(last);
    }
    m_frameSlider->setEnabled(hasResults());
    m_frameSpin->setEnabled(hasResults());
    rebuildLevelList();
    m_frame = hasResults() ? last : -1;
    updateFrame();
    updateTranslationPlot();
    emit frameChanged(m_frame);
}

void ResultsPanel::rebuildLevelList() {
    const QStringList previous = plottedLevels();
    const QSignalBlocker b(m_levelList);
    m_levelList->clear();
    if (m_frames.empty())
        return;
    QStringList names;
    for (const engine::VertebraResult& v : m_frames.front().results.vertebrae)
        names << QString::fromStdString(v.name);
    QStringList wanted;
    for (const QString& n : previous.isEmpty() ? kDefaultPlotted : previous)
        if (names.contains(n))
            wanted << n;
    if (wanted.isEmpty() && !names.isEmpty())
        wanted << names.front();
    for (const QString& n : names) {
        auto* item = new QListWidgetItem(n, m_levelList);
        item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
        item->setCheckState(wanted.contains(n) ? Qt::Checked : Qt::Unchecked);
    }
}

void ResultsPanel::setPlottedLevels(const QStringList& levels) {
    {
        const QSignalBlocker b(m_levelList);
        for (int i = 0; i < m_levelList->count(); ++i) {
            QListWidgetItem* item = m_levelList->item(i);
            item->setCheckState(levels.contains(item->text()) ? Qt::Checked : Qt::Unchecked);
        }
    }
    updateTranslationPlot();
}

QStringList ResultsPanel::plottedLevels() const {
    QStringList out;
    for (int i = 0; i < m_levelList->count(); ++i)
        if (m_levelList->item(i)->checkState() == Qt::Checked)
            out << m_levelList->item(i)->text();
    return out;
}

void ResultsPanel::setPlotComponent(Component component) {
    m_component->setCurrentIndex(static_cast<int>(component));
}

ResultsPanel::Component ResultsPanel::plotComponent() const {
    return static_cast<Component>(std::clamp(m_component->currentIndex(), 0, 3));
}

QString ResultsPanel::statusText() const {
    return m_status->text();
}

void ResultsPanel::setCurrentFrame(int frame) {
    if (!hasResults())
        return;
    frame = std::clamp(frame, 0, frameCount() - 1);
    if (frame == m_frame)
        return;
    m_frame = frame;
    updateFrame();
    updateTranslationPlot();
    emit frameChanged(m_frame);
}

const engine::CaseFrame* ResultsPanel::frame(int index) const {
    if (index < 0 || index >= frameCount())
        return nullptr;
    return &m_frames[static_cast<std::size_t>(index)];
}

const engine::SpineResults* ResultsPanel::currentResults() const {
    const engine::CaseFrame* f = frame(m_frame);
    return f != nullptr ? &f->results : nullptr;
}

double ResultsPanel::appliedLoad(int index) const {
    const engine::CaseFrame* f = frame(index);
    if (f == nullptr)
        return 0.0;
    if (m_referenceForce > 0)
        return f->loadScale * m_referenceForce;
    if (m_referenceMoment > 0)
        return f->loadScale * m_referenceMoment;
    return 100.0 * f->loadScale;
}

QString ResultsPanel::appliedLoadTitle() const {
    if (m_referenceForce > 0)
        return tr("Applied force (N)");
    if (m_referenceMoment > 0)
        return tr("Applied moment (N·m)");
    return tr("Load (% of the case)");
}

void ResultsPanel::updateFrame() {
    const QSignalBlocker b1(m_frameSlider);
    const QSignalBlocker b2(m_frameSpin);
    const engine::CaseFrame* f = frame(m_frame);
    if (f == nullptr) {
        updateDiscPlot();
        return;
    }
    m_frameSlider->setValue(m_frame);
    m_frameSpin->setValue(m_frame);
    const QLocale loc;
    QString info = tr("Step %1 of %2: load scale %3 %")
                       .arg(f->step)
                       .arg(frameCount() - 1)
                       .arg(loc.toString(100.0 * f->loadScale, 'f', 0));
    if (m_referenceForce > 0)
        info += tr(", applied force %1 N").arg(loc.toString(appliedLoad(m_frame), 'f', 1));
    else if (m_referenceMoment > 0)
        info += tr(", applied moment %1 N·m").arg(loc.toString(appliedLoad(m_frame), 'f', 2));
    if (m_dynamic)
        info += tr(", time %1 s").arg(loc.toString(f->time, 'f', 4));
    m_frameInfo->setText(info);

    const engine::SpineResults& r = f->results;
    QStringList names;
    std::vector<std::vector<double>> rows;
    for (const engine::VertebraResult& v : r.vertebrae) {
        names << QString::fromStdString(v.name);
        rows.push_back({toMm(v.translation.x()), toMm(v.translation.y()), toMm(v.translation.z()),
                        toDeg(v.rotation.x()), toDeg(v.rotation.y()), toDeg(v.rotation.z()),
                        toMm(v.translation.norm())});
    }
    m_levelModel->setRows(names, rows);

    names.clear();
    rows.clear();
    for (const engine::DiscResult& d : r.discs) {
        names << QString::fromStdString(d.name);
        rows.push_back({d.axialForce, d.shearAnterior, d.shearLateral, d.flexionMoment,
                        d.lateralMoment, d.torsion});
    }
    m_discModel->setRows(names, rows);

    names.clear();
    rows.clear();
    for (const engine::ReactionResult& re : r.reactions) {
        names << QString::fromStdString(re.node);
        rows.push_back({re.force.x(), re.force.y(), re.force.z(), re.moment.x(), re.moment.y(),
                        re.moment.z()});
    }
    m_reactionModel->setRows(names, rows);
    updateDiscPlot();
}

void ResultsPanel::updateTranslationPlot() {
    QChart* chart = m_translationView->chart();
    chart->removeAllSeries();
    for (QAbstractAxis* a : chart->axes())
        chart->removeAxis(a);
    const Component comp = plotComponent();
    const QString compName = m_component->currentText();
    chart->setTitle(
        tr("Translation %1 of the chosen vertebrae versus the applied load").arg(compName));
    auto* ax = new QValueAxis;
    ax->setTitleText(hasResults() ? appliedLoadTitle() : tr("Applied force (N)"));
    ax->setLabelFormat(QStringLiteral("%.0f"));
    auto* ay = new QValueAxis;
    ay->setTitleText(tr("Translation %1 (mm)").arg(compName));
    ay->setLabelFormat(QStringLiteral("%.1f"));
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    if (!hasResults()) {
        ax->setRange(0, 1);
        ay->setRange(0, 1);
        return;
    }
    auto componentOf = [comp](const Eigen::Vector3d& t) {
        switch (comp) {
        case Component::X:
            return t.x();
        case Component::Y:
            return t.y();
        case Component::Z:
            return t.z();
        case Component::Magnitude:
            return t.norm();
        }
        return 0.0;
    };
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
    bool first = true;
    auto* current = new QScatterSeries;
    current->setName(tr("Shown step"));
    current->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    current->setMarkerSize(11);
    current->setColor(Qt::white);
    current->setBorderColor(Qt::black);
    for (const QString& level : plottedLevels()) {
        auto* s = new QLineSeries;
        s->setName(level);
        s->setPointsVisible(true);
        const std::string name = level.toStdString();
        for (int f = 0; f < frameCount(); ++f) {
            const auto& vs = m_frames[static_cast<std::size_t>(f)].results.vertebrae;
            const auto it =
                std::find_if(vs.begin(), vs.end(),
                             [&](const engine::VertebraResult& v) { return v.name == name; });
            if (it == vs.end())
                continue;
            const double x = appliedLoad(f);
            const double y = toMm(componentOf(it->translation));
            s->append(x, y);
            if (f == m_frame)
                current->append(x, y);
            if (first) {
                xlo = xhi = x;
                ylo = yhi = y;
                first = false;
            }
            xlo = std::min(xlo, x);
            xhi = std::max(xhi, x);
            ylo = std::min(ylo, y);
            yhi = std::max(yhi, y);
        }
        chart->addSeries(s);
        s->attachAxis(ax);
        s->attachAxis(ay);
    }
    chart->addSeries(current);
    current->attachAxis(ax);
    current->attachAxis(ay);
    // Axes include zero (no load, no motion) and pad only where there are data.
    const auto [x0, x1] = paddedRange(std::min(xlo, 0.0), std::max(xhi, 0.0));
    const auto [y0, y1] = paddedRange(std::min(ylo, 0.0), std::max(yhi, 0.0));
    ax->setRange(xlo < 0 ? x0 : 0.0, xhi > 0 ? x1 : 0.0);
    ay->setRange(ylo < 0 ? y0 : 0.0, yhi > 0 ? y1 : 0.0);
    if (!(ax->max() > ax->min()))
        ax->setRange(x0, x1);
    if (!(ay->max() > ay->min()))
        ay->setRange(y0, y1);
    ax->applyNiceNumbers();
    ay->applyNiceNumbers();
    chart->legend()->setAlignment(Qt::AlignRight);
}

void ResultsPanel::updateDiscPlot() {
    QChart* chart = m_discView->chart();
    chart->removeAllSeries();
    for (QAbstractAxis* a : chart->axes())
        chart->removeAxis(a);
    chart->setTitle(tr("Disc axial force (compression negative)"));
    chart->legend()->hide();
    const engine::SpineResults* r = currentResults();
    auto* ax = new QValueAxis;
    ax->setTitleText(tr("Axial force (N)"));
    ax->setLabelFormat(QStringLiteral("%.0f"));
    auto* ay = new QBarCategoryAxis;
    ay->setTitleText(tr("Disc"));
    // Seventeen discs in a docked panel: small labels, so that each keeps its name.
    QFont small = ay->labelsFont();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    ay->setLabelsFont(small);
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    if (r == nullptr || r->discs.empty()) {
        ax->setRange(-1, 1);
        return;
    }
    auto* set = new QBarSet(tr("Axial force (N)"));
    set->setColor(QColor(70, 130, 190));
    QStringList categories;
    double lo = 0, hi = 0;
    // Caudal first: the bars read from the top of the spine down, as in the view.
    for (auto it = r->discs.rbegin(); it != r->discs.rend(); ++it) {
        *set << it->axialForce;
        categories << QString::fromStdString(it->name);
        lo = std::min(lo, it->axialForce);
        hi = std::max(hi, it->axialForce);
    }
    auto* series = new QHorizontalBarSeries;
    series->append(set);
    series->setBarWidth(0.7);
    chart->addSeries(series);
    ay->append(categories);
    series->attachAxis(ay);
    series->attachAxis(ax);
    const auto [x0, x1] = paddedRange(lo, hi);
    ax->setRange(x0, x1);
    ax->applyNiceNumbers();
}

ResultsTableModel* ResultsPanel::tableModel(Table table) const {
    switch (table) {
    case Table::Levels:
        return m_levelModel;
    case Table::Discs:
        return m_discModel;
    case Table::Reactions:
        return m_reactionModel;
    }
    return nullptr;
}

QChartView* ResultsPanel::chartView(Plot plot) const {
    return plot == Plot::TranslationVersusForce ? m_translationView : m_discView;
}

namespace {

bool refuseOverwrite(const QString& path, bool overwrite, QString* error) {
    if (overwrite || !QFileInfo::exists(path))
        return false;
    if (error != nullptr)
        *error = ResultsPanel::tr("\"%1\" already exists and was not overwritten.").arg(path);
    return true;
}

bool fail(QString* error, const QString& message) {
    if (error != nullptr)
        *error = message;
    return false;
}

} // namespace

bool ResultsPanel::exportTableCsv(Table table, const QString& path, bool overwrite,
                                  QString* error) const {
    if (refuseOverwrite(path, overwrite, error))
        return false;
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return fail(error, tr("Could not write \"%1\": %2").arg(path, file.errorString()));
    QTextStream out(&file);
    out.setEncoding(QStringConverter::Utf8);
    out << tableModel(table)->toCsv();
    out.flush();
    if (out.status() != QTextStream::Ok || !file.commit())
        return fail(error, tr("Could not write \"%1\": %2").arg(path, file.errorString()));
    return true;
}

bool ResultsPanel::exportPlot(Plot plot, const QString& path, bool overwrite,
                              QString* error) const {
    if (refuseOverwrite(path, overwrite, error))
        return false;
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg"))
        return fail(error, tr("\"%1\": plots are exported as PNG (.png) or SVG (.svg).").arg(path));
    // Render the chart itself (not the widget): a plot on a hidden tab has no laid-out view, so
    // it is laid out at the export size for the moment of the export.
    QChart* chart = chartView(plot)->chart();
    QChartView* view = chartView(plot);
    const bool laidOut = view->isVisible() && view->width() >= 200 && view->height() >= 150;
    const QSizeF oldSize = chart->size();
    const QSize size = laidOut ? view->size() : QSize(kExportWidth, kExportHeight);
    if (!laidOut) {
        chart->resize(size);
        if (chart->layout() != nullptr)
            chart->layout()->activate();
    }
    const auto restore = qScopeGuard([&] {
        if (!laidOut)
            chart->resize(oldSize);
    });
    const QRectF source = chart->sceneBoundingRect();
    const QRect target(QPoint(0, 0), size);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(error, tr("Could not write \"%1\": %2").arg(path, file.errorString()));
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(size);
        svg.setViewBox(target);
        svg.setTitle(chart->title());
        svg.setDescription(tr("SpineLab results plot"));
        QPainter painter;
        if (!painter.begin(&svg))
            return fail(error, tr("Could not write \"%1\".").arg(path));
        chart->scene()->render(&painter, target, source);
        painter.end();
    } else {
        const qreal dpr = 2.0; // print-quality raster
        QImage image(size * dpr, QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(dpr);
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        chart->scene()->render(&painter, target, source);
        painter.end();
        QImageWriter writer(&file, "png");
        if (!writer.write(image))
            return fail(error, tr("Could not write \"%1\": %2").arg(path, writer.errorString()));
    }
    if (!file.commit())
        return fail(error, tr("Could not write \"%1\": %2").arg(path, file.errorString()));
    return true;
}

void ResultsPanel::onExportTable(Table table) {
    static const char* const kStem[] = {"vertebrae", "discs", "reactions"};
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Table as CSV"),
        QStringLiteral("%1.csv").arg(QLatin1String(kStem[static_cast<int>(table)])),
        tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportTableCsv(table, path, true, &error))
        QMessageBox::warning(this, tr("Export Table"), error);
}

void ResultsPanel::onExportPlot(Plot plot) {
    QString filter = tr("PNG image (*.png)");
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Plot"),
        plot == Plot::TranslationVersusForce ? QStringLiteral("translation_vs_force.png")
                                             : QStringLiteral("disc_axial_force.png"),
        tr("PNG image (*.png);;SVG drawing (*.svg)"), &filter);
    if (path.isEmpty())
        return;
    QString target = path;
    if (QFileInfo(target).suffix().isEmpty())
        target +=
            filter.contains(QLatin1String("svg")) ? QStringLiteral(".svg") : QStringLiteral(".png");
    QString error;
    if (!exportPlot(plot, target, true, &error))
        QMessageBox::warning(this, tr("Export Plot"), error);
}

} // namespace spine::widgets
