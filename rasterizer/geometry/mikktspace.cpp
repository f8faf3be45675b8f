// (being written) Until it lands, asking for it is an error, never a silent other method.
#include "mikktspace.hpp"

#include "../error.hpp"

namespace glass {

TangentReport generate_tangents_mikktspace(Mesh&) {
  throw Error("generate_tangents_mikktspace: not written yet");
}

}  // namespace glass
