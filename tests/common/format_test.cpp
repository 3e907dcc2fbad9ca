// common/: strprintf formats like printf with no length limit.
#include <string>

#include <gtest/gtest.h>

#include "common/format.h"

namespace tiltwing {
namespace {

TEST(Strprintf, FormatsLikePrintf) {
  EXPECT_EQ(strprintf("%d %s %.3f", 42, "m", 1.23456), "42 m 1.235");
  EXPECT_EQ(strprintf("%s", ""), "");
}

TEST(Strprintf, KeepsLongResultsWhole) {
  const std::string word(5000, 'x');
  const std::string s = strprintf("[%s]", word.c_str());
  ASSERT_EQ(s.size(), 5002u);
  EXPECT_EQ(s.front(), '[');
  EXPECT_EQ(s.back(), ']');
}

}  // namespace
}  // namespace tiltwing
