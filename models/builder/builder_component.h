// The builder of paper Fig. 1a as a reusable virtual-platform component: the
// upper builder (upper/upper_builder.h), the work dispatcher, S subtree
// builders and the tree writer, without any memory of its own. Another platform
// binds `mem` to its interconnect or memories, programs the registers through
// `reg_socket`, writes START and waits for `irq` (or done_event()).
//
// Memory ports (TLM-2.0 initiator sockets, 32-bit bus-width class, addresses
// are the platform's): mem[2r] and mem[2r+1] are RAM pair r's two RAMs (the
// partitioning unit of pair r), mem[2R] is the tree writer.
//
// Registers (32-bit little endian, offsets from the socket's base):
//   0x000 ID      (ro) 0x31485642 "BVH1"
//   0x004 CTRL    (wo) bit 0: start a build with the registers below
//   0x008 STATUS  (ro) bit 0 busy, bit 1 done (the interrupt); (w) 1 to bit 1 clears it
//   0x00c PRIMS   (ro) primitives of the last build (sum of the pairs' counts)
//   0x010 OUT_LO, 0x014 OUT_HI      where the tree goes (memory/tree_layout.h)
//   0x018..0x02c  ROOT_BOX          six float32: min x y z, max x y z of the scene
//   0x030 CYCLES_LO, 0x034 CYCLES_HI (ro) cycles of the last build
//   0x040 + 0x20 r, for pair r < R (R <= HwConfig::kMaxRamPairs = 16, so up to 0x240):
//         +0x00 SCENE_LO, +0x04 SCENE_HI      the pair's first RAM: the primitive records
//         +0x08 SCRATCH_LO, +0x0c SCRATCH_HI  the pair's second RAM (as large)
//         +0x10 COUNT                         primitive records of the pair, at most
//                                             ceil(max_primitives / R) (START refuses more)
// An access takes effect at sc_time_stamp() plus its annotated delay (the
// component waits the delay out, so b_transport is called from a thread).
// Responses: TLM_OK_RESPONSE for a 4-byte access to a register above;
// TLM_COMMAND_ERROR_RESPONSE for a read of CTRL (write-only), a write of ID,
// PRIMS or CYCLES (read-only), or a write other than to STATUS while busy;
// TLM_ADDRESS_ERROR_RESPONSE for any other or unaligned offset (also a pair
// r >= R); TLM_BYTE_ENABLE_ERROR_RESPONSE with byte enables;
// TLM_BURST_ERROR_RESPONSE for a length other than 4.
// Primitive records: memory/prim_record.h (prim_record_bytes each, contiguous).
//
// Failures: the component and its units fail in one way only, a SystemC error
// report (SC_REPORT_ERROR), so that a platform handles them as it handles any
// other module's; with SystemC's default actions an error throws
// sc_core::sc_report, out of the constructor during elaboration and out of
// sc_start() at run time. The message type names the failure:
//   bvh/config        construction: a parameter out of range (named, with its
//                     range); if the platform's actions do not throw, the same
//                     message follows as a fatal report (nothing is elaborated
//                     from a bad configuration)
//   bvh/builder       START refused: no primitives, more than max_primitives,
//                     a COUNT above a pair's capacity, or 24-byte records on a
//                     memory that does not keep the side band (the message
//                     names it and the key that avoids it: 28-byte records)
//   bvh/memory        a memory response other than TLM_OK_RESPONSE (the unit,
//                     the address and the response are named), or an access
//                     whose side band the memory dropped
// Quantum: the upper builder's units run ahead of simulation time by at most
// the platform's tlm_global_quantum when it sets one (non-zero, read at
// construction; an info report "bvh/quantum" says so), otherwise by
// HwConfig::quantum_cycles; config().quantum_cycles and quantum_source() tell which.
//   bvh/main_control, bvh/upper_control, bvh/buffer_pair, bvh/tree_writer
//                     a broken invariant of the model (a bug, never an input)
// The harness's runners (harness/hw_run.h, harness/subtree_run.h) check the
// configuration before elaborating and throw std::invalid_argument, the
// command's "bad input".
#pragma once

#include "builder/dram_tree_writer.h"
#include "builder/work_dispatcher.h"
#include "core/aabb.h"
#include "params/hw_config.h"
#include "sim/activity.h"
#include "sim/clock_domain.h"
#include "subtree/subtree_builder.h"
#include "upper/upper_builder.h"

#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include <memory>
#include <string>
#include <vector>

namespace bvh::hw {

// Names of the memory initiators, indexed by their InitiatorTag id (0 is left
// for the platform's host).
std::vector<std::string> initiator_names(const HwConfig& cfg);

struct BuilderRegisters {
    uint64_t scene[HwConfig::kMaxRamPairs] = {}, scratch[HwConfig::kMaxRamPairs] = {};
    uint32_t count[HwConfig::kMaxRamPairs] = {};
    uint64_t out = 0;
    core::Aabb root_box;
};

class BuilderComponent : public sc_core::sc_module {
public:
    static constexpr uint32_t kId = 0x31485642u;
    enum Reg : uint32_t {
        kRegId = 0x000,
        kRegCtrl = 0x004,
        kRegStatus = 0x008,
        kRegPrims = 0x00c,
        kRegOutLo = 0x010,
        kRegOutHi = 0x014,
        kRegRootBox = 0x018,
        kRegCyclesLo = 0x030,
        kRegCyclesHi = 0x034,
        kRegPairs = 0x040,
        kPairStride = 0x20,
        kPairSceneLo = 0x00,
        kPairSceneHi = 0x04,
        kPairScratchLo = 0x08,
        kPairScratchHi = 0x0c,
        kPairCount = 0x10,
    };
    static constexpr uint32_t kStatusBusy = 1, kStatusDone = 2;

    tlm_utils::simple_target_socket<BuilderComponent> reg_socket{"reg_socket"};
    sc_core::sc_vector<tlm::tlm_initiator_socket<>> mem;
    sc_core::sc_export<sc_core::sc_signal_in_if<bool>> irq{"irq"};

    // `max_primitives`: the largest scene it will build (sizes the upper
    // builder's staging). A bad configuration is a "bvh/config" error report
    // naming the parameter (see "Failures" above).
    BuilderComponent(const sc_core::sc_module_name& name, const HwConfig& cfg, uint32_t max_primitives);

    // The same as programming the registers and writing START, for a platform
    // that sets them directly (allowed before simulation starts).
    void start(const BuilderRegisters& regs);
    const sc_core::sc_event& done_event() const { return m_writer->done_event(); }
    bool done() const { return m_writer->done(); }
    bool busy() const { return m_busy; }
    std::string state() const;  // what each part waits for, for a stuck simulation
    void set_activity_sink(sim::ActivitySink* s);
    // A progress display's counters (sim/run_progress.h), stored by the tree writer.
    void set_progress(sim::RunProgress* p) { m_writer->set_progress(p); }

    const HwConfig& config() const { return m_cfg; }
    const std::vector<std::string>& left_out() const { return m_left_out; }
    const sim::ClockDomain& clock() const { return m_clk; }
    const UpperBuilder& upper_builder() const { return *m_upper; }
    const std::vector<std::unique_ptr<UpperPartitioningUnit>>& upper_units() const {
        return m_upper->partitioning_units();
    }
    const std::vector<std::unique_ptr<BinningUnit>>& upper_binning() const { return m_upper->binning_units(); }
    const std::vector<std::unique_ptr<SahCalculator>>& upper_sah() const { return m_upper->sah_calculators(); }
    const UpperControl& upper_control() const { return m_upper->control(); }
    const std::vector<std::unique_ptr<SubtreeBuilder>>& subtree_builders() const { return m_subtrees; }
    const DramTreeWriter& writer() const { return *m_writer; }
    uint64_t last_build_cycles() const { return m_last_cycles; }
    // The most primitives one pair's COUNT may hold (the largest share of
    // max_primitives the host's placement gives a pair).
    uint32_t pair_capacity() const { return static_cast<uint32_t>(m_cfg.placement(m_max_prims).max_count()); }
    uint64_t started_at_cycle() const { return m_started_at; }  // START of the current (or last) build
    // Where config().quantum_cycles came from: "tlm_global_quantum" or "upper.quantum_cycles".
    const std::string& quantum_source() const { return m_quantum_source; }

private:
    template <class T>
    using Fifos = std::vector<std::unique_ptr<sc_core::sc_fifo<T>>>;
    template <class T>
    sc_core::sc_fifo<T>& fifo(Fifos<T>& v, const std::string& n, unsigned depth);
    enum class Access { unmapped, read_only, write_only, read_write };
    Access access_of(uint64_t off) const;  // what the register at `off` allows
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    uint32_t read_reg(uint32_t off) const;
    void write_reg(uint32_t off, uint32_t v);
    void interrupt();      // SC_THREAD: raises irq when a tree is complete
    bool sideband_kept();  // false (and a "bvh/builder" error) when 24-byte records would lose their IDs

    std::vector<std::string> m_left_out;  // before m_cfg: filled while it is made
    std::string m_quantum_source;         // before m_cfg too
    const HwConfig m_cfg;                 // as elaborated (see left_out())
    const sim::ClockDomain m_clk;
    const uint32_t m_max_prims;
    BuilderRegisters m_regs;
    bool m_busy = false, m_done_flag = false;
    uint64_t m_started_at = 0, m_last_cycles = 0;
    sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> m_irq{"irq_signal"};
    std::unique_ptr<UpperBuilder> m_upper;
    std::unique_ptr<WorkDispatcher> m_dispatcher;
    std::vector<std::unique_ptr<SubtreeBuilder>> m_subtrees;
    std::unique_ptr<DramTreeWriter> m_writer;
    Fifos<HandoffRun> m_handoff;
    Fifos<IdTok> m_ids;
    Fifos<NodeRec> m_nodes;
    Fifos<uint32_t> m_idle;
};

}  // namespace bvh::hw
