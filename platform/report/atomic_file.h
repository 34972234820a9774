// Output files that appear whole or not at all: written to a temporary file
// beside the target and renamed over it on commit(). A failure (or an exception
// before commit) removes the temporary, so no half-written file is left behind.
#pragma once

#include <fstream>
#include <string>

namespace bvh::report {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);  // throws std::runtime_error naming the path
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return m_out; }
    void commit();  // throws std::runtime_error naming the path on a write error

private:
    std::string m_path, m_tmp;
    std::ofstream m_out;
    bool m_done = false;
};

}  // namespace bvh::report
