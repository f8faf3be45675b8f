// What the library asks of the operating system beyond the C++ standard library, in one place:
// POSIX's calls, or under MSVC (no <unistd.h>) the Windows C runtime's equivalents. Included
// by image.cpp and gltf.cpp only. (The Windows branch is compiled by no machine of this project.)
#pragma once

#include <filesystem>

#if defined(_WIN32)
#include <fcntl.h>
#include <io.h>
#include <process.h>
#include <sys/stat.h>
#else
#include <fcntl.h>
#include <unistd.h>
#endif

namespace glass::detail {

// This process's id, for the names of temporary files.
inline long process_id() {
#if defined(_WIN32)
  return long(::_getpid());
#else
  return long(::getpid());
#endif
}

// Creates path as an empty file (truncating one that is there). False, with errno set, when the
// system refuses (a read-only or full disk, no permission).
inline bool create_empty_file(const std::filesystem::path& path) {
#if defined(_WIN32)
  const int fd = ::_wopen(path.c_str(), _O_WRONLY | _O_CREAT | _O_TRUNC | _O_BINARY | _O_NOINHERIT, _S_IREAD | _S_IWRITE);
  if (fd < 0) return false;
  ::_close(fd);
#else
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  ::close(fd);
#endif
  return true;
}

}  // namespace glass::detail
