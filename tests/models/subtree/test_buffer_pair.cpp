#include "sc_fixture.h"
#include "subtree/buffer_pair.h"

using namespace bvh;
using BufferPairTest = test::ScTest;

TEST_F(BufferPairTest, CountsEveryAccessPerPort) {
    hw::BufferPair b("buffers", 8);
    const core::PrimRef p{core::Aabb{glm::vec3(1), glm::vec3(2)}, 7};
    b.write(0, 3, p);
    EXPECT_EQ(b.read(0, 3).id, 7u);
    b.read_run(0, 0, 8);
    b.write_run(1, 2, 4);
    EXPECT_EQ(b.writes(0), 1u);
    EXPECT_EQ(b.reads(0), 9u);
    EXPECT_EQ(b.writes(1), 4u);
    EXPECT_EQ(b.reads(1), 0u);
}

TEST_F(BufferPairTest, AddressBeyondCapacityIsAnError) {
    hw::BufferPair b("buffers", 8);
    test::expect_sc_reports("bvh/buffer_pair");
    const test::ScopedReportActions throw_errors(sc_core::SC_ERROR, sc_core::SC_THROW);
    EXPECT_THROW(b.read(0, 8), sc_core::sc_report);
    EXPECT_THROW(b.write_run(1, 5, 4), sc_core::sc_report);
}
