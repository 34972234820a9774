#include "builder/dram_tree_writer.h"

#include "memory/tree_layout.h"
#include "sim/host_memory.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace bvh::hw {

namespace {
constexpr uint32_t kNone = ~0u;
// The biggest single write: the header (a node record and an ID token are smaller).
constexpr uint32_t kMaxRecord = mem::TreeLayout::kHeaderBytes;
static_assert(mem::TreeLayout::kNodeBytes <= kMaxRecord && IdTok::kIds * mem::TreeLayout::kIdBytes <= kMaxRecord);

// Whether take_ids() can find anything: most passes find an ID input empty
// and nothing held back from it, and then this look is all they cost.
bool ids_waiting(sc_core::sc_fifo_in<IdTok>& in, const std::optional<IdTok>& next) {
    return next || in->num_available() > 0;
}
}  // namespace

DramTreeWriter::DramTreeWriter(const sc_core::sc_module_name& name, const HwConfig& cfg, const sim::ClockDomain& clk,
                               unsigned initiator)
    : sc_core::sc_module(name),
      in_upper_ids("in_upper_ids", cfg.ram_pairs),
      in_node("in_node", cfg.subtree_builders),
      in_ids("in_ids", cfg.subtree_builders * cfg.subtree.partitioning_units),
      mem("mem", initiator),
      m_cfg(cfg),
      m_clk(clk),
      m_burst_bytes(cfg.dram.burst_words * cfg.dram.bytes_per_cycle),
      m_src(cfg.subtree_builders) {
    // Fixed buffers: a put never grows them (put() flushes before a burst would overflow).
    m_nodes.data.resize(std::max(m_burst_bytes, kMaxRecord));
    m_ids.data.resize(std::max(m_burst_bytes, kMaxRecord));
    m_in_flight.reserve(cfg.tree_writer_posted_writes + 1);
    SC_HAS_PROCESS(DramTreeWriter);
    SC_THREAD(run);
    // wait(): a token at any input.
    sim::sensitive_to_tokens(sensitive, in_upper_node);
    sim::sensitive_to_tokens(sensitive, in_upper_ids);
    sim::sensitive_to_tokens(sensitive, in_node);
    sim::sensitive_to_tokens(sensitive, in_ids);
}

// The two global_of() run for every record and token: inline, the error apart.
inline uint32_t DramTreeWriter::global_of(std::vector<uint32_t>& map, uint32_t local) {
    // Grown geometrically: the ids come about in order, one past the end each time.
    if (local >= map.size()) map.resize(std::max<std::size_t>(local + 1, 2 * map.size()), kNone);
    if (map[local] == kNone) {
        map[local] = m_next_global++;
        m_leaf.emplace_back();
    }
    return map[local];
}

void DramTreeWriter::put(Combiner& c, uint64_t addr, const uint8_t* data, uint32_t bytes) {
    if (c.size && (addr != c.addr + c.size || c.size + bytes > m_burst_bytes)) flush(c);
    if (!c.size) c.addr = addr;
    std::memcpy(c.data.data() + c.size, data, bytes);  // bytes <= kMaxRecord: it fits
    c.size += bytes;
}

void DramTreeWriter::flush(Combiner& c) {
    if (!c.size) return;
    // A bounded write buffer: a write waits for a free entry (the oldest posted
    // write to complete), so the node and ID FIFOs back up behind a slow channel.
    const uint64_t now = m_clk.now();
    m_in_flight.erase(m_in_flight.begin(), std::upper_bound(m_in_flight.begin(), m_in_flight.end(), now));
    if (m_in_flight.size() >= m_cfg.tree_writer_posted_writes) {
        m_stats.stall_cycles += m_in_flight.front() - now;
        m_clk.wait_until(m_in_flight.front());
        m_waited = true;
        m_in_flight.erase(m_in_flight.begin());
    }
    const sc_core::sc_time done = mem.write(c.addr, c.data.data(), c.size, sc_core::SC_ZERO_TIME);
    if (mem.last_access_yielded()) m_waited = true;  // a time-ordered channel: inputs may have come meanwhile
    const uint64_t done_cycle = m_clk.now() + (done.value() + m_clk.period().value() - 1) / m_clk.period().value();
    m_in_flight.insert(std::upper_bound(m_in_flight.begin(), m_in_flight.end(), done_cycle), done_cycle);
    m_last_done = std::max<uint64_t>(m_last_done, done_cycle);
    m_stats.bytes += c.size;
    ++m_stats.bursts;
    if (m_progress) {
        sim::RunProgress::store(m_progress->cycle, m_clk.now());
        sim::RunProgress::store(m_progress->ids, m_stats.ids);
    }
    c.size = 0;
}

void DramTreeWriter::report_ids_before_nodes() const {
    SC_REPORT_ERROR("bvh/tree_writer", (std::string(name()) + ": a subtree's IDs came before its nodes").c_str());
}

inline uint32_t DramTreeWriter::global_of(Source* s, uint32_t local) {
    if (!s) return global_of(m_upper, local);
    // A subtree's root (local 0) is the node the upper builder handed off.
    if (local == 0) {
        if (!s->tagged) report_ids_before_nodes();
        return global_of(m_upper, s->tag);
    }
    return global_of(s->global, local);
}

void DramTreeWriter::node(Source* s, const NodeRec& r) {
    if (s && !s->tagged) {
        s->tagged = true;
        s->tag = r.subtree;
    }
    const uint32_t g = global_of(s, r.id);
    uint8_t rec[mem::TreeLayout::kNodeBytes];
    if (r.count) {
        m_leaf[g].placed = true;
        m_leaf[g].first = m_next_slot;
        m_next_slot += r.count;
        mem::TreeLayout::encode_node(r.box, m_leaf[g].first, mem::TreeLayout::kLeafBit | r.count, rec);
    } else {
        const uint32_t l = global_of(s, r.left), rr = global_of(s, r.right);
        mem::TreeLayout::encode_node(r.box, l, rr, rec);
    }
    put(m_nodes, m_base + mem::TreeLayout::kHeaderBytes + uint64_t(g) * mem::TreeLayout::kNodeBytes, rec, sizeof rec);
    ++m_stats.nodes;
}

void DramTreeWriter::ids(Source* s, const IdTok& t) {
    const uint32_t g = global_of(s, t.node);
    Leaf& leaf = m_leaf[g];
    const uint64_t addr =
        m_base + mem::TreeLayout::ids_offset(m_prims) + uint64_t(leaf.first + leaf.filled) * mem::TreeLayout::kIdBytes;
    put(m_ids, addr, reinterpret_cast<const uint8_t*>(t.ids), t.count * mem::TreeLayout::kIdBytes);
    leaf.filled += t.count;
    m_stats.ids += t.count;
}

bool DramTreeWriter::take_ids(sc_core::sc_fifo_in<IdTok>& in, std::optional<IdTok>& next, Source* s) {
    bool took = false;
    // A token waits (held in `next`) while it is of the builder's next subtree,
    // or while its leaf's record is still in the node FIFO (read after the IDs
    // when the writer waited for DRAM in between).
    auto place = [&](const IdTok& t) {
        if (s && (!s->tagged || t.subtree != s->tag)) return false;
        if (!leaf_placed(s, t.node)) return false;
        ids(s, t);
        if (s) s->ids += t.count;
        m_build_ids += t.count;
        took = true;
        return true;
    };
    if (next) {
        if (!place(*next)) return false;
        next.reset();
        --m_held;
    }
    sim::drain(in, [&](const IdTok& t) {
        if (place(t)) return true;
        next = t;
        ++m_held;
        return false;
    });
    return took;
}

bool DramTreeWriter::leaf_placed(Source* s, uint32_t local) const {
    const std::vector<uint32_t>& map = !s ? m_upper : local == 0 ? m_upper : s->global;
    const uint32_t key = s && local == 0 ? s->tag : local;
    return key < map.size() && map[key] != kNone && m_leaf[map[key]].placed;
}

void DramTreeWriter::reset_source(Source& s) {
    // The next subtree numbers afresh; its map keeps the memory of the last one.
    std::vector<uint32_t> global = std::move(s.global);
    global.clear();
    s = Source{};
    s.global = std::move(global);
}

void DramTreeWriter::start(uint32_t prims, uint64_t base) {
    m_prims = prims;
    m_base = base;
    m_pending = true;
    m_done = false;
    m_start_event.notify(sc_core::SC_ZERO_TIME);
}

void DramTreeWriter::run() {
    for (;;) {
        while (!m_pending) sc_core::wait(m_start_event);
        m_pending = false;
        // A fresh numbering for every tree.
        m_upper.clear();
        for (Source& s : m_src) reset_source(s);
        m_leaf.clear();
        if (m_prims) m_leaf.reserve(2 * uint64_t(m_prims) - 1);  // the most nodes a tree can have: no regrowth
        sim::advise_huge_pages(m_leaf);
        m_next_global = m_next_slot = 0;
        m_build_ids = m_build_subtrees = 0;
        write_one_tree();
    }
}

bool DramTreeWriter::read_inputs() {
    bool got = false, completed = false;
    if (!m_upper_ended)
        got = sim::drain(in_upper_node, [&](const NodeRec& r) {
            if (r.id == NodeRec::kEnd) {
                m_upper_ended = true;
                m_subtrees_expected = r.left;
            } else {
                node(nullptr, r);
            }
            return !m_upper_ended;
        });
    for (std::size_t r = 0; r < in_upper_ids.size(); ++r)
        if (ids_waiting(in_upper_ids[r], m_next_upper_ids[r]))
            got |= take_ids(in_upper_ids[r], m_next_upper_ids[r], nullptr);
    for (unsigned k = 0; k < m_src.size(); ++k) got |= read_source(k, completed);
    // Each input was read to its end or to a token that must wait (a subtree's
    // end record, an ID token held back), and what others write now shows only
    // after this evaluation. So a second look at once finds more only when a
    // write waited for the buffer (time passed: what arrived then raised no
    // event this loop waits for), a subtree completed (the builder's next one
    // may wait behind its end), or this pass may have freed a held-back token.
    return m_waited || completed || (got && m_held > 0);
}

bool DramTreeWriter::read_source(unsigned k, bool& completed) {
    const unsigned P = m_cfg.subtree.partitioning_units;
    Source& s = m_src[k];
    bool got = false;
    // Nodes first (a leaf's record precedes its IDs); the next subtree's
    // records wait until this one's IDs are all in.
    if (!s.ended)
        got = sim::drain(in_node[k], [&](const NodeRec& r) {
            if (r.id == NodeRec::kEnd) {
                s.ended = true;
                s.expected_ids = r.count;
            } else {
                node(&s, r);
            }
            return !s.ended;
        });
    for (unsigned i = k * P; i < (k + 1) * P; ++i)
        if (ids_waiting(in_ids[i], m_next_ids[i])) got |= take_ids(in_ids[i], m_next_ids[i], &s);
    if (s.ended && s.ids >= s.expected_ids) {
        got = completed = true;
        reset_source(s);
        ++m_stats.subtrees;
        ++m_build_subtrees;
    }
    return got;
}

void DramTreeWriter::write_one_tree() {
    m_next_ids.assign(in_ids.size(), std::nullopt);
    m_next_upper_ids.assign(in_upper_ids.size(), std::nullopt);
    m_held = 0;
    m_upper_ended = false;
    m_subtrees_expected = 0;
    for (;;) {
        const bool again = read_inputs();
        if (m_upper_ended && m_build_subtrees == m_subtrees_expected && m_build_ids == m_prims) break;
        if (!again) sc_core::wait();  // for a token at any input
        m_waited = false;
    }
    flush(m_nodes);
    flush(m_ids);
    uint8_t header[mem::TreeLayout::kHeaderBytes];
    mem::TreeLayout::encode_header(m_next_global, m_prims, header);
    put(m_nodes, m_base, header, sizeof header);
    flush(m_nodes);
    m_clk.wait_until(m_last_done);
    m_stats.done_cycle = m_clk.now();
    m_done = true;
    m_done_event.notify(sc_core::SC_ZERO_TIME);
}

}  // namespace bvh::hw
