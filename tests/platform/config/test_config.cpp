#include "config/run_config.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace bvh;
using nlohmann::json;

namespace {
std::string error_of(const json& j) {
    try {
        config::from_json(j);
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(Config, EveryKeyRoundTrips) {
    const json a = config::to_json(config::RunConfig{});
    EXPECT_EQ(config::to_json(config::from_json(a)), a);
    // Change every numeric leaf and read it back: each key really reaches a field.
    json changed = a;
    std::size_t leaves = 0;
    for (auto& [section, body] : changed.items()) {
        if (!body.is_object()) continue;
        for (auto& [key, v] : body.items()) {
            if (v.is_number_unsigned())
                v = v.get<uint64_t>() + 1, ++leaves;
            else if (v.is_number_float())
                v = v.get<double>() * 1.5, ++leaves;
            else if (v.is_boolean())
                v = !v.get<bool>(), ++leaves;
        }
    }
    changed["upper"]["tree_channel"] = 2;        // must stay below the channel count
    changed["dram"]["bytes_per_cycle"] = 26;     // the DDR model needs an even width (two transfers per cycle)
    changed["upper"]["prim_record_bytes"] = 28;  // 24 (ID in the side band) or at least 28
    EXPECT_GE(leaves, 30u);
    EXPECT_EQ(config::to_json(config::from_json(changed)), changed);
}

TEST(Config, ShippedStandardFileIsTheDefault) {
    std::ifstream in(BVHSIM_SOURCE_DIR "/platform/configs/standard.json");
    ASSERT_TRUE(in) << "platform/configs/standard.json missing";
    EXPECT_EQ(json::parse(in), config::to_json(config::RunConfig{}));
}

TEST(Config, DramModelAndDdrTimingKeys) {
    EXPECT_NE(error_of({{"dram", {{"model", "rambus"}}}}).find("dram.model: expected one of ddr, simple"),
              std::string::npos);
    EXPECT_NE(error_of({{"dram", {{"ddr", {{"tras", 3}}}}}}).find("dram.ddr.tras = 3: must be >= dram.ddr.trcd"),
              std::string::npos);
    EXPECT_NE(error_of({{"dram", {{"ddr", {{"cl", "7"}}}}}}).find("dram.ddr.cl"), std::string::npos);
    const json j = {{"dram", {{"model", "simple"}, {"ddr", {{"queue_depth", 4}, {"trfc", 128}}}}}};
    const config::RunConfig c = config::from_json(j);
    EXPECT_EQ(c.hw.dram.model, mem::DramModel::simple);
    EXPECT_EQ(c.hw.dram.ddr.queue_depth, 4u);
    EXPECT_EQ(c.hw.dram.ddr.trfc, 128u);
    const json back = config::to_json(c);
    EXPECT_EQ(back["dram"]["model"], "simple");
    EXPECT_EQ(back["dram"]["ddr"]["queue_depth"], 4);
    EXPECT_EQ(config::to_json(config::RunConfig{})["dram"]["model"], "ddr");
    // Every DDR key reaches its field: change each (keeping the timing consistent) and read it back.
    json all = config::to_json(config::RunConfig{});
    std::size_t keys = 0;
    for (auto& [key, v] : all["dram"]["ddr"].items()) v = v.get<unsigned>() + 1, ++keys;
    all["dram"]["ddr"]["burst_length"] = 4;
    all["dram"]["ddr"]["columns"] = 2048;
    all["dram"]["ddr"]["trc"] = all["dram"]["ddr"]["tras"].get<unsigned>() + all["dram"]["ddr"]["trp"].get<unsigned>();
    EXPECT_EQ(keys, 19u);
    EXPECT_EQ(config::to_json(config::from_json(all)), all);
}

TEST(Config, UnknownKeysAreRefusedByName) {
    EXPECT_EQ(error_of({{"upper", {{"ram_pairz", 2}}}}), "upper.ram_pairz: unknown key");
    EXPECT_EQ(error_of({{"colour", "red"}}), "colour: unknown key");
}

TEST(Config, WrongTypesAndRangesNameTheKey) {
    EXPECT_NE(error_of({{"upper", {{"ram_pairs", -1}}}}).find("upper.ram_pairs"), std::string::npos);
    EXPECT_NE(error_of({{"upper", {{"ram_pairs", "two"}}}}).find("upper.ram_pairs"), std::string::npos);
    EXPECT_NE(error_of({{"build", {{"bins", 1.5}}}}).find("build.bins"), std::string::npos);
    EXPECT_NE(error_of({{"builder", "magic"}}).find("builder (--builder): expected one of"), std::string::npos);
    EXPECT_NE(error_of({{"upper", {{"ram_pairs", 17}}}}).find("upper.ram_pairs = 17"), std::string::npos);
    EXPECT_NE(error_of({{"build", {{"bins", 65}}}}).find("build.bins = 65"), std::string::npos);
    EXPECT_NE(error_of({{"traversal", {{"enabled", 1}}}}).find("traversal.enabled"), std::string::npos);
    EXPECT_NE(error_of(json::array()).find("expected an object"), std::string::npos);
}

TEST(Config, MessagesNameTheKeyTheOptionAndTheRealRange) {
    EXPECT_EQ(error_of({{"upper", {{"ram_pairs", "2"}}}}),
              "upper.ram_pairs (--pairs): expected a whole number in [1, 16], got \"2\"");
    EXPECT_EQ(error_of({{"upper", {{"ram_pairs", 17}}}}), "upper.ram_pairs = 17 (--pairs): must be in [1, 16]");
    EXPECT_EQ(error_of({{"traversal", {{"check_every", 0}}}}),
              "traversal.check_every = 0 (--check-every): must be in [1, 4294967295]");
    EXPECT_EQ(error_of({{"trace", {{"window_cycles", 0}}}}),
              "trace.window_cycles = 0 (--trace-window): must be in [1, 4294967295]");
    EXPECT_EQ(error_of({{"subtree", {{"clock_period_ns", 1e-4}}}}),
              "subtree.clock_period_ns = 0.0001 (--clock-ns): must be in [0.01, 1000]");
    // A group given as another type is a wrong type, not an unknown key.
    EXPECT_EQ(error_of({{"upper", 3}}), "upper: expected an object of keys, got 3");
    // The key that is too large is blamed, not the one it is compared with.
    EXPECT_EQ(error_of({{"build", {{"max_leaf", 4000}}}}),
              "build.max_leaf = 4000 (--max-leaf): must be at most subtree.buffer_capacity (--buffer-capacity), 2048: "
              "a leaf lives in one primitive buffer");
    EXPECT_EQ(error_of({{"upper", {{"quantum_cycles", 0}}}}), "upper.quantum_cycles = 0: must be in [1, 1048576]");
}

// Every numeric key has a bound: a value far above it is refused, naming the key.
TEST(Config, EveryNumericKeyIsBounded) {
    const json standard = config::to_json(config::RunConfig{});
    std::size_t checked = 0;
    const json flat = standard.flatten();
    for (const auto& [pointer, v] : flat.items()) {
        if (!v.is_number() || pointer == "/traversal/seed") continue;  // any 64-bit seed is fine
        std::string key = pointer.substr(1);
        for (char& ch : key)
            if (ch == '/') ch = '.';
        // Every N-th ray and the window size nothing: any 32-bit value is in range.
        if (key == "traversal.check_every" || key == "trace.window_cycles") continue;
        json j = standard;
        j[json::json_pointer(pointer)] = v.is_number_float()        ? json(1e31)
                                         : key == "dram.size_bytes" ? json(uint64_t(1) << 40)
                                                                    : json(4294967295u);
        const std::string e = error_of(j);
        EXPECT_EQ(e.rfind(key, 0), 0u) << key << ": " << e;
        ++checked;
    }
    EXPECT_GE(checked, 29u);
}

TEST(Config, ChannelsMayNotReachTheRegisterBlock) {
    const std::string e = error_of({{"upper", {{"ram_pairs", 8}}}, {"dram", {{"size_bytes", uint64_t(1) << 37}}}});
    EXPECT_NE(e.find("dram.size_bytes = 137438953472: the 16 channels would overlap the builder's register block"),
              std::string::npos)
        << e;
    EXPECT_EQ(error_of({{"upper", {{"ram_pairs", 8}}}, {"dram", {{"size_bytes", uint64_t(1) << 36}}}}), "");
}

TEST(Config, ADirectoryIsRefusedByName) {
    try {
        config::load("/tmp");
        FAIL();
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(std::string(e.what()), "/tmp: is a directory, not a configuration file");
    }
}

TEST(Config, FileErrorsNameTheFile) {
    try {
        config::load("/nonexistent/bvhsim.json");
        FAIL();
    } catch (const config::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/bvhsim.json"), std::string::npos);
    }
}
