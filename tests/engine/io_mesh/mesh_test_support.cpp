#include "mesh_test_support.h"

#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>

namespace spine::engine::test {
namespace {

std::ofstream openOut(const std::filesystem::path& p) {
    std::ofstream f(p);
    if (!f)
        throw std::runtime_error("cannot write " + p.string());
    f.precision(17);
    return f;
}

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

} // namespace

TriMesh cubeMesh(const Eigen::Vector3d& centre, double size) {
    TriMesh m;
    const double h = size / 2;
    for (int i = 0; i < 8; ++i)
        m.vertices.push_back(centre +
                             Eigen::Vector3d((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h));
    // Faces as quads (outward, counter-clockwise), split into two triangles each.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

TriMesh icosphere(double radius, int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriMesh m;
    for (const auto& v :
         {Eigen::Vector3d(-1, t, 0), Eigen::Vector3d(1, t, 0), Eigen::Vector3d(-1, -t, 0),
          Eigen::Vector3d(1, -t, 0), Eigen::Vector3d(0, -1, t), Eigen::Vector3d(0, 1, t),
          Eigen::Vector3d(0, -1, -t), Eigen::Vector3d(0, 1, -t), Eigen::Vector3d(t, 0, -1),
          Eigen::Vector3d(t, 0, 1), Eigen::Vector3d(-t, 0, -1), Eigen::Vector3d(-t, 0, 1)})
        m.vertices.push_back(v.normalized());
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end())
                return it->second;
            const int i = static_cast<int>(m.vertices.size());
            m.vertices.push_back((m.vertices[idx(a)] + m.vertices[idx(b)]).normalized());
            mid.emplace(key, i);
            return i;
        };
        std::vector<std::array<int, 3>> next;
        for (const auto& f : m.triangles) {
            const int a = midpoint(f[0], f[1]);
            const int b = midpoint(f[1], f[2]);
            const int c = midpoint(f[2], f[0]);
            next.push_back({f[0], a, c});
            next.push_back({f[1], b, a});
            next.push_back({f[2], c, b});
            next.push_back({a, b, c});
        }
        m.triangles = std::move(next);
    }
    for (auto& v : m.vertices)
        v *= radius;
    return m;
}

void writeAsciiStl(const TriMesh& m, const std::filesystem::path& p, double scale) {
    auto f = openOut(p);
    f << "solid test\n";
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d a = m.vertices[idx(t[0])] * scale;
        const Eigen::Vector3d b = m.vertices[idx(t[1])] * scale;
        const Eigen::Vector3d c = m.vertices[idx(t[2])] * scale;
        const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
        f << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
        for (const Eigen::Vector3d* v : {&a, &b, &c})
            f << "   vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << '\n';
        f << "  endloop\n endfacet\n";
    }
    f << "endsolid test\n";
}

void writeAsciiPly(const TriMesh& m, const std::filesystem::path& p, double scale) {
    auto f = openOut(p);
    f << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
      << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : m.vertices)
        f << v.x() * scale << ' ' << v.y() * scale << ' ' << v.z() * scale << '\n';
    for (const auto& t : m.triangles)
        f << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

void writeOff(const TriMesh& m, const std::filesystem::path& p, double scale) {
    auto f = openOut(p);
    f << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
    for (const auto& v : m.vertices)
        f << v.x() * scale << ' ' << v.y() * scale << ' ' << v.z() * scale << '\n';
    for (const auto& t : m.triangles)
        f << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream f(p, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::filesystem::path testDirectory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "spinelab_io_mesh";
    if (info != nullptr)
        name += std::string("_") + info->test_suite_name() + "_" + info->name();
    const auto dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

TriMesh scanOf(const Vertebra& v, const Eigen::Isometry3d& X_SV, double sizeFactor,
               MeshResolution resolution) {
    TriMesh m = levelMesh(v, resolution);
    for (auto& p : m.vertices)
        p = X_SV * (sizeFactor * p);
    m.normals.clear();
    return m;
}

const SpineAnatomy& defaultSpine() {
    static const SpineAnatomy spine = buildSpine(defaultSpineSpec());
    return spine;
}

Eigen::Matrix3d rotationDeg(double degrees, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

} // namespace spine::engine::test
