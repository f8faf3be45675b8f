// glass view's window as one object (view.hpp says what it does): the scene and the script,
// the SDL window, its renderer and texture, and what the loop keeps between frames. run_view
// (view.cpp) calls its steps in the order of a frame; each step is a member named for what it
// does, so the loop reads as its outline.
#pragma once

#include <SDL.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <scene/scene_file.hpp>

#include "view.hpp"
#include "view_overlay.hpp"
#include "view_script.hpp"
#include "view_state.hpp"

namespace glass_cli {

// The window, its renderer, its texture and ImGui's context, released in the reverse order.
struct SdlWindow {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  SDL_Texture* texture = nullptr;
  bool imgui = false;
  SdlWindow() = default;
  SdlWindow(const SdlWindow&) = delete;
  SdlWindow& operator=(const SdlWindow&) = delete;
  ~SdlWindow();
};

// The scene file's modification time and size: a save changes one of them.
struct FileStamp {
  std::filesystem::file_time_type time{};
  std::uintmax_t size = 0;
  bool exists = false;
  bool operator==(const FileStamp&) const = default;
  static FileStamp of(const std::filesystem::path& path);
};

class ViewSession {
 public:
  // Reads and prepares the scene (or the showcase) and reads the script; throws glass::Error
  // for a bad one, before any window opens.
  explicit ViewSession(const ViewArgs& args);

  // Opens the window with its overlay; throws glass::Error without a display or a window.
  void open_window();
  // The mouse and the keys, on the terminal.
  void print_keys() const;
  // Handles the events waiting in SDL's queue; false once one of them asked to quit.
  bool handle_events();
  // After a save of the scene file (looked at every 250 ms, every frame under a script), loads it again.
  void watch_scene_file();
  // Renders the image again when it lacks the samples it wants (one while moving, the samples at
  // rest once still), and the selected pixel's history once still; true when it rendered.
  bool render_if_needed();
  // The overlay's panel for this frame, and what its buttons ask.
  void draw_overlay();
  // The image and the overlay to the screen, and the whole window read back where the script asked.
  void present();
  // Under a script, its next line's events (false after its last line); else a short rest when
  // nothing was drawn.
  bool next_frame(bool drew);
  // How long the frames at one sample took.
  void print_frame_times() const;

 private:
  void handle_event(const SDL_Event& e);
  void handle_request();
  void handle_mouse_motion(const SDL_MouseMotionEvent& motion);
  void handle_key(const SDL_KeyboardEvent& key);

  void moved();
  void changed();
  template <class Draw>
  void guarded(Draw&& draw);
  void show(int samples);
  void reload_if_saved();
  // The scene file prepared (prepare_scene), its warnings printed to stderr (each once a session,
  // as glass render prints them) and kept for the overlay.
  glass::Scene load_and_warn(const glass::Scene& scene);
  glass::ModelSceneOptions model_options() const;  // --camera

  void screenshot(std::filesystem::path path);
  void select(glass::ivec2 p);
  void save_trace(std::filesystem::path path);
  void grab(const std::filesystem::path& path);
  void save_stats(const std::filesystem::path& path);
  void read_back(const SDL_Rect& rect, const std::filesystem::path& path);

  bool on_image(int x, int y) const { return x >= 0 && y >= 0 && x < s_.width && y < s_.height; }
  SDL_Rect image_rect() const { return SDL_Rect{0, 0, s_.width, s_.height}; }

  const ViewArgs args_;
  ViewState s_;
  std::vector<ScriptLine> script_;

  std::optional<SdlWindow> sdl_;  // from open_window
  int window_width_ = 0, window_height_ = 0;
  Uint32 window_id_ = 0, request_event_ = 0;

  bool quit_ = false;
  Uint32 last_move_ = 0;
  int shot_count_ = 0, trace_count_ = 0;
  std::vector<Pending> pending_;  // the script's requests, in order
  std::size_t next_line_ = 0;
  std::optional<OverlayTab> show_tab_ = OverlayTab::keys;
  std::optional<glass::Scene> before_reload_;  // the last good scene while a reloaded one is tried
  FileStamp stamp_;
  std::vector<std::string> printed_warnings_;  // said on stderr already
  Uint32 last_watch_ = 0;

  // The window's image: rendered with `samples`, encoded as a PNG's bytes are (encode_srgb8).
  std::vector<std::uint8_t> pixels_;  // the window's bytes (view_frame.hpp)
  int frames_ = 0;  // rendered into the window at one sample (while moving), and their time
  double frame_seconds_ = 0;
  std::vector<std::filesystem::path> window_grabs_;  // read back after the next frame is drawn, overlay and all

  glass::ivec2 mouse_{0, 0};  // the last position seen
  int pressed_ = 0;           // the button held (SDL_BUTTON_*), 0 none
  int travel_ = 0;            // pixels moved since it was pressed
};

}  // namespace glass_cli
