// The graders' shared part: checks with points, a readable report, Gradescope's results.json,
// generated cases that stop at the first failing one, and pictures compared with a difference
// image. Each assignment's grader.cpp lists its checks; Glass's own stage is the reference.
//
// The student's code never runs in the grader's process. One grader.cpp makes two programs:
//
//   grade_NN [--student EXE] [--json results.json] [--out DIR] [--time-limit S] [--hide DIR]...
//            [--hidden-seed-file FILE]
//
// is the grader (the parent), linked with the assignment's own stub, and EXE (default: this
// program's name + "_student") is the same grader.cpp linked with the student's file (the child).
// The parent starts the child, which runs the checks in order and records the value of every
// call of a student function (STUDENT_CALL, below) into a buffer they share; for each check the
// parent then runs the same check itself, taking the student's values from the buffer, and
// compares them with Glass's. So the parent alone computes the expected values, compares and
// writes the report and results.json; whatever the child does (forge a score, crash, hang,
// print, exit) can only make its own answers wrong. A check that stops the child (a crash, an
// exception, a time-out, a flood) fails, named, and a new child goes on from the next check.
// The child runs with a time limit per check (wall clock, the parent's; --time-limit), an
// address-space limit, no processes of its own (threads only), no file writes, 1 MiB of output
// a check, an empty working directory and environment, from a private copy of its program; as
// nobody when the grader runs as root; and, where the grader may (root with CAP_SYS_ADMIN, not
// in an unprivileged container), with the grader's folders (--hide, the grader's and the child's
// own, --out, --json's) covered by empty ones.
//
// Grader code must take the same path in both programs: it may branch on the student's values
// (they are the same in both), not on being the parent or the child.
//
// Hidden checks (Grader::seeded_check's twins, or any check whose visibility is not "visible")
// come after every visible one. A twin draws the same kind of cases as its visible check from a
// seed made from the run's secret (FILE's number: the autograder zip's `hidden_seed`, which the
// instructor sets or make_bundle.sh draws; without FILE, one drawn now), so a hand-in tuned to the
// visible cases, whose seeds are public, meets cases nobody could see before it ran. The secret
// reaches the child through the answer buffer, and only a child that starts at a hidden check:
// never a child running a visible check, whose output a student sees, nor anyone's command line.
//
// The report prints one line per check (PASS/FAIL, points, what it checks, and for a failure the
// first failing input as a call the student can paste into a test; for a crash, a time-out, an
// exception or a flood, what happened and in which call), and the score. A hidden check's lines
// say only its name, PASS/FAIL, its points and what it checks: its cases, the student's answers,
// Glass's and what the student's code printed go to results.json alone. With --json it also
// writes Gradescope's autograder format ({"score", "execution_time", "stdout_visibility",
// "tests": [{"name", "number", "score", "max_score", "status", "visibility", "execution_time",
// "output"}]}), rewritten after each check. Pictures go to --out (default grader_output/):
// <check>_expected.png, <check>_student.png and <check>_difference.png.
// The exit status is 0 for full marks, 1 otherwise, 2 for a bad command line.
#pragma once

#include <cxxabi.h>
#include <fcntl.h>
#include <grp.h>
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include <glass.hpp>

namespace course {

// What one check found: passed or not, and what to tell the student.
struct Verdict {
  bool passed = false;
  std::string message;
  double right = -1;  // a picture check's fraction of pixels that agree (for partial credit), else -1
};
inline Verdict pass(std::string message) { return {true, std::move(message), -1}; }
inline Verdict fail(std::string message) { return {false, std::move(message), -1}; }

// Values as C++ a student can paste: 0.3f as 0.300000012f (every float printed exactly).
inline std::string str(float v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.9gf", double(v));
  return s;
}
inline std::string str(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}
inline std::string str(std::int64_t v) { return std::to_string(v); }
inline std::string str(int v) { return std::to_string(v); }
inline std::string str(bool v) { return v ? "true" : "false"; }
inline std::string str(glm::vec2 v) { return "glm::vec2(" + str(v.x) + ", " + str(v.y) + ")"; }
inline std::string str(glm::vec3 v) { return "glm::vec3(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
inline std::string str(glm::vec4 v) {
  return "glm::vec4(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ", " + str(v.w) + ")";
}

// Generated cases come from fixed seeds (SplitMix64), so every run, and every student, gets the
// same cases, and a failing case is the same the next time.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // An integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) { return lo + std::int64_t(next() % std::uint64_t(hi - lo + 1)); }
  // A float in [lo, hi), from 24 random bits.
  float uniform(float lo, float hi) { return lo + (hi - lo) * float(next() >> 40) * 0x1p-24f; }
  glm::vec3 unit_vector() {  // uniform on the sphere (rejection from the cube)
    for (;;) {
      const glm::vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const float l2 = glm::dot(v, v);
      if (l2 > 0.01f && l2 <= 1.0f) return v / std::sqrt(l2);
    }
  }

 private:
  std::uint64_t state_;
};

// ---- The student's answers: recorded in the child, replayed in the parent ----------------------
namespace detail {

// Records in the shared buffer: a 32-bit tag, then its payload. The tag is the payload's size + 1
// for an answer, kThrew for "the student's call threw" (payload: the message), 0 for the end.
// The child writes the payload before the tag, so a child killed mid-record leaves no half record.
constexpr std::uint32_t kThrew = 0xFFFFFFFFu;

struct Answers {
  unsigned char* data = nullptr;
  std::size_t size = 0, pos = 0;
};

// The child's buffer (fd 3, mapped by the child's Grader); in the parent, the buffer replayed.
inline Answers recording, replaying;
inline bool is_child = false;

// Where the replay ran out of answers (the call the child never answered), or what it threw.
struct Stop {
  bool stopped = false;
  std::string expression, threw;
  long long calls = 0;             // the student calls answered before it
  long long case_index = -1;       // every_case's case, if any
  std::string case_call;           // that case written out as a call
};
inline Stop stop;
inline long long calls = 0, current_case = -1;

[[noreturn]] inline void child_out_of_space() {
  std::fputs("grader: the student's answers outgrew the grader's buffer\n", stderr);
  std::fflush(nullptr);
  _exit(5);
}

inline void child_write(std::uint32_t tag, const void* payload, std::size_t n) {
  Answers& a = recording;
  if (a.pos + 8 + n > a.size) child_out_of_space();
  if (n) std::memcpy(a.data + a.pos + 4, payload, n);
  std::memcpy(a.data + a.pos, &tag, 4);  // after the payload: a half-written record has no tag
  a.pos += 4 + n;
}

template <class T>
struct Bytes {  // trivially copyable values, and vectors of them
  static_assert(std::is_trivially_copyable_v<T>, "a student function's result must be trivially copyable or a vector");
  static const void* data(const T& v) { return &v; }
  static std::size_t size(const T&) { return sizeof(T); }
  static bool read(T& v, const unsigned char* p, std::size_t n) {
    if (n != sizeof(T)) return false;
    std::memcpy(&v, p, n);
    return true;
  }
};
template <class U>
struct Bytes<std::vector<U>> {
  static_assert(std::is_trivially_copyable_v<U>);
  static const void* data(const std::vector<U>& v) { return v.data(); }
  static std::size_t size(const std::vector<U>& v) { return v.size() * sizeof(U); }
  static bool read(std::vector<U>& v, const unsigned char* p, std::size_t n) {
    if (n % sizeof(U)) return false;
    v.resize(n / sizeof(U));
    if (n) std::memcpy(v.data(), p, n);
    return true;
  }
};

inline std::string current_exception_type() {
  const std::type_info* t = abi::__cxa_current_exception_type();
  if (!t) return "an unknown exception";
  int status = 0;
  char* name = abi::__cxa_demangle(t->name(), nullptr, nullptr, &status);
  std::string s = status == 0 && name ? name : t->name();
  std::free(name);
  return s;
}

// In the child: the student threw; record it and end (the parent names the call).
[[noreturn]] inline void child_threw(const std::string& message) {
  child_write(kThrew, message.data(), message.size());
  std::fflush(nullptr);
  _exit(0);
}

// In the parent: the next answer, or (once the child's answers run out) a default value, with
// `stop` saying where; the check then fails with the child's fate, whatever it computes.
template <class T>
T replay(const char* expression) {
  T v{};
  Answers& a = replaying;
  if (stop.stopped) return v;
  std::uint32_t tag = 0;
  if (a.pos + 4 <= a.size) std::memcpy(&tag, a.data + a.pos, 4);
  const std::size_t n = tag == kThrew ? 0 : std::size_t(tag) - 1;
  if (tag == kThrew) {
    std::size_t len = 0;
    while (a.pos + 4 + len < a.size && len < 400 && a.data[a.pos + 4 + len]) ++len;
    stop.threw.assign(reinterpret_cast<const char*>(a.data + a.pos + 4), len);
    for (char& c : stop.threw)  // one line: the child wrote it, and may not write the report's lines
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  if (tag == 0 || tag == kThrew || a.pos + 4 + n > a.size || !Bytes<T>::read(v, a.data + a.pos + 4, n)) {
    stop.stopped = true, stop.expression = expression, stop.calls = calls, stop.case_index = current_case;
    return T{};
  }
  a.pos += 4 + n;
  ++calls;
  return v;
}

}  // namespace detail

// A call of the student's code, e.g. STUDENT_CALL(student::wrap(i, size, w)): in the child it is
// made and its value recorded (a throw is recorded and ends the child); in the parent (which is
// linked with the assignment's stub) it is not made, and the child's value is returned.
template <class F>
auto answer(const char* expression, F&& call) -> std::decay_t<std::invoke_result_t<F&>> {
  using T = std::decay_t<std::invoke_result_t<F&>>;
  if (!detail::is_child) return detail::replay<T>(expression);
  T v = [&]() -> T {
    try {
      return call();
    } catch (const std::exception& e) {
      detail::child_threw(std::string("threw ") + detail::current_exception_type() + ": " + e.what());
    } catch (...) {
      detail::child_threw("threw " + detail::current_exception_type() + " (not a std::exception)");
    }
  }();
  detail::child_write(std::uint32_t(detail::Bytes<T>::size(v) + 1), detail::Bytes<T>::data(v), detail::Bytes<T>::size(v));
  return v;
}
#define STUDENT_CALL(...) ::course::answer(#__VA_ARGS__, [&]() { return __VA_ARGS__; })

// Runs check_case(i) for i in [0, count): each returns nothing when the case agrees, or the
// case written out. The verdict names the first failing case and how many failed.
template <class F>
Verdict every_case(std::size_t count, F&& check_case) {
  std::size_t failures = 0;
  std::string first;
  std::size_t first_index = 0;
  for (std::size_t i = 0; i < count; ++i) {
    detail::current_case = (long long)i;
    const bool was_stopped = detail::stop.stopped;
    std::optional<std::string> wrong = check_case(i);
    if (!was_stopped && detail::stop.stopped) {  // the case the child stopped in: its inputs, as a call
      detail::stop.case_call = wrong ? wrong->substr(0, wrong->find(" returned")) : std::string();
      break;
    }
    if (wrong && failures++ == 0) first = *wrong, first_index = i;
  }
  detail::current_case = -1;
  if (failures == 0) return pass("all " + std::to_string(count) + " cases agree with Glass");
  return fail(std::to_string(failures) + " of " + std::to_string(count) + " cases differ; the first (case " +
              std::to_string(first_index) + "): " + first);
}

// |a - b| within tol, for floats that may be NaN (a NaN never agrees).
inline bool near(float a, float b, float tol) { return std::abs(a - b) <= tol; }
inline bool near(glm::vec2 a, glm::vec2 b, float tol) { return near(a.x, b.x, tol) && near(a.y, b.y, tol); }
inline bool near(glm::vec3 a, glm::vec3 b, float tol) { return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol); }
inline bool near(glm::vec4 a, glm::vec4 b, float tol) { return near(glm::vec3(a), glm::vec3(b), tol) && near(a.w, b.w, tol); }

// Per check: Gradescope's visibility ("visible", "hidden", "after_due_date", "after_published";
// anything but "visible" is a hidden check, run after every visible one, its cases from
// Grader::hidden_seed), a time limit other than the grader's, and partial credit for a picture
// check: a failed picture with a fraction f of its pixels right, above `partial_floor`, gets
// points · (f − floor) / (1 − floor).
struct CheckOptions {
  std::string visibility = "visible";
  double time_limit = 0;     // seconds of wall clock; 0: the grader's (--time-limit, default 10)
  double partial_floor = -1;  // in [0, 1); -1: all of the points or none
  bool hidden() const { return visibility != "visible"; }
};

// The hidden twins' visibility: Gradescope shows them to the student after the due date (the
// late due date, if there is one), not before, so a hand-in cannot be tuned to them while the
// assignment is open, and a student still learns afterwards which case failed and why.
inline const char* const kHiddenVisibility = "after_due_date";

class Grader {
 public:
  // `title`: e.g. "Assignment 1: edge functions and the top-left rule". Reads the command line.
  Grader(std::string title, int argc, char** argv) : title_(std::move(title)), out_("grader_output") {
    long from = -1;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const bool has_value = i + 1 < argc;
      if (a == "--child" && has_value) {
        from = std::atol(argv[++i]);
      } else if ((a == "--json" || a == "--out" || a == "--student" || a == "--hide" || a == "--hidden-seed-file") &&
                 has_value) {
        const std::filesystem::path value = argv[++i];
        if (a == "--json") json_ = value;
        else if (a == "--out") out_ = value;
        else if (a == "--student") student_ = value;
        else if (a == "--hide") hide_.push_back(value);
        else seed_file_ = value;
      } else if (a == "--time-limit" && has_value && std::atof(argv[i + 1]) > 0) {
        time_limit_ = std::atof(argv[++i]);
      } else {
        std::cerr << argv[0] << ": unknown argument '" << a << "'\nusage: " << argv[0]
                  << " [--student EXE] [--json results.json] [--out DIR] [--time-limit SECONDS] [--hide DIR]..."
                     " [--hidden-seed-file FILE]\n";
        std::exit(2);
      }
    }
    if (from >= 0) {
      start_child(std::size_t(from));
      return;
    }
    if (student_.empty()) student_ = std::string(argv[0]) + "_student";
    if (::access(student_.c_str(), X_OK) != 0) {
      std::cerr << argv[0] << ": " << student_.string() << ": no such program (the student's build of this grader)\n";
      std::exit(2);
    }
    prctl(PR_SET_DUMPABLE, 0);  // no process of the same user may trace the grader or read its memory
    read_secret(argv[0]);
    for (const std::filesystem::path& p : {std::filesystem::path(argv[0]), student_})
      hide_.push_back(std::filesystem::absolute(p).parent_path());
    // Made now, so that they exist (and are covered) when the first child starts.
    std::filesystem::create_directories(out_);
    hide_.push_back(std::filesystem::absolute(out_));
    if (!json_.empty()) {
      if (json_.has_parent_path()) std::filesystem::create_directories(json_.parent_path());
      hide_.push_back(std::filesystem::absolute(json_).parent_path());
    }
    std::cout << title_ << "\n\n";
  }
  Grader(const Grader&) = delete;
  Grader& operator=(const Grader&) = delete;
  ~Grader() {
    end_session();
    if (!private_.empty()) std::filesystem::remove_all(private_, ignored_);
  }

  const std::filesystem::path& output_dir() const { return out_; }

  // Runs one check worth `points`: the student's calls in the child, then the comparison here.
  // A hidden check (options.hidden()) comes after every visible one.
  void check(const std::string& name, double points, const std::string& what, const std::function<Verdict()>& run,
             const CheckOptions& options = {}) {
    const bool hidden = options.hidden();
    if (!hidden && hidden_begun_)
      throw glass::Error("the grader's check " + name + " is visible but comes after a hidden check (hidden checks come last)");
    const bool first_hidden = hidden && !hidden_begun_;
    hidden_begun_ = hidden_begun_ || hidden;
    in_hidden_ = hidden;  // what hidden_seed() allows
    const std::size_t index = checks_++;
    if (detail::is_child) return run_in_child(index, run, hidden);
    if (first_hidden)
      std::printf("\nHidden checks, which Gradescope shows after the due date. Their cases come from %s.\n"
                  "This report says only whether each passed; results.json has their cases, your answers and Glass's.\n\n",
                  secret_drawn_ ? ("seed " + std::to_string(secret_) + ", drawn for this run (a file holding it, given as\n"
                                   "--hidden-seed-file, draws them again)").c_str()
                                : "the instructor's seed, which this report does not show");
    results_.push_back({name, points, 0, false, "the grader stopped in this check", options.visibility, 0});
    write_json();
    const double limit = options.time_limit > 0 ? options.time_limit : time_limit_;
    const Outcome end = wait_for(index, limit, hidden);

    detail::replaying = end.answers;
    detail::stop = {};
    detail::calls = 0;
    Verdict v;
    try {
      v = run();
    } catch (const std::exception& e) {
      v = fail(std::string("the check stopped: ") + e.what());
    }
    detail::replaying = {};

    if (std::string fate = end.fate(name, limit); !fate.empty() || detail::stop.stopped) {
      if (fate.empty()) fate = "your code ended the program before answering every call of " + name;
      if (!detail::stop.threw.empty()) fate = detail::stop.threw + " in " + name;
      v = fail(fate + where());
    }
    if (end.printed > 0) {  // each line marked, so none reads as the grader's
      std::string shown;
      for (std::size_t i = 0; i < end.output.size();) {
        const std::size_t eol = std::min(end.output.find('\n', i), end.output.size());
        shown += "\n      | " + end.output.substr(i, eol - i);
        i = eol + 1;
      }
      v.message += "\n      your code printed " + std::to_string(end.printed) + " bytes" +
                   (end.printed > end.output.size() ? " (the first " + std::to_string(end.output.size()) + " here)" : "") +
                   ":" + shown;
    }
    double score = v.passed ? points : 0;
    if (!v.passed && v.right >= 0 && options.partial_floor >= 0 && options.partial_floor < 1 && v.right > options.partial_floor) {
      score = std::round(points * (v.right - options.partial_floor) / (1 - options.partial_floor) * 100) / 100;
      char s[160];
      std::snprintf(s, sizeof s, " (partial credit: %.1f %% of the pixels right, above the floor of %.0f %%: %g of %g points)",
                    v.right * 100, options.partial_floor * 100, score, points);
      v.message += s;
    }
    Result& r = results_.back();
    r.passed = v.passed, r.score = score, r.output = what + ": " + v.message, r.seconds = end.seconds;
    if (hidden)
      r.output += secret_drawn_ ? " (a hidden check: cases from seed " + std::to_string(secret_) + ", drawn for this run)"
                                : std::string(" (a hidden check: cases from the instructor's seed)");
    // A hidden check's line says whether it passed, not on what: nothing of its cases, nor what the code printed.
    const std::string shown = !hidden ? v.message
                              : v.passed ? std::string("passed (a hidden check)")
                                         : std::string("failed (a hidden check: its first failing case is in results.json)");
    std::printf("%s  %4.1f/%-4.1f %s\n      %s: %s\n", v.passed ? "PASS" : "FAIL", r.score, points, name.c_str(),
                what.c_str(), shown.c_str());
    std::fflush(stdout);
    write_json();
  }

  // A check of generated cases, body(seed) with the public `seed`, and its hidden twin
  // `<name>_hidden`, worth `hidden_points`: the same body with a seed from hidden_seed(), run (by
  // finish()) after every visible check, with visibility kHiddenVisibility.
  void seeded_check(const std::string& name, double points, const std::string& what, std::uint64_t seed,
                    std::function<Verdict(std::uint64_t)> body, double hidden_points = 1) {
    check(name, points, what, [&body, seed] { return body(seed); });
    twins_.push_back({name, what, hidden_points, std::move(body)});
  }

  // In a hidden check: a seed for its cases, from the run's secret and `salt` (one per use).
  std::uint64_t hidden_seed(std::uint64_t salt) const {
    if (!in_hidden_) throw glass::Error("hidden_seed() in a visible check, whose cases a student sees");
    return Random(secret_ ^ (salt * 0xD1B54A32D192ED03ull)).next();
  }

  // Runs the hidden twins, prints the score, writes results.json; the exit status (0 for full marks).
  int finish() {
    for (std::size_t i = 0; i < twins_.size(); ++i) {
      const Twin& t = twins_[i];
      check(t.name + "_hidden", t.points, t.what + ", from a hidden seed", [&] { return t.body(hidden_seed(i + 1)); },
            {.visibility = kHiddenVisibility});
    }
    if (detail::is_child) {  // every check ran: end without exit handlers or destructors
      std::fflush(nullptr);
      _exit(0);
    }
    end_session();
    double score = 0, max = 0;
    int passed = 0;
    for (const Result& r : results_) score += r.score, max += r.max_score, passed += r.passed;
    std::printf("\nScore: %g/%g (%d of %zu checks passed)\n", score, max, passed, results_.size());
    write_json();
    if (!json_.empty()) std::printf("Gradescope results: %s\n", json_.string().c_str());
    return passed == int(results_.size()) ? 0 : 1;
  }

  // Compares two pictures channel by channel within `tolerance` (0: exactly). On a difference
  // it saves <name>_expected.png, <name>_student.png and <name>_difference.png (white where they
  // differ) into the output folder and says where the first differing pixel is. The expected
  // picture is always saved, for the handout. (In the child: the same verdict, nothing saved.)
  Verdict compare_pictures(const std::string& name, const glass::Image& expected, const glass::Image& student,
                           float tolerance) const {
    long long differing = 0;
    int fx = -1, fy = -1;
    glass::Image mask(expected.width, expected.height, glm::vec4(0, 0, 0, 1));
    for (int y = 0; y < expected.height; ++y)
      for (int x = 0; x < expected.width; ++x)
        if (!near(expected.at(x, y), student.at(x, y), tolerance)) {
          if (differing++ == 0) fx = x, fy = y;
          mask.at(x, y) = glm::vec4(1);
        }
    if (detail::is_child) return {differing == 0, "", -1};
    std::filesystem::create_directories(out_);
    glass::save_image(out_ / (name + "_expected.png"), expected);
    const long long total = (long long)expected.width * expected.height;
    if (differing == 0)
      return pass("all " + std::to_string(total) + " pixels agree" +
                  (tolerance > 0 ? " within " + str(tolerance) : std::string(" exactly")));
    glass::save_image(out_ / (name + "_student.png"), student);
    glass::save_image(out_ / (name + "_difference.png"), mask, glass::ColorRole::data);
    Verdict v = fail(std::to_string(differing) + " of " + std::to_string(total) + " pixels differ by more than " +
                str(tolerance) + "; the first, pixel (" + std::to_string(fx) + ", " + std::to_string(fy) +
                ") (row 0 at the top), is " + str(student.at(fx, fy)) + ", Glass's " + str(expected.at(fx, fy)) +
                " (see " + (out_ / (name + "_difference.png")).string() + ")");
    v.right = double(total - differing) / double(total);
    return v;
  }

 private:
  struct Result {
    std::string name;
    double max_score = 0, score = 0;
    bool passed = false;
    std::string output, visibility;
    double seconds = 0;
  };
  struct Twin {  // a seeded check's hidden twin, run by finish()
    std::string name, what;
    double points;
    std::function<Verdict(std::uint64_t)> body;
  };

  // The hidden checks' secret: the number in --hidden-seed-file (decimal or 0x hex), else one
  // drawn now. Run as root, the grader refuses a file other users may read: its child runs as
  // nobody and would read it.
  void read_secret(const char* program) {
    if (seed_file_.empty()) {
      std::random_device device;
      secret_ = (std::uint64_t(device()) << 32) ^ std::uint64_t(device());
      secret_drawn_ = true;
      return;
    }
    const auto refuse = [&](const std::string& why) {
      std::cerr << program << ": " << seed_file_.string() << ": " << why << "\n";
      std::exit(2);
    };
    std::ifstream f(seed_file_);
    std::string text;
    if (!(f >> text)) refuse("no hidden seed there (the file should hold one number, decimal or 0x hex)");
    std::size_t used = 0;
    try {  // (stoull would take "-5" as 2^64 - 5)
      if (std::isdigit(static_cast<unsigned char>(text[0]))) secret_ = std::stoull(text, &used, 0);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size()) refuse("'" + text + "' is not a hidden seed (one number, decimal or 0x hex)");
    struct stat st {};
    if (geteuid() == 0 && stat(seed_file_.c_str(), &st) == 0 && (st.st_mode & (S_IRGRP | S_IROTH))) {
      char mode[8];
      std::snprintf(mode, sizeof mode, "%04o", unsigned(st.st_mode & 07777));
      refuse(std::string("other users may read it (mode ") + mode +
             "), and the student's code runs as one of them: chmod 600 it");
    }
  }

  static constexpr std::size_t kMaxChecks = 64;
  // The start of the child's shared buffer: how far it got, and where each check's answers begin
  // (written by the child, so only ever trusted to bound the child's own answers).
  struct Header {
    std::uint32_t started, completed;  // checks begun and finished, counted from the first check
    std::uint64_t begin[kMaxChecks];
    std::uint64_t secret;  // the hidden checks' secret, written by the parent for a child that starts at one
    std::uint32_t has_secret;
  };
  static constexpr std::size_t kHeader = 4096;
  static_assert(sizeof(Header) <= kHeader);
  static constexpr std::size_t kAnswerSpace = std::size_t(256) << 20;  // bytes of answers a child may record
  static constexpr std::size_t kOutputLimit = std::size_t(1) << 20;    // bytes a check may print
  static constexpr std::size_t kShownOutput = 2000;                    // of them, shown in the report
  static constexpr rlim_t kAddressSpace = rlim_t(1) << 30;             // the child's address space (Gradescope gives 768 MB)

  // How one check went in the child: finished, or what stopped it; what it printed; its answers.
  struct Outcome {
    enum Kind { finished, exited, signalled, timed_out, flooded, not_started } kind = not_started;
    int code = 0;  // the exit status or the signal
    double seconds = 0;
    std::string output;       // the first kShownOutput bytes it printed
    std::size_t printed = 0;  // how many it printed
    detail::Answers answers;

    // "" for a check the child finished; else what happened, for the student.
    std::string fate(const std::string& check, double limit) const {
      char s[64];
      std::snprintf(s, sizeof s, "%g", limit);
      switch (kind) {
        case finished: return "";
        case exited: return "your code ended the program (exit status " + std::to_string(code) + ") in " + check;
        case signalled: {
          const char* abbrev = sigabbrev_np(code);
          std::string what = strsignal(code);
          if (!what.empty()) what[0] = char(std::tolower(what[0]));
          if (code == SIGXCPU) return std::string("timed out after ") + s + " s of processor time in " + check;
          if (code == SIGXFSZ) return "crashed: your code wrote to a file (SIGXFSZ; the grader's student code may write none) in " + check;
          return "crashed: " + what + " (SIG" + (abbrev ? abbrev : "?") + ") in " + check;
        }
        case timed_out: return std::string("timed out after ") + s + " s in " + check;
        case flooded:
          return "printed more than " + std::to_string(kOutputLimit >> 20) + " MiB in " + check +
                 " (stopped there; print less)";
        case not_started: return "the grader could not start your code for " + check;
      }
      return "";
    }
  };

  // The child running now: it runs the checks from `first` on, one after the other, until one
  // stops it; the next check then starts another.
  struct Session {
    pid_t pid = -1;
    int out = -1;
    std::size_t first = 0;
    unsigned char* buffer = nullptr;
    bool ended = false;
    int status = 0;
    bool hidden = false;  // started at a hidden check, with the secret
  };

  static std::string where() {
    const detail::Stop& s = detail::stop;
    if (!s.stopped) return " (after its last answer)";
    std::string w = ", in " + s.expression + " (call " + std::to_string(s.calls + 1) + " of the check";
    if (s.case_index >= 0) w += ", case " + std::to_string(s.case_index);
    w += ")";
    if (!s.case_call.empty()) w += ": " + s.case_call;
    return w;
  }

  // The child's side: run the checks from `from` on, recording their answers, and end without
  // running anything else (no exit handlers).
  void start_child(std::size_t from) {
    detail::is_child = true;
    child_from_ = from;
    struct stat st {};
    void* p = fstat(3, &st) == 0 && std::size_t(st.st_size) > kHeader
                  ? mmap(nullptr, std::size_t(st.st_size), PROT_READ | PROT_WRITE, MAP_SHARED, 3, 0)
                  : MAP_FAILED;
    if (p == MAP_FAILED) {
      std::fputs("grader: the child has no answer buffer (run the grader, not this program)\n", stderr);
      _exit(3);
    }
    header_ = static_cast<Header*>(p);
    detail::recording = {static_cast<unsigned char*>(p), std::size_t(st.st_size), kHeader};
    has_secret_ = header_->has_secret == 1;
    secret_ = has_secret_ ? header_->secret : 0;
  }
  void run_in_child(std::size_t index, const std::function<Verdict()>& run, bool hidden) {
    if (index < child_from_ || index - child_from_ >= kMaxChecks) return;
    if (hidden && !has_secret_) {  // a child of the visible checks ends here; the parent starts one with the secret
      std::fflush(nullptr);
      _exit(0);
    }
    const std::size_t k = index - child_from_;
    header_->begin[k] = detail::recording.pos;
    __atomic_store_n(&header_->started, std::uint32_t(k + 1), __ATOMIC_RELEASE);
    try {
      run();
    } catch (...) {  // the grader's own code threw (on the student's values): the parent will too
    }
    std::cout.flush();
    std::fflush(nullptr);
    __atomic_store_n(&header_->completed, std::uint32_t(k + 1), __ATOMIC_RELEASE);
  }

  // The child program, copied where nothing of the grader's is beside it, and an empty folder
  // to run in; both readable by nobody (the user a root grader runs the child as).
  void make_private_copy() {
    if (!private_.empty()) return;
    char tmpl[] = "/tmp/glass-grader-XXXXXX";
    if (!mkdtemp(tmpl)) throw glass::Error(std::string("cannot make a private folder: ") + std::strerror(errno));
    private_ = tmpl;
    std::filesystem::copy_file(student_, private_ / "student");
    std::filesystem::create_directory(private_ / "cwd");
    chmod(private_.c_str(), 0711);
    chmod((private_ / "student").c_str(), 0755);
    chmod((private_ / "cwd").c_str(), 0555);
  }

  void start_session(std::size_t first, double limit, bool hidden) {
    end_session();
    make_private_copy();
    const int answers = memfd_create("glass-answers", MFD_CLOEXEC);
    int out[2] = {-1, -1};
    if (answers < 0 || ftruncate(answers, off_t(kAnswerSpace)) != 0 || pipe2(out, O_CLOEXEC) != 0)
      throw glass::Error(std::string("cannot prepare the child: ") + std::strerror(errno));
    if (hidden) {  // the secret, for this child alone: in its buffer, not on its command line or in its environment
      const std::uint32_t yes = 1;
      if (pwrite(answers, &secret_, sizeof secret_, off_t(offsetof(Header, secret))) != ssize_t(sizeof secret_) ||
          pwrite(answers, &yes, sizeof yes, off_t(offsetof(Header, has_secret))) != ssize_t(sizeof yes))
        throw glass::Error(std::string("cannot give the child its hidden seed: ") + std::strerror(errno));
    }
    void* map = mmap(nullptr, kAnswerSpace, PROT_READ, MAP_SHARED, answers, 0);
    if (map == MAP_FAILED) throw glass::Error(std::string("cannot map the child's answers: ") + std::strerror(errno));
    const std::string exe = (private_ / "student").string(), cwd = (private_ / "cwd").string();
    std::vector<std::string> hide;
    // Never a folder the child needs: its program's, or the system's (a --json in / would be /).
    const auto needed = [&](const std::string& h) {
      for (const std::string& p : {private_.string(), std::string("/usr"), std::string("/lib"), std::string("/lib64"),
                                   std::string("/etc"), std::string("/dev"), std::string("/proc"), std::string("/tmp")})
        if (p == h || p.rfind(h == "/" ? h : h + "/", 0) == 0) return true;
      return false;
    };
    for (const std::filesystem::path& h : hide_)
      if (std::filesystem::is_directory(h, ignored_))
        if (const std::string c = std::filesystem::canonical(h, ignored_).string(); !c.empty() && !needed(c)) hide.push_back(c);
    const std::string from = std::to_string(first);
    // The processor-time backstop: every check's wall-clock limit, for a child that may run them all.
    const double cpu = limit * double(kMaxChecks);
    const pid_t pid = fork();
    if (pid == 0) become_child(exe, cwd, from, hide, out[1], answers, cpu);  // never returns
    close(out[1]);
    close(answers);
    session_ = {pid, out[0], first, static_cast<unsigned char*>(map), pid < 0, 127 << 8, hidden};
    fcntl(out[0], F_SETFL, O_NONBLOCK);
  }

  void end_session() {
    Session& s = session_;
    if (s.pid > 0 && !s.ended) kill(s.pid, SIGKILL), waitpid(s.pid, &s.status, 0);
    if (s.out >= 0) close(s.out);
    if (s.buffer) munmap(s.buffer, kAnswerSpace);
    s = {};
  }

  // Waits until the child has finished check `index` (or stopped in it), within `limit` seconds
  // of the grader's clock from when the grader first saw the child in it.
  Outcome wait_for(std::size_t index, double limit, bool hidden) {
    Session& s = session_;
    const bool usable = s.buffer && s.hidden == hidden && index >= s.first && index - s.first < kMaxChecks &&
                        (!s.ended || completed() > index - s.first);
    if (!usable) start_session(index, limit, hidden);
    const std::size_t k = index - s.first;
    Outcome end;
    char chunk[65536];
    const auto drain = [&] {  // what the child printed so far; false once it printed too much
      ssize_t n = 0;
      while (s.out >= 0 && (n = read(s.out, chunk, sizeof chunk)) > 0) {
        end.printed += std::size_t(n);
        if (end.output.size() < kShownOutput)
          end.output.append(chunk, std::min(std::size_t(n), kShownOutput - end.output.size()));
        if (end.printed > kOutputLimit) return false;
      }
      if (n == 0) close(s.out), s.out = -1;
      return true;
    };
    const auto seen = std::chrono::steady_clock::now();
    const auto deadline = seen + std::chrono::duration<double>(limit);
    for (;;) {
      const bool printed_ok = drain();
      if (!s.ended && waitpid(s.pid, &s.status, WNOHANG) == s.pid) s.ended = true;
      if (completed() > k) {
        end.kind = Outcome::finished;
      } else if (!printed_ok) {
        end.kind = Outcome::flooded;
      } else if (s.ended) {
        drain();
        const int st = s.status;
        end.kind = WIFSIGNALED(st) ? Outcome::signalled
                   : WEXITSTATUS(st) == 0 ? Outcome::finished  // after a throw (recorded) or a student's exit(0)
                   : WEXITSTATUS(st) == 127 ? Outcome::not_started
                                            : Outcome::exited;
        end.code = WIFSIGNALED(st) ? WTERMSIG(st) : WEXITSTATUS(st);
      } else if (std::chrono::steady_clock::now() >= deadline) {
        end.kind = Outcome::timed_out;
      } else {
        pollfd p{s.out, POLLIN, 0};
        if (s.out >= 0) poll(&p, 1, 5);
        else usleep(5000);
        continue;
      }
      break;
    }
    end.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - seen).count();
    // Check k's answers: from where the child says it began to where the next began, within the buffer.
    const Header* h = reinterpret_cast<const Header*>(s.buffer);
    const std::uint64_t begin = started() > k ? h->begin[k] : kAnswerSpace;
    const std::uint64_t stop = started() > k + 1 && k + 1 < kMaxChecks ? h->begin[k + 1] : kAnswerSpace;
    if (begin >= kHeader && begin <= stop && stop <= kAnswerSpace)
      end.answers = {s.buffer + begin, std::size_t(stop - begin), 0};
    if (end.kind != Outcome::finished || (s.ended && completed() <= k)) {
      // The child stopped in this check: it cannot go on; the next check starts another.
      if (!s.ended) kill(s.pid, SIGKILL), waitpid(s.pid, &s.status, 0), s.ended = true;
      // (its buffer stays mapped until the next check starts another child: this one's replay reads it)
    }
    return end;
  }
  std::uint32_t completed() const {
    return session_.buffer ? __atomic_load_n(&reinterpret_cast<Header*>(session_.buffer)->completed, __ATOMIC_ACQUIRE) : 0;
  }
  std::uint32_t started() const {
    return session_.buffer ? __atomic_load_n(&reinterpret_cast<Header*>(session_.buffer)->started, __ATOMIC_ACQUIRE) : 0;
  }

  // In the forked process, before the student's program starts: its limits, its user, its view
  // of the file system; then exec. (The grader is single-threaded, so this is safe after fork.)
  [[noreturn]] static void become_child(const std::string& exe, const std::string& cwd, const std::string& check,
                                        const std::vector<std::string>& hide, int out, int answers, double limit) {
    const int null = open("/dev/null", O_RDONLY);
    if (null < 0 || dup2(null, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0 || dup2(answers, 3) < 0) _exit(127);
    for (int fd = 0; fd < 4; ++fd) fcntl(fd, F_SETFD, 0);  // dup2 onto itself keeps close-on-exec
    for (int fd = 4; fd < 4096; ++fd) close(fd);
    const auto limit_to = [](int resource, rlim_t value) {
      const rlimit r{value, value};
      setrlimit(resource, &r);
    };
    limit_to(RLIMIT_CPU, rlim_t(std::ceil(limit)) + 1);  // a backstop; the parent's clock is the limit
    limit_to(RLIMIT_AS, kAddressSpace);
    limit_to(RLIMIT_CORE, 0);
    limit_to(RLIMIT_FSIZE, 0);  // writes no file (the answers and output go through fd 3 and a pipe)
    limit_to(RLIMIT_NOFILE, 64);
    if (geteuid() == 0) {
      // Cover the grader's folders, where the kernel lets us (a private mount namespace needs
      // CAP_SYS_ADMIN; in a container without it the child sees them, as nobody).
      if (unshare(CLONE_NEWNS) == 0 && mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0)
        for (const std::string& h : hide) mount("tmpfs", h.c_str(), "tmpfs", MS_RDONLY | MS_NOSUID | MS_NODEV, "size=4k");
      const gid_t nogroup = 65534;
      const uid_t nobody = 65534;
      if (setgroups(1, &nogroup) != 0 || setgid(nogroup) != 0 || setuid(nobody) != 0) _exit(127);
    }
    prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
    if (!forbid_new_processes()) _exit(127);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (chdir(cwd.c_str()) != 0) _exit(127);
    const char* argv[] = {"student", "--child", check.c_str(), nullptr};
    const char* envp[] = {"PATH=/usr/bin:/bin", "HOME=/nonexistent", "LC_ALL=C", nullptr};
    execve(exe.c_str(), const_cast<char* const*>(argv), const_cast<char* const*>(envp));
    _exit(127);
  }

  // A seccomp filter: threads yes (libraries start them), new processes no (fork, vfork, clone
  // without CLONE_THREAD; clone3 says ENOSYS, so the C library falls back to clone), so nothing
  // the student starts outlives the check. Only for x86-64 (Gradescope's); elsewhere, no filter.
  static bool forbid_new_processes() {
#if defined(__x86_64__)
    const auto refuse = [](int error) { return std::uint32_t(SECCOMP_RET_ERRNO | std::uint32_t(error)); };
    sock_filter filter[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, arch)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AUDIT_ARCH_X86_64, 1, 0),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS),
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
        BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1),  // the x32 ABI's numbers
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_fork, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, refuse(EPERM)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_vfork, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, refuse(EPERM)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_clone3, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, refuse(ENOSYS)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_clone, 0, 3),
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, args[0])),  // clone's flags (low half)
        BPF_JUMP(BPF_JMP | BPF_JSET | BPF_K, CLONE_THREAD, 1, 0),
        BPF_STMT(BPF_RET | BPF_K, refuse(EPERM)),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    };
    const sock_fprog program{std::uint16_t(sizeof filter / sizeof filter[0]), filter};
    return prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) == 0;
#else
    return true;
#endif
  }

  void write_json() const {
    if (json_.empty()) return;
    nlohmann::json tests = nlohmann::json::array();
    double score = 0, seconds = 0;
    int number = 0;
    for (const Result& r : results_) {
      tests.push_back({{"name", r.name}, {"number", std::to_string(++number)}, {"score", r.score},
                       {"max_score", r.max_score}, {"status", r.passed ? "passed" : "failed"},
                       {"visibility", r.visibility}, {"execution_time", r.seconds}, {"output", r.output}});
      score += r.score, seconds += r.seconds;
    }
    const nlohmann::json doc = {{"score", score},          {"execution_time", seconds}, {"output", title_},
                                {"stdout_visibility", "hidden"}, {"tests", tests}};
    // Written whole, then renamed: a reader never sees half a file.
    const std::filesystem::path part = json_.string() + ".part";
    if (json_.has_parent_path()) std::filesystem::create_directories(json_.parent_path());
    {
      std::ofstream f(part);
      f << doc.dump(2) << "\n";
      if (!f) throw glass::Error(part.string() + ": cannot write the results");
    }
    std::filesystem::rename(part, json_);
  }

  std::string title_;
  std::filesystem::path json_, out_, student_, private_, seed_file_;
  std::vector<std::filesystem::path> hide_;
  std::size_t checks_ = 0, child_from_ = 0;
  Header* header_ = nullptr;
  Session session_;
  double time_limit_ = 10;
  std::vector<Result> results_;
  std::vector<Twin> twins_;
  std::uint64_t secret_ = 0;
  bool secret_drawn_ = false, has_secret_ = false, hidden_begun_ = false, in_hidden_ = false;
  mutable std::error_code ignored_;
};

}  // namespace course
