// Writing a text file (a trace's JSON) the way save_image writes an image: to a temporary file
// beside `path`, renamed into place, so a failure leaves neither a half-written file nor the
// temporary. glass render --trace-json and glass view's j key both write with it.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <error.hpp>

namespace glass_cli {

inline void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  fs::path tmp = path;
  tmp += ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw glass::Error("cannot write " + glass::detail::in_quotes(path.string()));
    }
  }
  std::error_code error;
  fs::rename(tmp, path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw glass::Error("cannot write " + glass::detail::in_quotes(path.string()) + ": " + error.message());
  }
}

}  // namespace glass_cli
