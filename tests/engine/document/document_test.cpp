// engine/document: the reader's messages (file, field path, the parser's line and column), exact
// decimals (random doubles read back bit for bit, known shortest forms, the "_si" fallback) and
// atomic writes (the temporary removed on failure, a user's "X.tmp" untouched, the target unchanged
// when writing fails).
#include "engine/document/atomic_write.h"
#include "engine/document/document_reader.h"
#include "engine/document/exact_decimal.h"
#include "engine/document/units.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace spine::engine;
using nlohmann::json;
using nlohmann::ordered_json;

std::uint64_t bitsOf(double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

class TestError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
[[noreturn]] void raiseTest(const std::string& m) {
    throw TestError(m);
}

TEST(DocumentReader, MessagesNameTheOriginThePrefixAndTheField) {
    const DocumentReader r("knee.slproj", "cases[1].", raiseTest);
    const json j = json::parse(R"({"loads": [{"force_N": [1, "x", 3]}], "n": 1.5, "s": 3})");
    EXPECT_EQ(messageOf([&] { r.vector3(j["loads"][0]["force_N"], "loads[0].force_N"); }),
              "knee.slproj: cases[1].loads[0].force_N[1]: expected a number");
    EXPECT_EQ(messageOf([&] { r.integer(j["n"], "n", 0, 10); }),
              "knee.slproj: cases[1].n: expected an integer in [0, 10]");
    EXPECT_EQ(messageOf([&] { r.string(j["s"], "s"); }),
              "knee.slproj: cases[1].s: expected a string");
    EXPECT_EQ(messageOf([&] {
                  r.allowKeys(j, "", {"loads", "n"});
              }),
              "knee.slproj: cases[1].s: unknown key (known: loads, n)");
    EXPECT_THROW(r.fail("x", "y"), TestError);
    const DocumentReader named("spine.json", "", nullptr, {true, true});
    EXPECT_EQ(messageOf([&] { named.number(json("t"), "a.b"); }),
              "spine.json: a.b: expected a number, found string");
    EXPECT_EQ(messageOf([&] { named.object(j["loads"], "loads"); }),
              "spine.json: loads: expected an object, found array");
    EXPECT_THROW(named.fail("x", "y"), DocumentError);
    EXPECT_EQ(DocumentReader::join("", "a"), "a");
    EXPECT_EQ(DocumentReader::join("a", "b"), "a.b");
    EXPECT_EQ(DocumentReader::item("a", 2), "a[2]");
}

TEST(DocumentReader, SyntaxErrorsNameTheLineAndColumn) {
    const std::string m = messageOf([] { parseJson("{\n  \"a\": 1,\n  \"b\": ]\n}"); });
    EXPECT_NE(m.find("line 3, column 8"), std::string::npos) << m;
    EXPECT_THROW(parseJson("[1, 2"), JsonSyntaxError);
}

TEST(DocumentReader, TheSiKeyWinsMustAgreeAndCannotStandAlone) {
    const DocumentReader r("c.json", "", raiseTest);
    const double exact = std::nextafter(0.0111, 1.0);
    json j = {{"w_mm", 11.1}, {"w_mm_si", exact}};
    EXPECT_EQ(bitsOf(r.shown(j, "w_mm", ShownUnit::Mm, "dims")), bitsOf(exact));
    j["w_mm_si"] = 0.0125;
    EXPECT_EQ(messageOf([&] { r.shown(j, "w_mm", ShownUnit::Mm, "dims"); }),
              "c.json: dims.w_mm_si: disagrees with \"w_mm\" (the exact SI value written beside "
              "it; edit both or remove this key)");
    const json alone = {{"w_mm_si", 0.0111}};
    EXPECT_EQ(messageOf([&] { r.requireShownBesideSi(alone, "w_mm", "dims"); }),
              "c.json: dims.w_mm_si: given without \"w_mm\"");
    const json deg = {{"a_deg", 40}};
    EXPECT_EQ(bitsOf(r.shown(deg, "a_deg", ShownUnit::Deg, "")), bitsOf(40 * kRadPerDeg));
    const json v = {{"o_mm", {1, 2, 3}}};
    EXPECT_EQ(r.shownVector3(v, "o_mm", ShownUnit::Mm, "loads[0]"),
              Eigen::Vector3d(1 * kMPerMm, 2 * kMPerMm, 3 * kMPerMm));
}

TEST(ExactDecimal, KnownShortestForms) {
    EXPECT_EQ(decimalLength(11.1), 4u);
    EXPECT_EQ(decimalLength(100.0), 5u); // "100.0"
    EXPECT_EQ(*exactShown(ShownUnit::Mm, 11.1 * kMPerMm), 11.1);
    EXPECT_EQ(*exactShown(ShownUnit::Mm, 46.6 * kMPerMm), 46.6);
    EXPECT_EQ(*exactShown(ShownUnit::Deg, 40 * kRadPerDeg), 40.0);
    EXPECT_EQ(*exactShown(ShownUnit::Deg, 12.5 * kRadPerDeg), 12.5);
    EXPECT_EQ(*exactShown(ShownUnit::Mm, 0.0), 0.0);
    ordered_json o = ordered_json::object();
    putShown(o, "pedicle_width", ShownUnit::Mm, 11.1 * kMPerMm);
    EXPECT_EQ(o.dump(), R"({"pedicle_width":11.1})");
}

TEST(ExactDecimal, RandomDoublesReadBackBitForBit) {
    std::mt19937_64 rng(20261218);
    int fallbacks = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const ShownUnit unit = i % 2 == 0 ? ShownUnit::Mm : ShownUnit::Deg;
        const double si = (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5) * 0.4;
        ordered_json o = ordered_json::object();
        putShown(o, "v", unit, si);
        // The text read back, as a reader would.
        const json back = json::parse(o.dump());
        const DocumentReader r("mem");
        EXPECT_EQ(bitsOf(r.shown(back, "v", unit, "")), bitsOf(si)) << o.dump();
        fallbacks += back.contains("v_si") ? 1 : 0;
        if (const std::optional<double> e = exactShown(unit, si)) {
            EXPECT_EQ(bitsOf(siOfShown(unit, *e)), bitsOf(si));
            const double naive = shownOfSi(unit, si);
            if (siOfShown(unit, naive) == si) {
                EXPECT_LE(decimalLength(*e), decimalLength(naive));
            }
        }
    }
    EXPECT_GT(fallbacks, 0) << "the _si fallback was not exercised";
    EXPECT_LT(fallbacks * 4, n) << "the _si fallback should be the exception";
}

TEST(ExactDecimal, AVectorGetsOneSiArrayWhenAnyComponentNeedsIt) {
    // Find a value with no exact mm text.
    double inexact = 0.001;
    while (exactShown(ShownUnit::Mm, inexact)) {
        inexact = std::nextafter(inexact, 1.0);
    }
    ordered_json o = ordered_json::object();
    putShown(o, "offset_mm", ShownUnit::Mm, Eigen::Vector3d(inexact, 2e-3, 0));
    ASSERT_TRUE(o.contains("offset_mm_si")) << o.dump();
    EXPECT_EQ(o["offset_mm_si"].size(), 3u);
    EXPECT_EQ(o["offset_mm"][1].get<double>(), 2.0);
    ordered_json exact = ordered_json::object();
    putShown(exact, "offset_mm", ShownUnit::Mm, Eigen::Vector3d(1e-3, 2e-3, 0));
    EXPECT_EQ(exact.dump(), R"({"offset_mm":[1.0,2.0,0.0]})");
}

class AtomicWrite : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("spinelab_atomic_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        fs::permissions(m_dir, fs::perms::owner_all, fs::perm_options::add);
        fs::remove_all(m_dir);
    }
    static std::string read(const fs::path& f) {
        std::ifstream in(f, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    int filesIn() const {
        int n = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(m_dir)) {
            ++n;
        }
        return n;
    }
    fs::path m_dir;
};

TEST_F(AtomicWrite, ReplacesTheTargetAndLeavesAUsersTmpFileAlone) {
    const fs::path target = m_dir / "spine.json";
    std::ofstream(target) << "old";
    std::ofstream(m_dir / "spine.json.tmp") << "the user's own file";
    writeFileAtomically(target, "new bytes\n");
    EXPECT_EQ(read(target), "new bytes\n");
    EXPECT_EQ(read(m_dir / "spine.json.tmp"), "the user's own file");
    EXPECT_EQ(filesIn(), 2) << "a temporary was left behind";
}

TEST_F(AtomicWrite, TheTemporaryIsNewEachTime) {
    const fs::path target = m_dir / "p.slproj";
    for (int i = 0; i < 50; ++i) {
        writeFileAtomically(target, std::to_string(i));
    }
    EXPECT_EQ(read(target), "49");
    EXPECT_EQ(filesIn(), 1);
}

TEST_F(AtomicWrite, AFailedReplaceLeavesTheTargetAndRemovesTheTemporary) {
    // The target is a non-empty directory: the rename fails after the temporary was written.
    const fs::path target = m_dir / "results.json";
    fs::create_directories(target / "inside");
    try {
        writeFileAtomically(target, "bytes");
        ADD_FAILURE() << "replaced a directory";
    } catch (const AtomicWriteError& e) {
        EXPECT_EQ(e.stage(), AtomicWriteError::Stage::Replace);
        EXPECT_FALSE(fs::exists(e.temporary())) << e.temporary();
        EXPECT_NE(e.temporary().filename().string().find(".results.json.tmp-"), std::string::npos);
    }
    EXPECT_TRUE(fs::is_directory(target / "inside"));
    EXPECT_EQ(filesIn(), 1);
}

TEST_F(AtomicWrite, AnUnwritableDirectoryFailsAtCreateAndLeavesTheTarget) {
    if (::geteuid() == 0) {
        GTEST_SKIP() << "root writes anywhere";
    }
    const fs::path target = m_dir / "spine.json";
    std::ofstream(target) << "old";
    fs::permissions(m_dir, fs::perms::owner_write, fs::perm_options::remove);
    try {
        writeFileAtomically(target, "new");
        ADD_FAILURE() << "wrote into a read-only directory";
    } catch (const AtomicWriteError& e) {
        EXPECT_EQ(e.stage(), AtomicWriteError::Stage::Create);
        EXPECT_FALSE(e.reason().empty());
    }
    fs::permissions(m_dir, fs::perms::owner_write, fs::perm_options::add);
    EXPECT_EQ(read(target), "old");
    EXPECT_EQ(filesIn(), 1);
}

TEST_F(AtomicWrite, AFailedWriteRemovesTheTemporaryAndLeavesTheTarget) {
    // A file size limit of 4 bytes makes the write fail part-way (EFBIG), as a full disk would.
    const fs::path target = m_dir / "spine.json";
    std::ofstream(target) << "old";
    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 4;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::optional<AtomicWriteError> error;
    try {
        writeFileAtomically(target, std::string(100, 'x'));
    } catch (const AtomicWriteError& e) {
        error = e;
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    ASSERT_TRUE(error.has_value()) << "wrote past the file size limit";
    EXPECT_EQ(error->stage(), AtomicWriteError::Stage::Write);
    EXPECT_FALSE(fs::exists(error->temporary()));
    EXPECT_EQ(read(target), "old");
    EXPECT_EQ(filesIn(), 1);
}

} // namespace
