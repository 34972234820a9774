// Every SystemC report of severity warning, error or fatal that a test did
// not ask for fails that test (VCML's test main does the same): a unit that
// reports an error its caller swallows, or a warning nobody reads, shows up
// as a failure naming the report. sc_test_main.cpp installs the hook around
// every test of the SystemC test binaries and puts the previous handler back
// after each.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace bvh::test {

// The current test provokes reports of this message type (e.g. "bvh/dram")
// on purpose: they are passed on as usual but are not failures. Until the
// end of the test.
void expect_sc_reports(const std::string& msg_type);

// Installs the hook when a test starts, removes it when the test ends.
class ScReportHook : public ::testing::EmptyTestEventListener {
public:
    void OnTestStart(const ::testing::TestInfo& test) override;
    void OnTestEnd(const ::testing::TestInfo& test) override;
};

}  // namespace bvh::test
