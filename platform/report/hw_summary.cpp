#include "report/hw_summary.h"

#include "config/run_config.h"
#include "report/fidelity_levels.h"
#include "report/format.h"
#include "report/stat_table.h"

#include <iomanip>
#include <ostream>

namespace bvh::report {

namespace {
using R = hw::SubtreeReport;
// The jobs by kind, in the summary's order.
const Count<R> kJobs[] = {{"partition", &R::jobs_partition, "partition"},
                          {"leaf", &R::jobs_leaf, "leaf"},
                          {"setup", &R::jobs_setup, "setup"},
                          {"rebin", &R::jobs_rebin, "re-bin"}};
// The threads' counts the summary's "threads" row lists, and those only the JSON has.
const Count<R> kThreadCounts[] = {{"spawned", &R::threads_spawned, "spawned"},
                                  {"stack_pushes", &R::stack_pushes, "stack pushes"}};
const Count<R> kThreadJsonCounts[] = {{"stack_pops", &R::stack_pops},
                                      {"control_busy_cycles", &R::control_busy_cycles},
                                      {"control_wait_cycles", &R::control_wait_cycles}};
// The counts written at the top level of a level's JSON as they are.
const Count<R> kTopCounts[] = {{"load_cycles", &R::load_cycles},
                               {"setup_done_cycle", &R::setup_done_cycle},
                               {"sah_wait_cycles", &R::sah_wait_cycles},
                               {"switch_cycles", &R::switch_cycles},
                               {"nodes", &R::nodes},
                               {"leaves", &R::leaves},
                               {"oversize_leaves", &R::oversize_leaves},
                               {"centre_fallbacks", &R::centre_fallbacks},
                               {"prim_visits", &R::prim_visits},
                               {"tree_bytes", &R::tree_bytes}};
// The configuration keys of the subtree group a level's JSON has had since it
// was written; values from run_config's field table, as --print-config gives them.
const std::vector<std::string> kConfigKeys = {"partitioning_units",      "threads",
                                              "buffer_capacity",         "clock_period_ns",
                                              "buffer_latency_cycles",   "binning_latency_cycles",
                                              "sah_eval_latency_cycles", "thread_switch_cycles",
                                              "load_prims_per_cycle",    "fifo_depth"};
// The primitive buffers' accesses, the summary's row and the JSON's buffers block.
const Count<R> kBufferAccesses[] = {{"reads", &R::buffer_reads, "reads"}, {"writes", &R::buffer_writes, "writes"}};
using U = hw::UnitActivity;
const Stat<U> kUnit[] = {
    {"instances", member<&U::instances>}, {"busy_cycles", member<&U::busy_cycles>}, {"activity", member<&U::activity>}};
}  // namespace

void print_unit_activity(std::ostream& out, const std::vector<hw::UnitActivity>& units) {
    for (std::size_t i = 0; i < units.size(); ++i)
        out << (i ? ", " : "") << units[i].unit << " " << std::setprecision(1) << 100.0 * units[i].activity << " %";
}

nlohmann::json units_json(const std::vector<hw::UnitActivity>& units) {
    nlohmann::json j;
    for (const auto& u : units) j[u.unit] = stats_json(u, kUnit);
    return j;
}

void print_subtree(std::ostream& out, const std::vector<hw::SubtreeReport>& levels) {
    if (levels.empty()) return;
    const hw::SubtreeReport& r = levels.front();
    const hw::SubtreeConfig& c = r.config;
    out << std::fixed;
    row(out, "instantiation") << "subtree builder: P " << c.partitioning_units << ", T " << c.threads << " ("
                              << 2 * c.threads << " SAH calculators), " << c.buffer_capacity << " prims/buffer, "
                              << std::setprecision(0) << 1e3 / c.clock_period_ns << " MHz\n";
    row(out, "cycles") << r.cycles << " (" << figure(r.milliseconds, 3) << " ms at " << std::setprecision(0)
                       << 1e3 / c.clock_period_ns << " MHz; " << to_string(c.fidelity) << " level)\n";
    row(out, "phases") << "load " << r.load_cycles << " cycles, setup split at cycle " << r.setup_done_cycle
                       << ", build " << r.cycles - r.load_cycles << " cycles\n";
    print_unit_activity(row(out, "unit activity"), r.units);
    out << '\n';
    row(out, "SAH stalls") << r.sah_wait_cycles << " partitioning-unit cycles idle for a split ("
                           << std::setprecision(1)
                           << (r.cycles ? 100.0 * r.sah_wait_cycles / (double(r.cycles) * c.partitioning_units) : 0.0)
                           << " % of their cycles)\n";
    row(out, "threads") << "mean " << std::setprecision(2) << r.mean_active_threads << " active, max "
                        << r.max_active_threads << "; ";
    print_counts(out, r, kThreadCounts) << " (deepest " << r.max_stack_depth << ")\n";
    print_counts(row(out, "primitive buffers"), r, kBufferAccesses)
        << " (busiest port " << r.max_port_accesses << ")\n";
    print_counts(row(out, "jobs"), r, kJobs) << '\n';
    row(out, "tree output") << r.nodes << " nodes (" << r.leaves << " leaves), " << r.tree_bytes << " bytes\n";
    print_fidelity_rows(out, levels);
    out << std::defaultfloat;
}

nlohmann::json subtree_json(const std::vector<hw::SubtreeReport>& levels) {
    return levels_json(levels, [](const hw::SubtreeReport& r, nlohmann::json& j) {
        config::RunConfig rc;
        rc.hw.subtree = r.config;
        j["config"] = config::group_json(rc, "subtree", kConfigKeys);
        add_counts(j, r, kTopCounts);
        if (!r.units.empty()) j["units"] = units_json(r.units);
        j["threads"] = {{"mean_active", r.mean_active_threads},
                        {"max_active", r.max_active_threads},
                        {"max_stack_depth", r.max_stack_depth}};
        add_counts(j["threads"], r, kThreadCounts);
        add_counts(j["threads"], r, kThreadJsonCounts);
        nlohmann::json occ = nlohmann::json::array();
        for (const auto& [cycle, n] : r.occupancy) occ.push_back({cycle, n});
        j["thread_occupancy"] = std::move(occ);
        j["buffers"] = counts_json(r, kBufferAccesses);
        j["buffers"]["busiest_port"] = r.max_port_accesses;
        j["jobs"] = counts_json(r, kJobs);
    });
}

}  // namespace bvh::report
