#include "engine/io/icp_alignment.h"

#include "engine/document/units.h"
#include "engine/io/mesh_repair.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace spine::engine {
namespace {

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

struct Moments {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

/// Area-weighted mean and covariance of the surface (uniform density over the triangles).
Moments surfaceMoments(const TriMesh& m) {
    Moments r;
    double area = 0;
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d& a = m.vertices[idx(t[0])];
        const Eigen::Vector3d& b = m.vertices[idx(t[1])];
        const Eigen::Vector3d& c = m.vertices[idx(t[2])];
        const double w = 0.5 * (b - a).cross(c - a).norm();
        r.mean += w * (a + b + c) / 3.0;
        area += w;
    }
    if (area <= 0)
        return r;
    r.mean /= area;
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d& a = m.vertices[idx(t[0])];
        const Eigen::Vector3d& b = m.vertices[idx(t[1])];
        const Eigen::Vector3d& c = m.vertices[idx(t[2])];
        const double w = 0.5 * (b - a).cross(c - a).norm();
        const Eigen::Vector3d g = (a + b + c) / 3.0;
        Eigen::Matrix3d local = Eigen::Matrix3d::Zero();
        for (const Eigen::Vector3d* v : {&a, &b, &c})
            local += (*v - g) * (*v - g).transpose();
        r.cov += w * ((g - r.mean) * (g - r.mean).transpose() + local / 12.0);
    }
    r.cov /= area;
    return r;
}

std::string mm(double m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f mm", m * kMmPerM);
    return buf;
}

} // namespace

Similarity3d landmarkAlignment(const std::vector<LandmarkPair>& pairs, bool withScale) {
    if (pairs.size() < 3)
        throw std::invalid_argument("landmark alignment needs at least 3 landmark pairs, got " +
                                    std::to_string(pairs.size()));
    Eigen::Matrix3Xd a(3, static_cast<Eigen::Index>(pairs.size()));
    Eigen::Matrix3Xd b(3, static_cast<Eigen::Index>(pairs.size()));
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        a.col(static_cast<Eigen::Index>(k)) = pairs[k].source;
        b.col(static_cast<Eigen::Index>(k)) = pairs[k].target;
    }
    // Collinear (or coincident) points leave a rotation about their line undetermined.
    for (const Eigen::Matrix3Xd* m : {&a, &b}) {
        const Eigen::Matrix3Xd centred = m->colwise() - m->rowwise().mean();
        const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
        const auto s = svd.singularValues();
        if (!(s(1) > 1e-6 * std::max(s(0), 1e-300)))
            throw std::invalid_argument(
                "landmark alignment: the landmarks are collinear or coincident");
    }
    const Eigen::Matrix4d m = Eigen::umeyama(a, b, withScale);
    return Similarity3d::fromAffine(Eigen::Affine3d(m));
}

std::vector<Similarity3d> principalAxesCandidates(const TriMesh& source, const TriMesh& target,
                                                  bool withScale) {
    const Moments ms = surfaceMoments(source);
    const Moments mt = surfaceMoments(target);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(ms.cov);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> et(mt.cov);
    const double scale =
        withScale && ms.cov.trace() > 0 ? std::sqrt(mt.cov.trace() / ms.cov.trace()) : 1.0;
    std::vector<Similarity3d> out;
    const std::array<std::array<int, 3>, 6> perms = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d M = Eigen::Matrix3d::Zero(); // source axis p[k] -> target axis k
            for (int k = 0; k < 3; ++k)
                M(k, p[static_cast<std::size_t>(k)]) = (signs >> k) & 1 ? -1.0 : 1.0;
            const Eigen::Matrix3d R = et.eigenvectors() * M * es.eigenvectors().transpose();
            if (R.determinant() < 0)
                continue;
            Similarity3d s;
            s.rotation = R;
            s.scale = scale;
            s.translation = mt.mean - scale * (R * ms.mean);
            out.push_back(s);
        }
    return out;
}

SurfaceRegistrationResult registerSurface(const TriMesh& source, const TriMesh& target,
                                          const SurfaceRegistrationOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    SurfaceRegistrationResult r;
    if (source.vertices.size() < 3 || target.vertices.size() < 3 || source.triangles.empty() ||
        target.triangles.empty()) {
        r.message = "registration needs two non-empty surfaces";
        return r;
    }
    const IcpTarget tgt(target);
    const std::vector<Eigen::Vector3d> srcNormals =
        source.normals.size() == source.vertices.size() ? source.normals : vertexNormals(source);
    IcpOptions icp = options.icp;
    icp.estimateScale = options.estimateScale;

    if (options.landmarks.size() >= 3) {
        try {
            r.initial = landmarkAlignment(options.landmarks, options.estimateScale);
        } catch (const std::invalid_argument& e) {
            r.message = e.what();
            return r;
        }
        r.method = InitialAlignment::Landmarks;
        r.candidatesTried = 1;
    } else if (options.initialGuess) {
        r.initial = *options.initialGuess;
        r.method = InitialAlignment::Given;
        r.candidatesTried = 1;
    } else {
        r.method = InitialAlignment::PrincipalAxes;
        IcpOptions coarse = icp;
        coarse.maxIterations = options.candidateIterations;
        coarse.maxSourcePoints = options.candidateSourcePoints;
        double best = std::numeric_limits<double>::infinity();
        for (const Similarity3d& c :
             principalAxesCandidates(source, target, options.estimateScale)) {
            const IcpResult trial = icpRegister(source.vertices, srcNormals, tgt, c, coarse);
            ++r.candidatesTried;
            // Score by the Euclidean distance (sliding fits can have small plane residuals) and
            // penalise fits that had to discard many pairs.
            const double score = trial.pointRms / std::max(trial.inlierFraction, 1e-3);
            if (score < best) {
                best = score;
                r.initial = trial.transform;
            }
        }
    }
    r.icp = icpRegister(source.vertices, srcNormals, tgt, r.initial, icp);
    r.transform = r.icp.transform;
    if (options.landmarks.size() >= 3) {
        double s = 0;
        for (const LandmarkPair& p : options.landmarks)
            s += (r.transform * p.source - p.target).squaredNorm();
        r.landmarkRms = std::sqrt(s / static_cast<double>(options.landmarks.size()));
    }
    r.ok = r.icp.iterations > 0 && r.icp.rms < std::numeric_limits<double>::infinity();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.message = (r.ok ? "registered: " : "registration failed: ") + r.icp.stopReason + ", " +
                std::to_string(r.icp.iterations) + " iterations, RMS " + mm(r.icp.rms);
    return r;
}

} // namespace spine::engine
