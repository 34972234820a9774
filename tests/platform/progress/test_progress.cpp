// The progress line's ticker thread and alone(): a fork() inside alone() is
// taken from a process of one thread (the second level's child hung in
// AddressSanitizer's allocator when forked beside the ticker).
#include "progress/progress.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace {

std::size_t threads_of_this_process() {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator("/proc/self/task")) n += e.is_directory() ? 1 : 0;
    return n;
}

}  // namespace

TEST(Progress, AloneRunsWithoutTheTickerThreadAndStartsItAgain) {
    const std::size_t before = threads_of_this_process();
    std::FILE* sink = std::tmpfile();
    ASSERT_NE(sink, nullptr);
    std::atomic<int> asked{0};
    {
        bvh::progress::Progress p(sink, 0.0);
        p.follow([&asked] { return std::to_string(++asked); });
        p.phase("testing");
        EXPECT_EQ(threads_of_this_process(), before + 1);  // the ticker
        std::size_t inside = 0;
        p.alone([&] { inside = threads_of_this_process(); });
        EXPECT_EQ(inside, before);
        EXPECT_EQ(threads_of_this_process(), before + 1);  // started again
        // The new ticker redraws (every 250 ms), asking for the detail again.
        const int seen = asked.load();
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (asked.load() == seen && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        EXPECT_GT(asked.load(), seen);
        // An exception inside alone() still starts the ticker again.
        EXPECT_THROW(p.alone([] { throw std::runtime_error("inside"); }), std::runtime_error);
        EXPECT_EQ(threads_of_this_process(), before + 1);
        p.stop();
        EXPECT_EQ(threads_of_this_process(), before);
        p.alone([] {});  // after stop() nothing starts again
        EXPECT_EQ(threads_of_this_process(), before);
    }
    std::fclose(sink);
}
