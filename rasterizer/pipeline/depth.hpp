// The depth test (GL's glDepthFunc): the fragment's depth against the stored one.
#pragma once

#include "options.hpp"

namespace glass {

// For one fragment (F = float: a bool) or for the lanes of the wide path (F = WFloat: a mask),
// the same comparison either way.
template <class F>
inline auto depth_passes(CompareOp op, const F& fragment, const F& stored) -> decltype(fragment < stored) {
  using Mask = decltype(fragment < stored);
  switch (op) {
    case CompareOp::never: return Mask(false);
    case CompareOp::less: return fragment < stored;
    case CompareOp::less_equal: return fragment <= stored;
    case CompareOp::equal: return fragment == stored;
    case CompareOp::greater: return fragment > stored;
    case CompareOp::greater_equal: return fragment >= stored;
    case CompareOp::not_equal: return fragment != stored;
    case CompareOp::always: return Mask(true);
  }
  return Mask(false);
}

}  // namespace glass
