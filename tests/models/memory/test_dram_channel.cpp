#include "memory/dram_channel.h"
#include "memory/mem_port.h"
#include "sc_fixture.h"

#include <algorithm>

using namespace bvh;

namespace {

// Two initiators on one channel; `script` runs in a thread with both ports.
struct Bench : sc_core::sc_module {
    mem::DramTiming timing;
    std::unique_ptr<mem::DramChannel> dram;
    mem::MemPort a{"a", 1}, b{"b", 2};
    test::Recorder rec;
    std::function<void(Bench&)> script;
    Bench(const sc_core::sc_module_name& n, mem::DramTiming t) : sc_core::sc_module(n), timing(t) {
        dram = std::make_unique<mem::DramChannel>("dram", 0, timing);
        a.socket.bind(dram->target_socket);
        b.socket.bind(dram->target_socket);
        dram->set_sink(&rec);
        SC_HAS_PROCESS(Bench);
        SC_THREAD(run);
    }
    void run() { script(*this); }
    uint64_t cycles(const sc_core::sc_time& t) const {
        return t.value() / sc_core::sc_time(timing.clock_period_ns, sc_core::SC_NS).value();
    }
};

using DramChannelTest = test::ScTest;
mem::DramTiming timing() {
    mem::DramTiming t;
    t.model =
        mem::DramModel::simple;  // these are the simple model's tests; the DDR model's are test_ddr_controller.cpp
    t.latency_cycles = 20;
    t.burst_words = 16;
    t.turnaround_cycles = 4;
    return t;
}

}  // namespace

TEST_F(DramChannelTest, OneBurstTakesLatencyPlusWords) {
    Bench b("bench", timing());
    uint64_t got = 0;
    b.script = [&](Bench& x) {
        std::vector<uint8_t> d(10 * 24);
        got = x.cycles(x.a.read(0, d.data(), uint32_t(d.size()), sc_core::SC_ZERO_TIME));
    };
    sc_core::sc_start();
    EXPECT_EQ(got, 20u + 10u);
}

TEST_F(DramChannelTest, BackToBackBurstsReachButNeverExceedPeak) {
    Bench b("bench", timing());
    std::vector<uint64_t> done;
    b.script = [&](Bench& x) {
        std::vector<uint8_t> d(16 * 24);
        for (int i = 0; i < 8; ++i)  // all issued at once, from both initiators
            done.push_back(x.cycles(
                (i % 2 ? x.b : x.a).read(uint64_t(i) * d.size(), d.data(), uint32_t(d.size()), sc_core::SC_ZERO_TIME)));
    };
    sc_core::sc_start();
    for (int i = 0; i < 8; ++i)
        EXPECT_EQ(done[i], 20u + 16u * (i + 1)) << i;  // one word per cycle after the first latency
    // The data bus is never used twice in a cycle.
    auto recs = b.rec.all;
    std::sort(recs.begin(), recs.end(), [](auto& p, auto& q) { return p.start_cycle < q.start_cycle; });
    for (std::size_t i = 1; i < recs.size(); ++i) EXPECT_GE(recs[i].start_cycle, recs[i - 1].end_cycle);
    EXPECT_EQ(b.dram->stats().busy_cycles, 8u * 16u);
}

TEST_F(DramChannelTest, DirectionChangeCostsTurnaround) {
    Bench b("bench", timing());
    uint64_t w = 0;
    b.script = [&](Bench& x) {
        std::vector<uint8_t> d(24);
        x.a.read(0, d.data(), 24, sc_core::SC_ZERO_TIME);                  // bus busy cycle 0
        w = x.cycles(x.a.write(48, d.data(), 24, sc_core::SC_ZERO_TIME));  // starts at 1 + 4
    };
    sc_core::sc_start();
    EXPECT_EQ(w, 1u + 4u + 20u + 1u);
    EXPECT_EQ(b.dram->stats().turnaround_cycles, 4u);
}

TEST_F(DramChannelTest, CountsBytesPerInitiatorAndKeepsData) {
    Bench b("bench", timing());
    std::vector<uint8_t> back(100);
    b.script = [&](Bench& x) {
        std::vector<uint8_t> d(100);
        for (int i = 0; i < 100; ++i) d[i] = uint8_t(i * 7);
        x.a.write(1000, d.data(), 100, sc_core::SC_ZERO_TIME);
        x.b.read(1000, back.data(), 100, sc_core::SC_ZERO_TIME);
        x.b.read(5000, back.data(), 10, sc_core::SC_ZERO_TIME);  // never written: zeros
    };
    sc_core::sc_start();
    EXPECT_EQ(back[99], uint8_t(99 * 7));
    EXPECT_EQ(back[0], 0u);
    const auto& s = b.dram->stats();
    ASSERT_GE(s.per_initiator.size(), 3u);
    EXPECT_EQ(s.per_initiator[1].written, 100u);
    EXPECT_EQ(s.per_initiator[1].read, 0u);
    EXPECT_EQ(s.per_initiator[2].read, 110u);
    EXPECT_EQ(s.bytes_read, 110u);
    EXPECT_EQ(s.bytes_written, 100u);
}

TEST_F(DramChannelTest, SparseStoreHoldsAHugeAddressSpace) {
    mem::DramTiming t = timing();
    t.size_bytes = uint64_t(64) << 30;  // 64 GiB, nothing allocated up front
    Bench b("bench", t);
    uint32_t v = 0xdeadbeef, r = 0;
    b.script = [&](Bench& x) {
        x.a.write((uint64_t(60) << 30) + 12, &v, 4, sc_core::SC_ZERO_TIME);
        x.a.debug_read((uint64_t(60) << 30) + 12, &r, 4);
    };
    sc_core::sc_start();
    EXPECT_EQ(r, v);
    EXPECT_EQ(b.dram->pages_touched(), 1u);
}

TEST_F(DramChannelTest, ErrorsNameTheUnitAndTheCause) {
    mem::DramTiming t = timing();
    t.size_bytes = 4096;
    Bench b("bench", t);
    test::expect_sc_reports("bvh/memory");
    b.script = [&](Bench& x) {
        uint8_t d[24];
        x.a.read(4090, d, 24, sc_core::SC_ZERO_TIME);
    };
    const std::string m = test::sc_start_error();
    EXPECT_NE(m.find("bench.a"), std::string::npos) << m;
    EXPECT_NE(m.find("ADDRESS_ERROR"), std::string::npos) << m;
    EXPECT_EQ(b.dram->stats().errors, 1u);
}

TEST_F(DramChannelTest, LongerThanABurstIsRefused) {
    Bench b("bench", timing());
    test::expect_sc_reports("bvh/memory");
    b.script = [&](Bench& x) {
        std::vector<uint8_t> d(17 * 24);
        x.a.read(0, d.data(), uint32_t(d.size()), sc_core::SC_ZERO_TIME);
    };
    const std::string m = test::sc_start_error();
    EXPECT_NE(m.find("BURST_ERROR"), std::string::npos) << m;
}

TEST_F(DramChannelTest, AnInitiatorTagOutOfRangeIsAnError) {
    // The per-initiator table is indexed by the tag: a tag past the bound is
    // refused, not a table resized to whatever a payload says (issue 21, item 19).
    Bench b("bench", timing());
    mem::MemPort wild{"wild", mem::DramChannel::kMaxInitiators};
    wild.socket.bind(b.dram->target_socket);
    test::expect_sc_reports("bvh/memory");
    b.script = [&](Bench&) {
        uint8_t d[24];
        wild.read(0, d, 24, sc_core::SC_ZERO_TIME);
    };
    const std::string m = test::sc_start_error();
    EXPECT_NE(m.find("wild: read"), std::string::npos) << m;
    EXPECT_NE(m.find("GENERIC_ERROR"), std::string::npos) << m;
    EXPECT_EQ(b.dram->stats().errors, 1u);
    EXPECT_LE(b.dram->stats().per_initiator.size(), 3u);
}

TEST_F(DramChannelTest, NeverGrantsDmi) {
    Bench b("bench", timing());
    bool granted = true;
    b.script = [&](Bench& x) {
        tlm::tlm_generic_payload gp;
        tlm::tlm_dmi dmi;
        gp.set_address(0);
        gp.set_command(tlm::TLM_READ_COMMAND);
        granted = x.a.socket->get_direct_mem_ptr(gp, dmi);
    };
    sc_core::sc_start();
    EXPECT_FALSE(granted);
}

// Byte enables are not supported: TLM_BYTE_ENABLE_ERROR_RESPONSE; a streaming
// width shorter than the length is a burst the channel does not do:
// TLM_BURST_ERROR_RESPONSE.
TEST_F(DramChannelTest, ByteEnablesAndStreamingGetTheirOwnErrors) {
    Bench b("bench", timing());
    tlm::tlm_response_status with_be = tlm::TLM_OK_RESPONSE, streaming = tlm::TLM_OK_RESPONSE;
    b.script = [&](Bench& x) {
        unsigned char data[48] = {}, be[48];
        std::fill(std::begin(be), std::end(be), 0xff);
        for (int k = 0; k < 2; ++k) {
            tlm::tlm_generic_payload gp;
            gp.set_command(tlm::TLM_READ_COMMAND);
            gp.set_address(0);
            gp.set_data_ptr(data);
            gp.set_data_length(48);
            gp.set_streaming_width(k ? 24 : 48);
            if (!k) {
                gp.set_byte_enable_ptr(be);
                gp.set_byte_enable_length(48);
            }
            sc_core::sc_time d;
            x.a.socket->b_transport(gp, d);
            (k ? streaming : with_be) = gp.get_response_status();
        }
    };
    sc_core::sc_start();
    EXPECT_EQ(with_be, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    EXPECT_EQ(streaming, tlm::TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(b.dram->stats().errors, 2u);
}
