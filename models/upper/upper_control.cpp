#include "upper/upper_control.h"

#include <algorithm>

namespace bvh::hw {

UpperControl::UpperControl(const sc_core::sc_module_name& name, const HwConfig& cfg, const sim::ClockDomain& clk)
    : sc_core::sc_module(name),
      out_job("out_job", cfg.ram_pairs),
      in_done("in_done", cfg.ram_pairs),
      in_split("in_split", 2),
      in_idle("in_idle", cfg.subtree_builders),
      m_cfg(cfg),
      m_clk(clk),
      m_idle(cfg.subtree_builders, true) {
    SC_HAS_PROCESS(UpperControl);
    SC_THREAD(run);
}

void UpperControl::start(const std::vector<uint32_t>& per_pair, const core::Aabb& box) {
    m_pending = true;
    m_finished = false;
    m_start_event.notify(sc_core::SC_ZERO_TIME);
    m_root = Node{};
    m_root.box = box;
    m_prims = 0;
    for (std::size_t r = 0; r < per_pair.size(); ++r) {
        m_root.hi[r] = per_pair[r];
        m_prims += per_pair[r];
    }
    m_root.count = m_prims;
}

void UpperControl::run_job(const Node& n, JobKind kind, unsigned builder) {
    m_job.kind = kind;
    m_job.node = n.id;
    m_job.side = n.side;
    std::copy(std::begin(n.lo), std::end(n.lo), m_job.lo);
    std::copy(std::begin(n.hi), std::end(n.hi), m_job.hi);
    const unsigned bins = m_cfg.subtree.build.bins;
    if (kind == JobKind::setup) m_job.map[0] = core::BinMapping::of_node(n.box, bins);
    if (kind == JobKind::rebin) m_job.map[0] = core::BinMapping::of_centres(n.centre_bounds, bins);
    if (kind == JobKind::partition) {
        m_job.split = n.split;
        m_job.map[0] = core::BinMapping::of_node(n.split.left_box, bins);
        m_job.map[1] = core::BinMapping::of_node(n.split.right_box, bins);
    }
    ++m_stats.jobs[static_cast<int>(kind)];
    for (auto& out : out_job) out->write(UpperJob{&m_job, builder});
    m_waiting = "partitioning units";
    const uint64_t issued = m_clk.now();
    uint64_t last_done = 0, critical_stall = 0, critical_write_stall = 0;
    unsigned critical_pair = 0;
    for (unsigned r = 0; r < m_cfg.ram_pairs; ++r) {
        const PuDone d = in_done[r]->read();
        m_left_count[d.pu] = d.left_count;
        last_done = m_clk.now();
        critical_pair = d.pu;  // the last to finish sets the job's length
        critical_stall = d.dram_stall;
        critical_write_stall = d.dram_write_stall;
    }
    const bool bins_children = kind == JobKind::setup || kind == JobKind::rebin || kind == JobKind::partition;
    if (bins_children) {
        m_waiting = "SAH calculators";
        for (int s = 0; s < 2; ++s) m_result[s] = in_split[s]->read();
        m_stats.sah_wait_cycles += m_clk.now() - last_done;
    }
    // The critical pair's stalls: for read data on the channel it reads, for
    // write buffer room on the one it writes.
    const uint64_t length = m_clk.now() - issued, stall = std::min(critical_stall, length),
                   write_stall = std::min(critical_write_stall, length - stall);
    m_stats.limited_by_channel[2 * critical_pair + n.side] += stall;
    m_stats.limited_by_channel[2 * critical_pair + 1 - n.side] += write_stall;
    m_stats.limited_by_upper += length - stall - write_stall;
    m_last_job_end = m_clk.now();
    m_waiting = "nothing";
}

void UpperControl::decide(Node& n, const SplitTok& r) {
    if (n.count <= m_cfg.threshold()) n.state = State::handoff;
    else if (r.split.valid) {
        n.state = State::split;
        n.split = r.split;
    } else if (r.needs_fallback) {
        n.state = State::rebin;
        n.centre_bounds = r.centre_bounds;
    } else {
        n.state = State::leaf;  // identical centres and too many for a subtree builder
    }
}

unsigned UpperControl::wait_for_idle_builder() {
    const uint64_t from = m_clk.now();
    m_waiting = "an idle subtree builder";
    for (;;) {
        for (unsigned k = 0; k < m_cfg.subtree_builders; ++k) {
            uint32_t tag;
            while (in_idle[k]->nb_read(tag)) {
                m_idle[k] = true;
                --m_busy_builders;
            }
        }
        for (unsigned k = 0; k < m_cfg.subtree_builders; ++k)
            if (m_idle[k]) {
                m_stats.idle_wait_cycles += m_clk.now() - from;
                m_stats.limited_by_subtrees += m_clk.now() - from;
                if (m_activity && m_clk.now() > from)
                    m_activity->span(name(), "stall: no idle subtree builder", from, m_clk.now());
                m_waiting = "nothing";
                return k;
            }
        sc_core::sc_event_or_list any;
        for (auto& in : in_idle) any |= in->data_written_event();
        sc_core::wait(any);
    }
}

void UpperControl::run() {
    for (;;) {
        while (!m_pending) sc_core::wait(m_start_event);
        m_pending = false;
        if (m_prims) build();
    }
}

void UpperControl::build() {
    const uint64_t handoffs_before = m_stats.handoffs;
    m_stats.start_cycle = m_stats.first_handoff_cycle = m_stats.last_handoff_cycle = m_clk.now();
    m_stats.limited_by_upper = m_stats.limited_by_subtrees = 0;
    m_stats.limited_by_channel.assign(m_cfg.channels(), 0);
    m_last_job_end = m_clk.now();
    m_next_id = 1;
    m_stack.clear();
    Node cur = m_root;
    cur.id = 0;
    cur.state = cur.count <= m_cfg.threshold() ? State::handoff : State::setup;
    for (;;) {
        bool next = false;  // pop the stack after this node
        switch (cur.state) {
            case State::setup:
                run_job(cur, JobKind::setup, 0);
                decide(cur, m_result[0]);
                break;
            case State::rebin:
                run_job(cur, JobKind::rebin, 0);
                ++m_stats.centre_fallbacks;
                decide(cur, m_result[0]);
                if (cur.state == State::split) cur.split.centre_fallback = true;
                break;
            case State::leaf:
                out_node->write(NodeRec{cur.id, cur.box, 0, 0, cur.count, 0});
                run_job(cur, JobKind::leaf, 0);
                ++m_stats.oversize_leaves;
                next = true;
                break;
            case State::handoff: {
                const unsigned k = wait_for_idle_builder();
                m_idle[k] = false;
                ++m_busy_builders;
                if (m_stats.handoffs == handoffs_before) m_stats.first_handoff_cycle = m_clk.now();
                run_job(cur, JobKind::handoff, k);
                ++m_stats.handoffs;
                m_stats.last_handoff_cycle = m_clk.now();
                next = true;
                break;
            }
            case State::split: {
                run_job(cur, JobKind::partition, 0);
                Node child[2];
                for (int c = 0; c < 2; ++c) {
                    child[c].id = m_next_id++;
                    child[c].side = 1 - cur.side;
                    child[c].box = c ? cur.split.right_box : cur.split.left_box;
                    child[c].count = c ? cur.split.right_count : cur.split.left_count;
                    if (m_result[c].count != child[c].count || m_result[c].box != child[c].box)
                        SC_REPORT_ERROR("bvh/upper_control",
                                        (std::string(name()) + ": SAH calculator result disagrees with the split").c_str());
                }
                for (unsigned r = 0; r < m_cfg.ram_pairs; ++r) {
                    child[0].lo[r] = cur.lo[r];
                    child[0].hi[r] = child[1].lo[r] = cur.lo[r] + m_left_count[r];
                    child[1].hi[r] = cur.hi[r];
                }
                decide(child[0], m_result[0]);
                decide(child[1], m_result[1]);
                out_node->write(NodeRec{cur.id, cur.box, child[0].id, child[1].id, 0, 0});
                ++m_stats.inner_nodes;
                if (m_stack.size() >= m_cfg.stack_depth) {
                    SC_REPORT_ERROR("bvh/upper_control",
                                    (std::string(name()) + ": the stack is full: node " + std::to_string(child[1].id) +
                                     " does not fit its depth of " + std::to_string(m_cfg.stack_depth) +
                                     " nodes (upper.stack_depth) at cycle " + std::to_string(m_clk.now()))
                                        .c_str());
                    return;
                }
                m_stack.push_back(child[1]);
                m_stats.max_stack_depth = std::max<unsigned>(m_stats.max_stack_depth, m_stack.size());
                cur = child[0];
                break;
            }
        }
        if (next) {
            if (m_stack.empty()) break;
            cur = m_stack.back();
            m_stack.pop_back();
        }
    }
    // Done once every subtree builder is idle again.
    m_waiting = "the subtree builders to finish";
    while (m_busy_builders) {
        for (unsigned k = 0; k < m_cfg.subtree_builders; ++k) {
            uint32_t tag;
            while (in_idle[k]->nb_read(tag)) {
                m_idle[k] = true;
                --m_busy_builders;
            }
        }
        if (m_busy_builders) {
            sc_core::sc_event_or_list any;
            for (auto& in : in_idle) any |= in->data_written_event();
            sc_core::wait(any);
        }
    }
    m_stats.finish_cycle = m_clk.now();
    m_stats.limited_by_subtrees += m_stats.finish_cycle - m_last_job_end;  // the tail
    m_finished = true;
    m_waiting = "nothing (finished)";
    // Closes the tree: total primitives, and how many subtrees the writer must see end.
    out_node->write(NodeRec{NodeRec::kEnd, {}, uint32_t(m_stats.handoffs - handoffs_before), 0, m_prims, 0});
}

std::string UpperControl::state() const {
    return " upper builder waiting for " + m_waiting + " (" + std::to_string(m_stack.size()) + " nodes on its stack, " +
           std::to_string(m_busy_builders) + " subtree builders busy);";
}

}  // namespace bvh::hw
