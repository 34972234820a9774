#include "report/atomic_file.h"

#include <cstdio>
#include <stdexcept>
#include <unistd.h>

namespace bvh::report {

AtomicFile::AtomicFile(std::string path)
    : m_path(std::move(path)), m_tmp(m_path + ".tmp" + std::to_string(::getpid())) {
    m_out.open(m_tmp, std::ios::binary | std::ios::trunc);
    if (!m_out) throw std::runtime_error(m_path + ": cannot open for writing");
}

AtomicFile::~AtomicFile() {
    if (!m_done) {
        m_out.close();
        std::remove(m_tmp.c_str());
    }
}

void AtomicFile::commit() {
    m_out.flush();
    const bool ok = static_cast<bool>(m_out);
    m_out.close();
    if (!ok || std::rename(m_tmp.c_str(), m_path.c_str()) != 0) {
        std::remove(m_tmp.c_str());
        m_done = true;
        throw std::runtime_error(m_path + ": write failed");
    }
    m_done = true;
}

}  // namespace bvh::report
