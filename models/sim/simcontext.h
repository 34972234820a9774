// SystemC allows one elaboration per simulation context. Each simulation of the
// model (a run, a test) starts from a fresh context so that several can share a
// process; the previous context is left behind, as DRAMSys' tests do, because
// destroying it would destroy modules that callers may still hold.
#pragma once

#include "sim/clock_domain.h"

#include <systemc>

#include <functional>
#include <stdexcept>
#include <string>

namespace bvh::sim {

inline void fresh_simcontext() {
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
    sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
}

// Runs the simulation elaborated in the current context until it stops, the
// one way every runner does (run_hw, run_subtree, the platform): an SC report
// that stops it (a unit's SC_REPORT_ERROR) becomes std::runtime_error "<unit>
// simulation failed: <report>", and a simulation that ran out of events with
// `finished()` false (a unit waiting for ever) std::runtime_error "<unit>
// stopped unfinished at cycle <cycle>:<state()>".
inline void simulate_to_end(const std::string& unit, const ClockDomain& clk, const std::function<bool()>& finished,
                            const std::function<std::string()>& state) {
    try {
        sc_core::sc_start();
    } catch (const sc_core::sc_report& e) {
        throw std::runtime_error(unit + " simulation failed: " + e.get_msg_type() + ": " + e.get_msg());
    }
    if (!finished())
        throw std::runtime_error(unit + " stopped unfinished at cycle " + std::to_string(clk.now()) + ":" + state());
}

}  // namespace bvh::sim
