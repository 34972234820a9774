#include "harness/subtree_run.h"

#include "sim/simcontext.h"
#include "subtree/node_collector.h"
#include "subtree/subtree_builder.h"

#include <systemc>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

namespace bvh::hw {

namespace {

// Stands in for whatever feeds the loading port (the upper builder, later).
class Loader : public sc_core::sc_module {
public:
    sc_core::sc_port<sc_core::sc_fifo_out_if<LoadRun>> out{"out"};
    Loader(const sc_core::sc_module_name& n, std::shared_ptr<const std::vector<core::PrimRef>> prims, std::size_t run)
        : sc_core::sc_module(n), m_prims(std::move(prims)), m_run(run) {
        SC_HAS_PROCESS(Loader);
        SC_THREAD(feed);
    }

private:
    void feed() {
        const std::size_t n = m_prims->size();
        for (std::size_t b = 0; b < n || b == 0; b += m_run) {
            const std::size_t e = std::min(n, b + m_run);
            out->write(LoadRun{m_prims, b, e, e == n});
            if (e == n) break;
        }
    }
    std::shared_ptr<const std::vector<core::PrimRef>> m_prims;
    std::size_t m_run;
};

// The subtree builder alone: a loader at its loading port, a tree writer at its
// output FIFOs.
struct SubtreeTop : sc_core::sc_module {
    SubtreeBuilder builder;
    NodeCollector writer;
    Loader loader;
    sc_core::sc_fifo<NodeRec> nodes;
    std::vector<std::unique_ptr<sc_core::sc_fifo<IdTok>>> ids;
    sc_core::sc_fifo<uint32_t> idle{"idle", 4};

    SubtreeTop(const sc_core::sc_module_name& n, const SubtreeConfig& cfg,
               std::shared_ptr<const std::vector<core::PrimRef>> prims)
        : sc_core::sc_module(n),
          builder("subtree", cfg),
          writer("writer", cfg, builder.clock()),
          loader("loader", prims, cfg.fidelity == Fidelity::detailed ? 1 : prims->size()),
          nodes("nodes", static_cast<int>(cfg.fifo_depth)) {
        loader.out.bind(builder.in_load);
        builder.out_node.bind(nodes);
        writer.in_node.bind(nodes);
        builder.out_idle.bind(idle);
        for (unsigned p = 0; p < cfg.partitioning_units; ++p) {
            ids.push_back(std::make_unique<sc_core::sc_fifo<IdTok>>(static_cast<int>(cfg.fifo_depth)));
            builder.out_ids[p].bind(*ids.back());
            writer.in_ids[p].bind(*ids.back());
        }
    }
};

template <class U, class F>
UnitActivity activity(const char* unit, const std::vector<std::unique_ptr<U>>& units, uint64_t cycles, F busy) {
    UnitActivity a{unit, static_cast<unsigned>(units.size()), 0, 0.0};
    for (const auto& u : units) a.busy_cycles += busy(*u);
    if (cycles && !units.empty()) a.activity = double(a.busy_cycles) / double(cycles) / double(units.size());
    return a;
}

SubtreeReport collect(const SubtreeBuilder& b, const NodeCollector& writer) {
    SubtreeReport r;
    r.config = b.config();
    const auto& ctl = b.control().stats();
    r.cycles = writer.stats().done_cycle;
    r.milliseconds = double(r.cycles) * b.config().clock_period_ns * 1e-6;
    r.load_cycles = ctl.load_cycles;
    r.setup_done_cycle = ctl.setup_done_cycle;
    r.units.push_back(activity("partitioning_unit", b.partitioning_units(), r.cycles,
                               [](const PartitioningUnit& u) { return u.stats().busy_cycles; }));
    r.units.push_back(activity("binning_unit", b.binning_units(), r.cycles,
                               [](const BinningUnit& u) { return u.stats().busy_cycles; }));
    r.units.push_back(activity("sah_calculator", b.sah_calculators(), r.cycles,
                               [](const SahCalculator& u) { return u.stats().busy_cycles; }));
    UnitActivity w{"tree_writer", 1, writer.stats().busy_cycles, 0.0};
    if (r.cycles) w.activity = double(w.busy_cycles) / double(r.cycles);
    r.units.push_back(w);
    for (const auto& pu : b.partitioning_units()) {
        r.sah_wait_cycles += pu->stats().wait_cycles;
        r.switch_cycles += pu->stats().switch_cycles;
        r.prim_visits += pu->stats().prims_partitioned + pu->stats().prims_binned_only;
    }
    for (const auto& buf : b.buffers())
        for (unsigned s = 0; s < 2; ++s) {
            r.buffer_reads += buf->reads(s);
            r.buffer_writes += buf->writes(s);
            r.max_port_accesses = std::max(r.max_port_accesses, buf->reads(s) + buf->writes(s));
        }
    r.occupancy = ctl.occupancy;
    double weighted = 0.0;
    for (std::size_t i = 0; i < r.occupancy.size(); ++i) {
        const uint64_t end = i + 1 < r.occupancy.size() ? r.occupancy[i + 1].first : r.cycles;
        weighted += double(end - r.occupancy[i].first) * r.occupancy[i].second;
        r.max_active_threads = std::max(r.max_active_threads, r.occupancy[i].second);
    }
    if (r.cycles) weighted /= double(r.cycles);
    r.mean_active_threads = weighted;
    r.threads_spawned = ctl.threads_spawned;
    r.stack_pushes = ctl.stack_pushes;
    r.stack_pops = ctl.stack_pops;
    r.control_busy_cycles = ctl.control_busy_cycles;
    r.control_wait_cycles = ctl.control_wait_cycles;
    r.max_stack_depth = ctl.max_stack_depth;
    r.jobs_setup = ctl.jobs[int(JobKind::setup)];
    r.jobs_partition = ctl.jobs[int(JobKind::partition)];
    r.jobs_rebin = ctl.jobs[int(JobKind::rebin)];
    r.jobs_leaf = ctl.jobs[int(JobKind::leaf)];
    r.inner_nodes = ctl.inner_nodes;
    r.leaves = ctl.leaves;
    r.nodes = r.inner_nodes + r.leaves;
    r.oversize_leaves = ctl.oversize_leaves;
    r.centre_fallbacks = ctl.centre_fallbacks;
    r.tree_bytes = writer.stats().bytes;
    return r;
}

}  // namespace

SubtreeResult run_subtree(const std::vector<core::PrimRef>& prims, const SubtreeConfig& cfg) {
    const auto problems = cfg.problems();
    if (!problems.empty()) throw std::invalid_argument("subtree builder: " + problems.front());
    if (prims.empty()) throw std::invalid_argument("subtree builder: no primitives");
    if (prims.size() > cfg.capacity())
        throw std::invalid_argument("subtree builder: " + std::to_string(prims.size()) +
                                    " primitives exceed the capacity of " + std::to_string(cfg.capacity()) +
                                    " (partitioning_units x buffer_capacity)");
    const auto t0 = std::chrono::steady_clock::now();
    sim::fresh_simcontext();
    auto shared = std::make_shared<const std::vector<core::PrimRef>>(prims);
    SubtreeResult out;
    {
        SubtreeTop top("top", cfg, shared);
        sim::simulate_to_end(
            "subtree builder", top.builder.clock(), [&] { return top.writer.done(); },
            [&] { return top.builder.control().state(); });
        out.bvh = top.writer.take_tree();
        out.report = collect(top.builder, top.writer);
    }
    out.report.host_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace bvh::hw
