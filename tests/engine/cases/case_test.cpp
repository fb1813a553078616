// Case files (resources/cases, docs/fe.md): the shipped cases solve and balance, bad files are
// refused naming the field, the follower load is self-equilibrated, and the exported model JSON
// reproduces the solution when rebuilt from the file alone.
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_results_io.h"
#include "engine/cases/spine_case.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace spine::engine {
namespace {

std::filesystem::path casesDir() {
    return defaultDataDirectory().parent_path() / "cases";
}

const VertebraResult& level(const SpineResults& r, const std::string& name) {
    for (const VertebraResult& v : r.vertebrae) {
        if (v.name == name) {
            return v;
        }
    }
    throw std::out_of_range(name);
}

TEST(SpineCase, ShippedT1FortyNewtonCaseSolvesAndBalances) {
    const SpineCase c = loadSpineCase(casesDir() / "t1_40N_pa.json");
    EXPECT_EQ(c.analysis, CaseAnalysis::Static);
    const CaseOutcome o = solveSpineCase(c);
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    ASSERT_EQ(o.frames.size(), 11u); // initial + 10 load steps
    const SpineResults& r = o.frames.back().results;
    ASSERT_EQ(r.reactions.size(), 1u);
    EXPECT_NEAR(r.reactions[0].force.x(), -40.0, 1e-6 * 40);
    EXPECT_GT(level(r, "T1").translation.x(), 0.005);
    // Load steps: the T1 displacement grows with the load.
    for (std::size_t k = 1; k < o.frames.size(); ++k) {
        EXPECT_GT(level(o.frames[k].results, "T1").translation.x(),
                  level(o.frames[k - 1].results, "T1").translation.x());
    }
}

TEST(SpineCase, ShippedProneCaseHoldsT1HorizontallyAndBalances) {
    const CaseOutcome o = solveSpineCase(loadSpineCase(casesDir() / "prone_t12_press.json"));
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    const SpineResults& r = o.frames.back().results;
    EXPECT_NEAR(level(r, "T1").translation.x(), 0.0, 1e-12);
    EXPECT_NEAR(level(r, "T1").translation.z(), 0.0, 1e-12);
    EXPECT_GT(level(r, "T12").translation.x(), 1e-4); // pressed towards the table
    ASSERT_EQ(r.reactions.size(), 2u);
    double fx = 0;
    for (const ReactionResult& q : r.reactions) {
        fx += q.force.x();
    }
    EXPECT_NEAR(fx, -40.0, 1e-6 * 40); // T1 support + pelvis balance the press
}

TEST(SpineCase, BadCaseFilesAreRefusedNamingTheField) {
    const std::string head =
        R"({"format": "spinelab-case", "boundary_conditions": [{"preset": "pelvis_fixed"}], )";
    const std::vector<std::pair<std::string, std::string>> bad = {
        {R"({"format": "other"})", "format"},
        {R"({"format": "spinelab-case"})", "boundary_conditions"},
        {head + R"("loads": [{"type": "force", "level": "T1", "force_N": [40, 0]}]})",
         "loads[0].force_N"},
        {head + R"("loads": [{"type": "force", "level": "T99", "force_N": [40, 0, 0]}]})",
         "loads[0].level"},
        {head + R"("loads": [{"type": "push", "level": "T1"}]})", "loads[0].type"},
        {head +
             R"("loads": [{"type": "force", "level": "T1", "point": "F", "force_N": [1, 0, 0]}]})",
         "loads[0].point"},
        {head + R"("analysis": {"type": "static", "load_steps": 0}})", "analysis.load_steps"},
        {head + R"("analysis": {"type": "dynamic", "integrator": "rk4"}})", "analysis.integrator"},
        {head + R"("analysis": {"type": "static", "dt_s": 0.001}})", "analysis.dt_s"},
        {head + R"("model": {"top_level": "X3"}})", "model"},
        {head + R"("colour": "red"})", "colour"},
        {R"({"format": "spinelab-case", "boundary_conditions": [{"level": "L3", "fixed": ["x", "q"]}]})",
         "boundary_conditions[0].fixed[1]"},
        {R"({"format": "spinelab-case", "boundary_conditions": [{"level": "Pelvis", "fixed": ["x"], "values": {"y_mm": 1}}]})",
         "boundary_conditions[0].values.y_mm"},
        {R"({"format": "spinelab-case", "boundary_conditions": []})", "boundary_conditions"},
        {R"({"format": "spinelab-case", "spine": {"file": "no_such_spine.json"}, "boundary_conditions": []})",
         "spine.file"},
        {"{ not json", "not valid JSON"},
    };
    for (const auto& [text, field] : bad) {
        try {
            const SpineCase c = parseSpineCase(text, "bad.json", casesDir());
            solveSpineCase(c);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const CaseFileError& e) {
            const std::string w = e.what();
            EXPECT_NE(w.find("bad.json"), std::string::npos) << w;
            EXPECT_NE(w.find(field), std::string::npos) << "expected '" << field << "' in: " << w;
        }
    }
}

// A follower load is internal to the spine (a cable of constant tension through the vertebral
// centres): the pelvis reaction vanishes and every disc it spans carries the compression.
TEST(SpineCase, FollowerLoadIsSelfEquilibratedAndCompressesTheDiscs) {
    const std::string text = R"({"format": "spinelab-case",
        "boundary_conditions": [{"preset": "pelvis_fixed"}],
        "loads": [{"type": "follower_load", "from": "T1", "to": "Sacrum", "force_N": 100}]})";
    const CaseOutcome o = solveSpineCase(parseSpineCase(text, "follower.json", casesDir()));
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    const SpineResults& r = o.frames.back().results;
    EXPECT_LT(r.reactions[0].force.norm(), 1e-6 * 100);
    for (const DiscResult& d : r.discs) {
        // The line of centres is within a few degrees of the disc axis.
        EXPECT_LT(d.axialForce, -85.0) << d.name;
        EXPECT_GT(d.axialForce, -100.5) << d.name;
    }
}

// The export is complete: a model rebuilt only from the JSON file gives the same solution.
TEST(SpineCase, ExportedModelJsonReproducesTheSolution) {
    const SpineCase c = loadSpineCase(casesDir() / "t1_40N_pa.json");
    const SpineFeModel spine = buildCaseModel(c);
    const auto model = FeModel::compile(spine.spec);
    const nlohmann::json j = nlohmann::json::parse(modelToJson(spine, *model, &c));
    EXPECT_EQ(j["format"], "spinelab-fe-model");
    EXPECT_EQ(j["units"]["length"], "m");
    auto v3 = [](const nlohmann::json& a) {
        return Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    };
    FeModelSpec s;
    for (const auto& n : j["nodes"]) {
        FeNodeSpec ns;
        ns.position = v3(n["position"]);
        for (int r = 0; r < 3; ++r) {
            ns.orientation.row(r) = v3(n["orientation"][r]).transpose();
        }
        ns.mass = n["mass"];
        s.addNode(ns);
    }
    for (const auto& b : j["beams"]) {
        FeBeamSpec bs;
        bs.a.node = b["a"]["node"];
        bs.a.point = v3(b["a"]["point"]);
        bs.b.node = b["b"]["node"];
        bs.b.point = v3(b["b"]["point"]);
        bs.E = b["E"];
        bs.G = b["G"];
        bs.A = b["A"];
        bs.Iy = b["Iy"];
        bs.Iz = b["Iz"];
        bs.J = b["J"];
        bs.shearCoefficient = b["kappa"];
        bs.axis2 = v3(b["axis2"]);
        s.beams.push_back(bs);
    }
    for (const auto& t : j["trusses"]) {
        FeTrussSpec ts;
        ts.a.node = t["a"]["node"];
        ts.a.point = v3(t["a"]["point"]);
        ts.b.node = t["b"]["node"];
        ts.b.point = v3(t["b"]["point"]);
        ts.EA = t["EA"];
        ts.restLength = t["rest_length"];
        ts.tensionOnly = t["tension_only"];
        ts.toeStrain = t["toe_strain"];
        ts.pretension = t["pretension"];
        s.trusses.push_back(ts);
    }
    for (const auto& b : j["boundary_conditions"]) {
        FeConstraintSpec cs;
        cs.node = b["node"];
        for (int k = 0; k < 6; ++k) {
            cs.fixed[static_cast<std::size_t>(k)] = b["fixed"][k];
            cs.value[static_cast<std::size_t>(k)] = b["values"][k];
        }
        s.constraints.push_back(cs);
    }
    for (const auto& f : j["loads"]["forces"]) {
        FeForceSpec fs;
        fs.at.node = f["node"];
        fs.at.point = v3(f["point"]);
        fs.force = v3(f["force"]);
        fs.follower = f["follower"];
        s.forces.push_back(fs);
    }
    ASSERT_EQ(s.nodes.size(), spine.spec.nodes.size());
    const auto rebuilt = FeModel::compile(s);
    FeState a = FeState::initial(*model, 0.0);
    FeState b = FeState::initial(*rebuilt, 0.0);
    FeWorkspace wa(*model);
    FeWorkspace wb(*rebuilt);
    ASSERT_TRUE(FeStaticSolver::solve(*model, a, wa, 1.0).ok());
    ASSERT_TRUE(FeStaticSolver::solve(*rebuilt, b, wb, 1.0).ok());
    const auto t1 = static_cast<std::size_t>(spine.nodeOf("T1"));
    EXPECT_NEAR((a.u[t1] - b.u[t1]).norm(), 0.0, 1e-6 * a.u[t1].norm());
}

} // namespace
} // namespace spine::engine

namespace spine::engine {
namespace {

// A case written by caseToJson and read back from a file solves to exactly the same numbers as
// the case in memory (values with no exact mm text go through the "_si" keys).
TEST(SpineCase, WrittenCaseFileSolvesExactlyAsTheCaseInMemory) {
    SpineCase c = loadSpineCase(casesDir() / "prone_t12_press.json");
    c.model.elementsPerDisc = 4;
    c.loadSteps = 3;
    c.loads[0].offset = Eigen::Vector3d(0.0018824790008318579, 0.0, -0.00123);
    CaseConstraint k;
    k.level = "L3";
    k.fixed[2] = true;
    k.value[2] = 0.0003;
    c.constraints.push_back(k);
    c.gravity = Eigen::Vector3d(0, -9.81, 0);
    renumberCaseFields(c);
    const std::string text = caseToJson(c);
    EXPECT_NE(text.find("\"offset_mm_si\""), std::string::npos) << text;
    const auto file = std::filesystem::temp_directory_path() /
                      ("spinelab_case_written_" + std::to_string(::getpid()) + ".json");
    std::ofstream(file, std::ios::binary) << text;
    const SpineCase back = loadSpineCase(file);
    std::filesystem::remove(file);
    EXPECT_TRUE(caseDifferences(c, back, true).empty());
    const CaseOutcome a = solveSpineCase(c);
    const CaseOutcome b = solveSpineCase(back);
    ASSERT_TRUE(a.report.ok()) << a.report.message;
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (std::size_t v = 0; v < a.frames.back().results.vertebrae.size(); ++v) {
        EXPECT_EQ(a.frames.back().results.vertebrae[v].translation,
                  b.frames.back().results.vertebrae[v].translation);
    }
}

} // namespace
} // namespace spine::engine
