// Per-level re-meshing: the cache regenerates exactly the meshes whose inputs changed, and what it
// returns equals freshly generated meshes.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/geometry/spine_mesh_cache.h"
#include "engine/geometry/spine_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <string>

using namespace spine::engine;

namespace {

const MeshResolution kRes = MeshResolution::coarse();

std::set<std::string> levelNames(const SpineAnatomy& spine, const std::vector<int>& indices) {
    std::set<std::string> out;
    for (int i : indices)
        out.insert(spine.vertebrae[static_cast<std::size_t>(i)].name);
    return out;
}
std::set<std::string> discNames(const SpineAnatomy& spine, const std::vector<int>& indices) {
    std::set<std::string> out;
    for (int i : indices)
        out.insert(spine.discs[static_cast<std::size_t>(i)].name);
    return out;
}

double maxDistance(const TriMesh& a, const TriMesh& b) {
    EXPECT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.triangles, b.triangles);
    double d = 0;
    for (std::size_t i = 0; i < std::min(a.vertices.size(), b.vertices.size()); ++i)
        d = std::max(d, (a.vertices[i] - b.vertices[i]).norm());
    for (std::size_t i = 0; i < std::min(a.normals.size(), b.normals.size()); ++i)
        d = std::max(d, (a.normals[i] - b.normals[i]).norm() * 1e-3);
    return d;
}

/// Every cached mesh against a fresh one: levels identical, discs within a picometre (a disc is
/// generated in its lower vertebra's frame and placed in the world).
void expectEqualsFresh(const SpineMeshes& cached, const SpineAnatomy& spine, const char* when) {
    ASSERT_EQ(cached.levels.size(), spine.vertebrae.size());
    ASSERT_EQ(cached.discs.size(), spine.discs.size());
    for (std::size_t i = 0; i < spine.vertebrae.size(); ++i) {
        const TriMesh fresh = levelMesh(spine.vertebrae[i], kRes);
        EXPECT_EQ(cached.levels[i]->vertices, fresh.vertices)
            << when << " " << spine.vertebrae[i].name;
        EXPECT_EQ(cached.levels[i]->triangles, fresh.triangles) << when;
    }
    for (std::size_t i = 0; i < spine.discs.size(); ++i) {
        const TriMesh fresh = discMesh(spine, spine.discs[i], kRes);
        EXPECT_LT(maxDistance(*cached.discs[i], fresh), 1e-12)
            << when << " " << spine.discs[i].name;
    }
}

SpineSpec edited(const SpineSpec& base, const char* level, double VertebraDimensions::*member,
                 double factor) {
    SpineSpec s = base;
    s.levels[static_cast<std::size_t>(s.indexOf(level))].dims.*member *= factor;
    return s;
}

} // namespace

TEST(SpineMeshCache, FirstUpdateMeshesEverythingAndEqualsFreshMeshes) {
    const SpineAnatomy spine = buildSpine(defaultSpineSpec());
    SpineMeshCache cache(kRes);
    const SpineMeshes& m = cache.update(spine);
    EXPECT_EQ(cache.regeneratedLevels().size(), spine.vertebrae.size());
    EXPECT_EQ(cache.regeneratedDiscs().size(), spine.discs.size());
    expectEqualsFresh(m, spine, "first update");
}

TEST(SpineMeshCache, ARebuiltIdenticalSpineRegeneratesNothing) {
    SpineMeshCache cache(kRes);
    const SpineMeshes first = cache.update(buildSpine(defaultSpineSpec()));
    // A new SpineAnatomy object built from the same spec: equal inputs, new addresses.
    const SpineMeshes& second = cache.update(buildSpine(defaultSpineSpec()));
    EXPECT_TRUE(cache.regeneratedLevels().empty());
    EXPECT_TRUE(cache.regeneratedDiscs().empty());
    EXPECT_TRUE(cache.movedDiscs().empty());
    for (std::size_t i = 0; i < first.levels.size(); ++i)
        EXPECT_EQ(first.levels[i].get(), second.levels[i].get());
    for (std::size_t i = 0; i < first.discs.size(); ++i)
        EXPECT_EQ(first.discs[i].get(), second.discs[i].get());
}

TEST(SpineMeshCache, OneDimensionEditRegeneratesThatLevelAndItsDiscsOnly) {
    const SpineSpec base = defaultSpineSpec();
    SpineMeshCache cache(kRes);
    cache.update(buildSpine(base));

    // A pedicle is part of the vertebra only: L3 alone is re-meshed.
    const SpineAnatomy pedicle =
        buildSpine(edited(base, "L3", &VertebraDimensions::pedicleWidth, 1.2));
    expectEqualsFresh(cache.update(pedicle), pedicle, "pedicle width");
    EXPECT_EQ(levelNames(pedicle, cache.regeneratedLevels()), std::set<std::string>{"L3"});
    EXPECT_TRUE(cache.regeneratedDiscs().empty()) << cache.regeneratedDiscs().size();

    // L3's lower endplate width also sets the width of the L3-L4 disc.
    const SpineAnatomy endplate =
        buildSpine(edited(base, "L3", &VertebraDimensions::endplateWidthLower, 1.1));
    expectEqualsFresh(cache.update(endplate), endplate, "endplate width");
    EXPECT_EQ(levelNames(endplate, cache.regeneratedLevels()), std::set<std::string>{"L3"});
    EXPECT_EQ(discNames(endplate, cache.regeneratedDiscs()), std::set<std::string>{"L3-L4"});

    // Back to the base: the same two meshes again.
    expectEqualsFresh(cache.update(buildSpine(base)), buildSpine(base), "back to base");
    EXPECT_EQ(levelNames(endplate, cache.regeneratedLevels()), std::set<std::string>{"L3"});
    EXPECT_EQ(discNames(endplate, cache.regeneratedDiscs()), std::set<std::string>{"L3-L4"});
}

TEST(SpineMeshCache, ATallerBodyMovesTheSpineAboveWithoutRemeshingIt) {
    const SpineSpec base = defaultSpineSpec();
    SpineMeshCache cache(kRes);
    cache.update(buildSpine(base));
    // A taller L3 (both heights: no change of wedge) lifts everything above it.
    SpineSpec s = edited(base, "L3", &VertebraDimensions::bodyHeightAnterior, 1.15);
    s = edited(s, "L3", &VertebraDimensions::bodyHeightPosterior, 1.15);
    const SpineAnatomy taller = buildSpine(s);
    ASSERT_GT(taller.vertebra("C1").X_WV.translation().y(),
              buildSpine(base).vertebra("C1").X_WV.translation().y() + 1e-3);
    expectEqualsFresh(cache.update(taller), taller, "taller L3");
    EXPECT_EQ(levelNames(taller, cache.regeneratedLevels()), std::set<std::string>{"L3"});
    const std::set<std::string> regenerated = discNames(taller, cache.regeneratedDiscs());
    EXPECT_TRUE(regenerated.count("L2-L3") && regenerated.count("L3-L4"));
    // The discs above the lumbar region (whose lordosis is shared anew among its discs) moved with
    // its vertebrae and was not re-meshed.
    const std::set<std::string> moved = discNames(taller, cache.movedDiscs());
    for (const char* d : {"T1-T2", "T6-T7", "T11-T12", "C5-C6"}) {
        EXPECT_TRUE(moved.count(d)) << d;
        EXPECT_FALSE(regenerated.count(d)) << d;
    }
}

TEST(SpineMeshCache, AReplacementSurfaceIsShownInsteadOfTheTemplate) {
    const SpineAnatomy spine = buildSpine(defaultSpineSpec());
    SpineMeshCache cache(kRes);
    cache.update(spine);
    auto scan =
        std::make_shared<const TriMesh>(levelMesh(spine.vertebra("L4"), MeshResolution{0.004}));
    cache.setLevelReplacement("L4", scan);
    const SpineMeshes& m = cache.update(spine);
    EXPECT_EQ(levelNames(spine, cache.regeneratedLevels()), std::set<std::string>{"L4"});
    EXPECT_EQ(m.levels[static_cast<std::size_t>(spine.indexOf("L4"))].get(), scan.get());
    cache.setLevelReplacement("L4", nullptr);
    expectEqualsFresh(cache.update(spine), spine, "replacement removed");
    EXPECT_EQ(levelNames(spine, cache.regeneratedLevels()), std::set<std::string>{"L4"});
}

TEST(SpineMeshCache, RemeshingOneLevelCostsAFractionOfTheWholeSpine) {
    // At the display resolution SpineView uses (MeshResolution{}).
    const SpineSpec base = defaultSpineSpec();
    SpineMeshCache cache;
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    cache.update(buildSpine(base));
    const auto t1 = Clock::now();
    const SpineAnatomy edit =
        buildSpine(edited(base, "L3", &VertebraDimensions::pedicleWidth, 1.2));
    const auto t2 = Clock::now();
    cache.update(edit);
    const auto t3 = Clock::now();
    const double all = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double one = std::chrono::duration<double, std::milli>(t3 - t2).count();
    std::printf("[figures] meshes of the whole spine %.0f ms; after an L3 edit %.0f ms (%zu level "
                "re-meshed)\n",
                all, one, cache.regeneratedLevels().size());
    EXPECT_EQ(cache.regeneratedLevels().size(), 1u);
    EXPECT_LT(one * 5, all);
}
