#include <gtest/gtest.h>
TEST(RecordPlaceholder, Builds) { SUCCEED(); }
