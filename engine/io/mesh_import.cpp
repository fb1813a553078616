#include "engine/io/mesh_import.h"

#include "engine/document/units.h"
#include "engine/geometry/mesh_check.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace spine::engine {
namespace {

std::string fmt(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

MeshImportResult fail(MeshImportResult r, MeshImportErrorCode code, std::string message) {
    r.error = code;
    r.message = std::move(message);
    r.mesh.reset();
    return r;
}

double diagonalOf(const TriMesh& m) {
    if (m.vertices.empty())
        return 0;
    Eigen::AlignedBox3d box;
    for (const auto& p : m.vertices)
        box.extend(p);
    return box.diagonal().norm();
}

std::string unknownUnitsMessage(double diag) {
    std::string msg = "its size (bounding-box diagonal " + fmt(diag, 4) +
                      " in file units) fits no vertebra: read as metres it would be " +
                      fmt(diag * kMmPerM, 4) + " mm across, read as millimetres " + fmt(diag, 4) +
                      " mm, and a vertebra is " + fmt(kMinVertebraDiagonal * kMmPerM) + "-" +
                      fmt(kMaxVertebraDiagonal * kMmPerM) + " mm across";
    std::vector<std::string> could;
    for (MeshUnits u : {MeshUnits::Centimetres, MeshUnits::Inches}) {
        const double m = diag * metresPerUnit(u);
        if (m >= kMinVertebraDiagonal && m <= kMaxVertebraDiagonal)
            could.push_back(std::string(unitsName(u)) + " (" + fmt(m * kMmPerM, 4) + " mm)");
    }
    if (!could.empty()) {
        msg += "; it could be in ";
        for (std::size_t i = 0; i < could.size(); ++i)
            msg += (i > 0 ? " or " : "") + could[i];
    }
    msg += ". Give the units explicitly if the file is right.";
    return msg;
}

} // namespace

double metresPerUnit(MeshUnits units) {
    switch (units) {
    case MeshUnits::Metres:
        return 1.0;
    case MeshUnits::Millimetres:
        return kMPerMm;
    case MeshUnits::Centimetres:
        return 1e-2;
    case MeshUnits::Inches:
        return 0.0254;
    }
    return 1.0;
}

const char* unitsName(MeshUnits units) {
    switch (units) {
    case MeshUnits::Metres:
        return "metres";
    case MeshUnits::Millimetres:
        return "millimetres";
    case MeshUnits::Centimetres:
        return "centimetres";
    case MeshUnits::Inches:
        return "inches";
    }
    return "?";
}

std::optional<MeshUnits> detectUnits(double diag) {
    if (diag >= kMinVertebraDiagonal && diag <= kMaxVertebraDiagonal)
        return MeshUnits::Metres;
    if (diag >= kMinVertebraDiagonal * kMmPerM && diag <= kMaxVertebraDiagonal * kMmPerM)
        return MeshUnits::Millimetres;
    return std::nullopt;
}

std::string MeshImportReport::summary() const {
    std::string s = "read " + std::to_string(fileTriangles) + " triangles, " +
                    std::to_string(fileVertices) + " vertices";
    if (!format.empty())
        s += " from " + format;
    if (meshesMerged > 1)
        s += " (" + std::to_string(meshesMerged) + " meshes merged)";
    s += "; units " + std::string(unitsDetected ? "detected as " : "given as ") + unitsName(units) +
         " (diagonal " + fmt(fileDiagonal, 4) + "), scaled by " + fmt(scaleApplied, 4);
    if (repair.changed()) {
        s += "; repaired:";
        for (std::size_t i = 0; i < repair.actions.size(); ++i)
            s += (i > 0 ? ", " : " ") + repair.actions[i];
    } else {
        s += "; no repair needed";
    }
    s += "; result " + std::to_string(triangles) + " triangles, " + std::to_string(vertices) +
         " vertices, " + fmt(volume * 1e6, 4) + " cm3, " + fmt(diagonal * kMmPerM, 4) +
         " mm diagonal";
    return s;
}

MeshImportResult prepareSurfaceMesh(const TriMesh& input, const MeshImportOptions& options) {
    MeshImportResult r;
    MeshImportReport& rep = r.report;
    rep.fileVertices = static_cast<int>(input.vertices.size());
    rep.fileTriangles = static_cast<int>(input.triangles.size());
    if (input.triangles.empty())
        return fail(std::move(r), MeshImportErrorCode::EmptyMesh,
                    "the mesh is empty: it has " + std::to_string(input.vertices.size()) +
                        " vertices and no triangles");
    rep.fileDiagonal = diagonalOf(input);
    if (options.units) {
        rep.units = *options.units;
        rep.unitsDetected = false;
    } else if (const auto u = detectUnits(rep.fileDiagonal)) {
        rep.units = *u;
        rep.unitsDetected = true;
    } else {
        return fail(std::move(r), MeshImportErrorCode::UnknownUnits,
                    unknownUnitsMessage(rep.fileDiagonal));
    }
    rep.scaleApplied = metresPerUnit(rep.units);

    TriMesh scaled;
    scaled.triangles = input.triangles;
    scaled.vertices.reserve(input.vertices.size());
    for (const auto& p : input.vertices)
        scaled.vertices.push_back(p * rep.scaleApplied);

    TriMesh result;
    if (options.repair) {
        MeshRepairResult repaired = repairMesh(scaled, options.repairOptions);
        rep.repair = repaired.report;
        if (!repaired.ok()) {
            const MeshImportErrorCode code = repaired.defect == MeshDefect::Empty
                                                 ? MeshImportErrorCode::EmptyMesh
                                                 : MeshImportErrorCode::Defective;
            return fail(std::move(r), code, "cannot use the surface: " + repaired.error);
        }
        result = std::move(repaired.mesh);
    } else {
        const MeshCheck c = checkClosedManifold(scaled);
        if (!c.ok()) {
            std::vector<std::string> defects;
            auto add = [&defects](int n, const char* what) {
                if (n > 0)
                    defects.push_back(std::to_string(n) + " " + what);
            };
            add(c.nonManifoldEdges, "non-manifold edges");
            add(c.boundaryEdges, "boundary (open) edges");
            add(c.misorientedEdges, "misoriented edges");
            add(c.degenerateTriangles, "degenerate triangles");
            add(c.invalidIndices, "invalid indices");
            std::string msg = "the surface is not a clean closed manifold (repair disabled):";
            for (std::size_t i = 0; i < defects.size(); ++i)
                msg += (i > 0 ? ", " : " ") + defects[i];
            return fail(std::move(r), MeshImportErrorCode::Defective, msg);
        }
        if (signedVolume(scaled) < 0)
            return fail(std::move(r), MeshImportErrorCode::Defective,
                        "the surface is inside out (negative volume; repair disabled)");
        result = std::move(scaled);
        result.normals = vertexNormals(result);
    }
    rep.vertices = static_cast<int>(result.vertices.size());
    rep.triangles = static_cast<int>(result.triangles.size());
    rep.volume = signedVolume(result);
    rep.diagonal = diagonalOf(result);
    r.mesh = std::move(result);
    return r;
}

MeshImportResult importSurfaceMesh(const std::filesystem::path& path,
                                   const MeshImportOptions& options) {
    MeshImportResult r;
    std::string ext = path.extension().string();
    if (!ext.empty() && ext.front() == '.')
        ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    r.report.format = ext;
    const std::string name = path.filename().string();

    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return fail(std::move(r), MeshImportErrorCode::FileMissing,
                    path.string() + ": no such file");
    if (!std::filesystem::is_regular_file(path, ec))
        return fail(std::move(r), MeshImportErrorCode::FileMissing,
                    path.string() + ": not a regular file");
    const auto bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes == 0)
        return fail(std::move(r), MeshImportErrorCode::EmptyMesh,
                    name + ": the file is empty (0 bytes)");

    Assimp::Importer importer;
    // Drop normals, colours and texture coordinates so identical positions are joined even when
    // the file gives per-face normals (STL); remove points and lines, keep triangles only.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                                aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                    aiComponent_COLORS | aiComponent_TEXCOORDS |
                                    aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                    aiComponent_TEXTURES | aiComponent_LIGHTS |
                                    aiComponent_CAMERAS | aiComponent_MATERIALS);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
                           aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                           aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path.string(), flags);
    if (scene == nullptr) {
        const std::string why = importer.GetErrorString();
        // A file that parses to nothing at all is empty rather than corrupt.
        bool empty = false;
        for (const char* phrase : {"No meshes", "no meshes", "no vertices", "no valid vertices",
                                   "no faces", "is empty", "empty or"})
            empty = empty || why.find(phrase) != std::string::npos;
        return fail(std::move(r),
                    empty ? MeshImportErrorCode::EmptyMesh : MeshImportErrorCode::Unreadable,
                    name +
                        (empty ? ": the file holds no mesh (assimp: "
                               : ": cannot read the file, it is corrupt or not a mesh "
                                 "format assimp knows (assimp: ") +
                        why + ")");
    }

    TriMesh merged;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[m];
        if (mesh == nullptr || (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0)
            continue;
        const int base = static_cast<int>(merged.vertices.size());
        for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
            const aiVector3D& v = mesh->mVertices[i];
            merged.vertices.emplace_back(static_cast<double>(v.x), static_cast<double>(v.y),
                                         static_cast<double>(v.z));
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            merged.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                        base + static_cast<int>(face.mIndices[1]),
                                        base + static_cast<int>(face.mIndices[2])});
        }
        ++r.report.meshesMerged;
    }
    const int meshesMerged = r.report.meshesMerged;
    MeshImportResult prepared = prepareSurfaceMesh(merged, options);
    prepared.report.format = ext;
    prepared.report.meshesMerged = meshesMerged;
    if (!prepared.ok())
        prepared.message = name + ": " + prepared.message;
    return prepared;
}

} // namespace spine::engine
