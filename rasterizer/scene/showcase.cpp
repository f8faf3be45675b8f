#include "scene.hpp"

namespace glass {

// Placeholder until the showcase scene lands.
Scene showcase_scene() { return Scene{}; }

}  // namespace glass
