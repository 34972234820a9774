// How bvhsim ends a run that failed: the message on stderr, after the
// progress line is stopped, and the exit code. The codes, one per kind of
// failure (the README's "Usage" says the same):
//   0 success, 1 a bad command line, 2 bad input (scene, parameters),
//   3 a build that failed its own checks (or an unexpected error),
//   4 an output file that could not be written.
#pragma once

#include "progress/progress.h"

#include <string>

namespace bvh::cli {

// Prints "bvhsim: error: MSG" and returns `code`, for `return fail(...)`.
int fail(int code, const std::string& msg);

// The run's progress line, stopped by fail() before it prints (nullptr: none).
void set_progress_to_stop(progress::Progress* progress);

}  // namespace bvh::cli
