// Work run in a forked child process, its result handed back through a pipe.
// `--fidelity both` runs its second level this way beside the first: SystemC
// keeps one simulation context per process (its kernel state and coroutines
// are globals), so two simulations can only run at once in two processes.
//
// The child inherits the parent's memory (the loaded scene, copy-on-write),
// resets SIGTERM and SIGINT to their default action (the parent's handler
// would remove the parent's temporary outputs), dies with its parent
// (PR_SET_PDEATHSIG), and ends with _exit(): no atexit handler, no static
// destructor and no output of the parent's runs in it. How the child ended
// (a result, an exception, an exit status, a signal) comes back by name.
#pragma once

#include <sys/types.h>
#include <functional>
#include <string>

namespace bvh::process {

class ChildProcess {
public:
    // Forks and runs `work` in the child; its bytes are the child's result.
    // `name` names the child in every message ("the detailed level").
    // Throws std::runtime_error when the pipe or the fork fails.
    ChildProcess(std::string name, const std::function<std::string()>& work);
    ~ChildProcess();  // a child not waited for is killed (SIGKILL) and reaped
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // Waits for the child and returns its bytes. Throws std::runtime_error
    // naming the child and how it ended otherwise: "the detailed level failed:
    // MESSAGE" (an exception in `work`), "... was killed by signal 11
    // (Segmentation fault)", "... exited with status 1 and no result".
    std::string wait();

    pid_t pid() const { return m_pid; }

private:
    std::string m_name;
    pid_t m_pid = -1;
    int m_read_fd = -1;
};

}  // namespace bvh::process
