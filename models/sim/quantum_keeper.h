// Temporal decoupling for the model's initiators (the upper builder's
// partitioning units, the host and traversal stubs): tlm_utils'
// tlm_quantumkeeper with a quantum of its own, taken from the configuration
// (HwConfig::quantum_cycles) rather than TLM's one global quantum, and its own
// rule for when to synchronise: once the local time is more than one quantum
// ahead of simulation time. The keeper's default rule (synchronise at the next
// quantum boundary after the last sync) would count other waits of the thread
// (a full FIFO, a job's end) against the quantum and move every DRAM request's
// issue time, and so the figures.
#pragma once

#include <tlm_utils/tlm_quantumkeeper.h>
#include <systemc>

namespace bvh::sim {

class QuantumKeeper : public tlm_utils::tlm_quantumkeeper {
public:
    explicit QuantumKeeper(const sc_core::sc_time& quantum) : m_quantum(quantum) {}

    bool need_sync() const override { return m_local_time > m_quantum; }

protected:
    sc_core::sc_time compute_local_quantum() override { return m_quantum; }

private:
    sc_core::sc_time m_quantum;
};

}  // namespace bvh::sim
