// What a DRAM channel can report about every transaction it serves, for trace
// dumps and bandwidth plots; and the tag that names the initiator.
#pragma once

#include <tlm>

#include <cstdint>

namespace bvh::mem {

// Attached to every generic payload an initiator sends, so that the channels
// count bytes per initiator. Ids are given out by the platform.
struct InitiatorTag : tlm::tlm_extension<InitiatorTag> {
    unsigned id = 0;
    explicit InitiatorTag(unsigned i = 0) : id(i) {}
    tlm::tlm_extension_base* clone() const override { return new InitiatorTag(id); }
    void copy_from(const tlm::tlm_extension_base& e) override { id = static_cast<const InitiatorTag&>(e).id; }
};

struct TransactionRecord {
    uint64_t request_cycle = 0;  // when the initiator asked (its local time)
    uint64_t start_cycle = 0;    // first cycle on the data bus
    uint64_t end_cycle = 0;      // one past the last data cycle
    unsigned channel = 0;
    unsigned initiator = 0;
    bool write = false;
    uint64_t address = 0;  // channel-local
    uint32_t bytes = 0;
};

class TransactionSink {
public:
    virtual ~TransactionSink() = default;
    virtual void record(const TransactionRecord& r) = 0;
};

}  // namespace bvh::mem
