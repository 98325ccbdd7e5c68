#include "ltt/core/line_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

#include "ltt/core/error.h"
#include "ltt/core/number.h"
#include "ltt/core/text_file.h"

namespace ltt {

const std::string& LineField::source() const { return reader_.source(); }

void LineField::Fail(const std::string& what) const { FailAt(reader_.source(), line_, what); }

double LineField::Number() const {
  return ParseFiniteNumber(reader_.source(), line_, key_, value_);
}

double LineField::Weight() const { return ParseWeight(reader_.source(), line_, key_, value_); }

long LineField::Whole(double lo, double hi, const std::string& expected) const {
  const double v = Number();
  if (v != std::floor(v) || v < lo || v > hi)
    Fail(key_ + " '" + value_ + "': expected " + expected);
  return static_cast<long>(v);
}

std::uint64_t LineField::Seed() const {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(value_.c_str(), &end, 10);
  if (!IsStrictInteger(value_, false) || *end != '\0' || errno == ERANGE)
    Fail(key_ + " '" + Shorten(value_) + "': expected a whole number in 0..2^64-1");
  return v;
}

bool LineField::YesNo() const {
  if (value_ != "yes" && value_ != "no") Fail(key_ + " '" + value_ + "': expected yes or no");
  return value_ == "yes";
}

std::vector<double> LineField::Weights(long count) const {
  std::vector<double> weights;
  std::vector<std::string>& lines = reader_.lines_;
  // room for no more weights than the file has lines left: a count line of a billion in a
  // short (damaged) file must fail on its missing lines, not on a 8 GB allocation
  const std::size_t left = lines.size() > reader_.next_ ? lines.size() - reader_.next_ : 0;
  weights.reserve(std::min(static_cast<std::size_t>(count), left));
  for (long k = 0; k < count; ++k) {
    const std::size_t i = reader_.next_++;
    if (i >= lines.size())
      reader_.Fail(reader_.last_line(), "file ends after " + std::to_string(k) + " of " +
                                            std::to_string(count) + " weights (truncated?)");
    weights.push_back(ParseWeight(reader_.source(), static_cast<int>(i) + 1,
                                  "weight " + std::to_string(k + 1), Trim(lines[i])));
  }
  return weights;
}

LineFileReader::LineFileReader(const std::string& text, std::string source)
    : source_(std::move(source)) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines_.push_back(l);
}

int LineFileReader::first_nonblank_line() const {
  for (std::size_t i = 0; i < lines_.size(); ++i)
    if (!Trim(lines_[i]).empty()) return static_cast<int>(i) + 1;
  return 0;
}

std::string LineFileReader::TrimmedLine(int line) const {
  return Trim(lines_[static_cast<std::size_t>(line - 1)]);
}

void LineFileReader::Fail(int line, const std::string& what) const { FailAt(source_, line, what); }

bool LineFileReader::ReadKeys(int header_line,
                              const std::function<void(const LineField&)>& on_key) {
  bool ended = false;
  std::map<std::string, int> seen;  // key -> the line it was first given on
  next_ = static_cast<std::size_t>(header_line);
  while (next_ < lines_.size()) {
    const int line = static_cast<int>(next_) + 1;
    const std::string t = Trim(lines_[next_++]);
    if (t.empty() || t[0] == '#') continue;
    if (ended) Fail(line, "text after 'end'");
    const auto space = t.find_first_of(" \t");
    std::string key = t.substr(0, space);
    std::string value = space == std::string::npos ? "" : Trim(t.substr(space));
    if (const auto [it, fresh] = seen.emplace(key, line); !fresh)
      Fail(line, "'" + Shorten(key) + "' given twice (first on line " + std::to_string(it->second) +
                     "): expected each key once");
    if (key == "end") {
      ended = true;
      continue;
    }
    on_key(LineField(*this, std::move(key), std::move(value), line));
  }
  return ended;
}

LineFileWriter::LineFileWriter(const std::string& magic, int version) {
  out_ << magic << " " << version << "\n";
}

LineFileWriter& LineFileWriter::Text(const std::string& key, const std::string& value) {
  out_ << key << " " << value << "\n";
  return *this;
}

LineFileWriter& LineFileWriter::Number(const std::string& key, double value) {
  return Text(key, ExactNumber(value));
}

LineFileWriter& LineFileWriter::Whole(const std::string& key, long long value) {
  return Text(key, std::to_string(value));
}

LineFileWriter& LineFileWriter::Seed(const std::string& key, std::uint64_t value) {
  return Text(key, std::to_string(value));
}

LineFileWriter& LineFileWriter::YesNo(const std::string& key, bool value) {
  return Text(key, value ? "yes" : "no");
}

LineFileWriter& LineFileWriter::Weights(std::span<const double> weights) {
  out_ << "weights " << weights.size() << "\n";
  for (const double w : weights) out_ << ExactNumber(w) << "\n";
  return *this;
}

std::string LineFileWriter::End() {
  out_ << "end\n";
  return out_.str();
}

}  // namespace ltt
