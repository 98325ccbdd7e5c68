// CSV export: exact headers and rows, quoting, summary columns and round-tripping doubles.
#include "ltt/store/export_csv.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "ltt/store/csv_writer.h"
#include "store_test_util.h"

namespace ltt {
namespace {

using testing::SampleManifest;
using testing::TempDir;

std::vector<std::string> Lines(const std::string& path) {
  std::istringstream in(testing::ReadBytes(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ExportCsvTest, WritesThreeTidyFiles) {
  TempDir tmp;
  ResultStore store = ResultStore::Open(tmp.File("run.db"), SampleManifest());
  TrialRecord good;
  good.arm = "teacher";
  good.trial = 1;
  good.seed = 18446744073709551615u;
  good.curve = {{0, 250.5, 12.25, 0}, {100, 300, 0.1, 7}};
  good.episodes = {{0, 120, 300, 2}, {1, 180.5, 410, 0}, {2, -10, 5, 1}};
  good.summary = {{"average_score", 215.75}, {"budget_finish_episode", 42}};
  good.seconds = 2.5;
  TrialRecord bad;
  bad.arm = "base,line";
  bad.trial = 0;
  bad.seed = 3;
  bad.failed = true;
  bad.error = "threw \"bad_alloc\"\nat step 9";
  bad.episodes = {{0, 1, 2, 3}};
  bad.summary = {{"note", "plain text"}, {"flags", {1, 2}}, {"done", false}};
  bad.seconds = 0.125;
  store.Put(good);
  store.Put(bad);

  const std::string dir = (tmp.path() / "csv" / "nested").string();
  ExportCsv(store, dir);
  const std::vector<std::string> curves = {
      "arm,trial,seed,point,episodes,mean_score,sd_score,advice_used",
      "teacher,1,18446744073709551615,0,0,250.5,12.25,0",
      "teacher,1,18446744073709551615,1,100,300,0.1,7"};
  EXPECT_EQ(Lines(dir + "/curves.csv"), curves);
  const std::vector<std::string> episodes = {"arm,trial,episode,score,length,advice",
                                             "\"base,line\",0,0,1,2,3", "teacher,1,0,120,300,2",
                                             "teacher,1,1,180.5,410,0", "teacher,1,2,-10,5,1"};
  EXPECT_EQ(Lines(dir + "/episodes.csv"), episodes);
  // summary columns: every key of any trial, sorted; quoted fields keep their line break
  EXPECT_EQ(testing::ReadBytes(dir + "/trials.csv"),
            "arm,trial,seed,failed,error,seconds,average_score,budget_finish_episode,done,flags,"
            "note\n"
            "\"base,line\",0,3,true,\"threw \"\"bad_alloc\"\"\nat step 9\",0.125,,,false,"
            "\"[1,2]\",plain text\n"
            "teacher,1,18446744073709551615,false,,2.5,215.75,42,,,\n");
}

TEST(ExportCsvTest, DoublesReadBackExactly) {
  TempDir tmp;
  ResultStore store = ResultStore::Open(tmp.File("run.db"), SampleManifest());
  TrialRecord r;
  r.arm = "arm";
  const double values[] = {0.1 + 0.2, 1.0 / 3.0, 1e-310, -123456789.123456789, 6.02214076e23};
  for (double v : values) r.episodes.push_back({0, v, 1, 0});
  store.Put(r);
  ExportCsv(store, tmp.path().string());
  const std::vector<std::string> lines = Lines(tmp.File("episodes.csv"));
  ASSERT_EQ(lines.size(), 6u);
  for (std::size_t i = 0; i < 5; ++i) {
    // score is the fourth field: arm,0,0,<score>,1,0
    std::istringstream row(lines[i + 1]);
    std::string field;
    for (int f = 0; f < 4; ++f) std::getline(row, field, ',');
    EXPECT_EQ(std::strtod(field.c_str(), nullptr), values[i]) << field;
  }
  EXPECT_EQ(lines[1], "arm,0,0,0.30000000000000004,1,0");
}

TEST(ExportCsvTest, AnEmptyStoreGivesHeadersOnly) {
  TempDir tmp;
  const ResultStore store = ResultStore::Open(tmp.File("run.db"), SampleManifest());
  const std::string dir = tmp.File("out");
  ExportCsv(store, dir);
  EXPECT_EQ(Lines(dir + "/curves.csv").size(), 1u);
  EXPECT_EQ(Lines(dir + "/episodes.csv").size(), 1u);
  EXPECT_EQ(Lines(dir + "/trials.csv"),
            std::vector<std::string>{"arm,trial,seed,failed,error,seconds"});
}

TEST(ExportCsvTest, AnUnwritableTargetIsAClearError) {
  TempDir tmp;
  const ResultStore store = ResultStore::Open(tmp.File("run.db"), SampleManifest());
  testing::WriteBytes(tmp.File("file"), "x");
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { ExportCsv(store, tmp.File("file")); },
                                       {tmp.File("file"), "cannot create directory"}));
}

// Each CSV is written atomically: a writer that stops part-way (an error, a kill) leaves the
// file as it was and no temporary beside it.
TEST(ExportCsvTest, AnUnfinishedCsvLeavesThePreviousFile) {
  TempDir tmp;
  const std::string path = tmp.File("curves.csv");
  testing::WriteBytes(path, "a,b\n1,2\n");
  {
    store_detail::CsvWriter csv(path);
    csv.Field("a");
    csv.Field("half a row");
    EXPECT_EQ(testing::ReadBytes(path), "a,b\n1,2\n");  // nothing written in place
  }                                                     // destroyed without Close()
  EXPECT_EQ(testing::ReadBytes(path), "a,b\n1,2\n");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(tmp.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);
  store_detail::CsvWriter csv(path);
  csv.Field("x");
  csv.EndRow();
  csv.Close();
  EXPECT_EQ(testing::ReadBytes(path), "x\n");
}

// Only a regular file or a new name is written: a FIFO or a symbolic link is refused, named.
TEST(ExportCsvTest, OnlyARegularFileIsReplaced) {
  TempDir tmp;
  const ResultStore store = ResultStore::Open(tmp.File("run.db"), SampleManifest());
  const std::string dir = tmp.File("csv");
  std::filesystem::create_directories(dir);
  testing::WriteBytes(tmp.File("target"), "keep");
  std::filesystem::create_symlink(tmp.File("target"), dir + "/episodes.csv");
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { ExportCsv(store, dir); },
                                       {dir + "/episodes.csv", "it is a symbolic link"}));
  EXPECT_EQ(testing::ReadBytes(tmp.File("target")), "keep");
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/episodes.csv"));
}

// `ltt export d/trials.csv --csv d` replaced the store with its own export (exit 0).
TEST(ExportCsvTest, TheStoreIsNeverOneOfTheFilesWritten) {
  TempDir tmp;
  const std::string dir = tmp.File("d");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trials.csv";
  ResultStore::Open(path, SampleManifest()).Put(testing::SampleTrial("arm", 0));
  const std::string before = testing::ReadBytes(path);
  const ResultStore store = ResultStore::OpenReadOnly(path);
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { ExportCsv(store, dir); },
      {path, "cannot write CSV file: it is the same file as the store " + path}));
  EXPECT_EQ(testing::ReadBytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(dir + "/curves.csv"));
}

}  // namespace
}  // namespace ltt
