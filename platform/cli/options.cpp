#include "cli/options.h"

#include "cli/failure.h"
#include "cli/version.h"
#include "parameters/parameter_table.h"
#include "trace/vcd_writer.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace bvh::cli {
namespace {

// An option given on the command line that the run would ignore: refused, so
// that nobody reads figures for a configuration that did not run.
std::string conflicts(const CLI::App& app, const Options& o) {
    auto given = [&app](const char* name) {
        return app.get_option_no_throw(name) && app.get_option_no_throw(name)->count() > 0;
    };
    const bool hw = o.builder == "hw", model = hw || o.builder == "subtree";
    for (const char* name : {"--pairs", "--builders", "--handoff", "--record-bytes", "--dram-channels", "--frames",
                             "--camera-rays", "--random-rays", "--check-every", "--no-traversal", "--trace"})
        if (given(name) && !hw)
            return std::string(name) + " needs --builder hw (it has no effect with --builder " + o.builder + ")";
    for (const char* name : {"--pu", "--threads", "--buffer-capacity", "--clock-ns", "--fidelity"})
        if (given(name) && !model)
            return std::string(name) + " needs --builder hw or subtree (it has no effect with --builder " + o.builder +
                   ")";
    if (!o.cfg.traversal_enabled)
        for (const char* name : {"--camera-rays", "--random-rays", "--check-every"})
            if (given(name))
                return std::string(name) +
                       " has no effect without the traversal (--no-traversal or traversal.enabled false)";
    if (given("--trace-window") && o.trace_dir.empty()) return "--trace-window has no effect without --trace";
    if (given("--vcd") && !hw) return "--vcd needs --builder hw (it has no effect with --builder " + o.builder + ")";
    if (given("--vcd-window") && o.vcd_path.empty()) return "--vcd-window has no effect without --vcd";
    if (given("--vcd-window")) try {
            trace::parse_vcd_window(o.vcd_window);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
    if (given("--animation") && !hw)
        return "--animation needs --builder hw (it has no effect with --builder " + o.builder + ")";
    for (const char* name : {"--fps", "--all-frames"})
        if (given(name) && o.animation.empty()) return std::string(name) + " needs --animation";
    if (given("--all-frames") && given("--frames")) return "--all-frames and --frames exclude each other";
    if (o.cfg.cpu == "riscv") {
        if (!hw) return "--cpu riscv needs --builder hw (it has no effect with --builder " + o.builder + ")";
        for (const char* name : {"--frames", "--animation", "--all-frames", "--trace", "--vcd", "--no-traversal"})
            if (given(name))
                return std::string(name) +
                       " with --cpu riscv: the CPU platform runs one frame, its rays always traced by the firmware, "
                       "with no --trace or --vcd output";
    }
    return {};
}

// An option given with an empty value ("--json ''", a variable that was not
// set) would otherwise read as not given at all: refused instead.
std::string empty_values(const CLI::App& app, const Options& o) {
    const std::pair<const char*, const std::string*> texts[] = {
        {"--json", &o.json_path}, {"--tree-out", &o.tree_path}, {"--trace", &o.trace_dir},
        {"--vcd", &o.vcd_path},   {"--config", &o.config_path}, {"--animation", &o.animation}};
    for (const auto& [name, value] : texts) {
        const CLI::Option* opt = app.get_option_no_throw(name);
        if (opt && opt->count() > 0 && value->empty())
            return std::string(name) + " is empty: it needs " +
                   (std::string(name) == "--animation" ? "an animation's name or index" : "a path") +
                   " (leave the option out for none)";
    }
    return {};
}

// The traversal stub's options and the frames it traverses.
void add_traversal_options(CLI::App& app, Options& o) {
    auto* tr = app.add_option_group("traversal stub", "after the build, with --builder hw");
    tr->add_option("--camera-rays", o.traversal.width, "primary rays per side of the camera (N x N)")
        ->capture_default_str();
    tr->add_option("--random-rays", o.traversal.random_rays, "random rays")->capture_default_str();
    tr->add_option("--check-every", o.traversal.check_every, "brute-force check of every N-th ray")
        ->capture_default_str();
    tr->add_flag("--no-traversal", o.no_traversal, "build only");
    tr->add_option("--frames", o.frames,
                   "rebuild the scene (or build the animation's first N frames) this many times; each tree is "
                   "traversed while the next frame builds")
        ->capture_default_str();
    tr->add_option("--animation", o.animation,
                   "animate the scene: a glTF animation's name or index, or 'drape' for the built-in cloth");
    tr->add_option("--fps", o.fps, "frames per second of the animation: frame k is at t = k / fps")
        ->capture_default_str();
    tr->add_flag("--all-frames", o.all_frames, "every frame of the animation's clip at --fps (floor(end * fps) + 1)");
}

// Each option that sets a configuration key ends its help with the key's range,
// from its row of parameters/parameters.def, the bounds the reader and the models
// check (a key's option missing from the command line is a programming error).
void describe_ranges(CLI::App& app) {
    for (const config::Parameter& p : config::kParameters) {
        if (!p.option) continue;
        CLI::Option* opt = app.get_option_no_throw(p.option);
        if (!opt)
            throw std::logic_error("parameters/parameters.def: " + std::string(p.path) + ": no option " + p.option);
        if (p.ranged()) opt->description(opt->get_description() + " " + config::range_text(p));
    }
}

}  // namespace

// --config is read before the other options, which then override it.
std::optional<int> read_config_file(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--config" && i + 1 < argc)
            o.config_path = argv[i + 1];
        else if (a.rfind("--config=", 0) == 0)
            o.config_path = a.substr(9);
    }
    if (o.config_path.empty()) return std::nullopt;
    try {
        o.cfg = config::load(o.config_path, o.cfg);
    } catch (const config::ConfigError& e) {
        return fail(2, e.what());
    }
    return std::nullopt;
}

void add_options(CLI::App& app, Options& o) {
    app.add_option("scene", o.scene, "glTF file (.gltf/.glb) or built-in scene name (see --list-scenes)")
        ->capture_default_str();
    app.set_version_flag("--version", std::string("bvhsim ") + BVHSIM_VERSION, "print the version and exit");
    app.add_flag("--list-scenes", o.list_scenes, "list the built-in scenes and exit");
    app.add_option("--config", o.config_path, "read the configuration from this JSON file (options below override it)");
    app.add_flag("--print-config", o.print_config, "print the effective configuration as JSON and exit");
    app.add_flag("--print-parameters", o.print_parameters,
                 "print every configuration key's value, range, kind and source as JSON and exit");
    app.add_option("--builder", o.builder, "which builder builds the tree")
        ->check(CLI::IsMember({"reference", "sweep", "subtree", "hw"}))
        ->capture_default_str();
    auto* hwopt = app.add_option_group("hardware model", "with --builder subtree or hw");
    hwopt->add_option("--pu", o.hw.partitioning_units, "partitioning units P")->capture_default_str();
    hwopt->add_option("--threads", o.hw.threads, "threads T")->capture_default_str();
    hwopt->add_option("--buffer-capacity", o.hw.buffer_capacity, "primitives per buffer")->capture_default_str();
    hwopt->add_option("--clock-ns", o.hw.clock_period_ns, "clock period in ns")->capture_default_str();
    // The README's option table says the same, word for word (cli.help_fidelity_is_readme's).
    hwopt
        ->add_option("--fidelity", o.fidelity,
                     "simulation level; both = the transaction level and, at the same time in a second process, "
                     "the detailed level as the accuracy reference (--builder subtree: one after the other); "
                     "estimate = no simulation, an analytic estimate from the reference builder's tree; "
                     "estimate+detailed = the estimate and its error against the detailed level")
        ->check(CLI::IsMember({"detailed", "transaction", "both", "estimate", "estimate+detailed"}))
        ->capture_default_str();
    hwopt->add_option("--pairs", o.whole.ram_pairs, "RAM pairs R, with --builder hw")->capture_default_str();
    hwopt->add_option("--builders", o.whole.subtree_builders, "subtree builders S, with --builder hw")
        ->capture_default_str();
    hwopt
        ->add_option("--handoff", o.whole.handoff_threshold,
                     "largest node handed to a subtree builder (0: its capacity), with --builder hw")
        ->capture_default_str();
    hwopt->add_option("--record-bytes", o.whole.prim_record_bytes, "bytes per primitive record in DRAM")
        ->capture_default_str();
    hwopt
        ->add_option("--dram-channels", o.dram_channels,
                     "DRAM channels the energy prices: all (idle ones' background included) or those the build "
                     "used, with --builder hw")
        ->check(CLI::IsMember({"all", "used"}))
        ->capture_default_str();
    hwopt
        ->add_option("--cpu", o.cfg.cpu,
                     "what runs the driver: none (the host stub) or riscv (a RISC-V core running the firmware: the "
                     "builder's driver and a traversal kernel), with --builder hw")
        ->check(CLI::IsMember({"none", "riscv"}))
        ->capture_default_str();
    app.add_option("--max-triangles", o.cfg.max_triangles,
                   "refuse a glTF file that expands to more triangles (mesh instances counted)")
        ->capture_default_str();
    app.add_option("--bins", o.hw.build.bins, "bins per axis")->capture_default_str();
    app.add_option("--max-leaf", o.hw.build.max_leaf, "most primitives in a leaf")->capture_default_str();
    app.add_option("--kt", o.hw.build.k_t, "SAH traversal cost K_T")->capture_default_str();
    app.add_option("--ki", o.hw.build.k_i, "SAH intersection cost K_I")->capture_default_str();
    app.add_flag("--no-sweep", o.no_sweep, "do not build the sweep tree for the SAH comparison");
    app.add_option("--json", o.json_path, "write every figure as JSON to this file");
    app.add_option("--tree-out", o.tree_path, "write the tree as bvhsim-tree-1 JSON to this file");
    app.add_option("--trace", o.trace_dir,
                   "write trace dumps into this folder: transactions.csv, bandwidth.csv, activity.json, per DRAM "
                   "channel a DRAMSys .stl and a Ramulator 2 trace (--builder hw)");
    add_traversal_options(app, o);
    app.add_option("--trace-window", o.trace_window, "bandwidth window in cycles, with --trace")->capture_default_str();
    app.add_option("--vcd", o.vcd_path,
                   "write a VCD waveform (GTKWave, Surfer) of each unit's busy signal, each FIFO's occupancy and each "
                   "DRAM channel's data-bus busy (--builder hw)");
    app.add_option("--vcd-window", o.vcd_window,
                   "the waveform's window FROM:TO in builder cycles, at most 1048576 cycles long (default 0:100000)");
    describe_ranges(app);
}

// After parsing: options the run would ignore (exit 1), then values out of range (exit 2).
std::optional<int> check_options(const CLI::App& app, Options& o) {
    o.traversal.height = o.traversal.width;
    if (o.no_traversal) o.cfg.traversal_enabled = false;
    if (const std::string e = empty_values(app, o); !e.empty()) return fail(1, e);
    if (const std::string c = conflicts(app, o); !c.empty()) return fail(1, c);
    const auto problems = o.cfg.problems();
    if (!problems.empty()) return fail(2, "bad parameter: " + problems.front());
    // Each frame keeps its record; 1000 frames of a large scene is hours already.
    if (o.frames < 1 || o.frames > kMaxFrames)
        return fail(2,
                    "--frames = " + std::to_string(o.frames) + ": must be in [1, " + std::to_string(kMaxFrames) + "]");
    if (!(o.fps > 0.0) || !std::isfinite(o.fps))
        return fail(2, "--fps = " + std::to_string(o.fps) + ": must be a number > 0");
    return std::nullopt;
}

}  // namespace bvh::cli
