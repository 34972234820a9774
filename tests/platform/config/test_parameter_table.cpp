// Issue 23 item 2: models/parameters/parameters.def is the one description of the
// configuration's keys. Every key has a kind, a source and (if numeric) a
// range with its reason; the reader and the models' own checks refuse a value
// just outside each bound in the same words, with the table's range.
#include "config/run_config.h"
#include "cost/area_model.h"
#include "parameters/parameter_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

using namespace bvh;
using nlohmann::json;

namespace {

// Each numeric key's member, from the same .def the reader is made from.
struct Member {
    std::string_view path;
    bool model;  // held by a model's struct (BUILD, SUBTREE, UPPER, DRAM, DDR), not by RUN
    void (*set)(config::RunConfig&, double);
};
#define BVH_PARAM_BUILD(path, option, type, member, ...) BVH_MEMBER_##type(path, hw.subtree.build.member, true)
#define BVH_PARAM_SUBTREE(path, option, type, member, ...) BVH_MEMBER_##type(path, hw.subtree.member, true)
#define BVH_PARAM_UPPER(path, option, type, member, ...) BVH_MEMBER_##type(path, hw.member, true)
#define BVH_PARAM_DRAM(path, option, type, member, ...) BVH_MEMBER_##type(path, hw.dram.member, true)
#define BVH_PARAM_DDR(path, option, type, member, ...) BVH_MEMBER_##type(path, hw.dram.ddr.member, true)
#define BVH_PARAM_RUN(path, option, type, member, ...) BVH_MEMBER_##type(path, member, false)
#define BVH_MEMBER(path, member, T, model) {path, model, [](config::RunConfig& c, double v) { c.member = T(v); }},
#define BVH_MEMBER_U(path, member, model) BVH_MEMBER(path, member, unsigned, model)
#define BVH_MEMBER_U64(path, member, model) BVH_MEMBER(path, member, uint64_t, model)
#define BVH_MEMBER_D(path, member, model) BVH_MEMBER(path, member, double, model)
#define BVH_MEMBER_F(path, member, model) BVH_MEMBER(path, member, float, model)
#define BVH_MEMBER_X(path, member, model)
const Member kMembers[] = {
#include "parameters/parameters.def"
};
#undef BVH_MEMBER
#undef BVH_MEMBER_U
#undef BVH_MEMBER_U64
#undef BVH_MEMBER_D
#undef BVH_MEMBER_F
#undef BVH_MEMBER_X

// A value just outside the bound, or nothing when the member's type cannot hold one.
std::optional<double> outside(const config::Parameter& p, bool low) {
    const double b = low ? p.lo : p.hi;
    if (p.type == config::Type::whole || p.type == config::Type::whole64) {
        const double v = low ? b - 1 : b + 1;
        if (v < 0 || (p.type == config::Type::whole && v > 4294967295.0)) return std::nullopt;
        return v;
    }
    const double step = std::max(std::abs(b), 1e-6) * 1e-3;
    return low ? b - step : b + step;
}

void flatten(const json& j, const std::string& prefix, std::set<std::string>& out) {
    for (const auto& [k, v] : j.items()) {
        const std::string key = prefix.empty() ? k : prefix + "." + k;
        if (v.is_object())
            flatten(v, key, out);
        else
            out.insert(key);
    }
}

json nest(std::string_view path, const json& v) {
    const std::string p(path);
    std::string pointer = "/" + p;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    json j = json::object();
    j[json::json_pointer(pointer)] = v;
    return j;
}

}  // namespace

TEST(ParameterTable, EveryKeyHasAKindASourceAndARangeWithItsReason) {
    std::set<std::string> keys, options;
    for (const config::Parameter& p : config::kParameters) {
        const std::string key(p.path);
        EXPECT_TRUE(keys.insert(key).second) << key << " twice";
        EXPECT_STRNE(p.source, "") << key << ": no source";
        EXPECT_STRNE(p.why, "") << key << ": no reason for its range";
        EXPECT_STRNE(config::to_string(p.kind), "?") << key;
        if (p.option) {
            EXPECT_TRUE(options.insert(p.option).second) << p.option << " sets two keys";
        }
        if (p.ranged()) {
            EXPECT_LE(p.lo, p.hi) << key;
        }
        // A stated kind names where the number comes from: a section, a standard, a file or a script.
        if (p.kind == config::Kind::paper) {
            EXPECT_NE(std::string(p.source).find("§"), std::string::npos) << key;
        }
        if (p.kind == config::Kind::standard) {
            EXPECT_NE(std::string(p.source).find("JESD79-3F"), std::string::npos);
        }
        if (p.kind == config::Kind::fitted) {
            EXPECT_NE(std::string(p.source).find("--fit"), std::string::npos) << key;
        }
    }
    // The table's keys are --print-config's, no more and no fewer.
    std::set<std::string> printed;
    flatten(config::to_json(config::RunConfig{}), "", printed);
    EXPECT_EQ(keys, printed);
    // --print-parameters: the same keys in the table's order, each with its kind and source.
    const json rows = config::parameters_json(config::RunConfig{});
    ASSERT_EQ(rows.size(), config::kParameters.size());
    std::size_t i = 0;
    for (const config::Parameter& p : config::kParameters) {
        EXPECT_EQ(rows[i]["key"], std::string(p.path));
        EXPECT_EQ(rows[i]["kind"], config::to_string(p.kind));
        EXPECT_EQ(rows[i]["source"], p.source);
        EXPECT_EQ(rows[i]["range"].is_null(), !p.ranged());
        ++i;
    }
    // Every numeric key has a member (the .def's member column), and only those.
    std::size_t numeric = 0;
    for (const config::Parameter& p : config::kParameters) numeric += p.ranged();
    EXPECT_EQ(std::size(kMembers), numeric);
}

TEST(ParameterTable, ReaderAndModelsRefuseJustOutsideEachBound) {
    std::size_t tried = 0, by_model = 0;
    for (const Member& m : kMembers) {
        const config::Parameter& p = config::parameter(m.path);
        const std::string key(p.path), range = config::range_text(p);
        for (bool low : {true, false}) {
            const auto v = outside(p, low);
            if (!v) continue;
            ++tried;
            // The reader: refused by name, with the table's range (and the option, if any).
            const bool whole = p.type == config::Type::whole || p.type == config::Type::whole64;
            const json value = whole ? json(uint64_t(*v)) : json(*v);
            std::string error;
            try {
                config::from_json(nest(p.path, value));
            } catch (const config::ConfigError& e) {
                error = e.what();
            }
            const std::string head = key + " = " + (whole ? std::to_string(uint64_t(*v)) : std::string());
            EXPECT_EQ(error.rfind(head, 0), 0u) << key << " = " << *v << ": " << error;
            EXPECT_NE(
                error.find(std::string(p.option ? std::string(" (") + p.option + ")" : "") + ": must be in " + range),
                std::string::npos)
                << key << ": " << error;
            // The models' own checks (HwConfig::problems and those it calls), given the
            // same value past the reader: the same key and range, without the option.
            if (!m.model) continue;
            config::RunConfig c;
            m.set(c, *v);
            const auto problems = c.hw.problems(0);
            const bool found = std::any_of(problems.begin(), problems.end(), [&](const std::string& s) {
                return s.rfind(key + " = ", 0) == 0 && s.find(": must be in " + range) != std::string::npos;
            });
            EXPECT_TRUE(found) << key << " = " << *v << ": the model does not refuse it with " << range;
            ++by_model;
        }
    }
    EXPECT_GE(tried, 100u);  // about two per numeric key
    EXPECT_GE(by_model, 80u);
}

TEST(ParameterTable, TheCostModelPricesOnlyWhatTheReaderAccepts) {
    // cost::Instantiation's fields and the keys they come from (harness/cost_counts.cpp).
    const std::pair<const char*, unsigned cost::Instantiation::*> fields[] = {
        {"subtree.partitioning_units", &cost::Instantiation::partitioning_units},
        {"build.bins", &cost::Instantiation::bins},
        {"subtree.threads", &cost::Instantiation::threads},
        {"subtree.buffer_capacity", &cost::Instantiation::buffer_capacity},
        {"upper.subtree_builders", &cost::Instantiation::subtree_builders},
        {"upper.ram_pairs", &cost::Instantiation::ram_pairs},
        {"subtree.stack_depth", &cost::Instantiation::stack_depth},
        {"upper.stack_depth", &cost::Instantiation::upper_stack_depth}};
    EXPECT_TRUE(cost::Instantiation{}.problems().empty());
    for (const auto& [key, field] : fields) {
        const config::Parameter& p = config::parameter(key);
        for (bool low : {true, false}) {
            const auto v = outside(p, low);
            ASSERT_TRUE(v) << key;
            cost::Instantiation in;
            in.*field = unsigned(*v);
            const auto problems = in.problems();
            ASSERT_EQ(problems.size(), 1u) << key;
            EXPECT_EQ(problems[0],
                      std::string(key) + " = " + config::readable(*v) + ": must be in " + config::range_text(p));
            in.*field = unsigned(low ? p.lo : p.hi);  // the bound itself is priced
            EXPECT_TRUE(in.problems().empty()) << key;
        }
    }
}

TEST(ParameterTable, LookupOfAnUnknownKeyIsAProgrammingError) {
    EXPECT_THROW(config::parameter("dram.ddr.nope"), std::logic_error);
    static_assert(config::parameter("dram.ddr.cl").hi == 64, "a lookup is a constant expression");
}
