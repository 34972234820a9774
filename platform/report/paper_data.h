// The paper's figures and the stand-in scene map, as CMake copied them into
// the build at configure time (platform/CMakeLists.txt: from
// ../shared/paper/paper_figures.json, the one transcription of the paper that
// the scripts read too, and platform/report/paper_standins.json, the one map of
// the paper's scenes to ours). A missing file stops the configure step by name.
#pragma once

namespace bvh::report {

const char* paper_figures_json();   // paper_figures.json's text
const char* paper_standins_json();  // paper_standins.json's text
const char* paper_figures_path();   // where paper_figures.json was read from

}  // namespace bvh::report
