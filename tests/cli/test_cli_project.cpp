// spinelab-cli new-project, cases and run, in-process: `run` writes the same numbers as the
// engine's solveSpineCase on caseForSolve of the same project, never overwrites without --force,
// and refuses a case that validation finds wrong.
#include "cli_test_support.h"

#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_results_io.h"
#include "engine/cases/case_validation.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace spine;
using spine::tests::cli;
using spine::tests::CliRun;
using spine::tests::readFile;

namespace {

std::vector<std::vector<std::string>> csv(const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(readFile(p));
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::istringstream l(line);
        std::string cell;
        while (std::getline(l, cell, ',')) {
            cells.push_back(cell);
        }
        rows.push_back(cells);
    }
    return rows;
}

class CliProject : public tests::CliTestDirectory {
protected:
    CliProject() : CliTestDirectory("spinelab-cli-project-") {}
};

} // namespace

TEST_F(CliProject, NewProjectWritesTheDefaultProjectAndRefusesToOverwrite) {
    const fs::path file = m_dir / "p.slproj";
    const CliRun made = cli({"new-project", file.string()});
    ASSERT_EQ(made.rc, 0) << made.err;
    const engine::Project p = engine::loadProject(file);
    const engine::Project d = engine::defaultProject();
    EXPECT_EQ(engine::projectToJson(p), engine::projectToJson(d));

    const std::string before = readFile(file);
    const CliRun again = cli({"new-project", file.string()});
    EXPECT_EQ(again.rc, 1);
    EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
    EXPECT_EQ(readFile(file), before);

    // With a patient's spine, and --force.
    engine::SpineSpec spine = engine::defaultSpineSpec();
    spine.subject.height = 1.55;
    const fs::path spineFile = m_dir / "patient.json";
    engine::saveSpecJson(spineFile, spine);
    const CliRun forced =
        cli({"new-project", file.string(), "--spine", spineFile.string(), "--force"});
    ASSERT_EQ(forced.rc, 0) << forced.err;
    EXPECT_EQ(engine::specToJson(engine::loadProject(file).spine), engine::specToJson(spine));

    EXPECT_EQ(cli({"new-project"}).rc, 2);
    EXPECT_EQ(cli({"new-project", (m_dir / "q.slproj").string(), "--spine",
                   (m_dir / "none.json").string()})
                  .rc,
              2);
    EXPECT_FALSE(fs::exists(m_dir / "q.slproj"));
}

TEST_F(CliProject, CasesListsTheLoadCasesWithTheirProblems) {
    const fs::path file = m_dir / "p.slproj";
    engine::Project p = engine::defaultProject();
    p.cases[1].constraints.clear();
    engine::saveProject(file, p);
    const CliRun r = cli({"cases", file.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    for (const engine::SpineCase& c : p.cases) {
        EXPECT_NE(r.out.find(c.name), std::string::npos) << r.out;
    }
    EXPECT_NE(r.out.find("ok"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("6 error(s)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("translate freely along X"), std::string::npos) << r.out;
    EXPECT_EQ(cli({"cases", (m_dir / "missing.slproj").string()}).rc, 2);

    // --json: the same, with every problem as the engine's validation gives it.
    const CliRun j = cli({"cases", file.string(), "--json"});
    ASSERT_EQ(j.rc, 0) << j.err;
    const auto doc = nlohmann::json::parse(j.out);
    ASSERT_EQ(doc["cases"].size(), p.cases.size());
    const auto& second = doc["cases"][1];
    EXPECT_EQ(second["number"], 2);
    EXPECT_EQ(second["name"], p.cases[1].name);
    const std::vector<engine::CaseProblem> problems =
        engine::validateCase(engine::caseForSolve(p, 1, "p.slproj"));
    ASSERT_EQ(second["problems"].size(), problems.size());
    for (std::size_t i = 0; i < problems.size(); ++i) {
        EXPECT_EQ(second["problems"][i]["message"], problems[i].message);
        EXPECT_EQ(second["problems"][i]["dof"], engine::caseDofName(problems[i].dof));
    }
    EXPECT_TRUE(doc["cases"][0]["problems"].empty());
    EXPECT_EQ(doc["cases"][0]["active"], true);
}

TEST_F(CliProject, RunWritesTheEngineSolutionAndDoesNotOverwrite) {
    const fs::path file = m_dir / "p.slproj";
    ASSERT_EQ(cli({"new-project", file.string()}).rc, 0);
    const fs::path out = m_dir / "results";
    const CliRun r = cli({"run", file.string(), "--case", "2", "--output", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;

    // The same case solved by the engine directly.
    const engine::Project p = engine::loadProject(file);
    const engine::SpineCase c = engine::caseForSolve(p, 1, "p.slproj");
    const engine::CaseOutcome o = engine::solveSpineCase(c);
    ASSERT_TRUE(o.report.ok());
    const engine::CaseOutputPaths paths = engine::caseOutputPaths(c, out);
    for (const fs::path& f : paths.all()) {
        EXPECT_TRUE(fs::exists(f)) << f;
    }
    const auto rows = csv(paths.csv);
    const std::size_t nv = o.frames[0].results.vertebrae.size();
    ASSERT_EQ(rows.size(), 1 + o.frames.size() * nv);
    for (std::size_t f = 0; f < o.frames.size(); ++f) {
        for (std::size_t v = 0; v < nv; ++v) {
            const auto& row = rows[1 + f * nv + v];
            const engine::VertebraResult& x = o.frames[f].results.vertebrae[v];
            EXPECT_EQ(row[3], x.name);
            EXPECT_EQ(std::stod(row[7]), 1e3 * x.translation.x());
            EXPECT_EQ(std::stod(row[8]), 1e3 * x.translation.y());
            EXPECT_EQ(std::stod(row[9]), 1e3 * x.translation.z());
        }
    }
    EXPECT_EQ(readFile(paths.json), engine::resultsToJson(c, o));
    EXPECT_EQ(readFile(paths.discs), engine::discsToCsv(o));
    EXPECT_EQ(readFile(paths.reactions), engine::reactionsToCsv(o));
    EXPECT_EQ(readFile(paths.sweep), engine::sweepToCsv(c, o));

    // Again: refused, files untouched; with --force: written.
    std::ofstream(paths.discs, std::ios::trunc) << "mine";
    const CliRun again = cli({"run", file.string(), "--case", "2", "--output", out.string()});
    EXPECT_EQ(again.rc, 1);
    EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
    EXPECT_EQ(readFile(paths.discs), "mine");
    const CliRun forced = cli({"run", file.string(), "--case", "Prone patient, press on T12",
                               "--output", out.string(), "--force"});
    EXPECT_EQ(forced.rc, 0) << forced.err;
    EXPECT_EQ(readFile(paths.discs), engine::discsToCsv(o));
}

TEST_F(CliProject, RunSweepGivesTranslationVersusForce) {
    const fs::path file = m_dir / "p.slproj";
    ASSERT_EQ(cli({"new-project", file.string()}).rc, 0);
    const CliRun r = cli({"run", file.string(), "--case", "Increasing forward force on T1",
                          "--output", m_dir.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto rows = csv(m_dir / "t1_forward_sweep_sweep.csv");
    ASSERT_EQ(rows.size(), 22u); // header, unloaded frame, 20 load steps
    EXPECT_EQ(rows[0][3], "force_N");
    EXPECT_EQ(rows[0][4], "T1_ux_mm");
    EXPECT_EQ(std::stod(rows[21][3]), 40.0);
    EXPECT_GT(std::stod(rows[21][4]), std::stod(rows[11][4]));
}

TEST_F(CliProject, RunRefusesACaseWithErrorsAndWritesNothing) {
    const fs::path file = m_dir / "p.slproj";
    engine::Project p = engine::defaultProject();
    p.cases[0].constraints.clear();
    p.cases[0].constraints.push_back({});
    p.cases[0].constraints[0].level = "L3";
    p.cases[0].constraints[0].fixed = {true, true, true, false, false, false};
    engine::saveProject(file, p);
    const fs::path out = m_dir / "results";
    const CliRun r = cli({"run", file.string(), "--output", out.string()});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("rotate freely about the vertical axis (Y; axial rotation) through L3"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(cli({"run", file.string(), "--case", "nine"}).rc, 2);
    EXPECT_EQ(cli({"run", file.string(), "--case", "1", "--all"}).rc, 2);
    EXPECT_EQ(cli({"run"}).rc, 2);
}
