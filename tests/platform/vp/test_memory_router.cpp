// The platform's memory map alone: each access reaches the one target whose
// region holds it, with the address made local and given back afterwards;
// anything else is an address error, and overlapping regions are refused.
#include "sc_fixture.h"
#include "sc_report_hook.h"
#include "vp/memory_router.h"

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <functional>

using namespace bvh;

namespace {

// Records the local address of every access and adds its own latency.
struct Target : sc_core::sc_module {
    tlm_utils::simple_target_socket<Target> socket{"socket"};
    std::vector<uint64_t> seen;
    unsigned debug_accesses = 0;
    explicit Target(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
        socket.register_b_transport(this, &Target::b_transport);
        socket.register_transport_dbg(this, &Target::transport_dbg);
    }
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
        seen.push_back(gp.get_address());
        delay += sc_core::sc_time(5, sc_core::SC_NS);
        gp.set_response_status(tlm::TLM_OK_RESPONSE);
    }
    unsigned transport_dbg(tlm::tlm_generic_payload& gp) {
        seen.push_back(gp.get_address());
        ++debug_accesses;
        return gp.get_data_length();
    }
};

struct Bench : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Bench> socket{"socket"};
    vp::MemoryRouter router{"router"};
    Target dram{"dram"}, regs{"regs"};

    explicit Bench(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
        socket.bind(router.target_socket);
        router.initiator_socket.bind(dram.socket);  // index 0
        router.initiator_socket.bind(regs.socket);  // index 1
        router.map(0x1000, 0x1000, 0, "dram");
        router.map(0x8000, 0x100, 1, "regs");
        SC_HAS_PROCESS(Bench);
        SC_THREAD(run);
    }
    // The accesses, from a process: the sockets are bound at the end of elaboration.
    std::function<void(Bench&)> script;
    void run() {
        if (script) script(*this);
    }
    struct Result {
        tlm::tlm_response_status status;
        uint64_t address_after;
        sc_core::sc_time delay;
    };
    // A read of `len` (at most 64) bytes at `addr`.
    void read_payload(tlm::tlm_generic_payload& gp, uint64_t addr, unsigned len) {
        gp.set_command(tlm::TLM_READ_COMMAND);
        gp.set_address(addr);
        gp.set_data_ptr(m_data);
        gp.set_data_length(len);
        gp.set_streaming_width(len);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    }
    Result access(uint64_t addr, unsigned len) {
        tlm::tlm_generic_payload gp;
        read_payload(gp, addr, len);
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(gp, delay);
        return {gp.get_response_status(), gp.get_address(), delay};
    }
    unsigned debug(uint64_t addr, unsigned len) {
        tlm::tlm_generic_payload gp;
        read_payload(gp, addr, len);
        return socket->transport_dbg(gp);
    }

private:
    uint8_t m_data[64] = {};
};

using MemoryRouterTest = test::ScTest;

}  // namespace

TEST_F(MemoryRouterTest, DecodesToTheRegionsTargetWithALocalAddress) {
    Bench b("bench");
    Bench::Result first{}, last{}, reg{};
    b.script = [&](Bench& x) {
        first = x.access(0x1000, 4);
        last = x.access(0x1FC0, 64);  // the region's last 64 bytes
        reg = x.access(0x8010, 4);
    };
    sc_core::sc_start();
    EXPECT_EQ(first.status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(last.status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(reg.status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.dram.seen, (std::vector<uint64_t>{0x0, 0xFC0}));
    EXPECT_EQ(b.regs.seen, (std::vector<uint64_t>{0x10}));
    // The initiator gets its own address back, and only the target's latency.
    EXPECT_EQ(last.address_after, 0x1FC0u);
    EXPECT_EQ(reg.address_after, 0x8010u);
    EXPECT_EQ(reg.delay, sc_core::sc_time(5, sc_core::SC_NS));
    EXPECT_EQ(b.router.unmapped(), 0u);
}

TEST_F(MemoryRouterTest, UnmappedOrStraddlingAccessesAreAddressErrors) {
    Bench b("bench");
    b.script = [](Bench& x) {
        EXPECT_EQ(x.access(0x0FFC, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);  // below the first region
        EXPECT_EQ(x.access(0x1FFC, 8).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);  // runs past its end
        EXPECT_EQ(x.access(0x2000, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);  // between the regions
        EXPECT_EQ(x.access(0x8100, 4).status, tlm::TLM_ADDRESS_ERROR_RESPONSE);  // just past the registers
    };
    sc_core::sc_start();
    EXPECT_EQ(b.router.unmapped(), 4u);
    EXPECT_TRUE(b.dram.seen.empty());
    EXPECT_TRUE(b.regs.seen.empty());
}

TEST_F(MemoryRouterTest, DebugAccessesAreRoutedTheSameWay) {
    Bench b("bench");
    b.script = [](Bench& x) {
        EXPECT_EQ(x.debug(0x1800, 16), 16u);
        EXPECT_EQ(x.debug(0x3000, 16), 0u);  // unmapped: nothing transferred
    };
    sc_core::sc_start();
    EXPECT_EQ(b.dram.debug_accesses, 1u);
    EXPECT_EQ(b.dram.seen, (std::vector<uint64_t>{0x800}));
    // Debug accesses are not counted as the model's unmapped accesses.
    EXPECT_EQ(b.router.unmapped(), 0u);
}

TEST_F(MemoryRouterTest, OverlappingRegionsAreRefusedByName) {
    Bench b("bench");
    test::expect_sc_reports("bvh/router");
    const test::ScopedReportActions throw_errors(sc_core::SC_ERROR, sc_core::SC_THROW);
    try {
        b.router.map(0x1F00, 0x200, 1, "scratch");
        FAIL() << "an overlapping region was accepted";
    } catch (const sc_core::sc_report& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("bench.router: scratch overlaps dram"), std::string::npos) << m;
    }
    // Touching regions do not overlap.
    b.router.map(0x2000, 0x100, 1, "after dram");
    tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
    b.script = [&](Bench& x) { status = x.access(0x2000, 4).status; };
    sc_core::sc_start();
    EXPECT_EQ(status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.regs.seen, (std::vector<uint64_t>{0x0}));
}
