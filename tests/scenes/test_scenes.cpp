#include "scenes/builtin_scenes.h"
#include <gtest/gtest.h>
TEST(Smoke, Default) { EXPECT_EQ(bvh::scenes::default_scene().triangle_count(), 5020u); }
