#include "config/run_config.h"

#include "parameters/parameter_table.h"
#include "scenes/printable_text.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace bvh::config {

namespace {

using nlohmann::json;

// One table of every key: its description (parameters/parameters.def: option,
// range, kind, source), how to write it, how to read it. Reading and writing
// from the same table keeps --print-config and --config in step, and the
// ranges are checked whichever of the two set the value.
struct Field {
    const Parameter* p;  // the key's row of parameters/parameters.def
    std::function<json(const RunConfig&)> get;
    std::function<void(RunConfig&, const json&, const std::string&, const Field&)> set;
};

// A value from the document as a message shows it: a number or a flag as
// written, a string escaped and shortened (scenes::printable), an object or
// an array by its kind and size only, never serialised whole (a value nested
// 100,000 deep overflowed the stack of the serialiser).
std::string shown(const json& v) {
    if (v.is_string()) return "\"" + scenes::printable(v.get_ref<const std::string&>()) + "\"";
    if (v.is_object()) return "an object of " + std::to_string(v.size()) + " keys";
    if (v.is_array()) return "an array of " + std::to_string(v.size()) + " values";
    return v.dump();
}

// A key path from the document, escaped and shortened as scene names are.
std::string key_text(const std::string& path) { return scenes::printable(path); }

std::string named(const std::string& key, const Field& f) {
    return f.p->option ? key_text(key) + " (" + f.p->option + ")" : key_text(key);
}

std::string range_text(const Field& f) { return config::range_text(*f.p); }

unsigned as_unsigned(const json& v, const std::string& key, const Field& f) {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 0xffffffffLL)
        throw ConfigError(named(key, f) + ": expected a whole number in " + range_text(f) + ", got " + shown(v));
    return v.get<unsigned>();
}
uint64_t as_u64(const json& v, const std::string& key, const Field& f) {
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
        throw ConfigError(named(key, f) + ": expected a whole number" +
                          (f.p->ranged() ? " in " + range_text(f) : std::string(" >= 0")) + ", got " + shown(v));
    return v.get<uint64_t>();
}
double as_double(const json& v, const std::string& key, const Field& f) {
    if (!v.is_number())
        throw ConfigError(named(key, f) + ": expected a number in " + range_text(f) + ", got " + shown(v));
    return v.get<double>();
}
float as_float(const json& v, const std::string& key, const Field& f) { return float(as_double(v, key, f)); }
bool as_bool(const json& v, const std::string& key, const Field& f) {
    if (!v.is_boolean()) throw ConfigError(named(key, f) + ": expected true or false, got " + shown(v));
    return v.get<bool>();
}
std::string as_choice(const json& v, const std::string& key, const Field& f,
                      std::initializer_list<const char*> allowed) {
    std::string list;
    for (const char* a : allowed) {
        if (v.is_string() && v.get<std::string>() == a) return a;
        list += std::string(list.empty() ? "" : ", ") + a;
    }
    throw ConfigError(named(key, f) + ": expected one of " + list + ", got " + shown(v));
}

using Get = std::function<json(const RunConfig&)>;
using Set = std::function<void(RunConfig&, const json&, const std::string&, const Field&)>;

// The keys of type X in parameters/parameters.def: choices, flags and the seed,
// read and written by hand.
const std::map<std::string, std::pair<Get, Set>>& text_fields() {
    static const std::map<std::string, std::pair<Get, Set>> f = {
        {"builder",
         {[](const RunConfig& c) { return json(c.builder); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.builder = as_choice(v, k, fd, {"reference", "sweep", "subtree", "hw"});
          }}},
        {"fidelity",
         {[](const RunConfig& c) { return json(c.fidelity); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.fidelity = as_choice(v, k, fd, {"detailed", "transaction", "both", "estimate", "estimate+detailed"});
          }}},
        {"subtree.spawn_policy",
         {[](const RunConfig& c) { return json(hw::to_string(c.hw.subtree.spawn_policy)); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.hw.subtree.spawn_policy = as_choice(v, k, fd, {"until_t", "refill"}) == "refill"
                                              ? hw::SpawnPolicy::refill
                                              : hw::SpawnPolicy::until_t;
          }}},
        {"upper.pair_split",
         {[](const RunConfig& c) { return json(mem::to_string(c.hw.pair_split)); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.hw.pair_split = as_choice(v, k, fd, {"interleaved", "contiguous"}) == "contiguous"
                                    ? mem::PairSplit::contiguous
                                    : mem::PairSplit::interleaved;
          }}},
        {"dram.model",
         {[](const RunConfig& c) { return json(mem::to_string(c.hw.dram.model)); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.hw.dram.model = as_choice(v, k, fd, {"ddr", "simple"}) == std::string("simple") ? mem::DramModel::simple
                                                                                                : mem::DramModel::ddr;
          }}},
        {"platform.cpu",
         {[](const RunConfig& c) { return json(c.cpu); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.cpu = as_choice(v, k, fd, {"none", "riscv"});
          }}},
        {"traversal.enabled",
         {[](const RunConfig& c) { return json(c.traversal_enabled); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.traversal_enabled = as_bool(v, k, fd);
          }}},
        {"traversal.seed",
         {[](const RunConfig& c) { return json(c.traversal.seed); },
          [](RunConfig& c, const json& v, const std::string& k, const Field& fd) {
              c.traversal.seed = as_u64(v, k, fd);
          }}},
    };
    return f;
}

// The numeric keys: made from parameters/parameters.def, so that a new one is one
// line there (and its member with the default and its reason).
#define BVH_PARAM_BUILD(path, option, type, member, ...) BVH_FIELD_##type(path, hw.subtree.build.member)
#define BVH_PARAM_SUBTREE(path, option, type, member, ...) BVH_FIELD_##type(path, hw.subtree.member)
#define BVH_PARAM_UPPER(path, option, type, member, ...) BVH_FIELD_##type(path, hw.member)
#define BVH_PARAM_DRAM(path, option, type, member, ...) BVH_FIELD_##type(path, hw.dram.member)
#define BVH_PARAM_DDR(path, option, type, member, ...) BVH_FIELD_##type(path, hw.dram.ddr.member)
#define BVH_PARAM_RUN(path, option, type, member, ...) BVH_FIELD_##type(path, member)
#define BVH_FIELD(path, member, read)                                      \
    {path,                                                                 \
     {&parameter(path), [](const RunConfig& c) { return json(c.member); }, \
      [](RunConfig& c, const json& v, const std::string& k, const Field& f) { c.member = read(v, k, f); }}},
#define BVH_FIELD_U(path, member) BVH_FIELD(path, member, as_unsigned)
#define BVH_FIELD_U64(path, member) BVH_FIELD(path, member, as_u64)
#define BVH_FIELD_D(path, member) BVH_FIELD(path, member, as_double)
#define BVH_FIELD_F(path, member) BVH_FIELD(path, member, as_float)
#define BVH_FIELD_X(path, member)

const std::map<std::string, Field>& fields() {
    static const std::map<std::string, Field> f = [] {
        std::map<std::string, Field> m = {
#include "parameters/parameters.def"
        };
        for (const auto& [path, getset] : text_fields())
            m.insert_or_assign(path, Field{&parameter(path), getset.first, getset.second});
        for (const Parameter& p : kParameters)
            if (!m.count(std::string(p.path)))
                throw std::logic_error("parameters/parameters.def: " + std::string(p.path) + " has no field");
        return m;
    }();
    return f;
}

#undef BVH_FIELD
#undef BVH_FIELD_U
#undef BVH_FIELD_U64
#undef BVH_FIELD_D
#undef BVH_FIELD_F
#undef BVH_FIELD_X

// "upper" for "upper.ram_pairs": the groups a document may hold as objects.
bool is_group(const std::string& path) {
    for (const auto& [key, f] : fields())
        if (key.size() > path.size() && key.compare(0, path.size(), path) == 0 && key[path.size()] == '.') return true;
    return false;
}

void read(const json& j, const std::string& prefix, RunConfig& c) {
    if (!j.is_object())
        throw ConfigError((prefix.empty() ? std::string("the document") : key_text(prefix)) +
                          ": expected an object of keys, got " + shown(j));
    for (const auto& [key, value] : j.items()) {
        const std::string path = prefix.empty() ? key : prefix + "." + key;
        auto it = fields().find(path);
        if (it == fields().end()) {
            if (is_group(path)) {
                read(value, path, c);  // refuses a value that is not an object, by name
                continue;
            }
            throw ConfigError(key_text(path) + ": unknown key");
        }
        it->second.set(c, value, path, it->second);
    }
}

}  // namespace

std::vector<std::string> RunConfig::problems() const {
    std::vector<std::string> out;
    for (const auto& [key, f] : fields()) {
        if (!f.p->ranged()) continue;
        const json value = f.get(*this);
        const double v = value.get<double>();
        // A float is shown as written (NaN as nan, not JSON's null); a whole number exactly.
        const std::string text = value.is_number_float() ? readable(v) : value.dump();
        if (out_of_range(key, v))
            out.push_back(key + " = " + text + (f.p->option ? std::string(" (") + f.p->option + ")" : "") +
                          ": must be in " + range_text(f));
    }
    if (!out.empty()) return out;
    // Ranges that depend on another key.
    const hw::SubtreeConfig& s = hw.subtree;
    if (s.build.max_leaf > s.buffer_capacity)
        out.push_back("build.max_leaf = " + std::to_string(s.build.max_leaf) +
                      " (--max-leaf): must be at most subtree.buffer_capacity (--buffer-capacity), " +
                      std::to_string(s.buffer_capacity) + ": a leaf lives in one primitive buffer");
    if (hw.handoff_threshold > s.capacity())
        out.push_back("upper.handoff_threshold = " + std::to_string(hw.handoff_threshold) +
                      " (--handoff): must be at most the subtree builders' capacity, " + std::to_string(s.capacity()) +
                      " (subtree.partitioning_units x subtree.buffer_capacity)");
    if (hw.prim_record_bytes > uint64_t(hw.dram.burst_words) * hw.dram.bytes_per_cycle)
        out.push_back("upper.prim_record_bytes = " + std::to_string(hw.prim_record_bytes) +
                      " (--record-bytes): must be at most one DRAM burst, " +
                      std::to_string(uint64_t(hw.dram.burst_words) * hw.dram.bytes_per_cycle) +
                      " bytes (dram.burst_words x dram.bytes_per_cycle)");
    if (hw.tree_channel >= hw.channels())
        out.push_back("upper.tree_channel = " + std::to_string(hw.tree_channel) + ": there are only " +
                      std::to_string(hw.channels()) + " channels (2 x upper.ram_pairs)");
    if (hw.dram.size_bytes * hw.channels() > (uint64_t(1) << 40))
        out.push_back("dram.size_bytes = " + std::to_string(hw.dram.size_bytes) + ": the " +
                      std::to_string(hw.channels()) +
                      " channels would overlap the builder's register block at 2^40; at most " +
                      std::to_string((uint64_t(1) << 40) / hw.channels()) + " with " + std::to_string(hw.ram_pairs) +
                      " RAM pairs");
    if (!out.empty()) return out;
    for (const auto& p : hw.problems(0)) out.push_back(p);
    return out;
}

json to_json(const RunConfig& c) {
    json j = json::object();
    for (const auto& [path, f] : fields()) {
        std::string pointer = "/" + path;
        for (char& ch : pointer)
            if (ch == '.') ch = '/';
        j[json::json_pointer(pointer)] = f.get(c);
    }
    return j;
}

json group_json(const RunConfig& c, const std::string& group, const std::vector<std::string>& keys) {
    const json all = to_json(c);
    if (!all.contains(group) || !all[group].is_object()) throw std::logic_error("no configuration group " + group);
    if (keys.empty()) return all[group];
    json out = json::object();
    for (const std::string& k : keys) {
        if (!all[group].contains(k)) throw std::logic_error("no configuration key " + group + "." + k);
        out[k] = all[group][k];
    }
    return out;
}

json parameters_json(const RunConfig& c) {
    json out = json::array();
    for (const Parameter& p : kParameters) {
        const std::string key(p.path);
        json range = nullptr;
        if (p.ranged())
            range = p.type == Type::real || p.type == Type::single ? json{p.lo, p.hi}
                                                                   : json{uint64_t(p.lo), uint64_t(p.hi)};
        out.push_back({{"key", key},
                       {"value", fields().at(key).get(c)},
                       {"option", p.option ? json(p.option) : json(nullptr)},
                       {"type", to_string(p.type)},
                       {"range", range},
                       {"range_reason", p.why},
                       {"kind", to_string(p.kind)},
                       {"source", p.source}});
    }
    return out;
}

RunConfig from_json(const json& j, RunConfig base) {
    read(j, "", base);
    base.traversal.height = base.traversal.width;  // traversal.camera_rays: a square camera
    const auto problems = base.problems();
    if (!problems.empty()) throw ConfigError(problems.front());
    return base;
}

namespace {

// Parses a configuration's text, refusing a key given twice in one object by
// its path (nlohmann keeps the last silently). The depth is bounded before
// (load), so the parser's stack of open objects stays small.
json parse_config(const std::string& text) {
    struct Open {
        bool object;
        std::string key;  // the current key, in an object
        std::set<std::string> keys;
    };
    std::vector<Open> open;
    auto path_to = [&open](const std::string& key) {
        std::string p;
        for (std::size_t i = 0; i + 1 < open.size(); ++i)
            p += open[i].object ? (p.empty() ? "" : ".") + open[i].key : std::string("[]");
        return p + (p.empty() ? "" : ".") + key;
    };
    return json::parse(text, [&](int, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start: open.push_back({true, {}, {}}); break;
            case json::parse_event_t::array_start: open.push_back({false, {}, {}}); break;
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end: open.pop_back(); break;
            case json::parse_event_t::key: {
                const std::string key = parsed.get<std::string>();
                if (!open.back().keys.insert(key).second)
                    throw ConfigError(
                        key_text(path_to(key)) +
                        ": given twice; each key may appear once (JSON parsers differ in which one wins)");
                open.back().key = key;
                break;
            }
            case json::parse_event_t::value: break;
        }
        return true;
    });
}

const char* file_kind(std::filesystem::file_type t) {
    using T = std::filesystem::file_type;
    switch (t) {
        case T::fifo: return "a FIFO";
        case T::character:
        case T::block: return "a device";
        case T::socket: return "a socket";
        default: return "of an unknown type";
    }
}

}  // namespace

RunConfig load(const std::string& path, RunConfig base) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_type type = fs::status(path, ec).type();
    if (type == fs::file_type::directory) throw ConfigError(path + ": is a directory, not a configuration file");
    if (type == fs::file_type::not_found) throw ConfigError(path + ": cannot open: no such file");
    // A FIFO blocks the read until someone writes it, a device may never end:
    // a configuration is a regular file, as every output is.
    if (type != fs::file_type::regular && type != fs::file_type::none)
        throw ConfigError(path + ": is " + file_kind(type) +
                          ", not a configuration file: configurations are read from regular files only");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw ConfigError(path + ": cannot read");
    const std::string doc = text.str();
    // As scene files: the nesting is bounded before anything parses it (a
    // document 100,000 deep overflowed the stack quoting it in a message).
    if (scenes::json_depth_over(doc.data(), doc.size(), scenes::kMaxJsonDepth))
        throw ConfigError(path + ": JSON nested more than " + std::to_string(scenes::kMaxJsonDepth) +
                          " levels deep (arrays and objects): refused before parsing");
    json j;
    try {
        j = parse_config(doc);
    } catch (const json::parse_error& e) {
        throw ConfigError(path + ": not JSON (" + scenes::printable(e.what()) + ")");
    } catch (const ConfigError& e) {
        throw ConfigError(path + ": " + e.what());
    }
    try {
        return from_json(j, base);
    } catch (const ConfigError& e) {
        throw ConfigError(path + ": " + e.what());
    }
}

}  // namespace bvh::config
