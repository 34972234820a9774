// bvhsim: build a BVH for a scene and report it.
// Exit codes: 0 success, 1 bad command line, 2 bad input (scene, parameters),
// 3 a build that failed its own checks, 4 an output file that could not be written.
#include "core/build_params.h"
#include "core/bvh_validate.h"
#include "core/reference_builder.h"
#include "core/sweep_builder.h"
#include "core/tree_metrics.h"
#include "report/atomic_file.h"
#include "report/build_report.h"
#include "report/tree_json.h"
#include "scenes/builtin_scenes.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace {

using namespace bvh;

struct Options {
    std::string scene = "default";
    std::string builder = "reference";
    core::BuildParams params;
    bool no_sweep = false;
    bool list_scenes = false;
    std::string json_path, tree_path;
};

template <class F>
double timed(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int fail(int code, const std::string& msg) {
    std::cerr << "bvhsim: error: " << msg << '\n';
    return code;
}

int run(const Options& o) {
    if (o.list_scenes) {
        for (const auto& s : scenes::builtin_scenes())
            std::cout << std::left << std::setw(24) << s.name << s.description << '\n';
        return 0;
    }
    const auto problems = o.params.problems();
    if (!problems.empty()) return fail(2, "bad build parameter: " + problems.front());

    scenes::Scene scene;
    try {
        scene = scenes::load_scene(o.scene);
    } catch (const scenes::SceneError& e) {
        return fail(2, e.what());
    }
    const std::vector<core::PrimRef> prims = core::make_prim_refs(scene.vertices, scene.indices);

    report::BuildReport rep;
    rep.scene = scene.name;
    rep.triangles = prims.size();
    rep.builder = o.builder;
    rep.params = o.params;
    core::Bvh bvh;
    rep.host_build_seconds = timed([&] {
        bvh = o.builder == "sweep" ? core::build_sweep(prims, o.params, &rep.stats)
                                   : core::build_reference(prims, o.params, &rep.stats);
    });
    const core::ValidationReport check = core::validate(bvh, prims, o.params);
    if (!check.ok()) return fail(3, "the " + o.builder + " tree is invalid: " + check.errors.front());
    rep.tree = core::measure_tree(bvh, o.params);
    if (o.builder == "sweep") {
        rep.sweep_tree = rep.tree;
        rep.sweep_host_seconds = rep.host_build_seconds;
    } else if (!o.no_sweep) {
        core::Bvh sweep;
        rep.sweep_host_seconds = timed([&] { sweep = core::build_sweep(prims, o.params); });
        rep.sweep_tree = core::measure_tree(sweep, o.params);
    }

    try {
        if (!o.tree_path.empty()) {
            report::AtomicFile f(o.tree_path);
            report::write_tree_json(f.stream(), bvh, prims.size());
            f.commit();
        }
        if (!o.json_path.empty()) {
            report::AtomicFile f(o.json_path);
            f.stream() << rep.to_json().dump(2) << '\n';
            f.commit();
        }
    } catch (const std::exception& e) {
        return fail(4, e.what());
    }
    rep.print(std::cout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"bvhsim: binned-SAH BVH builder model (Doyle, Fowler, Manzke 2013)"};
    app.add_option("scene", o.scene,
                   "glTF file (.gltf/.glb) or built-in scene name (see --list-scenes)")
        ->capture_default_str();
    app.add_flag("--list-scenes", o.list_scenes, "list the built-in scenes and exit");
    app.add_option("--builder", o.builder, "which builder builds the tree")
        ->check(CLI::IsMember({"reference", "sweep"}))
        ->capture_default_str();
    app.add_option("--bins", o.params.bins, "bins per axis (2-64)")->capture_default_str();
    app.add_option("--max-leaf", o.params.max_leaf, "most primitives in a leaf")->capture_default_str();
    app.add_option("--kt", o.params.k_t, "SAH traversal cost K_T")->capture_default_str();
    app.add_option("--ki", o.params.k_i, "SAH intersection cost K_I")->capture_default_str();
    app.add_flag("--no-sweep", o.no_sweep, "do not build the sweep tree for the SAH comparison");
    app.add_option("--json", o.json_path, "write every figure as JSON to this file");
    app.add_option("--tree-out", o.tree_path, "write the tree as bvhsim-tree-1 JSON to this file");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    try {
        return run(o);
    } catch (const std::exception& e) {
        return fail(3, e.what());
    }
}
