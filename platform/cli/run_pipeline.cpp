#include "cli/run_pipeline.h"

#include "cli/failure.h"
#include "cli/frame_log.h"
#include "cli/run_outputs.h"
#include "cli/run_state.h"
#include "config/run_config.h"
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/prim_ref.h"
#include "core/reference_builder.h"
#include "core/sweep_builder.h"
#include "core/tree_metrics.h"
#include "cost/energy_model.h"
#include "estimate/hw_estimate.h"
#include "harness/hw_run.h"
#include "harness/subtree_run.h"
#include "process/child_process.h"
#include "process/level_codec.h"
#include "progress/progress.h"
#include "report/paper_comparison.h"
#include "results/build_cost.h"
#include "scenes/animation/animated_builtins.h"
#include "scenes/builtin_scenes.h"
#include "trace/trace_writer.h"
#include "trace/vcd_writer.h"
#include "vp/cpu_platform.h"
#include "vp/platform_top.h"

#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <systemc>  // declares sc_main with C linkage
#include <vector>

namespace bvh::cli {
namespace {

template <class F>
double timed(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The progress line: on a terminal, after a second. BVHSIM_PROGRESS=1 forces it
// on from the start (the tests read it from a pipe), BVHSIM_PROGRESS=0 off.
std::unique_ptr<progress::Progress> make_progress() {
    const char* env = std::getenv("BVHSIM_PROGRESS");
    const std::string forced = env ? env : "";
    if (forced == "0" || (forced != "1" && ::isatty(2) == 0)) return nullptr;
    return std::make_unique<progress::Progress>(stderr, forced == "1" ? 0.0 : 1.0);
}

hw::HwConfig level_config(const Options& o, hw::Fidelity f) {
    hw::HwConfig cfg = o.whole;
    cfg.subtree.fidelity = f;
    return cfg;
}

// The frames of a level whose trees are not checked (the reference level's
// child process): the same geometry, no per-frame callback.
vp::FrameSource geometry_only(vp::FrameSource s) {
    s.on_tree = {};
    return s;
}

// One level of the hardware model on the platform. The first (reported) level
// has the trace, the traversal and every frame; its platform figures go to
// `platform` (its build is moved into the outcome). Errors come back as the
// exit code and message the command prints, so that a level run in a child
// process (--fidelity both) fails as it would in the parent.
process::LevelOutcome run_hw_level(const scenes::Scene& scene, const Options& o, hw::Fidelity f, bool first,
                                   trace::SinkTee* tracer, progress::Progress* progress, const vp::FrameSource& frames,
                                   vp::PlatformResult* platform = nullptr,
                                   std::optional<vp::CpuResult>* cpu = nullptr) {
    process::LevelOutcome out;
    try {
        if (o.cfg.cpu == "riscv") {  // the core and its firmware instead of the host stub (one frame)
            vp::CpuPlatformResult c =
                vp::run_cpu_platform(scene, level_config(o, f), o.traversal, vp::firmware_image());
            out.build = std::move(c.build);
            out.build.report.frame_cycles = {out.build.report.cycles};
            if (platform) {
                platform->frame_cycles = {out.build.report.cycles};
                platform->platform_initiators = {{"cpu", c.cpu.core.dram_bytes_read, c.cpu.core.dram_bytes_written}};
            }
            if (cpu) *cpu = c.cpu;
            return out;
        }
        // Every level builds every frame, so each frame's error is known; from
        // the second frame on the builds overlap the traversal of an earlier
        // tree, so then every level runs it too (only the first level's is reported).
        const bool traverse = o.cfg.traversal_enabled && (first || frames.count > 1);
        vp::PlatformResult p = vp::run_platform(scene, level_config(o, f), traverse ? &o.traversal : nullptr, tracer,
                                                tracer, {}, frames, progress);
        out.build = std::move(p.build);
        out.build.report.frame_cycles = p.frame_cycles;
        if (platform) *platform = std::move(p);
    } catch (const std::invalid_argument& e) {
        out.exit_code = 2;
        out.error = scene.name + ": " + e.what();
    } catch (const scenes::SceneError& e) {  // a later frame of the animation
        out.exit_code = 2;
        out.error = e.what();
    } catch (const std::exception& e) {
        out.exit_code = 3;  // as main() reports an exception that escapes run()
        out.error = e.what();
    }
    return out;
}

void print_scene_list() {
    for (const auto& s : scenes::builtin_scenes())
        std::cout << std::left << std::setw(24) << s.name << s.description << '\n';
    for (const auto& [form, description] : scenes::sized_scene_forms())
        std::cout << std::left << std::setw(24) << form << description << '\n';
}

void load_scene(RunState& r) {
    const Options& o = r.o;
    r.phase("loading scene");
    std::vector<std::string> warnings;
    try {
        const scenes::LoadOptions load{o.cfg.max_triangles, "--max-triangles, scene.max_triangles"};
        if (o.animation.empty()) {
            r.scene = scenes::load_scene(o.scene, &warnings, load);
        } else {
            r.animation = scenes::load_animated_scene(o.scene, o.animation, &warnings, load);
            r.scene = r.animation->at(0.0);
            if (o.all_frames) {
                const std::size_t n = r.animation->frames_to_end(o.fps);  // saturates, never wraps
                std::ostringstream fps;
                fps << o.fps;
                if (n > kMaxAnimationFrames)
                    throw Stop{2, "--all-frames: " +
                                      (n == std::numeric_limits<std::size_t>::max() ? std::string("more than 2^64")
                                                                                    : std::to_string(n)) +
                                      " frames at " + fps.str() + " fps (--fps), more than " +
                                      std::to_string(kMaxAnimationFrames)};
                r.frame_count = static_cast<unsigned>(n);
            }
        }
    } catch (const scenes::SceneError& e) {
        throw Stop{2, e.what()};
    }
    if (r.progress) r.progress->clear();
    for (const auto& w : warnings) std::cerr << "bvhsim: warning: " << w << '\n';
    r.prims = core::make_prim_refs(r.scene.vertices, r.scene.indices);
}

// The report's header, the frame log, the levels to run and the trace writer.
void prepare(RunState& r) {
    const Options& o = r.o;
    r.rep.scene = r.scene.name;
    r.rep.triangles = r.prims.size();
    r.rep.builder = o.builder;
    r.rep.params = o.hw.build;
    r.frame_log.emplace(o.hw.build, o.cfg.traversal_enabled ? &o.traversal : nullptr,
                        r.animation ? &*r.animation : nullptr, o.fps, r.frame_count);
    if (o.fidelity.rfind("estimate", 0) == 0) {
        // The estimate is no simulation (estimate/hw_estimate.h); with
        // "estimate+detailed" the detailed level runs as its accuracy reference.
        if (o.fidelity == "estimate+detailed") r.runs.push_back(hw::Fidelity::detailed);
        if (o.builder != "hw") throw Stop{1, "--fidelity " + o.fidelity + " needs --builder hw"};
        if (r.runs.empty() && (!o.trace_dir.empty() || !o.vcd_path.empty() || r.frame_count > 1 || r.animation))
            throw Stop{1,
                       "--fidelity estimate simulates nothing: --trace, --vcd, --frames and --animation need a "
                       "simulated level (estimate+detailed, transaction, detailed or both)"};
        if (o.cfg.cpu != "none")
            throw Stop{1, "--fidelity " + o.fidelity + " estimates the builder beside the host stub: --cpu " +
                              o.cfg.cpu + " needs a simulated level (transaction, detailed or both)"};
    } else {
        if (o.fidelity != "detailed") r.runs.push_back(hw::Fidelity::transaction);
        if (o.fidelity != "transaction") r.runs.push_back(hw::Fidelity::detailed);
    }
    if (!o.vcd_path.empty()) {
        const trace::VcdWindow window =
            o.vcd_window.empty() ? trace::VcdWindow{} : trace::parse_vcd_window(o.vcd_window);
        try {
            r.vcd = std::make_unique<trace::VcdWriter>(o.vcd_path, window, o.whole.subtree.clock_period_ns,
                                                       o.whole.dram.clock_period_ns, o.whole.channels());
        } catch (const std::exception& e) {
            throw Stop{4, e.what()};
        }
        r.sinks.add(r.vcd.get(), r.vcd.get());
    }
    if (o.trace_dir.empty()) return;
    if (o.builder != "hw") throw Stop{1, "--trace needs --builder hw (the DRAM is modelled there)"};
    try {
        r.tracer = std::make_unique<trace::TraceWriter>(o.trace_dir, vp::platform_initiators(o.whole),
                                                        o.whole.channels(), o.whole.subtree.clock_period_ns,
                                                        o.trace_window, o.whole.dram.clock_period_ns);
    } catch (const std::exception& e) {
        throw Stop{4, e.what()};
    }
    r.sinks.add(r.tracer.get(), r.tracer.get());
}

// Every level must build the tree of the first (DESIGN.md invariant 1).
void check_same_tree(const RunState& r, const core::Bvh& other, hw::Fidelity f) {
    const std::string d = core::tree_difference(r.bvh, other);
    if (!d.empty()) throw Stop{3, std::string("the ") + to_string(f) + " level built another tree: " + d};
}

// With "both" the second level (detailed, the reference) runs in a child
// process beside the first, so the run takes the slower level's time.
std::unique_ptr<process::ChildProcess> start_second_level(RunState& r) {
    std::unique_ptr<process::ChildProcess> second;
    if (r.runs.size() < 2) return second;
    auto work = [&r] {
        return process::encode_level(
            run_hw_level(r.scene, r.o, r.runs[1], false, nullptr, nullptr, geometry_only(r.frame_log->source())));
    };
    auto start = [&] {
        second = std::make_unique<process::ChildProcess>(std::string("the ") + to_string(r.runs[1]) + " level", work);
    };
    try {
        if (r.progress)
            r.progress->alone(start);  // forked with one thread: the child inherits no other thread's lock
        else
            start();
    } catch (const std::exception& e) {
        throw Stop{3, e.what()};
    }
    return second;
}

// The first level's platform figures: the host's upload, every frame, the traversal.
void take_platform(RunState& r, hw::Fidelity f) {
    r.frame_log->finish(r.platform, level_config(r.o, f).subtree.clock_period_ns);
    r.host_upload_bytes = r.platform.host_bytes_written;
    r.host_upload_cycles = r.platform.host_upload_cycles;
    r.frame_cycles = r.platform.frame_cycles;
    r.platform_initiators = r.platform.platform_initiators;
    if (r.platform.traversed) r.traversal = r.platform.traversal;
}

// The estimate level (estimate/hw_estimate.h): the reference builder's tree
// and the analytic schedule over it; its host time is both together. It goes
// first, so that its figures are the report's (a detailed level beside it is
// the accuracy reference).
void estimate_hw_level(RunState& r) {
    const auto t0 = std::chrono::steady_clock::now();
    core::BuildStats stats;
    core::Bvh reference;
    hw::HwReport est;
    try {
        reference = core::build_reference(r.prims, r.o.whole.subtree.build, &stats);
        est = hw::estimate_hw(r.prims, reference, r.o.whole);
    } catch (const std::invalid_argument& e) {
        throw Stop{2, r.scene.name + ": " + e.what()};
    }
    est.host_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    est.dram_channels_priced = r.o.dram_channels == "used" ? cost::DramChannels::used : cost::DramChannels::all;
    est.tech_nm = r.o.cfg.tech_nm;  // priced at the node asked for, as the simulated levels are
    if (r.hw_levels.empty()) {
        r.bvh = std::move(reference);
        r.reference_stats = stats;
        r.rep.host_build_seconds = est.host_seconds;
        r.rep.stats.leaves = est.leaves;
    }
    r.hw_levels.insert(r.hw_levels.begin(), std::move(est));
}

// The cost model, once per level: the summary, the JSON and the trace's power format these figures.
void price_levels(RunState& r) { r.hw_costs = hw::cost_figures(r.hw_levels); }

void build_hw(RunState& r) {
    if (r.runs.empty()) return estimate_hw_level(r);
    std::unique_ptr<process::ChildProcess> second = start_second_level(r);
    for (hw::Fidelity f : r.runs) {
        const bool first = r.hw_levels.empty();
        process::LevelOutcome level;
        if (first) {
            level = run_hw_level(r.scene, r.o, f, true, r.first_level_sinks(), r.progress.get(), r.frame_log->source(),
                                 &r.platform, &r.cpu);
        } else {
            r.phase(std::string("waiting for the ") + to_string(f) + " level");
            try {
                level = process::decode_level(second->wait());
            } catch (const std::exception& e) {
                throw Stop{3, e.what()};
            }
        }
        if (level.exit_code != 0) throw Stop{level.exit_code, level.error};
        hw::HwResult& built = level.build;
        if (first) {
            take_platform(r, f);
            r.bvh = std::move(built.bvh);
            r.rep.host_build_seconds = built.report.host_seconds;
        } else {
            check_same_tree(r, built.bvh, f);
        }
        built.report.dram_channels_priced =
            r.o.dram_channels == "used" ? cost::DramChannels::used : cost::DramChannels::all;
        built.report.tech_nm = r.o.cfg.tech_nm;
        r.hw_levels.push_back(built.report);
    }
    r.rep.stats.leaves = r.hw_levels.front().leaves;
    if (r.o.fidelity == "estimate+detailed") estimate_hw_level(r);
}

void build_subtree(RunState& r) {
    const Options& o = r.o;
    if (r.prims.size() > o.hw.capacity())
        throw Stop{2, r.scene.name + " has " + std::to_string(r.prims.size()) +
                          " triangles, more than the subtree builder's capacity of " + std::to_string(o.hw.capacity()) +
                          " (--pu " + std::to_string(o.hw.partitioning_units) + " x --buffer-capacity " +
                          std::to_string(o.hw.buffer_capacity) + ")"};
    for (hw::Fidelity f : r.runs) {
        hw::SubtreeConfig cfg = o.hw;
        cfg.fidelity = f;
        r.phase("subtree build", to_string(f));
        hw::SubtreeResult built = hw::run_subtree(r.prims, cfg);
        if (r.levels.empty()) {
            r.bvh = std::move(built.bvh);
            r.rep.host_build_seconds = built.report.host_seconds;
            r.rep.stats.inner_nodes = built.report.inner_nodes;
            r.rep.stats.leaves = built.report.leaves;
            r.rep.stats.oversize_leaves = built.report.oversize_leaves;
            r.rep.stats.centre_fallbacks = built.report.centre_fallbacks;
            r.rep.stats.prim_visits = built.report.prim_visits;
        } else {
            check_same_tree(r, built.bvh, f);
        }
        r.levels.push_back(built.report);
    }
}

void build_in_software(RunState& r) {
    const Options& o = r.o;
    r.phase(o.builder + " build");
    r.rep.host_build_seconds = timed([&] {
        r.bvh = o.builder == "sweep" ? core::build_sweep(r.prims, o.hw.build, &r.rep.stats)
                                     : core::build_reference(r.prims, o.hw.build, &r.rep.stats);
    });
}

// The tree against the reference builder's, every frame, the traversal and the
// validator; then its metrics.
void check_tree(RunState& r) {
    const Options& o = r.o;
    if (o.builder == "hw" || o.builder == "subtree") {
        // The tree's own counts (oversize leaves, centre re-binnings, binning
        // work) are those of the algorithm, i.e. of the reference builder, which
        // builds the same tree: checked here (DESIGN.md invariant 1). The
        // hardware's own counters are in its block.
        core::BuildStats reference_stats;
        if (r.reference_stats) {
            reference_stats = *r.reference_stats;  // the estimate level's tree is the reference's
        } else {
            const core::Bvh reference = core::build_reference(r.prims, o.hw.build, &reference_stats);
            if (const std::string d = core::tree_difference(reference, r.bvh); !d.empty())
                throw Stop{3, "the " + o.builder + " builder's tree differs from the reference builder's: " + d};
        }
        r.rep.stats = reference_stats;
    }
    if (const std::string f = r.frame_log->failure(); o.builder == "hw" && !f.empty()) throw Stop{3, f};
    if (r.traversal && r.traversal->mismatches)
        throw Stop{3, "traversal stub: " + std::to_string(r.traversal->mismatches) + " of " +
                          std::to_string(r.traversal->checked) + " checked rays disagree with brute force; " +
                          r.traversal->first_mismatch};
    const core::ValidationReport check = core::validate(r.bvh, r.prims, o.hw.build);
    if (!check.ok()) throw Stop{3, "the " + o.builder + " tree is invalid: " + check.errors.front()};
    r.rep.tree = core::measure_tree(r.bvh, o.hw.build);
}

void build_sweep_tree(RunState& r) {
    if (r.o.builder == "sweep") {
        r.rep.sweep_tree = r.rep.tree;
        r.rep.sweep_host_seconds = r.rep.host_build_seconds;
    } else if (!r.o.no_sweep) {
        r.phase("sweep build");
        core::Bvh sweep;
        r.rep.sweep_host_seconds = timed([&] { sweep = core::build_sweep(r.prims, r.o.hw.build); });
        r.rep.sweep_tree = core::measure_tree(sweep, r.o.hw.build);
    }
}

// Only the standard instantiation is compared; another says what differs.
void compare_with_paper(RunState& r) {
    if (r.hw_levels.empty()) return;
    r.paper = report::paper_figures_for(r.scene.name);
    r.not_standard = report::differences_from_standard(r.o.whole);
    r.paper_ms = r.hw_levels.front().milliseconds;
    // MiB: the one unit every comparison with the paper's MB uses (report/paper_comparison.h says why).
    r.paper_mb = double(r.hw_levels.front().bytes_read + r.hw_levels.front().bytes_written) / report::kPaperMbBytes;
}

}  // namespace

int run(const Options& o) {
    if (o.list_scenes) {
        print_scene_list();
        return 0;
    }
    RunState r(o);
    struct Forget {
        ~Forget() { set_progress_to_stop(nullptr); }
    } forget;
    try {
        check_before_run(o);
        r.progress = make_progress();
        set_progress_to_stop(r.progress.get());
        load_scene(r);
        prepare(r);
        if (o.builder == "hw") {
            build_hw(r);
            price_levels(r);
        } else if (o.builder == "subtree") {
            build_subtree(r);
        } else {
            build_in_software(r);
        }
        check_tree(r);
        build_sweep_tree(r);
        compare_with_paper(r);
    } catch (const Stop& s) {
        return fail(s.code, s.message);
    }
    const std::string output_error = write_outputs(r);
    if (r.progress) r.progress->stop();
    print_summary(r);
    if (!output_error.empty()) return fail(4, output_error);
    return 0;
}

}  // namespace bvh::cli
