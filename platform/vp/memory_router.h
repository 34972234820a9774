// The platform's memory map: a TLM-2.0 interconnect that decodes each
// transaction's address to one target (a DRAM channel, the builder's
// registers), forwards it with the address made local to that target, and
// answers TLM_ADDRESS_ERROR_RESPONSE for an unmapped address. Zero latency:
// the targets annotate their own timing.
#pragma once

#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <systemc>
#include <tlm>

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::vp {

class MemoryRouter : public sc_core::sc_module {
public:
    tlm_utils::multi_passthrough_target_socket<MemoryRouter> target_socket{"target_socket"};  // initiators bind here
    tlm_utils::multi_passthrough_initiator_socket<MemoryRouter> initiator_socket{
        "initiator_socket"};  // to targets, in map order

    explicit MemoryRouter(const sc_core::sc_module_name& name);
    // Target number `index` of initiator_socket (binding order) answers [base, base + size).
    void map(uint64_t base, uint64_t size, unsigned index, std::string what);
    uint64_t unmapped() const { return m_unmapped; }

private:
    struct Region {
        uint64_t base, size;
        unsigned index;
        std::string what;
    };
    const Region* decode(uint64_t addr, uint64_t len) const;
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned int transport_dbg(int id, tlm::tlm_generic_payload& gp);

    std::vector<Region> m_map;
    uint64_t m_unmapped = 0;
};

}  // namespace bvh::vp
