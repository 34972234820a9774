#include "report/hw_summary.h"

#include "report/fidelity_levels.h"
#include "report/format.h"

#include <iomanip>
#include <ostream>

namespace bvh::report {

void print_subtree(std::ostream& out, const std::vector<hw::SubtreeReport>& levels) {
    if (levels.empty()) return;
    const hw::SubtreeReport& r = levels.front();
    const hw::SubtreeConfig& c = r.config;
    out << std::fixed;
    row(out, "instantiation") << "subtree builder: P " << c.partitioning_units << ", T " << c.threads << " ("
                              << 2 * c.threads << " SAH calculators), " << c.buffer_capacity
                              << " prims/buffer, " << std::setprecision(0) << 1e3 / c.clock_period_ns
                              << " MHz\n";
    row(out, "cycles") << r.cycles << " (" << figure(r.milliseconds, 3) << " ms at "
                       << std::setprecision(0) << 1e3 / c.clock_period_ns << " MHz; "
                       << to_string(c.fidelity) << " level)\n";
    row(out, "phases") << "load " << r.load_cycles << " cycles, setup split at cycle " << r.setup_done_cycle
                       << ", build " << r.cycles - r.load_cycles << " cycles\n";
    row(out, "unit activity");
    for (std::size_t i = 0; i < r.units.size(); ++i)
        out << (i ? ", " : "") << r.units[i].unit << " " << std::setprecision(1) << 100.0 * r.units[i].activity
            << " %";
    out << '\n';
    row(out, "SAH stalls") << r.sah_wait_cycles << " partitioning-unit cycles idle for a split ("
                           << std::setprecision(1)
                           << (r.cycles ? 100.0 * r.sah_wait_cycles / (double(r.cycles) * c.partitioning_units) : 0.0)
                           << " % of their cycles)\n";
    row(out, "threads") << "mean " << std::setprecision(2) << r.mean_active_threads << " active, max "
                        << r.max_active_threads << "; " << r.threads_spawned << " spawned, " << r.stack_pushes
                        << " stack pushes (deepest " << r.max_stack_depth << ")\n";
    row(out, "primitive buffers") << r.buffer_reads << " reads, " << r.buffer_writes << " writes (busiest port "
                                  << r.max_port_accesses << ")\n";
    row(out, "jobs") << r.jobs_partition << " partition, " << r.jobs_leaf << " leaf, " << r.jobs_setup
                     << " setup, " << r.jobs_rebin << " re-bin\n";
    row(out, "tree output") << r.nodes << " nodes (" << r.leaves << " leaves), " << r.tree_bytes << " bytes\n";
    print_fidelity_rows(out, levels);
    out << std::defaultfloat;
}

nlohmann::json subtree_json(const std::vector<hw::SubtreeReport>& levels) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : levels) {
        const hw::SubtreeConfig& c = r.config;
        nlohmann::json j;
        j["fidelity"] = to_string(c.fidelity);
        j["config"] = {{"partitioning_units", c.partitioning_units},
                       {"threads", c.threads},
                       {"buffer_capacity", c.buffer_capacity},
                       {"clock_period_ns", c.clock_period_ns},
                       {"buffer_latency_cycles", c.buffer_latency_cycles},
                       {"binning_latency_cycles", c.binning_latency_cycles},
                       {"sah_eval_latency_cycles", c.sah_eval_latency_cycles},
                       {"thread_switch_cycles", c.thread_switch_cycles},
                       {"load_prims_per_cycle", c.load_prims_per_cycle},
                       {"fifo_depth", c.fifo_depth}};
        j["cycles"] = r.cycles;
        j["milliseconds"] = r.milliseconds;
        j["load_cycles"] = r.load_cycles;
        j["setup_done_cycle"] = r.setup_done_cycle;
        for (const auto& u : r.units)
            j["units"][u.unit] = {{"instances", u.instances}, {"busy_cycles", u.busy_cycles}, {"activity", u.activity}};
        j["sah_wait_cycles"] = r.sah_wait_cycles;
        j["switch_cycles"] = r.switch_cycles;
        j["threads"] = {{"mean_active", r.mean_active_threads},
                        {"max_active", r.max_active_threads},
                        {"spawned", r.threads_spawned},
                        {"stack_pushes", r.stack_pushes},
                        {"stack_pops", r.stack_pops},
                        {"control_busy_cycles", r.control_busy_cycles},
                        {"control_wait_cycles", r.control_wait_cycles},
                        {"max_stack_depth", r.max_stack_depth}};
        nlohmann::json occ = nlohmann::json::array();
        for (const auto& [cycle, n] : r.occupancy) occ.push_back({cycle, n});
        j["thread_occupancy"] = std::move(occ);
        j["buffers"] = {{"reads", r.buffer_reads}, {"writes", r.buffer_writes}, {"busiest_port", r.max_port_accesses}};
        j["jobs"] = {{"setup", r.jobs_setup}, {"partition", r.jobs_partition}, {"rebin", r.jobs_rebin}, {"leaf", r.jobs_leaf}};
        j["nodes"] = r.nodes;
        j["leaves"] = r.leaves;
        j["oversize_leaves"] = r.oversize_leaves;
        j["centre_fallbacks"] = r.centre_fallbacks;
        j["prim_visits"] = r.prim_visits;
        j["tree_bytes"] = r.tree_bytes;
        j["host_seconds"] = r.host_seconds;
        if (const auto e = error_vs_detailed(r, levels)) j["error_percent_vs_detailed"] = *e;
        out.push_back(std::move(j));
    }
    return out;
}

}  // namespace bvh::report
