#include "process/atomic_file.h"
#include "process/temp_registry.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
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
        bvh::process::AtomicFile f((d / "out.txt").string());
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
        bvh::process::AtomicFile f((d / "out.txt").string());
        f.stream() << "half";
    }
    EXPECT_TRUE(fs::is_empty(d));
    fs::remove_all(d);
}

TEST(AtomicFile, UnwritablePathNamesThePath) {
    try {
        bvh::process::AtomicFile f("/nonexistent-dir/x.json");
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.json"), std::string::npos);
    }
}

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string error_of(const std::string& path) {
    try {
        bvh::process::AtomicFile f(path);
        f.stream() << "x";
        f.commit();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}
}  // namespace

TEST(AtomicFile, WritesThroughASymlinkToItsTarget) {
    const fs::path d = fresh_dir("symlink");
    fs::create_directories(d / "real");
    { std::ofstream(d / "real" / "out.json") << "old"; }
    fs::create_symlink("real/out.json", d / "link.json");  // relative to the link's folder
    {
        bvh::process::AtomicFile f((d / "link.json").string());
        f.stream() << "new";
        f.commit();
    }
    EXPECT_TRUE(fs::is_symlink(d / "link.json"));
    EXPECT_EQ(slurp(d / "real" / "out.json"), "new");
    EXPECT_EQ(std::distance(fs::directory_iterator(d / "real"), fs::directory_iterator{}), 1);  // no temporary left
    // A dangling link is written through too: its target appears.
    fs::create_symlink("real/fresh.json", d / "dangling.json");
    {
        bvh::process::AtomicFile f((d / "dangling.json").string());
        f.stream() << "fresh";
        f.commit();
    }
    EXPECT_TRUE(fs::is_symlink(d / "dangling.json"));
    EXPECT_EQ(slurp(d / "real" / "fresh.json"), "fresh");
    fs::remove_all(d);
}

TEST(AtomicFile, RefusesAFifoAndLeavesItAFifo) {
    const fs::path d = fresh_dir("fifo");
    ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0600), 0);
    const std::string e = error_of((d / "pipe").string());
    EXPECT_NE(e.find((d / "pipe").string() + ": is a FIFO"), std::string::npos) << e;
    EXPECT_TRUE(fs::is_fifo(d / "pipe"));
    // Through a symlink too.
    fs::create_symlink(d / "pipe", d / "to_pipe");
    EXPECT_NE(error_of((d / "to_pipe").string()).find("is a FIFO"), std::string::npos);
    EXPECT_TRUE(fs::is_fifo(d / "pipe"));
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 2);
    fs::remove_all(d);
}

TEST(AtomicFile, RefusesADirectoryAndADevice) {
    const fs::path d = fresh_dir("dir");
    fs::create_directories(d / "sub");
    EXPECT_NE(error_of((d / "sub").string()).find("sub: is a directory"), std::string::npos);
    EXPECT_TRUE(fs::is_directory(d / "sub"));
    EXPECT_TRUE(fs::is_empty(d / "sub"));
    // /dev/null is a character device (safe to name: it is refused before anything is opened).
    EXPECT_NE(error_of("/dev/null").find("/dev/null: is a device"), std::string::npos);
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    fs::remove_all(d);
}

// A report the user made read-only stays as it is, though its folder is
// writable and the rename could replace it (issue 21 item 14); through a
// symlink too. The check holds for root as well: no write bit is read-only.
TEST(AtomicFile, RefusesToReplaceAReadOnlyFile) {
    const fs::path d = fresh_dir("readonly");
    { std::ofstream(d / "report.json") << "keep"; }
    fs::permissions(d / "report.json", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const std::string e = error_of((d / "report.json").string());
    EXPECT_NE(e.find((d / "report.json").string() + ": is read-only (mode 0444)"), std::string::npos) << e;
    try {
        bvh::process::check_output_path((d / "report.json").string());
        FAIL() << "expected an error";
    } catch (const std::runtime_error& x) {
        EXPECT_NE(std::string(x.what()).find("is read-only"), std::string::npos) << x.what();
    }
    fs::create_symlink("report.json", d / "link.json");
    EXPECT_NE(error_of((d / "link.json").string()).find("link.json: is read-only"), std::string::npos);
    EXPECT_EQ(slurp(d / "report.json"), "keep");
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 2);  // no temporary left
    // A file made read-only during the run (after the check) is not replaced either.
    {
        { std::ofstream(d / "late.json") << "late"; }
        bvh::process::AtomicFile f((d / "late.json").string());
        f.stream() << "new";
        fs::permissions(d / "late.json", fs::perms::owner_read);
        EXPECT_THROW(f.commit(), std::runtime_error);
    }
    EXPECT_EQ(slurp(d / "late.json"), "late");
    // Writable again: replaced as any other report.
    fs::permissions(d / "report.json", fs::perms::owner_write, fs::perm_options::add);
    EXPECT_EQ(error_of((d / "report.json").string()), "");
    EXPECT_EQ(slurp(d / "report.json"), "x");
    fs::remove_all(d);
}

TEST(AtomicFile, CheckNamesTheMissingOrWrongFolder) {
    const fs::path d = fresh_dir("check");
    EXPECT_NO_THROW(bvh::process::check_output_path((d / "ok.json").string()));
    EXPECT_TRUE(fs::is_empty(d));  // checking writes nothing
    try {
        bvh::process::check_output_path((d / "nodir" / "x.json").string());
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("nodir does not exist"), std::string::npos) << e.what();
    }
    { std::ofstream(d / "plain") << "x"; }
    try {
        bvh::process::check_output_path((d / "plain" / "x.json").string());
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("plain is not a folder"), std::string::npos) << e.what();
    }
    fs::create_symlink("loop_b", d / "loop_a");
    fs::create_symlink("loop_a", d / "loop_b");
    try {
        bvh::process::check_output_path((d / "loop_a").string());
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("too many levels of symbolic links"), std::string::npos) << e.what();
    }
    fs::remove_all(d);
}

// A child process opens an output, then is killed by SIGTERM, SIGINT or
// SIGHUP (a closed terminal): the handler removes the temporary and the child
// still dies of that signal.
TEST(AtomicFile, ASignalRemovesTheTemporary) {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
        const fs::path d = fresh_dir("signal");
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            std::signal(sig, SIG_DFL);  // as a terminal's job has it, even under nohup
            bvh::process::remove_temps_on_signals();
            bvh::process::AtomicFile f((d / "out.json").string());
            f.stream() << "partial" << std::flush;
            ::raise(sig);
            ::_exit(0);  // not reached: the signal ends the child
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
        EXPECT_TRUE(fs::is_empty(d)) << "a temporary was left behind after signal " << sig;
        fs::remove_all(d);
    }
}
