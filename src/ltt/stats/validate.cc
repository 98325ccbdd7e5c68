#include "ltt/stats/validate.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "ltt/core/error.h"

namespace ltt::stats_detail {

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

void CheckSample(const char* function, const char* what, std::span<const double> values,
                 std::size_t minimum) {
  if (values.size() < minimum) {
    throw Error(std::string(function) + ": " + what + " has " + std::to_string(values.size()) +
                " values, expected at least " + std::to_string(minimum));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error(std::string(function) + ": " + what + "[" + std::to_string(i) + "] is " +
                  FormatNumber(values[i]) + ", expected a finite number");
    }
  }
}

void CheckSameLength(const char* function, std::size_t a, std::size_t b) {
  if (a != b) {
    throw Error(std::string(function) + ": samples have " + std::to_string(a) + " and " +
                std::to_string(b) + " values, expected equal lengths (paired by index)");
  }
}

void CheckOpenUnit(const char* function, const char* what, double value) {
  // written so that NaN fails too
  if (!(value > 0.0 && value < 1.0)) {
    throw Error(std::string(function) + ": " + what + " is " + FormatNumber(value) +
                ", expected a value in (0, 1)");
  }
}

}  // namespace ltt::stats_detail
