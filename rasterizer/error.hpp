// The one exception type Glass throws: a message that says what went wrong and where
// (the file and line, or the offending value), so a caller can print it and exit non-zero.
//
// Two tiers of checks (after pbrt): preconditions on what a caller passes in throw
// glass::Error with the values; GLASS_DCHECK guards the pipeline's own invariants in
// inner loops, in Debug builds only (compiled out under NDEBUG), and aborts with the values.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace glass {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
// 'text', for messages that name a file or a key. Built by appending: GCC 12 warns falsely
// (-Wrestrict) on "'" + std::string(...).
inline std::string in_quotes(std::string_view text) {
  std::string out(1, '\'');
  out.append(text);
  out.push_back('\'');
  return out;
}

[[noreturn]] inline void check_failed(const char* condition, const std::string& values, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: GLASS_DCHECK(%s) failed: %s\n", file, line, condition, values.c_str());
  std::abort();
}
}  // namespace detail

}  // namespace glass

#ifdef NDEBUG
#define GLASS_DCHECK(condition, values) ((void)0)
#else
// `values` is evaluated only when the check fails: build the message freely.
#define GLASS_DCHECK(condition, values) \
  ((condition) ? (void)0 : ::glass::detail::check_failed(#condition, (values), __FILE__, __LINE__))
#endif
