// The patient panel: subject size (scale the template to height, mass and sex), the sagittal
// profile (requested beside measured angles), the coronal curves, and the clinical measures.
// Every change goes through the SpecEditor as one undoable edit.
#pragma once

#include "engine/anatomy/measures.h"
#include "engine/anatomy/spine_spec.h"
#include "widgets/spec_editor.h"

#include <QString>
#include <QWidget>

#include <array>
#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace spine::widgets {

class ClinicalMeasuresView;

class PatientPanel : public QWidget {
    Q_OBJECT
public:
    enum class SagittalField {
        CervicalLordosis,
        ThoracicKyphosis,
        LumbarLordosis,
        PelvicIncidence,
        PelvicTilt
    };
    static constexpr int kSagittalFieldCount = 5;
    /// Side-bending Cobb angles of the three regional curves (Lenke's structural criteria).
    enum class BendingCurve { ProximalThoracic, MainThoracic, ThoracolumbarLumbar };
    static constexpr int kBendingCurveCount = 3;

    /// A published normal range of a sagittal angle (resources/data/sagittal_normal_ranges.csv).
    struct NormalRange {
        QString definition; ///< end vertebrae, e.g. "T1-T12"
        double low = 0;     ///< degrees
        double high = 0;    ///< degrees
        QString population;
        QString source;
        QString note;
    };

    explicit PatientPanel(SpecEditor* editor, QWidget* parent = nullptr);

    /// Re-reads the document (call after every change).
    void refresh();

    /// The edits the panel's controls make (public for tests and scripting). False if refused.
    bool scaleToSubject(const engine::SubjectSpec& subject);
    bool setSagittal(SagittalField field, double degrees);
    bool addCurve(const engine::CoronalCurve& curve);
    bool replaceCurve(int index, const engine::CoronalCurve& curve);
    bool removeCurve(int index);

    /// Opens the curve dialog and adds / edits the selected curve (the Add / Edit buttons).
    void addCurveInteractively();
    void editCurveInteractively();

    QDoubleSpinBox* heightSpin() const { return m_height; }
    QDoubleSpinBox* massSpin() const { return m_mass; }
    QComboBox* sexCombo() const { return m_sex; }
    QPushButton* scaleButton() const { return m_scale; }
    QDoubleSpinBox* sagittalSpin(SagittalField f) const {
        return m_sagittal[static_cast<std::size_t>(f)];
    }
    QLabel* measuredLabel(SagittalField f) const { return m_measured[static_cast<std::size_t>(f)]; }
    /// The normal range shown beside a sagittal angle (its tooltip cites the sources).
    QLabel* normalLabel(SagittalField f) const { return m_normal[static_cast<std::size_t>(f)]; }
    /// The range shown for a field (the row whose end vertebrae match SpineLab's measure), if any.
    std::optional<NormalRange> normalRange(SagittalField f) const;
    /// Every published range of the measure a field shows (all definitions).
    std::vector<NormalRange> normalRanges(SagittalField f) const;

    /// Side-bending Cobb angles (degrees; empty: not measured). They are used by the Lenke
    /// classification in the clinical measures; they are not part of the spine spec.
    QDoubleSpinBox* bendingSpin(BendingCurve c) const {
        return m_bending[static_cast<std::size_t>(c)];
    }
    engine::BendingCobbs bendingCobbs() const;
    void setBendingCobbs(const engine::BendingCobbs& bending);
    QTableWidget* curveTable() const { return m_curves; }
    ClinicalMeasuresView* measuresView() const { return m_measuresView; }
    QPushButton* addCurveButton() const { return m_addCurve; }

    QString lastMessage() const { return m_lastMessage; }
    void setMessageBoxesEnabled(bool enabled) { m_messageBoxes = enabled; }

    static QString sagittalTitle(SagittalField field);
    static QString bendingTitle(BendingCurve curve);

signals:
    /// The side-bending angles changed (the project has unsaved changes).
    void bendingChanged();

private:
    void updateNormalRanges(const double measuredDegrees[kSagittalFieldCount]);
    bool submit(const QString& text, const engine::SpineSpec& spec, const QString& mergeKey);
    void report(const QString& message);
    std::vector<std::string> curveLevels() const;
    static double& sagittalRef(engine::SagittalProfile& p, SagittalField f);

    SpecEditor* m_editor;
    QDoubleSpinBox* m_height = nullptr;
    QDoubleSpinBox* m_mass = nullptr;
    QComboBox* m_sex = nullptr;
    QPushButton* m_scale = nullptr;
    QLabel* m_currentSubject = nullptr;
    std::array<QDoubleSpinBox*, kSagittalFieldCount> m_sagittal{};
    std::array<QLabel*, kSagittalFieldCount> m_measured{};
    std::array<QLabel*, kSagittalFieldCount> m_normal{};
    std::array<QDoubleSpinBox*, kBendingCurveCount> m_bending{};
    QTableWidget* m_curves = nullptr;
    QPushButton* m_addCurve = nullptr;
    QPushButton* m_editCurve = nullptr;
    QPushButton* m_removeCurve = nullptr;
    ClinicalMeasuresView* m_measuresView = nullptr;
    QString m_lastMessage;
    bool m_messageBoxes = true;
    bool m_updating = false;
};

} // namespace spine::widgets
