// The project document: exact round trip of every part, atomic save, migration of a spine file,
// and refusal of truncated, wrong-typed and newer files with the file and field named and the file
// on disk left untouched.
#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_validation.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <stdlib.h>

namespace spine::engine {
namespace {

namespace fs = std::filesystem;

class ProjectFiles : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("spinelab-project-" +
                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path p = m_dir / name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
    static std::string read(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    /// Loading `text` fails with a message containing every `parts`, and the file is unchanged.
    void expectRefused(const std::string& text, std::initializer_list<std::string> parts) const {
        const fs::path p = write("bad.slproj", text);
        const auto before = fs::last_write_time(p);
        try {
            loadProject(p);
            ADD_FAILURE() << "accepted: " << text.substr(0, 200);
        } catch (const ProjectFileError& e) {
            const std::string w = e.what();
            EXPECT_NE(w.find("bad.slproj"), std::string::npos) << w;
            for (const std::string& part : parts) {
                EXPECT_NE(w.find(part), std::string::npos) << "expected '" << part << "' in " << w;
            }
        }
        EXPECT_EQ(read(p), text);
        EXPECT_EQ(fs::last_write_time(p), before);
    }

    fs::path m_dir;
};

Project richProject() {
    Project p = defaultProject();
    p.spine.subject.height = 1.6523456789012345;
    p.cases[1].constraints.push_back({});
    p.cases[1].constraints.back().level = "L3";
    p.cases[1].constraints.back().fixed = {true, false, true, false, false, false};
    p.cases[1].constraints.back().value = {0.00123456789, 0, -3.0e-4, 0, 0, 0};
    CaseLoad m;
    m.kind = CaseLoad::Kind::Moment;
    m.level = "L1";
    m.vector = Eigen::Vector3d(0.1, -2.5, 7.0 / 3.0);
    p.cases[1].loads.push_back(m);
    p.cases[2].gravity = Eigen::Vector3d(0, -9.80665, 0);
    p.cases[2].analysis = CaseAnalysis::Explicit;
    p.cases[2].dt = 0;
    renumberCaseFields(p.cases[1]);
    p.activeCase = 2;
    ProjectSnapshot s;
    s.name = "before correction";
    s.created = "2026-12-13T21:40:00Z";
    s.spine = p.spine;
    s.spine.subject.mass = 61.25;
    p.snapshots.push_back(s);
    p.sessions.push_back({"push on T7", "2026-12-13T21:45:00Z", "sessions/push_t7.slsession"});
    p.offlineResults.push_back(
        {"solid T9-pelvis", "Prone patient, press on T12", "2026-12-13T22:00:00Z", "fea/job.frd"});
    return p;
}

void expectSame(const Project& a, const Project& b) {
    EXPECT_EQ(specToJson(a.spine), specToJson(b.spine));
    ASSERT_EQ(a.cases.size(), b.cases.size());
    for (std::size_t i = 0; i < a.cases.size(); ++i) {
        const std::vector<std::string> d = caseDifferences(a.cases[i], b.cases[i]);
        EXPECT_TRUE(d.empty()) << "cases[" << i << "] differ in " << (d.empty() ? "" : d[0]);
        EXPECT_EQ(specToJson(b.cases[i].spine), specToJson(b.spine)); // the project's spine
    }
    EXPECT_EQ(a.activeCase, b.activeCase);
    ASSERT_EQ(a.snapshots.size(), b.snapshots.size());
    for (std::size_t i = 0; i < a.snapshots.size(); ++i) {
        EXPECT_EQ(a.snapshots[i].name, b.snapshots[i].name);
        EXPECT_EQ(a.snapshots[i].created, b.snapshots[i].created);
        EXPECT_EQ(specToJson(a.snapshots[i].spine), specToJson(b.snapshots[i].spine));
    }
    ASSERT_EQ(a.sessions.size(), b.sessions.size());
    for (std::size_t i = 0; i < a.sessions.size(); ++i) {
        EXPECT_EQ(a.sessions[i].name, b.sessions[i].name);
        EXPECT_EQ(a.sessions[i].recorded, b.sessions[i].recorded);
        EXPECT_EQ(a.sessions[i].file, b.sessions[i].file);
    }
    ASSERT_EQ(a.offlineResults.size(), b.offlineResults.size());
    for (std::size_t i = 0; i < a.offlineResults.size(); ++i) {
        EXPECT_EQ(a.offlineResults[i].name, b.offlineResults[i].name);
        EXPECT_EQ(a.offlineResults[i].caseName, b.offlineResults[i].caseName);
        EXPECT_EQ(a.offlineResults[i].file, b.offlineResults[i].file);
    }
}

TEST(Project, DefaultProjectHasTheShippedCases) {
    const Project p = defaultProject();
    ASSERT_EQ(p.cases.size(), 3u);
    EXPECT_EQ(p.cases[0].name, "T1 40 N posterior-anterior, pelvis fixed");
    EXPECT_EQ(p.cases[1].name, "Prone patient, press on T12");
    EXPECT_EQ(p.cases[2].name, "Increasing forward force on T1");
    EXPECT_EQ(p.activeCase, 0);
    EXPECT_EQ(findCase(p, "Prone patient, press on T12"), 1);
    EXPECT_EQ(findCase(p, "3"), 2);
    EXPECT_EQ(findCase(p, "4"), std::nullopt);
    EXPECT_EQ(findCase(p, "0"), std::nullopt);
    EXPECT_EQ(findCase(p, "prone"), std::nullopt);
    const SpineCase c = caseForSolve(p, 1, "p.slproj");
    EXPECT_EQ(c.origin, "p.slproj: cases[1]");
    EXPECT_EQ(c.outputBasename, "prone_t12_press");
    EXPECT_THROW(caseForSolve(p, 3, "p.slproj"), ProjectFileError);
}

TEST(Project, JsonRoundTripIsExact) {
    const Project p = richProject();
    const std::string text = projectToJson(p);
    ProjectLoadInfo info;
    const Project back = projectFromJson(text, "p.slproj", {}, &info);
    EXPECT_FALSE(info.migrated);
    EXPECT_EQ(info.fileVersion, kProjectVersion);
    expectSame(p, back);
    EXPECT_EQ(projectToJson(back), text);
    const auto j = nlohmann::json::parse(text);
    EXPECT_EQ(j["format"], "spinelab-project");
    EXPECT_EQ(j["version"], kProjectVersion);
    EXPECT_FALSE(j["cases"][0].contains("spine")); // the project's spine is used
}

TEST_F(ProjectFiles, SaveIsAtomicAndReadsBack) {
    const fs::path file = m_dir / "patient.slproj";
    Project p = richProject();
    saveProject(file, p);
    expectSame(p, loadProject(file));
    // Save over it: replaced, no temporary file left beside it.
    p.cases[0].name = "renamed";
    saveProject(file, p);
    EXPECT_EQ(loadProject(file).cases[0].name, "renamed");
    int entries = 0;
    for (const auto& e : fs::directory_iterator(m_dir)) {
        (void)e;
        ++entries;
    }
    EXPECT_EQ(entries, 1);
}

TEST_F(ProjectFiles, ADocumentThatWouldNotReadBackIsNotSaved) {
    const fs::path file = m_dir / "patient.slproj";
    Project p = defaultProject();
    saveProject(file, p);
    const std::string before = read(file);
    p.cases[0].hhtAlpha = 0.5; // outside [-1/3, 0]
    try {
        saveProject(file, p);
        ADD_FAILURE() << "saved";
    } catch (const ProjectFileError& e) {
        EXPECT_NE(std::string(e.what()).find("cases[0].analysis.hht_alpha"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(read(file), before);
    // Into a directory that does not exist: refused, nothing created.
    EXPECT_THROW(saveProject(m_dir / "missing" / "p.slproj", defaultProject()), ProjectFileError);
    EXPECT_FALSE(fs::exists(m_dir / "missing"));
}

TEST_F(ProjectFiles, SpineFileOpensAsAProjectWithTheShippedCases) {
    SpineSpec spec = defaultSpineSpec();
    spec.subject.height = 1.62;
    spec.subject.sex = Sex::Female;
    const std::string text = specToJson(spec);
    const fs::path file = write("patient.json", text);
    const auto before = fs::last_write_time(file);
    ProjectLoadInfo info;
    const Project p = loadProject(file, &info);
    EXPECT_TRUE(info.migrated);
    EXPECT_EQ(info.fileVersion, 0);
    EXPECT_EQ(info.migratedFrom, "spinelab-spine version 1");
    EXPECT_EQ(specToJson(p.spine), text);
    ASSERT_EQ(p.cases.size(), defaultLoadCases().size());
    EXPECT_EQ(specToJson(caseForSolve(p, 0).spine), text);
    EXPECT_EQ(read(file), text); // never written on load
    EXPECT_EQ(fs::last_write_time(file), before);
    // Saved, it is a project of the current version.
    saveProject(m_dir / "patient.slproj", p);
    ProjectLoadInfo again;
    loadProject(m_dir / "patient.slproj", &again);
    EXPECT_FALSE(again.migrated);
}

TEST_F(ProjectFiles, BadFilesAreRefusedNamingFileAndFieldAndLeftUntouched) {
    const std::string good = projectToJson(defaultProject());
    auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
        nlohmann::json j = nlohmann::json::parse(good);
        edit(j);
        return j.dump(1);
    };
    expectRefused(good.substr(0, good.size() / 2), {"not valid JSON", "truncated"});
    expectRefused("", {"not valid JSON"});
    expectRefused(with([](nlohmann::json& j) { j["version"] = 2; }),
                  {"written by a newer SpineLab (project version 2, this program reads up to 1)"});
    expectRefused(with([](nlohmann::json& j) { j["cases"] = 3; }), {"cases: expected an array"});
    expectRefused(with([](nlohmann::json& j) { j["cases"][0]["loads"][0]["force_N"] = "x"; }),
                  {"cases[0].loads[0].force_N: expected an array of 3 numbers"});
    expectRefused(with([](nlohmann::json& j) { j["cases"][1]["analysis"]["load_steps"] = 2.5; }),
                  {"cases[1].analysis.load_steps"});
    expectRefused(with([](nlohmann::json& j) { j["colour"] = "red"; }), {"colour: unknown key"});
    expectRefused(with([](nlohmann::json& j) { j["cases"][2]["colour"] = "red"; }),
                  {"cases[2].colour: unknown key"});
    expectRefused(with([](nlohmann::json& j) { j["active_case"] = 7; }), {"active_case"});
    expectRefused(with([](nlohmann::json& j) { j["spine"] = 1; }), {"spine: expected an object"});
    expectRefused(with([](nlohmann::json& j) { j["spine"]["subject"]["height_m"] = "tall"; }),
                  {"spine", "height_m"});
    expectRefused(with([](nlohmann::json& j) { j.erase("version"); }), {"version: missing"});
    expectRefused(with([](nlohmann::json& j) { j["format"] = "spinelab-case"; }),
                  {"format", "not a SpineLab project"});
    expectRefused(with([](nlohmann::json& j) {
                      j["sessions"] = nlohmann::json::array({{{"name", "s"}}});
                  }),
                  {"sessions[0].file: missing"});
    expectRefused(with([](nlohmann::json& j) {
                      j["snapshots"] = nlohmann::json::array({{{"name", "s"}, {"spine", 2}}});
                  }),
                  {"snapshots[0].spine: expected an object"});
}

TEST_F(ProjectFiles, UnfinishedCasesSaveAndOpenAndAreReportedByValidation) {
    Project p = defaultProject();
    p.cases[0].constraints.clear(); // under-constrained: the user is still editing
    const fs::path file = m_dir / "p.slproj";
    saveProject(file, p);
    const Project back = loadProject(file);
    EXPECT_TRUE(back.cases[0].constraints.empty());
    const std::vector<CaseProblem> problems = validateCase(caseForSolve(back, 0));
    EXPECT_TRUE(hasErrors(problems));
}

TEST_F(ProjectFiles, ShippedCasesComeFromTheCasesDirectory) {
    const fs::path shipped = defaultCasesDirectory();
    EXPECT_TRUE(fs::is_regular_file(shipped / "t1_forward_sweep.json"));
    // SPINELAB_CASES_DIR overrides it; a missing case is named.
    for (const char* f : {"t1_40N_pa.json", "prone_t12_press.json", "t1_forward_sweep.json"}) {
        fs::copy_file(shipped / f, m_dir / f);
    }
    std::string text = read(m_dir / "prone_t12_press.json");
    text.replace(text.find("Prone patient"), 13, "Patient prone");
    write("prone_t12_press.json", text);
    ::setenv("SPINELAB_CASES_DIR", m_dir.c_str(), 1);
    std::vector<SpineCase> cases;
    EXPECT_NO_THROW(cases = defaultLoadCases());
    fs::remove(m_dir / "t1_forward_sweep.json");
    try {
        defaultLoadCases();
        ADD_FAILURE() << "no error";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("t1_forward_sweep.json"), std::string::npos)
            << e.what();
    }
    ::unsetenv("SPINELAB_CASES_DIR");
    ASSERT_EQ(cases.size(), 3u);
    EXPECT_EQ(cases[1].name.substr(0, 13), "Patient prone");
}

TEST(Project, PathsNamesAndTimes) {
    EXPECT_EQ(resolveProjectPath("/a/b/knee.slproj", "s/1.rec"), fs::path("/a/b/s/1.rec"));
    EXPECT_EQ(resolveProjectPath("/a/b/knee.slproj", "/x/1.rec"), fs::path("/x/1.rec"));
    SpineCase c;
    c.name = "T1 40 N: posterior/anterior!";
    EXPECT_EQ(caseResultsBasename(c, 4), "t1_40_n_posterior_anterior");
    c.name = "***";
    EXPECT_EQ(caseResultsBasename(c, 4), "case5");
    c.outputBasename = "mine";
    EXPECT_EQ(caseResultsBasename(c, 4), "mine");
    const std::string t = utcTimestamp();
    ASSERT_EQ(t.size(), 20u) << t;
    EXPECT_EQ(t[4], '-');
    EXPECT_EQ(t[10], 'T');
    EXPECT_EQ(t.back(), 'Z');
    EXPECT_GE(std::stoi(t.substr(0, 4)), 2024);
}

} // namespace
} // namespace spine::engine

namespace spine::engine {
namespace {

TEST(ProjectRadiographs, StudyAndSideBendingRoundTripExactly) {
    Project p = defaultProject();
    p.radiographs.coronal.path = "/data/patient 7/ap.dcm";
    p.radiographs.coronal.width = 2048;
    p.radiographs.coronal.height = 4096;
    p.radiographs.coronal.pixelSpacingX = 0.000143;
    p.radiographs.coronal.pixelSpacingY = 0.000143;
    CalibrationMarker marker;
    marker.p0 = Eigen::Vector2d(100.25, 200.5);
    marker.p1 = Eigen::Vector2d(800.125, 200.75);
    marker.length = 0.1;
    p.radiographs.sagittal.path = "lateral.png";
    p.radiographs.sagittal.width = 1024;
    p.radiographs.sagittal.height = 2048;
    p.radiographs.sagittal.marker = marker;
    p.radiographs.topRowHeight = 0.8123456789;
    p.bending.mainThoracic = 0.3141592653589793 / 3.0;
    p.bending.thoracolumbarLumbar = 0.2617993877991494;
    const std::string text = projectToJson(p);
    const Project back = projectFromJson(text, "study.spinelab", {});
    EXPECT_EQ(projectToJson(back), text);
    EXPECT_EQ(back.radiographs.coronal.path, p.radiographs.coronal.path);
    EXPECT_EQ(back.radiographs.coronal.pixelSpacingX, p.radiographs.coronal.pixelSpacingX);
    ASSERT_TRUE(back.radiographs.sagittal.marker.has_value());
    EXPECT_EQ(back.radiographs.sagittal.marker->p1, marker.p1);
    EXPECT_EQ(back.radiographs.topRowHeight, p.radiographs.topRowHeight);
    EXPECT_FALSE(back.bending.proximalThoracic.has_value());
    EXPECT_EQ(back.bending.mainThoracic, p.bending.mainThoracic);
    EXPECT_EQ(back.bending.thoracolumbarLumbar, p.bending.thoracolumbarLumbar);

    // A wrong value is refused naming the field.
    std::string bad = text;
    const auto at = bad.find("\"main_thoracic\"");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, std::string("\"main_thoracic\"").size(), "\"main_thoracic\": \"steep\", \"x\"");
    try {
        projectFromJson(bad, "study.spinelab", {});
        FAIL() << "accepted a text bending angle";
    } catch (const ProjectFileError& e) {
        EXPECT_NE(std::string(e.what()).find("side_bending_cobb_rad"), std::string::npos)
            << e.what();
    }
}

ScannedSurfaceRef scannedRef(const std::string& level) {
    ScannedSurfaceRef ref;
    ref.level = level;
    ref.file = "/scans/patient 7/" + level + ".stl";
    ref.units = MeshUnits::Millimetres;
    ref.fileToLevel.rotation =
        Eigen::AngleAxisd(0.123456789, Eigen::Vector3d(0.3, -0.8, 0.52).normalized())
            .toRotationMatrix();
    ref.fileToLevel.translation = Eigen::Vector3d(0.0123456789, -1.0 / 3.0 * 1e-2, 7.1e-4);
    ref.fileBytes = 684084;
    ref.contentHash = 0xfedcba9876543210ULL;
    ref.imported = "2026-12-14T01:30:00Z";
    return ref;
}

TEST(ProjectScannedSurfaces, RoundTripExactly) {
    Project p = defaultProject();
    p.scannedSurfaces.push_back(scannedRef("L4"));
    p.scannedSurfaces.push_back(scannedRef("T8"));
    p.scannedSurfaces.back().fileToLevel.scale = 1.0 / 1.07;
    p.scannedSurfaces.back().units = MeshUnits::Metres;
    p.scannedSurfaces.back().file = "scans/t8.ply";
    const std::string text = projectToJson(p);
    const Project back = projectFromJson(text, "scans.spinelab", {});
    ASSERT_EQ(back.scannedSurfaces.size(), 2u);
    EXPECT_TRUE(back.scannedSurfaces[0] == p.scannedSurfaces[0]);
    EXPECT_TRUE(back.scannedSurfaces[1] == p.scannedSurfaces[1]);
    EXPECT_EQ(projectToJson(back), text);
    ASSERT_NE(findScannedSurface(back, "T8"), nullptr);
    EXPECT_EQ(findScannedSurface(back, "T8")->file, fs::path("scans/t8.ply"));
    EXPECT_EQ(findScannedSurface(back, "L5"), nullptr);
    // A project without scans writes no key (older readers of version 1 open it).
    EXPECT_EQ(projectToJson(defaultProject()).find("scanned_surfaces"), std::string::npos);
}

TEST(ProjectScannedSurfaces, BadReferencesAreRefusedNamingTheField) {
    Project p = defaultProject();
    p.scannedSurfaces.push_back(scannedRef("L4"));
    const std::string text = projectToJson(p);
    const auto refused = [&](const std::string& from, const std::string& to,
                             const std::string& field) {
        std::string bad = text;
        const auto at = bad.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        bad.replace(at, from.size(), to);
        try {
            projectFromJson(bad, "scans.spinelab", {});
            ADD_FAILURE() << "accepted " << to;
        } catch (const ProjectFileError& e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    };
    refused("\"level\": \"L4\"", "\"level\": \"L9\"", "scanned_surfaces[0].level");
    refused("\"units\": \"millimetres\"", "\"units\": \"furlongs\"", "scanned_surfaces[0].units");
    refused("\"scale\": 1.0", "\"scale\": -2.0", "scanned_surfaces[0].file_to_level.scale");
    refused("\"content_fnv1a64\": \"fedcba9876543210\"", "\"content_fnv1a64\": \"xyz\"",
            "scanned_surfaces[0].content_fnv1a64");
    refused("\"file_bytes\": 684084", "\"file_bytes\": -3", "scanned_surfaces[0].file_bytes");
    refused("\"rotation\": [", "\"rotation\": [2.0, ", "file_to_level.rotation");
    refused("\"repaired\": true", "\"repaired\": true, \"colour\": 1",
            "scanned_surfaces[0].colour");
    // Two scans of one level.
    Project twice = p;
    twice.scannedSurfaces.push_back(scannedRef("L4"));
    try {
        projectFromJson(projectToJson(twice), "scans.spinelab", {});
        ADD_FAILURE() << "accepted two scans of L4";
    } catch (const ProjectFileError& e) {
        EXPECT_NE(std::string(e.what()).find("scanned_surfaces[1].level"), std::string::npos)
            << e.what();
    }
}

TEST(ProjectFeParameters, TheProjectKeepsItsParameterSetExactlyAndItsSolvesUseIt) {
    Project p = defaultProject();
    const SpineFeParameters defaults = SpineFeParameters::loadDefault();
    EXPECT_EQ(p.feParameters, defaults);
    ASSERT_EQ(defaults.sources.size(), 3u);
    for (const FeDataSource& s : defaults.sources) {
        EXPECT_GT(s.fingerprint.bytes, 0u) << s.file;
        EXPECT_EQ(s.fingerprint, *fileFingerprint(defaultDataDirectory() / "fe" / s.file));
    }
    EXPECT_TRUE(defaults.changedSources(defaultDataDirectory() / "fe").empty());

    // A calibrated set: a stiffer T8-T9, values that are not short decimals.
    p.feParameters.discs.at("T8-T9").flexionExtension *= 2.0 / 3.0 * 3.1;
    p.feParameters.ligaments.at("L4-L5").ee = 1.0 / 3.0 * 1e5;
    p.feParameters.discPoisson = 0.1 + 0.2;
    ProjectLoadInfo info;
    const Project back = projectFromJson(projectToJson(p), "calibrated.spinelab", {}, &info);
    EXPECT_EQ(back.feParameters, p.feParameters); // bit for bit
    EXPECT_FALSE(info.parametersFromDataFiles);

    // Its solves use it: the T8-T9 disc beams are stiffer than with the defaults.
    const SpineCase c = caseForSolve(back, 0);
    ASSERT_TRUE(c.parameters.has_value());
    EXPECT_EQ(*c.parameters, p.feParameters);
    SpineCase withDefaults = c;
    withDefaults.parameters.reset();
    const SpineFeModel calibrated = buildCaseModel(c);
    const SpineFeModel standard = buildCaseModel(withDefaults);
    ASSERT_EQ(calibrated.spec.beams.size(), standard.spec.beams.size());
    int stiffer = 0;
    for (std::size_t i = 0; i < calibrated.spec.beams.size(); ++i) {
        const std::string& name = calibrated.spec.beams[i].name; // a disc's beams: "T8-T9/k"
        if (name.rfind("T8-T9/", 0) == 0) {
            stiffer += calibrated.spec.beams[i].E > standard.spec.beams[i].E * 1.5 ? 1 : 0;
        } else if (name.find('/') != std::string::npos) {
            EXPECT_EQ(calibrated.spec.beams[i].E, standard.spec.beams[i].E) << name;
        }
    }
    EXPECT_GT(stiffer, 0);
}

TEST(ProjectFeParameters, AProjectWithoutParametersTakesTheDataFilesAndBadValuesAreRefused) {
    Project p = defaultProject();
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(projectToJson(p));
    ASSERT_TRUE(j.contains("fe_parameters"));
    j.erase("fe_parameters");
    ProjectLoadInfo info;
    const Project old = projectFromJson(j.dump(2), "old.spinelab", {}, &info);
    EXPECT_TRUE(info.parametersFromDataFiles);
    EXPECT_EQ(old.feParameters, SpineFeParameters::loadDefault());

    const std::string text = projectToJson(p);
    auto refused = [&](const std::string& from, const std::string& to, const std::string& field) {
        std::string bad = text;
        const auto at = bad.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        bad.replace(at, from.size(), to);
        try {
            projectFromJson(bad, "bad.spinelab", {});
            ADD_FAILURE() << "accepted " << to;
        } catch (const ProjectFileError& e) {
            EXPECT_NE(std::string(e.what()).find("bad.spinelab: " + field), std::string::npos)
                << e.what();
        }
    };
    refused("\"disc_poisson_ratio\": ", "\"disc_poisson_ratio\": 0.7, \"x\": ", "fe_parameters.x");
    refused("\"flexion_extension_Nm_per_rad\": ", "\"flexion_extension_Nm_per_rad\": -",
            "fe_parameters.discs.C1-C2.flexion_extension_Nm_per_rad");
    refused("\"elements_per_disc\": 28", "\"elements_per_disc\": 0.5",
            "fe_parameters.elements_per_disc");
    refused("\"content_fnv1a64\": \"", "\"content_fnv1a64\": \"z",
            "fe_parameters.sources[0].content_fnv1a64");
}

} // namespace
} // namespace spine::engine
