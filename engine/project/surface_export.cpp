#include "engine/project/surface_export.h"

#include "engine/anatomy/spine_builder.h"
#include "engine/geometry/mesh_io.h"
#include "engine/io/scanned_surface.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <system_error>

namespace spine::engine {
namespace {

namespace fs = std::filesystem;

struct Pending {
    ExportedSurface entry;
    std::shared_ptr<const TriMesh> mesh; ///< in W (m)
};

TriMesh placed(const TriMesh& local, const Eigen::Isometry3d& X_WV) {
    return local.transformed(X_WV);
}

} // namespace

SurfaceExportResult exportSpineSurfaces(const Project& project, const fs::path& projectDir,
                                        const fs::path& outDir,
                                        const SurfaceExportOptions& options) {
    SurfaceExportResult out;
    SpineAnatomy spine;
    try {
        spine = buildSpine(project.spine);
    } catch (const std::exception& e) {
        out.problem = SurfaceExportResult::Problem::SpineInvalid;
        out.message = std::string("the project's spine cannot be built: ") + e.what();
        return out;
    }
    // Read every scan first: an unreadable one refuses the export (or, if allowed, falls back).
    std::map<std::string, std::shared_ptr<const TriMesh>> scans;
    for (const ScannedSurfaceRef& ref : project.scannedSurfaces) {
        if (spine.indexOf(ref.level) < 0) {
            continue;
        }
        ScannedSurfaceLoad load = loadScannedSurface(ref, projectDir);
        if (load.ok()) {
            scans[ref.level] = load.meshLocal;
        } else if (options.templateIfScanMissing) {
            out.warnings.push_back(load.message + "; the template surface is written instead");
        } else {
            out.problem = SurfaceExportResult::Problem::ScanUnreadable;
            out.subject = ref.level;
            out.message = load.message + " (nothing was written; --template-if-missing writes "
                                         "the template surface instead)";
            return out;
        }
    }
    const char* ext = options.format == SurfaceExportOptions::Format::Stl ? ".stl" : ".obj";
    const std::vector<std::shared_ptr<const TriMesh>> levels =
        levelSurfaces(spine, scans, options.resolution);
    std::vector<Pending> pending;
    for (std::size_t i = 0; i < spine.vertebrae.size(); ++i) {
        const Vertebra& v = spine.vertebrae[i];
        Pending p;
        p.entry.name = v.name;
        p.entry.source = scans.count(v.name) != 0 ? "scan" : "template";
        p.entry.file = outDir / (v.name + ext);
        p.mesh = std::make_shared<const TriMesh>(placed(*levels[i], v.X_WV));
        pending.push_back(std::move(p));
    }
    if (options.discs) {
        for (const Disc& d : spine.discs) {
            TriMesh mesh = discMesh(spine, d, options.resolution);
            if (mesh.empty()) {
                continue; // a joint (C1-C2) has no disc
            }
            Pending p;
            p.entry.name = d.name;
            p.entry.source = "disc";
            p.entry.file = outDir / (d.name + ext);
            p.mesh = std::make_shared<const TriMesh>(std::move(mesh));
            pending.push_back(std::move(p));
        }
    }
    const fs::path manifest = outDir / "surfaces.json";
    std::error_code ec;
    if (!options.overwrite) {
        for (const fs::path& f : [&] {
                 std::vector<fs::path> all{manifest};
                 for (const Pending& p : pending) {
                     all.push_back(p.entry.file);
                 }
                 return all;
             }()) {
            if (fs::exists(f, ec)) {
                out.problem = SurfaceExportResult::Problem::FileExists;
                out.subject = f.string();
                out.message = f.string() + " exists (nothing was written; --force replaces it)";
                return out;
            }
        }
    }
    fs::create_directories(outDir, ec);
    if (ec || !fs::is_directory(outDir, ec)) {
        out.problem = SurfaceExportResult::Problem::WriteFailed;
        out.subject = outDir.string();
        out.message = outDir.string() + ": cannot create the directory";
        return out;
    }
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (Pending& p : pending) {
        try {
            if (options.format == SurfaceExportOptions::Format::Stl) {
                writeStl(*p.mesh, p.entry.file, 1000.0);
            } else {
                writeObj(*p.mesh, p.entry.file, 1000.0);
            }
        } catch (const std::exception& e) {
            out.problem = SurfaceExportResult::Problem::WriteFailed;
            out.subject = p.entry.file.string();
            out.message = p.entry.file.string() + ": " + e.what();
            return out;
        }
        p.entry.triangles = p.mesh->triangles.size();
        nlohmann::ordered_json f = {{"name", p.entry.name},
                                    {"source", p.entry.source},
                                    {"file", p.entry.file.filename().string()},
                                    {"triangles", p.entry.triangles}};
        if (p.entry.source == "scan") {
            f["scan_file"] = findScannedSurface(project, p.entry.name)->file.generic_string();
        }
        files.push_back(f);
        out.files.push_back(p.entry);
    }
    nlohmann::ordered_json j = {
        {"format", "spinelab-surfaces"},
        {"version", 1},
        {"units", "mm"},
        {"frame", "world (ISB: X anterior, Y superior, Z right; origin at the hip axis centre)"},
        {"files", files}};
    if (!out.warnings.empty()) {
        j["warnings"] = out.warnings;
    }
    std::ofstream m(manifest, std::ios::binary | std::ios::trunc);
    m << j.dump(2) << "\n";
    if (!m) {
        out.problem = SurfaceExportResult::Problem::WriteFailed;
        out.subject = manifest.string();
        out.message = manifest.string() + ": cannot be written";
        return out;
    }
    out.manifest = manifest;
    out.ok = true;
    return out;
}

} // namespace spine::engine
