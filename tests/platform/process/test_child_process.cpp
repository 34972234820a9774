// A child process hands its bytes back whole, and every other way it can end
// (an exception, an exit without a result, a signal) comes back named.
#include "process/child_process.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <stdexcept>
#include <string>

using bvh::process::ChildProcess;

namespace {

std::string error_of(ChildProcess& c) {
    try {
        c.wait();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(ChildProcess, ReturnsTheChildsBytesWhole) {
    // Larger than a pipe's buffer, with every byte value, so a short read or a
    // text-mode mangling would show.
    std::string big(3 << 20, '\0');
    for (std::size_t i = 0; i < big.size(); ++i) big[i] = char(i * 7 + (i >> 13));
    ChildProcess c("the test child", [&] { return big; });
    EXPECT_GT(c.pid(), 0);
    EXPECT_NE(c.pid(), ::getpid());
    EXPECT_EQ(c.wait(), big);
}

TEST(ChildProcess, RunsInAnotherAddressSpace) {
    int shared = 1;
    ChildProcess c("the test child", [&] {
        shared = 2;  // the child's copy only
        return std::to_string(shared);
    });
    EXPECT_EQ(c.wait(), "2");
    EXPECT_EQ(shared, 1);
}

TEST(ChildProcess, AnExceptionInTheChildIsNamed) {
    ChildProcess c("the detailed level", []() -> std::string { throw std::runtime_error("Error: (E529) bad wait"); });
    EXPECT_EQ(error_of(c), "the detailed level failed: Error: (E529) bad wait");
}

TEST(ChildProcess, AnExitWithoutAResultIsNamed) {
    ChildProcess c("the detailed level", []() -> std::string { ::_exit(5); });
    EXPECT_EQ(error_of(c), "the detailed level exited with status 5 and no result");
}

TEST(ChildProcess, ACrashIsNamedBySignal) {
    ChildProcess c("the detailed level", []() -> std::string {
        std::signal(SIGSEGV, SIG_DFL);  // no core-dump handler of the test runner
        ::raise(SIGSEGV);
        return "unreachable";
    });
    EXPECT_EQ(error_of(c), "the detailed level was killed by signal 11 (Segmentation fault)");
}

TEST(ChildProcess, AChildNotWaitedForIsKilledAndReaped) {
    pid_t pid = 0;
    {
        ChildProcess c("a slow child", []() -> std::string {
            ::sleep(60);
            return "late";
        });
        pid = c.pid();
        ASSERT_EQ(::kill(pid, 0), 0);  // running
    }
    // Reaped by the destructor: no such child is left to wait for.
    EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
    EXPECT_EQ(::kill(pid, 0), -1);
}
