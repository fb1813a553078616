// GUI tests of the results view and panel under Xvfb: deformed spine poses, ghost,
// colour by displacement, constraint and load glyphs and dragging a force arrow in SpineView;
// tables, plots and exports of ResultsPanel against a real solve of the chapter's 40 N T1 case.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_case.h"
#include "widgets/gl_check.h"
#include "widgets/results_panel.h"
#include "widgets/results_poses.h"
#include "widgets/results_table_model.h"
#include "widgets/spine_view.h"

#include <QApplication>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHorizontalBarSeries>
#include <QImage>
#include <QLineSeries>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

using spine::widgets::ConstraintGlyph;
using spine::widgets::LoadGlyph;
using spine::widgets::ResultsPanel;
using spine::widgets::ResultsTableModel;
using spine::widgets::SpineView;

namespace {

constexpr double kMm = 1000.0;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

/// Rigid motion p -> c + t + R (p - c) as an isometry, built with Eigen's AngleAxis (independent of
/// the exp map used by the code under test).
Eigen::Isometry3d motionAbout(const Eigen::Vector3d& c, const Eigen::Vector3d& t,
                              const Eigen::Vector3d& rotationVector) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double angle = rotationVector.norm();
    if (angle > 0)
        T.linear() = Eigen::AngleAxisd(angle, rotationVector / angle).toRotationMatrix();
    T.translation() = c + t - T.linear() * c;
    return T;
}

Eigen::Isometry3d actorPose(vtkActor* actor) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    vtkMatrix4x4* m = actor->GetUserMatrix();
    if (m == nullptr)
        return X;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            X.linear()(r, c) = m->GetElement(r, c);
        X.translation()(r) = m->GetElement(r, 3) / kMm;
    }
    return X;
}

QList<QStringList> readCsv(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    QTextStream in(&f);
    QList<QStringList> rows;
    while (!in.atEnd()) {
        const QString line = in.readLine();
        if (!line.isEmpty())
            rows << line.split(QLatin1Char(','));
    }
    return rows;
}

QString screensDir() {
    QDir().mkpath(QStringLiteral(SPINELAB_SCREENS_DIR));
    return QStringLiteral(SPINELAB_SCREENS_DIR);
}

/// Count of pixels that differ from the first one (a blank image has none).
int nonBackgroundPixels(const QImage& image) {
    const QRgb bg = image.pixel(0, 0);
    int n = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            n += image.pixel(x, y) != bg ? 1 : 0;
    return n;
}

} // namespace

class ResultsGuiTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void deformedPosesPureTranslationAndRotation();
    void magnifiedPoseScalesMotion();
    void tablesEqualEngineResults();
    void solveFailureShowsEngineMessage();
    void translationPlotOnePointPerFrame();
    void discForcePlotAtCurrentFrame();
    void csvExportReadsBackAndRefusesOverwrite();
    void plotExportPngAndSvg();
    void displayOptionsSignal();
    void overlaysOffByDefault();
    void deformedViewMovesLevelsAndGhost();
    void colourByDisplacementAndScalarBar();
    void constraintAndLoadGlyphs();
    void loadArrowDragEmitsVector();
    void loadArrowClickEmitsPicked();
    void screenshots();

private:
    void showView();
    std::vector<LoadGlyph> t1Force(bool selected) const;

    spine::engine::SpineCase m_case;
    spine::engine::CaseOutcome m_outcome;
    spine::engine::SpineAnatomy m_anatomy;
    std::unique_ptr<SpineView> m_view;
    std::unique_ptr<ResultsPanel> m_panel;
    QTemporaryDir m_tmp;
};

void ResultsGuiTest::initTestCase() {
    QVERIFY2(spine::widgets::checkOpenGL().isEmpty(), qPrintable(spine::widgets::checkOpenGL()));
    QVERIFY(m_tmp.isValid());
    m_case =
        spine::engine::loadSpineCase(std::filesystem::path(SPINELAB_CASES_DIR) / "t1_40N_pa.json");
    m_outcome = spine::engine::solveSpineCase(m_case);
    QVERIFY2(m_outcome.report.ok(), m_outcome.report.message.c_str());
    QCOMPARE(static_cast<int>(m_outcome.frames.size()), m_case.loadSteps + 1);
    m_anatomy = spine::engine::buildSpine(m_case.spine);
}

void ResultsGuiTest::init() {
    m_panel = std::make_unique<ResultsPanel>();
    m_panel->resize(900, 640);
}

void ResultsGuiTest::cleanup() {
    m_view.reset();
    m_panel.reset();
}

void ResultsGuiTest::showView() {
    m_view = std::make_unique<SpineView>();
    m_view->resize(700, 900);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    QVERIFY(QTest::qWaitFor([this] { return m_view->isRenderingReady(); }, 20000));
    m_view->setSpine(m_anatomy);
    m_view->renderImage();
}

std::vector<LoadGlyph> ResultsGuiTest::t1Force(bool selected) const {
    const int t1 = m_anatomy.indexOf("T1");
    LoadGlyph g;
    g.kind = LoadGlyph::Kind::Force;
    g.level = t1;
    g.point_W = m_anatomy.vertebrae[static_cast<std::size_t>(t1)].X_WV.translation();
    g.vector = Eigen::Vector3d(40, 0, 0);
    g.selected = selected;
    return {g};
}

void ResultsGuiTest::deformedPosesPureTranslationAndRotation() {
    const int t1 = m_anatomy.indexOf("T1");
    const int l3 = m_anatomy.indexOf("L3");
    const Eigen::Isometry3d X0 = m_anatomy.vertebrae[static_cast<std::size_t>(t1)].X_WV;
    const Eigen::Isometry3d L0 = m_anatomy.vertebrae[static_cast<std::size_t>(l3)].X_WV;

    // Pure translation of T1's body centre (which sits at the origin of its frame).
    spine::engine::SpineResults r;
    spine::engine::VertebraResult v;
    v.name = "T1";
    v.translation = Eigen::Vector3d(0.012, -0.003, 0.0045);
    v.position = X0.translation() + v.translation;
    r.vertebrae.push_back(v);
    // Pure rotation of L3 about its body centre.
    spine::engine::VertebraResult w;
    w.name = "L3";
    w.position = L0.translation();
    w.rotation = Eigen::Vector3d(0.05, -0.2, 0.1);
    r.vertebrae.push_back(w);

    const auto poses = spine::widgets::deformedLevelPoses(m_anatomy, r);
    QCOMPARE(poses.size(), m_anatomy.vertebrae.size());
    const Eigen::Isometry3d& X1 = poses[static_cast<std::size_t>(t1)];
    QVERIFY((X1.linear() - X0.linear()).norm() < 1e-15);
    QVERIFY((X1.translation() - (X0.translation() + v.translation)).norm() < 1e-15);

    const Eigen::Isometry3d& L1 = poses[static_cast<std::size_t>(l3)];
    const Eigen::Isometry3d expected =
        motionAbout(L0.translation(), Eigen::Vector3d::Zero(), w.rotation) * L0;
    QVERIFY2((L1.linear() - expected.linear()).norm() < 1e-14,
             qPrintable(QString::number((L1.linear() - expected.linear()).norm())));
    QVERIFY((L1.translation() - expected.translation()).norm() < 1e-15);
    // A landmark of L3 (its spinous tip E) moves by the rotation about the body centre.
    const Eigen::Vector3d E0 = m_anatomy.vertebrae[static_cast<std::size_t>(l3)].landmarksWorld().E;
    const Eigen::Vector3d E1 = L1 * (L0.inverse() * E0);
    const Eigen::Vector3d E1expected =
        L0.translation() +
        Eigen::AngleAxisd(w.rotation.norm(), w.rotation.normalized()) * (E0 - L0.translation());
    QVERIFY((E1 - E1expected).norm() < 1e-14);

    // Levels absent from the results keep their pose exactly (cervical, lumbar ones, pelvis).
    for (const char* name : {"C1", "C7", "T2", "L5", "Pelvis"}) {
        const int i = m_anatomy.indexOf(name);
        QVERIFY(poses[static_cast<std::size_t>(i)].matrix() ==
                m_anatomy.vertebrae[static_cast<std::size_t>(i)].X_WV.matrix());
    }
}

void ResultsGuiTest::magnifiedPoseScalesMotion() {
    const Eigen::Isometry3d X0 = m_anatomy.vertebrae[5].X_WV;
    const Eigen::Vector3d theta(0.02, 0.01, -0.03);
    Eigen::Isometry3d X1 = X0;
    X1.linear() = Eigen::AngleAxisd(theta.norm(), theta.normalized()) * X0.linear();
    X1.translation() += Eigen::Vector3d(0.004, 0.001, -0.002);
    const Eigen::Isometry3d X5 = spine::widgets::magnifiedPose(X0, X1, 5.0);
    QVERIFY((X5.translation() - (X0.translation() + Eigen::Vector3d(0.02, 0.005, -0.01))).norm() <
            1e-15);
    const Eigen::Matrix3d R5 =
        Eigen::AngleAxisd(5 * theta.norm(), theta.normalized()) * X0.linear();
    QVERIFY((X5.linear() - R5).norm() < 1e-13);
    QVERIFY((spine::widgets::magnifiedPose(X0, X1, 1.0).matrix() - X1.matrix()).norm() < 1e-14);
    QVERIFY((spine::widgets::magnifiedPose(X0, X1, 0.0).matrix() - X0.matrix()).norm() < 1e-15);
}

void ResultsGuiTest::tablesEqualEngineResults() {
    QSignalSpy frames(m_panel.get(), &ResultsPanel::frameChanged);
    m_panel->setResults(m_case, m_outcome);
    QCOMPARE(m_panel->frameCount(), static_cast<int>(m_outcome.frames.size()));
    QCOMPARE(m_panel->currentFrame(), m_panel->frameCount() - 1);
    QVERIFY(m_panel->statusText().contains(QStringLiteral("Converged")));

    for (const int f : {m_panel->frameCount() - 1, 3}) {
        m_panel->setCurrentFrame(f);
        QCOMPARE(frames.last().at(0).toInt(), f);
        const auto& res = m_outcome.frames[static_cast<std::size_t>(f)].results;
        ResultsTableModel* levels = m_panel->tableModel(ResultsPanel::Table::Levels);
        QCOMPARE(levels->rowCount(), static_cast<int>(res.vertebrae.size()));
        QVERIFY(levels->columnTitle(0).contains(QStringLiteral("(mm)")));
        QVERIFY(levels->columnTitle(3).contains(QStringLiteral("(°)")));
        for (int r = 0; r < levels->rowCount(); ++r) {
            const auto& v = res.vertebrae[static_cast<std::size_t>(r)];
            QCOMPARE(levels->rowName(r), QString::fromStdString(v.name));
            QCOMPARE(levels->data(levels->index(r, 0), Qt::DisplayRole).toString(),
                     QString::fromStdString(v.name));
            for (int k = 0; k < 3; ++k) {
                QVERIFY(std::abs(levels->value(r, k) - v.translation(k) * kMm) < 1e-9);
                QVERIFY(std::abs(levels->value(r, 3 + k) - v.rotation(k) * kDegPerRad) < 1e-9);
                QVERIFY(
                    std::abs(levels->data(levels->index(r, 1 + k), ResultsTableModel::kValueRole)
                                 .toDouble() -
                             v.translation(k) * kMm) < 1e-9);
            }
            QVERIFY(std::abs(levels->value(r, 6) - v.translation.norm() * kMm) < 1e-9);
        }
        ResultsTableModel* discs = m_panel->tableModel(ResultsPanel::Table::Discs);
        QCOMPARE(discs->rowCount(), static_cast<int>(res.discs.size()));
        for (int r = 0; r < discs->rowCount(); ++r) {
            const auto& d = res.discs[static_cast<std::size_t>(r)];
            QCOMPARE(discs->rowName(r), QString::fromStdString(d.name));
            const double expected[6] = {d.axialForce,    d.shearAnterior, d.shearLateral,
                                        d.flexionMoment, d.lateralMoment, d.torsion};
            for (int k = 0; k < 6; ++k)
                QVERIFY(std::abs(discs->value(r, k) - expected[k]) < 1e-9);
        }
        ResultsTableModel* reactions = m_panel->tableModel(ResultsPanel::Table::Reactions);
        QCOMPARE(reactions->rowCount(), static_cast<int>(res.reactions.size()));
        for (int r = 0; r < reactions->rowCount(); ++r) {
            const auto& re = res.reactions[static_cast<std::size_t>(r)];
            QCOMPARE(reactions->rowName(r), QString::fromStdString(re.node));
            for (int k = 0; k < 3; ++k) {
                QVERIFY(std::abs(reactions->value(r, k) - re.force(k)) < 1e-9);
                QVERIFY(std::abs(reactions->value(r, 3 + k) - re.moment(k)) < 1e-9);
            }
        }
    }
    // Sanity against the physics: at full load the pelvis reaction balances the 40 N push on T1
    // (static equilibrium; no gravity in this case).
    m_panel->setCurrentFrame(m_panel->frameCount() - 1);
    ResultsTableModel* reactions = m_panel->tableModel(ResultsPanel::Table::Reactions);
    QCOMPARE(reactions->rowCount(), 1);
    QCOMPARE(reactions->rowName(0), QStringLiteral("Pelvis"));
    QVERIFY(std::abs(reactions->value(0, 0) + 40.0) < 1e-3);

    m_panel->clear();
    QVERIFY(!m_panel->hasResults());
    QCOMPARE(m_panel->tableModel(ResultsPanel::Table::Levels)->rowCount(), 0);
}

void ResultsGuiTest::solveFailureShowsEngineMessage() {
    spine::engine::CaseOutcome failed = m_outcome;
    failed.frames.resize(4);
    failed.report.status = spine::engine::FeStatus::NotConverged;
    failed.report.message = "Newton did not converge in 30 iterations at load scale 0.35";
    m_panel->setResults(m_case, failed);
    QVERIFY(m_panel->statusText().contains(QStringLiteral("failed")));
    QVERIFY(m_panel->statusText().contains(QString::fromStdString(failed.report.message)));
    QCOMPARE(m_panel->frameCount(), 4);
    QCOMPARE(m_panel->currentFrame(), 3);
}

void ResultsGuiTest::translationPlotOnePointPerFrame() {
    m_panel->setResults(m_case, m_outcome);
    // Default vertebrae: T1, T6, T12, L3 (all in the T1-pelvis model).
    QCOMPARE(m_panel->plottedLevels(), (QStringList{QStringLiteral("T1"), QStringLiteral("T6"),
                                                    QStringLiteral("T12"), QStringLiteral("L3")}));
    QCOMPARE(m_panel->referenceForce(), 40.0);
    for (const auto comp : {ResultsPanel::Component::X, ResultsPanel::Component::Y,
                            ResultsPanel::Component::Magnitude}) {
        m_panel->setPlotComponent(comp);
        QChart* chart = m_panel->chartView(ResultsPanel::Plot::TranslationVersusForce)->chart();
        int lines = 0;
        for (QAbstractSeries* s : chart->series()) {
            auto* line = qobject_cast<QLineSeries*>(s);
            if (line == nullptr || s->type() != QAbstractSeries::SeriesTypeLine)
                continue;
            ++lines;
            QVERIFY(m_panel->plottedLevels().contains(line->name()));
            QCOMPARE(line->count(), static_cast<int>(m_outcome.frames.size()));
            for (int f = 0; f < line->count(); ++f) {
                const auto& frame = m_outcome.frames[static_cast<std::size_t>(f)];
                const auto& vs = frame.results.vertebrae;
                const auto it = std::find_if(vs.begin(), vs.end(), [&](const auto& v) {
                    return QString::fromStdString(v.name) == line->name();
                });
                QVERIFY(it != vs.end());
                const Eigen::Vector3d t = it->translation * kMm;
                const double y = comp == ResultsPanel::Component::X   ? t.x()
                                 : comp == ResultsPanel::Component::Y ? t.y()
                                                                      : t.norm();
                QVERIFY(std::abs(line->at(f).x() - frame.loadScale * 40.0) < 1e-9);
                QVERIFY(std::abs(line->at(f).y() - y) < 1e-9);
            }
        }
        QCOMPARE(lines, 4);
    }
    // T1 moves forward under the forward push, more at each load step (the chapter's Fig. 26).
    m_panel->setPlotComponent(ResultsPanel::Component::X);
    m_panel->setPlottedLevels({QStringLiteral("T1")});
    QChart* chart = m_panel->chartView(ResultsPanel::Plot::TranslationVersusForce)->chart();
    QLineSeries* t1 = nullptr;
    for (QAbstractSeries* s : chart->series())
        if (s->type() == QAbstractSeries::SeriesTypeLine && s->name() == QStringLiteral("T1"))
            t1 = qobject_cast<QLineSeries*>(s);
    QVERIFY(t1 != nullptr);
    for (int f = 1; f < t1->count(); ++f)
        QVERIFY(t1->at(f).y() > t1->at(f - 1).y());
}

void ResultsGuiTest::discForcePlotAtCurrentFrame() {
    m_panel->setResults(m_case, m_outcome);
    for (const int f : {m_panel->frameCount() - 1, 5}) {
        m_panel->setCurrentFrame(f);
        QChart* chart = m_panel->chartView(ResultsPanel::Plot::DiscAxialForce)->chart();
        QCOMPARE(chart->series().size(), 1);
        auto* bars = qobject_cast<QHorizontalBarSeries*>(chart->series().front());
        QVERIFY(bars != nullptr);
        QCOMPARE(bars->count(), 1);
        const QBarSet* set = bars->barSets().front();
        const auto& discs = m_outcome.frames[static_cast<std::size_t>(f)].results.discs;
        QCOMPARE(set->count(), static_cast<int>(discs.size()));
        // Caudal disc first (bottom of the chart), cranial last (top).
        for (int i = 0; i < set->count(); ++i)
            QCOMPARE(set->at(i), discs[discs.size() - 1 - static_cast<std::size_t>(i)].axialForce);
    }
}

void ResultsGuiTest::csvExportReadsBackAndRefusesOverwrite() {
    m_panel->setResults(m_case, m_outcome);
    m_panel->setCurrentFrame(7);
    for (const auto table : {ResultsPanel::Table::Levels, ResultsPanel::Table::Discs,
                             ResultsPanel::Table::Reactions}) {
        const QString path =
            m_tmp.filePath(QStringLiteral("table%1.csv").arg(static_cast<int>(table)));
        QString error;
        QVERIFY2(m_panel->exportTableCsv(table, path, false, &error), qPrintable(error));
        const ResultsTableModel* model = m_panel->tableModel(table);
        const QList<QStringList> rows = readCsv(path);
        QCOMPARE(rows.size(), model->rowCount() + 1);
        QCOMPARE(rows[0].size(), model->valueColumnCount() + 1);
        QCOMPARE(rows[0][0], model->rowTitle());
        for (int c = 0; c < model->valueColumnCount(); ++c) {
            QCOMPARE(rows[0][c + 1], model->columnTitle(c));
            QVERIFY(rows[0][c + 1].contains(QLatin1Char('(')));
        }
        for (int r = 0; r < model->rowCount(); ++r) {
            QCOMPARE(rows[r + 1][0], model->rowName(r));
            for (int c = 0; c < model->valueColumnCount(); ++c) {
                bool ok = false;
                const double v = rows[r + 1][c + 1].toDouble(&ok);
                QVERIFY(ok);
                QVERIFY(std::abs(v - model->value(r, c)) <= 1e-9 * std::max(1.0, std::abs(v)));
            }
        }
        // A second export to the same path is refused and leaves the file as it was.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        m_panel->setCurrentFrame(2);
        error.clear();
        QVERIFY(!m_panel->exportTableCsv(table, path, false, &error));
        QVERIFY(error.contains(QStringLiteral("already exists")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        f.close();
        // With overwrite it is replaced (frame 2 differs from frame 7).
        QVERIFY(m_panel->exportTableCsv(table, path, true, &error));
        QVERIFY(f.open(QIODevice::ReadOnly));
        if (table != ResultsPanel::Table::Reactions || model->rowCount() > 0)
            QVERIFY(f.readAll() != before);
        f.close();
        m_panel->setCurrentFrame(7);
    }
    QString error;
    QVERIFY(!m_panel->exportTableCsv(ResultsPanel::Table::Levels,
                                     QStringLiteral("/nonexistent-dir/levels.csv"), false, &error));
    QVERIFY(error.contains(QStringLiteral("/nonexistent-dir/levels.csv")));
}

void ResultsGuiTest::plotExportPngAndSvg() {
    m_panel->setResults(m_case, m_outcome);
    m_panel->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
    for (const auto plot :
         {ResultsPanel::Plot::TranslationVersusForce, ResultsPanel::Plot::DiscAxialForce}) {
        const QString png =
            m_tmp.filePath(QStringLiteral("plot%1.png").arg(static_cast<int>(plot)));
        const QString svg =
            m_tmp.filePath(QStringLiteral("plot%1.svg").arg(static_cast<int>(plot)));
        QString error;
        QVERIFY2(m_panel->exportPlot(plot, png, false, &error), qPrintable(error));
        QVERIFY2(m_panel->exportPlot(plot, svg, false, &error), qPrintable(error));
        const QImage image(png);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() >= 300 && image.height() >= 200);
        QVERIFY(nonBackgroundPixels(image) > 500);
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QVERIFY(renderer.defaultSize().width() >= 300);
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("<svg"));
        // The plot's text is in the drawing (axis title).
        QVERIFY(text.contains(plot == ResultsPanel::Plot::TranslationVersusForce
                                  ? QByteArray("Applied force (N)")
                                  : QByteArray("Axial force (N)")));
        QVERIFY(!m_panel->exportPlot(plot, png, false, &error));
        QVERIFY(error.contains(QStringLiteral("already exists")));
        QVERIFY(
            !m_panel->exportPlot(plot, m_tmp.filePath(QStringLiteral("plot.bmp")), false, &error));
    }
}

void ResultsGuiTest::displayOptionsSignal() {
    m_panel->setResults(m_case, m_outcome);
    QCOMPARE(m_panel->magnification(), 1.0);
    QSignalSpy spy(m_panel.get(), &ResultsPanel::displayOptionsChanged);
    m_panel->setDisplayOptions(10.0, false, true);
    QCOMPARE(spy.size(), 1);
    QCOMPARE(spy.last().at(0).toDouble(), 10.0);
    QCOMPARE(spy.last().at(1).toBool(), false);
    QCOMPARE(spy.last().at(2).toBool(), true);
    QCOMPARE(m_panel->magnification(), 10.0);
    QVERIFY(!m_panel->ghostVisible());
    QVERIFY(m_panel->colourByDisplacement());
}

void ResultsGuiTest::overlaysOffByDefault() {
    showView();
    QVERIFY(!m_view->isDeformed());
    QVERIFY(m_view->ghostActors().empty());
    QVERIFY(!m_view->scalarBar()->GetVisibility());
    QVERIFY(m_view->constraintGlyphs().empty());
    QVERIFY(m_view->loadGlyphs().empty());
    // Each level is drawn at its anatomy pose.
    for (int i = 0; i < static_cast<int>(m_anatomy.vertebrae.size()); ++i)
        QVERIFY((actorPose(m_view->levelActor(i)).matrix() -
                 m_anatomy.vertebrae[static_cast<std::size_t>(i)].X_WV.matrix())
                    .norm() < 1e-12);
}

void ResultsGuiTest::deformedViewMovesLevelsAndGhost() {
    showView();
    const auto& res = m_outcome.frames.back().results;
    const int t1 = m_anatomy.indexOf("T1");
    const int t2 = m_anatomy.indexOf("T2");
    const int c7 = m_anatomy.indexOf("C7");
    const auto vt1 = std::find_if(res.vertebrae.begin(), res.vertebrae.end(),
                                  [](const auto& v) { return v.name == "T1"; });
    QVERIFY(vt1 != res.vertebrae.end());
    const Eigen::Isometry3d X0 = m_anatomy.vertebrae[static_cast<std::size_t>(t1)].X_WV;
    // The T1 node is the body centre: the frame origin.
    QVERIFY((vt1->position - vt1->translation - X0.translation()).norm() < 1e-9);

    // Disc T1-T2 before the deformation.
    int discT1T2 = -1;
    for (int i = 0; i < static_cast<int>(m_anatomy.discs.size()); ++i)
        if (m_anatomy.discs[static_cast<std::size_t>(i)].upper == t1)
            discT1T2 = i;
    QVERIFY(discT1T2 >= 0);
    auto discCentroid = [this, discT1T2] {
        vtkPolyData* poly =
            vtkPolyData::SafeDownCast(m_view->discActor(discT1T2)->GetMapper()->GetInput());
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k) {
            double p[3];
            poly->GetPoint(k, p);
            c += Eigen::Vector3d(p[0], p[1], p[2]);
        }
        return Eigen::Vector3d(c / static_cast<double>(poly->GetNumberOfPoints()) / kMm);
    };
    const Eigen::Vector3d disc0 = discCentroid();

    const double scale = 5.0;
    m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, res), scale, true);
    m_view->renderImage();
    QVERIFY(m_view->isDeformed());
    const Eigen::Isometry3d shown = actorPose(m_view->levelActor(t1));
    const Eigen::Vector3d expectedOrigin = X0.translation() + scale * vt1->translation;
    QVERIFY2((shown.translation() - expectedOrigin).norm() < 1e-9,
             qPrintable(QStringLiteral("T1 at %1 mm from the expected position")
                            .arg((shown.translation() - expectedOrigin).norm() * kMm)));
    const Eigen::Matrix3d expectedR =
        Eigen::AngleAxisd(scale * vt1->rotation.norm(), vt1->rotation.normalized()) * X0.linear();
    QVERIFY((shown.linear() - expectedR).norm() < 1e-9);
    // T1 moved forward by about 5 x its translation; C7 (not in the model) stays.
    QVERIFY(shown.translation().x() - X0.translation().x() > 4.9 * vt1->translation.x());
    QVERIFY((actorPose(m_view->levelActor(c7)).matrix() -
             m_anatomy.vertebrae[static_cast<std::size_t>(c7)].X_WV.matrix())
                .norm() < 1e-12);
    // The T1-T2 disc moved between T2's and T1's (magnified) displacement.
    const auto vt2 = std::find_if(res.vertebrae.begin(), res.vertebrae.end(),
                                  [](const auto& v) { return v.name == "T2"; });
    const double dDisc = discCentroid().x() - disc0.x();
    QVERIFY(dDisc > scale * vt2->translation.x() * 0.9);
    QVERIFY(dDisc < scale * vt1->translation.x() * 1.1);
    (void)t2;

    // Ghost: a translucent actor at the initial pose of each level that moved (T1 among them),
    // none for the fixed pelvis (it would sit exactly on the pelvis).
    const auto ghosts = m_view->ghostActors();
    QVERIFY(!ghosts.empty());
    auto ghostAt = [&ghosts](const Eigen::Isometry3d& X) {
        return std::any_of(ghosts.begin(), ghosts.end(), [&X](vtkActor* a) {
            return a->GetUserMatrix() != nullptr &&
                   (actorPose(a).matrix() - X.matrix()).norm() < 1e-12;
        });
    };
    QVERIFY(ghostAt(X0));
    QVERIFY(
        !ghostAt(m_anatomy.vertebrae[static_cast<std::size_t>(m_anatomy.indexOf("Pelvis"))].X_WV));
    for (vtkActor* g : ghosts)
        QVERIFY(g->GetProperty()->GetOpacity() < 0.5);
    m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, res), scale, false);
    QVERIFY(m_view->ghostActors().empty());
    QVERIFY((actorPose(m_view->levelActor(t1)).translation() - expectedOrigin).norm() < 1e-9);
    // Levels outside the model (above T1) are faded and the C7-T1 disc is hidden while
    // deformed.
    const auto inModel = spine::widgets::levelsInResults(m_anatomy, res);
    QVERIFY(!inModel[static_cast<std::size_t>(c7)]);
    QVERIFY(inModel[static_cast<std::size_t>(t1)]);
    int discC7T1 = -1;
    for (int i = 0; i < static_cast<int>(m_anatomy.discs.size()); ++i)
        if (m_anatomy.discs[static_cast<std::size_t>(i)].lower == t1)
            discC7T1 = i;
    QVERIFY(discC7T1 >= 0);
    m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, res), scale, true,
                             inModel);
    QVERIFY(m_view->levelActor(c7)->GetProperty()->GetOpacity() < 1.0);
    QCOMPARE(m_view->levelActor(t1)->GetProperty()->GetOpacity(), 1.0);
    QVERIFY(!m_view->discActor(discC7T1)->GetVisibility());
    QVERIFY(m_view->discActor(discT1T2)->GetVisibility());
    // Back to the undeformed spine.
    m_view->setDeformedPoses({}, 1.0, true);
    QCOMPARE(m_view->levelActor(c7)->GetProperty()->GetOpacity(), 1.0);
    QVERIFY(m_view->discActor(discC7T1)->GetVisibility());
    QVERIFY(!m_view->isDeformed());
    QVERIFY(m_view->ghostActors().empty());
    QVERIFY((actorPose(m_view->levelActor(t1)).matrix() - X0.matrix()).norm() < 1e-12);
    QVERIFY((discCentroid() - disc0).norm() < 1e-12);
}

void ResultsGuiTest::colourByDisplacementAndScalarBar() {
    showView();
    const auto& res = m_outcome.frames.back().results;
    const auto disp = spine::widgets::levelDisplacements(m_anatomy, res);
    QCOMPARE(disp.size(), m_anatomy.vertebrae.size());
    const int t1 = m_anatomy.indexOf("T1");
    const int pelvis = m_anatomy.indexOf("Pelvis");
    const auto vt1 = std::find_if(res.vertebrae.begin(), res.vertebrae.end(),
                                  [](const auto& v) { return v.name == "T1"; });
    QCOMPARE(disp[static_cast<std::size_t>(t1)], vt1->translation.norm());
    QCOMPARE(disp[static_cast<std::size_t>(m_anatomy.indexOf("C3"))], 0.0);
    const QColor boneT1 = SpineView::actorColor(m_view->levelActor(t1));
    m_view->setColourByDisplacement(disp);
    QVERIFY(m_view->scalarBar()->GetVisibility());
    // T1 moves most: the top of the colour map (red); the fixed pelvis the bottom (blue).
    const QColor c1 = SpineView::actorColor(m_view->levelActor(t1));
    const QColor cp = SpineView::actorColor(m_view->levelActor(pelvis));
    QVERIFY(c1 != boneT1);
    QVERIFY2(c1.red() > 200 && c1.blue() < 80, qPrintable(c1.name()));
    QVERIFY2(cp.blue() > 200 && cp.red() < 80, qPrintable(cp.name()));
    QCOMPARE(c1, m_view->displacementColor(disp[static_cast<std::size_t>(t1)]));
    // Levels outside the model (C1-C7 here) have no computed displacement: bone colour while the
    // deformed spine is shown.
    const int c7 = m_anatomy.indexOf("C7");
    QCOMPARE(SpineView::actorColor(m_view->levelActor(c7)),
             m_view->displacementColor(0.0)); // not yet told which levels are in the model
    m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, res), 1.0, false,
                             spine::widgets::levelsInResults(m_anatomy, res));
    QCOMPARE(SpineView::actorColor(m_view->levelActor(c7)),
             SpineView::regionColor(spine::engine::Region::Cervical));
    QCOMPARE(SpineView::actorColor(m_view->levelActor(t1)), c1);
    m_view->setDeformedPoses({}, 1.0, false);
    m_view->setColourByDisplacement({});
    QVERIFY(!m_view->scalarBar()->GetVisibility());
    QCOMPARE(SpineView::actorColor(m_view->levelActor(t1)), boneT1);
}

void ResultsGuiTest::constraintAndLoadGlyphs() {
    showView();
    const int pelvis = m_anatomy.indexOf("Pelvis");
    const int t1 = m_anatomy.indexOf("T1");
    ConstraintGlyph fixedPelvis{pelvis, {true, true, true, true, true, true}};
    ConstraintGlyph horizontalT1{t1, {true, false, true, false, false, false}};
    ConstraintGlyph rotationOnly{m_anatomy.indexOf("L3"),
                                 {false, false, false, false, true, false}};
    m_view->setConstraintGlyphs({fixedPelvis, horizontalT1, rotationOnly});
    QVERIFY(!m_view->constraintGlyphActors(0).empty());
    // T1 horizontal: something drawn for X and for Z, behind the posterior elements and on the
    // right side.
    const auto t1Actors = m_view->constraintGlyphActors(1);
    QVERIFY(t1Actors.size() >= 2);
    bool posterior = false;
    bool right = false;
    const double* t1b = m_view->levelActor(t1)->GetBounds();
    for (vtkActor* a : t1Actors) {
        const double* b = a->GetBounds();
        posterior = posterior || b[1] < t1b[0];
        right = right || b[4] > t1b[5];
    }
    QVERIFY(posterior && right);
    QCOMPARE(m_view->constraintGlyphActors(2).size(), std::size_t{1}); // one ring
    // The fixed pelvis's ground plate lies below the pelvis.
    const double* pb = m_view->levelActor(pelvis)->GetBounds();
    for (vtkActor* a : m_view->constraintGlyphActors(0))
        QVERIFY(a->GetBounds()[3] <= pb[2] + 1e-6);

    // A 40 N force: an arrow 40 mm long (1 mm/N) ending at the point, and a label.
    m_view->setLoadGlyphs(t1Force(false));
    const auto props = m_view->loadGlyphProps(0);
    QVERIFY(m_view->glyphRenderer()->HasViewProp(props.front()));
    QVERIFY(props.size() >= 2);
    auto* arrow = vtkActor::SafeDownCast(props.front());
    QVERIFY(arrow != nullptr);
    const double* ab = arrow->GetBounds();
    const Eigen::Vector3d p = m_view->loadGlyphs().front().point_W * kMm;
    QVERIFY(std::abs(ab[1] - p.x()) < 1e-3);
    QVERIFY2(std::abs((ab[1] - ab[0]) - 40.0) < 1e-3, qPrintable(QString::number(ab[1] - ab[0])));
    QCOMPARE(m_view->forceArrowLengthMm(40.0), 40.0);
    QCOMPARE(m_view->forceArrowLengthMm(1.0), SpineView::kMinArrowMm);
    QCOMPARE(m_view->forceArrowLengthMm(5000.0), SpineView::kMaxArrowMm);
    // A moment glyph: curved arrow and axis.
    LoadGlyph moment;
    moment.kind = LoadGlyph::Kind::Moment;
    moment.level = t1;
    moment.point_W = m_view->loadGlyphs().front().point_W;
    moment.vector = Eigen::Vector3d(0, 0, 5);
    auto glyphs = t1Force(false);
    glyphs.push_back(moment);
    m_view->setLoadGlyphs(glyphs);
    QVERIFY(m_view->loadGlyphProps(1).size() >= 3);
    // Clearing removes them from the renderer.
    vtkProp* old = m_view->loadGlyphProps(1).front();
    m_view->setLoadGlyphs({});
    QVERIFY(m_view->loadGlyphProps(0).empty());
    QVERIFY(m_view->glyphRenderer()->GetLayer() == 1);
    QVERIFY(!m_view->glyphRenderer()->HasViewProp(old));
    m_view->setConstraintGlyphs({});
    QVERIFY(m_view->constraintGlyphActors(0).empty());
}

void ResultsGuiTest::loadArrowDragEmitsVector() {
    showView();
    m_view->setStandardView(spine::widgets::StandardView::Left); // X anterior to screen-left
    m_view->setLoadGlyphs(t1Force(true));
    m_view->renderImage();
    vtkCamera* cam = m_view->renderer()->GetActiveCamera();
    double camBefore[3];
    cam->GetPosition(camBefore);

    const std::optional<Eigen::Vector3d> tail = m_view->forceTail_W(0);
    QVERIFY(tail.has_value());
    const Eigen::Vector3d point = m_view->loadGlyphs().front().point_W;
    QVERIFY((*tail - (point - Eigen::Vector3d(0.040, 0, 0))).norm() < 1e-12);
    const QPoint start = m_view->projectToWidget(*tail).toPoint();
    QSignalSpy spy(m_view.get(), &SpineView::loadGlyphDragged);
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, start);
    const QPoint end = start + QPoint(0, -60); // the tail up the screen
    QTest::mouseMove(m_view.get(), start + QPoint(0, -30));
    QTest::mouseMove(m_view.get(), end);
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, end);
    QVERIFY(spy.size() >= 2);
    QCOMPARE(spy.last().at(0).toInt(), 0);
    QCOMPARE(spy.last().at(2).toBool(), true);
    QCOMPARE(spy.at(0).at(2).toBool(), false);
    const auto v = spy.last().at(1).value<Eigen::Vector3d>();
    // The tail went up (superior, +Y): the force now points down and still forward, in the
    // view plane (no Z change in a lateral view).
    QVERIFY2(v.y() < -5.0, qPrintable(QString::number(v.y())));
    QVERIFY(std::abs(v.x() - 40.0) < 1.0);
    QVERIFY(std::abs(v.z()) < 1e-6);
    QVERIFY((m_view->loadGlyphs().front().vector - v).norm() < 1e-12);
    // Same scale as drawn: the new tail is under the mouse.
    const QPointF tailNow = m_view->projectToWidget(*m_view->forceTail_W(0));
    QVERIFY2(QLineF(tailNow, QPointF(end)).length() < 1.5,
             qPrintable(QStringLiteral("%1,%2").arg(tailNow.x()).arg(tailNow.y())));
    // The camera did not rotate.
    double camAfter[3];
    cam->GetPosition(camAfter);
    for (int k = 0; k < 3; ++k)
        QCOMPARE(camAfter[k], camBefore[k]);

    // Dragging elsewhere (not on the handle) rotates the camera and emits nothing.
    spy.clear();
    const QPoint far(30, 30);
    QTest::mousePress(m_view.get(), Qt::LeftButton, Qt::NoModifier, far);
    QTest::mouseMove(m_view.get(), far + QPoint(40, 10));
    QTest::mouseMove(m_view.get(), far + QPoint(80, 20));
    QTest::mouseRelease(m_view.get(), Qt::LeftButton, Qt::NoModifier, far + QPoint(80, 20));
    QCOMPARE(spy.size(), 0);
    cam->GetPosition(camAfter);
    QVERIFY(std::abs(camAfter[0] - camBefore[0]) + std::abs(camAfter[2] - camBefore[2]) > 1.0);
}

void ResultsGuiTest::loadArrowClickEmitsPicked() {
    showView();
    m_view->setStandardView(spine::widgets::StandardView::Left);
    m_view->setLoadGlyphs(t1Force(false));
    m_view->renderImage();
    const Eigen::Vector3d point = m_view->loadGlyphs().front().point_W;
    // Middle of the shaft, 20 mm behind the application point.
    const QPoint mid = m_view->projectToWidget(point - Eigen::Vector3d(0.020, 0, 0)).toPoint();
    QSignalSpy picked(m_view.get(), &SpineView::loadGlyphPicked);
    QSignalSpy levels(m_view.get(), &SpineView::picked);
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::NoModifier, mid);
    QCOMPARE(picked.size(), 1);
    QCOMPARE(picked.front().at(0).toInt(), 0);
    QCOMPARE(levels.size(), 0);
    // A click on the vertebra body still picks the level.
    const int l3 = m_anatomy.indexOf("L3");
    const QPoint body =
        m_view
            ->projectToWidget(m_anatomy.vertebrae[static_cast<std::size_t>(l3)].X_WV.translation())
            .toPoint();
    QTest::mouseClick(m_view.get(), Qt::LeftButton, Qt::NoModifier, body);
    QCOMPARE(picked.size(), 1);
    QCOMPARE(levels.size(), 1);
}

void ResultsGuiTest::screenshots() {
    const QString dir = screensDir();
    showView();
    const int t1 = m_anatomy.indexOf("T1");
    const int pelvis = m_anatomy.indexOf("Pelvis");
    m_view->setConstraintGlyphs({{pelvis, {true, true, true, true, true, true}},
                                 {t1, {true, false, true, false, false, false}}});
    auto loads = t1Force(true);
    LoadGlyph moment;
    moment.kind = LoadGlyph::Kind::Moment;
    moment.level = m_anatomy.indexOf("L1");
    moment.point_W = m_anatomy.vertebrae[static_cast<std::size_t>(moment.level)].X_WV.translation();
    moment.vector = Eigen::Vector3d(0, 0, 5);
    loads.push_back(moment);
    m_view->setLoadGlyphs(loads);
    for (const auto view :
         {spine::widgets::StandardView::Left, spine::widgets::StandardView::Anterior}) {
        m_view->setStandardView(view);
        const QString path =
            dir + QStringLiteral("/view_glyphs_%1.png").arg(spine::widgets::standardViewName(view));
        QString error;
        QVERIFY2(m_view->saveScreenshot(path, &error), qPrintable(error));
    }
    const auto& res = m_outcome.frames.back().results;
    m_view->setLoadGlyphs(t1Force(false));
    m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, res), 1.0, true,
                             spine::widgets::levelsInResults(m_anatomy, res));
    m_view->setStandardView(spine::widgets::StandardView::Left);
    QVERIFY(m_view->saveScreenshot(dir + QStringLiteral("/view_deformed_ghost_left.png")));
    m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, res), 3.0, true,
                             spine::widgets::levelsInResults(m_anatomy, res));
    QVERIFY(m_view->saveScreenshot(dir + QStringLiteral("/view_deformed_ghost_x3_left.png")));
    m_view->setColourByDisplacement(spine::widgets::levelDisplacements(m_anatomy, res));
    QVERIFY(m_view->saveScreenshot(dir + QStringLiteral("/view_deformed_colour_left.png")));

    // The chapter's prone case (section 7.2): pelvis fixed, T1 held horizontally, 40 N press on the
    // spinous process of T12, solved, deformed with the ghost (left view).
    {
        const auto prone = spine::engine::loadSpineCase(std::filesystem::path(SPINELAB_CASES_DIR) /
                                                        "prone_t12_press.json");
        const auto outcome = spine::engine::solveSpineCase(prone);
        QVERIFY2(outcome.report.ok(), outcome.report.message.c_str());
        const int t12 = m_anatomy.indexOf("T12");
        LoadGlyph press;
        press.level = t12;
        press.point_W = m_anatomy.vertebrae[static_cast<std::size_t>(t12)].landmarksWorld().E;
        press.vector = Eigen::Vector3d(40, 0, 0);
        m_view->setColourByDisplacement({});
        m_view->setDeformedPoses({}, 1.0, false);
        m_view->setLoadGlyphs({press});
        QVERIFY(m_view->saveScreenshot(dir + QStringLiteral("/view_prone_glyphs_left.png")));
        const auto& r = outcome.frames.back().results;
        m_view->setDeformedPoses(spine::widgets::deformedLevelPoses(m_anatomy, r), 1.0, true,
                                 spine::widgets::levelsInResults(m_anatomy, r));
        QVERIFY(m_view->saveScreenshot(dir + QStringLiteral("/view_prone_deformed_left.png")));
    }

    m_panel->setResults(m_case, m_outcome);
    m_panel->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
    for (int tab = 0; tab < m_panel->tabs()->count(); ++tab) {
        m_panel->tabs()->setCurrentIndex(tab);
        QTest::qWait(150);
        const QImage shot = m_panel->grab().toImage();
        QVERIFY(nonBackgroundPixels(shot) > 100);
        QVERIFY(shot.save(dir + QStringLiteral("/results_panel_tab%1.png").arg(tab)));
    }
}

int main(int argc, char** argv) {
    spine::widgets::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    ResultsGuiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_results_gui.moc"
