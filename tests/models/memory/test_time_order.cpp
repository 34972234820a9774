// The detailed level's DRAM rule (memory/time_order.h): a time-ordered channel
// serves requests in simulated-time order with a fixed tie rule, so neither
// the order in which the kernel runs the initiators' processes nor how far an
// initiator runs ahead changes a cycle. Without a TimeOrder (the transaction
// level) both do, which the last test shows: these tests can fail.
#include "memory/dram_channel.h"
#include "memory/mem_port.h"
#include "memory/time_order.h"
#include "sc_fixture.h"

#include <array>
#include <functional>
#include <memory>
#include <vector>

using namespace bvh;

namespace {

// Initiators 1 and 2, each in its own thread, on one DDR channel. Each issues
// `requests` reads: the first at cycle 0, each next one `gap` cycles after
// the previous one's data is back. `ahead` cycles: how far initiator 2 issues
// ahead of simulation time at most (its quantum: requests issued with an
// annotated delay), as a decoupled initiator does.
// `b_first`: the kernel creates initiator 2's process first (and so, in this
// kernel, runs it first within a delta cycle).
struct Bench : sc_core::sc_module {
    std::unique_ptr<mem::TimeOrder> order;
    std::unique_ptr<mem::DramChannel> dram;
    mem::MemPort a{"a", 1}, b{"b", 2};
    const sc_core::sc_time period;
    unsigned requests = 6, gap = 3, ahead = 0;
    std::array<std::vector<uint64_t>, 2> done;  // per initiator: the cycle each read's data came

    Bench(const sc_core::sc_module_name& n, const mem::DramTiming& t, bool time_ordered, bool b_first)
        : sc_core::sc_module(n), period(t.clock_period_ns, sc_core::SC_NS) {
        if (time_ordered) order = std::make_unique<mem::TimeOrder>("order");
        dram = std::make_unique<mem::DramChannel>("dram", 0, t);
        dram->set_time_order(order.get());
        a.socket.bind(dram->target_socket);
        b.socket.bind(dram->target_socket);
        SC_HAS_PROCESS(Bench);
        if (b_first) {
            SC_THREAD(run_b);
            SC_THREAD(run_a);
        } else {
            SC_THREAD(run_a);
            SC_THREAD(run_b);
        }
    }
    uint64_t now() const { return sc_core::sc_time_stamp().value() / period.value(); }
    void run(mem::MemPort& port, unsigned who, unsigned quantum) {
        std::vector<uint8_t> d(64);
        uint64_t local = 0;  // cycles ahead of simulation time
        for (unsigned k = 0; k < requests; ++k) {
            // Each initiator reads its own rows: the two contend for the bank and the bus.
            const sc_core::sc_time t = port.read((who * 1024 + k) * 8192u, d.data(), 64, period * double(local));
            const uint64_t data = now() + t.value() / period.value();
            done[who - 1].push_back(data);
            // Decoupled: the next request is issued at `next` through its delay,
            // and the thread waits only once it is more than `quantum` ahead.
            local = data + gap - now();
            if (local > quantum) {
                sc_core::wait(period * double(local));
                local = 0;
            }
        }
    }
    void run_a() { run(a, 1, 0); }
    void run_b() { run(b, 2, ahead); }
};

mem::DramTiming ddr() {
    mem::DramTiming t;
    t.model = mem::DramModel::ddr;
    return t;
}

using TimeOrderTest = test::ScTest;

std::array<std::vector<uint64_t>, 2> run_bench(bool time_ordered, bool b_first, unsigned ahead,
                                               mem::DramChannel::Stats* stats = nullptr) {
    sim::fresh_simcontext();
    Bench b("bench", ddr(), time_ordered, b_first);
    b.ahead = ahead;
    sc_core::sc_start();
    if (stats) *stats = b.dram->stats();
    return b.done;
}

}  // namespace

TEST_F(TimeOrderTest, ProcessOrderChangesNoCycle) {
    mem::DramChannel::Stats s1, s2;
    const auto first = run_bench(true, false, 0, &s1);
    const auto second = run_bench(true, true, 0, &s2);
    EXPECT_EQ(first, second);
    EXPECT_EQ(s1.busy_cycles, s2.busy_cycles);
    EXPECT_EQ(s1.commands.row_hits, s2.commands.row_hits);
    EXPECT_EQ(s1.commands.activates, s2.commands.activates);
    ASSERT_EQ(first[0].size(), 6u);
    ASSERT_EQ(first[1].size(), 6u);
}

TEST_F(TimeOrderTest, RunningAheadChangesNoCycle) {
    const auto synced = run_bench(true, false, 0);
    for (unsigned ahead : {1u, 7u, 100u, 5000u}) EXPECT_EQ(run_bench(true, false, ahead), synced) << ahead;
    for (unsigned ahead : {7u, 5000u}) EXPECT_EQ(run_bench(true, true, ahead), synced) << ahead;
}

TEST_F(TimeOrderTest, TieGoesToTheLowerInitiatorId) {
    // Both first reads are issued at cycle 0: initiator 1's is served first,
    // whichever process runs first, so its data comes first.
    for (bool b_first : {false, true}) {
        const auto d = run_bench(true, b_first, 0);
        EXPECT_LT(d[0][0], d[1][0]) << b_first;
    }
}

TEST_F(TimeOrderTest, ArrivalOrderDependsOnProcessOrderAndRunAhead) {
    // The transaction level's channel (no TimeOrder) serves in arrival order:
    // the same requests give other cycles when the other process runs first,
    // or when initiator 2 books the channel ahead of simulation time. This is
    // what the tests above hold the detailed level against.
    const auto a_first = run_bench(false, false, 0), b_first = run_bench(false, true, 0);
    EXPECT_NE(a_first, b_first);
    EXPECT_LT(b_first[1][0], b_first[0][0]);  // 2's request arrived first and was served first
    EXPECT_NE(run_bench(false, false, 5000), run_bench(true, false, 5000));
}

TEST_F(TimeOrderTest, AMethodMayNotCallATimeOrderedChannel) {
    struct M : sc_core::sc_module {
        mem::TimeOrder order{"order"};
        mem::DramChannel dram;
        mem::MemPort p{"p", 1};
        explicit M(const sc_core::sc_module_name& n) : sc_core::sc_module(n), dram("dram", 0, ddr()) {
            dram.set_time_order(&order);
            p.socket.bind(dram.target_socket);
            SC_HAS_PROCESS(M);
            SC_METHOD(go);
        }
        void go() {
            uint8_t d[8];
            p.read(0, d, 8, sc_core::SC_ZERO_TIME);
        }
    };
    M m("m");
    test::expect_sc_reports("bvh/dram");
    const std::string msg = test::sc_start_error();
    EXPECT_NE(msg.find("from SC_THREADs only"), std::string::npos) << msg;
}

TEST_F(TimeOrderTest, ASimulationHasOneTimeOrder) {
    // Two would each see the other's pending method as activity at the
    // current time and defer forever: the second is refused by name.
    mem::TimeOrder first("first");
    test::expect_sc_reports("bvh/dram");
    std::string msg;
    try {
        mem::TimeOrder second("second");
    } catch (const sc_core::sc_report& e) {
        msg = e.what();
    }
    EXPECT_NE(msg.find("a simulation has one TimeOrder (first exists)"), std::string::npos) << msg;
}

TEST_F(TimeOrderTest, TwoProcessesWithOneTagAreAnError) {
    // Their order within a round would be the kernel's: refused, not served.
    struct Two : sc_core::sc_module {
        mem::TimeOrder order{"order"};
        mem::DramChannel dram;
        mem::MemPort p{"p", 1}, q{"q", 1};
        explicit Two(const sc_core::sc_module_name& n) : sc_core::sc_module(n), dram("dram", 0, ddr()) {
            dram.set_time_order(&order);
            p.socket.bind(dram.target_socket);
            q.socket.bind(dram.target_socket);
            SC_HAS_PROCESS(Two);
            SC_THREAD(run_p);
            SC_THREAD(run_q);
        }
        void read(mem::MemPort& port) {
            uint8_t d[8];
            port.read(0, d, 8, sc_core::SC_ZERO_TIME);
        }
        void run_p() { read(p); }
        void run_q() { read(q); }
    };
    Two two("two");
    test::expect_sc_reports("bvh/dram");
    const std::string msg = test::sc_start_error();
    EXPECT_NE(msg.find("two requests of initiator 1 at one instant"), std::string::npos) << msg;
}
