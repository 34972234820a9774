// The progress line of a run on stderr: the phase (loading scene, upload,
// build, traversal, sweep build...), the fidelity level and what the phase has
// done so far, redrawn in place. A ticker thread redraws it with the elapsed
// time, so it keeps moving while a phase is one long call (the scene load, the
// sweep build). It appears only once the run has taken `delay_seconds`, so
// short runs print nothing; the command enables it on a terminal only.
// During a simulation the detail comes from `follow`: a function the ticker
// calls at each redraw, which reads counters the model stores
// (sim/run_progress.h), so the display adds no process to the simulation.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace bvh::progress {

class Progress {
public:
    Progress(std::FILE* out, double delay_seconds);
    ~Progress();  // stops the ticker and clears the line
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // A new phase; `level` names the fidelity level when the phase has one.
    void phase(const std::string& name, const std::string& level = {});
    // The detail from now on, asked for at each redraw (on the ticker's thread:
    // `detail` must only read what is safe to read from another thread); an
    // empty function stops it.
    void follow(std::function<std::string()> detail);
    // Clears the line, so other stderr output (a warning) starts on a clean line.
    void clear();
    void stop();  // ends the ticker and clears the line; nothing is drawn after
    // Runs `f` with the ticker's thread ended and joined, then starts it again:
    // a fork() inside `f` is taken from a process of one thread, so the child
    // inherits no lock another thread held (the line's, the C library's, or
    // AddressSanitizer's allocator's, which GCC 12's has no fork handler for: a
    // child forked beside the ticker hung in its allocator under ASan).
    template <class F>
    void alone(F&& f) {
        park();
        try {
            f();
        } catch (...) {
            resume();
            throw;
        }
        resume();
    }

private:
    void park();    // ends the ticker's thread (the line stays)
    void resume();  // starts it again, unless stopped
    void tick();
    void draw_locked();
    void clear_locked();

    std::FILE* m_out;
    const double m_delay;
    const std::chrono::steady_clock::time_point m_t0 = std::chrono::steady_clock::now();
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::string m_phase, m_level, m_detail;
    std::function<std::string()> m_follow;
    std::size_t m_drawn = 0;  // characters on the line now
    bool m_stopped = false;
    bool m_parked = false;  // the ticker's thread is to end, for alone()
    std::thread m_ticker;
};

}  // namespace bvh::progress
