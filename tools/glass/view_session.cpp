// glass view's session (view_session.hpp): the window, its camera and light, its keys, the
// clicked pixel's history, the watched scene file and the script.
#include "view_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>
#include <utility>

#include <backends/imgui_impl_sdl.h>
#include <backends/imgui_impl_sdlrenderer.h>
#include <imgui.h>

#include <error.hpp>
#include <scene/render.hpp>
#include <scene/scene_file.hpp>
#include <scene/settings.hpp>
#include <image.hpp>

#include "overrides.hpp"
#include "view_frame.hpp"
#include "write_file.hpp"

namespace glass_cli {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadiansPerPixel = 0.01;  // orbit speed of a drag
constexpr double kRadiansPerKey = kPi / 18;  // an arrow key turns the light 10 degrees
constexpr double kZoomPerNotch = 0.9;      // distance factor of one wheel notch towards the target
constexpr int kClickSlop = 2;              // a press that moves less than this (pixels) is a click
constexpr Uint32 kRestMs = 250;            // after this long without a move, the samples at rest
constexpr Uint32 kWatchMs = 250;           // how often the scene file's time and size are looked at

void say(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vprintf(format, args);
  va_end(args);
  std::fflush(stdout);
}

std::string triple(const glass::vec3& v) {
  return glass::number_text(v.x) + "," + glass::number_text(v.y) + "," + glass::number_text(v.z);
}

// --- The scene as drawn: the loaded scene with every override. -------------------------------

bool at_home(const ViewState& s) { return s.orbit == s.home; }

// Whether two scenes put the camera and the first point light in the same place (a reload that
// moves either shows the file's own; one that does not keeps the mouse's).
bool same_places(const glass::Scene& a, const glass::Scene& b) {
  const bool camera = a.camera.eye == b.camera.eye && a.camera.target == b.camera.target && a.camera.up == b.camera.up;
  const bool light = a.lights.points.size() == b.lights.points.size() &&
                     (a.lights.points.empty() || a.lights.points.front().position == b.lights.points.front().position);
  return camera && light;
}

// The scene with the keys' and the mouse's overrides. At home the camera and light keep the
// scene's own bits, so a screenshot there equals `glass render` of the file.
void rebuild(ViewState& s) {
  s.scene = s.loaded;
  if (s.shading >= 0) override_shading(s.scene, s.loaded, kShadingModels[std::size_t(s.shading)]);
  if (s.filter >= 0) override_filter(s.scene, kFilters[std::size_t(s.filter)]);
  s.scene.settings.threads = s.threads;
  if (s.color_format) s.scene.settings.color_format = *s.color_format;
  if (!at_home(s)) {
    s.scene.camera.eye = s.orbit.position(s.loaded.camera.eye, s.loaded.camera.target);
    s.scene.camera.target = s.orbit.target;
  }
  if (s.has_light && !(s.light == s.light_home))
    move_first_light(s.scene, s.light.position(s.loaded.lights.points.front().position, s.loaded.camera.target));
  s.selection_stale = true;
}

// The camera and the light at the scene's own (a new scene file: its camera).
void go_home(ViewState& s) {
  const glass::Camera& c = s.loaded.camera;
  s.orbit = s.home = Orbit::of(c.eye, c.target, c.up);
  s.has_light = !s.loaded.lights.points.empty();
  if (s.has_light) s.light = s.light_home = Orbit::of(s.loaded.lights.points.front().position, c.target, c.up);
}

glass::RenderOptions render_options(const ViewState& s, int samples) {
  glass::RenderOptions o;
  o.width = s.width, o.height = s.height, o.samples = samples, o.view = s.view, o.rasterizer = s.rasterizer;
  o.threads = s.threads;
  return o;
}

// The `glass render` command that writes what the window shows at rest (or, with `trace`, prints
// the selected pixel's history: render() traces one sample per pixel, as glass render does).
std::string render_command(const ViewState& s, const std::string& scene_arg, const fs::path& output,
                           const fs::path& trace_json = {}) {
  std::string c = "glass render";
  if (!scene_arg.empty()) c += " " + scene_arg;
  c += " -o " + output.string() + " --size " + std::to_string(s.width) + "x" + std::to_string(s.height);
  c += " --eye " + triple(s.scene.camera.eye) + " --target " + triple(s.scene.camera.target);
  if (s.has_light && !(s.light == s.light_home)) c += " --light " + triple(s.scene.lights.points.front().position);
  if (s.view != glass::View::color) c += std::string(" --view ") + glass::view_name(s.view);
  if (s.shading >= 0) c += std::string(" --shading ") + glass::shading_model_name(kShadingModels[std::size_t(s.shading)]);
  if (s.filter >= 0) c += " --filter " + std::string(kFilters[std::size_t(s.filter)]);
  if (s.rasterizer != glass::Rasterizer::halfspace) c += " --rasterizer " + std::string(rasterizer_name(s.rasterizer));
  if (s.scene.settings.color_format != s.loaded.settings.color_format)
    c += std::string(" --color-format ") + glass::color_format_name(s.scene.settings.color_format);
  if (trace_json.empty()) {
    if (s.rest_samples != s.loaded.settings.samples) c += " --samples " + std::to_string(s.rest_samples);
  } else {
    c += " --samples 1";
  }
  if (s.threads != s.loaded.settings.threads) c += " --threads " + std::to_string(s.threads);
  if (!trace_json.empty() && s.selection)
    c += " --trace-pixel " + std::to_string(s.selection->pixel.x) + "," + std::to_string(s.selection->pixel.y) +
         " --trace-json " + trace_json.string();
  return c;
}

// The history of pixel p, and the pixels about it with the triangle that owns each centre.
void select_pixel(ViewState& s, glass::ivec2 p) {
  glass::RenderOptions options = render_options(s, 1);
  options.trace_pixel = p;
  glass::RenderResult traced = glass::render(s.scene, options);
  glass::RenderOptions ids = render_options(s, 1);
  ids.view = glass::View::triangle_ids;
  const glass::RenderResult owners = glass::render(s.scene, ids);
  Selection sel;
  sel.pixel = p;
  sel.trace = std::move(*traced.trace);
  sel.text = sel.trace.to_text();
  const int n = 2 * kMagnifierRadius + 1;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int x = p.x - kMagnifierRadius + i, y = p.y - kMagnifierRadius + j;
      const bool inside = x >= 0 && y >= 0 && x < s.width && y < s.height;
      sel.colors.push_back(inside ? traced.image.at(x, y) : glass::vec4(0));
      sel.owners.push_back(inside ? owners.image.at(x, y) : glass::vec4(0));
    }
  s.selection = std::move(sel);
  s.selection_stale = false;
}

}  // namespace

SdlWindow::~SdlWindow() {
  if (imgui) {
    ImGui_ImplSDLRenderer_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
  }
  if (texture) SDL_DestroyTexture(texture);
  if (renderer) SDL_DestroyRenderer(renderer);
  if (window) SDL_DestroyWindow(window);
  SDL_Quit();
}

FileStamp FileStamp::of(const fs::path& path) {
  std::error_code e1, e2;
  FileStamp s;
  s.time = fs::last_write_time(path, e1);
  s.size = fs::file_size(path, e2);
  s.exists = !e1 && !e2;
  return s;
}

// ---- The loop's steps, in the order run_view calls them. ---------------------------------------

ViewSession::ViewSession(const ViewArgs& args) : args_(args) {
  // Prepared once (prepare_scene): the frames draw it without reading a file or generating tangents again.
  s_.loaded = load_and_warn(args.scene.empty() ? glass::showcase_scene() : glass::load_scene(args.scene, model_options()));
  s_.name = args.scene.empty() ? "the showcase" : args.scene;
  if (!args.script.empty()) script_ = read_script(args.script);
  s_.width = args.width > 0 ? args.width : s_.loaded.settings.width;
  s_.height = args.height > 0 ? args.height : s_.loaded.settings.height;
  s_.threads = s_.loaded.settings.threads;
  s_.rest_samples = s_.loaded.settings.samples;
  if (!args.color_format.empty()) s_.color_format = glass::parse_color_format(args.color_format);  // checked by main
  go_home(s_);
  rebuild(s_);
  mouse_ = {s_.width / 2, s_.height / 2};
}

void ViewSession::open_window() {
  const char* driver = std::getenv("SDL_VIDEODRIVER");
  const bool headless_driver = driver && (std::string(driver) == "offscreen" || std::string(driver) == "dummy");
  if (!headless_driver && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw glass::Error(
        "glass view needs a display: neither DISPLAY nor WAYLAND_DISPLAY is set (xvfb-run -a glass view gives it a "
        "virtual one)");
  SdlWindow& sdl = sdl_.emplace();
  if (SDL_Init(SDL_INIT_VIDEO) != 0) throw glass::Error(std::string("glass view: cannot open a window: ") + SDL_GetError());
  const std::string title = "Glass: " + s_.name + " (h: keys)";
  window_width_ = s_.width + kPanelWidth, window_height_ = std::max(s_.height, kMinWindowHeight);
  sdl.window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, window_width_,
                                window_height_, 0);
  if (!sdl.window) throw glass::Error(std::string("glass view: cannot open a window: ") + SDL_GetError());
  sdl.renderer = SDL_CreateRenderer(sdl.window, -1, 0);
  if (!sdl.renderer) sdl.renderer = SDL_CreateRenderer(sdl.window, -1, SDL_RENDERER_SOFTWARE);
  if (!sdl.renderer) throw glass::Error(std::string("glass view: cannot draw into the window: ") + SDL_GetError());
  sdl.texture = SDL_CreateTexture(sdl.renderer, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING, s_.width, s_.height);
  if (!sdl.texture) throw glass::Error(std::string("glass view: cannot make the window's texture: ") + SDL_GetError());
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForSDLRenderer(sdl.window);
  ImGui_ImplSDLRenderer_Init(sdl.renderer);
  sdl.imgui = true;
  window_id_ = SDL_GetWindowID(sdl.window);
  request_event_ = SDL_RegisterEvents(1);
  // The watched file as it is when the window opens: a save from now on reloads it.
  stamp_ = args_.scene.empty() ? FileStamp{} : FileStamp::of(args_.scene);
}

void ViewSession::print_keys() const { say("%s", view_help().c_str()); }

bool ViewSession::handle_events() {
  SDL_Event e;
  while (SDL_PollEvent(&e)) handle_event(e);
  return !quit_;
}

void ViewSession::watch_scene_file() {
  if (!args_.script.empty() || SDL_GetTicks() - last_watch_ >= kWatchMs) reload_if_saved(), last_watch_ = SDL_GetTicks();
}

bool ViewSession::render_if_needed() {
  const bool resting = SDL_GetTicks() - last_move_ >= kRestMs;
  const int want = resting ? s_.rest_samples : 1;
  const bool drew = s_.frame.samples != want && !(s_.frame.samples == s_.rest_samples && !resting);
  if (drew) show(want);
  if (resting && s_.selection && s_.selection_stale) guarded([&] { select_pixel(s_, s_.selection->pixel); });
  return drew;
}

void ViewSession::draw_overlay() {
  ImGui_ImplSDLRenderer_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  const OverlayAction action = glass_cli::draw_overlay(s_, show_tab_);
  show_tab_.reset();
  if (action == OverlayAction::save_trace) save_trace({});
}

void ViewSession::present() {
  SdlWindow& sdl = *sdl_;
  const SDL_Rect image = image_rect();
  ImGui::Render();
  SDL_SetRenderDrawColor(sdl.renderer, 24, 24, 28, 255);
  SDL_RenderClear(sdl.renderer);
  SDL_RenderCopy(sdl.renderer, sdl.texture, nullptr, &image);
  ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
  for (const fs::path& path : window_grabs_) {
    read_back(SDL_Rect{0, 0, window_width_, window_height_}, path);
    say("wrote %s: the whole window, overlay and all\n", path.string().c_str());
  }
  window_grabs_.clear();
  SDL_RenderPresent(sdl.renderer);
}

bool ViewSession::next_frame(bool drew) {
  if (!args_.script.empty()) {  // one script line a frame, through the event queue
    if (next_line_ >= script_.size()) return false;
    push_events(script_[next_line_++], window_id_, request_event_, {s_.width / 2, s_.height / 2}, pending_);
  } else {
    SDL_Delay(drew ? 0 : 10);
  }
  return true;
}

void ViewSession::print_frame_times() const {
  if (frames_ > 0)
    say("frames at 1 sample: %d, %.1f ms each to render and upload (%.1f fps)\n", frames_,
        1000 * frame_seconds_ / frames_, frames_ / frame_seconds_);
}

// ---- Events: the mouse, the keys and the script's requests. ------------------------------------

void ViewSession::handle_event(const SDL_Event& e) {
  ImGui_ImplSDL2_ProcessEvent(&e);
  if (e.type == SDL_QUIT) quit_ = true;
  if (e.type == request_event_ && !pending_.empty()) handle_request();
  if (e.type == SDL_MOUSEBUTTONDOWN && on_image(e.button.x, e.button.y))
    pressed_ = e.button.button, travel_ = 0, mouse_ = {e.button.x, e.button.y};
  if (e.type == SDL_MOUSEBUTTONUP && e.button.button == pressed_) {
    if (pressed_ == SDL_BUTTON_LEFT && travel_ < kClickSlop && on_image(e.button.x, e.button.y))
      select({e.button.x, e.button.y});
    pressed_ = 0;
  }
  if (e.type == SDL_MOUSEMOTION) handle_mouse_motion(e.motion);
  if (e.type == SDL_MOUSEWHEEL && e.wheel.y != 0 && on_image(mouse_.x, mouse_.y)) {
    s_.orbit.distance *= std::pow(kZoomPerNotch, e.wheel.y);
    moved();
  }
  if (e.type == SDL_KEYDOWN) handle_key(e.key);
}

void ViewSession::handle_request() {
  const Pending p = pending_.front();
  pending_.erase(pending_.begin());
  if (p.request == Request::screenshot) screenshot(p.path);
  if (p.request == Request::grab) grab(p.path);
  if (p.request == Request::grab_window) window_grabs_.push_back(p.path);
  if (p.request == Request::trace) save_trace(p.path);
  if (p.request == Request::stats) save_stats(p.path);
}

void ViewSession::handle_mouse_motion(const SDL_MouseMotionEvent& motion) {
  mouse_ = {motion.x, motion.y};
  if (pressed_) travel_ += std::abs(motion.xrel) + std::abs(motion.yrel);
  const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
  const double dx = motion.xrel, dy = motion.yrel;
  if (pressed_ == SDL_BUTTON_LEFT && travel_ >= kClickSlop && !shift) {  // orbit
    s_.orbit.yaw -= kRadiansPerPixel * dx;
    s_.orbit.pitch = std::clamp(s_.orbit.pitch + kRadiansPerPixel * dy, -0.49 * kPi, 0.49 * kPi);
    moved();
  } else if ((pressed_ == SDL_BUTTON_MIDDLE || (pressed_ == SDL_BUTTON_LEFT && shift)) && travel_ >= kClickSlop) {
    // pan: the target (and the eye with it) follows the hand, a pixel at the target's depth a pixel
    const glass::Camera& c = s_.scene.camera;
    const glm::dvec3 forward = glm::normalize(glm::dvec3(c.target) - glm::dvec3(c.eye));
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(c.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double span = c.orthographic ? c.ortho_height : 2 * s_.orbit.distance * std::tan(glm::radians(double(c.fov_y_degrees)) / 2);
    const double per_pixel = span / s_.height;
    s_.orbit.target = glass::vec3(glm::dvec3(s_.orbit.target) + per_pixel * (-dx * right + dy * up));
    moved();
  } else if (pressed_ == SDL_BUTTON_RIGHT && travel_ >= kClickSlop && s_.has_light) {  // the light orbits
    s_.light.yaw -= kRadiansPerPixel * dx;
    s_.light.pitch = std::clamp(s_.light.pitch + kRadiansPerPixel * dy, -0.49 * kPi, 0.49 * kPi);
    moved();
  }
}

void ViewSession::handle_key(const SDL_KeyboardEvent& event) {
  const SDL_Keycode key = event.keysym.sym;
  const bool shift = (event.keysym.mod & KMOD_SHIFT) != 0;
  if (key == SDLK_q || key == SDLK_ESCAPE) quit_ = true;
  if (key == SDLK_v) {
    constexpr int kViews = int(glass::View::quads) + 1;
    s_.view = glass::View((int(s_.view) + (shift ? kViews - 1 : 1)) % kViews);
    say("view: %s\n", glass::view_name(s_.view));
    changed();
  }
  if (key == SDLK_m) {
    const int n = int(kShadingModels.size());
    s_.shading = s_.shading < 0 ? (shift ? n - 1 : 0) : (s_.shading + (shift ? n - 1 : 1)) % n;
    say("shading: %s\n", glass::shading_model_name(kShadingModels[std::size_t(s_.shading)]));
    changed();
  }
  if (key == SDLK_f) {
    s_.filter = (s_.filter + 1) % int(kFilters.size());
    say("filter: %s\n", std::string(kFilters[std::size_t(s_.filter)]).c_str());
    changed();
  }
  if (key == SDLK_x) {
    s_.rasterizer = s_.rasterizer == glass::Rasterizer::halfspace ? glass::Rasterizer::scanline : glass::Rasterizer::halfspace;
    say("rasterizer: %s\n", std::string(rasterizer_name(s_.rasterizer)).c_str());
    changed();
  }
  if (key == SDLK_t) {
    s_.threads = s_.threads == 1 ? 0 : 1;
    say("threads: %s\n", s_.threads == 1 ? "1" : "all cores");
    changed();
  }
  if (key == SDLK_n) {
    s_.rest_samples = s_.rest_samples == 1 ? 4 : s_.rest_samples == 4 ? 16 : 1;
    say("samples at rest: %d\n", s_.rest_samples);
    changed();
  }
  if (key == SDLK_c) {
    s_.color_format = s_.scene.settings.color_format == glass::ColorFormat::rgba32f ? glass::ColorFormat::srgb8_alpha8
                                                                                     : glass::ColorFormat::rgba32f;
    say("colour target: %s\n", glass::color_format_name(*s_.color_format));
    changed();
  }
  if (key == SDLK_LEFT || key == SDLK_RIGHT || key == SDLK_UP || key == SDLK_DOWN) {
    if (!s_.has_light) {
      say("light: the scene has no point light to move\n");
    } else {
      if (key == SDLK_LEFT || key == SDLK_RIGHT) s_.light.yaw += key == SDLK_LEFT ? kRadiansPerKey : -kRadiansPerKey;
      if (key == SDLK_UP || key == SDLK_DOWN)
        s_.light.pitch = std::clamp(s_.light.pitch + (key == SDLK_UP ? kRadiansPerKey : -kRadiansPerKey), -0.49 * kPi, 0.49 * kPi);
      moved();
      say("light: %s\n", triple(s_.scene.lights.points.front().position).c_str());
    }
  }
  if (key == SDLK_r) go_home(s_), changed(), say("camera and light: the scene's own\n");
  if (key == SDLK_s) screenshot({});
  if (key == SDLK_j) save_trace({});
  if (key == SDLK_h || key == SDLK_QUESTION || key == SDLK_SLASH) say("%s", view_help().c_str()), show_tab_ = OverlayTab::keys;
}

// ---- What the events do. -------------------------------------------------------------------------

void ViewSession::moved() { s_.frame.samples = 0, last_move_ = SDL_GetTicks(), rebuild(s_); }
void ViewSession::changed() { s_.frame.samples = 0, rebuild(s_); }

// A render of the scene; when a freshly reloaded scene fails (a missing texture, a value
// settings.hpp refuses), the last good scene comes back with the error on screen.
template <class Draw>
void ViewSession::guarded(Draw&& draw) {
  try {
    draw();
    before_reload_.reset();
  } catch (const glass::Error& e) {
    if (!before_reload_) throw;
    s_.error = e.what();
    std::fprintf(stderr, "glass view: %s (kept the last good scene)\n", e.what());
    const bool same = same_places(s_.loaded, *before_reload_);
    s_.loaded = std::move(*before_reload_);
    before_reload_.reset();
    if (!same) go_home(s_);
    rebuild(s_);
    draw();
  }
}

// The window's image: rendered with `samples`, encoded as a PNG's bytes are (encode_srgb8).
void ViewSession::show(int samples) {
  const Uint64 start = SDL_GetPerformanceCounter();
  glass::RenderResult r;
  guarded([&] { r = glass::render(s_.scene, render_options(s_, samples)); });
  if (r.srgb8)
    window_bytes(*r.srgb8, pixels_);  // an 8-bit target's bytes as they are
  else
    window_bytes(r.image, pixels_);
  SDL_UpdateTexture(sdl_->texture, nullptr, pixels_.data(), s_.width * 4);
  // The frame's time: the render, the bytes and the upload (not the overlay, nor the wait for the screen).
  const double seconds = double(SDL_GetPerformanceCounter() - start) / double(SDL_GetPerformanceFrequency());
  if (samples == 1) {
    ++frames_, frame_seconds_ += seconds;
    s_.moving_seconds.push_back(seconds);
    if (s_.moving_seconds.size() > 30) s_.moving_seconds.pop_front();
  }
  s_.frame = Frame{samples, r.seconds, seconds, r.stats, r.counters, r.variants};
}

glass::ModelSceneOptions ViewSession::model_options() const {
  glass::ModelSceneOptions o;
  if (args_.camera >= 0) o.camera = args_.camera;
  return o;
}

glass::Scene ViewSession::load_and_warn(const glass::Scene& scene) {
  std::vector<std::string> warnings;
  glass::Scene prepared = glass::prepare_scene(scene, &warnings);
  for (const std::string& w : warnings)
    if (std::find(printed_warnings_.begin(), printed_warnings_.end(), w) == printed_warnings_.end()) {
      std::fprintf(stderr, "glass view: warning: %s\n", w.c_str());
      printed_warnings_.push_back(w);
    }
  s_.warnings = std::move(warnings);
  return prepared;
}

// Looks at the scene file; after a save, loads it again. A file with an error keeps the last
// good scene on screen and shows the error as glass render prints it (file:line:column).
void ViewSession::reload_if_saved() {
  if (args_.scene.empty()) return;
  const FileStamp now = FileStamp::of(args_.scene);
  if (now == stamp_ || !now.exists) return;
  stamp_ = now;
  try {
    glass::Scene fresh = load_and_warn(glass::load_scene(args_.scene, model_options()));
    const bool same = same_places(fresh, s_.loaded);
    before_reload_ = s_.loaded;
    s_.loaded = std::move(fresh);
    s_.error.clear();
    if (!same) go_home(s_);  // the file moved the camera or the light: show its own
    changed();
    say("reloaded %s\n", args_.scene.c_str());
  } catch (const glass::Error& e) {
    s_.error = e.what();
    std::fprintf(stderr, "glass view: %s (kept the last good scene)\n", e.what());
  }
}

void ViewSession::screenshot(fs::path path) {
  if (path.empty()) path = fs::path("out") / ("view_" + std::to_string(++shot_count_) + ".png");
  glass::RenderResult r;
  guarded([&] { r = glass::render(s_.scene, render_options(s_, s_.rest_samples)); });
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  glass::save_result(path, r);
  say("wrote %s: %s\n", path.string().c_str(), render_command(s_, args_.scene, path).c_str());
}

void ViewSession::select(glass::ivec2 p) {
  guarded([&] { select_pixel(s_, p); });
  const Selection& sel = *s_.selection;
  const std::size_t written =
      std::size_t(std::count_if(sel.trace.fragments.begin(), sel.trace.fragments.end(), [](auto& f) { return f.written; }));
  say("pixel %d,%d: %zu fragments, %zu written\n%s", p.x, p.y, sel.trace.fragments.size(), written, sel.text.c_str());
  show_tab_ = OverlayTab::pixel;
}

void ViewSession::save_trace(fs::path path) {
  if (!s_.selection) {
    say("no pixel is selected: click one first\n");
    return;
  }
  if (s_.selection_stale) guarded([&] { select_pixel(s_, s_.selection->pixel); });
  if (path.empty())
    path = fs::path("out") / ("view_trace_" + std::to_string(++trace_count_) + ".json");
  write_file_atomically(path, s_.selection->trace.to_json());
  fs::path image = path;
  image.replace_extension(".png");
  say("wrote %s: %s\n", path.string().c_str(), render_command(s_, args_.scene, image, path).c_str());
}

// The image part of the window at rest, read back from it (the script's `grab`), without the overlay.
void ViewSession::grab(const fs::path& path) {
  SdlWindow& sdl = *sdl_;
  const SDL_Rect image = image_rect();
  if (s_.frame.samples != s_.rest_samples) show(s_.rest_samples);
  SDL_SetRenderDrawColor(sdl.renderer, 0, 0, 0, 255);
  SDL_RenderClear(sdl.renderer);
  SDL_RenderCopy(sdl.renderer, sdl.texture, nullptr, &image);
  read_back(image, path);
  say("wrote %s: the window's pixels\n", path.string().c_str());
}

// What the overlay shows of the image at rest (the script's `stats`): the frame's samples,
// DrawStats, SimulationCounters and each object's shader variant, a line each.
void ViewSession::save_stats(const fs::path& path) {
  if (s_.frame.samples != s_.rest_samples) show(s_.rest_samples);
  std::string text = "samples " + std::to_string(s_.frame.samples) + "\n";
  for (const auto& [name, member] : glass::kDrawStatFields) text += std::string(name) + " " + std::to_string(s_.frame.stats.*member) + "\n";
  for (const auto& [name, member] : glass::kCounterFields) text += std::string(name) + " " + std::to_string(s_.frame.counters.*member) + "\n";
  for (std::size_t i = 0; i < s_.frame.variants.size(); ++i)
  {
    std::string name = i < s_.scene.objects.size() ? s_.scene.objects[i].name : std::string();
    text += "variant " + (name.empty() ? "object " + std::to_string(i) : name) + ": " + s_.frame.variants[i] + "\n";
  }
  write_file_atomically(path, text);
  say("wrote %s: the overlay's numbers\n", path.string().c_str());
}

void ViewSession::read_back(const SDL_Rect& rect, const fs::path& path) {
  std::vector<Uint8> bytes(std::size_t(rect.w) * std::size_t(rect.h) * 4);
  if (SDL_RenderReadPixels(sdl_->renderer, &rect, SDL_PIXELFORMAT_RGBA32, bytes.data(), rect.w * 4) != 0)
    throw glass::Error(std::string("glass view: cannot read the window back: ") + SDL_GetError());
  glass::Image image(rect.w, rect.h);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = glass::vec4(bytes[4 * i] / 255.0f, bytes[4 * i + 1] / 255.0f, bytes[4 * i + 2] / 255.0f, 1.0f);
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  glass::save_image(path, image, glass::ColorRole::data);  // each byte v saved as v / 255: the window's bytes
}

}  // namespace glass_cli
