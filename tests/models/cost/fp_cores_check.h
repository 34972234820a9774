// The cost tests' check of a count of FP cores (or operations) by class.
#pragma once

#include "cost/area_model.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace bvh::test {

inline void expect_cores(const cost::FpCores& c, uint64_t add, uint64_t sub, uint64_t mul, uint64_t inv, uint64_t cmp) {
    EXPECT_EQ(c[cost::FpClass::add], add);
    EXPECT_EQ(c[cost::FpClass::sub], sub);
    EXPECT_EQ(c[cost::FpClass::mul], mul);
    EXPECT_EQ(c[cost::FpClass::inv], inv);
    EXPECT_EQ(c[cost::FpClass::cmp], cmp);
}

}  // namespace bvh::test
