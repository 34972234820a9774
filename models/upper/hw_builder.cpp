#include "upper/hw_builder.h"

#include "memory/prim_record.h"
#include "memory/tree_layout.h"

#include <stdexcept>

namespace bvh::hw {

namespace {
const HwConfig& checked(const HwConfig& cfg, uint32_t prims) {
    const auto problems = cfg.problems(prims);
    if (!problems.empty()) throw std::invalid_argument("hardware builder: " + problems.front());
    return cfg;
}
// Elaborate only what the scene can use (DESIGN.md "Platform"): a scene that
// fits one subtree builder is one subtree, so one subtree builder.
HwConfig elaborated(const HwConfig& cfg, uint32_t prims, std::vector<std::string>& left_out) {
    HwConfig e = cfg;
    if (prims <= cfg.threshold() && cfg.subtree_builders > 1) {
        e.subtree_builders = 1;
        left_out.push_back(std::to_string(cfg.subtree_builders - 1) + " of " + std::to_string(cfg.subtree_builders) +
                           " subtree builders: the scene (" + std::to_string(prims) +
                           " primitives) fits one, so it is one subtree");
    }
    return e;
}

SubtreeConfig unit_config(const HwConfig& cfg) {
    SubtreeConfig u = cfg.subtree;
    u.partitioning_units = cfg.ram_pairs;
    u.threads = 1;
    return u;
}
}  // namespace

std::vector<std::string> initiator_names(const HwConfig& cfg) {
    std::vector<std::string> n{"host"};
    for (unsigned r = 0; r < cfg.ram_pairs; ++r) {
        n.push_back("upper.pu_" + std::to_string(r) + ".mem_a");
        n.push_back("upper.pu_" + std::to_string(r) + ".mem_b");
    }
    n.push_back("tree_writer");
    return n;
}

template <class T>
sc_core::sc_fifo<T>& HwBuilder::fifo(Fifos<T>& v, const std::string& n, unsigned depth) {
    v.push_back(std::make_unique<sc_core::sc_fifo<T>>(n.c_str(), static_cast<int>(depth)));
    return *v.back();
}

HwBuilder::HwBuilder(const sc_core::sc_module_name& name, const HwConfig& cfg, uint32_t prims)
    : sc_core::sc_module(name),
      m_cfg(elaborated(checked(cfg, prims), prims, m_left_out)),
      m_unit_cfg(unit_config(cfg)),
      m_clk(cfg.subtree.clock_period_ns),
      m_prims(prims) {
    const unsigned R = m_cfg.ram_pairs, S = m_cfg.subtree_builders, P = m_cfg.subtree.partitioning_units;
    const unsigned D = m_cfg.subtree.fifo_depth;
    const std::size_t share = (std::size_t(prims) + R - 1) / R;
    m_scene_bytes = uint64_t(prims) * m_cfg.prim_record_bytes;
    // The tree goes above the partition area of its channel.
    m_tree_base = (share * m_cfg.prim_record_bytes + 63) / 64 * 64;

    m_initiators = bvh::hw::initiator_names(m_cfg);
    for (unsigned c = 0; c < m_cfg.channels(); ++c) {
        m_channels.push_back(std::make_unique<mem::DramChannel>(("dram_" + std::to_string(c)).c_str(), c, m_cfg.dram));
        if (c == m_cfg.tree_channel) m_channels.back()->set_footprint_limit(m_tree_base);
    }
    for (unsigned r = 0; r < R; ++r) {
        const std::string s = std::to_string(r);
        const unsigned ia = 1 + 2 * r;  // as initiator_names() numbers them
        m_upper_pus.push_back(std::make_unique<UpperPartitioningUnit>(("upper_pu_" + s).c_str(), r, m_cfg, m_clk,
                                                                      share, ia, ia + 1));
        m_upper_pus.back()->mem_a.socket.bind(m_channels[2 * r]->target_socket);
        m_upper_pus.back()->mem_b.socket.bind(m_channels[2 * r + 1]->target_socket);
        for (unsigned a = 0; a < 3; ++a)
            m_upper_binning.push_back(std::make_unique<BinningUnit>(("upper_bin_" + s + "_" + "xyz"[a]).c_str(), r, a,
                                                                    m_unit_cfg, m_clk, 2 * share));
    }
    for (unsigned side = 0; side < 2; ++side)
        m_upper_sah.push_back(
            std::make_unique<SahCalculator>(side ? "upper_sah_right" : "upper_sah_left", 0, side == 1, m_unit_cfg, m_clk));
    m_upper = std::make_unique<UpperControl>("upper_control", m_cfg, m_clk);
    m_dispatcher = std::make_unique<WorkDispatcher>("dispatcher", R, S);
    for (unsigned k = 0; k < S; ++k)
        m_subtrees.push_back(std::make_unique<SubtreeBuilder>(("subtree_" + std::to_string(k)).c_str(), m_cfg.subtree));
    m_writer = std::make_unique<DramTreeWriter>("tree_writer", m_cfg, m_clk, m_tree_base,
                                                static_cast<unsigned>(m_initiators.size() - 1));
    m_writer->mem.socket.bind(m_channels[m_cfg.tree_channel]->target_socket);
    m_writer->set_primitives(prims);

    // Upper builder wiring: control <-> units, units -> binning -> SAH pair -> control.
    for (unsigned r = 0; r < R; ++r) {
        const std::string s = std::to_string(r);
        UpperPartitioningUnit& pu = *m_upper_pus[r];
        auto& job = fifo(m_jobs, "upper_job_" + s, 2);
        m_upper->out_job[r].bind(job);
        pu.in_job.bind(job);
        auto& done = fifo(m_dones, "upper_done_" + s, 2);
        pu.out_done.bind(done);
        m_upper->in_done[r].bind(done);
        auto& ho = fifo(m_handoff, "handoff_" + s, D);
        pu.out_handoff.bind(ho);
        m_dispatcher->in_runs[r].bind(ho);
        auto& ids = fifo(m_ids, "upper_ids_" + s, D);
        pu.out_ids.bind(ids);
        m_writer->in_upper_ids[r].bind(ids);
        for (unsigned a = 0; a < 3; ++a) {
            BinningUnit& b = *m_upper_binning[3 * r + a];
            auto& pf = fifo(m_prims_f, "upper_prims_" + s + "_" + "xyz"[a], D);
            pu.out_prims[a].bind(pf);
            b.in_prims.bind(pf);
            for (unsigned c = 0; c < 2; ++c) {
                auto& bf = fifo(m_binned, "upper_binned_" + s + "_" + "xyz"[a] + std::to_string(c), D);
                b.out_binned[c].bind(bf);
                m_upper_sah[c]->in_binned[3 * r + a].bind(bf);
            }
        }
    }
    for (unsigned c = 0; c < 2; ++c) {
        auto& sf = fifo(m_splits, "upper_split_" + std::to_string(c), 2);
        m_upper_sah[c]->out_split.bind(sf);
        m_upper->in_split[c].bind(sf);
    }
    auto& un = fifo(m_nodes, "upper_nodes", D);
    m_upper->out_node.bind(un);
    m_writer->in_upper_node.bind(un);
    // Subtree builders: loading port from the dispatcher, outputs to the writer, idle to the control.
    for (unsigned k = 0; k < S; ++k) {
        const std::string s = std::to_string(k);
        SubtreeBuilder& sb = *m_subtrees[k];
        m_dispatcher->out_load[k].bind(sb.in_load);
        auto& nf = fifo(m_nodes, "subtree_nodes_" + s, D);
        sb.out_node.bind(nf);
        m_writer->in_node[k].bind(nf);
        for (unsigned p = 0; p < P; ++p) {
            auto& idf = fifo(m_ids, "subtree_ids_" + s + "_" + std::to_string(p), D);
            sb.out_ids[p].bind(idf);
            m_writer->in_ids[k * P + p].bind(idf);
        }
        auto& idle = fifo(m_idle, "idle_" + s, 4);
        sb.out_idle.bind(idle);
        m_upper->in_idle[k].bind(idle);
    }
}

void HwBuilder::load_scene(const std::vector<core::PrimRef>& prims) {
    if (prims.size() != m_prims) throw std::invalid_argument("hardware builder: scene size differs from the elaborated one");
    const unsigned R = m_cfg.ram_pairs, rec = m_cfg.prim_record_bytes;
    const std::size_t share = (prims.size() + R - 1) / R;
    std::vector<uint32_t> per_pair(R, 0);
    core::Aabb box;
    std::vector<uint8_t> raw;
    for (unsigned r = 0; r < R; ++r) {
        const std::size_t b = std::min(prims.size(), r * share), e = std::min(prims.size(), b + share);
        raw.assign((e - b) * rec, 0);
        for (std::size_t i = b; i < e; ++i) {
            mem::encode_prim(prims[i], raw.data() + (i - b) * rec);
            box.extend(prims[i].box);
        }
        if (!raw.empty()) m_channels[2 * r]->backdoor_write(0, raw.data(), raw.size());
        per_pair[r] = static_cast<uint32_t>(e - b);
    }
    // The host computes the scene's AABB as it writes it (an assumption: a
    // register of the builder, as the subtree builder's root AABB is, §3.2).
    m_upper->set_scene(per_pair, box);
}

void HwBuilder::set_activity_sink(sim::ActivitySink* s) {
    for (auto& pu : m_upper_pus) pu->set_activity_sink(s);
    m_upper->set_activity_sink(s);
    for (auto& sb : m_subtrees) sb->control_mut().set_activity_sink(s);
}

core::Bvh HwBuilder::read_tree() const {
    mem::DramChannel& ch = *m_channels[m_cfg.tree_channel];
    return mem::read_tree([&](uint64_t off, void* data, uint64_t bytes) { ch.backdoor_read(m_tree_base + off, data, bytes); });
}

std::string HwBuilder::state() const {
    std::string s = m_upper->state();
    for (const auto& sb : m_subtrees)
        if (!sb->control().finished()) s += " " + std::string(sb->name()) + ":" + sb->control().state();
    if (!m_writer->done())
        s += " tree writer has " + std::to_string(m_writer->stats().ids) + " of " + std::to_string(m_prims) + " ids;";
    return s;
}

}  // namespace bvh::hw
