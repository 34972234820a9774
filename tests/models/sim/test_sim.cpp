#include "sc_fixture.h"
#include "sim/asan_stack.h"
#include "sim/clock_domain.h"
#include "sim/fifo_inputs.h"
#include "sim/lazy_fifo.h"

#include <vector>

using namespace bvh;

namespace {

using SimHelpersTest = test::ScTest;

// A writer that fills a FIFO of depth 2 with 5 tokens (blocking when full) and
// a reader that waits 10 cycles, then reads with blocking reads: every token
// arrives, and each blocked write resumes in the cycle of the read that freed
// its slot. The same on an sc_fifo and on a LazyFifo.
template <class Fifo>
std::vector<uint64_t> blocked_writer_times() {
    sim::fresh_simcontext();
    struct Top : sc_core::sc_module {
        sim::ClockDomain clk{2.0};
        Fifo fifo{"fifo", 2};
        sc_core::sc_fifo_in<int> in{"in"};
        sc_core::sc_fifo_out<int> out{"out"};
        std::vector<uint64_t> written_at;
        std::vector<int> got;
        explicit Top(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
            in.bind(fifo);
            out.bind(fifo);
            SC_HAS_PROCESS(Top);
            SC_THREAD(writer);
            SC_THREAD(reader);
        }
        void writer() {
            for (int k = 0; k < 5; ++k) {
                out->write(k);
                written_at.push_back(clk.now());
            }
        }
        void reader() {
            clk.wait_cycles(10);
            for (int k = 0; k < 5; ++k) {
                got.push_back(in->read());
                clk.wait_cycles(3);
            }
        }
    } top("top");
    sc_core::sc_start();
    EXPECT_EQ(top.got, (std::vector<int>{0, 1, 2, 3, 4}));
    return top.written_at;
}

}  // namespace

TEST_F(SimHelpersTest, LazyFifoWakesABlockedWriterAndReaderAsAnScFifoDoes) {
    const auto lazy = blocked_writer_times<sim::LazyFifo<int>>();
    const auto plain = blocked_writer_times<sc_core::sc_fifo<int>>();
    EXPECT_EQ(lazy, plain);
    // Two fit at once; the third waits for the first read at cycle 10.
    ASSERT_EQ(lazy.size(), 5u);
    EXPECT_EQ(lazy[1], 0u);
    EXPECT_EQ(lazy[2], 10u);
}

TEST_F(SimHelpersTest, DrainReadsEveryWaitingTokenAndStopsWhenTakeSaysSo) {
    struct Top : sc_core::sc_module {
        sim::ClockDomain clk{2.0};
        sim::LazyFifo<int> fifo{"fifo", 8};
        sc_core::sc_fifo_in<int> in{"in"};
        sc_core::sc_fifo_out<int> out{"out"};
        std::vector<int> all, first_two;
        bool empty_read = true, stopped_read = false, rest_read = false;
        explicit Top(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
            in.bind(fifo);
            out.bind(fifo);
            SC_HAS_PROCESS(Top);
            SC_THREAD(run);
        }
        void run() {
            empty_read = sim::drain(in, [&](int) {});
            for (int k = 0; k < 5; ++k) out->write(k);
            sc_core::wait(sc_core::SC_ZERO_TIME);  // the writes become readable
            stopped_read = sim::drain(in, [&](int x) {
                first_two.push_back(x);
                return first_two.size() < 2;
            });
            rest_read = sim::drain(in, [&](int x) { all.push_back(x); });
        }
    } top("top");
    sc_core::sc_start();
    EXPECT_FALSE(top.empty_read);
    EXPECT_TRUE(top.stopped_read);
    EXPECT_EQ(top.first_two, (std::vector<int>{0, 1}));
    EXPECT_TRUE(top.rest_read);
    EXPECT_EQ(top.all, (std::vector<int>{2, 3, 4}));
}

TEST_F(SimHelpersTest, InputWaitAndStaticSensitivityWakeOnATokenAtAnyInput) {
    struct Top : sc_core::sc_module {
        sim::ClockDomain clk{2.0};
        sim::LazyFifo<int> a{"a", 4}, b{"b", 4}, c{"c", 4}, d{"d", 4};
        sc_core::sc_vector<sc_core::sc_fifo_in<int>> in{"in", 2};
        sc_core::sc_vector<sc_core::sc_fifo_in<int>> in_static{"in_static", 2};
        sc_core::sc_fifo_out<int> out_a{"out_a"}, out_b{"out_b"}, out_c{"out_c"}, out_d{"out_d"};
        std::vector<uint64_t> woke, woke_static;
        explicit Top(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
            in[0].bind(a), in[1].bind(b), out_a.bind(a), out_b.bind(b);
            in_static[0].bind(c), in_static[1].bind(d), out_c.bind(c), out_d.bind(d);
            SC_HAS_PROCESS(Top);
            SC_THREAD(listen);
            SC_THREAD(listen_static);
            sim::sensitive_to_tokens(sensitive, in_static);
            SC_THREAD(send);
        }
        void listen() {
            sim::InputWait inputs;
            inputs << in;
            while (woke.size() < 2) {
                bool got = false;
                for (auto& i : in) got |= sim::drain(i, [&](int) { woke.push_back(clk.now()); });
                if (!got) inputs.wait();
            }
        }
        void listen_static() {
            while (woke_static.size() < 2) {
                bool got = false;
                for (auto& i : in_static) got |= sim::drain(i, [&](int) { woke_static.push_back(clk.now()); });
                if (!got) sc_core::wait();
            }
        }
        void send() {
            clk.wait_cycles(5);
            out_b->write(1);
            out_d->write(1);
            clk.wait_cycles(7);
            out_a->write(2);
            out_c->write(2);
        }
    } top("top");
    sc_core::sc_start();
    EXPECT_EQ(top.woke, (std::vector<uint64_t>{5, 12}));
    EXPECT_EQ(top.woke_static, (std::vector<uint64_t>{5, 12}));
}

TEST_F(SimHelpersTest, ClockDomainNowFollowsTimeAcrossWaitsAndDomains) {
    struct Top : sc_core::sc_module {
        sim::ClockDomain fast{2.0}, slow{5.0};
        std::vector<uint64_t> seen;
        explicit Top(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
            SC_HAS_PROCESS(Top);
            SC_THREAD(run);
        }
        void run() {
            for (int k = 0; k < 4; ++k) {
                seen.push_back(fast.now());
                seen.push_back(fast.now());  // the same instant again
                seen.push_back(slow.now());
                fast.wait_cycles(3);  // 6 ns
            }
        }
    } top("top");
    sc_core::sc_start();
    // fast: 0, 3, 6, 9 cycles; slow (5 ns): 0, 6/5, 12/5, 18/5 rounded down.
    EXPECT_EQ(top.seen, (std::vector<uint64_t>{0, 0, 0, 3, 3, 1, 6, 6, 2, 9, 9, 3}));
}

// SystemC 2.3.4 does not tell ASan of the switch out of a thread process that
// returns, so after such a simulation ASan's record of the main thread's stack
// is the process's stack, which is unmapped with the process; LeakSanitizer
// scans it at exit and crashed 1 run in 30 (sim/asan_stack.h). Both ways back
// to the test's code put the record back on the stack the test runs on.
TEST_F(SimHelpersTest, AsanRecordsTheCallersStackAfterAThreadProcessReturns) {
#ifndef BVHSIM_ASAN
    GTEST_SKIP() << "not an AddressSanitizer build";
#endif
    struct Top : sc_core::sc_module {
        sim::ClockDomain clk{2.0};
        bool done = false;
        explicit Top(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
            SC_HAS_PROCESS(Top);
            SC_THREAD(run);
        }
        void run() {
            clk.wait_cycles(3);
            done = true;  // returns: the process ends and SystemC aborts its coroutine
        }
    };
    const void* frame = __builtin_frame_address(0);
    {
        Top top("top");
        sim::simulate_to_end(
            "top", top.clk, [&] { return top.done; }, [] { return std::string(); });
        EXPECT_TRUE(sim::asan_stack_record().contains(frame)) << "after simulate_to_end";
    }
    sim::fresh_simcontext();
    {
        Top top("top");
        sc_core::sc_start();
        EXPECT_TRUE(top.done);
    }
    sim::fresh_simcontext();
    EXPECT_TRUE(sim::asan_stack_record().contains(frame)) << "after fresh_simcontext";
}
