// What the subtree builder's units pass each other through sc_fifo channels.
// Tokens carry pointers into the primitive buffers instead of copies: a range a
// partitioning unit has just written is not overwritten before the SAH results
// of that node are back (its children are not processed before), so the
// pointers stay valid as long as any token refers to them.
#pragma once

#include "core/bin_mapping.h"
#include "core/bins.h"
#include "core/prim_ref.h"
#include "params/subtree_config.h"

#include <cstdint>
#include <ostream>

namespace bvh::hw {

enum class JobKind : uint8_t {
    setup,      // initial setup phase (§3.2): dump every primitive into the binning units
    partition,  // partition a node by its split, binning the children (§3.2.1-3.2.2)
    rebin,      // bin a node again into its centre bounds (the fallback, core/bins.h)
    leaf,       // write the node's primitive IDs to the output FIFOs (§3.2.1)
};
inline constexpr int kJobKinds = 4;

// The most per-unit ranges a node has: one per partitioning unit of a subtree
// builder (P), or per RAM pair of the upper builder (R).
inline constexpr unsigned kMaxNodeRanges = SubtreeConfig::kMaxUnits;

// One thread's current job, held in its thread context by the main control and
// read by the partitioning and binning units. Stable until the job's SAH results
// are back.
struct ThreadJob {
    JobKind kind = JobKind::leaf;
    uint32_t node = 0;        // node id in the subtree
    uint8_t side = 0;         // buffer of each pair the node's primitives are in
    core::SplitResult split;  // partition: the node's split
    core::BinMapping map[2];  // children's mappings (left, right); setup/rebin use map[0]
    uint32_t lo[kMaxNodeRanges] = {}, hi[kMaxNodeRanges] = {};  // per pair
    uint32_t subtree = 0;                                       // subtree builder: the tag of the subtree it belongs to
};

// Control -> partitioning unit.
struct PuJob {
    uint16_t thread = 0;
    const ThreadJob* job = nullptr;
};

// Partitioning unit -> control, when it has finished its share of a job.
struct PuDone {
    uint16_t thread = 0;
    uint8_t pu = 0;
    uint32_t left_count = 0;        // primitives it wrote at its lower register
    uint32_t dram_stall = 0;        // upper builder: cycles of this job waiting for DRAM read data
    uint32_t dram_write_stall = 0;  // and for a free write buffer entry
};

// Primitives [prims, prims + count) of one side; `slot` is the buffer slot of
// prims[0] (for a subtree builder side * capacity + address).
struct PrimRun {
    const core::PrimRef* prims = nullptr;
    uint32_t count = 0;
    uint32_t slot = 0;
};

// Partitioning unit -> binning unit: primitives going to the left child
// (run[0]) and to the right child (run[1]); `last` closes the job. The detailed
// level sends one primitive per token and an empty closing token; the
// transaction level one token per job with both runs and `last` set.
struct PrimTok {
    uint16_t thread = 0;
    bool last = false;
    PrimRun run[2];
    const ThreadJob* job = nullptr;
    // Cycle the run's last primitive left its producer, which paced the run at no
    // more than one per cycle; 0: the run arrives at once and the binning unit paces it.
    uint64_t produced = 0;
    // Cycle the run enters the binning unit when its producer sent it ahead of
    // that time (a transaction-level partitioning unit sends a job's runs when
    // the job arrives, not after its thread switch); 0: now.
    uint64_t at = 0;
    uint32_t count() const { return run[0].count + run[1].count; }
};

// Binning unit -> SAH calculator: the same run with its bins on one axis.
struct BinnedTok {
    uint8_t axis = 0;
    uint8_t source = 0;  // partitioning unit (= accumulator block) it came from
    bool last = false;
    uint32_t count = 0;
    const core::PrimRef* prims = nullptr;
    const uint8_t* bins = nullptr;
    const ThreadJob* job = nullptr;
    uint64_t ready = 0;  // cycle at which the run's last bin leaves the binning pipeline
};

// SAH calculator -> control.
struct SplitTok {
    uint16_t thread = 0;
    uint8_t right = 0;
    uint32_t count = 0;
    core::Aabb box;           // union of the primitives accumulated (the child's AABB)
    core::SplitResult split;  // invalid when count <= max_leaf (not evaluated) or no boundary separates
    bool needs_fallback = false;
    core::Aabb centre_bounds;  // for the fallback mapping
};

// Control -> tree writer.
struct NodeRec {
    static constexpr uint32_t kEnd = ~0u;  // id of the record that closes a subtree
    uint32_t id = 0;                       // local to the subtree; the root is 0
    core::Aabb box;
    uint32_t left = 0, right = 0;  // inner
    uint32_t count = 0;            // leaf: > 0; end record: primitives in the subtree
    uint32_t subtree = 0;          // tag of the subtree (the upper builder's id for its root)
};

// Partitioning unit -> tree writer: up to kIds primitive IDs of one leaf, by
// value, as a hardware FIFO holds them (the buffers are reused by the next subtree).
struct IdTok {
    static constexpr uint32_t kIds = 8;
    uint32_t node = 0;
    uint32_t count = 0;
    uint32_t ids[kIds] = {};
    uint32_t subtree = 0;  // the subtree's tag (NodeRec::subtree): a builder's next subtree may follow in the same FIFO
};

// sc_fifo needs operator<< for its print(); these are never printed in practice.
inline std::ostream& operator<<(std::ostream& o, const PuJob& t) { return o << "PuJob{" << t.thread << "}"; }
inline std::ostream& operator<<(std::ostream& o, const PuDone& t) { return o << "PuDone{" << t.thread << "}"; }
inline std::ostream& operator<<(std::ostream& o, const PrimTok& t) { return o << "PrimTok{" << t.count() << "}"; }
inline std::ostream& operator<<(std::ostream& o, const BinnedTok& t) { return o << "BinnedTok{" << t.count << "}"; }
inline std::ostream& operator<<(std::ostream& o, const SplitTok& t) { return o << "SplitTok{" << t.count << "}"; }
inline std::ostream& operator<<(std::ostream& o, const NodeRec& t) { return o << "NodeRec{" << t.id << "}"; }
inline std::ostream& operator<<(std::ostream& o, const IdTok& t) { return o << "IdTok{" << t.node << "}"; }

}  // namespace bvh::hw
