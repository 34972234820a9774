// The whole builder's figures (upper builder, DRAM, subtree builders) for
// people and as JSON, one HwReport per fidelity level.
#pragma once

#include "harness/hw_run.h"
#include "traversal/traversal_config.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <vector>

namespace bvh::report {

void print_hw(std::ostream& out, const std::vector<hw::HwReport>& levels);
nlohmann::json hw_json(const std::vector<hw::HwReport>& levels);
// DRAM traffic by initiator, one object each: the builder's in `hw_json`, the
// platform's other initiators (host, traversal stub) beside them.
nlohmann::json initiators_json(const std::vector<hw::InitiatorTraffic>& initiators);

void print_traversal(std::ostream& out, const vp::TraversalReport& t);
nlohmann::json traversal_json(const vp::TraversalReport& t);

}  // namespace bvh::report
