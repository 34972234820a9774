// Serves the timed requests of a simulation's DRAM channels in simulated-time
// order (the detailed level's rule, DESIGN.md "Memory"), whatever order the
// SystemC kernel runs the initiators' processes in and however far an
// initiator has run ahead of simulation time.
//
// A channel that has one (DramChannel::set_time_order) does not serve a
// request when it arrives: the initiator's thread first waits until the
// request's own time (its annotated delay), then the request waits in the
// channel's queue until the end of that time step, when no process can still
// issue a request for it (sc_pending_activity_at_current_time() is false).
// Then every channel with requests serves them, channel by channel in index
// order, each queue sorted by initiator id (InitiatorTag). An initiator's
// thread waits until its request is served (LT: the response carries the
// timing), so a round holds one request per initiator; one released may issue
// another request of the same instant, which is served in the next round of
// that instant, after every request of the round before (the tie rule: round,
// then initiator id; one tag per process, or it is an error). A process that
// waits on delta cycles alone (wait(SC_ZERO_TIME) in a loop) beside it would
// keep the time step from ending: the model has none.
//
// The cost: a thread switch per request and a delta cycle per round, which is
// why the transaction level keeps the arrival order (DramChannel without a
// TimeOrder) and reports its error against this level instead.
#pragma once

#include <systemc>

#include <vector>

namespace bvh::mem {

class DramChannel;

class TimeOrder : public sc_core::sc_module {
public:
    // One per simulation context (a second is an error: two would defer to
    // each other forever); every time-ordered channel shares it.
    explicit TimeOrder(const sc_core::sc_module_name& name);
    ~TimeOrder() override;
    // A channel with requests waiting for this time step's end.
    void request(DramChannel& channel);

private:
    void step();

    std::vector<DramChannel*> m_waiting;  // channels with a queue, served in index order
    sc_core::sc_event m_requested;
    bool m_armed = false;
};

}  // namespace bvh::mem
