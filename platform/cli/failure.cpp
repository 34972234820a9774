#include "cli/failure.h"

#include <iostream>

namespace bvh::cli {
namespace {

progress::Progress* g_progress = nullptr;  // the run's progress line, stopped before an error

}  // namespace

void set_progress_to_stop(progress::Progress* progress) { g_progress = progress; }

int fail(int code, const std::string& msg) {
    if (g_progress) g_progress->stop();
    std::cerr << "bvhsim: error: " << msg << '\n';
    return code;
}

}  // namespace bvh::cli
