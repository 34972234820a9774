// Area, energy and power of a build of the whole builder (models/cost/), for
// people and as JSON: the instantiation's area at 65 nm (paper Tables 3-4
// method), the build's energy per unit class and for the DRAM, the average
// power and the energy per triangle; the traversal stub's DRAM energy apart.
#pragma once

#include "cost/area_model.h"
#include "cost/energy_model.h"
#include "results/build_cost.h"
#include "results/hw_results.h"
#include "trace/trace_writer.h"
#include "traversal/traversal_config.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace bvh::report {

// "R 2, S 2, P 4, T 8 as configured", or for a scene that fits one subtree
// builder "R 2, S 1, P 4, T 8: the subtree builders as elaborated ...".
std::string priced_instantiation(const hw::HwReport& r);

// The trace's power per window (trace/trace_writer.h PowerRates) from the
// report's cost figures: the DRAM rank's per-burst and per-activate energies,
// each channel's standby and refresh power, the logic's leakage and the build's
// average dynamic power (FP cores and primitive buffers over its time).
trace::PowerRates power_rates(const hw::HwReport& r, const hw::CostFigures& f);

void print_cost(std::ostream& out, const hw::HwReport& r, const hw::CostFigures& f);
nlohmann::json cost_json(const hw::HwReport& r, const hw::CostFigures& f);

// The traversal stub's reads of the tree: DRAM energy only (its compute is
// not a unit of the paper's and is not priced).
cost::DramEnergy traversal_dram_energy(const vp::TraversalReport& t, const hw::HwConfig& cfg);
void print_traversal_cost(std::ostream& out, const vp::TraversalReport& t, const hw::HwConfig& cfg);
nlohmann::json traversal_cost_json(const vp::TraversalReport& t, const hw::HwConfig& cfg);

}  // namespace bvh::report
