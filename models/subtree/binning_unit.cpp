#include "subtree/binning_unit.h"

namespace bvh::hw {

BinningUnit::BinningUnit(const sc_core::sc_module_name& name, unsigned pu, unsigned axis,
                         const SubtreeConfig& cfg, const sim::ClockDomain& clk, std::size_t slots)
    : sc_core::sc_module(name),
      out_binned("out_binned", 2 * cfg.threads),
      m_pu(pu),
      m_axis(axis),
      m_cfg(cfg),
      m_clk(clk),
      m_bins(slots) {
    SC_HAS_PROCESS(BinningUnit);
    SC_THREAD(run);
}

void BinningUnit::run() {
    const unsigned bins = m_cfg.build.bins;
    const int a = static_cast<int>(m_axis);
    for (;;) {
        const PrimTok t = in_prims.read();
        BinnedTok out{static_cast<uint8_t>(m_axis), static_cast<uint8_t>(m_pu), t.last, t.count,
                      t.prims, m_bins.data() + t.slot, t.job, 0};
        if (t.count) {
            const core::AxisMapping& m = t.job->map[t.right].axis[a];
            for (uint32_t k = 0; k < t.count; ++k)
                m_bins[t.slot + k] = static_cast<uint8_t>(m.bin(t.prims[k].centre_half()[a], bins));
            m_stats.prims += t.count;
            m_stats.busy_cycles += t.count;
            // One primitive per cycle from arrival; a run whose producer paced it
            // (t.produced) has been binned as it was produced, so it ends then.
            if (t.produced) m_clk.wait_until(t.produced);
            else m_clk.wait_cycles(t.count);
        }
        out.ready = m_clk.now() + m_cfg.buffer_latency_cycles + m_cfg.binning_latency_cycles;
        if (t.last) {
            // The end of a job closes both calculators of the thread's pair.
            out_binned[2 * t.thread]->write(out);
            out_binned[2 * t.thread + 1]->write(out);
        } else {
            out_binned[2 * t.thread + t.right]->write(out);
        }
    }
}

}  // namespace bvh::hw
