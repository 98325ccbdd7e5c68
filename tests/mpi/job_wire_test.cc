// The MPI driver's messages must carry records bit for bit, or its stores would differ from
// those of `ltt run`.
#include "ltt/run/job_wire.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ltt/core/error.h"

namespace ltt {
namespace {

// Doubles that a decimal round trip with too few digits, a float, or an int would change.
const double kHard[] = {0.1,
                        1.0 / 3.0,
                        -0.0,
                        5e-324,
                        2.2250738585072014e-308,
                        std::numeric_limits<double>::max(),
                        -1e300,
                        3.141592653589793,
                        9007199254740993.0,
                        123456.78901234567};

TrialRecord HardRecord() {
  TrialRecord r;
  r.arm = "low/qteach-off-known";
  r.trial = 29;
  r.seed = 0xFFFFFFFFFFFFFFFFull;
  r.error = "bytes \xff\xfe are not UTF-8";
  int i = 0;
  for (double x : kHard) {
    r.curve.push_back({10 * i, x, -x, i});
    r.episodes.push_back({i + 1, x, 2000 - i, 3 * i});
    ++i;
  }
  r.summary = {{"average_score", 0.1}, {"seed", 0x8000000000000001ull},
               {"third", 1.0 / 3.0},   {"budget_finish_episode", nullptr},
               {"name", "zimmer"},     {"negative", -7}};
  r.seconds = 1.0 / 7.0;
  return r;
}

TEST(JobWireTest, OutputRoundTripsExactly) {
  JobOutput out{HardRecord(), "teacher/low/zimmer", std::string("line 1\nline 2\0\xff", 15)};
  const JobOutput back = DecodeJobOutput(EncodeJobOutput(out));
  EXPECT_EQ(back.record, out.record);
  EXPECT_EQ(back.record.summary.dump(), out.record.summary.dump());  // as the store writes it
  EXPECT_EQ(back.record.seed, 0xFFFFFFFFFFFFFFFFull);
  EXPECT_EQ(back.record.summary["seed"].get<std::uint64_t>(), 0x8000000000000001ull);
  EXPECT_TRUE(std::signbit(back.record.curve[2].mean_score));  // -0.0 stays negative
  EXPECT_EQ(back.artifact_name, out.artifact_name);
  EXPECT_EQ(back.artifact_text, out.artifact_text);
}

TEST(JobWireTest, NanKeepsItsBits) {
  JobOutput out;
  out.record.arm = "a";
  const double nan = std::bit_cast<double>(0x7FF8000000000123ull);
  out.record.curve.push_back({1, nan, std::numeric_limits<double>::infinity(), 0});
  const JobOutput back = DecodeJobOutput(EncodeJobOutput(out));
  ASSERT_EQ(back.record.curve.size(), 1u);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.record.curve[0].mean_score), 0x7FF8000000000123ull);
  EXPECT_EQ(back.record.curve[0].sd_score, std::numeric_limits<double>::infinity());
}

TEST(JobWireTest, JobMessageRoundTrips) {
  JobMessage m{417,
               "high/mistake",
               12,
               {{"acting/shared#0", "policy text\n"}, {"teacher/x", std::string(100000, 'w')}}};
  const JobMessage back = DecodeJobMessage(EncodeJobMessage(m));
  EXPECT_EQ(back.index, m.index);
  EXPECT_EQ(back.arm, m.arm);
  EXPECT_EQ(back.trial, m.trial);
  EXPECT_EQ(back.inputs, m.inputs);
}

TEST(JobWireTest, MalformedBytesThrowLttError) {
  EXPECT_THROW(DecodeJobOutput("not cbor"), Error);
  EXPECT_THROW(DecodeJobMessage(EncodeJobOutput(JobOutput{})), Error);
}

}  // namespace
}  // namespace ltt
