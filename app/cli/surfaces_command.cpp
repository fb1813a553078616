#include "app/cli/surfaces_command.h"

#include "engine/project/project.h"
#include "engine/project/surface_export.h"

#include <filesystem>
#include <ostream>

namespace spine::app::cli {

namespace {

constexpr const char* kUsage =
    "Usage: spinelab-cli export-surfaces PROJECT --output DIR [--format stl|obj] [--no-discs]\n"
    "                                    [--coarse] [--template-if-missing] [--force]\n\n"
    "Writes one surface file per level (L3.stl, Sacrum.stl, Pelvis.stl, ...) and per disc\n"
    "(L3-L4.stl) of the project's spine into DIR, in the world frame (ISB axes: X anterior,\n"
    "Y superior, Z right; origin at the hip axis centre) and in millimetres, with surfaces.json\n"
    "listing every file and where it came from. A level with a scanned surface in the project is\n"
    "written from its scan (re-read from its file and placed as registered); every other level\n"
    "from the template mesh. For solid meshing (gmsh), CAD or another solver.\n\n"
    "  --format stl|obj        file format (default stl, binary)\n"
    "  --no-discs              levels only\n"
    "  --coarse                template meshes at 3 mm instead of 1 mm\n"
    "  --template-if-missing   a scan whose file is missing or changed is written from the\n"
    "                          template (with a warning) instead of refusing the export\n"
    "  --force                 replace existing files (otherwise nothing is written)\n\n"
    "Exit status: 0 written, 1 nothing written (bad project, unreadable scan, existing files,\n"
    "I/O failure), 2 bad arguments.\n";

} // namespace

int runExportSurfaces(std::span<const std::string> args, CliIo io) {
    std::string project;
    std::string output;
    engine::SurfaceExportOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            io.out << kUsage;
            return kExitOk;
        }
        if (a == "-o" || a == "--output" || a == "--format") {
            if (i + 1 >= args.size()) {
                io.err << "spinelab-cli export-surfaces: " << a << " needs a value.\n";
                return kExitUsage;
            }
            const std::string& v = args[++i];
            if (a == "--format") {
                if (v == "stl") {
                    options.format = engine::SurfaceExportOptions::Format::Stl;
                } else if (v == "obj") {
                    options.format = engine::SurfaceExportOptions::Format::Obj;
                } else {
                    io.err << "spinelab-cli export-surfaces: --format is stl or obj, not '" << v
                           << "'.\n";
                    return kExitUsage;
                }
            } else {
                output = v;
            }
            continue;
        }
        if (a == "--no-discs") {
            options.discs = false;
        } else if (a == "--coarse") {
            options.resolution = engine::MeshResolution::coarse();
        } else if (a == "--template-if-missing") {
            options.templateIfScanMissing = true;
        } else if (a == "--force") {
            options.overwrite = true;
        } else if (!a.empty() && a[0] == '-') {
            io.err << "spinelab-cli export-surfaces: unknown option '" << a
                   << "'. Try 'spinelab-cli export-surfaces --help'.\n";
            return kExitUsage;
        } else if (!project.empty()) {
            io.err << "spinelab-cli export-surfaces: only one PROJECT can be given.\n";
            return kExitUsage;
        } else {
            project = a;
        }
    }
    if (project.empty() || output.empty()) {
        io.err << "spinelab-cli export-surfaces: " << (project.empty() ? "missing PROJECT" : "")
               << (project.empty() && output.empty() ? " and " : "")
               << (output.empty() ? "missing --output DIR" : "")
               << ". Try 'spinelab-cli export-surfaces --help'.\n";
        return kExitUsage;
    }
    engine::Project p;
    const std::filesystem::path file(project);
    try {
        p = engine::loadProject(file);
    } catch (const std::exception& e) {
        io.err << e.what() << '\n';
        return kExitFailure;
    }
    const engine::SurfaceExportResult r =
        engine::exportSpineSurfaces(p, file.parent_path(), output, options);
    for (const std::string& w : r.warnings) {
        io.err << "warning: " << w << '\n';
    }
    if (!r.ok) {
        io.err << "spinelab-cli export-surfaces: " << r.message << '\n';
        return kExitFailure;
    }
    int scans = 0;
    for (const engine::ExportedSurface& s : r.files) {
        scans += s.source == "scan" ? 1 : 0;
    }
    io.out << "wrote " << r.files.size() << " surfaces (" << scans << " from scans) and "
           << r.manifest.string() << '\n';
    return kExitOk;
}

} // namespace spine::app::cli
