// glass view's --script (view_script.hpp).
#include "view_script.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <error.hpp>

namespace glass_cli {

namespace fs = std::filesystem;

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
    const std::string at = path.string() + ":" + std::to_string(number) + ": ";
    const auto need = [&](std::size_t least, std::size_t most, const char* usage) {
      if (line.words.size() < least || line.words.size() > most) throw glass::Error(at + "expected '" + usage + "'");
    };
    const auto need_int = [&](const std::string& w) {
      char* end = nullptr;
      const long v = std::strtol(w.c_str(), &end, 10);
      if (w.empty() || *end != '\0' || v < -100000 || v > 100000)
        throw glass::Error(at + "'" + w + "' is not a whole number of -100000 to 100000");
    };
    const std::string& c = line.command;
    if (c == "drag") {
      need(2, 3, "drag DX DY [left|middle|right]");
      need_int(line.words[0]), need_int(line.words[1]);
      if (line.words.size() == 3 && line.words[2] != "left" && line.words[2] != "middle" && line.words[2] != "right")
        throw glass::Error(at + "'" + line.words[2] + "' is not a mouse button (left, middle, right)");
    } else if (c == "click") {
      need(2, 2, "click X Y");
      need_int(line.words[0]), need_int(line.words[1]);
    } else if (c == "wheel") {
      need(1, 1, "wheel N");
      need_int(line.words[0]);
    } else if (c == "key") {
      need(1, 1, "key NAME");
      if (SDL_GetKeyFromName(line.words[0].c_str()) == SDLK_UNKNOWN)
        throw glass::Error(at + "'" + line.words[0] + "' is not an SDL key name");
    } else if (c == "screenshot" || c == "grab" || c == "grab_window" || c == "trace" || c == "stats") {
      need(1, 1, (c + " PATH").c_str());
    } else if (c == "copy") {
      need(2, 2, "copy FROM TO");
    } else if (c == "quit") {
      need(0, 0, "quit");
    } else {
      throw glass::Error(at + "unknown command '" + c +
                         "' (drag, click, wheel, key, screenshot, grab, grab_window, trace, stats, copy, quit)");
    }
    lines.push_back(line);
  }
  return lines;
}

void push_events(const ScriptLine& line, Uint32 window_id, Uint32 request_event, glass::ivec2 centre,
                 std::vector<Pending>& pending) {
  SDL_Event e{};
  const auto button = [&](Uint32 type, Uint8 which, int x, int y) {
    e = {};
    e.type = type, e.button.windowID = window_id, e.button.button = which, e.button.x = x, e.button.y = y;
    e.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED, e.button.clicks = 1;
    SDL_PushEvent(&e);
  };
  const std::string& c = line.command;
  if (c == "drag") {
    const int dx = std::stoi(line.words[0]), dy = std::stoi(line.words[1]);
    const std::string name = line.words.size() == 3 ? line.words[2] : "left";
    const Uint8 which = name == "right" ? SDL_BUTTON_RIGHT : name == "middle" ? SDL_BUTTON_MIDDLE : SDL_BUTTON_LEFT;
    button(SDL_MOUSEBUTTONDOWN, which, centre.x, centre.y);
    e = {};
    e.type = SDL_MOUSEMOTION, e.motion.windowID = window_id, e.motion.state = SDL_BUTTON(which);
    e.motion.x = centre.x + dx, e.motion.y = centre.y + dy, e.motion.xrel = dx, e.motion.yrel = dy;
    SDL_PushEvent(&e);
    button(SDL_MOUSEBUTTONUP, which, centre.x + dx, centre.y + dy);
  } else if (c == "click") {
    const int x = std::stoi(line.words[0]), y = std::stoi(line.words[1]);
    e.type = SDL_MOUSEMOTION, e.motion.windowID = window_id, e.motion.x = x, e.motion.y = y;
    SDL_PushEvent(&e);
    button(SDL_MOUSEBUTTONDOWN, SDL_BUTTON_LEFT, x, y);
    button(SDL_MOUSEBUTTONUP, SDL_BUTTON_LEFT, x, y);
  } else if (c == "wheel") {
    e.type = SDL_MOUSEWHEEL, e.wheel.windowID = window_id, e.wheel.y = std::stoi(line.words[0]);
    SDL_PushEvent(&e);
  } else if (c == "key") {
    const SDL_Keycode key = SDL_GetKeyFromName(line.words[0].c_str());
    e.type = SDL_KEYDOWN, e.key.windowID = window_id, e.key.state = SDL_PRESSED, e.key.keysym.sym = key;
    e.key.keysym.scancode = SDL_GetScancodeFromKey(key);
    SDL_PushEvent(&e);
    e.type = SDL_KEYUP, e.key.state = SDL_RELEASED;
    SDL_PushEvent(&e);
  } else if (c == "screenshot" || c == "grab" || c == "grab_window" || c == "trace" || c == "stats") {
    const Request r = c == "screenshot" ? Request::screenshot
                      : c == "grab"     ? Request::grab
                      : c == "trace"    ? Request::trace
                      : c == "stats"    ? Request::stats
                                        : Request::grab_window;
    pending.push_back({r, line.words[0]});
    e.type = request_event, e.user.windowID = window_id;
    SDL_PushEvent(&e);
  } else if (c == "copy") {
    std::error_code error;
    fs::copy_file(line.words[0], line.words[1], fs::copy_options::overwrite_existing, error);
    if (error) throw glass::Error("copy " + line.words[0] + " " + line.words[1] + ": " + error.message());
  } else if (c == "quit") {
    e.type = SDL_QUIT;
    SDL_PushEvent(&e);
  }
}

}  // namespace glass_cli
