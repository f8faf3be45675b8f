// The one exception type Glass throws: a message that says what went wrong and where
// (the file and line, or the offending value), so a caller can print it and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace glass {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace glass
