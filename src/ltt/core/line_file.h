// The project's line files (policy and teacher files), read and written by one layer:
//
//   MAGIC VERSION        the first line that is not blank
//   key value            one per line, each key at most once; '#' lines and blank lines skipped
//   weights N            then exactly N lines of one number each (blank lines included)
//   end                  nothing but comments and blank lines after it
//
// The reader checks that framing and hands each `key value` line to the caller, whose table
// of keys gives it its meaning; its typed getters report `file:line` and the key in their
// errors. The writer writes the same framing, numbers exactly (ExactNumber), so a file reads
// back to the same values.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace ltt {

// The domain of a policy or teacher file without a `domain` line: such files were written
// before ltt had other domains, and stay readable. A rule of the format only: what the domain
// says of the file is checked by the domain (see ReadPolicy and CheckPolicyFits).
inline constexpr const char* kDomainOfUnnamedFiles = "pacman";

class LineFileReader;

// One `key value` line, as the reader hands it to the caller's table of keys.
class LineField {
 public:
  const std::string& source() const;
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  int line() const { return line_; }

  [[noreturn]] void Fail(const std::string& what) const;
  // A finite number in the strict grammar (core/number.h).
  double Number() const;
  // A weight, bias or rho: a number no larger in magnitude than Q-values allow.
  double Weight() const;
  // A whole number in lo..hi; otherwise "KEY 'VALUE': expected EXPECTED".
  long Whole(double lo, double hi, const std::string& expected) const;
  // A whole number in 0..2^64-1, digits only.
  std::uint64_t Seed() const;
  // yes or no.
  bool YesNo() const;
  // The `count` lines after this one, one weight each ("weight 1" ... in errors); the reader
  // goes on after them.
  std::vector<double> Weights(long count) const;

 private:
  friend class LineFileReader;
  LineField(LineFileReader& reader, std::string key, std::string value, int line)
      : reader_(reader), key_(std::move(key)), value_(std::move(value)), line_(line) {}

  LineFileReader& reader_;
  std::string key_, value_;
  int line_;
};

class LineFileReader {
 public:
  // `source` names the file in errors (its path, or what it stands for).
  LineFileReader(const std::string& text, std::string source);

  const std::string& source() const { return source_; }
  // The number of the last line: where errors about the whole file point.
  int last_line() const { return static_cast<int>(lines_.size()); }
  // The 1-based number of the first line that is not blank, or 0 when there is none.
  int first_nonblank_line() const;
  // Line `line` (1-based) without its surrounding blanks.
  std::string TrimmedLine(int line) const;
  // Every line, as the file has them (a reader of another format takes over).
  const std::vector<std::string>& lines() const { return lines_; }

  [[noreturn]] void Fail(int line, const std::string& what) const;

  // Reads the `key value` lines after line `header_line`, handing each to `on_key`, until the
  // file ends; checks that each key is given once and that nothing follows `end`. Returns
  // whether the `end` line was there.
  bool ReadKeys(int header_line, const std::function<void(const LineField&)>& on_key);

 private:
  friend class LineField;
  std::vector<std::string> lines_;
  std::string source_;
  std::size_t next_ = 0;  // 0-based index of the line the key loop reads next
};

// A line file being written: the magic line first, then keys in the order given.
class LineFileWriter {
 public:
  LineFileWriter(const std::string& magic, int version);

  LineFileWriter& Text(const std::string& key, const std::string& value);
  // A number written exactly (ExactNumber), so it reads back to the same double.
  LineFileWriter& Number(const std::string& key, double value);
  LineFileWriter& Whole(const std::string& key, long long value);
  LineFileWriter& Seed(const std::string& key, std::uint64_t value);
  LineFileWriter& YesNo(const std::string& key, bool value);
  // `weights N`, then one weight a line.
  LineFileWriter& Weights(std::span<const double> weights);
  // The `end` line; returns the whole text.
  std::string End();

 private:
  std::ostringstream out_;
};

}  // namespace ltt
