#include "vp/host_stub.h"

#include "memory/prim_record.h"
#include "memory/tree_layout.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace bvh::vp {

HostStub::HostStub(const sc_core::sc_module_name& name, const hw::HwConfig& cfg, const MemoryMap& map,
                   const std::vector<core::PrimRef>& prims, unsigned frames, const sim::ClockDomain& clk)
    : sc_core::sc_module(name),
      mem("mem", 0),
      m_cfg(cfg),
      m_map(map),
      m_prims(prims),
      m_frame_count(frames),
      m_clk(clk),
      m_quantum(clk.cycles(cfg.quantum_cycles)) {
    SC_HAS_PROCESS(HostStub);
    SC_THREAD(run);
}

uint64_t HostStub::tree_offset(unsigned frame) const {
    const std::size_t share = m_cfg.placement(m_prims.size()).max_count();
    const uint64_t scene_end = mem::TreeLayout::align(uint64_t(share) * m_cfg.prim_record_bytes);
    const uint64_t tree = mem::TreeLayout::align(mem::TreeLayout::bytes(m_prims.size()));
    return scene_end + (frame % 2) * tree;  // double-buffered trees above the scene region
}

uint64_t HostStub::tree_address(unsigned frame) const { return m_map.channel(m_cfg.tree_channel) + tree_offset(frame); }

void HostStub::write_reg(uint32_t reg, uint32_t v) {
    m_quantum.set(mem.write(m_map.registers + reg, &v, 4, m_quantum.get_local_time()));
}

uint32_t HostStub::read_reg(uint32_t reg) {
    uint32_t v = 0;
    m_quantum.set(mem.read(m_map.registers + reg, &v, 4, m_quantum.get_local_time()));
    return v;
}

void HostStub::upload(const std::vector<core::PrimRef>& prims) {
    // Primitive records into each pair's first RAM as the placement divides
    // them (memory/scene_placement.h), in bursts as large as the channel takes;
    // temporally decoupled writes. A burst never spans two pairs or a gap: the
    // interleaved placement's blocks are one burst, the contiguous one's runs longer.
    const unsigned rec = m_cfg.prim_record_bytes, per = m_cfg.prims_per_burst();
    const mem::ScenePlacement place = m_cfg.placement(prims.size());
    const unsigned band = mem::sideband_bytes(rec);
    std::vector<uint8_t> burst(std::size_t(per) * rec), side(std::size_t(per) * band);
    for (std::size_t i = 0; i < prims.size();) {
        const unsigned r = place.pair_of(i);
        const uint64_t at = place.index_of(i);
        std::size_t n = 0;
        while (n < per && i + n < prims.size() && place.pair_of(i + n) == r && place.index_of(i + n) == at + n) ++n;
        std::fill(burst.begin(), burst.end(), 0);
        for (std::size_t k = 0; k < n; ++k)
            mem::encode_prim(prims[i + k], burst.data() + k * rec, rec, side.data() + k * band);
        // Posted writes: the host streams, it does not wait for each one. A
        // time-ordered channel waits until the write's instant before it
        // returns: the local time is kept as that instant, not as an offset.
        const sc_core::sc_time issued = sc_core::sc_time_stamp() + m_quantum.get_local_time();
        mem.write(m_map.channel(2 * r) + at * rec, burst.data(), static_cast<uint32_t>(n * rec),
                  m_quantum.get_local_time(), band ? side.data() : nullptr);
        const sc_core::sc_time now = sc_core::sc_time_stamp();
        m_quantum.set(issued > now ? issued - now : sc_core::SC_ZERO_TIME);
        i += n;
        m_quantum.inc(m_clk.cycles((n * rec + m_cfg.dram.bytes_per_cycle - 1) / m_cfg.dram.bytes_per_cycle));
        if (m_quantum.need_sync()) m_quantum.sync();
    }
}

void HostStub::run() {
    try {
        run_frames();
    } catch (const sc_core::sc_unwind_exception&) {
        throw;  // a kill or reset of this thread: SystemC's own, it must pass
    } catch (...) {
        m_failure = std::current_exception();
        sc_core::sc_stop();
    }
}

void HostStub::run_frames() {
    using C = hw::BuilderComponent;
    const unsigned R = m_cfg.ram_pairs;
    const mem::ScenePlacement place = m_cfg.placement(m_prims.size());
    for (unsigned f = 0; f < m_frame_count; ++f) {
        const std::vector<core::PrimRef>& prims = prims_for_frame ? prims_for_frame(f) : m_prims;
        if (prims.size() != m_prims.size())
            throw std::invalid_argument("frame " + std::to_string(f + 1) + " has " + std::to_string(prims.size()) +
                                        " primitives, frame 1 " + std::to_string(m_prims.size()));
        core::Aabb box;
        for (const auto& p : prims) box.extend(p.box);  // the host knows its scene's bounds
        upload(prims);
        for (unsigned r = 0; r < R; ++r) {
            const uint64_t scene = m_map.channel(2 * r), scratch = m_map.channel(2 * r + 1);
            const uint32_t base = C::kRegPairs + r * C::kPairStride;
            write_reg(base + C::kPairSceneLo, uint32_t(scene));
            write_reg(base + C::kPairSceneHi, uint32_t(scene >> 32));
            write_reg(base + C::kPairScratchLo, uint32_t(scratch));
            write_reg(base + C::kPairScratchHi, uint32_t(scratch >> 32));
            write_reg(base + C::kPairCount, uint32_t(place.count(r)));
        }
        const auto f6 = core::to_floats(box);
        for (int k = 0; k < 6; ++k) {
            uint32_t v;
            std::memcpy(&v, &f6[k], 4);
            write_reg(C::kRegRootBox + 4 * k, v);
        }
        const uint64_t out = tree_address(f);
        write_reg(C::kRegOutLo, uint32_t(out));
        write_reg(C::kRegOutHi, uint32_t(out >> 32));
        m_quantum.sync();  // everything written before START
        if (before_start) before_start(f);
        Frame fr;
        fr.start_cycle = m_clk.now();
        fr.tree_address = out;
        if (on_frame_start) on_frame_start(f);
        write_reg(C::kRegCtrl, 1);
        m_quantum.sync();
        // The done interrupt.
        while (!m_irq->read()) sc_core::wait(m_irq->value_changed_event());
        fr.done_cycle = m_clk.now();
        write_reg(C::kRegStatus, C::kStatusDone);  // acknowledge
        m_quantum.sync();
        m_frames.push_back(fr);
        if (on_frame_done) on_frame_done(f, out);
    }
    m_finished = true;
}

}  // namespace bvh::vp
