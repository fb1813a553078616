// Loading the spine the workstation shows: the built-in default template or a project file.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/project/project.h"

#include <QString>

#include <optional>

namespace spine::app {

struct LoadedSpine {
    engine::SpineAnatomy anatomy;
    QString documentName;    ///< "Default spine template" or the project file name
    engine::Project project; ///< its spine is the spec `anatomy` was built from
    QString filePath;        ///< absolute path of the project file; empty for the template
    /// A document of an older format (a spine file) converted to a project: its path (filePath is
    /// then empty, so saving never overwrites it) and a translated notice saying so.
    QString convertedFrom;
    QString notice;
};

/// Builds the default template (projectPath empty) or the spine of a project file. On failure
/// returns nothing and sets *error to a translated message that names the file and the problem.
std::optional<LoadedSpine> loadSpine(const QString& projectPath, QString* error);

} // namespace spine::app
