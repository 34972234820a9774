#include "memory/dram_channel.h"
#include "memory/prim_record.h"
#include "sc_fixture.h"
#include "upper/upper_partitioning_unit.h"

#include <algorithm>
#include <set>

using namespace bvh;

namespace {

// Pair 0's partitioning unit on its two channels, with sinks on every output.
struct Bench : sc_core::sc_module {
    hw::HwConfig cfg;
    sim::ClockDomain clk{2.0};
    std::unique_ptr<mem::DramChannel> a, b;
    std::unique_ptr<hw::UpperPartitioningUnit> pu;
    sc_core::sc_fifo<hw::UpperJob> jobs{"jobs", 2};
    sc_core::sc_fifo<hw::PuDone> done{"done", 2};
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::PrimTok>>> prims;
    std::vector<std::unique_ptr<test::FifoSink<hw::PrimTok>>> prim_sinks;
    sc_core::sc_fifo<hw::HandoffRun> handoff{"handoff", 64};
    test::FifoSink<hw::HandoffRun> handoff_sink{"handoff_sink", clk};
    sc_core::sc_fifo<hw::IdTok> ids{"ids", 64};
    test::FifoSink<hw::IdTok> id_sink{"id_sink", clk};
    test::Recorder rec;
    std::vector<hw::UpperJob> todo;
    std::vector<hw::PuDone> finished;

    // The hand-computed figures of the tests are for 28-byte records (13 per burst).
    Bench(const sc_core::sc_module_name& n, hw::Fidelity f, unsigned record_bytes = 28) : sc_core::sc_module(n) {
        cfg.subtree.fidelity = f;
        cfg.ram_pairs = 1;
        cfg.prim_record_bytes = record_bytes;
        cfg.dram.model = mem::DramModel::simple;  // the exact cycles below are the fixed-latency channel's
        a = std::make_unique<mem::DramChannel>("dram_a", 0, cfg.dram);
        b = std::make_unique<mem::DramChannel>("dram_b", 1, cfg.dram);
        a->set_sink(&rec);
        b->set_sink(&rec);
        pu = std::make_unique<hw::UpperPartitioningUnit>("pu", 0, cfg, clk, 64, 1, 2);
        pu->mem_a.socket.bind(a->target_socket);
        pu->mem_b.socket.bind(b->target_socket);
        pu->in_job.bind(jobs);
        pu->out_done.bind(done);
        pu->out_handoff.bind(handoff);
        handoff_sink.in.bind(handoff);
        pu->out_ids.bind(ids);
        id_sink.in.bind(ids);
        for (int ax = 0; ax < 3; ++ax) {
            prims.push_back(std::make_unique<sc_core::sc_fifo<hw::PrimTok>>(256));
            prim_sinks.push_back(
                std::make_unique<test::FifoSink<hw::PrimTok>>(("sink" + std::to_string(ax)).c_str(), clk));
            pu->out_prims[ax].bind(*prims.back());
            prim_sinks.back()->in.bind(*prims.back());
        }
        // 40 unit boxes along x, centres 0.5 .. 39.5, in channel A.
        const unsigned rec = cfg.prim_record_bytes, band = mem::sideband_bytes(rec);
        std::vector<uint8_t> raw(40 * rec), side(40 * band);
        for (uint32_t i = 0; i < 40; ++i)
            mem::encode_prim({core::Aabb{{float(i), 0, 0}, {float(i + 1), 1, 1}}, 1000 + i}, raw.data() + i * rec, rec,
                             side.data() + i * band);
        a->backdoor_write(0, raw.data(), raw.size(), band ? side.data() : nullptr);
        SC_HAS_PROCESS(Bench);
        SC_THREAD(drive);
    }
    void drive() {
        for (const auto& j : todo) {
            jobs.write(j);
            finished.push_back(done.read());
        }
    }
    std::vector<core::PrimRef> channel_b(uint32_t lo, uint32_t hi) {
        const unsigned rec = cfg.prim_record_bytes, band = mem::sideband_bytes(rec);
        std::vector<uint8_t> raw((hi - lo) * rec), side((hi - lo) * band);
        b->backdoor_read(lo * rec, raw.data(), raw.size(), band ? side.data() : nullptr);
        std::vector<core::PrimRef> out;
        for (uint32_t i = 0; i < hi - lo; ++i)
            out.push_back(mem::decode_prim(raw.data() + i * rec, rec, side.data() + i * band));
        return out;
    }
};

hw::ThreadJob partition_at_x(float boundary) {
    // 16 bins over [0, 40]: boundary at bin j means x < 2.5 j.
    hw::ThreadJob j;
    j.kind = hw::JobKind::partition;
    j.split.valid = true;
    j.split.axis = 0;
    j.split.bin = static_cast<unsigned>(boundary / 2.5f);
    j.split.mapping = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {40, 1, 1}}, 16).axis[0];
    j.map[0] = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {15, 1, 1}}, 16);
    j.map[1] = core::BinMapping::of_node(core::Aabb{{15, 0, 0}, {40, 1, 1}}, 16);
    j.lo[0] = 0;
    j.hi[0] = 40;
    return j;
}

class UpperPuTest : public test::ScTest, public ::testing::WithParamInterface<hw::Fidelity> {};

}  // namespace

TEST_P(UpperPuTest, PartitionLandsInTheOtherRamInBursts) {
    Bench bench("bench", GetParam());
    hw::ThreadJob job = partition_at_x(15.0f);  // left: centres below 15 -> ids 1000..1014
    bench.todo.push_back({&job, 0});
    sc_core::sc_start();
    ASSERT_EQ(bench.finished.size(), 1u);
    EXPECT_EQ(bench.finished[0].left_count, 15u);
    std::set<uint32_t> left, right;
    for (const auto& p : bench.channel_b(0, 15)) left.insert(p.id);
    for (const auto& p : bench.channel_b(15, 40)) right.insert(p.id);
    std::set<uint32_t> want_left, want_right;
    for (uint32_t i = 0; i < 15; ++i) want_left.insert(1000 + i);
    for (uint32_t i = 15; i < 40; ++i) want_right.insert(1000 + i);
    EXPECT_EQ(left, want_left);
    EXPECT_EQ(right, want_right);
    // 13 records of 28 bytes per 384-byte burst: reads ceil(40/13) = 4, writes ceil(15/13) + ceil(25/13) = 4.
    EXPECT_EQ(bench.pu->stats().read_bursts, 4u);
    EXPECT_EQ(bench.pu->stats().write_bursts, 4u);
    uint64_t written = 0;
    for (const auto& r : bench.rec.all) {
        EXPECT_LE(r.bytes, bench.cfg.dram.burst_words * bench.cfg.dram.bytes_per_cycle);
        EXPECT_EQ(r.channel, r.write ? 1u : 0u);  // read A, write B
        if (r.write) written += r.bytes;
    }
    EXPECT_EQ(written, 40u * 28u);
    // Every primitive reached the binning units on its side.
    uint32_t l = 0, rr = 0;
    for (const auto& it : bench.prim_sinks[0]->got) l += it.token.run[0].count, rr += it.token.run[1].count;
    EXPECT_EQ(l, 15u);
    EXPECT_EQ(rr, 25u);
}

TEST_P(UpperPuTest, HandoffStreamsTheNodeToTheDispatcher) {
    Bench bench("bench", GetParam());
    hw::ThreadJob job;
    job.node = 7;
    job.lo[0] = 5;
    job.hi[0] = 30;
    bench.todo.push_back({&job, true, 3});
    sc_core::sc_start();
    std::set<uint32_t> got;
    bool closed = false;
    for (const auto& it : bench.handoff_sink.got) {
        EXPECT_EQ(it.token.builder, 3u);
        EXPECT_EQ(it.token.run.subtree, 7u);
        if (it.token.run.last)
            closed = true;
        else
            for (std::size_t i = it.token.run.begin; i < it.token.run.end; ++i) got.insert((*it.token.run.prims)[i].id);
    }
    EXPECT_TRUE(closed);
    EXPECT_EQ(got.size(), 25u);
    EXPECT_EQ(*got.begin(), 1005u);
    EXPECT_EQ(bench.b->stats().bytes_written, 0u);
}

TEST_P(UpperPuTest, TwentyFourByteRecordsCarryTheIdInTheSideBand) {
    // The default record: bounds only in the data (one 192-bit word), the ID in
    // the side band; 16 records per 384-byte burst.
    Bench bench("bench", GetParam(), 24);
    hw::ThreadJob job = partition_at_x(15.0f);
    bench.todo.push_back({&job, 0});
    sc_core::sc_start();
    std::set<uint32_t> left, right;
    for (const auto& p : bench.channel_b(0, 15)) {
        left.insert(p.id);
        EXPECT_EQ(p.box.lo.x, float(p.id - 1000));  // each box stays with its ID
    }
    for (const auto& p : bench.channel_b(15, 40)) right.insert(p.id);
    EXPECT_EQ(left.size(), 15u);
    EXPECT_EQ(*left.begin(), 1000u);
    EXPECT_EQ(*left.rbegin(), 1014u);
    EXPECT_EQ(right.size(), 25u);
    EXPECT_EQ(*right.begin(), 1015u);
    EXPECT_EQ(bench.pu->stats().read_bursts, 3u);   // ceil(40 / 16)
    EXPECT_EQ(bench.pu->stats().write_bursts, 3u);  // ceil(15 / 16) + ceil(25 / 16)
    uint64_t written = 0;
    for (const auto& r : bench.rec.all)
        if (r.write) written += r.bytes;
    EXPECT_EQ(written, 40u * 24u);  // the side band is not data traffic
}

TEST_P(UpperPuTest, ReadAheadHidesTheLatencyNotTheBandwidth) {
    // Setup pass over 40 records (bursts of 13, 13, 13, 1 = 16, 16, 16, 2 words),
    // issued from cycle 1 (after the thread switch); 20 cycles latency.
    for (unsigned ahead : {4u, 1u}) {
        sim::fresh_simcontext();
        Bench bench("bench", GetParam());
        bench.cfg.read_ahead_bursts = ahead;
        hw::ThreadJob job;
        job.kind = hw::JobKind::setup;
        job.lo[0] = 0;
        job.hi[0] = 40;
        job.map[0] = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {40, 1, 1}}, 16);
        bench.todo.push_back({&job, 0});
        sc_core::sc_start();
        // ahead 4: data at 37, 53, 69, 71 (one word per cycle on the bus); processing
        //   (one record per cycle) waits 36, then 3, 3, 0: the bus, not the latency.
        // ahead 1: each read issued when the previous burst is done: 36 + 36 + 36 + 22.
        EXPECT_EQ(bench.pu->stats().dram_stall_cycles, ahead == 4 ? 42u : 130u) << "read ahead " << ahead;
        EXPECT_EQ(bench.pu->stats().busy_cycles, 40u);
        EXPECT_EQ(bench.pu->stats().read_bursts, 4u);
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, UpperPuTest, ::testing::Values(hw::Fidelity::detailed, hw::Fidelity::transaction),
                         [](const auto& i) { return std::string(hw::to_string(i.param)); });
