#include "ltt/core/text_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ltt/core/error.h"

namespace ltt {

void FailAt(const std::string& source, int line, const std::string& what) {
  throw Error(source + ":" + std::to_string(line) + ": " + what);
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

double ParseFiniteNumber(const std::string& source, int line, const std::string& what,
                         const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    FailAt(source, line, what + " '" + text + "' is not a number");
  if (!std::isfinite(v)) FailAt(source, line, what + " '" + text + "' is not finite");
  return v;
}

std::string ExactNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string ReadTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void CheckWritable(const std::string& path, const std::string& what) {
  const std::string probe = path + ".probe";
  bool ok = false;
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    ok = static_cast<bool>(out);
  }
  std::error_code ec;
  if (ok) std::filesystem::remove(probe, ec);
  if (!ok)
    throw Error(path + ": cannot write " + what + " here (is the folder there and writable?)");
}

void WriteTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot write " + what + " (is the folder there and writable?)");
    out << text;
    if (!out.flush()) {
      std::filesystem::remove(tmp, ec);
      throw Error(path + ": writing the " + what + " failed");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string message = ec.message();
    std::filesystem::remove(tmp, ec);
    throw Error(path + ": cannot write " + what + ": " + message);
  }
}

}  // namespace ltt
