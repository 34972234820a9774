// The bvhsim command line: its options (CLI11), the configuration file they
// override, and the rules that refuse a command line before anything runs.
#pragma once

#include "config/run_config.h"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace bvh::cli {

struct Options {
    config::RunConfig cfg;  // what --config and --print-config read and show
    std::string& builder = cfg.builder;
    hw::HwConfig& whole = cfg.hw;            // --builder hw; whole.subtree is the subtree builders'
    hw::SubtreeConfig& hw = cfg.hw.subtree;  // hw.build holds the shared build parameters
    std::string& fidelity = cfg.fidelity;
    uint64_t& trace_window = cfg.trace_window_cycles;
    vp::TraversalConfig& traversal = cfg.traversal;
    std::string scene = "default";
    bool no_sweep = false, list_scenes = false, no_traversal = false, print_config = false;
    bool print_parameters = false;  // --print-parameters: config::parameters_json
    unsigned frames = 1;
    std::string animation;  // --animation NAME|INDEX
    double fps = 30.0;
    bool all_frames = false;
    std::string dram_channels = "all";  // --dram-channels: which DRAM channels the energy prices
    std::string json_path, tree_path, trace_dir, config_path;
    std::string vcd_path, vcd_window;  // --vcd FILE, --vcd-window FROM:TO (trace/vcd_writer.h)
};

constexpr unsigned kMaxFrames = 1000;
// --all-frames takes the clip's own count; each frame keeps a record of about
// 200 bytes, so the bound only refuses absurd clips (an hour at 30 fps).
constexpr std::size_t kMaxAnimationFrames = 108000;

// --config is read before the other options, which then override it; an
// exit code when the file is refused.
std::optional<int> read_config_file(int argc, char** argv, Options& o);
// Every option, bound to `o`.
void add_options(CLI::App& app, Options& o);
// After parsing: options the run would ignore (exit 1), then values out of range (exit 2).
std::optional<int> check_options(const CLI::App& app, Options& o);

}  // namespace bvh::cli
