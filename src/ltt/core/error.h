// The one error type of ltt. Library code throws it; the CLI prints its message on one line.
#pragma once

#include <stdexcept>
#include <string>

namespace ltt {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ltt
