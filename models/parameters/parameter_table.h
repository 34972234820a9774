// The run configuration's keys as data: for each, its range, its kind and its
// source (parameters/parameters.def, the one place a parameter is described).
// Header-only plain C++ on purpose: bvh_core, bvh_cost and bvh_models check
// their values against these bounds without linking anything, and
// platform/config/run_config.cpp builds the reader and --print-config from the
// same .def, so the CLI, the reader and the models refuse the same values.
#pragma once

#include <cmath>
#include <cstdint>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bvh::config {

// Where a default comes from (the comment next to it in the model's header says why).
enum class Kind {
    paper,       // stated by the paper (the section is the source)
    standard,    // a named standard or data sheet (JESD79-3F DDR3-1066F at tCK 2 ns)
    fitted,      // fitted by scripts/calibrate.py --fit on the Dragon and the cloth only
    assumption,  // ours: the paper gives no value; the reason is next to the default
    simulation,  // an accuracy knob of the simulation, not hardware (a TLM quantum)
    knob,        // a choice of the run, not of the model: what runs, what is written, input guards
};
constexpr const char* to_string(Kind k) {
    switch (k) {
        case Kind::paper: return "paper";
        case Kind::standard: return "standard";
        case Kind::fitted: return "fitted";
        case Kind::assumption: return "assumption";
        case Kind::simulation: return "simulation";
        case Kind::knob: return "knob";
    }
    return "?";
}

// How a value is held: whole numbers, a double, a float (its range checked in
// float), or text (a choice, a flag, the seed: no numeric range).
enum class Type { whole, whole64, real, single, text };
constexpr const char* to_string(Type t) {
    switch (t) {
        case Type::whole: return "whole";
        case Type::whole64: return "whole64";
        case Type::real: return "real";
        case Type::single: return "single";
        case Type::text: return "text";
    }
    return "?";
}

struct Parameter {
    std::string_view path;  // "dram.ddr.cl"
    const char* option;     // the command-line option, or nullptr
    Type type;
    double lo, hi;  // inclusive; meaningless for Type::text
    Kind kind;
    const char* source;  // a section of the paper, the standard, the script that fitted it
    const char* why;     // the reason for the range
    constexpr bool ranged() const { return type != Type::text; }
};

// Bounds shared by several keys, and their reasons. Where the paper or the
// model fixes a range it is used; every other bound keeps a run within this
// kind of machine (a few GiB of host memory, hours rather than days).
namespace bounds {
// The model's unit arrays: P, T, R (SubtreeConfig::kMaxUnits).
inline constexpr double kMaxUnits = 16;
// Host memory of the subtree builders: each holds 2 x P buffers of
// buffer_capacity primitives (about 32 bytes each on the host), so 65536 (32x
// the paper's 2048) keeps the largest instantiation, P 16 x S 16, near 1 GiB.
inline constexpr double kMaxBufferCapacity = 65536;
inline constexpr const char* kBufferCapacityWhy =
    "2 x P buffers per builder in host memory: P 16 x S 16 stays near 1 GiB";
// Latencies and delays in cycles: 1024 is far beyond any pipeline or DRAM the
// paper's figures allow (its binning + SAH latency is about 40 cycles, §3.2.3).
inline constexpr double kMaxLatency = 1024;
inline constexpr const char* kLatencyWhy = "cycles: far beyond the paper's ~40-cycle split latency (§3.2.3)";
// CAS latencies: JESD79-3F's slowest DDR3 bins have CL and CWL below 16.
inline constexpr const char* kCasWhy = "cycles: DDR3's CL and CWL stay below 16 (JESD79-3F); 64 is far beyond";
inline constexpr const char* kRowWhy = "cycles: DDR3's tRCD and tRP stay below 20 (JESD79-3F); 256 is far beyond";
// Clock periods: SystemC's time resolution is 1 ps, so under 10 ps a period
// rounds by more than 10 % (and under 1 ps it is zero); 1 us is a 1 MHz clock.
inline constexpr double kMinPeriodNs = 0.01, kMaxPeriodNs = 1000.0;
inline constexpr const char* kPeriodWhy = "SystemC's 1 ps resolution: under 10 ps a period rounds by over 10 %";
// The channels are mapped one after another from address 0 and the builder's
// register block at 2^40 (vp/host_stub.h MemoryMap): at most 2^40 / 8 channels.
inline constexpr double kMaxChannelBytes = double(uint64_t(1) << 37);
// A tree of at most 2^24 primitives (the side band's IDs) is at most that deep.
inline constexpr double kMaxStackDepth = double(1u << 24);
inline constexpr const char* kStackWhy = "a tree of at most 2^24 primitives (the side band's IDs) is at most that deep";
// 0 would mean no temporal decoupling at all: refused rather than given a
// meaning the units were not written for. 2^20 cycles is 2 ms at 500 MHz.
inline constexpr double kMaxQuantum = double(1u << 20);
inline constexpr const char* kQuantumWhy = "0 (no decoupling) is refused, not given a meaning; 2^20 is 2 ms";
// The traversal stub generates its rays as it goes, so the bound is time: about
// 4M rays of each kind take hours of simulation on a large scene.
inline constexpr double kMaxCameraSide = 2048, kMaxRandomRays = double(1u << 22);
inline constexpr const char* kRaysWhy = "rays are made as they are traced: the bound is time";
inline constexpr double kMaxU32 = 4294967295.0;
inline constexpr double kMaxPrimIds = double((uint64_t(1) << 31) - 1);
}  // namespace bounds

namespace detail {
using namespace bounds;
inline constexpr Parameter kTable[] = {
#define BVH_PARAM(path, option, type, member, lo, hi, kind, source, why) \
    {path, option, BVH_PARAM_TYPE_##type, double(lo), double(hi), Kind::kind, source, why},
#define BVH_PARAM_BUILD BVH_PARAM
#define BVH_PARAM_SUBTREE BVH_PARAM
#define BVH_PARAM_UPPER BVH_PARAM
#define BVH_PARAM_DRAM BVH_PARAM
#define BVH_PARAM_DDR BVH_PARAM
#define BVH_PARAM_RUN BVH_PARAM
#define BVH_PARAM_TYPE_U Type::whole
#define BVH_PARAM_TYPE_U64 Type::whole64
#define BVH_PARAM_TYPE_D Type::real
#define BVH_PARAM_TYPE_F Type::single
#define BVH_PARAM_TYPE_X Type::text
#include "parameters/parameters.def"
#undef BVH_PARAM
#undef BVH_PARAM_TYPE_U
#undef BVH_PARAM_TYPE_U64
#undef BVH_PARAM_TYPE_D
#undef BVH_PARAM_TYPE_F
#undef BVH_PARAM_TYPE_X
};
}  // namespace detail

// Every key, in the .def's order.
struct Parameters {
    constexpr const Parameter* begin() const { return std::begin(detail::kTable); }
    constexpr const Parameter* end() const { return std::end(detail::kTable); }
    constexpr std::size_t size() const { return std::size(detail::kTable); }
};
inline constexpr Parameters kParameters{};

// The key's description; a key not in the table is a programming error (in a
// constant expression, a compile error).
constexpr const Parameter& parameter(std::string_view path) {
    for (const Parameter& p : kParameters)
        if (p.path == path) return p;
    throw std::logic_error("parameters/parameters.def: no key " + std::string(path));
}

// A bound as a person writes it: whole numbers without exponent, others short.
inline std::string readable(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
    std::ostringstream s;
    s << v;
    return s.str();
}
// "[1, 64]": the one text every refusal of a range quotes.
inline std::string range_text(const Parameter& p) { return "[" + readable(p.lo) + ", " + readable(p.hi) + "]"; }

// The refusal of `value` for `path` ("dram.ddr.cl = 65: must be in [1, 64]"),
// or nothing when it is in range (NaN is out of every range). A float key
// compares in float, so that a bound itself (1e30, 1.00000002e30 in float) is
// accepted. The models name the key; the reader adds the option.
inline std::optional<std::string> out_of_range(std::string_view path, double value) {
    const Parameter& p = parameter(path);
    const bool single = p.type == Type::single;
    const double lo = single ? double(float(p.lo)) : p.lo, hi = single ? double(float(p.hi)) : p.hi;
    if (value >= lo && value <= hi) return std::nullopt;
    return std::string(path) + " = " + readable(value) + ": must be in " + range_text(p);
}
// Appends out_of_range's refusal, if any, to `out` (a problems() list).
template <class List>
void check_range(List& out, std::string_view path, double value) {
    if (auto e = out_of_range(path, value)) out.push_back(*e);
}

}  // namespace bvh::config

// A model's problems() checks every key it owns: it defines its owner's
// BVH_PARAM_<OWNER> as BVH_CHECK_RANGE(its list, what holds the member) and
// includes parameters/parameters.def, so a key added there is checked with no
// other line. A text key (a choice) has no range.
#define BVH_CHECK_RANGE_U(out, path, value) ::bvh::config::check_range(out, path, double(value));
#define BVH_CHECK_RANGE_U64 BVH_CHECK_RANGE_U
#define BVH_CHECK_RANGE_D BVH_CHECK_RANGE_U
#define BVH_CHECK_RANGE_F BVH_CHECK_RANGE_U
#define BVH_CHECK_RANGE_X(out, path, value)

namespace bvh::config {}  // namespace bvh::config
