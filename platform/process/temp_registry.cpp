#include "process/temp_registry.h"

#include <unistd.h>
#include <atomic>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace bvh::process {

namespace {

// A run has at most five outputs open at once (--json, --tree-out and three
// trace files); 16 leaves room for a caller that writes a few more.
constexpr int kSlots = 16;
constexpr std::size_t kPathBytes = 4096;  // PATH_MAX on Linux

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
    std::atomic<int> state{kFree};
    char path[kPathBytes];
};
Slot g_slots[kSlots];
std::atomic<bool> g_installed{false};

extern "C" void remove_temps_and_reraise(int sig) {
    for (Slot& s : g_slots)
        if (s.state.load() == kLive) ::unlink(s.path);
    // SA_RESETHAND restored the default action: the raised signal ends the
    // process as the original would have, once this handler returns.
    ::raise(sig);
}

}  // namespace

void remove_temps_on_signals() {
    if (g_installed.exchange(true)) return;
    struct sigaction sa {};
    sa.sa_handler = remove_temps_and_reraise;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
        // A signal the parent ignores (nohup, a background job) stays ignored.
        struct sigaction old {};
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &sa, nullptr);
    }
}

int register_temp(const std::string& path) {
    if (path.size() >= kPathBytes) throw std::runtime_error(path + ": path too long");
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
        std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
        g_slots[i].state.store(kLive);
        return i;
    }
    throw std::runtime_error(path + ": too many output files open at once");
}

void unregister_temp(int slot) {
    if (slot >= 0 && slot < kSlots) g_slots[slot].state.store(kFree);
}

}  // namespace bvh::process
