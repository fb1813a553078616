#include "mesh_test_support.h"

#include "engine/geometry/spine_meshes.h"
#include "engine/io/icp_alignment.h"
#include "engine/io/mesh_repair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace spine::engine {
namespace {

using test::rotationDeg;

const TriMesh& l3Template() {
    static const TriMesh m =
        levelMesh(test::defaultSpine().vertebra("L3"), MeshResolution::coarse());
    return m;
}

TriMesh moved(const TriMesh& m, const Similarity3d& X) {
    TriMesh out;
    out.triangles = m.triangles;
    for (const auto& p : m.vertices)
        out.vertices.push_back(X * p);
    out.normals = vertexNormals(out);
    return out;
}

Similarity3d pose(double degrees, const Eigen::Vector3d& axis, const Eigen::Vector3d& shift) {
    Similarity3d X;
    X.rotation = rotationDeg(degrees, axis);
    X.translation = shift;
    return X;
}

double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a * b.transpose()).angle() * 180.0 / M_PI;
}

/// The residual pose error of a registration whose truth is `truthSourceToTarget`.
struct PoseError {
    double degrees = 0;
    double mm = 0; ///< worst displacement of a template vertex
};
PoseError poseError(const Similarity3d& found, const Similarity3d& truth, const TriMesh& m) {
    PoseError e;
    e.degrees = rotationErrorDeg(found.rotation, truth.rotation);
    for (const auto& p : m.vertices)
        e.mm = std::max(e.mm, (found * p - truth * p).norm() * 1e3);
    return e;
}

void report(const char* what, const SurfaceRegistrationResult& r, const PoseError& e) {
    std::printf("%-36s %2d iterations, RMS %.4f mm (point %.4f mm), inliers %.0f %%, "
                "error %.4f deg / %.4f mm, %d candidates, %d points, %.1f ms\n",
                what, r.icp.iterations, r.icp.rms * 1e3, r.icp.pointRms * 1e3,
                100 * r.icp.inlierFraction, e.degrees, e.mm, r.candidatesTried,
                r.icp.sourcePointsUsed, r.seconds * 1e3);
}

TEST(Similarity, ComposesAndInverts) {
    const Similarity3d a = pose(30, {1, 2, 3}, {0.1, -0.2, 0.3});
    Similarity3d b = pose(-50, {0, 1, 0}, {0.0, 0.05, 0});
    b.scale = 1.5;
    const Eigen::Vector3d p(0.01, 0.02, -0.03);
    EXPECT_LT(((a * b) * p - a * (b * p)).norm(), 1e-15);
    const Similarity3d c = Similarity3d::fromAffine((a * b).affine());
    EXPECT_NEAR(c.scale, 1.5, 1e-12);
    EXPECT_LT((c * p - a * (b * p)).norm(), 1e-15);
    // The rigid part about a pivot keeps the pivot's image.
    const Eigen::Isometry3d r = b.rigidAbout(p);
    EXPECT_LT((r * p - b * p).norm(), 1e-15);
    EXPECT_LT((r.linear() - b.rotation).norm(), 1e-15);
}

// The registration's criterion: from a 10 mm / 10 degree misalignment to < 0.2 mm RMS, < 0.5
// degree.
class IcpFromMisalignment : public ::testing::TestWithParam<IcpMetric> {};

TEST_P(IcpFromMisalignment, ConvergesOnANoiselessCopy) {
    const TriMesh& target = l3Template();
    const Similarity3d misalign =
        pose(10, {0.3, -0.5, 0.8}, Eigen::Vector3d(0.6, -0.48, 0.64) * 0.010); // 10 mm
    const TriMesh source = moved(target, misalign);
    const Similarity3d truth = [&] { // source -> target = inverse of misalign
        Similarity3d t;
        t.rotation = misalign.rotation.transpose();
        t.translation = -(t.rotation * misalign.translation);
        return t;
    }();
    SurfaceRegistrationOptions o;
    o.initialGuess = Similarity3d{}; // ICP alone, from identity
    o.icp.metric = GetParam();
    o.icp.maxIterations = 200;
    const SurfaceRegistrationResult r = registerSurface(source, target, o);
    ASSERT_TRUE(r.ok) << r.message;
    const PoseError e = poseError(r.transform, truth, source);
    report(GetParam() == IcpMetric::PointToPlane ? "point-to-plane, 10 mm / 10 deg"
                                                 : "point-to-point, 10 mm / 10 deg",
           r, e);
    EXPECT_TRUE(r.icp.converged) << r.icp.stopReason;
    EXPECT_LT(r.icp.rms, 0.2e-3);
    EXPECT_LT(r.icp.pointRms, 0.2e-3);
    EXPECT_LT(e.degrees, 0.5);
    EXPECT_LT(e.mm, 0.2);
    EXPECT_GT(r.icp.initialRms, 1e-3); // it did start misaligned
}

INSTANTIATE_TEST_SUITE_P(Metrics, IcpFromMisalignment,
                         ::testing::Values(IcpMetric::PointToPlane, IcpMetric::PointToPoint),
                         [](const ::testing::TestParamInfo<IcpMetric>& metric) {
                             return metric.param == IcpMetric::PointToPlane ? "PointToPlane"
                                                                            : "PointToPoint";
                         });

TEST(Icp, ConvergesOntoADifferentlySampledSurface) {
    // A finer remesh of the same vertebra (other vertices, same shape), misaligned 10 mm / 10 deg.
    const TriMesh& target = l3Template();
    const TriMesh fine = levelMesh(test::defaultSpine().vertebra("L3"), MeshResolution::fine());
    const Similarity3d misalign = pose(10, {-0.7, 0.2, 0.4}, {0.0, 0.008, -0.006});
    const TriMesh source = moved(fine, misalign);
    Similarity3d truth;
    truth.rotation = misalign.rotation.transpose();
    truth.translation = -(truth.rotation * misalign.translation);
    SurfaceRegistrationOptions o;
    o.initialGuess = Similarity3d{};
    const SurfaceRegistrationResult r = registerSurface(source, target, o);
    ASSERT_TRUE(r.ok) << r.message;
    const PoseError e = poseError(r.transform, truth, source);
    report("remeshed (1 mm onto 3 mm cells)", r, e);
    EXPECT_LT(e.degrees, 0.5);
    EXPECT_LT(e.mm, 0.5);
    // The residual here is the difference of the two discretisations (fine vertices against the
    // coarse mesh's vertex tangent planes), not a registration error.
    EXPECT_LT(r.icp.rms, 0.3e-3);
}

TEST(Icp, TrimmingRejectsNoiseAndOutliers) {
    const TriMesh& target = l3Template();
    const Similarity3d misalign = pose(10, {0, 0, 1}, {0.010, 0, 0});
    TriMesh source = moved(target, misalign);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.1e-3); // 0.1 mm scanner noise
    for (auto& p : source.vertices)
        p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    // 5 % of the points become debris 15-25 mm off the surface.
    std::uniform_real_distribution<double> off(0.015, 0.025);
    for (std::size_t i = 0; i < source.vertices.size(); i += 20)
        source.vertices[i] += off(rng) * source.normals[i];
    source.normals = vertexNormals(source);
    Similarity3d truth;
    truth.rotation = misalign.rotation.transpose();
    truth.translation = -(truth.rotation * misalign.translation);
    SurfaceRegistrationOptions o;
    o.initialGuess = Similarity3d{};
    const SurfaceRegistrationResult r = registerSurface(source, target, o);
    ASSERT_TRUE(r.ok) << r.message;
    const PoseError e = poseError(r.transform, truth, target);
    report("noise 0.1 mm + 5 % outliers", r, e);
    EXPECT_LT(e.degrees, 0.5);
    EXPECT_LT(e.mm, 0.5);
}

TEST(Icp, PrincipalAxesFindALargeMisalignment) {
    // No landmarks, no guess: 150 degrees and 80 mm away, as a scanner's frame might be.
    const TriMesh& target = l3Template();
    const Similarity3d misalign = pose(150, {0.2, 1.0, -0.4}, {0.08, -0.03, 0.02});
    const TriMesh source = moved(target, misalign);
    Similarity3d truth;
    truth.rotation = misalign.rotation.transpose();
    truth.translation = -(truth.rotation * misalign.translation);
    const SurfaceRegistrationResult r = registerSurface(source, target);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.method, InitialAlignment::PrincipalAxes);
    EXPECT_EQ(r.candidatesTried, 24);
    const PoseError e = poseError(r.transform, truth, source);
    report("principal axes, 150 deg / 86 mm", r, e);
    EXPECT_LT(e.degrees, 0.5);
    EXPECT_LT(e.mm, 0.2);
}

TEST(Icp, LandmarksGiveTheInitialAlignment) {
    const Vertebra& l3 = test::defaultSpine().vertebra("L3");
    const TriMesh& target = l3Template();
    const Similarity3d misalign = pose(-120, {1, 0.3, 0.2}, {-0.05, 0.1, 0.02});
    const TriMesh source = moved(target, misalign);
    Similarity3d truth;
    truth.rotation = misalign.rotation.transpose();
    truth.translation = -(truth.rotation * misalign.translation);
    SurfaceRegistrationOptions o;
    // Landmarks picked on the scan with 1 mm error each.
    const Eigen::Vector3d pickError[5] = {
        {0.001, 0, 0}, {0, -0.001, 0}, {0, 0, 0.001}, {-0.0007, 0.0007, 0}, {0, 0.0007, -0.0007}};
    for (int i = 0; i < 5; ++i)
        o.landmarks.push_back(
            {misalign * l3.landmarksLocal[i] + pickError[i], l3.landmarksLocal[i]});
    const SurfaceRegistrationResult r = registerSurface(source, target, o);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.method, InitialAlignment::Landmarks);
    const PoseError initial = poseError(r.initial, truth, source);
    EXPECT_LT(initial.degrees, 3.0); // the landmark fit alone is close
    const PoseError e = poseError(r.transform, truth, source);
    report("landmarks (1 mm picking error)", r, e);
    EXPECT_LT(e.degrees, 0.5);
    EXPECT_LT(e.mm, 0.2);
    EXPECT_LT(r.landmarkRms, 1.5e-3);
}

TEST(Icp, EstimatesAUniformScale) {
    const TriMesh& target = l3Template();
    Similarity3d misalign = pose(8, {0, 1, 1}, {0.005, 0.004, 0});
    misalign.scale = 1.12; // the patient's vertebra is 12 % larger than the template
    const TriMesh source = moved(target, misalign);
    SurfaceRegistrationOptions o;
    o.estimateScale = true;
    o.initialGuess = Similarity3d{};
    const SurfaceRegistrationResult r = registerSurface(source, target, o);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_NEAR(r.transform.scale, 1 / 1.12, 0.002);
    EXPECT_LT(rotationErrorDeg(r.transform.rotation, misalign.rotation.transpose()), 0.5);
    EXPECT_LT(r.icp.rms, 0.2e-3);
    // Without scale the same pair cannot fit as well.
    o.estimateScale = false;
    const SurfaceRegistrationResult rigid = registerSurface(source, target, o);
    EXPECT_GT(rigid.icp.pointRms, 5 * r.icp.pointRms);
}

TEST(LandmarkAlignment, ExactForAKnownSimilarityAndRefusesDegenerateSets) {
    Similarity3d X = pose(77, {1, -1, 2}, {0.3, 0.1, -0.2});
    X.scale = 0.9;
    std::vector<LandmarkPair> pairs;
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.02, 0, 0),
                                     Eigen::Vector3d(0, 0.03, 0), Eigen::Vector3d(0, 0, 0.04)})
        pairs.push_back({p, X * p});
    const Similarity3d found = landmarkAlignment(pairs, true);
    EXPECT_NEAR(found.scale, 0.9, 1e-12);
    EXPECT_LT(rotationErrorDeg(found.rotation, X.rotation), 1e-9);
    EXPECT_LT((found.translation - X.translation).norm(), 1e-12);
    pairs.resize(2);
    EXPECT_THROW(landmarkAlignment(pairs, false), std::invalid_argument);
    const std::vector<LandmarkPair> collinear = {
        {{0, 0, 0}, {0, 0, 0}}, {{0.01, 0, 0}, {0.01, 0, 0}}, {{0.02, 0, 0}, {0.02, 0, 0}}};
    EXPECT_THROW(landmarkAlignment(collinear, false), std::invalid_argument);
}

TEST(Icp, ReportsTooFewPoints) {
    IcpTarget target(l3Template());
    const IcpResult r = icpRegister({{0, 0, 0}}, {}, target);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.stopReason.find("too few"), std::string::npos);
}

} // namespace
} // namespace spine::engine
