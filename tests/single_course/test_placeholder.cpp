#include <gtest/gtest.h>
TEST(SingleCoursePlaceholder, Builds) { SUCCEED(); }
