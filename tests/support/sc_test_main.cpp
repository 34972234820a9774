// Entry point of the SystemC test binaries. libsystemc.so brings its own main()
// that calls sc_main(); ours takes precedence and runs GoogleTest directly,
// because every simulation in these tests elaborates its own fresh simulation
// context (hw::run_subtree and friends). sc_main must still exist for the link.
// Every test runs under the report hook (sc_report_hook.h): an unexpected
// SystemC warning, error or fatal fails it.
#include "sc_report_hook.h"

#include <gtest/gtest.h>
#include <systemc>  // declares sc_main with C linkage

int sc_main(int, char**) { return 0; }

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::UnitTest::GetInstance()->listeners().Append(new bvh::test::ScReportHook);
    return RUN_ALL_TESTS();
}
