// Output files that appear whole or not at all: written to a temporary file
// beside the target and renamed over it on commit(). A failure (or an exception
// before commit) removes the temporary, so no half-written file is left behind;
// so does SIGTERM, SIGINT or SIGHUP once process::remove_temps_on_signals() is installed.
// A symlink is written through: the file it points to is replaced, the link
// stays. Anything else that is not a regular file (a directory, a FIFO, a
// device such as /dev/full) is refused, never replaced; so is a regular file
// the user may not write (a read-only report, mode 0444), although the rename
// could replace it.
#pragma once

#include <fstream>
#include <string>

namespace bvh::process {

// Throws std::runtime_error naming `path` and the problem when an AtomicFile
// could not be made there: the target is a directory or not a regular file,
// it is read-only, its folder does not exist or is not writable, the symlinks loop. Cheap, so
// the command checks every output before it simulates.
void check_output_path(const std::string& path);

// Whether `a` and `b` name the same file: the same real path once every
// symlink is followed (also for files that do not exist yet), or, when both
// exist, the same file through another name (a hard link, a bind mount).
// A path that cannot be resolved (a symlink loop) is the same as nothing;
// check_output_path names its problem.
bool same_file(const std::string& a, const std::string& b);

class AtomicFile {
public:
    explicit AtomicFile(std::string path);  // throws std::runtime_error naming the path
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return m_out; }
    void commit();  // throws std::runtime_error naming the path on a write error

private:
    void discard();

    std::string m_path;    // as given, for messages
    std::string m_target;  // after the symlinks
    std::string m_tmp;
    std::ofstream m_out;
    int m_slot = -1;  // in the signal handler's registry
    bool m_done = false;
};

}  // namespace bvh::process
