// Every format writes the same bytes as the golden files in golden/ (written by the format code
// before it moved onto engine/document), and reading a golden file and writing it back gives the
// same bytes. The corpus: the shipped load cases (as case files and as project case objects), the
// default spine and project, and seeded random spines, cases, radiograph studies and projects
// whose values need every rule of the exact-decimal writer (values with and without an exact mm
// or degree text), plus the results and model files of the shipped 40 N case.
//
// The projects' fe_parameters block (the material parameters with the fingerprints of the data
// files in resources/data/fe) was added to the project files after the golden files were first
// written; the three project files were written again then, identical but for that block. A change
// of those data files changes the projects' bytes: write the corpus again and check that only that
// block differs.
//
// SPINELAB_WRITE_GOLDEN=<dir>: write the corpus into <dir> instead of comparing.
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_results_io.h"
#include "engine/cases/spine_case.h"
#include "engine/io/radiograph_study.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace spine::engine;

/// A reproducible stream of doubles in [0, 1) (53 random bits; no library distribution).
class Random {
public:
    explicit Random(std::uint64_t seed) : m_rng(seed) {}
    double unit() { return static_cast<double>(m_rng() >> 11) * 0x1.0p-53; }
    double in(double lo, double hi) { return lo + (hi - lo) * unit(); }
    int index(int n) { return static_cast<int>(m_rng() % static_cast<std::uint64_t>(n)); }

private:
    std::mt19937_64 m_rng;
};

std::string readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path scratchDir() {
    const fs::path d =
        fs::temp_directory_path() / ("spinelab_document_golden_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

/// Bytes of a file written by `save` into a scratch directory.
std::string savedBytes(const std::string& name, const std::function<void(const fs::path&)>& save) {
    const fs::path file = scratchDir() / name;
    save(file);
    const std::string bytes = readBytes(file);
    fs::remove(file);
    return bytes;
}

SpineSpec randomSpine(Random& r) {
    SpineSpec s = defaultSpineSpec();
    s.subject.height = r.in(1.5, 2.0);
    s.subject.mass = r.in(45, 110);
    s.subject.sex = r.index(2) == 0 ? Sex::Male : Sex::Female;
    s.sagittal.cervicalLordosis *= r.in(0.7, 1.3);
    s.sagittal.thoracicKyphosis *= r.in(0.7, 1.3);
    s.sagittal.lumbarLordosis *= r.in(0.7, 1.3);
    s.sagittal.pelvicIncidence *= r.in(0.8, 1.2);
    s.sagittal.pelvicTilt *= r.in(0.8, 1.2);
    for (LevelSpec& l : s.levels) {
        for (const DimensionParameter& p : dimensionParameters()) {
            double& v = l.dims.*(p.member);
            if (v != 0 && r.index(3) != 0) {
                v *= r.in(0.8, 1.2);
            }
        }
        l.discHeightBelow *= r.in(0.8, 1.2);
        l.mass *= r.in(0.8, 1.2);
        l.inertia *= r.in(0.8, 1.2);
        l.discShareBelow *= r.in(0.9, 1.1);
    }
    CoronalCurve c;
    c.upperEnd = "T5";
    c.apex = "T8";
    c.lowerEnd = "T12";
    c.cobb = r.in(0.1, 0.9);
    c.convexity = r.index(2) == 0 ? CurveSide::Right : CurveSide::Left;
    c.apicalRotation = r.in(0, 0.4);
    c.bodyWedgeShare = r.in(0, 0.5);
    s.coronalCurves.push_back(c);
    return s;
}

SpineCase shippedCase(const std::string& name) {
    return loadSpineCase(fs::path(SPINELAB_SOURCE_CASES_DIR) / name);
}

SpineCase randomCase(Random& r, int variant) {
    SpineCase c = shippedCase("t1_40N_pa.json");
    c.name = "random case " + std::to_string(variant);
    c.description = "seeded values for the exact-decimal writer";
    c.spine = randomSpine(r);
    c.model.elementsPerDisc = 1 + r.index(3);
    c.model.ligaments = r.index(2) == 0;
    c.analysis = variant % 3 == 0   ? CaseAnalysis::Static
                 : variant % 3 == 1 ? CaseAnalysis::Implicit
                                    : CaseAnalysis::Explicit;
    c.loadSteps = 1 + r.index(20);
    c.maxIterations = 10 + r.index(30);
    c.tolerance = r.in(1e-10, 1e-6);
    c.dt = c.analysis == CaseAnalysis::Explicit && r.index(2) == 0 ? 0 : r.in(1e-4, 1e-3);
    c.duration = r.in(0.01, 0.2);
    c.rampTime = r.in(0, 0.01);
    c.hhtAlpha = c.analysis == CaseAnalysis::Implicit ? -r.in(0, 0.3) : 0;
    c.rayleighAlpha = r.in(0, 2);
    c.rayleighBeta = r.in(0, 1e-3);
    c.outputFrames = 1 + r.index(50);
    CaseConstraint k;
    k.level = "T1";
    k.fixed = {true, false, true, true, true, true};
    k.value = {r.in(-5e-3, 5e-3), 0, r.in(-5e-3, 5e-3), r.in(-0.1, 0.1), r.in(-0.1, 0.1),
               r.in(-0.1, 0.1)};
    c.constraints.push_back(k);
    CaseConstraint nice;
    nice.level = "L3";
    nice.fixed = {true, false, false, false, false, false};
    nice.value = {1.5e-3, 0, 0, 0, 0, 0};
    c.constraints.push_back(nice);
    CaseLoad f;
    f.kind = CaseLoad::Kind::Force;
    f.level = "T8";
    f.point = static_cast<char>('A' + r.index(5));
    f.offset = Eigen::Vector3d(r.in(-0.01, 0.01), r.in(-0.01, 0.01), 0.002);
    f.vector = Eigen::Vector3d(r.in(-50, 50), r.in(-50, 50), r.in(-50, 50));
    f.follower = r.index(2) == 0;
    c.loads.push_back(f);
    CaseLoad m;
    m.kind = CaseLoad::Kind::Moment;
    m.level = "L1";
    m.vector = Eigen::Vector3d(r.in(-5, 5), 0, r.in(-5, 5));
    c.loads.push_back(m);
    CaseLoad fl;
    fl.kind = CaseLoad::Kind::FollowerLoad;
    fl.from = "L1";
    fl.to = "L5";
    fl.magnitude = r.in(100, 800);
    c.loads.push_back(fl);
    c.gravity = variant % 2 == 0 ? Eigen::Vector3d(0, -9.81, 0) : Eigen::Vector3d::Zero();
    c.outputBasename = variant % 2 == 0 ? "" : "random_" + std::to_string(variant);
    renumberCaseFields(c);
    return c;
}

StudyImage randomImage(Random& r, bool coronal) {
    StudyImage im;
    im.path = coronal ? "images/ap.dcm" : "images/lateral.png";
    im.orientation = coronal ? ImageOrientation::CoronalPa : ImageOrientation::LateralFacingLeft;
    im.width = 1000 + r.index(2000);
    im.height = 2000 + r.index(2000);
    im.pixelSpacingX = r.in(1e-4, 2e-4);
    im.pixelSpacingY = im.pixelSpacingX;
    im.spacingSource = coronal ? SpacingSource::DicomPixelSpacing : SpacingSource::Marker;
    if (!coronal) {
        CalibrationMarker marker;
        marker.p0 = Eigen::Vector2d(r.in(0, 500), r.in(0, 500));
        marker.p1 = Eigen::Vector2d(r.in(500, 900), r.in(500, 900));
        marker.length = 0.1;
        im.marker = marker;
    }
    for (const char* level : {"T1", "T7", "T12", "L5"}) {
        VertebraMarks v;
        v.level = level;
        v.upper = EndplateLine{Eigen::Vector2d(r.in(0, 900), r.in(0, 2000)),
                               Eigen::Vector2d(r.in(0, 900), r.in(0, 2000))};
        if (r.index(2) == 0) {
            v.lower = EndplateLine{Eigen::Vector2d(r.in(0, 900), r.in(0, 2000)),
                                   Eigen::Vector2d(r.in(0, 900), r.in(0, 2000))};
        }
        im.marks.push_back(v);
    }
    return im;
}

RadiographStudy randomStudy(Random& r) {
    RadiographStudy s;
    s.coronal = randomImage(r, true);
    s.sagittal = randomImage(r, false);
    s.topRowHeight = r.in(0.6, 0.9);
    return s;
}

Project randomProject(Random& r) {
    Project p = defaultProject();
    p.spine = randomSpine(r);
    p.cases.push_back(randomCase(r, 1));
    p.cases.push_back(randomCase(r, 2));
    for (SpineCase& c : p.cases) {
        c.spine = p.spine;
    }
    p.activeCase = 3;
    p.snapshots.push_back({"before correction", "2026-12-13T21:40:00Z", randomSpine(r)});
    p.sessions.push_back({"probe", "2026-12-13T21:45:00Z", "sessions/probe.slsession"});
    p.offlineResults.push_back({"solid", "random case 1", "2026-12-13T22:00:00Z", "solid/job.frd"});
    p.radiographs = randomStudy(r);
    p.bending.mainThoracic = r.in(0.1, 0.5);
    p.bending.thoracolumbarLumbar = r.in(0.1, 0.5);
    ScannedSurfaceRef scan;
    scan.level = "L4";
    scan.file = "scans/l4.stl";
    scan.units = MeshUnits::Millimetres;
    scan.repaired = true;
    scan.fileToLevel.rotation = Eigen::Matrix3d::Identity();
    scan.fileToLevel.translation = Eigen::Vector3d(r.in(-0.01, 0.01), r.in(-0.01, 0.01), 0);
    scan.fileToLevel.scale = r.in(0.9, 1.1);
    scan.fileBytes = 123456;
    scan.contentHash = 0x0123456789abcdefULL;
    scan.imported = "2026-12-13T22:10:00Z";
    p.scannedSurfaces.push_back(scan);
    return p;
}

/// The corpus: file name -> the bytes the writers give today.
std::map<std::string, std::string> corpus() {
    std::map<std::string, std::string> files;
    auto spine = [&](const std::string& name, const SpineSpec& s) {
        files[name] = savedBytes(name, [&](const fs::path& f) { saveSpecJson(f, s); });
        EXPECT_EQ(files[name], specToJson(s)) << name;
    };
    auto kase = [&](const std::string& stem, const SpineCase& c) {
        files[stem + ".json"] = caseToJson(c, CaseJsonForm::File);
        files[stem + ".in_project.json"] = caseToJson(c, CaseJsonForm::InProject);
    };
    auto project = [&](const std::string& name, const Project& p) {
        files[name] = savedBytes(name, [&](const fs::path& f) { saveProject(f, p); });
        EXPECT_EQ(files[name], projectToJson(p)) << name;
    };
    spine("spine_default.json", defaultSpineSpec());
    for (const char* name : {"t1_40N_pa", "prone_t12_press", "t1_forward_sweep"}) {
        kase(std::string("case_") + name, shippedCase(std::string(name) + ".json"));
    }
    project("project_default.slproj", defaultProject());
    for (int seed = 1; seed <= 4; ++seed) {
        Random r(static_cast<std::uint64_t>(seed) * 7919);
        spine("spine_random_" + std::to_string(seed) + ".json", randomSpine(r));
        kase("case_random_" + std::to_string(seed), randomCase(r, seed));
        files["study_random_" + std::to_string(seed) + ".json"] =
            radiographStudyToJson(randomStudy(r));
    }
    // More project case objects (small: no spine inline) for the case's own mm/deg values.
    for (int seed = 5; seed <= 24; ++seed) {
        Random r(static_cast<std::uint64_t>(seed) * 7919);
        files["case_random_" + std::to_string(seed) + ".in_project.json"] =
            caseToJson(randomCase(r, seed), CaseJsonForm::InProject);
    }
    for (int seed = 1; seed <= 2; ++seed) {
        Random r(static_cast<std::uint64_t>(seed) * 104729);
        project("project_random_" + std::to_string(seed) + ".slproj", randomProject(r));
    }
    // The results and model files of the shipped 40 N case.
    const SpineCase c = shippedCase("t1_40N_pa.json");
    const CaseOutcome outcome = solveSpineCase(c);
    files["results_t1_40N_pa.json"] = resultsToJson(c, outcome);
    files["results_t1_40N_pa.csv"] = resultsToCsv(outcome);
    files["results_t1_40N_pa_discs.csv"] = discsToCsv(outcome);
    files["results_t1_40N_pa_reactions.csv"] = reactionsToCsv(outcome);
    files["results_t1_40N_pa_sweep.csv"] = sweepToCsv(c, outcome);
    const std::shared_ptr<const FeModel> model = FeModel::compile(outcome.spine.spec);
    files["model_t1_40N_pa.json"] = modelToJson(outcome.spine, *model, &c);
    return files;
}

fs::path goldenDir() {
    return fs::path(SPINELAB_GOLDEN_DIR);
}

TEST(DocumentGolden, EveryWriterWritesTheGoldenBytes) {
    const std::map<std::string, std::string> files = corpus();
    if (const char* out = std::getenv("SPINELAB_WRITE_GOLDEN")) {
        fs::create_directories(out);
        for (const auto& [name, bytes] : files) {
            std::ofstream(fs::path(out) / name, std::ios::binary) << bytes;
        }
        GTEST_SKIP() << "wrote " << files.size() << " golden files into " << out;
    }
    int compared = 0;
    for (const auto& [name, bytes] : files) {
        const fs::path golden = goldenDir() / name;
        ASSERT_TRUE(fs::exists(golden)) << golden;
        EXPECT_TRUE(readBytes(golden) == bytes) << name << " differs from its golden file";
        ++compared;
    }
    int onDisk = 0;
    for (const auto& e : fs::directory_iterator(goldenDir())) {
        onDisk += e.is_regular_file() ? 1 : 0;
    }
    EXPECT_EQ(onDisk, compared) << "a golden file is not written by the corpus";
    std::printf("%d documents byte for byte as the golden files\n", compared);
}

TEST(DocumentGolden, ReadingAGoldenFileAndWritingItBackGivesTheSameBytes) {
    if (std::getenv("SPINELAB_WRITE_GOLDEN") != nullptr) {
        GTEST_SKIP();
    }
    int checked = 0;
    for (const auto& e : fs::directory_iterator(goldenDir())) {
        const fs::path file = e.path();
        const std::string name = file.filename().string();
        const std::string bytes = readBytes(file);
        if (name.starts_with("spine_")) {
            const SpineSpec s = loadSpecJson(file);
            EXPECT_EQ(savedBytes(name, [&](const fs::path& f) { saveSpecJson(f, s); }), bytes)
                << name;
        } else if (name.starts_with("case_") && name.ends_with(".in_project.json")) {
            const SpineCase c = parseProjectCase(bytes, name, "cases[0]", defaultSpineSpec());
            EXPECT_EQ(caseToJson(c, CaseJsonForm::InProject), bytes) << name;
        } else if (name.starts_with("case_")) {
            const SpineCase c = parseSpineCase(bytes, name, goldenDir());
            EXPECT_EQ(caseToJson(c, CaseJsonForm::File), bytes) << name;
        } else if (name.starts_with("study_")) {
            EXPECT_EQ(radiographStudyToJson(radiographStudyFromJson(bytes, name)), bytes) << name;
        } else if (name.starts_with("project_")) {
            const Project p = loadProject(file);
            EXPECT_EQ(savedBytes(name, [&](const fs::path& f) { saveProject(f, p); }), bytes)
                << name;
        } else {
            continue; // results and model files: written only, never read
        }
        ++checked;
    }
    EXPECT_GE(checked, 25);
    std::printf("%d golden documents read and written back byte for byte\n", checked);
}

} // namespace
