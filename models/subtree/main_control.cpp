#include "subtree/main_control.h"

#include <algorithm>
#include <sstream>

namespace bvh::hw {

namespace {
constexpr const char* kMsg = "bvh/main_control";
}

MainControl::MainControl(const sc_core::sc_module_name& name, const SubtreeConfig& cfg, const sim::ClockDomain& clk,
                         std::vector<std::unique_ptr<BufferPair>>& buffers)
    : sc_core::sc_module(name),
      out_job("out_job", cfg.partitioning_units),
      in_done("in_done", cfg.partitioning_units),
      in_split("in_split", 2 * cfg.threads),
      m_ct(ControlTiming::of(cfg.control_datapath_bits, cfg.partitioning_units,
                             ControlTiming::bits_for(cfg.buffer_capacity), ControlTiming::bits_for(cfg.capacity()),
                             cfg.build.bins)),
      m_cfg(cfg),
      m_clk(clk),
      m_buffers(buffers),
      m_threads(cfg.threads) {
    SC_HAS_PROCESS(MainControl);
    SC_THREAD(run);
    sim::sensitive_to_tokens(sensitive, in_done);  // wait(): a result from any unit
    sim::sensitive_to_tokens(sensitive, in_split);
}

void MainControl::load() {
    const unsigned P = m_cfg.partitioning_units, rate = m_cfg.load_prims_per_cycle;
    Node root;
    root.id = m_next_id++;
    uint64_t start = 0;
    const uint64_t idle_since = m_clk.now();  // a paced run's load cannot start before the builder was free
    for (bool first = true;; first = false) {
        const LoadRun r = in_load.read();
        if (first) start = m_clk.now();
        if (r.first && r.first < start) start = std::max(idle_since, r.first);
        m_load_start = start;
        m_finished = false;
        m_tag = r.subtree;
        const uint64_t n = r.end - r.begin;
        if (m_prims + n > m_cfg.capacity()) {
            SC_REPORT_ERROR(kMsg, (std::string(name()) + ": " + std::to_string(m_prims + n) +
                                   " primitives exceed the capacity of " + std::to_string(m_cfg.capacity()) +
                                   " (partitioning_units x buffer_capacity)")
                                      .c_str());
            return;
        }
        // Round-robin over the pairs, into buffer 0 of each (§3.2).
        for (std::size_t i = r.begin; i < r.end; ++i, ++m_prims) {
            const core::PrimRef& p = (*r.prims)[i];
            m_buffers[m_prims % P]->write(0, root.hi[m_prims % P]++, p);
            root.box.extend(p.box);  // the root AABB register
        }
        // The port takes `rate` primitives per cycle, counted over the whole load
        // so that runs of one primitive (detailed level) cost no more. A paced
        // sender (r.produced, the upper builder) may be slower than the port.
        m_clk.wait_until(std::max<uint64_t>(start + (m_prims + rate - 1) / rate, r.produced));
        if (r.last) break;
    }
    m_stats.load_cycles += m_clk.now() - start;
    if (m_activity) m_activity->span(name(), "load subtree", start, m_clk.now());
    m_build_start = m_clk.now();
    root.count = m_prims;
    root.state = root.count > m_cfg.build.max_leaf ? NodeState::setup : NodeState::small;
    m_threads[0].cur = root;
    set_active(0, true);
}

void MainControl::occupy(unsigned cycles) {
    if (!cycles) return;
    m_ctrl_free = std::max(m_ctrl_free, m_clk.now()) + cycles;
    m_stats.control_busy_cycles += cycles;
}

void MainControl::wait_for_control() {
    const uint64_t now = m_clk.now();
    if (m_ctrl_free <= now) return;
    m_stats.control_wait_cycles += m_ctrl_free - now;
    m_clk.wait_until(m_ctrl_free);
}

void MainControl::set_active(unsigned t, bool on) {
    m_threads[t].active = on;
    m_active += on ? 1 : -1;
    m_stats.occupancy.emplace_back(m_clk.now(), m_active);
}

void MainControl::run() {
    // A subtree builder asks for work when idle (§4.3): it builds whatever
    // arrives at its loading port, one subtree after the other.
    for (;;) {
        for (Thread& th : m_threads) th = Thread{};
        m_active = 0;
        m_next_id = 0;
        m_prims = 0;
        m_threads_created = 1;  // the root's
        build_one();
        if (m_activity) m_activity->span(name(), "build subtree", m_build_start, m_clk.now());
        m_stats.busy_cycles += m_clk.now() - m_load_start;  // idle waiting for work is not busy
        ++m_stats.subtrees;
        m_finished = true;
        out_idle->write(m_tag);
    }
}

void MainControl::build_one() {
    load();
    if (m_prims == 0) {
        SC_REPORT_ERROR(kMsg, (std::string(name()) + ": no primitives loaded").c_str());
        return;
    }
    unsigned rr = 0;  // the thread the partitioning units turn to next
    while (m_active) {
        // Issue in strict round-robin order: a thread whose previous job is still
        // in flight holds the units up (they would stall for its split).
        for (unsigned k = 0; k < m_cfg.threads && m_active; ++k) {
            while (!m_threads[rr].active) rr = (rr + 1) % m_cfg.threads;
            if (m_threads[rr].issued) break;
            issue(rr);
            rr = (rr + 1) % m_cfg.threads;
        }
        bool got = false;
        for (auto& d : in_done)
            got |= sim::drain(d, [&](const PuDone& x) {
                Thread& th = thread_of(x.thread);
                if (x.pu >= kMaxNodeRanges) return bad_token("partitioning unit", x.pu, kMaxNodeRanges);
                th.left_count[x.pu] = x.left_count;
                --th.dones;
                if (!th.dones && !th.splits) complete(x.thread);
            });
        for (auto& s : in_split)
            got |= sim::drain(s, [&](const SplitTok& x) {
                Thread& th = thread_of(x.thread);
                th.result[x.right ? 1 : 0] = x;
                --th.splits;
                if (!th.dones && !th.splits) complete(x.thread);
            });
        if (!got && m_active) sc_core::wait();  // for a token at in_done or in_split
    }
    m_stats.finish_cycle = m_clk.now();
    out_node->write(NodeRec{NodeRec::kEnd, {}, 0, 0, m_prims, m_tag});  // end of the subtree
}

void MainControl::bad_token(const char* what, unsigned value, std::size_t count) const {
    SC_REPORT_ERROR("bvh/control", (std::string(name()) + ": a token names " + what + " " + std::to_string(value) +
                                    " of " + std::to_string(count))
                                       .c_str());
}

MainControl::Thread& MainControl::thread_of(unsigned t) {
    if (t >= m_threads.size()) {
        bad_token("thread", t, m_threads.size());
        t = 0;  // when reports do not throw: a thread that exists
    }
    return m_threads[t];
}

void MainControl::issue(unsigned t) {
    Thread& th = m_threads[t];
    const Node& n = th.cur;
    ThreadJob& job = th.job;
    const bool leaf = n.state == NodeState::small || n.state == NodeState::oversize;
    occupy(m_ct.context_load);  // the thread's context into the units' registers
    if (leaf) occupy(m_ct.node_write);
    wait_for_control();
    plan_job(n, job_for(n.state), m_cfg.build.bins, job);
    job.subtree = m_tag;
    if (leaf) {
        out_node->write(NodeRec{n.id, n.box, 0, 0, n.count, m_tag});
        ++m_stats.leaves;
        if (n.count > m_cfg.build.max_leaf) ++m_stats.oversize_leaves;
    }
    ++m_stats.jobs[static_cast<int>(job.kind)];
    th.issued = true;
    th.dones = m_cfg.partitioning_units;
    th.splits = job.kind == JobKind::leaf ? 0 : 2;
    for (auto& out : out_job) out->write(PuJob{static_cast<uint16_t>(t), &job});
}

void MainControl::complete(unsigned t) {
    Thread& th = m_threads[t];
    th.issued = false;
    Node& n = th.cur;
    switch (th.job.kind) {
        case JobKind::setup:
            m_stats.setup_done_cycle = m_clk.now();
            occupy(m_ct.split_result);
            decide(n, th.result[0], m_cfg.build.max_leaf);
            return;
        case JobKind::rebin:
            occupy(m_ct.split_result);
            ++m_stats.centre_fallbacks;
            decide(n, th.result[0], m_cfg.build.max_leaf, true);
            return;
        case JobKind::leaf:
            if (!th.stack.empty()) occupy(m_ct.stack_pop);
            if (!next_node(th)) set_active(t, false);
            return;
        case JobKind::partition: break;
    }
    Node child[2];
    if (!make_children(n, th.left_count, m_cfg.partitioning_units, th.result, m_cfg.build.max_leaf, m_next_id, child))
        SC_REPORT_ERROR(kMsg, (std::string(name()) + ": SAH calculator result disagrees with the split").c_str());
    // Both results into the context, the node out, the right child onto the
    // stack or into a new thread's context (one element's transfer either way).
    occupy(2 * m_ct.split_result + m_ct.node_write + m_ct.stack_push);
    out_node->write(NodeRec{n.id, n.box, child[0].id, child[1].id, 0, m_tag});
    ++m_stats.inner_nodes;
    // Continue with the left child; the right one becomes a new thread while
    // the spawn policy allows, else it goes on this thread's stack.
    n = child[0];
    auto free_slot = std::find_if(m_threads.begin(), m_threads.end(), [](const Thread& x) { return !x.active; });
    const bool may_spawn = m_cfg.spawn_policy == SpawnPolicy::refill || m_threads_created < m_cfg.threads;
    if (may_spawn && free_slot != m_threads.end()) {
        ++m_threads_created;
        free_slot->cur = child[1];
        free_slot->stack.clear();
        set_active(static_cast<unsigned>(free_slot - m_threads.begin()), true);
        ++m_stats.threads_spawned;
    } else {
        if (th.stack.size() >= m_cfg.stack_depth) {
            SC_REPORT_ERROR(
                kMsg, (std::string(name()) + ": thread " + std::to_string(t) + "'s wide stack is full: node " +
                       std::to_string(child[1].id) + " does not fit its depth of " + std::to_string(m_cfg.stack_depth) +
                       " elements (subtree.stack_depth) at cycle " + std::to_string(m_clk.now()))
                          .c_str());
            return;
        }
        th.stack.push_back(child[1]);
        ++m_stats.stack_pushes;
        m_stats.max_stack_depth = std::max<unsigned>(m_stats.max_stack_depth, th.stack.size());
    }
}

bool MainControl::next_node(Thread& th) {
    if (th.stack.empty()) return false;
    th.cur = th.stack.back();
    th.stack.pop_back();
    ++m_stats.stack_pops;
    return true;
}

std::string MainControl::state() const {
    std::ostringstream s;
    for (std::size_t t = 0; t < m_threads.size(); ++t) {
        const Thread& th = m_threads[t];
        if (!th.active) continue;
        s << " thread " << t << ": node " << th.cur.id << (th.issued ? " issued" : " ready") << ", waiting for "
          << th.dones << " partitioning units and " << th.splits << " SAH results;";
    }
    return s.str();
}

}  // namespace bvh::hw
