#include "progress/progress.h"

namespace bvh::progress {

namespace {
// Often enough to look alive, rarely enough to cost nothing.
constexpr std::chrono::milliseconds kRedraw{250};
}  // namespace

Progress::Progress(std::FILE* out, double delay_seconds)
    : m_out(out), m_delay(delay_seconds), m_ticker([this] { tick(); }) {}

Progress::~Progress() { stop(); }

void Progress::stop() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_stopped) return;
        m_stopped = true;
        clear_locked();
    }
    m_wake.notify_all();
    if (m_ticker.joinable()) m_ticker.join();
}

void Progress::park() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_parked = true;
    }
    m_wake.notify_all();
    if (m_ticker.joinable()) m_ticker.join();
}

void Progress::resume() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_parked = false;
    if (!m_stopped && !m_ticker.joinable()) m_ticker = std::thread([this] { tick(); });
}

void Progress::phase(const std::string& name, const std::string& level) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_phase = name;
    m_level = level;
    m_detail = m_follow ? m_follow() : std::string();
    draw_locked();  // at once, so even a short phase is named
}

void Progress::follow(std::function<std::string()> detail) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_follow = std::move(detail);
}

void Progress::clear() {
    std::lock_guard<std::mutex> lock(m_mutex);
    clear_locked();
}

void Progress::tick() {
    std::unique_lock<std::mutex> lock(m_mutex);
    while (!m_stopped && !m_parked) {
        m_wake.wait_for(lock, kRedraw);
        if (m_stopped || m_parked) break;
        if (m_follow) m_detail = m_follow();
        draw_locked();
    }
}

void Progress::draw_locked() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count();
    if (m_stopped || m_phase.empty() || wall < m_delay) return;
    char elapsed[32];
    std::snprintf(elapsed, sizeof elapsed, "%.1f s", wall);
    std::string line = "bvhsim: " + m_phase;
    if (!m_level.empty()) line += " (" + m_level + " level)";
    if (!m_detail.empty()) line += ": " + m_detail;
    line += ", " + std::string(elapsed);
    const std::size_t shown = line.size();
    if (shown < m_drawn) line.append(m_drawn - shown, ' ');  // overwrite a longer line
    std::fprintf(m_out, "\r%s", line.c_str());
    std::fflush(m_out);
    m_drawn = shown;
}

void Progress::clear_locked() {
    if (!m_drawn) return;
    std::fprintf(m_out, "\r%s\r", std::string(m_drawn, ' ').c_str());
    std::fflush(m_out);
    m_drawn = 0;
}

}  // namespace bvh::progress
