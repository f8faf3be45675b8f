// The graders' shared part: checks with points, a readable report, Gradescope's results.json,
// generated cases that stop at the first failing one, and pictures compared with a difference
// image. Each assignment's grader.cpp lists its checks; Glass's own stage is the reference.
//
//   grade_01_coverage [--json results.json] [--out DIR]
//
// prints one line per check (PASS/FAIL, points, what it checks, and for a failure the first
// failing input as a call the student can paste into a test), and the score. With --json it also
// writes Gradescope's autograder format ({"score", "tests": [{"name", "score", "max_score",
// "status", "output"}]}), rewritten before each check, so a crash in the student's code still
// leaves a results.json that names the check it crashed in. Pictures go to --out (default
// grader_output/): <check>_expected.png, <check>_student.png and <check>_difference.png.
// The exit status is 0 for full marks, 1 otherwise, 2 for a bad command line.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <glass.hpp>

namespace course {

// What one check found: passed or not, and what to tell the student.
struct Verdict {
  bool passed = false;
  std::string message;
};
inline Verdict pass(std::string message) { return {true, std::move(message)}; }
inline Verdict fail(std::string message) { return {false, std::move(message)}; }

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

// Runs check_case(i) for i in [0, count): each returns nothing when the case agrees, or the
// case written out. The verdict names the first failing case and how many failed.
template <class F>
Verdict every_case(std::size_t count, F&& check_case) {
  std::size_t failures = 0;
  std::string first;
  std::size_t first_index = 0;
  for (std::size_t i = 0; i < count; ++i)
    if (std::optional<std::string> wrong = check_case(i)) {
      if (failures++ == 0) first = *wrong, first_index = i;
    }
  if (failures == 0) return pass("all " + std::to_string(count) + " cases agree with Glass");
  return fail(std::to_string(failures) + " of " + std::to_string(count) + " cases differ; the first (case " +
              std::to_string(first_index) + "): " + first);
}

// |a - b| within tol, for floats that may be NaN (a NaN never agrees).
inline bool near(float a, float b, float tol) { return std::abs(a - b) <= tol; }
inline bool near(glm::vec2 a, glm::vec2 b, float tol) { return near(a.x, b.x, tol) && near(a.y, b.y, tol); }
inline bool near(glm::vec3 a, glm::vec3 b, float tol) { return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol); }
inline bool near(glm::vec4 a, glm::vec4 b, float tol) { return near(glm::vec3(a), glm::vec3(b), tol) && near(a.w, b.w, tol); }

class Grader {
 public:
  // `title`: e.g. "Assignment 1: edge functions and the top-left rule". Reads --json and --out.
  Grader(std::string title, int argc, char** argv) : title_(std::move(title)), out_("grader_output") {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if ((a == "--json" || a == "--out") && i + 1 < argc) {
        (a == "--json" ? json_ : out_) = argv[++i];
      } else {
        std::cerr << argv[0] << ": unknown argument '" << a << "'\nusage: " << argv[0]
                  << " [--json results.json] [--out DIR]\n";
        std::exit(2);
      }
    }
    std::cout << title_ << "\n\n";
  }

  const std::filesystem::path& output_dir() const { return out_; }

  // Runs one check worth `points`. An exception from the student's code fails it, with its message.
  void check(const std::string& name, double points, const std::string& what, const std::function<Verdict()>& run) {
    results_.push_back({name, points, 0, false, "the grader stopped in this check (a crash or a time-out in the code it calls)"});
    write_json();  // in case the student's code crashes in this check
    Verdict v;
    try {
      v = run();
    } catch (const std::exception& e) {
      v = fail(std::string("the code threw: ") + e.what());
    }
    Result& r = results_.back();
    r.passed = v.passed, r.score = v.passed ? points : 0, r.output = what + ": " + v.message;
    std::printf("%s  %4.1f/%-4.1f %s\n      %s: %s\n", v.passed ? "PASS" : "FAIL", r.score, points, name.c_str(),
                what.c_str(), v.message.c_str());
    std::fflush(stdout);
  }

  // Prints the score, writes results.json; the exit status (0 for full marks).
  int finish() {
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
  // picture is always saved, for the handout.
  Verdict compare_pictures(const std::string& name, const glass::Image& expected, const glass::Image& student,
                           float tolerance) const {
    std::filesystem::create_directories(out_);
    glass::save_image(out_ / (name + "_expected.png"), expected);
    long long differing = 0;
    int fx = -1, fy = -1;
    glass::Image mask(expected.width, expected.height, glm::vec4(0, 0, 0, 1));
    for (int y = 0; y < expected.height; ++y)
      for (int x = 0; x < expected.width; ++x)
        if (!near(expected.at(x, y), student.at(x, y), tolerance)) {
          if (differing++ == 0) fx = x, fy = y;
          mask.at(x, y) = glm::vec4(1);
        }
    const long long total = (long long)expected.width * expected.height;
    if (differing == 0)
      return pass("all " + std::to_string(total) + " pixels agree" +
                  (tolerance > 0 ? " within " + str(tolerance) : std::string(" exactly")));
    glass::save_image(out_ / (name + "_student.png"), student);
    glass::save_image(out_ / (name + "_difference.png"), mask, glass::ColorRole::data);
    return fail(std::to_string(differing) + " of " + std::to_string(total) + " pixels differ by more than " +
                str(tolerance) + "; the first, pixel (" + std::to_string(fx) + ", " + std::to_string(fy) +
                ") (row 0 at the top), is " + str(student.at(fx, fy)) + ", Glass's " + str(expected.at(fx, fy)) +
                " (see " + (out_ / (name + "_difference.png")).string() + ")");
  }

 private:
  struct Result {
    std::string name;
    double max_score = 0, score = 0;
    bool passed = false;
    std::string output;
  };

  void write_json() const {
    if (json_.empty()) return;
    nlohmann::json tests = nlohmann::json::array();
    double score = 0;
    for (const Result& r : results_) {
      tests.push_back({{"name", r.name}, {"score", r.score}, {"max_score", r.max_score},
                       {"status", r.passed ? "passed" : "failed"}, {"output", r.output}});
      score += r.score;
    }
    const nlohmann::json doc = {{"score", score}, {"output", title_}, {"stdout_visibility", "visible"}, {"tests", tests}};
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
  std::filesystem::path json_, out_;
  std::vector<Result> results_;
};

}  // namespace course
