// SystemC allows one elaboration per simulation context. Each simulation of the
// model (a run, a test) starts from a fresh context so that several can share a
// process; the previous context is left behind, as DRAMSys' tests do, because
// destroying it would destroy modules that callers may still hold.
#pragma once

#include "sim/asan_stack.h"
#include "sim/clock_domain.h"

#include <systemc>

#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>

namespace bvh::sim {

// Also puts ASan's record of the caller's stack back, which the previous
// simulation may have left on a SystemC process's stack (sim/asan_stack.h), and
// the first call has that done again at exit, before LeakSanitizer's check.
inline void fresh_simcontext() {
    restore_asan_stack_record();
    [[maybe_unused]] static const bool at_exit = std::atexit(restore_asan_stack_record) == 0;
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
    sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
}

// Runs the simulation elaborated in the current context until it stops, the
// one way every runner does (run_hw, run_subtree, the platform): an SC report
// that stops it (a unit's SC_REPORT_ERROR) becomes std::runtime_error "<unit>
// simulation failed: <report>", and a simulation that ran out of events with
// `finished()` false (a unit waiting for ever) std::runtime_error "<unit>
// stopped unfinished at cycle <cycle>:<state()>". ASan's record of the stack is
// put back first, before an exception (sim/asan_stack.h).
inline void simulate_to_end(const std::string& unit, const ClockDomain& clk, const std::function<bool()>& finished,
                            const std::function<std::string()>& state) {
    try {
        sc_core::sc_start();
    } catch (const sc_core::sc_report& e) {
        restore_asan_stack_record();
        throw std::runtime_error(unit + " simulation failed: " + e.get_msg_type() + ": " + e.get_msg());
    }
    restore_asan_stack_record();
    if (!finished())
        throw std::runtime_error(unit + " stopped unfinished at cycle " + std::to_string(clk.now()) + ":" + state());
}

}  // namespace bvh::sim
