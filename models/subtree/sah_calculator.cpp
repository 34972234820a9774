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
    SC_METHOD(run);
    for (auto& in : in_binned) sensitive << in.data_written();
    dont_initialize();
    start_node();
}

void SahCalculator::start_node() {
    m_acc.clear(m_cfg.build.bins);
    m_closed = 0;
    m_job = nullptr;
    m_evaluated = false;
}

bool SahCalculator::accumulate() {
    const unsigned inputs = static_cast<unsigned>(in_binned.size());
    for (unsigned i = 0; i < inputs; ++i) {
        BinnedTok t;
        while (in_binned[i]->nb_read(t)) {
            m_job = t.job;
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
                ++m_closed;
                m_block_free[i] = std::max(m_block_free[i], t.ready);
            }
        }
    }
    return m_closed >= inputs;
}

void SahCalculator::evaluate() {
    uint64_t accumulated = 0;
    for (uint64_t f : m_block_free) accumulated = std::max(accumulated, f);
    m_out = SplitTok{static_cast<uint16_t>(m_thread), static_cast<uint8_t>(m_right), m_acc.count,
                     m_acc.box, {}, false, m_acc.centre_bounds};
    m_due = accumulated;
    // A child that will be a leaf needs no split: the evaluators are not run.
    if (m_acc.count > m_cfg.build.max_leaf) {
        m_out.split = core::best_split(m_acc, m_job->map[m_right], m_cfg.build);
        m_out.needs_fallback = core::needs_centre_fallback(m_out.split, m_acc);
        const uint64_t eval = m_cfg.build.bins + m_cfg.sah_eval_latency_cycles;
        m_due += eval;
        m_stats.busy_cycles += eval;
        ++m_stats.evaluations;
    }
    m_stats.busy_cycles += m_acc.count;
    m_evaluated = true;
}

void SahCalculator::run() {
    for (;;) {
        if (!m_evaluated) {
            if (!accumulate()) return;  // woken again by the next token
            evaluate();
        }
        const uint64_t now = m_clk.now();
        if (m_due > now) {
            sc_core::next_trigger(m_clk.cycles(m_due - now));
            return;
        }
        if (!out_split->nb_write(m_out)) {
            sc_core::next_trigger(out_split->data_read_event());
            return;
        }
        // Tokens of the next node may have arrived while the result was due.
        start_node();
    }
}

}  // namespace bvh::hw
