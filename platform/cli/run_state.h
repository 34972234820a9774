// What a run has gathered, handed from one step of the run pipeline
// (cli/run_pipeline.h) to the next, and how a step ends the run early.
#pragma once

#include "cli/frame_log.h"
#include "cli/options.h"
#include "core/bvh.h"
#include "core/prim_ref.h"
#include "core/reference_builder.h"
#include "progress/progress.h"
#include "report/build_report.h"
#include "report/paper_comparison.h"
#include "results/build_cost.h"
#include "results/hw_results.h"
#include "results/subtree_results.h"
#include "scenes/animation/animated_scene.h"
#include "scenes/scene.h"
#include "trace/trace_writer.h"
#include "trace/vcd_writer.h"
#include "vp/cpu_platform.h"
#include "vp/platform_top.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bvh::cli {

// A run that ends early: its exit code and the message fail() prints. Thrown by
// the steps of run() and caught there, so each step reads as what it does.
struct Stop {
    int code;
    std::string message;
};

// What a run has gathered, handed from one step of run() to the next.
struct RunState {
    const Options& o;
    std::unique_ptr<progress::Progress> progress;
    scenes::Scene scene;
    std::optional<scenes::AnimatedScene> animation;
    unsigned frame_count = 1;
    std::vector<core::PrimRef> prims;
    report::BuildReport rep;
    core::Bvh bvh;
    std::vector<hw::SubtreeReport> levels;  // --builder subtree
    std::vector<hw::HwReport> hw_levels;    // --builder hw
    std::vector<hw::CostFigures> hw_costs;  // each level priced once (price_levels), for every output
    std::optional<vp::TraversalReport> traversal;
    uint64_t host_upload_bytes = 0, host_upload_cycles = 0;
    std::vector<uint64_t> frame_cycles;
    std::vector<hw::InitiatorTraffic> platform_initiators;  // host and traversal stub, apart from the builder
    vp::PlatformResult platform;                            // the first level's, but for its build
    std::optional<vp::CpuResult> cpu;                       // --cpu riscv: the core's figures
    // Each frame's tree against the reference, refit beside it, the per-frame report.
    std::optional<cli::FrameLog> frame_log;
    // The requested level first; with "both", detailed (the accuracy reference) second.
    std::vector<hw::Fidelity> runs;
    // --fidelity estimate alone: the reference builder's counts (its tree is r.bvh).
    std::optional<core::BuildStats> reference_stats;
    std::unique_ptr<trace::TraceWriter> tracer;
    std::unique_ptr<trace::VcdWriter> vcd;
    trace::SinkTee sinks;  // the tracer's and the waveform's, for the first level
    trace::SinkTee* first_level_sinks() { return sinks.empty() ? nullptr : &sinks; }
    // Beside the paper: our figures for a scene that stands in for one of its own.
    std::optional<report::PaperFigures> paper;
    std::vector<std::string> not_standard;
    double paper_ms = 0.0, paper_mb = 0.0;

    explicit RunState(const Options& options) : o(options), frame_count(options.frames) {}
    void phase(const std::string& name, const std::string& level = {}) const {
        if (progress) progress->phase(name, level);
    }
    bool per_frame() const { return !hw_levels.empty() && (frame_count > 1 || animation); }
};

}  // namespace bvh::cli
