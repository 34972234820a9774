#include "report/build_report.h"

#include "config/run_config.h"
#include "report/format.h"
#include "report/stat_table.h"

#include <iomanip>
#include <ostream>

namespace bvh::report {

namespace {
using T = core::TreeMetrics;
using S = core::BuildStats;
// The JSON "tree" block: the tree's shape and cost, then the build's own counts.
const Stat<T> kTreeShape[] = {{"nodes", member<&T::nodes>},
                              {"inner_nodes", member<&T::inner_nodes>},
                              {"leaves", member<&T::leaves>},
                              {"depth", member<&T::depth>},
                              {"max_leaf_size", member<&T::max_leaf_size>},
                              {"mean_leaf_size", member<&T::mean_leaf_size>},
                              {"sah_cost", member<&T::sah_cost>}};
// The sweep tree's block: what the comparison needs of it.
const Stat<T> kSweepShape[] = {
    {"sah_cost", member<&T::sah_cost>}, {"nodes", member<&T::nodes>}, {"depth", member<&T::depth>}};
const Count<S> kTreeCounts[] = {{"oversize_leaves", &S::oversize_leaves},
                                {"centre_fallbacks", &S::centre_fallbacks},
                                {"prim_visits", &S::prim_visits}};
}  // namespace

std::optional<double> BuildReport::sah_percent_of_sweep() const {
    if (!sweep_tree || !(sweep_tree->sah_cost > 0.0)) return std::nullopt;
    return 100.0 * tree.sah_cost / sweep_tree->sah_cost;
}

void BuildReport::print(std::ostream& out) const {
    auto row = [&out](const char* label) -> std::ostream& { return report::row(out, label); };
    out << "bvhsim: " << scene << '\n';
    row("triangles") << triangles << '\n';
    row("builder") << builder << " (bins " << params.bins << ", max leaf " << params.max_leaf << ", K_T " << params.k_t
                   << ", K_I " << params.k_i << ")\n";
    row("nodes") << tree.nodes << " (" << tree.inner_nodes << " inner, " << tree.leaves << " leaves, mean leaf "
                 << std::fixed << std::setprecision(2) << tree.mean_leaf_size << std::defaultfloat << ")\n";
    row("depth") << tree.depth << '\n';
    if (stats.oversize_leaves || stats.centre_fallbacks)
        row("degenerate") << stats.oversize_leaves << " oversize leaves (identical centres), " << stats.centre_fallbacks
                          << " centre-bounds re-binnings\n";
    row("SAH cost") << std::fixed << std::setprecision(3) << tree.sah_cost << std::defaultfloat << '\n';
    if (auto pct = sah_percent_of_sweep())
        row("SAH vs sweep") << std::fixed << std::setprecision(1) << *pct << " % (sweep " << std::setprecision(3)
                            << sweep_tree->sah_cost << ")" << std::defaultfloat << '\n';
    row("host build time") << figure(host_build_seconds * 1e3, 1) << " ms";
    if (sweep_tree) out << " (sweep " << figure(sweep_host_seconds * 1e3, 1) << " ms)";
    out << std::defaultfloat << '\n';
}

nlohmann::json BuildReport::to_json() const {
    nlohmann::json j;
    j["scene"] = scene;
    j["triangles"] = triangles;
    j["builder"] = builder;
    // The build group of run_config's field table: the keys and values --print-config writes.
    config::RunConfig rc;
    rc.hw.subtree.build = params;
    j["params"] = config::group_json(rc, "build");
    j["tree"] = stats_json(tree, kTreeShape);
    add_counts(j["tree"], stats, kTreeCounts);
    j["host_build_seconds"] = host_build_seconds;
    if (sweep_tree) {
        j["sweep"] = stats_json(*sweep_tree, kSweepShape);
        j["sweep"]["host_build_seconds"] = sweep_host_seconds;
        if (auto pct = sah_percent_of_sweep()) j["sah_percent_of_sweep"] = *pct;
    }
    return j;
}

}  // namespace bvh::report
