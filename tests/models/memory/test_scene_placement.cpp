// How the host divides a scene over the RAM pairs (memory/scene_placement.h):
// every primitive once, positions dense in each pair, blocks round-robin.
#include "memory/scene_placement.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace bvh;

namespace {

void expect_dense_and_complete(const mem::ScenePlacement& p, uint64_t n, unsigned R) {
    std::vector<std::set<uint64_t>> seen(R);
    uint64_t total = 0;
    for (uint64_t i = 0; i < n; ++i) {
        const unsigned r = p.pair_of(i);
        ASSERT_LT(r, R);
        EXPECT_TRUE(seen[r].insert(p.index_of(i)).second) << "two primitives at one position of pair " << r;
    }
    for (unsigned r = 0; r < R; ++r) {
        EXPECT_EQ(seen[r].size(), p.count(r));
        if (!seen[r].empty()) {
            EXPECT_EQ(*seen[r].rbegin(), p.count(r) - 1);  // no gaps
        }
        total += p.count(r);
    }
    EXPECT_EQ(total, n);
}

// A placement, held to being dense and complete before a test looks closer.
mem::ScenePlacement checked(uint64_t n, unsigned R, unsigned block, mem::PairSplit split) {
    const mem::ScenePlacement p(n, R, block, split);
    expect_dense_and_complete(p, n, R);
    return p;
}

struct Place {
    uint64_t prim;
    unsigned pair;
    uint64_t position;
};
// Each primitive's pair and its position in that pair.
void expect_places(const mem::ScenePlacement& p, std::initializer_list<Place> places) {
    for (const Place& x : places) {
        EXPECT_EQ(p.pair_of(x.prim), x.pair) << "primitive " << x.prim;
        EXPECT_EQ(p.index_of(x.prim), x.position) << "primitive " << x.prim;
    }
}

}  // namespace

TEST(ScenePlacement, InterleavedGoesRoundRobinInBlocks) {
    const mem::ScenePlacement p = checked(100, 2, 16, mem::PairSplit::interleaved);
    // 32: the second block of pair 0.
    expect_places(p, {{0, 0, 0}, {15, 0, 15}, {16, 1, 0}, {17, 1, 1}, {32, 0, 16}});
    // Blocks 0, 2, 4, 6 (the last of 4) to pair 0; 1, 3, 5 to pair 1.
    EXPECT_EQ(p.count(0), 52u);
    EXPECT_EQ(p.count(1), 48u);
    EXPECT_EQ(p.max_count(), 52u);
}

TEST(ScenePlacement, ContiguousGivesEachPairOneRun) {
    const mem::ScenePlacement p = checked(100, 3, 16, mem::PairSplit::contiguous);
    EXPECT_EQ(p.count(0), 34u);
    EXPECT_EQ(p.count(2), 32u);
    expect_places(p, {{33, 0, 33}, {34, 1, 0}});
}

TEST(ScenePlacement, EveryShapeIsDenseAndComplete) {
    for (unsigned R : {1u, 2u, 3u, 8u})
        for (unsigned block : {1u, 13u, 16u})
            for (uint64_t n : {0ull, 1ull, 15ull, 16ull, 17ull, 1000ull})
                for (auto s : {mem::PairSplit::interleaved, mem::PairSplit::contiguous}) {
                    SCOPED_TRACE(testing::Message() << "R=" << R << " block=" << block << " n=" << n);
                    expect_dense_and_complete(mem::ScenePlacement(n, R, block, s), n, R);
                }
}
