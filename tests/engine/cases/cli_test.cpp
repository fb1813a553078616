// spinelab-cli solve / export-model run as a separate process on the shipped case and on bad case
// files: output files exist and equal the in-process solve; bad files exit 2 naming the field.
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_case.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#ifndef SPINELAB_CLI
#error "SPINELAB_CLI must name the spinelab-cli executable"
#endif

namespace spine::engine {
namespace {

std::filesystem::path casesDir() {
    return defaultDataDirectory().parent_path() / "cases";
}

std::filesystem::path scratch(const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() /
                   ("spinelab_cli_test_" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

std::string readText(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// Runs spinelab-cli with the arguments; returns the exit status, stderr in `err`.
int runCli(const std::string& args, const std::filesystem::path& dir, std::string& err) {
    const std::filesystem::path errFile = dir / "stderr.txt";
    const std::string cmd = std::string("\"") + SPINELAB_CLI + "\" " + args + " > \"" +
                            (dir / "stdout.txt").string() + "\" 2> \"" + errFile.string() + "\"";
    const int status = std::system(cmd.c_str());
    err = readText(errFile);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliSolve, ShippedCaseWritesResultsEqualToTheInProcessSolve) {
    const auto dir = scratch("solve");
    const std::filesystem::path casePath = casesDir() / "t1_40N_pa.json";
    std::string err;
    ASSERT_EQ(runCli("solve \"" + casePath.string() + "\" -o \"" + dir.string() + "\"", dir, err),
              0)
        << err;
    ASSERT_TRUE(std::filesystem::exists(dir / "t1_40N_pa.csv"));
    ASSERT_TRUE(std::filesystem::exists(dir / "t1_40N_pa.json"));
    for (const char* extra :
         {"t1_40N_pa_discs.csv", "t1_40N_pa_reactions.csv", "t1_40N_pa_sweep.csv"}) {
        EXPECT_TRUE(std::filesystem::exists(dir / extra)) << extra;
    }
    const std::string table = readText(dir / "stdout.txt");
    EXPECT_NE(table.find("T12"), std::string::npos) << table;

    const CaseOutcome o = solveSpineCase(loadSpineCase(casePath));
    ASSERT_TRUE(o.report.ok());
    const nlohmann::json j = nlohmann::json::parse(readText(dir / "t1_40N_pa.json"));
    EXPECT_EQ(j["status"], "converged");
    ASSERT_EQ(j["frames"].size(), o.frames.size());
    const auto& last = j["frames"].back()["vertebrae"];
    const SpineResults& r = o.frames.back().results;
    ASSERT_EQ(last.size(), r.vertebrae.size());
    for (std::size_t i = 0; i < r.vertebrae.size(); ++i) {
        EXPECT_EQ(last[i]["level"], r.vertebrae[i].name);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(last[i]["translation_mm"][k].get<double>(),
                        1e3 * r.vertebrae[i].translation(k), 1e-9)
                << r.vertebrae[i].name;
        }
    }
    // The CSV: a header and one row per vertebra and frame.
    const std::string csv = readText(dir / "t1_40N_pa.csv");
    const auto rows = static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n'));
    EXPECT_EQ(rows, 1 + o.frames.size() * r.vertebrae.size());
    EXPECT_EQ(csv.rfind("step,time_s,load_scale,level,", 0), 0u);
}

TEST(CliSolve, BadCaseFilesExitWithStatusTwoNamingTheField) {
    const auto dir = scratch("bad");
    const std::pair<const char*, const char*> bad[] = {
        {R"({"format": "spinelab-case", "boundary_conditions": [{"preset": "pelvis_fixed"}],
             "loads": [{"type": "force", "level": "T1", "force_N": "forty"}]})",
         "loads[0].force_N"},
        {R"({"format": "spinelab-case", "boundary_conditions": [{"preset": "pelvis_fixed"}],
             "analysis": {"type": "quasi"}})",
         "analysis.type"},
        {R"({"format": "spinelab-case", "boundary_conditions": [{"preset": "standing"}]})",
         "boundary_conditions[0].preset"},
        {R"({"format": "spinelab-case", "boundary_conditions": []})", "under-constrained"},
        {R"({"format": "spinelab-case", "boundary_conditions": [{"level": "L3", "fixed": ["x", "y", "z"]}],
             "loads": [{"type": "force", "level": "T1", "force_N": [1, 0, 0]}]})",
         "rotate freely about the vertical axis (Y; axial rotation) through L3"},
    };
    int i = 0;
    for (const auto& [text, field] : bad) {
        const auto file = dir / ("bad" + std::to_string(i++) + ".json");
        std::ofstream(file) << text;
        std::string err;
        EXPECT_EQ(runCli("solve \"" + file.string() + "\" -o \"" + dir.string() + "\"", dir, err),
                  2)
            << err;
        EXPECT_NE(err.find(field), std::string::npos) << "expected '" << field << "' in: " << err;
        EXPECT_FALSE(std::filesystem::exists(dir / (file.stem().string() + ".csv")));
    }
    std::string err;
    EXPECT_EQ(runCli("solve \"" + (dir / "missing.json").string() + "\"", dir, err), 2);
    EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
    EXPECT_EQ(runCli("solve", dir, err), 2); // usage
}

TEST(CliExportModel, WritesTheCompiledModel) {
    const auto dir = scratch("export");
    const auto file = dir / "model.json";
    std::string err;
    ASSERT_EQ(runCli("export-model \"" + (casesDir() / "prone_t12_press.json").string() +
                         "\" -o \"" + file.string() + "\"",
                     dir, err),
              0)
        << err;
    const nlohmann::json j = nlohmann::json::parse(readText(file));
    EXPECT_EQ(j["format"], "spinelab-fe-model");
    const SpineFeModel m = buildCaseModel(loadSpineCase(casesDir() / "prone_t12_press.json"));
    EXPECT_EQ(j["nodes"].size(), m.spec.nodes.size());
    EXPECT_EQ(j["beams"].size(), m.spec.beams.size());
    EXPECT_EQ(j["trusses"].size(), m.spec.trusses.size());
    EXPECT_EQ(j["boundary_conditions"].size(), 2u);
    EXPECT_EQ(j["rigid_groups"].size(), m.bodies.size());
    for (const char* k : {"A", "Iy", "Iz", "J", "E", "G", "axis1", "axis2", "axis3"}) {
        EXPECT_TRUE(j["beams"][0].contains(k)) << k;
    }
}

} // namespace
} // namespace spine::engine
