#include "report/hw_report.h"

#include "config/run_config.h"
#include "cost/area_model.h"
#include "report/cost_report.h"
#include "report/fidelity_levels.h"
#include "report/format.h"
#include "report/hw_stats.h"
#include "report/hw_summary.h"
#include "report/stat_table.h"

#include <iomanip>
#include <ostream>
#include <stdexcept>

namespace bvh::report {

namespace {
double mb(uint64_t b) { return double(b) / 1e6; }
double ms_of(const hw::HwReport& r, uint64_t cycles) {
    return double(cycles) * r.config.subtree.clock_period_ns * 1e-6;
}
// Every frame's cycles of a level; a report without them has its one build.
std::vector<uint64_t> frames_of(const hw::HwReport& r) {
    return r.frame_cycles.empty() ? std::vector<uint64_t>{r.cycles} : r.frame_cycles;
}
// The configuration block from run_config's field table, so its keys and
// values are those --print-config writes; the keys of the upper and subtree
// groups are those this block has had since it was written.
nlohmann::json config_json(const hw::HwConfig& c) {
    config::RunConfig rc;
    rc.hw = c;
    nlohmann::json j = config::group_json(rc, "upper",
                                          {"ram_pairs", "subtree_builders", "handoff_threshold", "prim_record_bytes",
                                           "quantum_cycles", "read_ahead_bursts", "tree_channel"});
    j["handoff_threshold"] = c.threshold();  // the one in effect: 0 stands for the subtree builders' capacity
    j["dram"] = config::group_json(rc, "dram");
    j["subtree"] =
        config::group_json(rc, "subtree", {"partitioning_units", "threads", "buffer_capacity", "clock_period_ns"});
    return j;
}
using K = mem::DramCommandCounts;
// A channel's DDR command counts, as the JSON's "commands" block holds them.
const Count<K> kCommands[] = {{"activates", &K::activates},
                              {"precharges", &K::precharges},
                              {"read_bursts", &K::read_bursts},
                              {"write_bursts", &K::write_bursts},
                              {"refreshes", &K::refreshes},
                              {"row_hits", &K::row_hits},
                              {"row_misses", &K::row_misses},
                              {"row_conflicts", &K::row_conflicts},
                              {"refresh_stall_cycles", &K::refresh_stall_cycles},
                              {"queue_stall_cycles", &K::queue_stall_cycles}};
using C = hw::ChannelTraffic;
// A channel's figures in the JSON's "channels" list (its commands beside them).
const Stat<C> kChannel[] = {
    {"bytes_read", member<&C::bytes_read>},     {"bytes_written", member<&C::bytes_written>},
    {"busy_cycles", member<&C::busy_cycles>},   {"turnaround_cycles", member<&C::turnaround_cycles>},
    {"transactions", member<&C::transactions>}, {"dram_cycles", member<&C::dram_cycles>},
    {"utilisation", member<&C::utilisation>}};
using I = hw::InitiatorTraffic;
const Stat<I> kInitiator[] = {
    {"name", member<&I::name>}, {"bytes_read", member<&I::bytes_read>}, {"bytes_written", member<&I::bytes_written>}};
using V = vp::TraversalReport;
const Stat<V> kTraversal[] = {{"rays", member<&V::rays>},
                              {"hits", member<&V::hits>},
                              {"nodes_visited", member<&V::nodes_visited>},
                              {"triangles_tested", member<&V::triangles_tested>},
                              {"checked", member<&V::checked>},
                              {"mismatches", member<&V::mismatches>},
                              {"first_mismatch", member<&V::first_mismatch>},
                              {"bytes_read", member<&V::bytes_read>},
                              {"reads", member<&V::reads>},
                              {"cycles", [](const V& t) -> nlohmann::json { return t.end_cycle - t.start_cycle; }},
                              {"host_seconds", member<&V::host_seconds>}};

// The summary's rows, one step each, in the order they print. They share the
// stream's number format: each sets the precision its figures need.
void print_instantiation(std::ostream& out, const hw::HwReport& r) {
    const hw::HwConfig& c = r.config;
    const double mhz = 1e3 / c.subtree.clock_period_ns;
    row(out, "instantiation") << "R " << c.ram_pairs << " RAM pairs (" << c.channels() << " channels), S "
                              << c.subtree_builders << " subtree builders (P " << c.subtree.partitioning_units << ", T "
                              << c.subtree.threads << ", " << c.subtree.capacity() << " primitives), hand-off at "
                              << c.threshold() << ", " << std::setprecision(0) << mhz << " MHz\n";
    for (const auto& l : r.left_out) row(out, "not elaborated") << l << '\n';
    row(out, "cycles") << r.cycles << " (" << figure(r.milliseconds, 3) << " ms at " << std::setprecision(0) << mhz
                       << " MHz; " << to_string(c.subtree.fidelity) << " level)\n";
}

// "a 0/1; b 2/3" or "a, b" : the named entries of a list that have something to show.
template <class List, class Shown, class Print>
void print_list(std::ostream& out, const List& list, const char* separator, Shown shown, Print print) {
    bool first = true;
    for (const auto& e : list) {
        if (!shown(e)) continue;
        out << (first ? "" : separator);
        print(e);
        first = false;
    }
}

void print_dram(std::ostream& out, const hw::HwReport& r) {
    row(out, "DRAM traffic") << figure(mb(r.bytes_read), 2) << " MB read, " << figure(mb(r.bytes_written), 2)
                             << " MB written, " << figure(mb(r.bytes_read + r.bytes_written), 2) << " MB in all\n";
    for (std::size_t i = 0; i < r.channels.size(); ++i) {
        const auto& ch = r.channels[i];
        const std::string label = "  channel " + std::to_string(i) + (i % 2 ? " (B)" : " (A)");
        row(out, label.c_str()) << figure(mb(ch.bytes_read), 2) << " MB read, " << figure(mb(ch.bytes_written), 2)
                                << " MB written, bus busy " << std::setprecision(1) << 100.0 * ch.utilisation << " %";
        const auto& k = ch.commands;
        const uint64_t bursts = k.row_hits + k.row_misses + k.row_conflicts;
        if (r.config.dram.model == mem::DramModel::ddr && bursts)
            out << ", row hits " << 100.0 * double(k.row_hits) / double(bursts) << " %";
        out << '\n';
    }
    if (!r.not_estimated.empty()) return;  // the estimate level has no initiators' split and no footprint
    row(out, "by initiator");
    print_list(
        out, r.initiators, "; ", [](const hw::InitiatorTraffic& i) { return i.bytes_read || i.bytes_written; },
        [&out](const hw::InitiatorTraffic& i) {
            out << i.name << " " << figure(mb(i.bytes_read), 2) << "/" << figure(mb(i.bytes_written), 2);
        });
    out << " MB read/written\n";
    row(out, "DRAM footprint") << figure(mb(r.footprint_bytes), 2) << " MB peak, tree excluded ("
                               << std::setprecision(2)
                               << (r.scene_bytes ? double(r.footprint_bytes) / r.scene_bytes : 0.0) << "x the scene's "
                               << figure(mb(r.scene_bytes), 2) << " MB); tree " << figure(mb(r.tree_bytes), 2)
                               << " MB\n";
    if (!summary_list_empty(SummaryList::tree_writer))
        print_summary_list(row(out, "tree writer"), r, SummaryList::tree_writer) << '\n';
}

void print_upper(std::ostream& out, const hw::HwReport& r) {
    print_summary_list(row(out, "upper builder"), r, SummaryList::upper_work)
        << "; deepest stack " << r.upper_max_stack_depth << " of " << r.config.stack_depth << "; activity "
        << std::setprecision(1) << 100.0 * r.upper_pu_activity << " %; stalls: ";
    print_summary_list(out, r, SummaryList::upper_stalls) << '\n';
    const auto pct = [&r](uint64_t c) { return r.cycles ? 100.0 * double(c) / double(r.cycles) : 0.0; };
    row(out, "phases") << "upper levels " << r.phase_upper_cycles << " cycles (" << std::setprecision(1)
                       << pct(r.phase_upper_cycles) << " %), parallel " << r.phase_parallel_cycles << " ("
                       << pct(r.phase_parallel_cycles) << " %), tail " << r.phase_tail_cycles << " ("
                       << pct(r.phase_tail_cycles) << " %)\n";
    row(out, "limited by");
    print_list(
        out, r.limiters, ", ", [](const hw::Limiter& l) { return l.cycles != 0; },
        [&out](const hw::Limiter& l) { out << l.name << " " << std::setprecision(1) << 100.0 * l.share << " %"; });
    out << " of the cycles\n";
}

void print_subtree_builders(std::ostream& out, const hw::HwReport& r) {
    row(out, "subtree builders");
    for (std::size_t k = 0; k < r.subtrees_per_builder.size(); ++k)
        out << (k ? ", " : "") << "#" << k << " " << r.subtrees_per_builder[k] << " subtrees (busy "
            << std::setprecision(1) << (r.cycles ? 100.0 * r.subtree_busy_cycles[k] / r.cycles : 0.0) << " %)";
    if (r.subtree_oversize_leaves) out << "; " << r.subtree_oversize_leaves << " oversize leaves";
    out << "; deepest stack " << r.subtree_max_stack_depth << " of " << r.config.subtree.stack_depth << '\n';
    if (!r.not_estimated.empty()) return;  // the estimate level has no units' activity
    print_unit_activity(row(out, "unit activity"), r.subtree_units);
    out << " (subtree builders)\n";
    row(out, "activity (4.6.3)");
    for (unsigned k = 0; k < cost::kFpClasses; ++k)
        out << cost::to_string(cost::FpClass(k)) << " " << std::setprecision(1) << 100.0 * r.fp_class_activity[k]
            << " %, ";
    out << "buffer ports: reads " << 100.0 * r.buffer_read_activity << " %, writes " << 100.0 * r.buffer_write_activity
        << " %, busiest " << 100.0 * r.busiest_buffer_port_activity
        << " % (paper: every FP-core class and port within 20 %)\n";
}

// Every frame compared, not only the first (issue 9 item 6): a later frame
// overlaps the traversal of an earlier tree, so its error can differ.
void print_frame_errors(std::ostream& out, const std::vector<hw::HwReport>& levels) {
    const hw::HwReport* d = detailed_level(levels);
    if (!d || frames_of(*d).size() <= 1) return;
    for (const auto& l : levels) {
        if (&l == d) continue;
        const std::vector<uint64_t> f = frames_of(l), fd = frames_of(*d);
        for (std::size_t k = 0; k < f.size() && k < fd.size(); ++k) {
            const int64_t diff = int64_t(f[k]) - int64_t(fd[k]);
            row(out, k ? "" : "fidelity by frame")
                << "frame " << k + 1 << ": " << to_string(l.config.subtree.fidelity) << " " << f[k] << ", detailed "
                << fd[k] << " cycles; error " << std::showpos << diff << std::noshowpos << " cycles ("
                << (diff > 0 ? "+" : "") << figure(ms_of(l, f[k]) - ms_of(*d, fd[k]), 3) << " ms), " << std::showpos
                << std::setprecision(3) << cycle_error_percent(f[k], fd[k]) << std::noshowpos << " %\n";
        }
    }
}

// The estimate level's figures it does not estimate (hw_estimate.h).
void print_not_estimated(std::ostream& out, const hw::HwReport& r) {
    row(out, "not estimated");
    print_list(
        out, r.not_estimated, ", ", [](const std::string&) { return true; },
        [&out](const std::string& s) { out << s; });
    out << " (estimate level: null in the JSON)\n";
}

// Signed DRAM byte error in percent; 0 when the detailed run moved no bytes.
double byte_error_percent(const hw::HwReport& l, const hw::HwReport& d) {
    const uint64_t b = l.bytes_read + l.bytes_written, bd = d.bytes_read + d.bytes_written;
    return bd ? 100.0 * (double(b) - double(bd)) / double(bd) : 0.0;
}

// The estimate level's DRAM bytes against the detailed level's (its cycles are in the fidelity rows).
void print_estimate_bytes(std::ostream& out, const std::vector<hw::HwReport>& levels) {
    const hw::HwReport* d = detailed_level(levels);
    for (const auto& l : levels)
        if (d && l.config.subtree.fidelity == hw::Fidelity::estimate)
            row(out, "estimate bytes") << std::setprecision(2) << mb(l.bytes_read + l.bytes_written) << " MB, error "
                                       << std::showpos << std::setprecision(3) << byte_error_percent(l, *d)
                                       << std::noshowpos << " % vs detailed\n";
}

// Each path ("a.b.c", through arrays element by element) set to null.
void null_paths(nlohmann::json& j, const std::string& path) {
    const std::size_t dot = path.find('.');
    const std::string key = path.substr(0, dot);
    if (j.is_array()) {
        for (auto& e : j) null_paths(e, path);
        return;
    }
    if (!j.is_object() || !j.contains(key)) return;
    if (dot == std::string::npos)
        j[key] = nullptr;
    else
        null_paths(j[key], path.substr(dot + 1));
}

// The JSON blocks of one level, one step each.
// The JSON blocks' lists and names; their statistics are added from the
// registry (report/hw_stats.h) by add_stats_json.
nlohmann::json dram_json(const hw::HwReport& r) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& ch : r.channels) {
        nlohmann::json c = stats_json(ch, kChannel);
        c["commands"] = counts_json(ch.commands, kCommands);
        j["channels"].push_back(std::move(c));
    }
    if (!r.initiators.empty()) j["initiators"] = initiators_json(r.initiators);
    return j;
}

nlohmann::json bottleneck_json(const hw::HwReport& r) {
    nlohmann::json j = {{"limiters", nlohmann::json::array()}};
    for (const auto& l : r.limiters)
        j["limiters"].push_back({{"name", l.name}, {"cycles", l.cycles}, {"share", l.share}});
    return j;
}

nlohmann::json subtree_builders_json(const hw::HwReport& r) {
    nlohmann::json j = nlohmann::json::object();
    for (unsigned k = 0; k < cost::kFpClasses; ++k)
        j["fp_class_activity"][cost::to_string(cost::FpClass(k))] = r.fp_class_activity[k];
    j["buffer_port_activity"] = {{"paper", "within 20 % (4.6.3)"}};
    if (!r.subtree_units.empty()) j["units"] = units_json(r.subtree_units);
    return j;
}

// Every frame (START to interrupt); beside the detailed level `d`, each one's error.
nlohmann::json frames_json(const hw::HwReport& r, const hw::HwReport* d) {
    const std::vector<uint64_t> f = frames_of(r);
    nlohmann::json j = nlohmann::json::array();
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
        j.push_back(std::move(fj));
    }
    return j;
}
}  // namespace

void print_hw(std::ostream& out, const std::vector<hw::HwReport>& levels) {
    print_hw(out, levels, hw::cost_figures(levels));
}

nlohmann::json hw_json(const std::vector<hw::HwReport>& levels) { return hw_json(levels, hw::cost_figures(levels)); }

void print_hw(std::ostream& out, const std::vector<hw::HwReport>& levels, const std::vector<hw::CostFigures>& costs) {
    if (levels.empty()) return;
    if (costs.size() != levels.size()) throw std::logic_error("print_hw: one cost figure per level");
    const hw::HwReport& r = levels.front();
    out << std::fixed;
    print_instantiation(out, r);
    print_dram(out, r);
    print_upper(out, r);
    print_subtree_builders(out, r);
    if (r.not_estimated.empty())
        print_cost(out, r, costs.front());
    else
        print_not_estimated(out, r);
    print_fidelity_rows(out, levels);
    print_estimate_bytes(out, levels);
    print_frame_errors(out, levels);
    out << std::defaultfloat;
}

nlohmann::json hw_json(const std::vector<hw::HwReport>& levels, const std::vector<hw::CostFigures>& costs) {
    if (costs.size() != levels.size()) throw std::logic_error("hw_json: one cost figure per level");
    return levels_json(levels, [&levels, &costs](const hw::HwReport& r, nlohmann::json& j) {
        j["config"] = config_json(r.config);
        j["dram"] = dram_json(r);
        j["bottleneck"] = bottleneck_json(r);
        j["subtree_builders"] = subtree_builders_json(r);
        j["cost"] = cost_json(r, costs[std::size_t(&r - levels.data())]);
        j["not_elaborated"] = r.left_out;
        j["frames"] = frames_json(r, detailed_level(levels));
        add_stats_json(j, r);
        if (!r.not_estimated.empty()) {
            for (const auto& p : r.not_estimated) null_paths(j, p);
            j["not_estimated"] = r.not_estimated;
            if (const hw::HwReport* d = detailed_level(levels))
                j["bytes_error_percent_vs_detailed"] = byte_error_percent(r, *d);
        }
    });
}

nlohmann::json initiators_json(const std::vector<hw::InitiatorTraffic>& initiators) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& i : initiators) j.push_back(stats_json(i, kInitiator));
    return j;
}

void print_traversal(std::ostream& out, const vp::TraversalReport& t, std::size_t frames) {
    out << std::fixed;
    row(out, "traversal stub") << (frames > 1 ? "frame 1's tree: " : "") << t.rays << " rays, " << t.hits << " hits; "
                               << std::setprecision(1) << (t.rays ? double(t.nodes_visited) / t.rays : 0.0)
                               << " nodes and " << (t.rays ? double(t.triangles_tested) / t.rays : 0.0)
                               << " triangles per ray; " << t.checked << " checked against brute force, "
                               << t.mismatches << " mismatches\n";
    row(out, "") << "its DRAM traffic " << figure(mb(t.bytes_read), 2) << " MB in " << t.reads << " reads, "
                 << t.end_cycle - t.start_cycle << " cycles after the build; host " << figure(t.host_seconds, 2)
                 << " s";
    if (frames > 1)
        out << " for the rest of the run (every frame's traversal, beside frames 2 to " << frames << "'s builds)";
    out << "\n" << std::defaultfloat;
}

nlohmann::json traversal_json(const vp::TraversalReport& t, std::size_t frames) {
    nlohmann::json j = stats_json(t, kTraversal);
    if (frames > 1) {
        j["frame"] = 1;
        j["host_seconds_rest_of_run"] = j["host_seconds"];
        j.erase("host_seconds");
    }
    return j;
}

}  // namespace bvh::report
