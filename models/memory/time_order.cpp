#include "memory/time_order.h"

#include "memory/dram_channel.h"

#include <algorithm>
#include <string>

namespace bvh::mem {

namespace {
// The one TimeOrder of the current simulation context: two would each see the
// other's pending method as activity at the current time and defer forever.
sc_core::sc_simcontext* g_context = nullptr;
const TimeOrder* g_order = nullptr;
}  // namespace

TimeOrder::TimeOrder(const sc_core::sc_module_name& name) : sc_core::sc_module(name) {
    if (g_order && g_context == sc_core::sc_get_curr_simcontext())
        SC_REPORT_ERROR("bvh/dram", (std::string(this->name()) + ": a simulation has one TimeOrder (" +
                                     g_order->name() + " exists): give every channel the same one")
                                        .c_str());
    g_context = sc_core::sc_get_curr_simcontext();
    g_order = this;
    SC_HAS_PROCESS(TimeOrder);
    SC_METHOD(step);
    sensitive << m_requested;
    dont_initialize();
}

TimeOrder::~TimeOrder() {
    if (g_order == this) g_order = nullptr, g_context = nullptr;
}

void TimeOrder::request(DramChannel& channel) {
    m_waiting.push_back(&channel);
    if (!m_armed) {
        m_armed = true;
        m_requested.notify(sc_core::SC_ZERO_TIME);
    }
}

void TimeOrder::step() {
    // A process still to run at this instant may issue a request for it:
    // look again after the next delta cycle.
    if (sc_core::sc_pending_activity_at_current_time()) {
        next_trigger(sc_core::SC_ZERO_TIME);
        return;
    }
    m_armed = false;
    std::vector<DramChannel*> round;
    round.swap(m_waiting);
    std::sort(round.begin(), round.end(),
              [](const DramChannel* a, const DramChannel* b) { return a->index() < b->index(); });
    for (DramChannel* c : round) c->serve_queue();
}

}  // namespace bvh::mem
