// glass view's --script (view.hpp lists the commands): one command a line, read and checked
// before the window opens (errors name the file and the line), then turned, one line a frame,
// into the SDL events a person's hand would make, so the same event loop handles them.
#pragma once

#include <SDL.h>

#include <filesystem>
#include <string>
#include <vector>

#include <math.hpp>

namespace glass_cli {

struct ScriptLine {
  int number = 0;
  std::string command;
  std::vector<std::string> words;
};

// What a script line asks of the event loop beyond input events (an SDL user event each, in order).
enum class Request { screenshot, grab, grab_window, trace, stats };

struct Pending {
  Request request;
  std::filesystem::path path;
};

// Throws glass::Error "<file>:<line>: ..." for a line it cannot run.
std::vector<ScriptLine> read_script(const std::filesystem::path& path);

// The events for one line, pushed onto SDL's queue; a request's path goes onto `pending`. A drag
// starts at `centre`. `copy` is an editor saving a file: it happens now, and the watcher sees it.
void push_events(const ScriptLine& line, Uint32 window_id, Uint32 request_event, glass::ivec2 centre,
                 std::vector<Pending>& pending);

}  // namespace glass_cli
