// MainWindow: the results of the last solve (results panel, deformed spine over its ghost, colour
// by displacement) and the active load case drawn in the 3D view (constraints, loads, dragging a
// force arrow).
#include "app/main_window.h"
#include "app/spine_document.h"
#include "widgets/case_panel.h"
#include "widgets/results_panel.h"
#include "widgets/results_poses.h"

#include <QDockWidget>
#include <QItemSelectionModel>
#include <QStatusBar>
#include <QTableView>

#include <algorithm>
#include <cmath>

namespace spine::app {

void MainWindow::createResultsTools() {
    m_resultsPanel = new widgets::ResultsPanel(this);
    m_resultsPanel->setObjectName(QStringLiteral("resultsPanel"));
    m_resultsDock = new QDockWidget(tr("Results"), this);
    m_resultsDock->setObjectName(QStringLiteral("resultsDock"));
    m_resultsDock->setWidget(m_resultsPanel);
    addDockWidget(Qt::BottomDockWidgetArea, m_resultsDock);
    tabifyDockWidget(m_dimensionDock, m_resultsDock);
    m_resultsDock->hide(); // shown by the first solve

    auto redraw = [this] {
        if (!m_lastOutcome || m_lastOutcome->frames.empty())
            return;
        const int f =
            std::clamp(m_resultsFrame, 0, static_cast<int>(m_lastOutcome->frames.size()) - 1);
        const engine::SpineResults& r = m_lastOutcome->frames[static_cast<std::size_t>(f)].results;
        m_view->setDeformedPoses(widgets::deformedLevelPoses(m_document->anatomy(), r),
                                 m_resultsScale, m_resultsGhost,
                                 widgets::levelsInResults(m_document->anatomy(), r));
        m_view->setColourByDisplacement(m_resultsColour
                                            ? widgets::levelDisplacements(m_document->anatomy(), r)
                                            : std::vector<double>{});
    };
    connect(m_resultsPanel, &widgets::ResultsPanel::frameChanged, this, [this, redraw](int f) {
        m_resultsFrame = f;
        redraw();
    });
    connect(m_resultsPanel, &widgets::ResultsPanel::displayOptionsChanged, this,
            [this, redraw](double scale, bool ghost, bool colour) {
                m_resultsScale = scale;
                m_resultsGhost = ghost;
                m_resultsColour = colour;
                redraw();
            });
    // A new spine invalidates the drawn deformation (the results belong to the old one).
    connect(m_document, &SpineDocument::specChanged, this, [this] {
        if (!m_lastOutcome)
            return;
        m_lastOutcome.reset();
        m_lastSolvedCase.reset();
        m_resultsPanel->clear();
        m_view->setDeformedPoses({}, 1.0, false);
        m_view->setColourByDisplacement({});
        statusBar()->showMessage(tr("The spine changed: solve again for its results."), 8000);
    });

    // Loads > Pick Point: the next click on a vertebra sets where the selected force acts.
    connect(m_casePanel, &widgets::CasePanel::pickPointRequested, this, [this](int row) {
        m_pickingLoadRow = row;
        m_view->setCursor(Qt::CrossCursor);
        statusBar()->showMessage(
            tr("Click on the vertebra where force %1 acts (a click beside the spine cancels).")
                .arg(row + 1));
    });
    connect(m_view, &widgets::SpineView::picked, this, [this](widgets::SpineSelection s) {
        if (m_pickingLoadRow >= 0 && s.kind != widgets::SpineSelection::Kind::Level) {
            m_pickingLoadRow = -1;
            m_view->unsetCursor();
            statusBar()->showMessage(tr("Point picking cancelled."), 4000);
        }
    });
    connect(m_view, &widgets::SpineView::surfacePicked, this,
            [this](widgets::SpineSelection s, const Eigen::Vector3d& point) {
                if (m_pickingLoadRow < 0)
                    return;
                const int row = m_pickingLoadRow;
                m_pickingLoadRow = -1;
                m_view->unsetCursor();
                const auto& levels = m_document->anatomy().vertebrae;
                if (s.index < 0 || s.index >= static_cast<int>(levels.size()))
                    return;
                const QString level =
                    QString::fromStdString(levels[static_cast<std::size_t>(s.index)].name);
                if (m_casePanel->setLoadPoint(row, level, point))
                    statusBar()->showMessage(
                        tr("Force %1 now acts on the surface of %2.").arg(row + 1).arg(level),
                        6000);
            });

    connect(m_view, &widgets::SpineView::loadGlyphPicked, this, [this](int glyph) {
        if (glyph < 0 || glyph >= static_cast<int>(m_glyphLoads.size()))
            return;
        m_casePanel->loadView()->selectRow(m_glyphLoads[static_cast<std::size_t>(glyph)]);
        m_caseDock->show();
        m_caseDock->raise();
    });
    connect(m_view, &widgets::SpineView::loadGlyphDragged, this,
            [this](int glyph, Eigen::Vector3d vector, bool finished) {
                if (glyph < 0 || glyph >= static_cast<int>(m_glyphLoads.size()))
                    return;
                const int row = m_glyphLoads[static_cast<std::size_t>(glyph)];
                engine::Project p = m_document->project();
                const int active = m_document->activeCase();
                if (active < 0 || active >= static_cast<int>(p.cases.size()))
                    return;
                auto& loads = p.cases[static_cast<std::size_t>(active)].loads;
                if (row >= static_cast<int>(loads.size()))
                    return;
                // Whole tenths of a newton: what the table shows, and what a hand can aim at.
                for (int k = 0; k < 3; ++k)
                    vector[k] = std::round(vector[k] * 10.0) / 10.0;
                loads[static_cast<std::size_t>(row)].vector = vector;
                QString error;
                m_document->submitProjectEdit(tr("Drag force %1").arg(row + 1), p,
                                              QStringLiteral("drag-%1").arg(m_dragGesture), &error);
                if (finished)
                    ++m_dragGesture;
                statusBar()->showMessage(tr("Force %1: %2 N (X %3, Y %4, Z %5)")
                                             .arg(row + 1)
                                             .arg(vector.norm(), 0, 'f', 1)
                                             .arg(vector.x(), 0, 'f', 1)
                                             .arg(vector.y(), 0, 'f', 1)
                                             .arg(vector.z(), 0, 'f', 1),
                                         4000);
            });
}

void MainWindow::showResults() {
    if (!m_lastOutcome || !m_lastSolvedCase)
        return;
    m_resultsPanel->setResults(*m_lastSolvedCase, *m_lastOutcome);
    const bool wasHidden = m_resultsDock->isHidden();
    m_resultsDock->show();
    m_resultsDock->raise();
    if (wasHidden) // a third of the window: the view and the case panel keep their room
        resizeDocks({m_resultsDock}, {height() / 3}, Qt::Vertical);
    m_resultsFrame = static_cast<int>(m_lastOutcome->frames.size()) - 1;
    if (m_resultsFrame >= 0) {
        const engine::SpineResults& r =
            m_lastOutcome->frames[static_cast<std::size_t>(m_resultsFrame)].results;
        m_view->setDeformedPoses(widgets::deformedLevelPoses(m_document->anatomy(), r),
                                 m_resultsScale, m_resultsGhost,
                                 widgets::levelsInResults(m_document->anatomy(), r));
        m_view->setColourByDisplacement(m_resultsColour
                                            ? widgets::levelDisplacements(m_document->anatomy(), r)
                                            : std::vector<double>{});
    }
}

void MainWindow::showCaseGlyphs() {
    std::vector<widgets::ConstraintGlyph> constraints;
    std::vector<widgets::LoadGlyph> loads;
    m_glyphLoads.clear();
    const engine::Project& p = m_document->project();
    const int active = m_document->activeCase();
    const engine::SpineAnatomy& anatomy = m_document->anatomy();
    if (active >= 0 && active < static_cast<int>(p.cases.size())) {
        const engine::SpineCase& c = p.cases[static_cast<std::size_t>(active)];
        for (const engine::CaseConstraint& k : c.constraints) {
            const int level = anatomy.indexOf(k.level);
            if (level < 0)
                continue;
            auto it =
                std::find_if(constraints.begin(), constraints.end(),
                             [&](const widgets::ConstraintGlyph& g) { return g.level == level; });
            if (it == constraints.end()) {
                constraints.push_back({level, {}});
                it = constraints.end() - 1;
            }
            for (std::size_t d = 0; d < 6; ++d)
                it->fixed[d] = it->fixed[d] || k.fixed[d];
        }
        const QModelIndex current = m_casePanel->loadView()->currentIndex();
        const int selectedRow = current.isValid() ? current.row() : -1;
        for (std::size_t i = 0; i < c.loads.size(); ++i) {
            const engine::CaseLoad& l = c.loads[i];
            if (l.kind == engine::CaseLoad::Kind::FollowerLoad)
                continue;
            const int level = anatomy.indexOf(l.level);
            if (level < 0)
                continue;
            const engine::Vertebra& v = anatomy.vertebrae[static_cast<std::size_t>(level)];
            widgets::LoadGlyph g;
            g.kind = l.kind == engine::CaseLoad::Kind::Moment ? widgets::LoadGlyph::Kind::Moment
                                                              : widgets::LoadGlyph::Kind::Force;
            g.level = level;
            Eigen::Vector3d point = v.X_WV.translation();
            if (l.kind == engine::CaseLoad::Kind::Force && l.point >= 'A' && l.point <= 'E')
                point = v.landmarksWorld()[l.point - 'A'];
            g.point_W = point + l.offset;
            g.vector = l.vector;
            g.selected = static_cast<int>(i) == selectedRow;
            loads.push_back(g);
            m_glyphLoads.push_back(static_cast<int>(i));
        }
    }
    m_view->setConstraintGlyphs(std::move(constraints));
    m_view->setLoadGlyphs(std::move(loads));
}

} // namespace spine::app
