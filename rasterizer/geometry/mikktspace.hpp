// (being written: the MikkTSpace-compatible tangent generator)
#pragma once

#include "tangents.hpp"

namespace glass {

TangentReport generate_tangents_mikktspace(Mesh& mesh);

}  // namespace glass
