#include "report/format.h"

#include <gtest/gtest.h>

using bvh::report::figure;

TEST(Figure, KeepsItsDecimalsForLargeFigures) {
    EXPECT_EQ(figure(430.8, 2), "430.80");
    EXPECT_EQ(figure(16.125, 3), "16.125");
    EXPECT_EQ(figure(1.5, 2), "1.50");
}

TEST(Figure, SmallFiguresKeepThreeSignificantDigits) {
    EXPECT_EQ(figure(0.14, 2), "0.140");
    EXPECT_EQ(figure(0.0621, 3), "0.0621");
    EXPECT_EQ(figure(0.0006, 3), "0.000600");
    EXPECT_EQ(figure(0.004321, 2), "0.00432");
    EXPECT_EQ(figure(-0.0123, 1), "-0.0123");
}

TEST(Figure, ZeroIsPlainAndTinyIsBounded) {
    EXPECT_EQ(figure(0.0, 2), "0");
    EXPECT_EQ(figure(1e-30, 2), "0.000000000000");  // at most 12 decimals
}
