// glass view (view.hpp): the window, its camera, its keys and its script.
#include "view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <error.hpp>
#include <scene/render.hpp>
#include <scene/scene_file.hpp>
#include <settings.hpp>
#include <texture/image.hpp>

#include "overrides.hpp"

#ifdef GLASS_HAVE_SDL2
#include <SDL.h>
#endif

namespace glass_cli {

namespace fs = std::filesystem;

#ifndef GLASS_HAVE_SDL2

int run_view(const ViewArgs&) {
  throw glass::Error("glass view: this glass was built without SDL2 (install libsdl2-dev, then build again)");
}

#else

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadiansPerPixel = 0.01;  // orbit speed of a drag
constexpr double kZoomPerNotch = 0.9;      // distance factor of one wheel notch towards the target
constexpr Uint32 kRestMs = 250;            // after this long without a move, the full sample count

// The camera as the mouse moves it: yaw and pitch of the eye about the target, and its distance,
// measured from the scene's camera (whose up stays the up).
struct Orbit {
  glass::vec3 target{0}, up{0, 1, 0};
  double distance = 1, yaw = 0, pitch = 0;

  static Orbit of(const glass::Camera& c) {
    Orbit o;
    o.target = c.target;
    o.up = glm::normalize(c.up);
    const glm::dvec3 d = glm::dvec3(c.eye) - glm::dvec3(c.target);
    o.distance = glm::length(d);
    // yaw about up (0: the scene's own direction), pitch towards up
    o.pitch = std::asin(std::clamp(glm::dot(d, glm::dvec3(o.up)) / o.distance, -1.0, 1.0));
    return o;
  }

  // The eye for `base`'s frame: yaw turns about up, pitch tilts towards it.
  glass::vec3 eye(const glass::Camera& base) const {
    const glm::dvec3 up = glm::dvec3(this->up);
    glm::dvec3 back = glm::dvec3(base.eye) - glm::dvec3(base.target);  // the scene's direction, flattened
    if (glm::length(back - glm::dot(back, up) * up) < 1e-12) back = std::abs(up.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    back = glm::normalize(back - glm::dot(back, up) * up);
    const glm::dvec3 right = glm::cross(up, back);
    const glm::dvec3 around = std::cos(yaw) * back + std::sin(yaw) * right;
    const glm::dvec3 d = distance * (std::cos(pitch) * around + std::sin(pitch) * up);
    return glass::vec3(glm::dvec3(target) + d);
  }
};

std::string triple(const glass::vec3& v) {
  return glass::number_text(v.x) + "," + glass::number_text(v.y) + "," + glass::number_text(v.z);
}

struct ScriptLine {
  int number = 0;
  std::string command;
  std::vector<std::string> words;
};

std::vector<ScriptLine> read_script(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw glass::Error(path.string() + ": cannot read the script");
  std::vector<ScriptLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (const std::size_t hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    std::istringstream words(text);
    ScriptLine line{number, {}, {}};
    if (!(words >> line.command)) continue;
    for (std::string w; words >> w;) line.words.push_back(w);
    const auto need = [&](std::size_t n, const char* usage) {
      if (line.words.size() != n)
        throw glass::Error(path.string() + ":" + std::to_string(number) + ": expected '" + usage + "'");
    };
    const auto need_int = [&](const std::string& w) {
      char* end = nullptr;
      const long v = std::strtol(w.c_str(), &end, 10);
      if (w.empty() || *end != '\0' || v < -100000 || v > 100000)
        throw glass::Error(path.string() + ":" + std::to_string(number) + ": '" + w + "' is not a whole number of -100000 to 100000");
    };
    if (line.command == "drag") {
      need(2, "drag DX DY");
      need_int(line.words[0]), need_int(line.words[1]);
    } else if (line.command == "wheel") {
      need(1, "wheel N");
      need_int(line.words[0]);
    } else if (line.command == "key") {
      need(1, "key NAME");
      if (SDL_GetKeyFromName(line.words[0].c_str()) == SDLK_UNKNOWN)
        throw glass::Error(path.string() + ":" + std::to_string(number) + ": '" + line.words[0] + "' is not an SDL key name");
    } else if (line.command == "screenshot" || line.command == "grab") {
      need(1, line.command == "grab" ? "grab PATH" : "screenshot PATH");
    } else if (line.command == "quit") {
      need(0, "quit");
    } else {
      throw glass::Error(path.string() + ":" + std::to_string(number) + ": unknown command '" + line.command +
                         "' (drag, wheel, key, screenshot, grab, quit)");
    }
    lines.push_back(line);
  }
  return lines;
}

// The events a person's hand makes for one script line, pushed onto SDL's queue.
void push_events(const ScriptLine& line, Uint32 window_id, Uint32 screenshot_event, std::vector<std::string>& shots) {
  SDL_Event e{};
  if (line.command == "drag") {
    const int dx = std::stoi(line.words[0]), dy = std::stoi(line.words[1]);
    e.type = SDL_MOUSEBUTTONDOWN, e.button.windowID = window_id, e.button.button = SDL_BUTTON_LEFT, e.button.state = SDL_PRESSED;
    SDL_PushEvent(&e);
    e = {};
    e.type = SDL_MOUSEMOTION, e.motion.windowID = window_id, e.motion.state = SDL_BUTTON_LMASK, e.motion.xrel = dx, e.motion.yrel = dy;
    SDL_PushEvent(&e);
    e = {};
    e.type = SDL_MOUSEBUTTONUP, e.button.windowID = window_id, e.button.button = SDL_BUTTON_LEFT, e.button.state = SDL_RELEASED;
    SDL_PushEvent(&e);
  } else if (line.command == "wheel") {
    e.type = SDL_MOUSEWHEEL, e.wheel.windowID = window_id, e.wheel.y = std::stoi(line.words[0]);
    SDL_PushEvent(&e);
  } else if (line.command == "key") {
    const SDL_Keycode key = SDL_GetKeyFromName(line.words[0].c_str());
    e.type = SDL_KEYDOWN, e.key.windowID = window_id, e.key.state = SDL_PRESSED, e.key.keysym.sym = key;
    e.key.keysym.scancode = SDL_GetScancodeFromKey(key);
    SDL_PushEvent(&e);
    e.type = SDL_KEYUP, e.key.state = SDL_RELEASED;
    SDL_PushEvent(&e);
  } else if (line.command == "screenshot" || line.command == "grab") {
    shots.push_back(line.words[0]);
    e.type = screenshot_event, e.user.windowID = window_id, e.user.code = line.command == "grab";
    SDL_PushEvent(&e);
  } else if (line.command == "quit") {
    e.type = SDL_QUIT;
    SDL_PushEvent(&e);
  }
}

const char* kHelp =
    "glass view: drag to orbit about the target, wheel to zoom\n"
    "  v / V   next / previous debug view\n"
    "  m / M   next / previous shading model of every object (unlit, flat, gouraud, phong, normal_mapped)\n"
    "  f       next texture filter (nearest, bilinear, trilinear, anisotropic 16x)\n"
    "  t       threads: all cores / 1\n"
    "  n       samples per pixel at rest: 1, 4, 16\n"
    "  r       reset the camera\n"
    "  s       screenshot (out/view_<n>.png) and the glass render command that gives it\n"
    "  h, ?    these keys\n"
    "  q, Esc  quit\n";

struct SdlSession {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  SDL_Texture* texture = nullptr;
  ~SdlSession() {
    if (texture) SDL_DestroyTexture(texture);
    if (renderer) SDL_DestroyRenderer(renderer);
    if (window) SDL_DestroyWindow(window);
    SDL_Quit();
  }
};

}  // namespace

int run_view(const ViewArgs& args) {
  const glass::Scene loaded = args.scene.empty() ? glass::showcase_scene() : glass::load_scene(args.scene);
  const std::string name = args.scene.empty() ? "the showcase" : args.scene;
  std::vector<ScriptLine> script;
  if (!args.script.empty()) script = read_script(args.script);
  const int width = args.width > 0 ? args.width : loaded.settings.width;
  const int height = args.height > 0 ? args.height : loaded.settings.height;

  const char* driver = std::getenv("SDL_VIDEODRIVER");
  const bool headless_driver = driver && (std::string(driver) == "offscreen" || std::string(driver) == "dummy");
  if (!headless_driver && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw glass::Error(
        "glass view needs a display: neither DISPLAY nor WAYLAND_DISPLAY is set (xvfb-run -a glass view gives it a "
        "virtual one)");
  SdlSession sdl;
  if (SDL_Init(SDL_INIT_VIDEO) != 0) throw glass::Error(std::string("glass view: cannot open a window: ") + SDL_GetError());
  const std::string title = "Glass: " + name + " (h: keys)";
  sdl.window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width, height, 0);
  if (!sdl.window) throw glass::Error(std::string("glass view: cannot open a window: ") + SDL_GetError());
  sdl.renderer = SDL_CreateRenderer(sdl.window, -1, 0);
  if (!sdl.renderer) sdl.renderer = SDL_CreateRenderer(sdl.window, -1, SDL_RENDERER_SOFTWARE);
  if (!sdl.renderer) throw glass::Error(std::string("glass view: cannot draw into the window: ") + SDL_GetError());
  sdl.texture = SDL_CreateTexture(sdl.renderer, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING, width, height);
  if (!sdl.texture) throw glass::Error(std::string("glass view: cannot make the window's texture: ") + SDL_GetError());
  const Uint32 window_id = SDL_GetWindowID(sdl.window);
  const Uint32 screenshot_event = SDL_RegisterEvents(1);

  glass::Scene scene = loaded;
  const Orbit home = Orbit::of(loaded.camera);
  Orbit orbit = home;
  glass::View view = glass::View::color;
  constexpr int kViews = int(glass::View::quads) + 1;
  bool dragging = false, quit = false;
  Uint32 last_move = 0;
  int shown_samples = 0;  // of the image in the window; 0: none yet, or the camera moved since
  int shot_count = 0;
  int shading = -1, filter = -1;  // indices into kShadingModels and kFilters; -1: as the scene says
  int rest_samples = loaded.settings.samples;
  std::vector<std::string> shots;  // script screenshot paths, in order
  std::size_t next_line = 0;

  const auto render = [&](int samples) {
    const bool home_view = orbit.distance == home.distance && orbit.yaw == home.yaw && orbit.pitch == home.pitch;
    scene.camera.eye = home_view ? loaded.camera.eye : orbit.eye(loaded.camera);  // the scene's own bits at home
    glass::RenderOptions options;
    options.width = width, options.height = height, options.samples = samples, options.view = view;
    options.threads = scene.settings.threads;
    return glass::render(scene, options);
  };
  const auto render_command = [&](const fs::path& path) {
    std::string c = "glass render";
    if (!args.scene.empty()) c += " " + args.scene;
    c += " -o " + path.string() + " --size " + std::to_string(width) + "x" + std::to_string(height);
    c += " --eye " + triple(scene.camera.eye) + " --target " + triple(scene.camera.target);
    if (view != glass::View::color) c += std::string(" --view ") + glass::view_name(view);
    if (shading >= 0) c += std::string(" --shading ") + glass::shading_model_name(kShadingModels[std::size_t(shading)]);
    if (filter >= 0) c += " --filter " + std::string(kFilters[std::size_t(filter)]);
    if (rest_samples != loaded.settings.samples) c += " --samples " + std::to_string(rest_samples);
    if (scene.settings.threads != loaded.settings.threads) c += " --threads " + std::to_string(scene.settings.threads);
    return c;
  };
  const auto screenshot = [&](fs::path path) {
    if (path.empty()) path = fs::path("out") / ("view_" + std::to_string(++shot_count) + ".png");
    const glass::RenderResult r = render(rest_samples);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    glass::save_image(path, r.image);
    std::printf("wrote %s: %s\n", path.string().c_str(), render_command(path).c_str());
    std::fflush(stdout);
  };

  // The window's image: rendered with `samples`, encoded as a PNG's bytes are (encode_srgb8).
  int frames = 0;  // rendered into the window at one sample (while moving), and their time
  double frame_seconds = 0;
  const auto show = [&](int samples) {
    const glass::RenderResult r = render(samples);
    if (samples == 1) ++frames, frame_seconds += r.seconds;
    std::vector<Uint8> pixels(std::size_t(width) * std::size_t(height) * 4);
    for (std::size_t i = 0; i < r.image.pixels.size(); ++i) {
      const glass::vec4& p = r.image.pixels[i];
      pixels[4 * i + 0] = glass::encode_srgb8(p.r), pixels[4 * i + 1] = glass::encode_srgb8(p.g);
      pixels[4 * i + 2] = glass::encode_srgb8(p.b), pixels[4 * i + 3] = 255;
    }
    SDL_UpdateTexture(sdl.texture, nullptr, pixels.data(), width * 4);
    shown_samples = samples;
  };
  // What the window shows at rest, read back from it (the script's `grab`): each byte v saved as
  // v / 255 in a data PNG, so the file holds the window's bytes.
  const auto grab = [&](const fs::path& path) {
    if (shown_samples != rest_samples) show(rest_samples);
    SDL_RenderClear(sdl.renderer);
    SDL_RenderCopy(sdl.renderer, sdl.texture, nullptr, nullptr);
    std::vector<Uint8> bytes(std::size_t(width) * std::size_t(height) * 4);
    if (SDL_RenderReadPixels(sdl.renderer, nullptr, SDL_PIXELFORMAT_RGBA32, bytes.data(), width * 4) != 0)
      throw glass::Error(std::string("glass view: cannot read the window back: ") + SDL_GetError());
    glass::Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = glass::vec4(bytes[4 * i] / 255.0f, bytes[4 * i + 1] / 255.0f, bytes[4 * i + 2] / 255.0f, 1.0f);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    glass::save_image(path, image, glass::ColorRole::data);
    std::printf("wrote %s: the window's pixels\n", path.string().c_str());
    std::fflush(stdout);
  };

  std::printf("%s", kHelp);
  std::fflush(stdout);
  while (!quit) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (e.type == SDL_QUIT) quit = true;
      if (e.type == screenshot_event && !shots.empty()) {
        const fs::path path = shots.front();
        shots.erase(shots.begin());
        if (e.user.code == 1)
          grab(path);
        else
          screenshot(path);
      }
      if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT) dragging = true;
      if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT) dragging = false;
      if (e.type == SDL_MOUSEMOTION && (dragging || (e.motion.state & SDL_BUTTON_LMASK))) {
        orbit.yaw -= kRadiansPerPixel * e.motion.xrel;
        orbit.pitch = std::clamp(orbit.pitch + kRadiansPerPixel * e.motion.yrel, -0.49 * kPi, 0.49 * kPi);
        shown_samples = 0, last_move = SDL_GetTicks();
      }
      if (e.type == SDL_MOUSEWHEEL && e.wheel.y != 0) {
        orbit.distance *= std::pow(kZoomPerNotch, e.wheel.y);
        shown_samples = 0, last_move = SDL_GetTicks();
      }
      if (e.type == SDL_KEYDOWN) {
        const SDL_Keycode key = e.key.keysym.sym;
        const bool shift = (e.key.keysym.mod & KMOD_SHIFT) != 0;
        if (key == SDLK_q || key == SDLK_ESCAPE) quit = true;
        if (key == SDLK_v) {
          view = glass::View((int(view) + (shift ? kViews - 1 : 1)) % kViews);
          std::printf("view: %s\n", glass::view_name(view));
          std::fflush(stdout);
          shown_samples = 0;
        }
        if (key == SDLK_m) {
          const int n = int(kShadingModels.size());
          shading = shading < 0 ? (shift ? n - 1 : 0) : (shading + (shift ? n - 1 : 1)) % n;
          override_shading(scene, loaded, kShadingModels[std::size_t(shading)]);
          std::printf("shading: %s\n", glass::shading_model_name(kShadingModels[std::size_t(shading)]));
        }
        if (key == SDLK_f) {
          filter = (filter + 1) % int(kFilters.size());
          override_filter(scene, kFilters[std::size_t(filter)]);
          std::printf("filter: %s\n", std::string(kFilters[std::size_t(filter)]).c_str());
        }
        if (key == SDLK_t) {
          scene.settings.threads = scene.settings.threads == 1 ? 0 : 1;
          std::printf("threads: %s\n", scene.settings.threads == 1 ? "1" : "all cores");
        }
        if (key == SDLK_n) {
          rest_samples = rest_samples == 1 ? 4 : rest_samples == 4 ? 16 : 1;
          std::printf("samples at rest: %d\n", rest_samples);
        }
        if (key == SDLK_m || key == SDLK_f || key == SDLK_t || key == SDLK_n) std::fflush(stdout), shown_samples = 0;
        if (key == SDLK_r) orbit = home, shown_samples = 0;
        if (key == SDLK_s) screenshot({});
        if (key == SDLK_h || key == SDLK_QUESTION || key == SDLK_SLASH) std::printf("%s", kHelp), std::fflush(stdout);
      }
    }
    if (quit) break;
    // One frame: one sample per pixel while moving, the scene's own count once at rest.
    const bool resting = SDL_GetTicks() - last_move >= kRestMs;
    const int want = resting ? rest_samples : 1;
    if (shown_samples != want && !(shown_samples == rest_samples && !resting)) show(want);
    SDL_RenderClear(sdl.renderer);
    SDL_RenderCopy(sdl.renderer, sdl.texture, nullptr, nullptr);
    SDL_RenderPresent(sdl.renderer);
    if (!args.script.empty()) {  // one script line a frame, through the event queue
      if (next_line < script.size())
        push_events(script[next_line++], window_id, screenshot_event, shots);
      else
        quit = true;
    } else {
      SDL_Delay(shown_samples == want ? 10 : 0);
    }
  }
  if (frames > 0)
    std::printf("frames at 1 sample: %d, %.1f ms each to render (%.1f fps)\n", frames, 1000 * frame_seconds / frames,
                frames / frame_seconds);
  return 0;
}

#endif

}  // namespace glass_cli
