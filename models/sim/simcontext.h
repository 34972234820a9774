// SystemC allows one elaboration per simulation context. Each simulation of the
// model (a run, a test) starts from a fresh context so that several can share a
// process; the previous context is left behind, as DRAMSys' tests do, because
// destroying it would destroy modules that callers may still hold.
#pragma once

#include <systemc>

namespace bvh::sim {

inline void fresh_simcontext() {
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
    sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
}

}  // namespace bvh::sim
