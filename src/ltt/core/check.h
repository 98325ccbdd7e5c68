// Invariant checks. LTT_CHECK* always run and throw ltt::Error naming both operands;
// LTT_DCHECK* vanish under NDEBUG and are the only kind allowed in per-step loops.
#pragma once

#include <sstream>
#include <string>

#include "ltt/core/error.h"

namespace ltt::detail {

[[noreturn]] void FailCheck(const char* file, int line, const std::string& message);

template <typename A, typename B>
[[noreturn]] void FailCompare(const char* file, int line, const char* expr, const A& a,
                              const B& b) {
  std::ostringstream out;
  out << expr << " (a = " << a << ", b = " << b << ")";
  FailCheck(file, line, out.str());
}

}  // namespace ltt::detail

#define LTT_CHECK(cond)                                               \
  do {                                                                \
    if (!(cond)) ::ltt::detail::FailCheck(__FILE__, __LINE__, #cond); \
  } while (false)

#define LTT_CHECK_OP(op, a, b)                                                           \
  do {                                                                                   \
    const auto& ltt_a_ = (a);                                                            \
    const auto& ltt_b_ = (b);                                                            \
    if (!(ltt_a_ op ltt_b_))                                                             \
      ::ltt::detail::FailCompare(__FILE__, __LINE__, #a " " #op " " #b, ltt_a_, ltt_b_); \
  } while (false)

#define LTT_CHECK_EQ(a, b) LTT_CHECK_OP(==, a, b)
#define LTT_CHECK_NE(a, b) LTT_CHECK_OP(!=, a, b)
#define LTT_CHECK_LT(a, b) LTT_CHECK_OP(<, a, b)
#define LTT_CHECK_LE(a, b) LTT_CHECK_OP(<=, a, b)
#define LTT_CHECK_GT(a, b) LTT_CHECK_OP(>, a, b)
#define LTT_CHECK_GE(a, b) LTT_CHECK_OP(>=, a, b)

#ifdef NDEBUG
#define LTT_DCHECK(cond) \
  do {                   \
  } while (false)
#else
#define LTT_DCHECK(cond) LTT_CHECK(cond)
#endif
