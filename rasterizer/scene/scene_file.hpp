// Scene files: JSON (nlohmann-json), documented in examples/scenes/README.md.
//
// Every error is a glass::Error naming the file, the line and column, and the key:
//   scene.json:12:5: objects[0].material: unknown key 'difuse' (did you mean 'diffuse'?)
// Unknown keys are errors, not ignored; so are wrong types, values out of range, missing
// required keys, and a JSON syntax error.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene.hpp"

namespace glass {

// How a mesh file is looked at (model_scene).
struct ModelSceneOptions {
  // A glTF file's camera, counted in GltfModel::cameras' order (the cameras its scene places, as
  // its node walk meets them); none: the first there is, else the default framing.
  std::optional<int> camera{};
};

// Reads and checks a scene file. Asset paths inside it (meshes, textures) are relative to
// its folder (scene.base_dir); they are loaded by render(), not here. A mesh file (.obj, .gltf,
// .glb, told by its extension in any case) instead of a scene file gives model_scene(path, options);
// a scene file with options.camera set is an error (the camera is a mesh file's).
Scene load_scene(const std::filesystem::path& path, const ModelSceneOptions& options = {});

// The one-line way to look at an asset: the mesh file drawn with its own materials
// (SceneObject::file_materials), and
//   - a glTF file's own camera when its scene places one (the first, or options.camera): its eye,
//     direction and up from the node, yfov, znear and zfar (none: far enough for the bounds), or
//     an orthographic one's ymag; the image 600 pixels high and as wide as the camera's aspect
//     ratio says (aspectRatio, or xmag/ymag; without one, 800);
//   - otherwise a perspective camera (45° vertical field of view, 800x600) from the front, a
//     little to the right and above, framing the bounding sphere (centred on the bounds, its
//     radius the farthest vertex's distance) as viewers do: the sphere fits the narrower field of
//     view exactly (the vertical one at 800x600), distance = radius / sin(fov / 2); near and far
//     around the sphere.
// A default light: ambient 0.1 and one directional light from over the camera's left shoulder, of
// irradiance π for a glTF file (a white pbr surface facing it is 1) and 1 for an OBJ file
// (Blinn-Phong, whose diffuse · E · n·l is 1 there too). 4 samples a pixel, a dark grey background;
// no outputs (glass render writes out/<name>.png). The file's geometry is read here once for its
// bounds and cameras (no texture decoded), and again by render(). Throws glass::Error as load_obj
// or load_gltf do, and for a camera the file does not have (naming the ones it has).
Scene model_scene(const std::filesystem::path& path, const ModelSceneOptions& options = {});

// The same from text; `name` is used in messages and `base_dir` for relative paths.
Scene parse_scene(const std::string& text, const std::string& name = "<scene>",
                  const std::filesystem::path& base_dir = {});

}  // namespace glass
