// What accuracy costs in time: measures every accuracy knob and writes <out>/accuracy/
// (report.md, report.csv, tradeoff.png, and per knob its images, difference heat maps and a
// contact sheet):
//   accuracy_cost [out-dir] [--fast] [--runs N] [--size WxH]
//   accuracy_cost --chart-from out/accuracy    tradeoff.png again from report.csv and report.md
// --fast is the test suite's mode (small images, lesson 7's mesh small, one run, no warm-up).
// The whole report is rewritten each run; bash scripts/accuracy_cost.sh builds and runs it.
#include <sys/utsname.h>

#include <charconv>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "accuracy_cost.hpp"

namespace {

int whole_number(const std::string& what, const char* text) {
  int value = 0;
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, value);
  if (error != std::errc() || rest != end || rest == text)
    throw glass::Error(what + " must be a whole number, got '" + std::string(text) + "'");
  return value;
}

// "AMD EPYC 7B13, 2 cores, Debian GNU/Linux 12 (bookworm)": what the report was measured on.
std::string machine() {
  std::string cpu = "unknown CPU", os;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::ifstream release("/etc/os-release");
  for (std::string line; std::getline(release, line);)
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      os = line.substr(12);
      if (os.size() >= 2 && os.front() == '"') os = os.substr(1, os.size() - 2);
    }
  std::string text = cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
  if (!os.empty()) text += ", " + os;
  return text;
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return buffer;
}

}  // namespace

int main(int argc, char** argv) try {
  std::filesystem::path out = "out";
  accuracy_cost::Options options;
  bool out_given = false;
  for (int i = 1; i < argc; ++i)  // --fast first, so that --runs and --size change it wherever they are
    if (std::string(argv[i]) == "--fast") options = accuracy_cost::fast_options();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--fast") {
      continue;
    } else if (arg == "--runs" && i + 1 < argc) {
      options.runs = whole_number("--runs", argv[++i]);
    } else if (arg == "--size" && i + 1 < argc) {
      const std::string size = argv[++i];
      const std::size_t x = size.find('x');
      if (x == std::string::npos) throw glass::Error("--size must be WxH, got '" + size + "'");
      options.width = whole_number("--size's width", size.substr(0, x).c_str());
      options.height = whole_number("--size's height", size.substr(x + 1).c_str());
    } else if (arg == "--chart-from" && i + 1 < argc) {  // the picture again from a written report
      accuracy_cost::redraw_picture(argv[++i]);
      std::cout << "wrote " << (std::filesystem::path(argv[i]) / "tradeoff.png").string() << " from its report\n";
      return 0;
    } else if (!arg.empty() && arg[0] != '-' && !out_given) {
      out = arg;
      out_given = true;
    } else {
      throw glass::Error("unknown argument '" + arg + "' (usage: accuracy_cost [out-dir] [--fast] [--runs N] [--size WxH], or --chart-from DIR)");
    }
  }
  std::cout << "accuracy_cost: every knob at 1 and 2 threads, " << options.runs << " timed runs after " << options.warmup
            << " warm-up; the machine is noisy, so read the times relative to each other\n";
  accuracy_cost::Report report = accuracy_cost::run(options, std::cout);
  report.date = today();
  report.machine = machine();
  const std::filesystem::path dir = out / "accuracy";
  accuracy_cost::write_report(report, dir);
  for (const accuracy_cost::KnobResult& k : report.knobs) std::cout << k.title << ": " << k.buys << "\n";
  std::cout << "wrote " << (dir / "report.md").string() << ", report.csv, tradeoff.png and the images, in "
            << accuracy_cost::fixed(report.seconds, 0) << " s\n";
} catch (const std::exception& e) {
  const std::string what = e.what();  // the header's own errors already say where they come from
  std::cerr << (what.rfind("accuracy_cost: ", 0) == 0 ? "" : "accuracy_cost: ") << what << "\n";
  return 1;
}
