#include "scene_file.hpp"

#include "../error.hpp"

namespace glass {

// Placeholder until the scene file parser lands.
Scene load_scene(const std::filesystem::path& path) { throw Error(path.string() + ": scene files are not read yet"); }
Scene parse_scene(const std::string&, const std::string& name, const std::filesystem::path&) {
  throw Error(name + ": scene files are not read yet");
}

}  // namespace glass
