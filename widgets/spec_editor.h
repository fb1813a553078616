// The editing interface the panels use: they read the current spec and spine, and submit a changed
// spec as one undoable edit. The application's document (app/spine_document.h) implements it, so
// widgets/ never depends on app/.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/anatomy/spine_spec.h"
#include "engine/geometry/tri_mesh.h"
#include "engine/io/scanned_surface.h"

#include <QString>

#include <memory>

namespace spine::widgets {

class SpecEditor {
public:
    virtual ~SpecEditor() = default;

    virtual const engine::SpineSpec& spec() const = 0;
    /// The spine built from spec().
    virtual const engine::SpineAnatomy& anatomy() const = 0;

    /// Applies `newSpec` as one undoable edit called `text`. Consecutive edits with the same
    /// non-empty `mergeKey` merge into one undo step. If the spine cannot be built from `newSpec`,
    /// nothing changes and false is returned with a translated reason in *error.
    virtual bool submitEdit(const QString& text, const engine::SpineSpec& newSpec,
                            const QString& mergeKey, QString* error) = 0;

    /// Applies `newSpec` and draws `meshLocal` (a registered scan, in the level's frame V) for
    /// `surface.level` instead of its template mesh, as one undoable edit called `text`; the
    /// project keeps `surface` (the file reference) and saves it. False with *error if refused.
    virtual bool submitScannedSurface(const QString& text, const engine::SpineSpec& newSpec,
                                      const engine::ScannedSurfaceRef& surface,
                                      std::shared_ptr<const engine::TriMesh> meshLocal,
                                      QString* error) = 0;
};

} // namespace spine::widgets
