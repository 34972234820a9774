#include "subtree/buffer_pair.h"

#include <string>

namespace bvh::hw {

BufferPair::BufferPair(const sc_core::sc_module_name& name, unsigned capacity)
    : sc_core::sc_module(name), m_capacity(capacity) {
    m_ram[0].resize(capacity);
    m_ram[1].resize(capacity);
}

uint32_t BufferPair::check(uint32_t addr) const {
    if (addr >= m_capacity)
        SC_REPORT_ERROR("bvh/buffer_pair", (std::string(name()) + ": address " + std::to_string(addr) +
                                            " beyond capacity " + std::to_string(m_capacity))
                                               .c_str());
    return addr;
}

}  // namespace bvh::hw
