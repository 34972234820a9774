#include "report/hw_report.h"

#include "cost/area_model.h"
#include "report/cost_report.h"
#include "report/fidelity_levels.h"
#include "report/format.h"

#include <iomanip>
#include <ostream>

namespace bvh::report {

namespace {
double mb(uint64_t b) { return double(b) / 1e6; }
double ms_of(const hw::HwReport& r, uint64_t cycles) { return double(cycles) * r.config.subtree.clock_period_ns * 1e-6; }
// Every frame's cycles of a level; a report without them has its one build.
std::vector<uint64_t> frames_of(const hw::HwReport& r) {
    return r.frame_cycles.empty() ? std::vector<uint64_t>{r.cycles} : r.frame_cycles;
}
nlohmann::json ddr_json(const mem::DdrTiming& d) {
    return {{"cl", d.cl},       {"cwl", d.cwl},   {"trcd", d.trcd},   {"trp", d.trp},
            {"tras", d.tras},   {"trc", d.trc},   {"trrd", d.trrd},   {"tfaw", d.tfaw},
            {"tccd", d.tccd},   {"twr", d.twr},   {"twtr", d.twtr},   {"trtp", d.trtp},
            {"trtw", d.trtw},   {"trefi", d.trefi}, {"trfc", d.trfc}, {"burst_length", d.burst_length},
            {"banks", d.banks}, {"columns", d.columns}, {"queue_depth", d.queue_depth}};
}
nlohmann::json commands_json(const mem::DramCommandCounts& k) {
    return {{"activates", k.activates},
            {"precharges", k.precharges},
            {"read_bursts", k.read_bursts},
            {"write_bursts", k.write_bursts},
            {"refreshes", k.refreshes},
            {"row_hits", k.row_hits},
            {"row_misses", k.row_misses},
            {"row_conflicts", k.row_conflicts},
            {"refresh_stall_cycles", k.refresh_stall_cycles},
            {"queue_stall_cycles", k.queue_stall_cycles}};
}
}  // namespace

void print_hw(std::ostream& out, const std::vector<hw::HwReport>& levels) {
    if (levels.empty()) return;
    const hw::HwReport& r = levels.front();
    const hw::HwConfig& c = r.config;
    const double mhz = 1e3 / c.subtree.clock_period_ns;
    out << std::fixed;
    row(out, "instantiation") << "R " << c.ram_pairs << " RAM pairs (" << c.channels() << " channels), S "
                              << c.subtree_builders << " subtree builders (P " << c.subtree.partitioning_units << ", T "
                              << c.subtree.threads << ", " << c.subtree.capacity() << " primitives), hand-off at "
                              << c.threshold() << ", " << std::setprecision(0) << mhz << " MHz\n";
    for (const auto& l : r.left_out) row(out, "not elaborated") << l << '\n';
    row(out, "cycles") << r.cycles << " (" << figure(r.milliseconds, 3) << " ms at " << std::setprecision(0)
                       << mhz << " MHz; " << to_string(c.subtree.fidelity) << " level)\n";
    row(out, "DRAM traffic") << figure(mb(r.bytes_read), 2) << " MB read, " << figure(mb(r.bytes_written), 2)
                             << " MB written, " << figure(mb(r.bytes_read + r.bytes_written), 2) << " MB in all\n";
    for (std::size_t i = 0; i < r.channels.size(); ++i) {
        const auto& ch = r.channels[i];
        const std::string label = "  channel " + std::to_string(i) + (i % 2 ? " (B)" : " (A)");
        row(out, label.c_str()) << figure(mb(ch.bytes_read), 2) << " MB read, " << figure(mb(ch.bytes_written), 2)
                                << " MB written, bus busy " << std::setprecision(1) << 100.0 * ch.utilisation << " %";
        const auto& k = ch.commands;
        const uint64_t bursts = k.row_hits + k.row_misses + k.row_conflicts;
        if (c.dram.model == mem::DramModel::ddr && bursts)
            out << ", row hits " << 100.0 * double(k.row_hits) / double(bursts) << " %";
        out << '\n';
    }
    row(out, "by initiator");
    bool first = true;
    for (const auto& i : r.initiators) {
        if (!i.bytes_read && !i.bytes_written) continue;
        out << (first ? "" : "; ") << i.name << " " << figure(mb(i.bytes_read), 2) << "/"
            << figure(mb(i.bytes_written), 2);
        first = false;
    }
    out << " MB read/written\n";
    row(out, "DRAM footprint") << figure(mb(r.footprint_bytes), 2) << " MB peak, tree excluded ("
                               << std::setprecision(2) << (r.scene_bytes ? double(r.footprint_bytes) / r.scene_bytes : 0.0)
                               << "x the scene's " << figure(mb(r.scene_bytes), 2) << " MB); tree " << figure(mb(r.tree_bytes), 2) << " MB\n";
    row(out, "upper builder") << r.upper_inner_nodes << " nodes split, " << r.handoffs << " subtrees handed off, "
                              << r.upper_oversize_leaves << " oversize leaves; activity " << std::setprecision(1)
                              << 100.0 * r.upper_pu_activity << " %; stalls: " << r.upper_idle_wait_cycles
                              << " cycles for an idle subtree builder, " << r.upper_sah_wait_cycles << " for splits, "
                              << r.upper_dram_stall_cycles << " unit-cycles for DRAM data\n";
    const auto pct = [&r](uint64_t c) { return r.cycles ? 100.0 * double(c) / double(r.cycles) : 0.0; };
    row(out, "phases") << "upper levels " << r.phase_upper_cycles << " cycles (" << std::setprecision(1)
                       << pct(r.phase_upper_cycles) << " %), parallel " << r.phase_parallel_cycles << " ("
                       << pct(r.phase_parallel_cycles) << " %), tail " << r.phase_tail_cycles << " ("
                       << pct(r.phase_tail_cycles) << " %)\n";
    row(out, "limited by");
    first = true;
    for (const auto& l : r.limiters) {
        if (!l.cycles) continue;
        out << (first ? "" : ", ") << l.name << " " << std::setprecision(1) << 100.0 * l.share << " %";
        first = false;
    }
    out << " of the cycles\n";
    row(out, "subtree builders");
    for (std::size_t k = 0; k < r.subtrees_per_builder.size(); ++k)
        out << (k ? ", " : "") << "#" << k << " " << r.subtrees_per_builder[k] << " subtrees (busy " << std::setprecision(1)
            << (r.cycles ? 100.0 * r.subtree_busy_cycles[k] / r.cycles : 0.0) << " %)";
    if (r.subtree_oversize_leaves) out << "; " << r.subtree_oversize_leaves << " oversize leaves";
    out << '\n';
    row(out, "unit activity");
    for (std::size_t i = 0; i < r.subtree_units.size(); ++i)
        out << (i ? ", " : "") << r.subtree_units[i].unit << " " << std::setprecision(1)
            << 100.0 * r.subtree_units[i].activity << " %";
    out << " (subtree builders)\n";
    row(out, "activity (4.6.3)");
    for (unsigned k = 0; k < cost::kFpClasses; ++k)
        out << cost::to_string(cost::FpClass(k)) << " " << std::setprecision(1) << 100.0 * r.fp_class_activity[k] << " %, ";
    out << "buffer ports: reads " << 100.0 * r.buffer_read_activity << " %, writes " << 100.0 * r.buffer_write_activity
        << " %, busiest " << 100.0 * r.busiest_buffer_port_activity << " % (paper: every FP-core class and port within 20 %)\n";
    print_cost(out, r);
    print_fidelity_rows(out, levels);
    const hw::HwReport* d = detailed_level(levels);
    // Every frame compared, not only the first (issue 9 item 6): a later frame
    // overlaps the traversal of an earlier tree, so its error can differ.
    if (d && frames_of(*d).size() > 1)
        for (const auto& l : levels) {
            if (&l == d) continue;
            const std::vector<uint64_t> f = frames_of(l), fd = frames_of(*d);
            for (std::size_t k = 0; k < f.size() && k < fd.size(); ++k) {
                const int64_t diff = int64_t(f[k]) - int64_t(fd[k]);
                row(out, k ? "" : "fidelity by frame")
                    << "frame " << k + 1 << ": " << to_string(l.config.subtree.fidelity) << " " << f[k] << ", detailed "
                    << fd[k] << " cycles; error " << std::showpos << diff << std::noshowpos << " cycles ("
                    << (diff > 0 ? "+" : "") << figure(ms_of(l, f[k]) - ms_of(*d, fd[k]), 3) << " ms), "
                    << std::showpos << std::setprecision(3) << cycle_error_percent(f[k], fd[k]) << std::noshowpos << " %\n";
            }
        }
    out << std::defaultfloat;
}

nlohmann::json hw_json(const std::vector<hw::HwReport>& levels) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : levels) {
        const hw::HwConfig& c = r.config;
        nlohmann::json j;
        j["fidelity"] = to_string(c.subtree.fidelity);
        j["config"] = {{"ram_pairs", c.ram_pairs},
                       {"subtree_builders", c.subtree_builders},
                       {"handoff_threshold", c.threshold()},
                       {"prim_record_bytes", c.prim_record_bytes},
                       {"quantum_cycles", c.quantum_cycles},
                       {"read_ahead_bursts", c.read_ahead_bursts},
                       {"tree_channel", c.tree_channel},
                       {"dram",
                        {{"model", mem::to_string(c.dram.model)},
                         {"bytes_per_cycle", c.dram.bytes_per_cycle},
                         {"clock_period_ns", c.dram.clock_period_ns},
                         {"latency_cycles", c.dram.latency_cycles},
                         {"burst_words", c.dram.burst_words},
                         {"turnaround_cycles", c.dram.turnaround_cycles},
                         {"size_bytes", c.dram.size_bytes},
                         {"ddr", ddr_json(c.dram.ddr)}}},
                       {"subtree",
                        {{"partitioning_units", c.subtree.partitioning_units},
                         {"threads", c.subtree.threads},
                         {"buffer_capacity", c.subtree.buffer_capacity},
                         {"clock_period_ns", c.subtree.clock_period_ns}}}};
        j["cycles"] = r.cycles;
        j["milliseconds"] = r.milliseconds;
        j["dram"] = {{"bytes_read", r.bytes_read},
                     {"bytes_written", r.bytes_written},
                     {"footprint_bytes", r.footprint_bytes},
                     {"scene_bytes", r.scene_bytes},
                     {"tree_bytes", r.tree_bytes}};
        for (const auto& ch : r.channels)
            j["dram"]["channels"].push_back({{"bytes_read", ch.bytes_read},
                                             {"bytes_written", ch.bytes_written},
                                             {"busy_cycles", ch.busy_cycles},
                                             {"turnaround_cycles", ch.turnaround_cycles},
                                             {"transactions", ch.transactions},
                                             {"dram_cycles", ch.dram_cycles},
                                             {"utilisation", ch.utilisation},
                                             {"commands", commands_json(ch.commands)}});
        for (const auto& i : r.initiators)
            j["dram"]["initiators"].push_back({{"name", i.name}, {"bytes_read", i.bytes_read}, {"bytes_written", i.bytes_written}});
        j["upper"] = {{"inner_nodes", r.upper_inner_nodes},
                      {"handoffs", r.handoffs},
                      {"oversize_leaves", r.upper_oversize_leaves},
                      {"centre_fallbacks", r.upper_centre_fallbacks},
                      {"idle_wait_cycles", r.upper_idle_wait_cycles},
                      {"sah_wait_cycles", r.upper_sah_wait_cycles},
                      {"dram_stall_cycles", r.upper_dram_stall_cycles},
                      {"activity", r.upper_pu_activity},
                      {"finish_cycle", r.upper_finish_cycle}};
        j["bottleneck"] = {{"phases",
                            {{"upper_levels_cycles", r.phase_upper_cycles},
                             {"parallel_cycles", r.phase_parallel_cycles},
                             {"tail_cycles", r.phase_tail_cycles}}},
                           {"limiters", nlohmann::json::array()}};
        for (const auto& l : r.limiters)
            j["bottleneck"]["limiters"].push_back({{"name", l.name}, {"cycles", l.cycles}, {"share", l.share}});
        j["subtree_builders"] = {{"subtrees", r.subtrees_per_builder},
                                 {"busy_cycles", r.subtree_busy_cycles},
                                 {"oversize_leaves", r.subtree_oversize_leaves},
                                 {"centre_fallbacks", r.subtree_centre_fallbacks}};
        for (unsigned k = 0; k < cost::kFpClasses; ++k)
            j["subtree_builders"]["fp_class_activity"][cost::to_string(cost::FpClass(k))] = r.fp_class_activity[k];
        j["subtree_builders"]["buffer_port_activity"] = {{"reads", r.buffer_read_activity},
                                                         {"writes", r.buffer_write_activity},
                                                         {"busiest_port", r.busiest_buffer_port_activity},
                                                         {"paper", "within 20 % (4.6.3)"}};
        for (const auto& u : r.subtree_units)
            j["subtree_builders"]["units"][u.unit] = {{"instances", u.instances}, {"busy_cycles", u.busy_cycles}, {"activity", u.activity}};
        j["host_seconds"] = r.host_seconds;
        j["cost"] = cost_json(r);
        j["not_elaborated"] = r.left_out;
        if (const auto e = error_vs_detailed(r, levels)) j["error_percent_vs_detailed"] = *e;
        const hw::HwReport* d = detailed_level(levels);
        // Every frame (START to interrupt); beside the detailed level, each one's error.
        const std::vector<uint64_t> f = frames_of(r);
        j["frames"] = nlohmann::json::array();
        for (std::size_t k = 0; k < f.size(); ++k) {
            nlohmann::json fj{{"frame", k + 1}, {"cycles", f[k]}, {"milliseconds", ms_of(r, f[k])}};
            if (d && &r != d && k < frames_of(*d).size()) {
                const uint64_t fd = frames_of(*d)[k];
                fj["detailed_cycles"] = fd;
                fj["detailed_milliseconds"] = ms_of(*d, fd);
                fj["error_cycles"] = int64_t(f[k]) - int64_t(fd);
                fj["error_milliseconds"] = ms_of(r, f[k]) - ms_of(*d, fd);
                fj["error_percent"] = cycle_error_percent(f[k], fd);
            }
            j["frames"].push_back(std::move(fj));
        }
        out.push_back(std::move(j));
    }
    return out;
}

void print_traversal(std::ostream& out, const vp::TraversalReport& t) {
    out << std::fixed;
    row(out, "traversal stub") << t.rays << " rays, " << t.hits << " hits; " << std::setprecision(1)
                               << (t.rays ? double(t.nodes_visited) / t.rays : 0.0) << " nodes and "
                               << (t.rays ? double(t.triangles_tested) / t.rays : 0.0) << " triangles per ray; "
                               << t.checked << " checked against brute force, " << t.mismatches << " mismatches\n";
    row(out, "") << "its DRAM traffic " << figure(mb(t.bytes_read), 2) << " MB in " << t.reads
                 << " reads, " << t.end_cycle - t.start_cycle << " cycles after the build; host "
                 << figure(t.host_seconds, 2) << " s\n";
    out << std::defaultfloat;
}

nlohmann::json traversal_json(const vp::TraversalReport& t) {
    return {{"rays", t.rays},
            {"hits", t.hits},
            {"nodes_visited", t.nodes_visited},
            {"triangles_tested", t.triangles_tested},
            {"checked", t.checked},
            {"mismatches", t.mismatches},
            {"first_mismatch", t.first_mismatch},
            {"bytes_read", t.bytes_read},
            {"reads", t.reads},
            {"cycles", t.end_cycle - t.start_cycle},
            {"host_seconds", t.host_seconds}};
}

}  // namespace bvh::report
