#include "harness/hw_builder.h"

#include "memory/prim_record.h"
#include "memory/tree_layout.h"

#include <stdexcept>

namespace bvh::hw {

HwBuilder::HwBuilder(const sc_core::sc_module_name& name, const HwConfig& cfg, uint32_t prims)
    : sc_core::sc_module(name), m_builder("builder", cfg, prims), m_prims(prims) {
    const HwConfig& c = m_builder.config();
    const unsigned R = c.ram_pairs;
    const std::size_t share = c.placement(prims).max_count();
    m_scene_bytes = uint64_t(prims) * c.prim_record_bytes;
    // The tree goes above the partition area of its channel.
    m_tree_base = mem::TreeLayout::align(share * c.prim_record_bytes);
    m_initiators = bvh::hw::initiator_names(c);
    // The detailed level serves DRAM in simulated-time order (memory/time_order.h).
    if (c.subtree.fidelity == Fidelity::detailed) m_time_order = std::make_unique<mem::TimeOrder>("time_order");
    for (unsigned ch = 0; ch < c.channels(); ++ch) {
        m_channels.push_back(std::make_unique<mem::DramChannel>(("dram_" + std::to_string(ch)).c_str(), ch, c.dram));
        m_channels.back()->set_time_order(m_time_order.get());
        if (ch == c.tree_channel) m_channels.back()->set_footprint_limit(m_tree_base);
    }
    for (unsigned ch = 0; ch < c.channels(); ++ch) m_builder.mem[ch].bind(m_channels[ch]->target_socket);
    m_builder.mem[2 * R].bind(m_channels[c.tree_channel]->target_socket);
    reg_port.bind(m_builder.reg_socket);
}

void HwBuilder::load_scene(const std::vector<core::PrimRef>& prims) {
    if (prims.size() != m_prims)
        throw std::invalid_argument("hardware builder: scene size differs from the elaborated one");
    const HwConfig& c = m_builder.config();
    const unsigned R = c.ram_pairs, rec = c.prim_record_bytes;
    const mem::ScenePlacement place = c.placement(prims.size());
    BuilderRegisters regs;
    const unsigned band = mem::sideband_bytes(rec);
    std::vector<std::vector<uint8_t>> raw(R), side(R);
    for (unsigned r = 0; r < R; ++r) raw[r].assign(place.count(r) * rec, 0), side[r].assign(place.count(r) * band, 0);
    for (std::size_t i = 0; i < prims.size(); ++i) {
        const unsigned r = place.pair_of(i);
        mem::encode_prim(prims[i], raw[r].data() + place.index_of(i) * rec, rec,
                         side[r].data() + place.index_of(i) * band);
        regs.root_box.extend(prims[i].box);
    }
    for (unsigned r = 0; r < R; ++r) {
        if (!raw[r].empty())
            m_channels[2 * r]->backdoor_write(0, raw[r].data(), raw[r].size(), band ? side[r].data() : nullptr);
        regs.count[r] = static_cast<uint32_t>(place.count(r));
        regs.scene[r] = 0;  // each port is wired to its own channel: channel-local addresses
        regs.scratch[r] = 0;
    }
    // The host computes the scene's AABB as it writes it (an assumption: a
    // register of the builder, as the subtree builder's root AABB is, §3.2).
    regs.out = m_tree_base;
    m_builder.start(regs);
}

core::Bvh HwBuilder::read_tree() const {
    mem::DramChannel& ch = *m_channels[m_builder.config().tree_channel];
    return mem::read_tree(
        [&](uint64_t off, void* data, uint64_t bytes) { ch.backdoor_read(m_tree_base + off, data, bytes); });
}

}  // namespace bvh::hw
