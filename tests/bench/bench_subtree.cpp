// Benchmark (not a test): host time of the subtree-builder simulation per
// simulated primitive visit at each fidelity level, on the first 8192 triangles
// of shared scenes (standard instantiation). Prints a markdown table.
// Usage: bench_subtree [SCENES_DIR] [REPEATS]
#include "core/prim_ref.h"
#include "harness/subtree_run.h"
#include "scenes/gltf_loader.h"

#include <systemc>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

int sc_main(int, char**) { return 0; }  // the link needs it; main() runs the benchmark

namespace fs = std::filesystem;
using namespace bvh;

int main(int argc, char** argv) {
    setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);
    const fs::path dir = argc > 1 ? argv[1] : BVHSIM_SHARED_SCENES;
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    const char* names[] = {"legocar_tinybvh.glb", "bunny_tinybvh.glb", "oa_minia_q3map.glb",
                           "stanford_dragon_871k.glb"};
    std::printf(
        "| scene (first 8192 triangles) | level | cycles | error vs detailed | host ms | primitive visits | host ns "
        "per visit |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|\n");
    for (const char* name : names) {
        if (!fs::exists(dir / name)) continue;
        const scenes::Scene s = scenes::load_gltf((dir / name).string());
        auto prims = core::make_prim_refs(s.vertices, s.indices);
        if (prims.size() > 8192) prims.resize(8192);
        uint64_t detailed_cycles = 0;
        for (hw::Fidelity f : {hw::Fidelity::detailed, hw::Fidelity::transaction}) {
            hw::SubtreeConfig cfg;
            cfg.fidelity = f;
            hw::SubtreeReport best;
            best.host_seconds = 1e300;
            for (int i = 0; i < repeats; ++i) {
                hw::SubtreeReport r = hw::run_subtree(prims, cfg).report;
                if (r.host_seconds < best.host_seconds) best = r;
            }
            if (f == hw::Fidelity::detailed) detailed_cycles = best.cycles;
            const double err = 100.0 * (double(best.cycles) - double(detailed_cycles)) / double(detailed_cycles);
            std::printf("| %s | %s | %llu | %+.3f %% | %.1f | %llu | %.0f |\n", name, hw::to_string(f),
                        (unsigned long long)best.cycles, err, best.host_seconds * 1e3,
                        (unsigned long long)best.prim_visits, best.host_seconds * 1e9 / double(best.prim_visits));
            std::fflush(stdout);
        }
    }
    return 0;
}
