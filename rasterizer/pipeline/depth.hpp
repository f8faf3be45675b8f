// The depth test (GL's glDepthFunc): the fragment's depth against the stored one.
#pragma once

#include "options.hpp"

namespace glass {

inline bool depth_passes(CompareOp op, float fragment, float stored) {
  switch (op) {
    case CompareOp::never: return false;
    case CompareOp::less: return fragment < stored;
    case CompareOp::less_equal: return fragment <= stored;
    case CompareOp::equal: return fragment == stored;
    case CompareOp::greater: return fragment > stored;
    case CompareOp::greater_equal: return fragment >= stored;
    case CompareOp::not_equal: return fragment != stored;
    case CompareOp::always: return true;
  }
  return false;
}

}  // namespace glass
