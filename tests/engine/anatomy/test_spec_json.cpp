#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace spine::engine;
namespace fs = std::filesystem;

namespace {
const SpineSpec& defaults() {
    static const SpineSpec spec = loadTemplateSpec(SPINELAB_TEST_DATA_DIR);
    return spec;
}
std::string jsonNumber(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}
std::string messageOf(const std::string& text) {
    try {
        specFromJson(text, defaults(), "case.json");
    } catch (const SpecFileError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(SpecJson, RoundTripsEveryValue) {
    SpineSpec spec = defaults();
    spec.subject.height = 1.62;
    spec.subject.sex = Sex::Female;
    spec.sagittal.thoracicKyphosis = 0.9;
    spec.levels[static_cast<std::size_t>(spec.indexOf("L4"))].dims.pedicleWidth = 0.0111;
    const SpineSpec back = specFromJson(specToJson(spec), defaults(), "mem");
    EXPECT_DOUBLE_EQ(back.subject.height, 1.62);
    EXPECT_EQ(back.subject.sex, Sex::Female);
    EXPECT_NEAR(back.sagittal.thoracicKyphosis, 0.9, 1e-12);
    for (std::size_t i = 0; i < spec.levels.size(); ++i)
        for (const auto& p : dimensionParameters())
            EXPECT_NEAR(back.levels[i].dims.*(p.member), spec.levels[i].dims.*(p.member), 1e-12)
                << spec.levels[i].name << " " << p.key;
}

TEST(SpecJson, APartialFileOverridesOnlyWhatItNames) {
    const SpineSpec s = specFromJson(
        R"({"format":"spinelab-spine","version":1,"sagittal_deg":{"lumbar_lordosis":45},
            "levels":{"L5":{"dimensions":{"pedicle_width":17.5}}}})",
        defaults(), "mem");
    EXPECT_NEAR(s.sagittal.lumbarLordosis, 45 * std::numbers::pi / 180, 1e-12);
    EXPECT_NEAR(s.level("L5").dims.pedicleWidth, 0.0175, 1e-12);
    EXPECT_DOUBLE_EQ(s.level("L4").dims.pedicleWidth, defaults().level("L4").dims.pedicleWidth);
    EXPECT_DOUBLE_EQ(s.sagittal.thoracicKyphosis, defaults().sagittal.thoracicKyphosis);
}

TEST(SpecJson, BadFilesGetMessagesNamingTheField) {
    EXPECT_NE(messageOf("{not json").find("not valid JSON"), std::string::npos);
    EXPECT_NE(messageOf(R"({"levels":{}})").find("format"), std::string::npos);
    EXPECT_NE(messageOf(R"({"format":"spinelab-spine","version":7})").find("newer"),
              std::string::npos);
    EXPECT_NE(messageOf(R"({"format":"spinelab-spine","levels":{"L9":{}}})").find("levels.L9"),
              std::string::npos);
    const std::string wrongType = messageOf(
        R"({"format":"spinelab-spine","levels":{"L1":{"dimensions":{"canal_width":"wide"}}}})");
    EXPECT_NE(wrongType.find("levels.L1.dimensions.canal_width"), std::string::npos) << wrongType;
    EXPECT_NE(wrongType.find("expected a number"), std::string::npos) << wrongType;
    EXPECT_NE(messageOf(R"({"format":"spinelab-spine","subject":{"height_m":17.8}})")
                  .find("subject.height_m"),
              std::string::npos);
}

TEST(SpecJson, SaveIsAtomicAndNeverLeavesAPartialFile) {
    const fs::path dir = fs::temp_directory_path() / "spinelab-specjson-test";
    fs::create_directories(dir);
    const fs::path file = dir / "patient.json";
    saveSpecJson(file, defaults());
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
    const SpineSpec back = loadSpecJson(file, defaults());
    EXPECT_DOUBLE_EQ(back.level("T7").dims.canalDepth, defaults().level("T7").dims.canalDepth);
    // Writing into a directory that does not exist fails cleanly and creates nothing.
    EXPECT_THROW(saveSpecJson(dir / "missing" / "x.json", defaults()), SpecFileError);
    fs::remove_all(dir);
}

namespace {

std::uint64_t bitsOf(double x) {
    return std::bit_cast<std::uint64_t>(x);
}

/// Every double of a spec, with a name, in a fixed order.
std::vector<std::pair<std::string, double>> everyDouble(const SpineSpec& s) {
    std::vector<std::pair<std::string, double>> out;
    out.emplace_back("subject.height", s.subject.height);
    out.emplace_back("subject.mass", s.subject.mass);
    out.emplace_back("sagittal.cervicalLordosis", s.sagittal.cervicalLordosis);
    out.emplace_back("sagittal.thoracicKyphosis", s.sagittal.thoracicKyphosis);
    out.emplace_back("sagittal.lumbarLordosis", s.sagittal.lumbarLordosis);
    out.emplace_back("sagittal.pelvicIncidence", s.sagittal.pelvicIncidence);
    out.emplace_back("sagittal.pelvicTilt", s.sagittal.pelvicTilt);
    for (std::size_t i = 0; i < s.coronalCurves.size(); ++i) {
        const auto& c = s.coronalCurves[i];
        const std::string n = "curve" + std::to_string(i);
        out.emplace_back(n + ".cobb", c.cobb);
        out.emplace_back(n + ".apicalRotation", c.apicalRotation);
        out.emplace_back(n + ".bodyWedgeShare", c.bodyWedgeShare);
    }
    const double VertebraDimensions::*specials[] = {
        &VertebraDimensions::densHeight,      &VertebraDimensions::sacrumLength,
        &VertebraDimensions::sacrumWidth,     &VertebraDimensions::sacrumThickness,
        &VertebraDimensions::pelvicRadius,    &VertebraDimensions::hipWidth,
        &VertebraDimensions::iliacCrestWidth, &VertebraDimensions::pelvisHeight,
        &VertebraDimensions::pelvisDepth};
    for (const auto& l : s.levels) {
        for (const auto& p : dimensionParameters())
            out.emplace_back(l.name + "." + std::string(p.key), l.dims.*(p.member));
        for (std::size_t k = 0; k < std::size(specials); ++k)
            out.emplace_back(l.name + ".special" + std::to_string(k), l.dims.*(specials[k]));
        out.emplace_back(l.name + ".mass", l.mass);
        for (int k = 0; k < 3; ++k)
            out.emplace_back(l.name + ".inertia" + std::to_string(k), l.inertia[k]);
        out.emplace_back(l.name + ".discHeightBelow", l.discHeightBelow);
        out.emplace_back(l.name + ".discShareBelow", l.discShareBelow);
    }
    return out;
}

/// A spec with every double drawn at random (fixed seed) around the template's values.
SpineSpec randomSpec(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> factor(0.5, 1.5);
    std::uniform_real_distribution<double> angle(-1.2, 1.2);
    SpineSpec s = defaults();
    s.subject.height = 1.2 + 0.9 * std::uniform_real_distribution<double>(0, 1)(rng);
    s.subject.mass = 30 + 100 * std::uniform_real_distribution<double>(0, 1)(rng);
    s.subject.sex = rng() % 2 ? Sex::Male : Sex::Female;
    s.sagittal.cervicalLordosis = angle(rng);
    s.sagittal.thoracicKyphosis = angle(rng);
    s.sagittal.lumbarLordosis = angle(rng);
    s.sagittal.pelvicIncidence = angle(rng);
    s.sagittal.pelvicTilt = angle(rng);
    s.coronalCurves = {CoronalCurve{"T5", "T8", "T11", std::abs(angle(rng)), CurveSide::Right,
                                    std::abs(angle(rng)), 0.3 * factor(rng)},
                       CoronalCurve{"T11", "L2", "L4", std::abs(angle(rng)), CurveSide::Left,
                                    std::abs(angle(rng)), 0.2 * factor(rng)}};
    for (auto& l : s.levels) {
        for (const auto& p : dimensionParameters()) {
            double& v = l.dims.*(p.member);
            if (v != 0)
                v *= factor(rng);
        }
        for (double* v : {&l.dims.densHeight, &l.dims.sacrumLength, &l.dims.sacrumWidth,
                          &l.dims.sacrumThickness, &l.dims.pelvicRadius, &l.dims.hipWidth,
                          &l.dims.iliacCrestWidth, &l.dims.pelvisHeight, &l.dims.pelvisDepth})
            if (*v != 0)
                *v *= factor(rng);
        l.mass *= factor(rng);
        for (int k = 0; k < 3; ++k)
            l.inertia[k] *= factor(rng);
        l.discHeightBelow *= factor(rng);
        l.discShareBelow *= factor(rng);
    }
    return s;
}

} // namespace

TEST(SpecJson, RandomSpecsRoundTripBitExactly) {
    std::mt19937_64 rng(20261213);
    std::size_t values = 0, exactKeys = 0, siFallbacks = 0, naiveWouldMove = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const SpineSpec spec = randomSpec(rng);
        const std::string text = specToJson(spec);
        // Against a base that differs in every value, so nothing survives from the base.
        const SpineSpec back = specFromJson(text, randomSpec(rng), "mem");
        const auto a = everyDouble(spec), b = everyDouble(back);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            ASSERT_EQ(bitsOf(a[i].second), bitsOf(b[i].second))
                << "trial " << trial << " " << a[i].first << ": " << a[i].second << " read back as "
                << b[i].second;
        ASSERT_EQ(back.subject.sex, spec.subject.sex);
        values += a.size();
        // How often the naive conversion (x * 1e3 read as v * 1e-3) would have moved a digit.
        for (const auto& l : spec.levels)
            for (const auto& p : dimensionParameters()) {
                const double x = l.dims.*(p.member);
                const double naive =
                    p.unit == DimensionUnit::Length
                        ? (x * 1e3) * 1e-3
                        : (x / (std::numbers::pi / 180)) * (std::numbers::pi / 180);
                naiveWouldMove += naive != x;
            }
        for (std::size_t pos = text.find("\": "); pos != std::string::npos;
             pos = text.find("\": ", pos + 1))
            ++exactKeys;
        for (std::size_t pos = text.find("_si\""); pos != std::string::npos;
             pos = text.find("_si\"", pos + 1))
            ++siFallbacks;
    }
    std::printf("%zu doubles round-tripped; naive mm/deg conversion would have moved %zu; %zu of "
                "%zu keys needed an _si value\n",
                values, naiveWouldMove, siFallbacks, exactKeys);
    EXPECT_GT(naiveWouldMove, 0u) << "the test would not catch the old writer";
    EXPECT_LT(siFallbacks * 20, exactKeys) << "the _si fallback should be rare";
}

TEST(SpecJson, SiKeyWinsAndOldFilesReadAsBefore) {
    const double exact = std::nextafter(0.0111, 1.0);
    const SpineSpec withSi = specFromJson(
        R"({"format":"spinelab-spine","levels":{"L4":{"dimensions":{"pedicle_width":11.1,
            "pedicle_width_si":)" +
            jsonNumber(exact) + R"(}}}})",
        defaults(), "mem");
    EXPECT_EQ(bitsOf(withSi.level("L4").dims.pedicleWidth), bitsOf(exact));
    const SpineSpec old = specFromJson(
        R"({"format":"spinelab-spine","version":1,"sagittal_deg":{"thoracic_kyphosis":40},
            "levels":{"L4":{"dimensions":{"pedicle_width":11.1},"disc_height_below_mm":10}}})",
        defaults(), "mem");
    EXPECT_EQ(bitsOf(old.level("L4").dims.pedicleWidth), bitsOf(11.1 * 1e-3));
    EXPECT_EQ(bitsOf(old.sagittal.thoracicKyphosis), bitsOf(40 * (std::numbers::pi / 180)));
    EXPECT_EQ(bitsOf(old.level("L4").discHeightBelow), bitsOf(10 * 1e-3));
    // Masses and inertias not in the file stay the base's.
    EXPECT_EQ(bitsOf(old.level("L4").mass), bitsOf(defaults().level("L4").mass));
}

TEST(SpecJson, WrittenValuesAreShortAndReadable) {
    SpineSpec spec = defaults();
    spec.level("L4"); // exists
    spec.levels[static_cast<std::size_t>(spec.indexOf("L4"))].dims.pedicleWidth = 11.1 * 1e-3;
    spec.sagittal.thoracicKyphosis = 40 * (std::numbers::pi / 180);
    const std::string text = specToJson(spec);
    EXPECT_NE(text.find("\"pedicle_width\": 11.1,"), std::string::npos);
    EXPECT_NE(text.find("\"thoracic_kyphosis\": 40.0"), std::string::npos);
}
