// The radiograph panel: an AP (coronal) and a lateral (sagittal) radiograph side by side, their
// calibration, endplate marks snapped to the bone edges, the Cobb angles of the marks, the
// biplanar fit of the spine drawn over the images, and "Apply to patient" (one undoable edit).
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/io/biplanar_fit.h"
#include "engine/io/cobb_from_marks.h"
#include "engine/io/edge_snap.h"
#include "engine/io/radiograph.h"
#include "engine/io/radiograph_study.h"
#include "widgets/radiograph_image_view.h"
#include "widgets/spec_editor.h"

#include <QString>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QTableWidget;

namespace spine::widgets {

class RadiographPanel : public QWidget {
    Q_OBJECT
public:
    enum class Side { Coronal = 0, Sagittal = 1 };
    enum class Mode { Navigate, Calibrate, Mark };
    enum class Endplate { Upper, Lower };

    explicit RadiographPanel(SpecEditor* editor, QWidget* parent = nullptr);
    ~RadiographPanel() override;

    // --- The actions of the panel's controls (public for tests and scripting) ------------------
    /// Loads an image (PNG, JPEG, TIFF, DICOM). On failure nothing changes (the image and marks
    /// shown stay) and false is returned with the reason in lastMessage(). A new image replaces
    /// the marks and calibration of the old one.
    bool loadImage(Side side, const QString& path);
    /// File dialog, then loadImage (asks first when marks would be replaced).
    void loadInteractively(Side side);
    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    /// Length of the calibration marker the user clicks (mm).
    void setMarkerLength(double mm);
    /// The next endplate to be marked on a side.
    void setTarget(Side side, const QString& level, Endplate endplate);
    QString targetLevel(Side side) const;
    Endplate targetEndplate(Side side) const;
    /// A click on an image (image pixels), as the view reports it: one corner of the endplate
    /// being marked or one end of the calibration marker. False (with a message) when refused.
    bool clickAt(Side side, const QPointF& imagePx);
    /// Removes the last endplate marked on a side.
    void undoLastMark(Side side);
    void clearMarks(Side side);
    /// Fits the spine to the marks of both views. False with a message when it cannot.
    bool fit();
    /// Submits the fitted spine's curves to the document as one undoable edit.
    bool applyToPatient();

    // --- State -----------------------------------------------------------------------------
    const engine::RadiographStudy& study() const { return m_study; }
    /// Replaces the study (e.g. from a project) and loads its images; an image that cannot be
    /// loaded is reported, its marks kept. Returns false if any image failed.
    bool setStudy(const engine::RadiographStudy& study);
    const std::vector<engine::CobbCurve>& cobbCurves(Side side) const {
        return m_sides[index(side)].curves;
    }
    const std::optional<engine::BiplanarFitResult>& fitResult() const { return m_fit; }
    const std::optional<engine::SpineAnatomy>& fittedSpine() const { return m_fitted; }
    /// Re-reads the document's spine (the template the fit starts from); call after changes.
    void refresh();

    RadiographImageView* imageView(Side side) const { return m_sides[index(side)].view; }
    QTableWidget* cobbTable() const { return m_cobbTable; }
    QLabel* infoLabel(Side side) const { return m_sides[index(side)].info; }
    QLabel* promptLabel(Side side) const { return m_sides[index(side)].prompt; }
    QLabel* fitLabel() const { return m_fitLabel; }
    /// The fitted spine drawn from the front and the side (template in grey behind it).
    QLabel* fitPicture() const { return m_fitPicture; }
    QPushButton* fitButton() const { return m_fitButton; }
    QPushButton* applyButton() const { return m_applyButton; }
    QString lastMessage() const { return m_lastMessage; }
    void setMessageBoxesEnabled(bool enabled) { m_messageBoxes = enabled; }

    /// Levels that can be marked, cranial to caudal ("C2".."L5", "Sacrum": its S1 endplate).
    static const std::vector<QString>& markableLevels();

signals:
    /// The study changed (image, calibration or marks): the project has unsaved changes.
    void studyChanged();

private:
    struct SideState {
        engine::StudyImage* image = nullptr; ///< in m_study
        std::optional<engine::Radiograph> radiograph;
        std::unique_ptr<engine::EdgeSnapper> snapper;
        RadiographImageView* view = nullptr;
        QLabel* info = nullptr;
        QLabel* prompt = nullptr;
        QComboBox* orientation = nullptr;
        QComboBox* level = nullptr;
        QComboBox* endplate = nullptr;
        std::vector<QPointF> pending;
        std::vector<std::pair<QString, Endplate>> history; ///< marked endplates, in order
        std::vector<engine::CobbCurve> curves;
    };
    static std::size_t index(Side s) { return static_cast<std::size_t>(s); }
    QWidget* buildSide(Side side);
    bool loadInto(Side side, const QString& path, bool keepMarks);
    void markLine(Side side, const engine::EndplateLine& clicks);
    void calibrateWith(Side side, const engine::EndplateLine& clicks);
    void advanceTarget(Side side);
    void marksChanged(Side side);
    void invalidateFit();
    void updateInfo(Side side);
    void updatePrompt(Side side);
    void updateOverlay(Side side);
    void updateCobbTable();
    void updateButtons();
    void drawFittedSpine();
    void report(const QString& message, bool error);
    QString sideName(Side side) const;
    engine::RadiographView viewOf(Side side) const;

    SpecEditor* m_editor;
    engine::RadiographStudy m_study;
    std::array<SideState, 2> m_sides;
    Mode m_mode = Mode::Mark;
    QButtonGroup* m_modeGroup = nullptr;
    QDoubleSpinBox* m_markerLength = nullptr;
    QDoubleSpinBox* m_snapRadius = nullptr;
    QTableWidget* m_cobbTable = nullptr;
    QLabel* m_fitLabel = nullptr;
    QLabel* m_fitPicture = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_fitButton = nullptr;
    QPushButton* m_applyButton = nullptr;
    std::optional<engine::BiplanarFitResult> m_fit;
    std::optional<engine::SpineAnatomy> m_fitted;
    QString m_lastMessage;
    bool m_messageBoxes = true;
};

} // namespace spine::widgets
