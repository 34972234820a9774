// Test benches for single units: a sink that records every token with the cycle
// it arrived, and a fixture that gives each test a fresh simulation context.
#pragma once

#include "memory/transaction_record.h"
#include "sim/clock_domain.h"
#include "sim/simcontext.h"

#include <gtest/gtest.h>
#include <systemc>

#include <vector>

namespace bvh::test {

class ScTest : public ::testing::Test {
protected:
    ScTest() { sim::fresh_simcontext(); }
};

// Keeps every DRAM transaction a channel reports.
struct Recorder : mem::TransactionSink {
    std::vector<mem::TransactionRecord> all;
    void record(const mem::TransactionRecord& r) override { all.push_back(r); }
};

template <class T>
class FifoSink : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<T> in{"in"};
    struct Item {
        T token;
        uint64_t cycle;
    };
    std::vector<Item> got;

    FifoSink(const sc_core::sc_module_name& n, const sim::ClockDomain& clk) : sc_core::sc_module(n), m_clk(clk) {
        SC_HAS_PROCESS(FifoSink);
        SC_THREAD(run);
    }

private:
    void run() {
        for (;;) {
            T t = in.read();
            got.push_back({t, m_clk.now()});
        }
    }
    const sim::ClockDomain& m_clk;
};

}  // namespace bvh::test
