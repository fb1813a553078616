// Results of a solved load case: solve status, load step, per-level translations and rotations,
// disc forces and moments, reactions at the constraints, plots (translation of chosen vertebrae
// versus applied force, the chapter's Figs. 22 and 26; disc axial force per level), display
// options for the 3D view, and export of tables (CSV) and plots (PNG, SVG).
#pragma once

#include "engine/cases/spine_case.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QSlider;
class QSpinBox;
class QTabWidget;
class QTableView;

class QChart;
class QChartView;

namespace spine::widgets {

class ResultsTableModel;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    enum class Table { Levels, Discs, Reactions };
    enum class Plot { TranslationVersusForce, DiscAxialForce };
    /// The translation component plotted against the applied force.
    enum class Component { X, Y, Z, Magnitude };

    explicit ResultsPanel(QWidget* parent = nullptr);
    ~ResultsPanel() override;

    /// Shows the results of `c` solved as `outcome` (copied); the last frame is shown.
    void setResults(const engine::SpineCase& c, const engine::CaseOutcome& outcome);
    /// Shows no results.
    void clear();
    bool hasResults() const { return !m_frames.empty(); }

    int frameCount() const { return static_cast<int>(m_frames.size()); }
    int currentFrame() const { return m_frame; }
    /// Shows frame `frame` (clamped) and emits frameChanged() if it changed.
    void setCurrentFrame(int frame);
    /// The results of the current frame (nullptr without results).
    const engine::SpineResults* currentResults() const;
    const engine::CaseFrame* frame(int index) const;

    /// Applied load of a frame: load scale x the case's largest force (N); without forces, x the
    /// largest moment (N m); without either, the load scale in percent. appliedLoadTitle() names
    /// it with its unit.
    double appliedLoad(int frame) const;
    QString appliedLoadTitle() const;
    /// The largest force magnitude of the case (N), 0 if it has none.
    double referenceForce() const { return m_referenceForce; }

    // Display options for the 3D view.
    double magnification() const;
    bool ghostVisible() const;
    bool colourByDisplacement() const;
    void setDisplayOptions(double scale, bool ghost, bool colourByDisplacement);

    // Plot choices.
    void setPlottedLevels(const QStringList& levels);
    QStringList plottedLevels() const;
    void setPlotComponent(Component component);
    Component plotComponent() const;

    /// The status line (converged / failed with the engine's message).
    QString statusText() const;

    ResultsTableModel* tableModel(Table table) const;
    QChartView* chartView(Plot plot) const;
    QTabWidget* tabs() const { return m_tabs; }

    /// Writes a table as CSV (UTF-8, header with units). Refuses to overwrite an existing file
    /// unless `overwrite`; on failure returns false and sets *error (translated).
    bool exportTableCsv(Table table, const QString& path, bool overwrite = false,
                        QString* error = nullptr) const;
    /// Writes a plot as PNG or SVG (by the file's suffix). Same rules as exportTableCsv().
    bool exportPlot(Plot plot, const QString& path, bool overwrite = false,
                    QString* error = nullptr) const;

signals:
    void frameChanged(int frame);
    void displayOptionsChanged(double scale, bool ghost, bool colourByDisplacement);

private:
    void rebuildLevelList();
    void updateFrame();
    void updateTranslationPlot();
    void updateDiscPlot();
    void onExportTable(Table table);
    void onExportPlot(Plot plot);
    void emitDisplayOptions();

    std::vector<engine::CaseFrame> m_frames;
    engine::FeSolveReport m_report;
    bool m_dynamic = false;
    double m_referenceForce = 0;
    double m_referenceMoment = 0;
    int m_frame = -1;

    QLabel* m_status = nullptr;
    QSlider* m_frameSlider = nullptr;
    QSpinBox* m_frameSpin = nullptr;
    QLabel* m_frameInfo = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QCheckBox* m_ghost = nullptr;
    QCheckBox* m_colour = nullptr;
    QTabWidget* m_tabs = nullptr;
    ResultsTableModel* m_levelModel = nullptr;
    ResultsTableModel* m_discModel = nullptr;
    ResultsTableModel* m_reactionModel = nullptr;
    QListWidget* m_levelList = nullptr;
    QComboBox* m_component = nullptr;
    QChartView* m_translationView = nullptr;
    QChartView* m_discView = nullptr;
};

} // namespace spine::widgets
