// The progress bar's ETA and durations.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "progress.hpp"

namespace shoal::study {
namespace {

TEST(Progress, GivenHalfDoneInTenSecondsThenTenSecondsRemain) {
  EXPECT_DOUBLE_EQ(Progress::eta_seconds(5, 10, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(Progress::eta_seconds(10, 10, 10.0), 0.0);
  EXPECT_LT(Progress::eta_seconds(0, 10, 3.0), 0.0);  // unknown before the first run ends
}

TEST(Progress, GivenDurationsThenTheyPrintCompactly) {
  EXPECT_EQ(Progress::format_duration(42.4), "42s");
  EXPECT_EQ(Progress::format_duration(185), "3m05s");
  EXPECT_EQ(Progress::format_duration(3720), "1h02m");
}

TEST(Progress, GivenNoTerminalThenOneLinePerRunWithCountAndEta) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p(2, false, f);
    p.finished("moving-001 proposed", "success");
    p.finished("moving-002 proposed", "no success: never escaped");
    p.close();
  }
  std::rewind(f);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) text += buf;
  std::fclose(f);
  EXPECT_NE(text.find("[1/2  50% ETA"), std::string::npos) << text;
  EXPECT_NE(text.find("[2/2 100% ETA 0s] moving-002 proposed: no success: never escaped\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);  // no bar redraws in a log
}

}  // namespace
}  // namespace shoal::study
