#include "subtree/subtree_builder.h"

#include "sim/lazy_fifo.h"

#include <string>

namespace bvh::hw {

namespace {
const SubtreeConfig& checked(const SubtreeConfig& cfg) {
    const auto problems = cfg.problems();
    if (!problems.empty()) {
        const std::string what = "subtree builder: " + problems.front();
        SC_REPORT_ERROR("bvh/config", what.c_str());
        SC_REPORT_FATAL("bvh/config", what.c_str());  // as BuilderComponent does
    }
    return cfg;
}
template <class T>
std::unique_ptr<sc_core::sc_fifo<T>> fifo(const std::string& name, unsigned depth) {
    return std::make_unique<sim::LazyFifo<T>>(name.c_str(), static_cast<int>(depth));
}
}  // namespace

SubtreeBuilder::SubtreeBuilder(const sc_core::sc_module_name& name, const SubtreeConfig& cfg)
    : sc_core::sc_module(name),
      out_ids("out_ids", cfg.partitioning_units),
      m_cfg(checked(cfg)),
      m_clk(cfg.clock_period_ns),
      m_load("load", static_cast<int>(cfg.fifo_depth)) {
    const unsigned P = m_cfg.partitioning_units, T = m_cfg.threads;
    in_load.bind(m_load);
    for (unsigned p = 0; p < P; ++p) {
        const std::string s = std::to_string(p);
        m_buffers.push_back(std::make_unique<BufferPair>(("buffers_" + s).c_str(), m_cfg.buffer_capacity));
        m_pus.push_back(std::make_unique<PartitioningUnit>(("pu_" + s).c_str(), p, m_cfg, m_clk, *m_buffers[p]));
        for (unsigned a = 0; a < 3; ++a)
            m_binning.push_back(std::make_unique<BinningUnit>(("bin_" + s + "_" + "xyz"[a]).c_str(), p, a, m_cfg, m_clk,
                                                              2 * std::size_t(m_cfg.buffer_capacity)));
    }
    for (unsigned t = 0; t < T; ++t)
        for (unsigned side = 0; side < 2; ++side)
            m_sah.push_back(std::make_unique<SahCalculator>(
                ("sah_" + std::to_string(t) + (side ? "_right" : "_left")).c_str(), t, side == 1, m_cfg, m_clk));
    m_control = std::make_unique<MainControl>("control", m_cfg, m_clk, m_buffers);

    m_control->in_load.bind(m_load);
    m_control->out_node.bind(out_node);
    m_control->out_idle.bind(out_idle);
    for (unsigned p = 0; p < P; ++p) {
        const std::string s = std::to_string(p);
        // Every thread has at most one job in flight, so T slots never block control.
        m_jobs.push_back(fifo<PuJob>("job_" + s, T));
        m_control->out_job[p].bind(*m_jobs.back());
        m_pus[p]->in_job.bind(*m_jobs.back());
        m_dones.push_back(fifo<PuDone>("done_" + s, T));
        m_pus[p]->out_done.bind(*m_dones.back());
        m_control->in_done[p].bind(*m_dones.back());
        m_pus[p]->out_ids.bind(out_ids[p]);
        for (unsigned a = 0; a < 3; ++a) {
            BinningUnit& b = *m_binning[3 * p + a];
            m_pus[p]->out_prims[a].bind(b.in_prims);  // the unit bins in the writer's process
            for (unsigned c = 0; c < 2 * T; ++c) {
                b.out_binned[c].bind(m_sah[c]->in_binned[3 * p + a]);  // straight into the accumulators
            }
        }
    }
    for (unsigned c = 0; c < 2 * T; ++c) {
        m_splits.push_back(fifo<SplitTok>("split_" + std::to_string(c), 2));
        m_sah[c]->out_split.bind(*m_splits.back());
        m_control->in_split[c].bind(*m_splits.back());
    }
}

}  // namespace bvh::hw
