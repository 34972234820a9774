#include "units/sah_calculator.h"

#include <algorithm>
#include <string>

namespace bvh::hw {

SahCalculator::SahCalculator(const sc_core::sc_module_name& name, unsigned thread, bool right, const SubtreeConfig& cfg,
                             const sim::ClockDomain& clk)
    : sc_core::sc_module(name),
      in_binned("in_binned", 3 * cfg.partitioning_units),
      m_thread(thread),
      m_right(right),
      m_cfg(cfg),
      m_clk(clk),
      m_block_free(3 * cfg.partitioning_units, 0) {
    for (unsigned i = 0; i < in_binned.size(); ++i) {
        m_inputs.push_back(std::make_unique<Input>(*this, i));
        in_binned[i].bind(*m_inputs.back());
    }
    SC_HAS_PROCESS(SahCalculator);
    SC_METHOD(run);
    sensitive << m_result_due;
    dont_initialize();
    start_node();
}

void SahCalculator::start_node() {
    m_acc.clear(m_cfg.build.bins);
    m_closed = 0;
    m_job = nullptr;
    m_evaluated = false;
}

void SahCalculator::take(unsigned i, const BinnedTok& t) {
    if (m_evaluated)
        SC_REPORT_ERROR("bvh/sah_calculator",
                        (std::string(name()) + ": a token of the next node before the last result left").c_str());
    m_job = t.job;
    // The axis' accumulator, then (x unit only) the node registers, in loops of
    // their own so that the registers stay in host registers: min/max are exact,
    // so the order of the unions does not matter.
    m_acc.add_axis_run(t.axis, t.prims, t.bins, t.count);
    if (t.axis == 0) {
        m_acc.add_summary_run(t.prims, t.count);
        m_stats.prims += t.count;
    }
    // An accumulator takes one primitive per cycle; the run has been
    // streaming in while it was binned, so it ends one cycle after
    // its last bin leaves the binning pipeline.
    if (t.count) m_block_free[i] = std::max(m_block_free[i], t.ready) + 1;
    if (!t.last) return;
    ++m_closed;
    m_block_free[i] = std::max(m_block_free[i], t.ready);
    if (m_closed < in_binned.size()) return;
    evaluate();
    const uint64_t now = m_clk.now();
    // As a calculator woken by the token would: at once (a delta later), or when due.
    if (m_due > now)
        m_result_due.notify(m_clk.cycles(m_due - now));
    else
        m_result_due.notify(sc_core::SC_ZERO_TIME);
}

void SahCalculator::evaluate() {
    uint64_t accumulated = 0;
    for (uint64_t f : m_block_free) accumulated = std::max(accumulated, f);
    m_out = SplitTok{static_cast<uint16_t>(m_thread),
                     static_cast<uint8_t>(m_right),
                     m_acc.count,
                     m_acc.box,
                     {},
                     false,
                     m_acc.centre_bounds};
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
    if (!m_evaluated) return;
    const uint64_t now = m_clk.now();
    if (m_due > now) {
        sc_core::next_trigger(m_clk.cycles(m_due - now));
        return;
    }
    if (!out_split->nb_write(m_out)) {
        sc_core::next_trigger(out_split->data_read_event());
        return;
    }
    start_node();
}

}  // namespace bvh::hw
