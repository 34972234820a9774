// What one bvhsim run reports: the figures, printed for people and as JSON.
#pragma once

#include "core/build_params.h"
#include "core/bvh.h"
#include "core/tree_metrics.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <optional>
#include <string>

namespace bvh::report {

struct BuildReport {
    std::string scene;
    std::size_t triangles = 0;
    std::string builder;
    core::BuildParams params;
    core::BuildStats stats;
    core::TreeMetrics tree;
    double host_build_seconds = 0.0;
    // The sweep tree, when it was built for comparison.
    std::optional<core::TreeMetrics> sweep_tree;
    double sweep_host_seconds = 0.0;

    // SAH cost as a percentage of the sweep tree's; empty without a sweep tree.
    std::optional<double> sah_percent_of_sweep() const;
    void print(std::ostream& out) const;
    nlohmann::json to_json() const;
};

}  // namespace bvh::report
