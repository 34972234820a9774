// Reading a unit's FIFO inputs in whatever order tokens come, without blocking
// on any one of them: drain each input into a callback, and when none had data
// wait for a token at any input: on the or-list of every input's
// data_written_event, made once, or, for a thread that waits for its many
// inputs once per token (the main control, the tree writer), through static
// sensitivity to them and a plain wait(), which registers the thread with no
// event per wait. The main control, the node collector, the upper control, the
// work dispatcher and the tree writer read their inputs this way.
#pragma once

#include <systemc>

#include <type_traits>

namespace bvh::sim {

// Reads the tokens waiting in `in` one by one into `take`; a `take` that returns
// bool stops the reading by returning false (after it took that token).
// Returns whether anything was read.
template <class T, class Take>
bool drain(sc_core::sc_fifo_in<T>& in, Take&& take) {
    if (in->num_available() == 0) return false;  // the common case, without a token's construction
    bool got = false;
    T x;
    while (in->nb_read(x)) {
        got = true;
        if constexpr (std::is_same_v<std::invoke_result_t<Take&, const T&>, bool>) {
            if (!take(static_cast<const T&>(x))) break;
        } else {
            take(static_cast<const T&>(x));
        }
    }
    return got;
}

// Makes the process being declared statically sensitive to a token's arrival
// at `in` (call after SC_THREAD, in the constructor); wait() then waits for one.
template <class T>
void sensitive_to_tokens(sc_core::sc_sensitive& s, sc_core::sc_fifo_in<T>& in) {
    s << in.data_written();
}
template <class T>
void sensitive_to_tokens(sc_core::sc_sensitive& s, sc_core::sc_vector<sc_core::sc_fifo_in<T>>& ins) {
    for (auto& in : ins) s << in.data_written();
}

// The or-list of the data_written_events of a unit's inputs. Filled in the
// unit's process (the ports are bound by then), once.
class InputWait {
public:
    template <class T>
    InputWait& operator<<(sc_core::sc_fifo_in<T>& in) {
        m_any |= in->data_written_event();
        return *this;
    }
    template <class T>
    InputWait& operator<<(sc_core::sc_vector<sc_core::sc_fifo_in<T>>& ins) {
        for (auto& in : ins) *this << in;
        return *this;
    }
    void wait() const { sc_core::wait(m_any); }  // until a token arrives at any input

private:
    sc_core::sc_event_or_list m_any;
};

}  // namespace bvh::sim
