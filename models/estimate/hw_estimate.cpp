#include "estimate/hw_estimate.h"

#include "memory/tree_layout.h"
#include "subtree/control_timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace bvh::hw {

namespace {

using core::BvhNode;

// The reference tree with what the estimate needs of each node: its
// primitives are prim_ids[begin, end) (the reference appends leaves depth
// first, left child first, so every subtree's IDs are contiguous), and
// rank[id] is an ID's position there, so "goes left at node v" is
// rank[id] < end of v's left child.
struct TreeIndex {
    const core::Bvh& bvh;
    std::vector<uint32_t> begin, end, rank;
    explicit TreeIndex(const core::Bvh& b) : bvh(b), begin(b.nodes.size()), end(b.nodes.size()) {
        rank.assign(b.prim_ids.size(), 0);
        for (uint32_t i = 0; i < b.prim_ids.size(); ++i) rank[b.prim_ids[i]] = i;
        // Children have larger indices than their parent (the reference pushes them after it).
        for (std::size_t v = b.nodes.size(); v-- > 0;) {
            const BvhNode& n = b.nodes[v];
            if (n.is_leaf()) {
                begin[v] = n.first;
                end[v] = n.first + n.count;
            } else {
                begin[v] = begin[n.left];
                end[v] = end[n.right];
            }
        }
    }
    uint32_t count(uint32_t v) const { return end[v] - begin[v]; }
    bool leaf(uint32_t v) const { return bvh.nodes[v].is_leaf(); }
    bool goes_left(uint32_t v, uint32_t id) const { return rank[id] < end[bvh.nodes[v].left]; }
};

// Memory that holds primitives in `units` parts of two sides each (the upper
// builder's RAM pairs, a subtree builder's buffer pairs), and a node's
// range in each part: the partition of a node moves each part's share to the
// other side, the left ones up from the lower address register in order, the
// right ones down from the upper one (partitioning_unit.cpp,
// upper_partitioning_unit.cpp), so the next level's shares are those the
// hardware has.
struct Parts {
    std::vector<std::vector<uint32_t>> side[2];
    explicit Parts(unsigned units) {
        side[0].resize(units);
        side[1].resize(units);
    }
};

struct Range {
    uint32_t node = 0;
    uint8_t side = 0;
    std::vector<uint32_t> lo, hi;
    uint32_t share(unsigned u) const { return hi[u] - lo[u]; }
    uint32_t largest() const {
        uint32_t m = 0;
        for (std::size_t u = 0; u < lo.size(); ++u) m = std::max(m, share(u));
        return m;
    }
};

// The children of `r` after its partition, each part's share split by the tree.
void partition(const TreeIndex& t, Parts& p, const Range& r, Range child[2]) {
    const BvhNode& n = t.bvh.nodes[r.node];
    const unsigned units = static_cast<unsigned>(r.lo.size());
    for (int c = 0; c < 2; ++c) {
        child[c].node = c ? n.right : n.left;
        child[c].side = uint8_t(1 - r.side);
        child[c].lo.assign(units, 0);
        child[c].hi.assign(units, 0);
    }
    for (unsigned u = 0; u < units; ++u) {
        const auto& src = p.side[r.side][u];
        auto& dst = p.side[1 - r.side][u];
        if (dst.size() < src.size()) dst.resize(src.size());
        uint32_t lower = r.lo[u], upper = r.hi[u];
        for (uint32_t i = r.lo[u]; i < r.hi[u]; ++i) {
            const uint32_t id = src[i];
            if (t.goes_left(r.node, id))
                dst[lower++] = id;
            else
                dst[--upper] = id;
        }
        child[0].lo[u] = r.lo[u], child[0].hi[u] = lower;
        child[1].lo[u] = lower, child[1].hi[u] = r.hi[u];
    }
}

// One subtree builder's build of one subtree, from the end of its load: the
// main control's strict round-robin over its T thread contexts
// (main_control.cpp), each job as long as its largest buffer share on the P
// partitioning units (one primitive per cycle, §3.2), a thread's next job
// after its SAH results (buffer + binning + B bins dumped + SAH evaluation),
// and the control's record moves (ControlTiming) serialised on its datapath.
struct SubtreeSchedule {
    const HwConfig& cfg;
    const TreeIndex& tree;
    ControlTiming ct;
    uint64_t result_latency;  // last primitive out of a unit to its SAH result
    uint64_t inner = 0, leaves = 0, oversize = 0, max_stack = 0;

    SubtreeSchedule(const HwConfig& c, const TreeIndex& t) : cfg(c), tree(t) {
        const SubtreeConfig& s = c.subtree;
        ct =
            ControlTiming::of(s.control_datapath_bits, s.partitioning_units, ControlTiming::bits_for(s.buffer_capacity),
                              ControlTiming::bits_for(s.capacity()), s.build.bins);
        // subtree_config.h: buffer_latency + binning_latency + B + sah_eval_latency (about 40, §3.2.3).
        result_latency = s.buffer_latency_cycles + s.binning_latency_cycles + s.build.bins + s.sah_eval_latency_cycles;
    }

    // `ids` in the order they reach the loading port; returns the cycles from
    // the end of the load to the end of the build.
    uint64_t build(const std::vector<uint32_t>& ids, uint32_t root) {
        const SubtreeConfig& s = cfg.subtree;
        const unsigned P = s.partitioning_units, T = s.threads;
        parts = Parts(P);
        Range rr0;
        rr0.node = root;
        rr0.lo.assign(P, 0);
        rr0.hi.assign(P, 0);
        // §3.2: loaded round-robin into buffer 0 of each pair.
        for (std::size_t m = 0; m < ids.size(); ++m) parts.side[0][m % P].push_back(ids[m]);
        for (unsigned u = 0; u < P; ++u) rr0.hi[u] = static_cast<uint32_t>(parts.side[0][u].size());

        th.assign(T, Thread{});
        th[0].active = true;
        th[0].cur = rr0;
        th[0].step = tree.leaf(root) ? Step::leaf : Step::setup;
        active = 1, created = 1;
        pu_free.assign(P, 0);
        now = 0, ctrl_free = 0;
        unsigned rr = 0;
        while (active) {
            for (unsigned k = 0; k < T && active; ++k) {
                while (!th[rr].active) rr = (rr + 1) % T;
                if (th[rr].issued) break;
                issue(rr);
                rr = (rr + 1) % T;
            }
            // The control takes what has arrived, else waits for the next token.
            uint64_t next = UINT64_MAX;
            for (const Thread& x : th)
                if (x.active && x.issued) next = std::min(next, x.done);
            if (next == UINT64_MAX) continue;
            now = std::max(now, next);
            for (unsigned t = 0; t < T; ++t)
                if (th[t].active && th[t].issued && th[t].done <= now) complete(t);
        }
        return now;
    }

private:
    enum class Step { setup, split, leaf };
    struct Thread {
        bool active = false, issued = false;
        Range cur;
        Step step = Step::leaf;
        std::vector<Range> stack;
        uint64_t done = 0;  // its job's last token
        Step job = Step::leaf;
    };
    // One build's state: the buffer pairs, the thread contexts, each unit's and
    // the control's next free cycle.
    Parts parts{0};
    std::vector<Thread> th;
    std::vector<uint64_t> pu_free;
    uint64_t now = 0, ctrl_free = 0;
    unsigned active = 0, created = 0;

    Step step_of(uint32_t v) const { return tree.leaf(v) ? Step::leaf : Step::split; }
    void occupy(unsigned c) {
        if (c) ctrl_free = std::max(ctrl_free, now) + c;
    }
    // Thread t's job to the partitioning units.
    void issue(unsigned t) {
        const SubtreeConfig& s = cfg.subtree;
        const unsigned P = s.partitioning_units;
        Thread& x = th[t];
        occupy(ct.context_load);  // the thread's context into the units' registers
        if (x.step == Step::leaf) occupy(ct.node_write);
        now = std::max(now, ctrl_free);
        uint64_t last = 0;
        for (unsigned u = 0; u < P; ++u) {
            // Each unit: the thread switch, then one primitive (or ID) per cycle.
            const uint64_t start = std::max(now, pu_free[u]);
            pu_free[u] = start + s.thread_switch_cycles + x.cur.share(u);
            last = std::max(last, pu_free[u]);
        }
        x.job = x.step;
        x.done = x.step == Step::leaf ? last : last + result_latency;
        x.issued = true;
        if (x.step == Step::leaf) {
            ++leaves;
            if (tree.count(x.cur.node) > s.build.max_leaf) ++oversize;
        }
    }
    // Thread t's job done: its next step, a child to a free context or its stack.
    void complete(unsigned t) {
        const SubtreeConfig& s = cfg.subtree;
        const unsigned T = s.threads;
        Thread& x = th[t];
        x.issued = false;
        if (x.job == Step::setup) {
            occupy(ct.split_result);
            x.step = Step::split;
            return;
        }
        if (x.job == Step::leaf) {
            if (x.stack.empty()) {
                x.active = false;
                --active;
                return;
            }
            occupy(ct.stack_pop);
            x.cur = std::move(x.stack.back());
            x.stack.pop_back();
            x.step = step_of(x.cur.node);
            return;
        }
        Range child[2];
        partition(tree, parts, x.cur, child);
        occupy(2 * ct.split_result + ct.node_write + ct.stack_push);
        ++inner;
        x.cur = std::move(child[0]);
        x.step = step_of(x.cur.node);
        auto free_slot = std::find_if(th.begin(), th.end(), [](const Thread& y) { return !y.active; });
        const bool may_spawn = s.spawn_policy == SpawnPolicy::refill || created < T;
        if (may_spawn && free_slot != th.end()) {
            ++created;
            free_slot->active = true;
            free_slot->cur = std::move(child[1]);
            free_slot->step = step_of(free_slot->cur.node);
            free_slot->stack.clear();
            ++active;
        } else {
            x.stack.push_back(std::move(child[1]));
            max_stack = std::max<uint64_t>(max_stack, x.stack.size());
        }
    }
};

// The upper builder's control (upper_control.cpp) over the scene in the RAM
// pairs, its hand-offs to the subtree builders (a list schedule) and what
// limits each job's time: the upper unit, a DRAM channel or a wait for a
// subtree builder.
struct UpperSchedule {
    const HwConfig& cfg;
    const EstimateConstants& k;
    const TreeIndex& tree;
    HwReport& r;
    const unsigned R, S, rec;
    const uint64_t primitives;
    const SubtreeConfig& sc;
    double dram_to_builder = 0, per_prim = 0, first_data = 0, upper_latency = 0, writer_burst = 0, load_rate = 0;
    const mem::ScenePlacement place;
    Parts ram;
    std::vector<uint64_t> dram_limit;
    uint64_t now = 0, upper_limit = 0, subtree_limit = 0, sah_wait = 0;
    // Subtree builds in progress: until when, and the tree bytes per cycle their tree writer writes.
    struct Writing {
        uint64_t until = 0;
        double bytes_per_cycle = 0;
    };
    std::vector<Writing> writing;
    SubtreeSchedule sched;
    std::vector<uint64_t> free_at;
    uint64_t first_handoff = 0, last_handoff = 0, handoffs = 0, idle_wait = 0;
    std::vector<uint32_t> load;

    UpperSchedule(const HwConfig& c, const EstimateConstants& kk, const TreeIndex& t,
                  const std::vector<core::PrimRef>& prims, HwReport& report)
        : cfg(c),
          k(kk),
          tree(t),
          r(report),
          R(c.ram_pairs),
          S(c.subtree_builders),
          rec(c.prim_record_bytes),
          primitives(prims.size()),
          sc(c.subtree),
          place(c.placement(prims.size())),
          ram(c.ram_pairs),
          dram_limit(c.channels(), 0),
          writing(c.subtree_builders),
          sched(c, t),
          free_at(c.subtree_builders, 0) {
        // DRAM (dram_timing.h): a record takes rec / bytes_per_cycle DRAM cycles on
        // its channel, in builder cycles; the upper unit takes at most one per cycle (§3.2.4).
        dram_to_builder = cfg.dram.clock_period_ns / sc.clock_period_ns;
        // A DDR channel refreshes for tRFC every tREFI (dram_timing.h, JESD79-3F).
        const double refresh =
            cfg.dram.model == mem::DramModel::ddr ? 1.0 + double(cfg.dram.ddr.trfc) / double(cfg.dram.ddr.trefi) : 1.0;
        per_prim = std::max(
            1.0, k.dram_stream_factor * refresh * double(rec) / double(cfg.dram.bytes_per_cycle) * dram_to_builder);
        // A read's first data (DDR3, dram_timing.h): a row miss, tRCD + CL, and
        // one burst (BL / 2 cycles); the simple model's latency_cycles. Standard (JESD79-3F).
        const mem::DdrTiming& ddr = cfg.dram.ddr;
        first_data = (cfg.dram.model == mem::DramModel::ddr ? double(ddr.trcd + ddr.cl + ddr.burst_length / 2)
                                                            : double(cfg.dram.latency_cycles)) *
                     dram_to_builder;
        // An upper job's latency after its last primitive is read: the first
        // data, then the binning pipeline and the SAH calculator pair's result
        // (subtree_config.h: buffer + binning latency, B bins dumped, SAH evaluation).
        upper_latency = first_data + sc.buffer_latency_cycles + sc.binning_latency_cycles + sc.build.bins +
                        sc.sah_eval_latency_cycles;
        // The tree writer's bursts (dram_tree_writer.cpp: burst_words words).
        writer_burst = double(cfg.dram.burst_words) * cfg.dram.bytes_per_cycle;
        // The loading port of a subtree builder takes load_prims_per_cycle (subtree_config.h).
        load_rate = std::max(1u, sc.load_prims_per_cycle);

        // The scene in the RAM pairs as the host places it (scene_placement.h).
        for (unsigned p = 0; p < R; ++p) ram.side[0][p].assign(place.count(p), 0);
        for (uint32_t i = 0; i < prims.size(); ++i) ram.side[0][place.pair_of(i)][place.index_of(i)] = prims[i].id;
        r.channels.assign(cfg.channels(), ChannelTraffic{});
        r.subtrees_per_builder.assign(S, 0);
        r.subtree_busy_cycles.assign(S, 0);
    }

    void read(const Range& n, bool write_other) {
        for (unsigned p = 0; p < R; ++p) {
            r.channels[2 * p + n.side].bytes_read += uint64_t(n.share(p)) * rec;
            if (write_other) r.channels[2 * p + 1 - n.side].bytes_written += uint64_t(n.share(p)) * rec;
        }
    }
    // Pair p's stream of node `n` (cycles): its share at per_prim, slowed on
    // the tree's channel by the tree writer's bursts of the builds under way
    // (a fraction w of the channel's time: stream / (1 - w)).
    double pair_stream(const Range& n, unsigned p, bool writes) const {
        const double base = double(n.share(p)) * per_prim;
        const bool on_tree = 2 * p + n.side == cfg.tree_channel || (writes && 2 * p + 1 - n.side == cfg.tree_channel);
        if (!on_tree) return base;
        double rate = 0;
        for (const Writing& w : writing)
            if (w.until > now) rate += w.bytes_per_cycle;
        // A fraction x / (1 + x) of the channel's time, x = bursts per cycle x
        // cycles per burst: linear while the writer is seldom there, and short
        // of the whole channel however many builders write (assumption: a busy
        // writer's bursts come back to back, one turnaround for several).
        const double x = rate / writer_burst * k.tree_write_cycles;
        return base * (1.0 + x);  // base / (1 - x / (1 + x))
    }
    // The critical pair (the longest stream) and its stream.
    double critical_stream(const Range& n, bool writes, unsigned& critical) const {
        double longest = -1;
        for (unsigned p = 0; p < R; ++p) {
            const double t = pair_stream(n, p, writes);
            if (t > longest) longest = t, critical = p;
        }
        return longest;
    }
    // One upper-builder job over node `n`: the thread switch, its critical
    // pair's stream, and the job's latency; the streaming beyond one
    // primitive per cycle is the critical channel's.
    void upper_job(const Range& n, double latency, bool writes) {
        unsigned critical = 0;
        const double stream = critical_stream(n, writes, critical);
        const uint64_t len = sc.thread_switch_cycles + static_cast<uint64_t>(std::llround(stream + latency));
        const uint64_t dram = static_cast<uint64_t>(std::llround(std::max(0.0, stream - double(n.share(critical)))));
        dram_limit[2 * critical + n.side] += std::min(dram, len);
        upper_limit += len - std::min(dram, len);
        now += len;
    }
    // Node `n` to a subtree builder: its load (the upper units stream it), then its build.
    void hand_off(const Range& n) {
        // The list schedule: the first idle subtree builder, else wait for the earliest.
        unsigned b = 0;
        for (unsigned s = 1; s < S; ++s)
            if (free_at[s] < free_at[b] && free_at[b] > now) b = s;
        for (unsigned s = 0; s < S; ++s)
            if (free_at[s] <= now) {
                b = s;
                break;
            }
        if (free_at[b] > now) {
            idle_wait += free_at[b] - now;
            subtree_limit += free_at[b] - now;
            now = free_at[b];
        }
        const uint64_t start = now;
        if (!handoffs) first_handoff = start;
        // The upper units stream each pair's share in bursts; the loading port
        // takes them as they come, pair after pair per burst (an assumption:
        // the arrival order across pairs sets only which buffer a primitive is in).
        load.clear();
        const unsigned burst = cfg.prims_per_burst();
        for (uint32_t off = 0; load.size() < tree.count(n.node); off += burst)
            for (unsigned p = 0; p < R; ++p)
                for (uint32_t i = n.lo[p] + off; i < std::min(n.hi[p], n.lo[p] + off + burst); ++i)
                    load.push_back(ram.side[n.side][p][i]);
        unsigned critical = 0;
        const double stream = std::max(critical_stream(n, false, critical), double(load.size()) / load_rate);
        const uint64_t len = sc.thread_switch_cycles + static_cast<uint64_t>(std::llround(stream + first_data));
        const uint64_t dram = static_cast<uint64_t>(std::llround(std::max(0.0, stream - double(n.share(critical)))));
        dram_limit[2 * critical + n.side] += std::min(dram, len);
        upper_limit += len - std::min(dram, len);
        read(n, false);
        now += len;
        last_handoff = now;
        const uint64_t nodes_before = sched.inner + sched.leaves;
        const uint64_t build = sched.build(load, n.node);
        free_at[b] = now + build;
        const double tree_bytes = double(sched.inner + sched.leaves - nodes_before) * mem::TreeLayout::kNodeBytes +
                                  double(load.size()) * mem::TreeLayout::kIdBytes;
        writing[b] = {now + build, build ? tree_bytes / double(build) : 0.0};
        r.subtree_busy_cycles[b] += now + build - start;
        ++r.subtrees_per_builder[b];
        ++handoffs;
    }
    void run() {
        // The upper builder's control (upper_control.cpp): setup of the root, then
        // depth first, left child first: a partition per inner node, a hand-off per
        // node of at most the threshold, an oversize leaf's IDs.
        Range cur;
        cur.node = tree.bvh.root;
        cur.lo.assign(R, 0);
        cur.hi.assign(R, 0);
        for (unsigned p = 0; p < R; ++p) cur.hi[p] = static_cast<uint32_t>(place.count(p));
        std::vector<Range> stack;
        const uint32_t threshold = cfg.threshold();
        bool setup = tree.count(cur.node) > threshold;
        if (setup) {
            read(cur, false);
            upper_job(cur, upper_latency, false);
            ++r.upper_jobs[static_cast<int>(JobKind::setup)];
        }
        for (;;) {
            const uint32_t count = tree.count(cur.node);
            bool next = true;
            if (count <= threshold) {
                hand_off(cur);
            } else if (tree.leaf(cur.node)) {
                read(cur, false);  // the IDs to the tree writer
                upper_job(cur, upper_latency, false);
                ++r.upper_oversize_leaves;
                ++r.upper_jobs[static_cast<int>(JobKind::leaf)];
            } else {
                Range child[2];
                partition(tree, ram, cur, child);
                read(cur, true);
                upper_job(cur, upper_latency, true);
                ++r.upper_inner_nodes;
                ++r.upper_jobs[static_cast<int>(JobKind::partition)];
                stack.push_back(std::move(child[1]));
                r.upper_max_stack_depth = std::max<uint64_t>(r.upper_max_stack_depth, stack.size());
                cur = std::move(child[0]);
                next = false;
            }
            if (!next) continue;
            if (stack.empty()) break;
            cur = std::move(stack.back());
            stack.pop_back();
        }
    }
    // The build's end: the upper builder's, the last subtree build's or the
    // tree writer's, then the writer's last burst. Returns the cycles the tree
    // writer sets (what it adds beyond the builders, and its last burst).
    uint64_t finish_cycles() {
        const uint64_t upper_done = now;
        const uint64_t builders_done = *std::max_element(free_at.begin(), free_at.end());
        // The one tree writer (dram_tree_writer.cpp) from the first hand-off on:
        // with one subtree builder its records combine into bursts; with more they
        // interleave and each node record and each leaf's IDs is a write.
        const double writes =
            S > 1 ? double(sched.inner + sched.leaves + sched.leaves)
                  : double(tree.bvh.nodes.size()) * mem::TreeLayout::kNodeBytes / writer_burst + double(sched.leaves);
        const uint64_t writer_done =
            first_handoff + static_cast<uint64_t>(std::llround(writes * k.writer_cycles_per_write));
        r.upper_finish_cycle = std::max(upper_done, builders_done);
        subtree_limit += r.upper_finish_cycle - upper_done;
        uint64_t writer_limit = 0;
        if (writer_done > r.upper_finish_cycle) {
            writer_limit = writer_done - r.upper_finish_cycle;
            r.upper_finish_cycle = writer_done;
        }
        // The tree writer's last burst after the last node (dram_timing.h, DDR3
        // write timing): tRCD + CWL + one burst, in builder cycles. Standard (JESD79-3F).
        const uint64_t writer_tail = static_cast<uint64_t>(std::llround(
            double(cfg.dram.ddr.trcd + cfg.dram.ddr.cwl + cfg.dram.ddr.burst_length / 2) * dram_to_builder));
        r.cycles = r.upper_finish_cycle + writer_tail;
        r.milliseconds = double(r.cycles) * sc.clock_period_ns * 1e-6;
        return writer_tail + writer_limit;
    }
    // The report's counts, the DRAM traffic, the phases and the limiters.
    void fill_report(uint64_t writer_cycles) {
        const core::Bvh& bvh = tree.bvh;
        r.handoffs = handoffs;
        r.upper_idle_wait_cycles = idle_wait;
        r.upper_sah_wait_cycles = sah_wait;
        r.subtree_oversize_leaves = sched.oversize;
        r.subtree_max_stack_depth = sched.max_stack;
        r.nodes = bvh.nodes.size();
        r.leaves = sched.leaves + r.upper_oversize_leaves;
        // The tree as the tree writer writes it (tree_layout.h): header, nodes, IDs.
        r.tree_bytes = mem::TreeLayout::kHeaderBytes + uint64_t(bvh.nodes.size()) * mem::TreeLayout::kNodeBytes +
                       uint64_t(primitives) * mem::TreeLayout::kIdBytes;
        r.channels[cfg.tree_channel].bytes_written += r.tree_bytes;
        r.scene_bytes = uint64_t(primitives) * rec;
        const uint64_t dram_cycles = static_cast<uint64_t>(std::llround(double(r.cycles) / dram_to_builder));
        for (auto& ch : r.channels) {
            r.bytes_read += ch.bytes_read;
            r.bytes_written += ch.bytes_written;
            ch.dram_cycles = dram_cycles;
            // The data bus carries bytes_per_cycle per cycle.
            ch.busy_cycles =
                (ch.bytes_read + ch.bytes_written + cfg.dram.bytes_per_cycle - 1) / cfg.dram.bytes_per_cycle;
            if (dram_cycles) ch.utilisation = double(ch.busy_cycles) / double(dram_cycles);
        }
        // Phases and limiters as collect_report defines them.
        r.phase_upper_cycles = first_handoff;
        r.phase_parallel_cycles = last_handoff - first_handoff;
        r.phase_tail_cycles = r.cycles - last_handoff;
        r.limiters.push_back({"upper builder", upper_limit, 0.0});
        r.limiters.push_back({"subtree builders", subtree_limit, 0.0});
        for (unsigned c = 0; c < cfg.channels(); ++c)
            r.limiters.push_back({"dram channel " + std::to_string(c), dram_limit[c], 0.0});
        r.limiters.push_back({"tree writer", writer_cycles, 0.0});
        for (Limiter& l : r.limiters)
            if (r.cycles) l.share = double(l.cycles) / double(r.cycles);
        r.not_estimated = {"dram.channels.commands", "dram.channels.turnaround_cycles", "dram.channels.transactions",
                           "dram.footprint_bytes", "dram.initiators", "upper.dram_stall_cycles",
                           "upper.sah_wait_cycles", "upper.activity", "upper.centre_fallbacks",
                           "subtree_builders.units", "subtree_builders.fp_class_activity",
                           "subtree_builders.buffer_port_activity", "subtree_builders.centre_fallbacks",
                           // The cost model's energy needs the units' activity; the area is the instantiation's own.
                           "cost.energy_mj", "cost.energy_by_dram_channels", "cost.operations", "cost.dram_commands",
                           "cost.buffer_accesses", "cost.average_power_w", "cost.nj_per_triangle", "cost.pj_per_byte"};
        // And every statistic read from a unit of the simulated builder (results/hw_report_stats.def).
#define BVH_FIELD(type, name, init)
#define BVH_STAT(type, name, path, unit, kind, summary, word, from, description) \
    if (std::string_view(#from) != "by_hand") r.not_estimated.push_back(path);
#include "results/hw_report_stats.def"
#undef BVH_FIELD
#undef BVH_STAT
    }
};

}  // namespace

HwReport estimate_hw(const std::vector<core::PrimRef>& prims, const core::Bvh& bvh, const HwConfig& in,
                     const EstimateConstants& k) {
    const auto t0 = std::chrono::steady_clock::now();
    if (prims.empty()) throw std::invalid_argument("estimate: no primitives");
    const auto problems = in.problems(prims.size());
    if (!problems.empty()) throw std::invalid_argument("hardware builder: " + problems.front());
    if (bvh.prim_ids.size() != prims.size())
        throw std::invalid_argument("estimate: the tree holds " + std::to_string(bvh.prim_ids.size()) +
                                    " primitives, the scene " + std::to_string(prims.size()));
    HwConfig cfg = in;
    HwReport r;
    cfg.subtree.fidelity = Fidelity::estimate;
    // As the component elaborates (builder_component.cpp): a scene that fits one subtree builder is one subtree.
    if (prims.size() <= cfg.threshold() && cfg.subtree_builders > 1) {
        r.left_out.push_back(std::to_string(cfg.subtree_builders - 1) + " of " + std::to_string(cfg.subtree_builders) +
                             " subtree builders: the scene (" + std::to_string(prims.size()) +
                             " primitives) fits one, so it is one subtree");
        cfg.subtree_builders = 1;
    }
    r.config = cfg;
    r.primitives = static_cast<uint32_t>(prims.size());
    const TreeIndex tree(bvh);
    UpperSchedule u(cfg, k, tree, prims, r);
    u.run();
    u.fill_report(u.finish_cycles());
    r.host_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace bvh::hw
