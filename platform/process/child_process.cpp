#include "process/child_process.h"

#include <string.h>  // strsignal (POSIX)
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace bvh::process {

namespace {

// The child's message: one tag byte, the payload's length (8 bytes, host
// order: both ends are the same binary) and the payload. The length tells a
// whole result from one cut short by a crash mid-write.
constexpr char kResult = 'R', kError = 'E';

bool write_all(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n;
        size -= std::size_t(n);
    }
    return true;
}

bool send(int fd, char tag, const std::string& payload) {
    const uint64_t size = payload.size();
    return write_all(fd, &tag, 1) && write_all(fd, reinterpret_cast<const char*>(&size), sizeof size) &&
           write_all(fd, payload.data(), payload.size());
}

[[noreturn]] void run_child(int write_fd, const std::function<std::string()>& work) {
    std::signal(SIGTERM, SIG_DFL);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGPIPE, SIG_DFL);
    // A parent that dies (killed, or ended by its own error) takes its child
    // along, instead of leaving it simulating alone.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() == 1) ::_exit(1);  // the parent died before the line above
    bool sent = false;
    try {
        sent = send(write_fd, kResult, work());
    } catch (const std::exception& e) {
        sent = send(write_fd, kError, e.what());
    } catch (...) {
        sent = send(write_fd, kError, "an exception that is not a std::exception");
    }
    std::fflush(nullptr);  // the child's own warnings, if any
    ::_exit(sent ? 0 : 1);
}

}  // namespace

ChildProcess::ChildProcess(std::string name, const std::function<std::string()>& work) : m_name(std::move(name)) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(m_name + ": cannot make a pipe: " + std::strerror(errno));
    // Buffered output must not be written twice (once by each process).
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    m_pid = ::fork();
    if (m_pid < 0) {
        const int err = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error(m_name + ": cannot start a process: " + std::strerror(err));
    }
    if (m_pid == 0) {
        ::close(fds[0]);
        run_child(fds[1], work);
    }
    ::close(fds[1]);
    m_read_fd = fds[0];
}

ChildProcess::~ChildProcess() {
    if (m_read_fd >= 0) ::close(m_read_fd);
    if (m_pid > 0) {
        ::kill(m_pid, SIGKILL);
        while (::waitpid(m_pid, nullptr, 0) < 0 && errno == EINTR) {}
    }
}

std::string ChildProcess::wait() {
    std::string bytes;
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(m_read_fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        bytes.append(buf, std::size_t(n));
    }
    ::close(m_read_fd);
    m_read_fd = -1;
    int status = 0;
    while (::waitpid(m_pid, &status, 0) < 0) {
        if (errno != EINTR) {
            m_pid = -1;
            throw std::runtime_error(m_name + ": lost its process: " + std::strerror(errno));
        }
    }
    m_pid = -1;
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        throw std::runtime_error(m_name + " was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) +
                                 ")");
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    uint64_t size = 0;
    const std::size_t header = 1 + sizeof size;
    if (bytes.size() >= header) std::memcpy(&size, bytes.data() + 1, sizeof size);
    const bool whole = bytes.size() >= header && bytes.size() - header == size;
    if (whole && bytes[0] == kError) throw std::runtime_error(m_name + " failed: " + bytes.substr(header));
    if (code != 0 || !whole || bytes[0] != kResult)
        throw std::runtime_error(m_name + " exited with status " + std::to_string(code) +
                                 (bytes.empty() ? " and no result"
                                  : whole       ? " and no result but an error"
                                                : " and an incomplete result"));
    bytes.erase(0, header);
    return bytes;
}

}  // namespace bvh::process
