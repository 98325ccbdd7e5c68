#include "ltt/stats/alternative.h"

#include "ltt/core/error.h"

namespace ltt {

Alternative ParseAlternative(std::string_view name) {
  if (name == "two-sided") return Alternative::kTwoSided;
  if (name == "greater") return Alternative::kGreater;
  if (name == "less") return Alternative::kLess;
  throw Error("ParseAlternative: alternative '" + std::string(name) +
              "', expected 'two-sided', 'greater' or 'less'");
}

std::string AlternativeName(Alternative alternative) {
  switch (alternative) {
    case Alternative::kTwoSided:
      return "two-sided";
    case Alternative::kGreater:
      return "greater";
    case Alternative::kLess:
      return "less";
  }
  return "two-sided";  // unreachable: every enumerator is handled above
}

double PValues::For(Alternative alternative) const {
  switch (alternative) {
    case Alternative::kTwoSided:
      return two_sided;
    case Alternative::kGreater:
      return greater;
    case Alternative::kLess:
      return less;
  }
  return two_sided;  // unreachable: every enumerator is handled above
}

}  // namespace ltt
