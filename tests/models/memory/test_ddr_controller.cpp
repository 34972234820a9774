// The DDR controller timing alone (plain C++, exact cycles computed from the
// timing struct) and through a DRAM channel's TLM socket.
#include "memory/ddr_controller.h"
#include "memory/dram_channel.h"
#include "memory/mem_port.h"
#include "sc_fixture.h"

#include <algorithm>
#include <map>
#include <random>

using namespace bvh;

namespace {

mem::DramTiming ddr_timing() {
    mem::DramTiming t;
    t.model = mem::DramModel::ddr;
    return t;
}

// One controller and its counts, with addresses named by bank and row.
struct Ddr {
    mem::DramTiming t = ddr_timing();
    mem::DdrController c{t};
    mem::DramCommandCounts k;
    const mem::DdrTiming& d = t.ddr;
    const uint64_t burst = c.burst_bytes();
    const uint64_t burst_cycles = d.burst_length / 2;
    uint64_t address(unsigned bank, uint64_t row, uint64_t column_burst = 0) const {
        const uint64_t per_row = d.columns / d.burst_length;
        return ((row * d.banks + bank) * per_row + column_burst) * burst;
    }
    mem::DramAccess read(uint64_t cycle, uint64_t addr, uint64_t bytes = 0, unsigned who = 1) {
        return c.serve(mem::DramRequest{cycle, addr, bytes ? bytes : burst, false, who}, k);
    }
    mem::DramAccess write(uint64_t cycle, uint64_t addr, uint64_t bytes = 0, unsigned who = 1) {
        return c.serve(mem::DramRequest{cycle, addr, bytes ? bytes : burst, true, who}, k);
    }
};

}  // namespace

TEST(DdrController, MappingKeepsAStreamInOneRowThenMovesToTheNextBank) {
    Ddr x;
    EXPECT_EQ(x.burst, 96u);  // BL8 on a 96-bit channel
    const uint64_t row_bytes = uint64_t(x.d.columns) * x.t.bytes_per_cycle / 2;
    const auto a = x.c.locate(0), b = x.c.locate(row_bytes - 1), n = x.c.locate(row_bytes);
    EXPECT_EQ(a.bank, b.bank);
    EXPECT_EQ(a.row, b.row);
    EXPECT_EQ(b.column_burst, x.d.columns / x.d.burst_length - 1);
    EXPECT_EQ(n.bank, a.bank + 1);
    EXPECT_EQ(n.row, a.row);
    EXPECT_EQ(x.c.locate(row_bytes * x.d.banks).row, 1u);
    EXPECT_EQ(x.c.locate(row_bytes * x.d.banks).bank, 0u);
}

TEST(DdrController, RowMissAndRowHitLatencies) {
    Ddr x;
    // A closed bank: ACT, tRCD, READ, CL, one burst.
    EXPECT_EQ(x.read(0, x.address(0, 0)).done, x.d.trcd + x.d.cl + x.burst_cycles);
    // The row is open: READ, CL, one burst.
    const uint64_t t = 1000;
    EXPECT_EQ(x.read(t, x.address(0, 0, 5)).done - t, x.d.cl + x.burst_cycles);
    // Another row of the same bank: PRE, tRP, ACT, tRCD, READ, CL, one burst.
    EXPECT_EQ(x.read(2 * t, x.address(0, 3)).done - 2 * t, x.d.trp + x.d.trcd + x.d.cl + x.burst_cycles);
    // A write hit: WRITE, CWL, one burst.
    EXPECT_EQ(x.write(3 * t, x.address(0, 3, 1)).done - 3 * t, x.d.cwl + x.burst_cycles);
    EXPECT_EQ(x.k.row_misses, 1u);
    EXPECT_EQ(x.k.row_hits, 2u);
    EXPECT_EQ(x.k.row_conflicts, 1u);
    EXPECT_EQ(x.k.activates, 2u);
    EXPECT_EQ(x.k.precharges, 1u);
    EXPECT_EQ(x.k.read_bursts, 3u);
    EXPECT_EQ(x.k.write_bursts, 1u);
}

TEST(DdrController, ATransactionIsCutIntoBurstsThatStreamFromTheOpenRow) {
    Ddr x;
    // 384 bytes from 0: four bursts back to back after one activate.
    const auto a = x.read(0, 0, 4 * x.burst);
    EXPECT_EQ(a.start, x.d.trcd + x.d.cl);
    EXPECT_EQ(a.done, x.d.trcd + x.d.cl + 4 * x.burst_cycles);
    EXPECT_EQ(a.bus_cycles, 4 * x.burst_cycles);
    // 28 bytes across a burst boundary move two whole bursts.
    EXPECT_EQ(x.read(1000, x.burst - 10, 28).bus_cycles, 2 * x.burst_cycles);
    EXPECT_EQ(x.k.read_bursts, 6u);
    EXPECT_EQ(x.k.activates, 1u);
}

TEST(DdrController, RequestArrivingDuringARefreshWaitsForItsEnd) {
    Ddr x;
    const uint64_t t = x.d.trefi + 10;  // REF issued at tREFI on an idle channel
    const auto a = x.read(t, x.address(2, 7));
    EXPECT_EQ(a.done, x.d.trefi + x.d.trfc + x.d.trcd + x.d.cl + x.burst_cycles);
    EXPECT_EQ(x.k.refreshes, 1u);
    EXPECT_EQ(x.k.refresh_stall_cycles, x.d.trefi + x.d.trfc - t);
}

TEST(DdrController, RefreshClosesTheOpenRows) {
    Ddr x;
    const uint64_t open = x.d.trefi - 100;
    x.read(open, x.address(1, 4));  // bank 1 row 4 open from `open`
    // Would be a row hit; but REF is due: PRE at tREFI, REF tRP later, then ACT again.
    const auto a = x.read(x.d.trefi + 1, x.address(1, 4, 1));
    EXPECT_EQ(a.done, x.d.trefi + x.d.trp + x.d.trfc + x.d.trcd + x.d.cl + x.burst_cycles);
    EXPECT_EQ(x.k.precharges, 1u);
    EXPECT_EQ(x.k.activates, 2u);
    EXPECT_EQ(x.k.row_hits, 0u);
    EXPECT_EQ(x.k.row_misses, 2u);
}

TEST(DdrController, IdleRefreshesAreAllCounted) {
    Ddr x;
    const uint64_t t = 10ull * x.d.trefi + 5;  // REF 10 at 10 tREFI: the request waits for it
    EXPECT_EQ(x.c.refreshes_pending(t), 10u);  // due, not issued until a request comes
    EXPECT_EQ(x.c.refreshes_pending(x.d.trefi - 1), 0u);
    EXPECT_EQ(x.read(t, 0).done, 10ull * x.d.trefi + x.d.trfc + x.d.trcd + x.d.cl + x.burst_cycles);
    EXPECT_EQ(x.k.refreshes, 10u);
    EXPECT_EQ(x.c.refreshes_pending(t), 0u);
    EXPECT_EQ(x.read(11ull * x.d.trefi - 1000, 96).done, 11ull * x.d.trefi - 1000 + x.d.cl + x.burst_cycles);
    EXPECT_EQ(x.k.refreshes, 10u);
}

TEST(DdrController, BanksOverlapTheirActivatesButOneBankDoesNot) {
    const uint64_t lat = 0;
    {
        Ddr x;  // two banks: the second ACT tRRD after the first; its data right behind the first burst
        const auto a = x.read(lat, x.address(0, 0)), b = x.read(lat, x.address(1, 0));
        EXPECT_EQ(a.done, x.d.trcd + x.d.cl + x.burst_cycles);
        const uint64_t col2 = std::max<uint64_t>(x.d.trrd + x.d.trcd, x.d.trcd + x.d.tccd);
        EXPECT_EQ(b.done, col2 + x.d.cl + x.burst_cycles);
        EXPECT_LT(b.done, 2 * a.done);
    }
    {
        Ddr x;  // one bank, two rows: PRE after tRAS (and tRTP), ACT after tRP and tRC
        const auto a = x.read(lat, x.address(0, 0)), b = x.read(lat, x.address(0, 1));
        const uint64_t pre = std::max<uint64_t>(x.d.tras, x.d.trcd + x.d.trtp);
        const uint64_t act = std::max<uint64_t>(pre + x.d.trp, x.d.trc);
        EXPECT_EQ(b.done, act + x.d.trcd + x.d.cl + x.burst_cycles);
        EXPECT_GT(b.done, 2 * a.done);
    }
}

TEST(DdrController, FourActivatesPerFawWindow) {
    Ddr x;
    for (unsigned bank = 0; bank < 4; ++bank) x.read(0, x.address(bank, 0));
    // The fifth ACT waits for tFAW after the first (at 0), not just tRRD after the fourth.
    const auto e = x.read(0, x.address(4, 0));
    EXPECT_EQ(e.start, std::max<uint64_t>(x.d.tfaw, 4 * x.d.trrd) + x.d.trcd + x.d.cl);
}

TEST(DdrController, DirectionChangesCostWriteToReadAndReadToWrite) {
    {
        Ddr x;
        const auto w = x.write(0, x.address(0, 0));  // WRITE at tRCD
        const uint64_t wcol = x.d.trcd;
        EXPECT_EQ(w.done, wcol + x.d.cwl + x.burst_cycles);
        const auto r = x.read(0, x.address(0, 0, 1));  // READ tWTR after the write data
        const uint64_t rcol = wcol + x.d.cwl + x.burst_cycles + x.d.twtr;
        EXPECT_EQ(r.done, rcol + x.d.cl + x.burst_cycles);
        EXPECT_EQ(r.turnaround_cycles, rcol - (wcol + x.d.tccd));
    }
    {
        Ddr x;
        x.read(0, x.address(0, 0));  // READ at tRCD
        const uint64_t rcol = x.d.trcd;
        const auto w = x.write(0, x.address(0, 0, 1));  // WRITE tRTW after the READ
        const uint64_t wcol = rcol + x.d.trtw;
        EXPECT_EQ(w.done, wcol + x.d.cwl + x.burst_cycles);
        const uint64_t without = std::max<uint64_t>(rcol + x.d.tccd, rcol + x.d.cl + x.burst_cycles - x.d.cwl);
        EXPECT_EQ(w.turnaround_cycles, wcol - without);
    }
}

TEST(DdrController, QueueBoundsOutstandingRequestsPerInitiator) {
    Ddr x;
    x.t.ddr.queue_depth = 2;
    mem::DdrController c{x.t};
    mem::DramCommandCounts k;
    auto read = [&](unsigned bank, unsigned who) {
        return c.serve(mem::DramRequest{0, x.address(bank, 0), x.burst, false, who}, k);
    };
    const auto first = read(0, 1);
    read(1, 1);
    // The third request of initiator 1 is seen only when its first has completed.
    const auto third = read(2, 1);
    EXPECT_EQ(third.done, first.done + x.d.trcd + x.d.cl + x.burst_cycles);
    EXPECT_EQ(k.queue_stall_cycles, first.done);
    // Another initiator has its own queue.
    Ddr y;
    y.read(0, y.address(0, 0), 0, 1);
    y.read(0, y.address(1, 0), 0, 1);
    const auto other = y.read(0, y.address(2, 0), 0, 2);
    EXPECT_LT(other.done, third.done);
    EXPECT_EQ(y.k.queue_stall_cycles, 0u);
}

TEST(DdrController, EarlierRequestAfterALaterOneIsServedInArrivalOrder) {
    Ddr x;
    const auto late = x.read(500, x.address(0, 0));
    const auto early = x.read(100, x.address(0, 0, 1));  // row open, but behind the first on the bus
    EXPECT_GE(early.start, late.end);
    EXPECT_EQ(early.done, late.done + x.d.tccd);
}

TEST(DdrController, RandomTrafficNeverExceedsThePeak) {
    Ddr x;
    std::mt19937_64 rng(7);
    std::vector<mem::DramAccess> got;
    uint64_t t = 0, bursts = 0;
    for (int i = 0; i < 20000; ++i) {
        t += rng() % 3 == 0 ? rng() % 40 : 0;  // clusters of simultaneous requests
        const uint64_t bytes = 1 + rng() % (16 * 24), addr = (rng() % (uint64_t(64) << 20));
        const bool write = rng() % 3 == 0;
        const auto a = x.c.serve(mem::DramRequest{t, addr, bytes, write, unsigned(rng() % 4)}, x.k);
        ASSERT_LE(bytes, (a.end - a.start) * x.t.bytes_per_cycle) << i;
        ASSERT_GE(a.done, t + std::min(x.d.cl, x.d.cwl) + x.burst_cycles) << i;
        bursts += (addr + bytes - 1) / x.burst - addr / x.burst + 1;
        got.push_back(a);
    }
    // In service order the data bus never carries two transfers at once...
    for (std::size_t i = 1; i < got.size(); ++i) ASSERT_GE(got[i].start, got[i - 1].end) << i;
    // ... and every 1000-cycle window carries at most 1000 cycles of data.
    std::map<uint64_t, uint64_t> busy;
    uint64_t total = 0;
    for (const auto& a : got) {
        for (uint64_t c = a.start; c < a.end; ++c) ++busy[c / 1000];
        total += a.bus_cycles;
    }
    for (const auto& [w, n] : busy) ASSERT_LE(n, 1000u) << "window " << w;
    EXPECT_EQ(total, bursts * x.burst_cycles);
    EXPECT_EQ(x.k.read_bursts + x.k.write_bursts, bursts);
    EXPECT_EQ(x.k.row_hits + x.k.row_misses + x.k.row_conflicts, bursts);
    EXPECT_GT(x.k.refreshes, 0u);
}

namespace {
struct Bench : sc_core::sc_module {
    mem::DramChannel dram;
    mem::MemPort port{"port", 3};
    std::function<void(Bench&)> script;
    Bench(const sc_core::sc_module_name& n, const mem::DramTiming& t) : sc_core::sc_module(n), dram("dram", 0, t) {
        port.socket.bind(dram.target_socket);
        SC_HAS_PROCESS(Bench);
        SC_THREAD(run);
    }
    void run() { script(*this); }
};
using DdrChannelTest = test::ScTest;
}  // namespace

TEST_F(DdrChannelTest, TheChannelAnnotatesTheControllersDelayAndCounts) {
    const mem::DramTiming t = ddr_timing();
    Bench b("bench", t);
    sc_core::sc_time first, hit;
    b.script = [&](Bench& x) {
        std::vector<uint8_t> d(384);
        first = x.port.read(0, d.data(), 384, sc_core::SC_ZERO_TIME);
        sc_core::wait(first);
        hit = x.port.read(384, d.data(), 96, sc_core::SC_ZERO_TIME);
    };
    sc_core::sc_start();
    const sc_core::sc_time period(t.clock_period_ns, sc_core::SC_NS);
    EXPECT_EQ(first, period * double(t.ddr.trcd + t.ddr.cl + 4 * (t.ddr.burst_length / 2)));
    EXPECT_EQ(hit, period * double(t.ddr.cl + t.ddr.burst_length / 2));
    const auto& s = b.dram.stats();
    EXPECT_EQ(s.commands.read_bursts, 5u);
    EXPECT_EQ(s.commands.activates, 1u);
    EXPECT_EQ(s.busy_cycles, 5u * 4u);
    ASSERT_GE(s.per_initiator.size(), 4u);
    EXPECT_EQ(s.per_initiator[3].busy_cycles, 5u * 4u);
    EXPECT_EQ(s.per_initiator[3].read, 384u + 96u);
}

TEST(DdrTimingProblems, ImpossibleTimingsNameTheKey) {
    auto first = [](mem::DramTiming t) {
        const auto p = t.problems();
        return p.empty() ? std::string() : p.front();
    };
    mem::DramTiming t = ddr_timing();
    EXPECT_EQ(first(t), "");
    t.ddr.tras = 5;
    EXPECT_NE(first(t).find("dram.ddr.tras = 5: must be >= dram.ddr.trcd (7)"), std::string::npos) << first(t);
    t = ddr_timing();
    t.ddr.trfc = t.ddr.trefi;
    EXPECT_NE(first(t).find("dram.ddr.trfc"), std::string::npos) << first(t);
    t = ddr_timing();
    t.ddr.queue_depth = 0;
    EXPECT_NE(first(t).find("dram.ddr.queue_depth = 0"), std::string::npos) << first(t);
    t = ddr_timing();
    t.ddr.columns = 1020;
    EXPECT_NE(first(t).find("dram.ddr.columns"), std::string::npos) << first(t);
    t = ddr_timing();
    t.bytes_per_cycle = 25;
    EXPECT_NE(first(t).find("dram.bytes_per_cycle = 25"), std::string::npos) << first(t);
    t.model = mem::DramModel::simple;  // the simple model has no DDR constraints
    EXPECT_EQ(first(t), "");
}
