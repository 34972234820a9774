// The work queue between the upper builder and the subtree builders (paper
// Fig. 1a, §4.3): forwards the parts of a handed-off node from every RAM pair's
// partitioning unit to the chosen subtree builder's loading port, and closes the
// load once every pair has sent its part.
#pragma once

#include "protocol/handoff.h"
#include "subtree/main_control.h"

#include <systemc>

#include <vector>

namespace bvh::hw {

class WorkDispatcher : public sc_core::sc_module {
public:
    sc_core::sc_vector<sc_core::sc_fifo_in<HandoffRun>> in_runs;  // one per RAM pair
    sc_core::sc_vector<sc_core::sc_fifo_out<LoadRun>> out_load;   // one per subtree builder

    WorkDispatcher(const sc_core::sc_module_name& name, unsigned pairs, unsigned builders);
    uint64_t handoffs() const { return m_handoffs; }

private:
    void run();
    std::vector<unsigned> m_parts_done;  // per builder: pairs whose part has ended
    uint64_t m_handoffs = 0;
};

}  // namespace bvh::hw
