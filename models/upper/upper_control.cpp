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

void UpperControl::run_job(const Node& n, JobKind kind, bool handoff, unsigned builder) {
    plan_job(n, kind, m_cfg.subtree.build.bins, m_job);
    if (!handoff) ++m_stats.jobs[static_cast<int>(kind)];
    for (auto& out : out_job) out->write(UpperJob{&m_job, handoff, builder});
    m_waiting = "partitioning units";
    const uint64_t issued = m_clk.now();
    uint64_t last_done = 0, critical_stall = 0, critical_write_stall = 0;
    unsigned critical_pair = 0;
    for (unsigned r = 0; r < m_cfg.ram_pairs; ++r) {
        const PuDone d = in_done[r]->read();
        m_left_count[d.pu] = d.left_count;
        // The last to finish sets the job's length: a pair whose answer waited
        // (time moved on while reading it) finished after those read before it;
        // one already there did not (of pairs done in the same cycle, the first).
        if (r == 0 || m_clk.now() > last_done) {
            critical_pair = d.pu;
            critical_stall = d.dram_stall;
            critical_write_stall = d.dram_write_stall;
        }
        last_done = m_clk.now();
    }
    const bool bins_children = !handoff && kind != JobKind::leaf;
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

unsigned UpperControl::wait_for_idle_builder() {
    const uint64_t from = m_clk.now();
    m_waiting = "an idle subtree builder";
    for (;;) {
        take_idle();
        for (unsigned k = 0; k < m_cfg.subtree_builders; ++k)
            if (m_idle[k]) {
                m_stats.idle_wait_cycles += m_clk.now() - from;
                m_stats.limited_by_subtrees += m_clk.now() - from;
                if (m_activity && m_clk.now() > from)
                    m_activity->span(name(), "stall: no idle subtree builder", from, m_clk.now());
                m_waiting = "nothing";
                return k;
            }
        m_any_idle.wait();
    }
}

void UpperControl::take_idle() {
    for (unsigned k = 0; k < m_cfg.subtree_builders; ++k) {
        sim::drain(in_idle[k], [&](uint32_t) {
            m_idle[k] = true;
            --m_busy_builders;
        });
    }
}

void UpperControl::run() {
    m_any_idle << in_idle;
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
    m_stack_overflow = false;
    Node cur = m_root;
    cur.id = 0;
    cur.state = cur.count <= m_cfg.threshold() ? State::small : State::setup;
    for (;;) {
        if (m_stack_overflow) return;  // reported; only a platform whose error actions do not throw gets here
        if (!advance(cur, m_stats.handoffs == handoffs_before)) continue;
        if (m_stack.empty()) break;
        cur = m_stack.back();
        m_stack.pop_back();
    }
    // Done once every subtree builder is idle again.
    m_waiting = "the subtree builders to finish";
    for (take_idle(); m_busy_builders; take_idle()) m_any_idle.wait();
    m_stats.finish_cycle = m_clk.now();
    m_stats.limited_by_subtrees += m_stats.finish_cycle - m_last_job_end;  // the tail
    m_finished = true;
    m_waiting = "nothing (finished)";
    // Closes the tree: total primitives, and how many subtrees the writer must see end.
    out_node->write(NodeRec{NodeRec::kEnd, {}, uint32_t(m_stats.handoffs - handoffs_before), 0, m_prims, 0});
}

bool UpperControl::advance(Node& cur, bool first_handoff) {
    switch (cur.state) {
        case State::setup:
            run_job(cur, JobKind::setup);
            decide(cur, m_result[0], m_cfg.threshold());
            return false;
        case State::rebin:
            run_job(cur, JobKind::rebin);
            ++m_stats.centre_fallbacks;
            decide(cur, m_result[0], m_cfg.threshold(), true);
            return false;
        case State::oversize:
            out_node->write(NodeRec{cur.id, cur.box, 0, 0, cur.count, 0});
            run_job(cur, JobKind::leaf);
            ++m_stats.oversize_leaves;
            return true;
        case State::small: hand_off(cur, first_handoff); return true;
        case State::split: split(cur); return false;
    }
    return true;
}

void UpperControl::hand_off(const Node& n, bool first) {
    const unsigned k = wait_for_idle_builder();
    m_idle[k] = false;
    ++m_busy_builders;
    if (first) m_stats.first_handoff_cycle = m_clk.now();
    run_job(n, JobKind::leaf, true, k);
    ++m_stats.handoffs;
    m_stats.last_handoff_cycle = m_clk.now();
}

void UpperControl::split(Node& n) {
    run_job(n, JobKind::partition);
    Node child[2];
    if (!make_children(n, m_left_count, m_cfg.ram_pairs, m_result, m_cfg.threshold(), m_next_id, child))
        SC_REPORT_ERROR("bvh/upper_control",
                        (std::string(name()) + ": SAH calculator result disagrees with the split").c_str());
    out_node->write(NodeRec{n.id, n.box, child[0].id, child[1].id, 0, 0});
    ++m_stats.inner_nodes;
    if (m_stack.size() >= m_cfg.stack_depth) {
        SC_REPORT_ERROR("bvh/upper_control",
                        (std::string(name()) + ": the stack is full: node " + std::to_string(child[1].id) +
                         " does not fit its depth of " + std::to_string(m_cfg.stack_depth) +
                         " nodes (upper.stack_depth) at cycle " + std::to_string(m_clk.now()))
                            .c_str());
        m_stack_overflow = true;
        return;
    }
    m_stack.push_back(child[1]);
    m_stats.max_stack_depth = std::max<unsigned>(m_stats.max_stack_depth, m_stack.size());
    n = child[0];
}

std::string UpperControl::state() const {
    return " upper builder waiting for " + m_waiting + " (" + std::to_string(m_stack.size()) + " nodes on its stack, " +
           std::to_string(m_busy_builders) + " subtree builders busy);";
}

}  // namespace bvh::hw
