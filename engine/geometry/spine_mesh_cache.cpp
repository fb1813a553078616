#include "engine/geometry/spine_mesh_cache.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

namespace spine::engine {

namespace {

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i]))
            return false;
    return true;
}

/// Relative poses are products of world poses: an edit elsewhere in the spine changes their last
/// bits (1e-15) without changing the disc. They are compared to this tolerance (m, and unitless
/// rotation entries), far below anything a mesh resolves.
constexpr double kRelativePoseTolerance = 1e-12;

bool near(const std::vector<double>& a, const std::vector<double>& b, double tolerance) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(std::abs(a[i] - b[i]) <= tolerance))
            return false;
    return true;
}

void append(std::vector<double>& key, const Eigen::Vector3d& v) {
    key.insert(key.end(), {v.x(), v.y(), v.z()});
}

void append(std::vector<double>& key, const Eigen::Isometry3d& X) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
            key.push_back(X.matrix()(r, c));
}

void append(std::vector<double>& key, const Endplate& e) {
    append(key, e.centre);
    append(key, e.normal);
}

// VertebraDimensions is a plain list of doubles: its inputs are all of them.
static_assert(sizeof(VertebraDimensions) % sizeof(double) == 0);
static_assert(std::is_trivially_copyable_v<VertebraDimensions>);

void append(std::vector<double>& key, const VertebraDimensions& d) {
    constexpr std::size_t n = sizeof(VertebraDimensions) / sizeof(double);
    static_assert(n == 27, "update the mesh cache key when VertebraDimensions changes");
    std::array<double, n> values;
    std::memcpy(values.data(), &d, sizeof d);
    key.insert(key.end(), values.begin(), values.end());
}

std::vector<double> levelKey(const Vertebra& v, MeshResolution resolution) {
    std::vector<double> key;
    key.reserve(64);
    key.push_back(resolution.cellSize);
    append(key, v.dims);
    for (int k = 0; k < 5; ++k)
        append(key, v.landmarksLocal[k]);
    append(key, v.upperLocal);
    append(key, v.lowerLocal);
    return key;
}

} // namespace

SpineMeshCache::SpineMeshCache(MeshResolution resolution) : m_resolution(resolution) {}

void SpineMeshCache::setLevelReplacement(const std::string& level,
                                         std::shared_ptr<const TriMesh> meshLocal) {
    if (meshLocal)
        m_replacements[level] = std::move(meshLocal);
    else
        m_replacements.erase(level);
}

void SpineMeshCache::setResolution(MeshResolution resolution) {
    m_resolution = resolution;
    clear();
}

void SpineMeshCache::clear() {
    m_levels.clear();
    m_discs.clear();
    m_meshes = {};
}

const SpineMeshes& SpineMeshCache::update(const SpineAnatomy& spine) {
    m_regeneratedLevels.clear();
    m_regeneratedDiscs.clear();
    m_movedDiscs.clear();

    m_levels.resize(spine.vertebrae.size());
    m_meshes.levels.resize(spine.vertebrae.size());
    for (std::size_t i = 0; i < spine.vertebrae.size(); ++i) {
        const Vertebra& v = spine.vertebrae[i];
        LevelEntry& e = m_levels[i];
        const auto found = m_replacements.find(v.name);
        const std::shared_ptr<const TriMesh> replacement =
            found == m_replacements.end() ? nullptr : found->second;
        if (replacement) {
            if (e.replacement != replacement || e.name != v.name) {
                e = LevelEntry{{}, v.name, static_cast<int>(v.region), replacement, replacement};
                m_regeneratedLevels.push_back(static_cast<int>(i));
            }
        } else {
            std::vector<double> key = levelKey(v, m_resolution);
            if (!e.mesh || e.replacement || e.name != v.name ||
                e.region != static_cast<int>(v.region) || !sameBits(e.key, key)) {
                e = LevelEntry{std::move(key), v.name, static_cast<int>(v.region), nullptr,
                               std::make_shared<const TriMesh>(levelMesh(v, m_resolution))};
                m_regeneratedLevels.push_back(static_cast<int>(i));
            }
        }
        m_meshes.levels[i] = e.mesh;
    }

    const int n = static_cast<int>(spine.vertebrae.size());
    m_discs.resize(spine.discs.size());
    m_meshes.discs.resize(spine.discs.size());
    for (std::size_t i = 0; i < spine.discs.size(); ++i) {
        const Disc& d = spine.discs[i];
        DiscEntry& e = m_discs[i];
        if (d.upper < 0 || d.lower < 0 || d.upper >= n || d.lower >= n) {
            // As discMesh does for a disc that names no vertebra.
            e = {};
            m_meshes.discs[i] = std::make_shared<const TriMesh>(discMesh(spine, d, m_resolution));
            continue;
        }
        const Vertebra& upper = spine.vertebrae[static_cast<std::size_t>(d.upper)];
        const Vertebra& lower = spine.vertebrae[static_cast<std::size_t>(d.lower)];
        const Eigen::Isometry3d X_LU = lower.X_WV.inverse() * upper.X_WV;
        std::vector<double> key{m_resolution.cellSize, d.height, d.width, d.depth,
                                d.isJoint ? 1.0 : 0.0};
        append(key, upper.lowerLocal);
        append(key, lower.upperLocal);
        std::vector<double> poseKey;
        append(poseKey, X_LU);
        std::vector<double> placeKey;
        append(placeKey, lower.X_WV);

        const bool regenerate = !e.meshLocal || e.name != d.name || !sameBits(e.key, key) ||
                                !near(e.poseKey, poseKey, kRelativePoseTolerance);
        if (regenerate) {
            // The same disc between the same two vertebrae, with the lower one at the origin.
            SpineAnatomy local;
            local.vertebrae = {upper, lower};
            local.vertebrae[0].X_WV = X_LU;
            local.vertebrae[1].X_WV = Eigen::Isometry3d::Identity();
            Disc localDisc = d;
            localDisc.upper = 0;
            localDisc.lower = 1;
            e.key = std::move(key);
            e.poseKey = std::move(poseKey);
            e.name = d.name;
            e.meshLocal = std::make_shared<const TriMesh>(discMesh(local, localDisc, m_resolution));
            m_regeneratedDiscs.push_back(static_cast<int>(i));
        }
        if (regenerate || !sameBits(e.placeKey, placeKey)) {
            e.placeKey = std::move(placeKey);
            e.mesh = std::make_shared<const TriMesh>(e.meshLocal->transformed(lower.X_WV));
            if (!regenerate)
                m_movedDiscs.push_back(static_cast<int>(i));
        }
        m_meshes.discs[i] = e.mesh;
    }
    return m_meshes;
}

} // namespace spine::engine
