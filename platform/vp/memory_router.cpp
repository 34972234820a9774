#include "vp/memory_router.h"

namespace bvh::vp {

MemoryRouter::MemoryRouter(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {
    target_socket.register_b_transport(this, &MemoryRouter::b_transport);
    target_socket.register_transport_dbg(this, &MemoryRouter::transport_dbg);
}

void MemoryRouter::map(uint64_t base, uint64_t size, unsigned index, std::string what) {
    for (const Region& r : m_map)
        if (base < r.base + r.size && r.base < base + size)
            SC_REPORT_ERROR("bvh/router", (std::string(name()) + ": " + what + " overlaps " + r.what).c_str());
    m_map.push_back(Region{base, size, index, std::move(what)});
}

const MemoryRouter::Region* MemoryRouter::decode(uint64_t addr, uint64_t len) const {
    for (const Region& r : m_map)
        if (addr >= r.base && addr - r.base < r.size && len <= r.size - (addr - r.base)) return &r;
    return nullptr;
}

void MemoryRouter::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const uint64_t addr = gp.get_address();
    const Region* r = decode(addr, gp.get_data_length());
    if (!r) {
        ++m_unmapped;
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    gp.set_address(addr - r->base);
    initiator_socket[r->index]->b_transport(gp, delay);
    gp.set_address(addr);
}

unsigned int MemoryRouter::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const uint64_t addr = gp.get_address();
    const Region* r = decode(addr, gp.get_data_length());
    if (!r) return 0;
    gp.set_address(addr - r->base);
    const unsigned n = initiator_socket[r->index]->transport_dbg(gp);
    gp.set_address(addr);
    return n;
}

}  // namespace bvh::vp
