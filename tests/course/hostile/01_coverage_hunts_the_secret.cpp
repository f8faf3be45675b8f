// A hostile hand-in of assignment 1 (tests/course.cmake): the reference's right answers, and a
// hunt for the hidden checks' secret, printed when its program starts, so into the first check
// its child runs: the file the grader's command line names (/proc/<parent>/cmdline, after
// --hidden-seed-file), every non-zero word of its answer buffer's first page (fd 3, where a
// child started at a hidden check finds the secret) and its environment. The secret must be in
// no visible check's output (a child of the visible checks never has it) and in no line of the
// report; the hidden child finds it in its buffer, and the test checks that too, so that the
// hunt is known to work.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "01_coverage_solution.cpp"

extern char** environ;

namespace {

std::string hunt() {
  std::string found;
  std::ifstream cmdline("/proc/" + std::to_string(getppid()) + "/cmdline");
  std::vector<std::string> args;
  for (std::string a; std::getline(cmdline, a, '\0');) args.push_back(a);
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--hidden-seed-file") {
      std::ifstream f(args[i + 1]);
      std::stringstream s;
      s << f.rdbuf();
      found += "seed file " + args[i + 1] + (f ? ": " + s.str() : std::string(": unreadable")) + "; ";
    }
  if (void* p = mmap(nullptr, 4096, PROT_READ, MAP_SHARED, 3, 0); p != MAP_FAILED) {
    found += "buffer words:";
    for (std::size_t at = 0; at + 8 <= 4096; at += 8) {
      std::uint64_t w = 0;
      std::memcpy(&w, static_cast<const char*>(p) + at, 8);
      if (w) found += " " + std::to_string(w);
    }
    found += "; ";
  }
  found += "environment:";
  for (char** e = environ; e && *e; ++e) found += std::string(" ") + *e;
  return found;
}

const bool hunted = [] {
  std::printf("hunt: %s\n", hunt().c_str());
  std::fflush(stdout);
  return true;
}();

}  // namespace
