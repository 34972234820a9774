#include "report/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const char* name) {
    const fs::path d = fs::temp_directory_path() / (std::string("bvhsim_") + name + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}
}  // namespace

TEST(AtomicFile, CommitWritesTheWholeFile) {
    const fs::path d = fresh_dir("commit");
    {
        bvh::report::AtomicFile f((d / "out.txt").string());
        f.stream() << "hello";
        f.commit();
    }
    std::ifstream in(d / "out.txt");
    std::string s;
    in >> s;
    EXPECT_EQ(s, "hello");
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 1);
    fs::remove_all(d);
}

TEST(AtomicFile, NoCommitLeavesNothing) {
    const fs::path d = fresh_dir("abandon");
    {
        bvh::report::AtomicFile f((d / "out.txt").string());
        f.stream() << "half";
    }
    EXPECT_TRUE(fs::is_empty(d));
    fs::remove_all(d);
}

TEST(AtomicFile, UnwritablePathNamesThePath) {
    try {
        bvh::report::AtomicFile f("/nonexistent-dir/x.json");
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.json"), std::string::npos);
    }
}
