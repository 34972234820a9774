#include "cli/run_outputs.h"

#include "process/atomic_file.h"
#include "report/cost_report.h"
#include "report/cpu_report.h"
#include "report/format.h"
#include "report/hw_report.h"
#include "report/hw_stats.h"
#include "report/hw_summary.h"
#include "report/tree_json.h"
#include "scenes/builtin_scenes.h"
#include "scenes/printable_text.h"

#include <filesystem>
#include <iostream>

namespace bvh::cli {
namespace {

// A file the run reads or writes, named by the option that gives it.
struct NamedPath {
    std::string option, path;
};

// Every output's path (the trace's files in its folder) and every input's: the
// configuration and a scene that is a file (a built-in name is not).
std::vector<NamedPath> outputs_of(const Options& o) {
    std::vector<NamedPath> out;
    if (!o.json_path.empty()) out.push_back({"--json", o.json_path});
    if (!o.tree_path.empty()) out.push_back({"--tree-out", o.tree_path});
    if (!o.vcd_path.empty()) out.push_back({"--vcd", o.vcd_path});
    if (!o.trace_dir.empty()) {
        std::vector<const char*> files = {"transactions.csv", "activity.json", "bandwidth.csv"};
        if (o.frames > 1 || !o.animation.empty()) files.push_back("frames.csv");
        for (const char* f : files) out.push_back({"--trace", (std::filesystem::path(o.trace_dir) / f).string()});
        for (unsigned c = 0; c < o.whole.channels(); ++c)
            for (const char* f : {"dram_channel_", "ramulator_channel_"})
                out.push_back({"--trace", (std::filesystem::path(o.trace_dir) /
                                           (f + std::to_string(c) + (f[0] == 'd' ? ".stl" : ".trace")))
                                              .string()});
    }
    return out;
}

std::vector<NamedPath> inputs_of(const Options& o) {
    std::vector<NamedPath> in;
    if (!o.config_path.empty()) in.push_back({"--config", o.config_path});
    bool builtin = o.scene.rfind("scan:", 0) == 0;
    for (const auto& b : scenes::builtin_scenes()) builtin = builtin || b.name == o.scene;
    std::error_code ec;
    if (!builtin && std::filesystem::exists(o.scene, ec)) in.push_back({"the scene", o.scene});
    return in;
}

// An output that is an input would replace it; two outputs on one file would
// keep only the last written (issue 21 item 13). Compared by real path, so a
// symlink or another spelling of the same file is found too. A bad command
// line: exit 1.
void check_outputs_apart(const Options& o) {
    const std::vector<NamedPath> outputs = outputs_of(o), inputs = inputs_of(o);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const NamedPath& out = outputs[i];
        for (const NamedPath& in : inputs)
            if (process::same_file(out.path, in.path))
                throw Stop{1, out.option + " " + scenes::printable(out.path) + ": is " + in.option + " " +
                                  scenes::printable(in.path) +
                                  ", an input of the run; bvhsim does not write over its inputs"};
        for (std::size_t k = 0; k < i; ++k)
            if (process::same_file(out.path, outputs[k].path))
                throw Stop{1, out.option + " " + scenes::printable(out.path) + " and " + outputs[k].option + " " +
                                  scenes::printable(outputs[k].path) +
                                  " are the same file: one output would replace the other; give each its own"};
    }
}

nlohmann::json run_json(const RunState& r) {
    nlohmann::json j = r.rep.to_json();
    if (!r.levels.empty()) j["hardware"] = report::subtree_json(r.levels);
    if (!r.hw_levels.empty()) {
        j["hardware"] = report::hw_json(r.hw_levels, r.hw_costs);
        j["hardware_statistics"] = report::hw_stats_json();  // each level's statistics: unit, kind, description
        // The platform's other initiators, listed apart from the builder's (which add up to its totals).
        if (!r.platform_initiators.empty())
            j["hardware"][0]["dram"]["platform_initiators"] = report::initiators_json(r.platform_initiators);
    }
    if (r.per_frame()) j["frames"] = r.frame_log->json();
    if (r.traversal) j["traversal"] = report::traversal_json(*r.traversal, r.frame_count);
    if (r.traversal) j["traversal"]["energy_mj"] = report::traversal_cost_json(*r.traversal, r.o.whole);
    if (r.cpu) j["cpu"] = report::cpu_json(*r.cpu);
    if (!r.hw_levels.empty() && !r.runs.empty())
        j["host"] = {{"upload_bytes", r.host_upload_bytes},
                     {"upload_cycles", r.host_upload_cycles},
                     {"frame_cycles", r.frame_cycles}};
    if (r.paper && r.not_standard.empty())
        j["paper_comparison"] =
            report::paper_comparison_json(*r.paper, r.paper_ms, r.paper_mb, r.rep.sah_percent_of_sweep());
    else if (r.paper)
        j["paper_comparison"] = {{"paper_scene", r.paper->paper_scene}, {"not_standard", r.not_standard}};
    return j;
}

void print_host_stub(const RunState& r) {
    std::cout << "  host stub           uploaded " << report::figure(r.host_upload_bytes / 1e6, 2)
              << " MB of primitive records over TLM in " << r.host_upload_cycles << " cycles before START";
    if (r.frame_cycles.size() > 1 && r.frame_cycles.size() <= 16) {  // longer runs: the per-frame summary
        std::cout << "; frames (START to interrupt):";
        for (uint64_t c : r.frame_cycles) std::cout << ' ' << c;
        std::cout << " cycles";
    }
    std::cout << std::defaultfloat << '\n';
}

}  // namespace

// The builder's parameters, and every output path, before anything runs: a bad
// path is found now, not after the whole run (the trace folder is checked, and
// made, when its writer opens before the simulation).
void check_before_run(const Options& o) {
    const auto problems = o.builder == "hw"        ? o.whole.problems(0)
                          : o.builder == "subtree" ? o.hw.problems()
                                                   : o.hw.build.problems();
    if (!problems.empty()) throw Stop{2, "bad parameter: " + problems.front()};
    check_outputs_apart(o);
    try {
        for (const std::string* path : {&o.json_path, &o.tree_path, &o.vcd_path})
            if (!path->empty()) process::check_output_path(*path);
    } catch (const std::exception& e) {
        throw Stop{4, e.what()};
    }
}

// The tree, the trace and the JSON; what failed, or empty. The summary is
// printed even when an output cannot be written (exit 4 after it).
std::string write_outputs(RunState& r) {
    const Options& o = r.o;
    r.phase("writing outputs");
    try {
        if (!o.tree_path.empty()) {
            process::AtomicFile f(o.tree_path);
            report::write_tree_json(f.stream(), r.bvh, r.prims.size());
            f.commit();
        }
        if (r.tracer && !r.hw_levels.empty())
            r.tracer->set_power(report::power_rates(r.hw_levels.front(), r.hw_costs.front()));
        if (r.tracer) r.tracer->finish();
        if (r.vcd) r.vcd->finish();
        if (r.tracer && r.frame_count > 1) {
            process::AtomicFile f((std::filesystem::path(o.trace_dir) / "frames.csv").string());
            r.frame_log->write_csv(f.stream());
            f.commit();
        }
        if (!o.json_path.empty()) {
            process::AtomicFile f(o.json_path);
            f.stream() << run_json(r).dump(2) << '\n';
            f.commit();
        }
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

void print_summary(const RunState& r) {
    r.rep.print(std::cout);
    report::print_subtree(std::cout, r.levels);
    report::print_hw(std::cout, r.hw_levels, r.hw_costs);
    if (!r.hw_levels.empty() && !r.runs.empty() && !r.cpu) print_host_stub(r);
    if (r.cpu) report::print_cpu(std::cout, *r.cpu);
    if (r.vcd && r.vcd->written()) {
        const trace::VcdWriter::Counts& c = r.vcd->counts();
        report::row(std::cout, "waveform")
            << scenes::printable(r.o.vcd_path) << ": " << c.units + c.fifos + c.channels << " signals (" << c.units
            << " units' busy, " << c.fifos << " FIFOs' occupancy, " << c.channels << " DRAM channels' data bus), "
            << c.changes << " value changes in cycles [" << r.vcd->window().from << ", " << r.vcd->window().to << ")\n";
    }
    if (r.per_frame()) r.frame_log->print(std::cout);
    if (r.traversal) report::print_traversal(std::cout, *r.traversal, r.frame_count);
    if (r.traversal) report::print_traversal_cost(std::cout, *r.traversal, r.o.whole);
    if (r.paper && r.not_standard.empty())
        report::print_paper_comparison(std::cout, *r.paper, r.paper_ms, r.paper_mb, r.rep.sah_percent_of_sweep());
    else if (r.paper)
        report::print_not_compared(std::cout, *r.paper, r.not_standard);
}

}  // namespace bvh::cli
