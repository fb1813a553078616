// The formats on engine/document: their messages name the file, the field and (for syntax errors)
// the line and column as before; the one "_si" rule holds in the spine format as in the case
// format; documents compare with operator== exactly when their texts are equal; saving a spine, a
// project or a results file leaves a user's "X.tmp" alone and no temporary behind.
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_results_io.h"
#include "engine/cases/spine_case.h"
#include "engine/io/radiograph_study.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace spine::engine;

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(DocumentFormats, MessagesNameTheFileTheFieldAndTheLine) {
    const SpineSpec base = defaultSpineSpec();
    EXPECT_EQ(messageOf([&] {
                  specFromJson(R"({"format":"spinelab-spine","subject":{"height_m":"tall"}})", base,
                               "p.json");
              }),
              "p.json: subject.height_m: expected a number, found string");
    const std::string syntax =
        messageOf([&] { specFromJson("{\n\"format\": \"spinelab-spine\",\n]", base, "p.json"); });
    EXPECT_TRUE(contains(syntax, "p.json: not valid JSON (")) << syntax;
    EXPECT_TRUE(contains(syntax, "line 3, column 1")) << syntax;
    EXPECT_EQ(messageOf([&] {
                  parseProjectCase(R"({"boundary_conditions": [], "loads": [{"type": "force",
                      "level": "T1", "force_N": [1, 2]}]})",
                                   "k.slproj", "cases[1]", base);
              }),
              "k.slproj: cases[1].loads[0].force_N: expected an array of 3 numbers");
    EXPECT_EQ(messageOf([&] {
                  radiographStudyFromJson(
                      R"({"format":"spinelab-radiographs","coronal":{"width_px":"x"}})", "s");
              }),
              "s: coronal.width_px: expected a number, found string");
    EXPECT_EQ(messageOf([&] {
                  radiographStudyFromJson(R"({"format":"spinelab-radiographs","coronal":[]})", "s");
              }),
              "s: coronal: expected an object");
    EXPECT_TRUE(contains(messageOf([&] { projectFromJson("{\"format\": 1,", "q.slproj", "."); }),
                         "q.slproj: not valid JSON (the file is truncated or corrupt): "))
        << messageOf([&] { projectFromJson("{\"format\": 1,", "q.slproj", "."); });
}

TEST(DocumentFormats, TheSpineReadsTheSiKeyByTheOneRule) {
    const SpineSpec base = defaultSpineSpec();
    const std::string stale = messageOf([&] {
        specFromJson(R"({"format":"spinelab-spine","levels":{"L4":{"dimensions":
            {"pedicle_width":12,"pedicle_width_si":0.0111}}}})",
                     base, "p.json");
    });
    EXPECT_EQ(stale, "p.json: levels.L4.dimensions.pedicle_width_si: disagrees with "
                     "\"pedicle_width\" (the exact SI value written beside it; edit both or remove "
                     "this key)");
    EXPECT_EQ(messageOf([&] {
                  specFromJson(
                      R"({"format":"spinelab-spine","sagittal_deg":{"pelvic_tilt_si":0.2}})", base,
                      "p.json");
              }),
              "p.json: sagittal_deg.pelvic_tilt_si: given without \"pelvic_tilt\"");
    EXPECT_EQ(messageOf([&] {
                  specFromJson(R"({"format":"spinelab-spine","levels":{"L4":{"dimensions":
                      {"wing_span_si":0.2}}}})",
                               base, "p.json");
              }),
              "p.json: levels.L4.dimensions.wing_span_si: unknown dimension");
}

TEST(DocumentFormats, DocumentsAreEqualExactlyWhenTheirTextsAre) {
    const SpineSpec a = defaultSpineSpec();
    SpineSpec b = a;
    EXPECT_TRUE(a == b);
    b.levels[5].dims.pedicleWidth = std::nextafter(b.levels[5].dims.pedicleWidth, 1.0);
    EXPECT_FALSE(a == b);
    EXPECT_NE(specToJson(a), specToJson(b));

    const Project p = defaultProject();
    Project q = p;
    EXPECT_TRUE(p == q);
    q.cases[0].loads[0].vector.x() += 1;
    EXPECT_FALSE(p == q);
    EXPECT_NE(projectToJson(p), projectToJson(q));
    q = p;
    q.cases[0].spine.subject.mass += 1; // a case's own spine is not part of the project
    EXPECT_TRUE(p == q);
    EXPECT_EQ(projectToJson(p), projectToJson(q));
    q = p;
    q.activeCase = 1;
    EXPECT_FALSE(p == q);
    q = p;
    q.radiographs.topRowHeight = 0.5; // an empty study is not written
    EXPECT_TRUE(p == q);
    q.radiographs.coronal.path = "ap.png";
    EXPECT_FALSE(p == q);

    const SpineCase c = p.cases[0];
    SpineCase d = c;
    EXPECT_TRUE(c == d);
    d.spine.sagittal.pelvicTilt += 0.01;
    EXPECT_FALSE(c == d);
    EXPECT_NE(caseToJson(c), caseToJson(d));

    RadiographStudy s;
    s.sagittal.path = "lat.png";
    RadiographStudy t = s;
    EXPECT_TRUE(s == t);
    t.sagittal.marks.push_back({"T7", EndplateLine{}, std::nullopt});
    EXPECT_FALSE(s == t);
    EXPECT_NE(radiographStudyToJson(s), radiographStudyToJson(t));
}

class DocumentSaves : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("spinelab_saves_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    static std::string read(const fs::path& f) {
        std::ifstream in(f, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& e : fs::directory_iterator(m_dir)) {
            n.push_back(e.path().filename().string());
        }
        std::sort(n.begin(), n.end());
        return n;
    }
    fs::path m_dir;
};

TEST_F(DocumentSaves, AUsersTmpFileIsLeftAloneAndNoTemporaryStays) {
    for (const char* name : {"spine.json.tmp", "p.slproj.tmp", "r.csv.tmp"}) {
        std::ofstream(m_dir / name) << "the user's";
    }
    saveSpecJson(m_dir / "spine.json", defaultSpineSpec());
    saveProject(m_dir / "p.slproj", defaultProject());
    std::ostringstream err;
    EXPECT_TRUE(writeCaseFile(m_dir / "r.csv", "a,b\n", err)) << err.str();
    EXPECT_EQ(names(), (std::vector<std::string>{"p.slproj", "p.slproj.tmp", "r.csv", "r.csv.tmp",
                                                 "spine.json", "spine.json.tmp"}));
    for (const char* name : {"spine.json.tmp", "p.slproj.tmp", "r.csv.tmp"}) {
        EXPECT_EQ(read(m_dir / name), "the user's") << name;
    }
    EXPECT_EQ(read(m_dir / "spine.json"), specToJson(defaultSpineSpec()));
    EXPECT_EQ(read(m_dir / "r.csv"), "a,b\n");
}

TEST_F(DocumentSaves, AFailedSaveNamesTheFileAndLeavesTheTarget) {
    fs::create_directories(m_dir / "spine.json" / "in the way");
    const std::string spine =
        messageOf([&] { saveSpecJson(m_dir / "spine.json", defaultSpineSpec()); });
    EXPECT_TRUE(contains(spine, "cannot replace " + (m_dir / "spine.json").string() + ": "))
        << spine;
    fs::create_directories(m_dir / "p.slproj" / "in the way");
    const std::string project =
        messageOf([&] { saveProject(m_dir / "p.slproj", defaultProject()); });
    EXPECT_TRUE(contains(project, "cannot save " + (m_dir / "p.slproj").string() + ": "))
        << project;
    fs::create_directories(m_dir / "r.csv" / "in the way");
    std::ostringstream err;
    EXPECT_FALSE(writeCaseFile(m_dir / "r.csv", "a,b\n", err));
    EXPECT_TRUE(contains(err.str(), "cannot write " + (m_dir / "r.csv").string() + ": "))
        << err.str();
    EXPECT_EQ(names(), (std::vector<std::string>{"p.slproj", "r.csv", "spine.json"}));
}

} // namespace
