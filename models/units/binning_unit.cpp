#include "units/binning_unit.h"

#include <algorithm>

namespace bvh::hw {

BinningUnit::BinningUnit(const sc_core::sc_module_name& name, unsigned pu, unsigned axis, const SubtreeConfig& cfg,
                         const sim::ClockDomain& clk, std::size_t slots)
    : sc_core::sc_module(name),
      out_binned("out_binned", 2 * cfg.threads),
      m_pu(pu),
      m_axis(axis),
      m_cfg(cfg),
      m_clk(clk),
      m_bins(slots) {
    in_prims.bind(m_input);
}

uint64_t BinningUnit::bin(const PrimTok& t) {
    const unsigned bins = m_cfg.build.bins;
    const int a = static_cast<int>(m_axis);
    // Each primitive into the child it goes to: the left or the right mapping.
    for (int side = 0; side < 2; ++side) {
        const PrimRun& r = t.run[side];
        t.job->map[side].axis[a].bin_run(a, r.prims, r.count, bins, m_bins.data() + r.slot);
    }
    // A run starts when it arrives or when the unit is through with the last one.
    uint64_t end = std::max(t.at ? t.at : m_clk.now(), m_busy_until);
    if (const uint32_t n = t.count()) {
        m_stats.prims += n;
        m_stats.busy_cycles += n;
        // One primitive per cycle; a run whose producer paced it (t.produced)
        // has been binned as it was produced, so it ends then.
        end = t.produced ? std::max(end, t.produced) : end + n;
    }
    m_busy_until = end;
    return end + m_cfg.buffer_latency_cycles + m_cfg.binning_latency_cycles;
}

void BinningUnit::take(const PrimTok& t) {
    const uint64_t ready = bin(t);
    // To the thread's left and right calculators; the end of a job closes both.
    for (int side = 0; side < 2; ++side) {
        const PrimRun& r = t.run[side];
        if (r.count || t.last)
            out_binned[2 * t.thread + side]->write(BinnedTok{static_cast<uint8_t>(m_axis), static_cast<uint8_t>(m_pu),
                                                             t.last, r.count, r.prims, m_bins.data() + r.slot, t.job,
                                                             ready});
    }
}

}  // namespace bvh::hw
