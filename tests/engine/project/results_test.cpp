// Solve control (progress, cancel after k steps keeping the frames) and the result tables (discs,
// reactions, sweep CSV) read back against the solver's own results.
#include "engine/cases/case_results_io.h"
#include "engine/cases/spine_case.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>

#include <atomic>
#include <sstream>
#include <string>
#include <vector>

namespace spine::engine {
namespace {

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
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

SpineCase shipped(const std::string& name) {
    for (const SpineCase& c : defaultLoadCases()) {
        if (c.name == name) {
            return c;
        }
    }
    throw std::out_of_range(name);
}

const char* const kT1Case = "T1 40 N posterior-anterior, pelvis fixed";
const char* const kSweepCase = "Increasing forward force on T1";

TEST(SolveControl, CancelAfterThreeStaticStepsKeepsTheFramesSoFar) {
    const SpineCase c = shipped(kT1Case);
    const CaseOutcome full = solveSpineCase(c);
    ASSERT_TRUE(full.report.ok()) << full.report.message;

    std::atomic<bool> cancel{false};
    std::vector<std::pair<int, int>> seen;
    std::vector<std::string> stages;
    SolveControl control;
    control.cancel = &cancel;
    control.progress = [&](int done, int total, const std::string& stage) {
        seen.emplace_back(done, total);
        stages.push_back(stage);
        if (done == 3) {
            cancel = true;
        }
    };
    const CaseOutcome o = solveSpineCase(c, control);
    EXPECT_EQ(o.report.status, FeStatus::Cancelled);
    EXPECT_EQ(o.report.message, "cancelled after step 3 of 10");
    EXPECT_FALSE(o.report.ok());
    ASSERT_EQ(o.frames.size(), 4u); // the initial frame and three load steps
    for (std::size_t k = 0; k < o.frames.size(); ++k) {
        ASSERT_EQ(o.frames[k].results.vertebrae.size(), full.frames[k].results.vertebrae.size());
        for (std::size_t v = 0; v < o.frames[k].results.vertebrae.size(); ++v) {
            EXPECT_EQ(o.frames[k].results.vertebrae[v].translation,
                      full.frames[k].results.vertebrae[v].translation);
        }
    }
    ASSERT_GE(seen.size(), 4u);
    EXPECT_EQ(stages.front(), "building the model");
    EXPECT_EQ(stages.back(), "load step 3 of 10");
    for (std::size_t i = 1; i < seen.size(); ++i) {
        EXPECT_GE(seen[i].first, seen[i - 1].first);
        EXPECT_EQ(seen[i].second, 10);
    }
}

TEST(SolveControl, ProgressReachesTheTotalAndCancelStopsADynamicSolve) {
    SpineCase c = shipped(kT1Case);
    c.analysis = CaseAnalysis::Implicit;
    c.dt = 1e-3;
    c.duration = 0.01; // 10 time steps
    c.rampTime = 0.005;
    c.model.elementsPerDisc = 4;
    std::vector<int> done;
    SolveControl control;
    control.progress = [&](int d, int total, const std::string&) {
        EXPECT_EQ(total, 10);
        done.push_back(d);
    };
    const CaseOutcome o = solveSpineCase(c, control);
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    ASSERT_FALSE(done.empty());
    EXPECT_EQ(done.back(), 10);

    std::atomic<bool> cancel{false};
    control.cancel = &cancel;
    control.progress = [&](int d, int, const std::string&) {
        if (d == 3) {
            cancel = true;
        }
    };
    const CaseOutcome stopped = solveSpineCase(c, control);
    EXPECT_EQ(stopped.report.status, FeStatus::Cancelled);
    EXPECT_EQ(stopped.report.message, "cancelled after step 3 of 10");
    EXPECT_EQ(stopped.report.increments, 3);
    EXPECT_EQ(std::string(feStatusName(stopped.report.status)), "cancelled");
}

TEST(ResultTables, SweepGivesTranslationAgainstForce) {
    const SpineCase c = shipped(kSweepCase);
    EXPECT_EQ(c.loadSteps, 20);
    const CaseOutcome o = solveSpineCase(c);
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    ASSERT_EQ(o.frames.size(), 21u);
    const auto rows = parseCsv(sweepToCsv(c, o, {"T1", "T6"}));
    ASSERT_EQ(rows.size(), 22u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "time_s", "load_scale", "force_N",
                                                 "T1_ux_mm", "T1_uy_mm", "T1_uz_mm", "T6_ux_mm",
                                                 "T6_uy_mm", "T6_uz_mm"}));
    const double fmax = caseForceResultant(c).norm();
    EXPECT_EQ(fmax, 40.0);
    double previous = -1;
    for (std::size_t k = 0; k < o.frames.size(); ++k) {
        const auto& r = rows[k + 1];
        const CaseFrame& f = o.frames[k];
        EXPECT_EQ(std::stoi(r[0]), f.step);
        EXPECT_EQ(std::stod(r[3]), f.loadScale * fmax);
        EXPECT_NEAR(std::stod(r[3]), 2.0 * static_cast<double>(k), 1e-12);
        const VertebraResult& t1 = f.results.vertebrae.front();
        ASSERT_EQ(t1.name, "T1");
        EXPECT_EQ(std::stod(r[4]), 1e3 * t1.translation.x());
        EXPECT_EQ(std::stod(r[5]), 1e3 * t1.translation.y());
        EXPECT_GT(std::stod(r[4]), previous); // forward force pushes T1 forward, more and more
        previous = std::stod(r[4]);
    }
    // Default levels: every vertebra.
    const CaseSweep all = caseSweep(c, o);
    EXPECT_EQ(all.levels.size(), o.frames[0].results.vertebrae.size());
    EXPECT_THROW(caseSweep(c, o, {"T99"}), std::invalid_argument);
}

TEST(ResultTables, DiscAndReactionTablesEqualTheResults) {
    const SpineCase c = shipped(kT1Case);
    const CaseOutcome o = solveSpineCase(c);
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    const auto discs = parseCsv(discsToCsv(o));
    const std::size_t nd = o.frames[0].results.discs.size();
    ASSERT_EQ(discs.size(), 1 + o.frames.size() * nd);
    EXPECT_EQ(discs[0][4], "axial_N");
    const CaseFrame& last = o.frames.back();
    for (std::size_t d = 0; d < nd; ++d) {
        const auto& r = discs[1 + (o.frames.size() - 1) * nd + d];
        const DiscResult& x = last.results.discs[d];
        EXPECT_EQ(r[3], x.name);
        EXPECT_EQ(std::stod(r[4]), x.axialForce);
        EXPECT_EQ(std::stod(r[5]), x.shearAnterior);
        EXPECT_EQ(std::stod(r[9]), x.flexionMoment);
    }
    const auto reactions = parseCsv(reactionsToCsv(o));
    ASSERT_EQ(reactions.size(), 1 + o.frames.size()); // one support: the pelvis
    const auto& r = reactions.back();
    EXPECT_EQ(r[3], "Pelvis");
    EXPECT_NEAR(std::stod(r[4]), -40.0, 1e-6); // balances the 40 N on T1
    EXPECT_EQ(std::stod(r[9]), last.results.reactions[0].moment.z());
}

} // namespace
} // namespace spine::engine
