// caseToJson / parseProjectCase / parseSpineCase: every field of a case survives the round trip
// bit for bit (random cases, values chosen to need the "_si" fallback), values typed in mm read
// back as typed, and project case objects name the field with its "cases[i]." prefix.
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_case.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace spine::engine {
namespace {

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) {
        s += x + " ";
    }
    return s;
}

/// A case with every field set to a random value of its type (kinds, DOFs, units mixed).
SpineCase randomCase(std::mt19937_64& rng, const SpineSpec& spine) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> pick(0, 1000);
    const char* levels[] = {"T1", "T5", "T12", "L3", "L5", "Sacrum", "Pelvis"};
    auto level = [&] { return std::string(levels[pick(rng) % 7]); };
    SpineCase c;
    c.spine = spine;
    c.name = "case " + std::to_string(pick(rng)) + " \"quoted\" \xc3\xa4";
    c.description = "line 1\nline 2";
    c.model.topLevel = pick(rng) % 2 ? "T1" : "C3";
    c.model.elementsPerDisc = pick(rng) % 65;
    c.model.ligaments = pick(rng) % 2 == 0;
    c.analysis = static_cast<CaseAnalysis>(pick(rng) % 3);
    c.loadSteps = 1 + pick(rng);
    c.maxIterations = 1 + pick(rng) % 999;
    c.tolerance = std::pow(10.0, -12 * std::abs(u(rng)));
    c.dt = std::abs(u(rng)) * 1e-3;
    c.duration = 0.01 + std::abs(u(rng));
    c.rampTime = std::abs(u(rng)) * 0.1;
    c.hhtAlpha = -std::abs(u(rng)) / 3.0;
    c.rayleighAlpha = std::abs(u(rng)) * 10;
    c.rayleighBeta = std::abs(u(rng)) * 1e-3;
    c.outputFrames = 1 + pick(rng);
    const int nc = pick(rng) % 4;
    for (int i = 0; i < nc; ++i) {
        CaseConstraint k;
        k.level = level();
        for (std::size_t q = 0; q < 6; ++q) {
            k.fixed[q] = pick(rng) % 2 == 0;
            // mm-sized translations (m) and degree-sized rotations (rad), random in the last bit
            k.value[q] = k.fixed[q] ? u(rng) * (q < 3 ? 0.05 : 0.3) : 0.0;
        }
        c.constraints.push_back(k);
    }
    const int nl = pick(rng) % 5;
    for (int i = 0; i < nl; ++i) {
        CaseLoad l;
        l.kind = static_cast<CaseLoad::Kind>(pick(rng) % 3);
        if (l.kind == CaseLoad::Kind::FollowerLoad) {
            l.from = level();
            l.to = level();
            l.magnitude = 500 * std::abs(u(rng));
        } else {
            l.level = level();
            l.vector = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 100;
            l.follower = pick(rng) % 2 == 0;
            if (l.kind == CaseLoad::Kind::Force) {
                const int p = pick(rng) % 6;
                l.point = p == 5 ? 0 : static_cast<char>('A' + p);
                if (pick(rng) % 2 == 0) {
                    l.offset = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.02;
                }
            }
        }
        c.loads.push_back(l);
    }
    if (pick(rng) % 2 == 0) {
        c.gravity = Eigen::Vector3d(u(rng), -9.81 + u(rng), u(rng));
    }
    if (pick(rng) % 2 == 0) {
        c.outputBasename = "out_" + std::to_string(pick(rng));
    }
    renumberCaseFields(c);
    return c;
}

TEST(CaseJson, RandomCasesRoundTripBitExactInAProject) {
    const SpineSpec spine = defaultSpineSpec();
    std::mt19937_64 rng(20261213);
    int siKeys = 0;
    for (int n = 0; n < 300; ++n) {
        const SpineCase c = randomCase(rng, spine);
        const std::string text = caseToJson(c, CaseJsonForm::InProject);
        for (std::size_t p = text.find("_si\""); p != std::string::npos;
             p = text.find("_si\"", p + 1)) {
            ++siKeys;
        }
        const SpineCase back = parseProjectCase(text, "p.slproj", "cases[0]", spine);
        EXPECT_TRUE(caseDifferences(c, back).empty())
            << "differ: " << joined(caseDifferences(c, back)) << "\n"
            << text;
        // Written again, the text is the same.
        EXPECT_EQ(caseToJson(back, CaseJsonForm::InProject), text);
    }
    // Some random values have no exact mm/deg text: the "_si" fallback was exercised.
    EXPECT_GT(siKeys, 0);
}

TEST(CaseJson, RandomCasesRoundTripAsCaseFiles) {
    SpineSpec spine = defaultSpineSpec();
    spine.subject.height = 1.6180339887498949;
    std::mt19937_64 rng(7);
    for (int n = 0; n < 40; ++n) {
        SpineCase c = randomCase(rng, spine);
        // A case file holds only the analysis keys of its type and the checks are strict.
        for (CaseConstraint& k : c.constraints) {
            if (k.value[3] != 0 || k.value[4] != 0 || k.value[5] != 0) {
                k.fixed[3] = k.fixed[4] = k.fixed[5] = true;
            }
            if (std::none_of(k.fixed.begin(), k.fixed.end(), [](bool f) { return f; })) {
                k.fixed[0] = true;
            }
        }
        for (CaseLoad& l : c.loads) {
            if (l.kind == CaseLoad::Kind::FollowerLoad && l.magnitude == 0) {
                l.magnitude = 1;
            }
        }
        if (c.analysis != CaseAnalysis::Static) {
            c.dt = std::min(c.dt, c.duration);
            if (c.dt == 0) {
                c.dt = 1e-4;
            }
        }
        const std::string text = caseToJson(c, CaseJsonForm::File);
        const SpineCase back = parseSpineCase(text, "c.json", {});
        std::vector<std::string> d = caseDifferences(c, back, true);
        std::erase_if(d, [&](const std::string& f) {
            // keys of the other analysis type are not in a case file
            const bool dyn = c.analysis != CaseAnalysis::Static;
            return (dyn && f == "analysis.load_steps") ||
                   (!dyn && f.rfind("analysis.", 0) == 0 && f != "analysis.type" &&
                    f != "analysis.max_iterations" && f != "analysis.tolerance") ||
                   (c.analysis == CaseAnalysis::Explicit && f == "analysis.hht_alpha");
        });
        EXPECT_TRUE(d.empty()) << "differ: " << joined(d) << "\n" << text;
    }
}

TEST(CaseJson, TypedMillimetresAndDegreesAreWrittenAsTyped) {
    SpineCase c;
    c.spine = defaultSpineSpec();
    CaseConstraint k;
    k.level = "L3";
    k.fixed.fill(true);
    k.value = {1.2 * 1e-3, -0.7 * 1e-3, 0.0, 2.5 * (std::numbers::pi / 180.0), 0.0, 0.0};
    c.constraints.push_back(k);
    CaseLoad l;
    l.level = "T1";
    l.offset = Eigen::Vector3d(3.3, 0, -1.1) * 1e-3;
    l.vector = Eigen::Vector3d(40, 0, 0);
    c.loads.push_back(l);
    const auto j = nlohmann::json::parse(caseToJson(c, CaseJsonForm::InProject));
    const auto& v = j["boundary_conditions"][0]["values"];
    EXPECT_EQ(v["x_mm"].dump(), "1.2");
    EXPECT_EQ(v["y_mm"].dump(), "-0.7");
    EXPECT_EQ(v["rx_deg"].dump(), "2.5");
    EXPECT_FALSE(v.contains("y_mm_si"));
    EXPECT_FALSE(v.contains("z_mm")); // zero values are not written
    EXPECT_EQ(j["loads"][0]["offset_mm"].dump(), "[3.3,0.0,-1.1]");
    EXPECT_EQ(j["boundary_conditions"][0]["fixed"], "all");
}

TEST(CaseJson, SiKeyMustAgreeWithTheShownValue) {
    const SpineSpec spine = defaultSpineSpec();
    const std::string text =
        R"({"boundary_conditions": [{"level": "L3", "fixed": ["x"], "values": {"x_mm": 1.5, "x_mm_si": 0.0025}}]})";
    try {
        parseProjectCase(text, "p.slproj", "cases[1]", spine);
        ADD_FAILURE() << "accepted";
    } catch (const CaseFileError& e) {
        EXPECT_NE(std::string(e.what()).find("p.slproj: cases[1].boundary_conditions[0].values."
                                             "x_mm_si"),
                  std::string::npos)
            << e.what();
    }
}

TEST(CaseJson, ProjectCaseErrorsNameTheFieldWithItsPrefix) {
    const SpineSpec spine = defaultSpineSpec();
    const std::vector<std::pair<std::string, std::string>> bad = {
        {R"({"boundary_conditions": [], "loads": [{"type": "force", "level": "T1", "force_N": "x"}]})",
         "p.slproj: cases[2].loads[0].force_N: expected an array of 3 numbers"},
        {R"({"boundary_conditions": [], "colour": 1})", "p.slproj: cases[2].colour: unknown key"},
        {R"({"loads": []})", "p.slproj: cases[2].boundary_conditions: missing"},
        {R"({"format": "spinelab-case", "boundary_conditions": []})",
         "p.slproj: cases[2].format: unknown key"},
        {R"({"boundary_conditions": [{"level": 3, "fixed": "all"}]})",
         "p.slproj: cases[2].boundary_conditions[0].level: expected a string"},
        {R"([1, 2])", "p.slproj: cases[2]: expected an object"},
    };
    for (const auto& [text, expected] : bad) {
        try {
            parseProjectCase(text, "p.slproj", "cases[2]", spine);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const CaseFileError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
                << "expected '" << expected << "' in: " << e.what();
        }
    }
}

TEST(CaseJson, UnfinishedCasesOpenInAProjectButNotAsCaseFiles) {
    // A rotation prescribed without all three rotations fixed: validateCase reports it; a
    // project still opens (so the user can fix it), a case file is refused.
    const std::string body =
        R"("boundary_conditions": [{"level": "L3", "fixed": ["rz"], "values": {"rz_deg": 2}}])";
    const SpineCase c =
        parseProjectCase("{" + body + "}", "p.slproj", "cases[0]", defaultSpineSpec());
    ASSERT_EQ(c.constraints.size(), 1u);
    EXPECT_DOUBLE_EQ(c.constraints[0].value[5], 2 * std::numbers::pi / 180.0);
    EXPECT_THROW(parseSpineCase(R"({"format": "spinelab-case", )" + body + "}", "c.json", {}),
                 CaseFileError);
}

TEST(CaseJson, ShippedCasesRoundTrip) {
    for (const SpineCase& c : defaultLoadCases()) {
        const SpineCase p =
            parseProjectCase(caseToJson(c, CaseJsonForm::InProject), "p", "cases[0]", c.spine);
        EXPECT_TRUE(caseDifferences(c, p, true).empty()) << joined(caseDifferences(c, p, true));
        const SpineCase f = parseSpineCase(caseToJson(c, CaseJsonForm::File), "f.json", {});
        EXPECT_TRUE(caseDifferences(c, f, true).empty()) << joined(caseDifferences(c, f, true));
    }
}

} // namespace
} // namespace spine::engine
