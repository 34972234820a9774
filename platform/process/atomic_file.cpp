#include "process/atomic_file.h"

#include "process/temp_registry.h"
#include "scenes/printable_text.h"

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace bvh::process {

namespace fs = std::filesystem;

namespace {

// Linux's own limit on the symlinks followed in one lookup (ELOOP).
constexpr int kMaxSymlinkHops = 40;

// The file a write to `path` lands in: `path` itself, or the end of its chain
// of symlinks (a relative link is relative to the folder of the link).
fs::path follow_symlinks(const std::string& path) {
    fs::path p = path;
    for (int hops = 0;; ++hops) {
        std::error_code ec;
        if (fs::symlink_status(p, ec).type() != fs::file_type::symlink) return p;
        if (hops == kMaxSymlinkHops) throw std::runtime_error(path + ": too many levels of symbolic links");
        const fs::path next = fs::read_symlink(p, ec);
        if (ec) throw std::runtime_error(path + ": cannot read the symbolic link " + p.string());
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
}

// Throws when something that is not a regular file sits at `target`.
void refuse_non_regular(const std::string& path, const fs::path& target) {
    std::error_code ec;
    const fs::file_type t = fs::status(target, ec).type();
    if (t == fs::file_type::not_found || t == fs::file_type::regular) return;
    throw std::runtime_error(path + ": is " + std::string(scenes::file_kind(t)) +
                             ", not a regular file; bvhsim writes its outputs to regular files only");
}

// Throws when `target` is a file the user may not write (no write permission
// for them, or none for anybody: a read-only file, also when root runs us, who
// could write it anyway). The rename would replace it all the same, so the
// permission is checked here rather than left to the rename.
void refuse_read_only(const std::string& path, const fs::path& target) {
    std::error_code ec;
    const fs::file_status st = fs::status(target, ec);
    if (st.type() != fs::file_type::regular) return;
    const fs::perms write = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
    if ((st.permissions() & write) != fs::perms::none && ::access(target.c_str(), W_OK) == 0) return;
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", unsigned(st.permissions() & fs::perms::mask));
    throw std::runtime_error(path + ": is read-only (mode " + mode +
                             "); bvhsim does not replace a file you cannot write");
}

}  // namespace

void check_output_path(const std::string& path) {
    if (path.empty()) throw std::runtime_error("an output path is empty");
    const fs::path target = follow_symlinks(path);
    refuse_non_regular(path, target);
    refuse_read_only(path, target);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (st.type() == fs::file_type::not_found)
        throw std::runtime_error(path + ": cannot open for writing: the folder " + dir.string() + " does not exist");
    if (st.type() != fs::file_type::directory)
        throw std::runtime_error(path + ": cannot open for writing: " + dir.string() + " is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw std::runtime_error(path + ": cannot open for writing: the folder " + dir.string() + " is not writable");
}

bool same_file(const std::string& a, const std::string& b) {
    if (a.empty() || b.empty()) return false;
    std::error_code ec;
    auto real = [&ec](const std::string& p) {
        try {
            return fs::weakly_canonical(fs::absolute(follow_symlinks(p)), ec);
        } catch (const std::runtime_error&) {  // a symlink loop
            return fs::path();
        }
    };
    const fs::path ra = real(a), rb = real(b);
    if (ra.empty() || rb.empty()) return false;
    if (ra == rb) return true;
    return fs::exists(ra, ec) && fs::exists(rb, ec) && fs::equivalent(ra, rb, ec);
}

AtomicFile::AtomicFile(std::string path) : m_path(std::move(path)) {
    check_output_path(m_path);
    m_target = follow_symlinks(m_path).string();
    m_tmp = m_target + ".tmp" + std::to_string(::getpid());
    m_slot = register_temp(m_tmp);  // before the file exists, so a signal never misses it
    m_out.open(m_tmp, std::ios::binary | std::ios::trunc);
    if (!m_out) {
        unregister_temp(m_slot);
        throw std::runtime_error(m_path + ": cannot open for writing");
    }
}

AtomicFile::~AtomicFile() {
    if (!m_done) discard();
}

void AtomicFile::discard() {
    m_out.close();
    std::remove(m_tmp.c_str());
    unregister_temp(m_slot);
    m_done = true;
}

void AtomicFile::commit() {
    m_out.flush();
    const bool ok = static_cast<bool>(m_out);
    m_out.close();
    if (!ok) {
        discard();
        throw std::runtime_error(m_path + ": write failed");
    }
    try {
        refuse_non_regular(m_path, m_target);  // it may have appeared during the run
        refuse_read_only(m_path, m_target);
    } catch (...) {
        discard();
        throw;
    }
    if (std::rename(m_tmp.c_str(), m_target.c_str()) != 0) {
        discard();
        throw std::runtime_error(m_path + ": write failed (cannot rename the temporary file)");
    }
    unregister_temp(m_slot);
    m_done = true;
}

}  // namespace bvh::process
