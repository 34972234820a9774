// A clock as a period, not an sc_clock: units count cycles in integers and
// convert to sc_time only to wait (STYLE.md C5; gem5 Clocked, VCML clk_desc).
#pragma once

#include <systemc>

#include <cstdint>

namespace bvh::sim {

class ClockDomain {
public:
    explicit ClockDomain(double period_ns) : m_period(period_ns, sc_core::SC_NS) {}

    const sc_core::sc_time& period() const { return m_period; }
    sc_core::sc_time cycles(uint64_t n) const { return m_period * static_cast<double>(n); }
    // The current cycle. Units ask for it many times per simulated instant, so
    // the cycle of the last instant asked about is kept: one 64-bit division
    // per instant instead of one per call.
    uint64_t now() const {
        const uint64_t t = sc_core::sc_time_stamp().value();
        if (t != m_last_time) {
            m_last_time = t;
            m_last_cycle = t / m_period.value();
        }
        return m_last_cycle;
    }
    // Waits until cycle c (no wait when c is not in the future).
    void wait_until(uint64_t c) const {
        const uint64_t t = now();
        if (c > t) sc_core::wait(cycles(c - t));
    }
    void wait_cycles(uint64_t n) const {
        if (n) sc_core::wait(cycles(n));
    }
    double mhz() const { return 1e3 / m_period.to_seconds() * 1e-9; }

private:
    sc_core::sc_time m_period;
    mutable uint64_t m_last_time = 0, m_last_cycle = 0;  // time 0 is cycle 0
};

}  // namespace bvh::sim
