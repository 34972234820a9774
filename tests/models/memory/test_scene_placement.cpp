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
        if (!seen[r].empty()) EXPECT_EQ(*seen[r].rbegin(), p.count(r) - 1);  // no gaps
        total += p.count(r);
    }
    EXPECT_EQ(total, n);
}

}  // namespace

TEST(ScenePlacement, InterleavedGoesRoundRobinInBlocks) {
    const mem::ScenePlacement p(100, 2, 16, mem::PairSplit::interleaved);
    expect_dense_and_complete(p, 100, 2);
    EXPECT_EQ(p.pair_of(0), 0u);
    EXPECT_EQ(p.pair_of(15), 0u);
    EXPECT_EQ(p.pair_of(16), 1u);
    EXPECT_EQ(p.pair_of(32), 0u);
    EXPECT_EQ(p.index_of(32), 16u);  // the second block of pair 0
    EXPECT_EQ(p.index_of(17), 1u);
    // Blocks 0, 2, 4, 6 (the last of 4) to pair 0; 1, 3, 5 to pair 1.
    EXPECT_EQ(p.count(0), 52u);
    EXPECT_EQ(p.count(1), 48u);
    EXPECT_EQ(p.max_count(), 52u);
}

TEST(ScenePlacement, ContiguousGivesEachPairOneRun) {
    const mem::ScenePlacement p(100, 3, 16, mem::PairSplit::contiguous);
    expect_dense_and_complete(p, 100, 3);
    EXPECT_EQ(p.count(0), 34u);
    EXPECT_EQ(p.count(2), 32u);
    EXPECT_EQ(p.pair_of(33), 0u);
    EXPECT_EQ(p.pair_of(34), 1u);
    EXPECT_EQ(p.index_of(34), 0u);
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
