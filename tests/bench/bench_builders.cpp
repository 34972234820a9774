// Benchmark (not a test): host build time of the reference (binned) and sweep
// builders, and the binned tree's SAH cost as % of the sweep tree's, on every
// shared scene. Prints a markdown table. Usage: bench_builders [SCENES_DIR] [REPEATS]
#include "core/reference_builder.h"
#include "core/sweep_builder.h"
#include "core/tree_metrics.h"
#include "scenes/gltf_loader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace bvh;

template <class F>
double best_of(int repeats, F&& f) {
    double best = 1e300;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

int main(int argc, char** argv) {
    const fs::path dir = argc > 1 ? argv[1] : BVHSIM_SHARED_SCENES;
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".glb") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::fprintf(stderr, "bench_builders: no .glb scenes in %s\n", dir.c_str());
        return 2;
    }
    const core::BuildParams p;
    std::printf(
        "| scene | triangles | reference ms | sweep ms | SAH reference | SAH sweep | reference %% of sweep |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
    for (const fs::path& f : files) {
        const scenes::Scene s = scenes::load_gltf(f.string());
        const auto prims = core::make_prim_refs(s.vertices, s.indices);
        core::Bvh ref, sweep;
        const double tr = best_of(repeats, [&] { ref = core::build_reference(prims, p); });
        const double ts = best_of(repeats, [&] { sweep = core::build_sweep(prims, p); });
        const double cr = core::measure_tree(ref, p).sah_cost, cs = core::measure_tree(sweep, p).sah_cost;
        std::printf("| %s | %zu | %.1f | %.1f | %.2f | %.2f | %.1f |\n", f.filename().c_str(), prims.size(), tr * 1e3,
                    ts * 1e3, cr, cs, 100.0 * cr / cs);
        std::fflush(stdout);
    }
    return 0;
}
