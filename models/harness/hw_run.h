// Runs the whole builder on a scene (HwBuilder: the component with its DRAM
// channels) and gathers what it reports (results/hw_results.h). One fresh
// SystemC context per call.
#pragma once

#include "results/hw_results.h"

namespace bvh::hw {

class HwBuilder;
HwReport collect_report(const HwBuilder& b);

// Throws std::invalid_argument for a bad configuration (naming the parameter)
// or a scene that does not fit, std::runtime_error for a run that stopped
// unfinished or a TLM error (naming the unit and the cause).
// `sink`, when given, receives every DRAM transaction, `activity` the units'
// busy spans (trace dumps).
HwResult run_hw(const std::vector<core::PrimRef>& prims, const HwConfig& cfg, mem::TransactionSink* sink = nullptr,
                sim::ActivitySink* activity = nullptr);

}  // namespace bvh::hw
