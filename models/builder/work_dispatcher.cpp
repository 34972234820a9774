#include "builder/work_dispatcher.h"

#include "sim/fifo_inputs.h"

namespace bvh::hw {

WorkDispatcher::WorkDispatcher(const sc_core::sc_module_name& name, unsigned pairs, unsigned builders)
    : sc_core::sc_module(name), in_runs("in_runs", pairs), out_load("out_load", builders), m_parts_done(builders, 0) {
    SC_HAS_PROCESS(WorkDispatcher);
    SC_THREAD(run);
}

void WorkDispatcher::run() {
    sim::InputWait inputs;
    inputs << in_runs;
    for (;;) {
        bool got = false;
        for (auto& in : in_runs)
            got |= sim::drain(in, [&](const HandoffRun& h) {
                if (!h.run.last) {
                    out_load[h.builder]->write(h.run);
                    return;
                }
                if (++m_parts_done[h.builder] == in_runs.size()) {
                    m_parts_done[h.builder] = 0;
                    ++m_handoffs;
                    out_load[h.builder]->write(LoadRun{nullptr, 0, 0, true, h.run.subtree, h.run.produced});
                }
            });
        if (!got) inputs.wait();
    }
}

}  // namespace bvh::hw
