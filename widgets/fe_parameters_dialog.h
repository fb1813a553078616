// The material parameters a project's solves use (Analysis > Material Parameters...): disc
// stiffness per level and DOF, ligament stiffness per level, the model constants, and the data
// files they were read from with whether those files still hold the same values.
#pragma once

#include "engine/cases/spine_fe_parameters.h"

#include <QDialog>
#include <QStringList>

#include <string>
#include <vector>

class QTableWidget;

namespace spine::widgets {

class FeParametersDialog : public QDialog {
    Q_OBJECT
public:
    /// `discOrder`: the disc names cranial to caudal (others follow in name order);
    /// `changedFiles`: the sources whose data file now differs or is gone;
    /// `dataFilesDiffer`: the data files' current values are not the project's (offers to use
    /// them).
    FeParametersDialog(const engine::SpineFeParameters& parameters,
                       const std::vector<std::string>& discOrder, const QStringList& changedFiles,
                       bool dataFilesDiffer, QWidget* parent = nullptr);

    /// True if the user chose to use the data files' values instead.
    bool useDataFiles() const { return m_useDataFiles; }

    QTableWidget* discTable() const { return m_discs; }
    QTableWidget* constantsTable() const { return m_constants; }

private:
    QTableWidget* m_discs = nullptr;
    QTableWidget* m_constants = nullptr;
    bool m_useDataFiles = false;
};

} // namespace spine::widgets
