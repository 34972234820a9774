// AddressSanitizer's record of the stack a thread runs on, kept right across
// SystemC's coroutines.
//
// SystemC 2.3.4's QuickThreads package tells ASan of a stack switch in yield()
// (__sanitizer_start_switch_fiber) but not in abort(), the switch out of a
// thread process that has returned, and it names the main coroutine's stack as
// 0 bytes at address 0. So after a simulation ASan holds as the main thread's
// stack either nothing or the stack of the last thread process that returned;
// SystemC unmaps that stack when it deletes the process (its module destroyed),
// and the address range is later reused, in part, by other mappings.
// LeakSanitizer's check at exit scans the recorded range as the main thread's
// stack: it skips the leading pages it cannot read, then reads on and dies
// ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error")
// when an unmapped page follows a mapped one, which depends on where the
// process's mappings fell (about 1 run in 30 of test_sim's
// SimHelpersTest.LazyFifoWakesABlockedWriterAndReaderAsAnScFifoDoes). SystemC
// fixed the switches after 2.3.4 (commit 1a61764c, "sc_cor_qt: support Asan
// option detect_stack_use_after_return=1"); Debian 12 ships 2.3.4.
//
// restore_asan_stack_record() puts the calling thread's real stack (from
// pthread_getattr_np) back into ASan's record when it is called on that stack,
// that is outside every SystemC process; fresh_simcontext() and
// simulate_to_end() call it, and the first fresh_simcontext() has it run again
// at exit, before the leak check. Without ASan both functions do nothing.
#pragma once

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define BVHSIM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BVHSIM_ASAN 1
#endif
#endif

#ifdef BVHSIM_ASAN
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#endif

namespace bvh::sim {

struct StackRange {
    const void* bottom = nullptr;
    std::size_t size = 0;
    bool contains(const void* p) const {
        const auto* b = static_cast<const char*>(bottom);
        const auto* q = static_cast<const char*>(p);
        return q >= b && q < b + size;
    }
};

// The stack ASan holds for the calling thread ({nullptr, 0} without ASan). It
// asks by a switch to an empty stack and back, which hands back the record it
// replaces; the record and the thread's fake stack are as they were after it.
inline StackRange asan_stack_record() {
    StackRange r;
#ifdef BVHSIM_ASAN
    void* fake = nullptr;
    __sanitizer_start_switch_fiber(&fake, nullptr, 0);
    __sanitizer_finish_switch_fiber(nullptr, &r.bottom, &r.size);
    void* none = nullptr;
    __sanitizer_start_switch_fiber(&none, r.bottom, r.size);
    __sanitizer_finish_switch_fiber(fake, nullptr, nullptr);
#endif
    return r;
}

// The calling thread's own stack, as pthread_getattr_np gives it ({nullptr, 0}
// if it cannot).
inline StackRange thread_stack() {
    StackRange r;
#ifdef BVHSIM_ASAN
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return r;
    void* base = nullptr;
    std::size_t size = 0;
    if (pthread_attr_getstack(&attr, &base, &size) == 0) r = {base, size};
    pthread_attr_destroy(&attr);
#endif
    return r;
}

// Puts the calling thread's stack back into ASan's record (see above); does
// nothing when called on another stack (a SystemC process's) or without ASan.
inline void restore_asan_stack_record() {
#ifdef BVHSIM_ASAN
    const StackRange own = thread_stack();
    if (!own.contains(__builtin_frame_address(0))) return;
    void* fake = nullptr;
    __sanitizer_start_switch_fiber(&fake, own.bottom, own.size);
    __sanitizer_finish_switch_fiber(fake, nullptr, nullptr);
#endif
}

}  // namespace bvh::sim
