// Everything a bvhsim run is configured by, as one JSON document: the shipped
// default (platform/configs/standard.json) is the paper's standard
// instantiation; --config FILE reads one, command-line options override it,
// --print-config shows the result. Keys are documented in the README.
#pragma once

#include "params/hw_config.h"
#include "scenes/gltf_loader.h"
#include "traversal/traversal_config.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace bvh::config {

struct RunConfig {
    std::string builder = "hw";     // reference | sweep | subtree | hw
    std::string fidelity = "both";  // detailed | transaction | both
    hw::HwConfig hw;                // hw.subtree.build: bins, leaf size, K_T, K_I
    vp::TraversalConfig traversal;  // height follows width (a square camera)
    bool traversal_enabled = true;
    std::string cpu = "none";  // platform.cpu: none (the host stub) | riscv (cpu_platform.h)
    uint64_t trace_window_cycles = 1000;
    uint64_t max_triangles = scenes::kDefaultMaxTriangles;  // a glTF file expanding to more is refused (gltf_loader.h)
    // The technology node the cost model prices at (cost/tech_scaling.h says
    // the rule and what does not scale): the paper's 65 nm by default.
    double tech_nm = 65.0;

    // Every problem, each naming its key and its command-line option (the
    // ranges are documented in run_config.cpp and the README); empty when the
    // configuration is usable.
    std::vector<std::string> problems() const;
};

// A configuration document that cannot be used; what() names the key.
class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

nlohmann::json to_json(const RunConfig& c);
// One group of to_json's document ("upper", "dram", "subtree", "build"), from
// the same field table, so a report's configuration block writes the keys and
// values --print-config does. `keys` picks some of the group's keys (all of
// them when empty); a key not in the group is a programming error
// (std::logic_error).
nlohmann::json group_json(const RunConfig& c, const std::string& group, const std::vector<std::string>& keys = {});
// Reads the keys present in `j` over `base`. Unknown keys, wrong types and
// out-of-range values throw ConfigError naming the key (e.g. "upper.ram_pairs").
RunConfig from_json(const nlohmann::json& j, RunConfig base = {});
// Reads a file; errors name the file as well.
RunConfig load(const std::string& path, RunConfig base = {});
// Every key of parameters/parameters.def in its order, as an array of objects:
// key, value (c's, as to_json gives it), option (or null), type (whole: 32
// bits, whole64, real, single: a float, text), range ([lo, hi], or
// null for a choice or a flag), range_reason, kind, source. What
// bvhsim --print-parameters prints and scripts/calibrate.py reads.
nlohmann::json parameters_json(const RunConfig& c);

}  // namespace bvh::config
