#include "process/level_codec.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace bvh::process {

namespace {

// Every member of a HwReport, from the one list that declares them
// (results/hw_report_stats.def), used both ways: a member added there is sent
// without a change here. The config is plain numbers, sent as bytes (the
// builder may change it: it elaborates fewer subtree builders than asked for a
// small scene).
static_assert(std::is_trivially_copyable_v<hw::HwConfig>, "HwConfig is sent as bytes");

// The report's members as the list declares them, nothing else: a member
// written into HwReport by hand (not in the list) makes the two sizes differ.
namespace listed {
using namespace hw;
struct Report {
#define BVH_FIELD(type, name, init) type name init;
#define BVH_STAT(type, name, path, unit, kind, summary, word, from, description) type name{};
#include "results/hw_report_stats.def"
#undef BVH_FIELD
#undef BVH_STAT
};
}  // namespace listed
static_assert(sizeof(listed::Report) == sizeof(hw::HwReport),
              "HwReport has a member results/hw_report_stats.def does not declare: declare it there");

template <class Io, class Report>
void report_fields(Io& io, Report& r) {
#define BVH_FIELD(type, name, init) io(r.name);
#define BVH_STAT(type, name, path, unit, kind, summary, word, from, description) io(r.name);
#include "results/hw_report_stats.def"
#undef BVH_FIELD
#undef BVH_STAT
}

// The structs inside a report that are not plain bytes (they hold strings or
// vectors), each member by a structured binding: a member added to one of them
// fails to compile here until it is named.
template <class Io, class T>
void struct_fields(Io& io, T& v) {
    using U = std::remove_const_t<T>;
    if constexpr (std::is_same_v<U, hw::InitiatorTraffic>) {
        auto& [name, bytes_read, bytes_written] = v;
        io(name), io(bytes_read), io(bytes_written);
    } else if constexpr (std::is_same_v<U, hw::Limiter>) {
        auto& [name, cycles, share] = v;
        io(name), io(cycles), io(share);
    } else if constexpr (std::is_same_v<U, hw::UnitActivity>) {
        auto& [unit, instances, busy_cycles, activity] = v;
        io(unit), io(instances), io(busy_cycles), io(activity);
    } else if constexpr (std::is_same_v<U, cost::ActivityCounts>) {
        auto& [pu_prims, pu_partitioned, pu_jobs, binning_prims, sah_prims, sah_evaluations, buffer_reads,
               buffer_writes, upper_pu_prims, upper_pu_jobs, upper_binning_prims, upper_sah_prims,
               upper_sah_evaluations, dram, cycles, clock_period_ns, primitives] = v;
        io(pu_prims), io(pu_partitioned), io(pu_jobs), io(binning_prims), io(sah_prims), io(sah_evaluations);
        io(buffer_reads), io(buffer_writes), io(upper_pu_prims), io(upper_pu_jobs), io(upper_binning_prims);
        io(upper_sah_prims), io(upper_sah_evaluations), io(dram), io(cycles), io(clock_period_ns), io(primitives);
    } else {
        static_assert(std::is_trivially_copyable_v<T>, "a struct with strings needs its fields listed");
    }
}

template <class T>
constexpr bool is_plain() {
    using U = std::remove_const_t<T>;
    return std::is_trivially_copyable_v<U> && !std::is_same_v<U, hw::InitiatorTraffic> &&
           !std::is_same_v<U, hw::Limiter> && !std::is_same_v<U, hw::UnitActivity> &&
           !std::is_same_v<U, cost::ActivityCounts>;
}

class Writer {
public:
    std::string bytes;
    template <class T>
    void operator()(const T& v) {
        if constexpr (is_plain<T>()) {
            bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
        } else {
            struct_fields(*this, v);
        }
    }
    void operator()(const std::string& s) {
        (*this)(uint64_t(s.size()));
        bytes.append(s);
    }
    template <class T>
    void operator()(const std::vector<T>& v) {
        (*this)(uint64_t(v.size()));
        if constexpr (is_plain<T>()) {
            bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
        } else {
            for (const T& e : v) (*this)(e);
        }
    }
};

class Reader {
public:
    explicit Reader(const std::string& bytes) : m_bytes(bytes) {}
    template <class T>
    void operator()(T& v) {
        if constexpr (is_plain<T>()) {
            take(&v, sizeof v);
        } else {
            struct_fields(*this, v);
        }
    }
    void operator()(std::string& s) {
        s.resize(size_of(1));
        take(s.data(), s.size());
    }
    template <class T>
    void operator()(std::vector<T>& v) {
        v.resize(size_of(is_plain<T>() ? sizeof(T) : 1));
        if constexpr (is_plain<T>()) {
            take(v.data(), v.size() * sizeof(T));
        } else {
            for (T& e : v) (*this)(e);
        }
    }
    bool done() const { return m_at == m_bytes.size(); }

private:
    // A count read from the bytes, checked against what is left before anything is allocated.
    std::size_t size_of(std::size_t bytes_each) {
        uint64_t n = 0;
        take(&n, sizeof n);
        if (n > (m_bytes.size() - m_at) / bytes_each) throw std::runtime_error("a level's result is cut short");
        return std::size_t(n);
    }
    void take(void* to, std::size_t n) {
        if (n > m_bytes.size() - m_at) throw std::runtime_error("a level's result is cut short");
        if (n) std::memcpy(to, m_bytes.data() + m_at, n);
        m_at += n;
    }
    const std::string& m_bytes;
    std::size_t m_at = 0;
};

}  // namespace

std::string encode_level(const LevelOutcome& outcome) {
    Writer w;
    w(int32_t(outcome.exit_code));
    w(outcome.error);
    if (outcome.exit_code != 0) return w.bytes;
    report_fields(w, outcome.build.report);
    w(outcome.build.bvh.nodes);
    w(outcome.build.bvh.prim_ids);
    w(outcome.build.bvh.root);
    return w.bytes;
}

LevelOutcome decode_level(const std::string& bytes) {
    Reader r(bytes);
    LevelOutcome out;
    int32_t code = 0;
    r(code);
    out.exit_code = code;
    r(out.error);
    if (out.exit_code == 0) {
        report_fields(r, out.build.report);
        r(out.build.bvh.nodes);
        r(out.build.bvh.prim_ids);
        r(out.build.bvh.root);
    }
    if (!r.done()) throw std::runtime_error("a level's result has bytes left over");
    return out;
}

}  // namespace bvh::process
