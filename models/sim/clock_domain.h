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
    uint64_t now() const { return sc_core::sc_time_stamp().value() / m_period.value(); }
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
};

}  // namespace bvh::sim
