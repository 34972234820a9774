#include "process/level_codec.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace bvh::report {

namespace {

// Every field of a HwReport, in one list used both ways. A field added to
// HwReport must be added here: the size check below fails until it is (on
// x86-64, the project's platform). The config is plain numbers, sent as bytes
// (the builder may change it: it elaborates fewer subtree builders than asked
// for a small scene).
static_assert(std::is_trivially_copyable_v<hw::HwConfig>, "HwConfig is sent as bytes");
// 696 since the technology node and the estimate level's not_estimated (664 since the DRAM channels priced, 656
// since the stacks' deepest; 640 since upper_jobs counts the four JobKinds, a hand-off being `handoffs`).
static_assert(sizeof(hw::HwReport) - sizeof(hw::HwConfig) == 696,
              "HwReport changed: add the new field to report_fields() in level_codec.cpp, then update this size");

template <class Io, class Report>
void report_fields(Io& io, Report& r) {
    io(r.config), io(r.primitives), io(r.cycles), io(r.milliseconds), io(r.channels);
    io(r.initiators), io(r.bytes_read), io(r.bytes_written), io(r.scene_bytes), io(r.footprint_bytes), io(r.tree_bytes);
    io(r.upper_inner_nodes), io(r.handoffs), io(r.upper_oversize_leaves), io(r.upper_centre_fallbacks),
        io(r.upper_jobs);
    io(r.upper_idle_wait_cycles), io(r.upper_sah_wait_cycles), io(r.upper_dram_stall_cycles), io(r.upper_finish_cycle);
    io(r.upper_max_stack_depth), io(r.subtree_max_stack_depth);
    io(r.phase_upper_cycles), io(r.phase_parallel_cycles), io(r.phase_tail_cycles), io(r.limiters);
    io(r.upper_pu_activity), io(r.fp_class_activity), io(r.buffer_read_activity), io(r.buffer_write_activity);
    io(r.busiest_buffer_port_activity), io(r.subtrees_per_builder), io(r.subtree_busy_cycles);
    io(r.subtree_oversize_leaves), io(r.subtree_centre_fallbacks), io(r.subtree_units), io(r.nodes), io(r.leaves);
    io(r.left_out), io(r.not_estimated), io(r.host_seconds), io(r.frame_cycles), io(r.dram_channels_priced),
        io(r.tech_nm);
    auto& a = r.activity;
    io(a.pu_prims), io(a.pu_partitioned), io(a.pu_jobs), io(a.binning_prims), io(a.sah_prims), io(a.sah_evaluations);
    io(a.buffer_reads), io(a.buffer_writes), io(a.upper_pu_prims), io(a.upper_pu_jobs), io(a.upper_binning_prims);
    io(a.upper_sah_prims), io(a.upper_sah_evaluations), io(a.dram), io(a.cycles), io(a.clock_period_ns),
        io(a.primitives);
}

// The structs inside a report that are not plain bytes (they hold strings).
template <class Io, class T>
void struct_fields(Io& io, T& v) {
    if constexpr (std::is_same_v<std::remove_const_t<T>, hw::InitiatorTraffic>)
        io(v.name), io(v.bytes_read), io(v.bytes_written);
    else if constexpr (std::is_same_v<std::remove_const_t<T>, hw::Limiter>)
        io(v.name), io(v.cycles), io(v.share);
    else if constexpr (std::is_same_v<std::remove_const_t<T>, hw::UnitActivity>)
        io(v.unit), io(v.instances), io(v.busy_cycles), io(v.activity);
    else
        static_assert(std::is_trivially_copyable_v<T>, "a struct with strings needs its fields listed");
}

template <class T>
constexpr bool is_plain() {
    using U = std::remove_const_t<T>;
    return std::is_trivially_copyable_v<U> && !std::is_same_v<U, hw::InitiatorTraffic> &&
           !std::is_same_v<U, hw::Limiter> && !std::is_same_v<U, hw::UnitActivity>;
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

}  // namespace bvh::report
