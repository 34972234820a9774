#include "sc_report_hook.h"

#include <systemc>

#include <set>

namespace bvh::test {
namespace {

struct HookState {
    bool active = false;
    sc_core::sc_report_handler_proc previous = nullptr;
    std::set<std::string> expected;  // message types the current test provokes
};

HookState& state() {
    static HookState s;
    return s;
}

const char* severity_name(sc_core::sc_severity s) {
    switch (s) {
        case sc_core::SC_WARNING: return "warning";
        case sc_core::SC_ERROR: return "error";
        case sc_core::SC_FATAL: return "fatal";
        default: return "info";
    }
}

void report_hook(const sc_core::sc_report& report, const sc_core::sc_actions& actions) {
    HookState& s = state();
    // A report whose actions a test set to SC_DO_NOTHING was silenced on
    // purpose (test::ScopedReportActions): expected too.
    if (report.get_severity() >= sc_core::SC_WARNING && actions != sc_core::SC_DO_NOTHING &&
        s.expected.count(report.get_msg_type()) == 0)
        ADD_FAILURE() << "unexpected SystemC " << severity_name(report.get_severity()) << " (" << report.get_msg_type()
                      << "): " << report.get_msg();
    // Then as before: the default handler prints, caches and throws.
    (s.previous ? s.previous : &sc_core::sc_report_handler::default_handler)(report, actions);
}

}  // namespace

void expect_sc_reports(const std::string& msg_type) { state().expected.insert(msg_type); }

void ScReportHook::OnTestStart(const ::testing::TestInfo&) {
    HookState& s = state();
    s.expected.clear();
    s.previous = sc_core::sc_report_handler::set_handler(&report_hook);
    s.active = true;
}

void ScReportHook::OnTestEnd(const ::testing::TestInfo&) {
    HookState& s = state();
    if (!s.active) return;
    sc_core::sc_report_handler::set_handler(s.previous);
    s.active = false;
    s.expected.clear();
}

}  // namespace bvh::test
