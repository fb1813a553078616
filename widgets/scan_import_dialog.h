// File ▸ Import Scanned Vertebra…: read a scanned surface (any assimp format), show the units
// detected (overridable) and the repair report or the refusal, register it onto a level's template
// vertebra, and apply the dimensions its landmarks give to that level as one undoable edit.
#pragma once

#include "engine/io/mesh_import.h"
#include "engine/io/mesh_import_level.h"
#include "engine/io/scan_dimensions.h"
#include "engine/io/scanned_surface.h"
#include "widgets/spec_editor.h"

#include <QDialog>
#include <QString>

#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace spine::widgets {

class ScanImportDialog : public QDialog {
    Q_OBJECT
public:
    explicit ScanImportDialog(SpecEditor* editor, QWidget* parent = nullptr);

    // The steps, as the buttons run them (public for tests).
    void setFile(const QString& path);
    void setLevel(const QString& level);
    /// nullopt: detect the units from the size.
    void setUnits(std::optional<engine::MeshUnits> units);
    /// Reads and checks the file: units detected or used, repair report or refusal.
    bool readFile();
    /// Registers the scan onto the level's template vertebra and extracts its landmarks.
    bool registerScan();
    /// Applies the landmark dimensions to the level (one undoable edit).
    bool apply();

    QString unitsText() const;
    QString reportText() const;
    QString lastMessage() const { return m_lastMessage; }
    const std::optional<engine::ScannedVertebra>& scanned() const { return m_scanned; }
    const std::optional<engine::ScanDimensions>& dimensions() const { return m_dimensions; }
    QTableWidget* changesTable() const { return m_changes; }
    QPushButton* applyButton() const { return m_apply; }

private:
    engine::ScannedVertebraOptions options() const;
    void invalidate();
    void fail(const QString& message);

    SpecEditor* m_editor;
    QLineEdit* m_file = nullptr;
    QComboBox* m_level = nullptr;
    QComboBox* m_units = nullptr;
    QLabel* m_unitsLabel = nullptr;
    QLabel* m_report = nullptr;
    QLabel* m_registration = nullptr;
    QTableWidget* m_changes = nullptr;
    QPushButton* m_read = nullptr;
    QPushButton* m_register = nullptr;
    QPushButton* m_apply = nullptr;
    std::optional<engine::MeshImportResult> m_import;
    std::optional<engine::ScannedVertebra> m_scanned;
    std::optional<engine::ScanDimensions> m_dimensions;
    std::optional<engine::FileFingerprint> m_readFingerprint; ///< of the file when it was read
    QString m_lastMessage;
};

} // namespace spine::widgets
