// common/: parseDecimal takes plain decimals only, and readTextFile bounds the size and drops a BOM.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/decimal_number.h"
#include "common/text_file.h"

namespace tiltwing {
namespace {

DecimalStatus status(const std::string& s) {
  double v = 0;
  return parseDecimal(s, &v);
}

TEST(ParseDecimal, AcceptsPlainDecimalsWithTheirExactValue) {
  const struct {
    const char* text;
    double value;
  } cases[] = {{"12", 12}, {"-0.5", -0.5}, {"+3", 3}, {".5", 0.5}, {"5.", 5}, {"1e-3", 0.001},
               {"2E+2", 200}, {"007", 7}, {"-0", 0}, {"1.7976931348623157e308", 1.7976931348623157e308}};
  for (const auto& c : cases) {
    double v = -99;
    EXPECT_EQ(parseDecimal(c.text, &v), DecimalStatus::Ok) << c.text;
    EXPECT_EQ(v, c.value) << c.text;
  }
}

TEST(ParseDecimal, RefusesWhatStrtodWouldAlsoTake) {
  for (const char* s : {"0x1A", "0X1a", "0x1p3", "0o17", "1_000", " 5", "5 ", "", "+", "-", ".", "e5", "1e", "1e+",
                        "1.2.3", "1,5", "--1", "5m"}) {
    EXPECT_EQ(status(s), DecimalStatus::Syntax) << "'" << s << "'";
  }
  EXPECT_EQ(status(std::string("1\0" "2", 3)), DecimalStatus::Syntax);
  for (const char* s : {"nan", "NaN", "-nan", "inf", "-Inf", "infinity", "+INFINITY", ".nan", ".inf", "-.Inf"}) {
    EXPECT_EQ(status(s), DecimalStatus::NonFinite) << s;
  }
  for (const char* s : {"1e999", "-1e309", "1e-400"}) EXPECT_EQ(status(s), DecimalStatus::OutOfRange) << s;
}

TEST(ReadTextFile, BoundsTheSizeAndDropsAByteOrderMark) {
  const std::string dir = ::testing::TempDir() + "text_file_test";
  std::filesystem::create_directories(dir);
  const std::string f = dir + "/a.txt";
  std::ofstream(f, std::ios::binary) << "\xEF\xBB\xBF" "abc";
  std::string text;
  EXPECT_EQ(readTextFile(f, 6, &text), TextFileStatus::Ok);
  EXPECT_EQ(text, "abc");
  EXPECT_EQ(readTextFile(f, 5, &text), TextFileStatus::TooLarge);  // the bound counts the BOM's 3 bytes
  EXPECT_EQ(readTextFile(dir, 100, &text), TextFileStatus::NotRegular);
  EXPECT_EQ(readTextFile(dir + "/none", 100, &text), TextFileStatus::Missing);
  EXPECT_EQ(readTextFile("/dev/zero", 100, &text), TextFileStatus::NotRegular);
  EXPECT_EQ(readTextFile(std::string(5000, 'x'), 100, &text), TextFileStatus::Missing);  // ENAMETOOLONG
  EXPECT_EQ(describe(TextFileStatus::TooLarge, 1u << 20), "is larger than 1 MiB, the limit for this file");
  EXPECT_EQ(describe(TextFileStatus::TooLarge, 5), "is larger than 5 bytes, the limit for this file");
}

}  // namespace
}  // namespace tiltwing
