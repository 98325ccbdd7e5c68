#include "ltt/run/job_wire.h"

#include <bit>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "ltt/core/error.h"

namespace ltt {
namespace {

using nlohmann::json;

// Bit patterns rather than numbers: exact for every double, NaN payloads and -0 included.
std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }
double FromBits(const json& j) { return std::bit_cast<double>(j.get<std::uint64_t>()); }

std::string ToBytes(const json& j) {
  std::string bytes;
  json::to_cbor(j, bytes);
  return bytes;
}

template <typename Decode>
auto FromBytes(const std::string& bytes, const char* what, Decode decode) {
  try {
    return decode(json::from_cbor(bytes));
  } catch (const json::exception& e) {
    throw Error(std::string("malformed ") + what + " message: " + e.what());
  }
}

json RecordToJson(const TrialRecord& r) {
  json curve = json::array();
  for (const CurvePoint& p : r.curve)
    curve.push_back({p.episodes, Bits(p.mean_score), Bits(p.sd_score), p.advice_used});
  json episodes = json::array();
  for (const EpisodeRecord& e : r.episodes)
    episodes.push_back({e.episode, Bits(e.score), e.length, e.advice});
  // the summary stays a JSON value: the store turns it into text on rank 0 just as it would
  // for `ltt run`, so NaN becoming null happens in the same place either way
  return {{"arm", r.arm},
          {"trial", r.trial},
          {"seed", r.seed},
          {"failed", r.failed},
          {"error", r.error},
          {"curve", std::move(curve)},
          {"episodes", std::move(episodes)},
          {"summary", r.summary},
          {"seconds", Bits(r.seconds)}};
}

TrialRecord RecordFromJson(const json& j) {
  TrialRecord r;
  r.arm = j.at("arm").get<std::string>();
  r.trial = j.at("trial").get<int>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.failed = j.at("failed").get<bool>();
  r.error = j.at("error").get<std::string>();
  for (const json& p : j.at("curve"))
    r.curve.push_back(
        {p.at(0).get<int>(), FromBits(p.at(1)), FromBits(p.at(2)), p.at(3).get<int>()});
  for (const json& e : j.at("episodes"))
    r.episodes.push_back(
        {e.at(0).get<int>(), FromBits(e.at(1)), e.at(2).get<int>(), e.at(3).get<int>()});
  r.summary = j.at("summary");
  r.seconds = FromBits(j.at("seconds"));
  return r;
}

}  // namespace

std::string EncodeJobMessage(const JobMessage& m) {
  return ToBytes({{"index", m.index}, {"arm", m.arm}, {"trial", m.trial}, {"inputs", m.inputs}});
}

JobMessage DecodeJobMessage(const std::string& bytes) {
  return FromBytes(bytes, "job", [](const json& j) {
    JobMessage m;
    m.index = j.at("index").get<std::size_t>();
    m.arm = j.at("arm").get<std::string>();
    m.trial = j.at("trial").get<int>();
    m.inputs = j.at("inputs").get<std::map<std::string, std::string>>();
    return m;
  });
}

std::string EncodeJobOutput(const JobOutput& out) {
  return ToBytes({{"record", RecordToJson(out.record)},
                  {"artifact_name", out.artifact_name},
                  {"artifact_text", out.artifact_text}});
}

JobOutput DecodeJobOutput(const std::string& bytes) {
  return FromBytes(bytes, "job output", [](const json& j) {
    JobOutput out;
    out.record = RecordFromJson(j.at("record"));
    out.artifact_name = j.at("artifact_name").get<std::string>();
    out.artifact_text = j.at("artifact_text").get<std::string>();
    return out;
  });
}

}  // namespace ltt
