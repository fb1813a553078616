// spinelab-cli customise and measure, run in-process and checked against the engine.
#include "cli_test_support.h"

#include "engine/anatomy/measures.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <numbers>

namespace fs = std::filesystem;
using namespace spine;
using spine::tests::cli;
using spine::tests::CliRun;

namespace {

class CliAnatomy : public tests::CliTestDirectory {
protected:
    CliAnatomy() : CliTestDirectory("spinelab-cli-") {}
};

constexpr double kDeg = std::numbers::pi / 180.0;

} // namespace

TEST_F(CliAnatomy, CustomiseWritesASpineThatMeasuresAsRequested) {
    const fs::path file = m_dir / "patient.json";
    const CliRun made =
        cli({"customise", "--height", "1.60", "--mass", "55", "--sex", "female", "--kyphosis", "50",
             "--curve", "T5:T8:T12:45:right:15:0.3", "--output", file.string()});
    ASSERT_EQ(made.rc, 0) << made.err;
    ASSERT_TRUE(fs::exists(file));

    const engine::SpineSpec spec = engine::loadSpecJson(file);
    EXPECT_DOUBLE_EQ(spec.subject.height, 1.60);
    EXPECT_EQ(spec.subject.sex, engine::Sex::Female);
    ASSERT_EQ(spec.coronalCurves.size(), 1u);

    const CliRun measured = cli({"measure", file.string(), "--json"});
    ASSERT_EQ(measured.rc, 0) << measured.err;
    const auto j = nlohmann::json::parse(measured.out);
    ASSERT_EQ(j["coronal_curves"].size(), 1u);
    const auto& c = j["coronal_curves"][0];
    EXPECT_EQ(c["upper_end"], "T5");
    EXPECT_EQ(c["lower_end"], "T12");
    EXPECT_EQ(c["convexity"], "right");
    EXPECT_NEAR(c["cobb_deg"].get<double>(), 45.0, 0.5);
    // The requested rotation is that of the most rotated vertebra, the requested apex; the apex
    // measured as the vertebra farthest from the end vertebrae's chord may lie one level off.
    EXPECT_EQ(c["most_rotated"], "T8");
    EXPECT_NEAR(c["max_rotation_deg"].get<double>(), 15.0, 0.5);
    const int apexLevel = std::stoi(c["apex"].get<std::string>().substr(1));
    EXPECT_LE(std::abs(apexLevel - 8), 1) << c["apex"];
    EXPECT_NEAR(j["sagittal_deg"]["thoracic_kyphosis_T1_T12"].get<double>(), 50.0, 0.5);

    // The CLI reports what the engine measures on the same spine.
    const engine::ClinicalMeasures m = engine::measureClinical(engine::buildSpine(spec));
    EXPECT_NEAR(j["sagittal_deg"]["lumbar_lordosis_T12_S1"].get<double>(),
                m.sagittal.lumbarLordosis / kDeg, 0.06);
    EXPECT_EQ(j["lenke"]["defined"].get<bool>(), m.lenke.defined);
    if (m.lenke.defined) {
        EXPECT_EQ(j["lenke"]["type"], m.lenke.label());
    }
}

TEST_F(CliAnatomy, CustomiseNeverOverwritesWithoutForce) {
    const fs::path file = m_dir / "patient.json";
    ASSERT_EQ(cli({"customise", "--output", file.string()}).rc, 0);
    const auto before = fs::last_write_time(file);
    const CliRun again = cli({"customise", "--kyphosis", "60", "--output", file.string()});
    EXPECT_EQ(again.rc, 2);
    EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
    EXPECT_EQ(fs::last_write_time(file), before);
    EXPECT_EQ(cli({"customise", "--kyphosis", "60", "--output", file.string(), "--force"}).rc, 0);
    EXPECT_NEAR(engine::loadSpecJson(file).sagittal.thoracicKyphosis, 60 * kDeg, 1e-9);
}

TEST_F(CliAnatomy, BadArgumentsAndImpossibleSpinesGetMessagesAndWriteNothing) {
    const fs::path file = m_dir / "patient.json";
    const CliRun badCurve =
        cli({"customise", "--curve", "T5:T8:T12:lots:right", "--output", file.string()});
    EXPECT_EQ(badCurve.rc, 2);
    EXPECT_NE(badCurve.err.find("Cobb angle 'lots'"), std::string::npos) << badCurve.err;
    const CliRun apexOutside =
        cli({"customise", "--curve", "T5:L2:T12:30:left", "--output", file.string()});
    EXPECT_EQ(apexOutside.rc, 1);
    EXPECT_NE(apexOutside.err.find("apex"), std::string::npos) << apexOutside.err;
    const CliRun giant = cli({"customise", "--height", "17.8", "--output", file.string()});
    EXPECT_EQ(giant.rc, 1);
    EXPECT_NE(giant.err.find("height"), std::string::npos) << giant.err;
    EXPECT_FALSE(fs::exists(file));
    EXPECT_EQ(cli({"customise"}).rc, 2);

    const CliRun missing = cli({"measure", (m_dir / "nope.json").string()});
    EXPECT_EQ(missing.rc, 1);
    EXPECT_NE(missing.err.find("cannot open"), std::string::npos) << missing.err;
    EXPECT_EQ(cli({"measure", "--bending-tl", "abc"}).rc, 2);
}

TEST_F(CliAnatomy, MeasureOfTheTemplateReportsAStraightSpine) {
    const CliRun r = cli({"measure"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("thoracic kyphosis T1-T12"), std::string::npos);
    EXPECT_NE(r.out.find("none: the spine is straight"), std::string::npos);
    EXPECT_NE(r.out.find("not a scoliosis"), std::string::npos);
}
