#include "subtree/sah_calculator.h"

#include <algorithm>

namespace bvh::hw {

SahCalculator::SahCalculator(const sc_core::sc_module_name& name, unsigned thread, bool right,
                             const SubtreeConfig& cfg, const sim::ClockDomain& clk)
    : sc_core::sc_module(name),
      in_binned("in_binned", 3 * cfg.partitioning_units),
      m_thread(thread),
      m_right(right),
      m_cfg(cfg),
      m_clk(clk),
      m_block_free(3 * cfg.partitioning_units, 0) {
    SC_HAS_PROCESS(SahCalculator);
    SC_THREAD(run);
}

void SahCalculator::run() {
    const unsigned inputs = static_cast<unsigned>(in_binned.size());
    sc_core::sc_event_or_list any;
    for (auto& in : in_binned) any |= in->data_written_event();
    for (;;) {
        // One node: accumulate until every binning unit has closed it.
        m_acc.clear(m_cfg.build.bins);
        unsigned closed = 0;
        const ThreadJob* job = nullptr;
        uint64_t accumulated = 0;
        while (closed < inputs) {
            bool got = false;
            for (unsigned i = 0; i < inputs; ++i) {
                BinnedTok t;
                while (in_binned[i]->nb_read(t)) {
                    got = true;
                    job = t.job;
                    for (uint32_t k = 0; k < t.count; ++k) {
                        m_acc.add_axis(t.axis, t.prims[k], t.bins[k]);
                        if (t.axis == 0) m_acc.add_summary(t.prims[k]);
                    }
                    if (t.axis == 0) m_stats.prims += t.count;
                    // An accumulator takes one primitive per cycle; the run has been
                    // streaming in while it was binned, so it ends one cycle after
                    // its last bin leaves the binning pipeline.
                    if (t.count) m_block_free[i] = std::max(m_block_free[i], t.ready) + 1;
                    if (t.last) {
                        ++closed;
                        m_block_free[i] = std::max(m_block_free[i], t.ready);
                    }
                }
            }
            if (!got) sc_core::wait(any);
        }
        for (uint64_t f : m_block_free) accumulated = std::max(accumulated, f);
        SplitTok out{static_cast<uint16_t>(m_thread), static_cast<uint8_t>(m_right), m_acc.count,
                     m_acc.box, {}, false, m_acc.centre_bounds};
        uint64_t done = accumulated;
        // A child that will be a leaf needs no split: the evaluators are not run.
        if (m_acc.count > m_cfg.build.max_leaf) {
            out.split = core::best_split(m_acc, job->map[m_right], m_cfg.build);
            out.needs_fallback = core::needs_centre_fallback(out.split, m_acc);
            const uint64_t eval = m_cfg.build.bins + m_cfg.sah_eval_latency_cycles;
            done += eval;
            m_stats.busy_cycles += eval;
            ++m_stats.evaluations;
        }
        m_stats.busy_cycles += m_acc.count;
        m_clk.wait_until(done);
        out_split->write(out);
    }
}

}  // namespace bvh::hw
