#include <gtest/gtest.h>

#include "ltt/analysis/store_stats.h"
#include "ltt/analysis/store_stats_text.h"
#include "ltt/analysis/text_table.h"
#include "ltt/core/error.h"
#include "test_store.h"

namespace ltt {
namespace {

TEST(TextTableTest, AlignsNamesLeftAndNumbersRight) {
  TextTable t({"arm", "mean"});
  t.AddRow({"long-arm", "1.50"});
  t.AddRow({"b", "-12.25"});
  EXPECT_EQ(t.Render(),
            "arm         mean\n"
            "--------  ------\n"
            "long-arm    1.50\n"
            "b         -12.25\n");
  EXPECT_THROW(t.AddRow({"1", "2", "3"}), Error);
}

TEST(TextReportTest, HasEverySection) {
  StatsOptions o;
  o.store = "s.db";
  o.baseline = "a";
  std::vector<TrialRecord> records = testing::ThreeArms();
  records.push_back(testing::ActingRecord("g", 0, 1, 2, 3, 4));
  records.push_back(testing::TeacherRecord("qt", "q-teaching", 3));
  const std::string text = FormatStoreStats(ComputeStoreStats(records, o));
  for (const char* part :
       {"store  s.db", "student arms (metric average_score)", "panel p: 3 arms", "Bonferroni x3",
        "improvement over baseline a", "acting policies", "learned teachers", "q-teaching"}) {
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  }
}

}  // namespace
}  // namespace ltt
