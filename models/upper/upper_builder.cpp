#include "upper/upper_builder.h"

#include "sim/lazy_fifo.h"

namespace bvh::hw {

namespace {
SubtreeConfig unit_config(const HwConfig& cfg) {
    SubtreeConfig u = cfg.subtree;
    u.partitioning_units = cfg.ram_pairs;
    u.threads = 1;
    return u;
}
template <class T>
sc_core::sc_fifo<T>& fifo(std::vector<std::unique_ptr<sc_core::sc_fifo<T>>>& v, const std::string& n, unsigned depth) {
    v.push_back(std::make_unique<sim::LazyFifo<T>>(n.c_str(), static_cast<int>(depth)));
    return *v.back();
}
}  // namespace

UpperBuilder::UpperBuilder(const sc_core::sc_module_name& name, const HwConfig& cfg, const sim::ClockDomain& clk,
                           std::size_t share, bool splits, unsigned first_initiator)
    : sc_core::sc_module(name),
      mem("mem", 2 * cfg.ram_pairs),
      out_handoff("out_handoff", cfg.ram_pairs),
      out_ids("out_ids", cfg.ram_pairs),
      in_idle("in_idle", cfg.subtree_builders),
      m_unit_cfg(unit_config(cfg)) {
    const unsigned R = cfg.ram_pairs, D = cfg.subtree.fifo_depth;
    // Made in this order (units, SAH pair, control) so that the processes are
    // created in the order they were before the module existed.
    for (unsigned r = 0; r < R; ++r) {
        const std::string s = std::to_string(r);
        const unsigned ia = first_initiator + 2 * r;
        m_pus.push_back(std::make_unique<UpperPartitioningUnit>(("pu_" + s).c_str(), r, cfg, clk, share, ia, ia + 1));
        m_pus.back()->mem_a.socket.bind(mem[2 * r]);
        m_pus.back()->mem_b.socket.bind(mem[2 * r + 1]);
        for (unsigned a = 0; a < 3 && splits; ++a)
            m_binning.push_back(
                std::make_unique<BinningUnit>(("bin_" + s + "_" + "xyz"[a]).c_str(), r, a, m_unit_cfg, clk, 2 * share));
    }
    for (unsigned side = 0; side < 2 && splits; ++side)
        m_sah.push_back(
            std::make_unique<SahCalculator>(side ? "sah_right" : "sah_left", 0, side == 1, m_unit_cfg, clk));
    m_control = std::make_unique<UpperControl>("control", cfg, clk);

    // Control <-> units, units -> binning -> SAH pair -> control.
    for (unsigned r = 0; r < R; ++r) {
        const std::string s = std::to_string(r);
        UpperPartitioningUnit& pu = *m_pus[r];
        auto& job = fifo(m_jobs, "job_" + s, 2);
        m_control->out_job[r].bind(job);
        pu.in_job.bind(job);
        auto& done = fifo(m_dones, "done_" + s, 2);
        pu.out_done.bind(done);
        m_control->in_done[r].bind(done);
        pu.out_handoff.bind(out_handoff[r]);
        pu.out_ids.bind(out_ids[r]);
        for (unsigned a = 0; a < 3; ++a) {
            if (!splits) {
                // Unread when there are no binning units: nothing is ever sent.
                pu.out_prims[a].bind(fifo(m_prims, "prims_" + s + "_" + "xyz"[a], D));
                continue;
            }
            BinningUnit& b = *m_binning[3 * r + a];
            pu.out_prims[a].bind(b.in_prims);  // the unit bins in the writer's process
            for (unsigned c = 0; c < 2; ++c)
                b.out_binned[c].bind(m_sah[c]->in_binned[3 * r + a]);  // straight into the accumulators
        }
    }
    for (unsigned c = 0; c < 2; ++c) {
        auto& sf = fifo(m_splits, "split_" + std::to_string(c), 2);
        if (splits) m_sah[c]->out_split.bind(sf);
        m_control->in_split[c].bind(sf);
    }
    m_control->out_node.bind(out_node);
    for (unsigned k = 0; k < cfg.subtree_builders; ++k) m_control->in_idle[k].bind(in_idle[k]);
}

void UpperBuilder::start(const std::vector<uint64_t>& scene, const std::vector<uint64_t>& scratch,
                         const std::vector<uint32_t>& per_pair, const core::Aabb& box) {
    for (std::size_t r = 0; r < m_pus.size(); ++r) m_pus[r]->set_bases(scene[r], scratch[r]);
    m_control->start(per_pair, box);
}

void UpperBuilder::set_activity_sink(sim::ActivitySink* s) {
    for (auto& pu : m_pus) pu->set_activity_sink(s);
    m_control->set_activity_sink(s);
}

}  // namespace bvh::hw
