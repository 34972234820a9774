// Test benches for single units: a sink that records every token with the cycle
// it arrived, and a fixture that gives each test a fresh simulation context.
// SystemC's report actions are global to the process, not to a context: a
// test changes them through ScopedReportActions, and the fixture restores the
// severities' actions after every test, so tests pass in any order
// (--gtest_shuffle).
#pragma once

#include "memory/transaction_record.h"
#include "params/subtree_config.h"
#include "sc_report_hook.h"
#include "sim/clock_domain.h"
#include "sim/simcontext.h"

#include <gtest/gtest.h>
#include <systemc>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace bvh::test {

// Sets the actions of one message type or one severity until it goes out of scope.
class ScopedReportActions {
public:
    ScopedReportActions(const char* msg_type, sc_core::sc_actions a)
        : m_type(msg_type), m_saved(sc_core::sc_report_handler::set_actions(msg_type, a)) {}
    ScopedReportActions(sc_core::sc_severity s, sc_core::sc_actions a)
        : m_severity(s), m_by_severity(true), m_saved(sc_core::sc_report_handler::set_actions(s, a)) {}
    ~ScopedReportActions() {
        if (m_by_severity)
            sc_core::sc_report_handler::set_actions(m_severity, m_saved);
        else
            sc_core::sc_report_handler::set_actions(m_type.c_str(), m_saved);
    }
    ScopedReportActions(const ScopedReportActions&) = delete;
    ScopedReportActions& operator=(const ScopedReportActions&) = delete;

private:
    std::string m_type;
    sc_core::sc_severity m_severity = sc_core::SC_INFO;
    bool m_by_severity = false;
    sc_core::sc_actions m_saved;
};

class ScTest : public ::testing::Test {
protected:
    ScTest() {
        sim::fresh_simcontext();
        // set_actions returns the previous actions: read each and put it back.
        for (int s = 0; s < sc_core::SC_MAX_SEVERITY; ++s) {
            const auto sev = static_cast<sc_core::sc_severity>(s);
            m_saved[s] = sc_core::sc_report_handler::set_actions(sev, sc_core::SC_UNSPECIFIED);
            sc_core::sc_report_handler::set_actions(sev, m_saved[s]);
        }
    }
    ~ScTest() override {
        for (int s = 0; s < sc_core::SC_MAX_SEVERITY; ++s)
            sc_core::sc_report_handler::set_actions(static_cast<sc_core::sc_severity>(s), m_saved[s]);
    }

private:
    std::array<sc_core::sc_actions, sc_core::SC_MAX_SEVERITY> m_saved{};
};

// Runs the simulation and returns the message of the SystemC error it stops
// with (the test names its type with expect_sc_reports); fails the test when
// the simulation ends without one.
inline std::string sc_start_error() {
    try {
        sc_core::sc_start();
    } catch (const sc_core::sc_report& e) {
        return e.what();
    }
    ADD_FAILURE() << "the simulation ended without an error";
    return {};
}

// What every bench of one subtree-builder unit has: the configuration (set it
// before making the unit), a 500 MHz clock, and drive(), the process that feeds
// the unit its tokens.
struct UnitBench : sc_core::sc_module {
    hw::SubtreeConfig cfg;
    sim::ClockDomain clk{2.0};

    explicit UnitBench(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
        SC_HAS_PROCESS(UnitBench);
        SC_THREAD(drive);
    }
    virtual void drive() = 0;
};

// Items that fall due at given cycles, for a stub that answers each when it is
// due: pop_due() (from a thread process) waits for the earliest and returns
// it; items due at the same cycle come in the order they were pushed.
template <class T>
class DueQueue {
public:
    explicit DueQueue(const sim::ClockDomain& clk) : m_clk(clk) {}

    void push(uint64_t due, const T& item) {
        m_items.push_back({due, item});
        m_pushed.notify(sc_core::SC_ZERO_TIME);
    }
    T pop_due() {
        for (;;) {
            if (m_items.empty()) {
                sc_core::wait(m_pushed);
                continue;
            }
            auto next = std::min_element(m_items.begin(), m_items.end(),
                                         [](const auto& a, const auto& b) { return a.first < b.first; });
            if (next->first > m_clk.now()) {
                sc_core::wait(m_clk.cycles(next->first - m_clk.now()), m_pushed);
                continue;
            }
            const T item = next->second;
            m_items.erase(next);
            return item;
        }
    }

private:
    const sim::ClockDomain& m_clk;
    std::vector<std::pair<uint64_t, T>> m_items;
    sc_core::sc_event m_pushed;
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
