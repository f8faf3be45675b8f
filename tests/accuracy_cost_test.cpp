// examples/08_accuracy_cost in its fast mode (small images, one run): the report's structure
// (every knob, every setting, every file) and the orderings that must hold whatever the
// machine, never the times. run() itself stops with an error if an image at 2 threads differs
// from the image at 1.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "08_accuracy_cost/accuracy_cost.hpp"
#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;

struct Row {
  std::string knob, setting;
  bool reference = false;
  double ms1 = 0, ms2 = 0, relative = 0, rmse = 0, psnr = 0, max_error = 0, off = 0;
};

// The CSV as written: a header, then knob,"setting",reference,numbers...
std::vector<Row> read_csv(const fs::path& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    Row r;
    const std::size_t q0 = line.find(",\""), q1 = line.find("\",", q0 + 2);
    if (q0 == std::string::npos || q1 == std::string::npos) {
      ADD_FAILURE() << "malformed row: " << line;
      continue;
    }
    r.knob = line.substr(0, q0);
    r.setting = line.substr(q0 + 2, q1 - q0 - 2);
    std::istringstream rest(line.substr(q1 + 2));
    std::string field;
    std::vector<std::string> f;
    while (std::getline(rest, field, ',')) f.push_back(field);
    if (f.size() != 8) {
      ADD_FAILURE() << "row with " << f.size() << " numbers: " << line;
      continue;
    }
    r.reference = f[0] == "1";
    r.ms1 = std::stod(f[1]), r.ms2 = std::stod(f[2]), r.relative = std::stod(f[3]), r.rmse = std::stod(f[4]);
    r.psnr = f[5] == "inf" ? INFINITY : std::stod(f[5]);
    r.max_error = std::stod(f[6]), r.off = std::stod(f[7]);
    rows.push_back(r);
  }
  return rows;
}

class AccuracyCost : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in a process of its own, two at a time: each writes its own report.
    dir_ = new fs::path(glass::testing::output_dir() / "accuracy_cost" / std::to_string(getpid()) / "accuracy");
    fs::remove_all(*dir_);
    std::ostringstream log;
    report_ = new accuracy_cost::Report(accuracy_cost::run(accuracy_cost::fast_options(), log));
    report_->date = "(test)";
    report_->machine = "(test machine)";
    accuracy_cost::write_report(*report_, *dir_);
  }
  static void TearDownTestSuite() {
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(dir_->parent_path());  // kept to look at if failed
    delete report_;
    delete dir_;
  }
  // The setting of `knob` whose name starts with `prefix` (exactly one).
  static const accuracy_cost::SettingResult& setting(const std::string& knob, const std::string& prefix) {
    for (const auto& k : report_->knobs)
      if (k.id == knob)
        for (const auto& s : k.settings)
          if (s.name.rfind(prefix, 0) == 0) return s;
    throw glass::Error("no setting '" + prefix + "' in knob " + knob);
  }
  static double rmse(const std::string& knob, const std::string& prefix) { return setting(knob, prefix).error.rmse; }

  static inline accuracy_cost::Report* report_ = nullptr;
  static inline fs::path* dir_ = nullptr;
};

const std::vector<std::string> kKnobs = {"filtering", "derivatives", "interpolation", "subpixel", "supersampling",
                                         "shading",   "mesh",        "tangents",      "depth",        "target"};

TEST_F(AccuracyCost, EveryKnobWithItsSettingsAndOneReference) {
  std::vector<std::string> ids;
  for (const auto& k : report_->knobs) {
    ids.push_back(k.id);
    EXPECT_FALSE(k.scene.empty()) << k.id;
    EXPECT_FALSE(k.why.empty()) << k.id;
    EXPECT_FALSE(k.buys.empty()) << k.id;
    EXPECT_GE(k.settings.size(), k.id == "target" ? 2u : 3u) << k.id;  // the target knob: 8-bit against float
    int references = 0;
    for (const auto& s : k.settings) {
      references += s.reference;
      EXPECT_GT(s.ms1, 0) << k.id << " / " << s.name;
      EXPECT_GT(s.ms2, 0) << k.id << " / " << s.name;
      EXPECT_TRUE(std::isfinite(s.error.rmse) && std::isfinite(s.error.max_error)) << k.id << " / " << s.name;
      EXPECT_EQ(s.error.rmse == 0, std::isinf(s.error.psnr)) << k.id << " / " << s.name;
      EXPECT_EQ(s.image.width, (k.id == "subpixel" ? accuracy_cost::kSpokeFrames : 1) * report_->options.width)
          << k.id << " / " << s.name;
    }
    EXPECT_EQ(references, 1) << k.id;
  }
  EXPECT_EQ(ids, kKnobs);
  EXPECT_EQ(setting("filtering", "anisotropic 16x").name, "anisotropic 16x");  // the settings, by name
  for (const char* s : {"nearest", "bilinear", "trilinear", "anisotropic 2x", "anisotropic 4x", "anisotropic 8x"})
    EXPECT_NO_THROW(setting("filtering", s)) << s;
  for (const char* s : {"1 sample", "4 samples", "16 samples", "64 samples"}) EXPECT_NO_THROW(setting("supersampling", s));
  for (const char* s : {"0 bits", "4 bits", "8 bits"}) EXPECT_NO_THROW(setting("subpixel", s));
  for (const char* s : {"flat", "Gouraud", "Phong, low", "normal-mapped", "Phong, high"}) EXPECT_NO_THROW(setting("shading", s));
  for (const char* s : {"standard", "reversed"}) EXPECT_NO_THROW(setting("depth", s));
}

TEST_F(AccuracyCost, TheStepsUpThatMustHelpDo) {
  // On the receding plane, mipmaps beat level 0, and 16x anisotropy beats plain trilinear.
  EXPECT_LT(rmse("filtering", "trilinear"), rmse("filtering", "bilinear"));
  EXPECT_LT(rmse("filtering", "anisotropic 16x"), rmse("filtering", "trilinear"));
  // More samples per pixel, closer to 64.
  EXPECT_LT(rmse("supersampling", "16 samples"), rmse("supersampling", "4 samples"));
  EXPECT_LT(rmse("supersampling", "4 samples"), rmse("supersampling", "1 sample"));
  // Perspective-correct beats affine, and subdividing helps affine.
  EXPECT_LT(rmse("interpolation", "perspective-correct"), rmse("interpolation", "affine, 2"));
  EXPECT_LT(rmse("interpolation", "affine, 512"), rmse("interpolation", "affine, 2"));
  // Sub-pixel bits: 0 worse than 4, 4 worse than 8 (the reference).
  EXPECT_GT(rmse("subpixel", "0 bits"), rmse("subpixel", "4 bits"));
  EXPECT_GT(rmse("subpixel", "4 bits"), 0);
  // The baked map brings back detail on the simplified mesh.
  EXPECT_LT(rmse("shading", "normal-mapped"), rmse("shading", "Phong, low"));
  // The lecture's tangents do not decode a map baked against MikkTSpace exactly.
  EXPECT_GT(rmse("tangents", "lecture tangents, per fragment"), 0);
  // Reversed float depth z-fights less than standard at the same near plane.
  EXPECT_GT(setting("depth", "standard, near 0.05").error.share_off, 0.01);
  EXPECT_LT(setting("depth", "reversed").error.share_off, setting("depth", "standard, near 0.05").error.share_off);
  // The 8-bit target's error is its rounding to sRGB levels, no more: half a level at most
  // (plus float noise), no pixel off by a level, but not nothing.
  const auto& eight = setting("target", "8-bit sRGB");
  EXPECT_GT(eight.error.rmse, 0);
  EXPECT_LE(eight.error.max_error, 0.5 / 255 + 1e-6);
  EXPECT_EQ(eight.error.share_off, 0);
  EXPECT_TRUE(setting("target", "float").reference);
}

TEST_F(AccuracyCost, TheCsvHasEveryRowWithTheSameNumbers) {
  std::string header;
  const std::vector<Row> rows = read_csv(*dir_ / "report.csv", header);
  EXPECT_EQ(header, "knob,setting,reference,ms_1_thread,ms_2_threads,time_relative,rmse,psnr_db,max_error,pixels_off_percent");
  std::size_t i = 0;
  for (const auto& k : report_->knobs)
    for (const auto& s : k.settings) {
      ASSERT_LT(i, rows.size());
      const Row& r = rows[i++];
      EXPECT_EQ(r.knob, k.id);
      EXPECT_EQ(r.setting, s.name);
      EXPECT_EQ(r.reference, s.reference);
      EXPECT_NEAR(r.rmse, s.error.rmse, 1e-5 * std::max(1.0, s.error.rmse));
      EXPECT_NEAR(r.off, 100 * s.error.share_off, 1e-3);
      EXPECT_NEAR(r.ms1, s.ms1, 1e-3);
      if (s.reference) {
        EXPECT_EQ(r.rmse, 0);
      }
    }
  EXPECT_EQ(i, rows.size());
}

TEST_F(AccuracyCost, TheMarkdownHasATableAndASentencePerKnobAndTheFilesExist) {
  std::ifstream in(*dir_ / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("(test machine)"), std::string::npos);
  EXPECT_NE(md.find("![error against time](tradeoff.png)"), std::string::npos);
  std::size_t tables = 0;
  for (std::size_t at = md.find("| setting | ms, 1 thread | ms, 2 threads | time | RMSE | PSNR dB | max | % pixels off |");
       at != std::string::npos; at = md.find("| setting | ms, 1 thread", at + 1))
    ++tables;
  EXPECT_EQ(tables, kKnobs.size());
  for (const auto& k : report_->knobs) {
    EXPECT_NE(md.find("## " + k.title + "\n"), std::string::npos) << k.title;
    EXPECT_NE(md.find(k.buys), std::string::npos) << k.buys;
    EXPECT_TRUE(fs::is_regular_file(*dir_ / k.id / "sheet.png")) << k.id;
    for (const auto& s : k.settings) {
      const std::string slug = accuracy_cost::slug(s.name);
      EXPECT_TRUE(fs::is_regular_file(*dir_ / k.id / (slug + ".png"))) << slug;
      EXPECT_TRUE(fs::is_regular_file(*dir_ / k.id / (slug + "_diff.png"))) << slug;
    }
  }
  for (const char* f : {"tradeoff.png", "heat_map_scale.png"}) EXPECT_TRUE(fs::is_regular_file(*dir_ / f)) << f;
  // The saved image is the render (8-bit sRGB of it): spot-check one.
  const auto& s = setting("filtering", "trilinear");
  const glass::Image saved = glass::load_image(*dir_ / "filtering" / "trilinear.png");
  ASSERT_EQ(saved.width, s.image.width);
  ASSERT_EQ(saved.height, s.image.height);
  for (int y = 0; y < saved.height; y += 7)
    for (int x = 0; x < saved.width; x += 5)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(glass::encode_srgb8(saved.at(x, y)[c]), glass::encode_srgb8(s.image.at(x, y)[c])) << x << "," << y;
}

// The metrics on images whose answer is known.
TEST(AccuracyCostMetrics, RmsePsnrMaxAndShareOffOnKnownImages) {
  glass::Image a(4, 1, glm::vec4(0, 0, 0, 1)), b = a;
  EXPECT_EQ(accuracy_cost::compare(a, b).rmse, 0);
  EXPECT_TRUE(std::isinf(accuracy_cost::compare(a, b).psnr));
  b.at(0, 0) = glm::vec4(1, 1, 1, 1);  // one pixel of four fully off, in all three channels
  const accuracy_cost::Metrics m = accuracy_cost::compare(b, a);
  EXPECT_NEAR(m.rmse, 0.5, 1e-12);  // sqrt(3 / 12)
  EXPECT_NEAR(m.psnr, 20 * std::log10(2.0), 1e-9);
  EXPECT_EQ(m.max_error, 1);
  EXPECT_EQ(m.share_off, 0.25);
  b.at(0, 0) = glm::vec4(glass::srgb_to_linear(0.5f / 255), 0, 0, 1);  // half a level: not off
  EXPECT_EQ(accuracy_cost::compare(b, a).share_off, 0);
  EXPECT_THROW(accuracy_cost::compare(a, glass::Image(3, 1)), glass::Error);
  // The box resolve: the mean of each block.
  glass::Image fine(2, 2, glm::vec4(0));
  fine.at(1, 1) = glm::vec4(4);
  EXPECT_EQ(accuracy_cost::box_resolve(fine, 2).at(0, 0), glm::vec4(1));
}

}  // namespace

namespace {

// The heat map: black where the 8-bit sRGB images agree, the ramp's top (white) at full scale
// and beyond, brighter for larger differences in between.
TEST(AccuracyCostPictures, TheHeatMapIsBlackWhereImagesAgreeAndBrighterWhereTheyDiffer) {
  glass::Image a(3, 1, glm::vec4(0, 0, 0, 1)), b = a;
  b.at(1, 0) = glm::vec4(glass::srgb_to_linear(8.0f / 255), 0, 0, 1);   // 8 levels off in red
  b.at(2, 0) = glm::vec4(0, 0, 1, 1);                                    // 255 levels off in blue
  EXPECT_EQ(accuracy_cost::srgb8_difference(a.at(1, 0), b.at(1, 0)), 8);
  EXPECT_EQ(accuracy_cost::srgb8_difference(a.at(2, 0), b.at(2, 0)), 255);
  const glass::Image map = accuracy_cost::heat_map(b, a, 32);
  EXPECT_EQ(map.at(0, 0), glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(map.at(2, 0), glm::vec4(1, 1, 1, 1));
  const auto lightness = [](glm::vec4 c) { return c.r + c.g + c.b; };
  EXPECT_GT(lightness(map.at(1, 0)), 0);
  EXPECT_LT(lightness(map.at(1, 0)), lightness(accuracy_cost::heat_color(16, 32)));
  EXPECT_THROW(accuracy_cost::heat_map(a, glass::Image(2, 1)), glass::Error);
}

// The report's picture from its files alone (--chart-from): the same picture, but for markers
// moved by a fraction of a pixel (report.csv keeps 4 decimals of each time, 6 digits of each
// RMSE): under 1 % of the pixels differ, none outside the panels' plots.
TEST_F(AccuracyCost, ThePictureRedrawnFromTheReportsFilesIsThePicture) {
  const fs::path again = dir_->parent_path() / "redrawn";
  fs::remove_all(again);
  fs::create_directories(again);
  for (const char* f : {"report.md", "report.csv"}) fs::copy_file(*dir_ / f, again / f);
  accuracy_cost::redraw_picture(again);
  const glass::Image a = glass::load_image(*dir_ / "tradeoff.png"), b = glass::load_image(again / "tradeoff.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i];
  EXPECT_LT(double(differ), 0.01 * double(a.pixels.size())) << differ << " of " << a.pixels.size();
  for (int x = 0; x < a.width; ++x)
    for (int y = 0; y < 96; ++y) ASSERT_EQ(a.at(x, y), b.at(x, y)) << "the title and the subtitle: " << x << "," << y;
}

// Small multiples: a panel per curve, each exactly that curve's own chart (its own axes and
// ranges, no legend), in a grid under the title.
TEST(AccuracyCostPictures, EachPanelOfTheSmallMultiplesIsItsCurvesOwnChart) {
  using accuracy_cost::ChartCurve;
  const std::vector<ChartCurve> curves{{"fast and rough", {{"a", 1, 0.2}, {"b", 2, 0.05}}},
                                       {"slow and fine", {{"c", 1, 0.001}, {"d", 40, 0.0001}}},
                                       {"reference at zero", {{"e", 1, 0.01}, {"f", 3, 0}}}};
  const accuracy_cost::ChartText text{"title", "subtitle", "time", "error"};
  const int w = 480, h = 320, gap = 12, header = 96;
  const glass::Image sheet = accuracy_cost::tradeoff_panels(curves, text, 2, w, h);
  ASSERT_EQ(sheet.width, 2 * (w + gap) - gap);
  ASSERT_EQ(sheet.height, header + 2 * (h + gap));
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const glass::Image alone = accuracy_cost::tradeoff_chart({curves[i]}, {curves[i].name, "", "time", "error"}, w, h, false);
    const int x0 = int(i % 2) * (w + gap), y0 = header + int(i / 2) * (h + gap);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) ASSERT_EQ(sheet.at(x0 + x, y0 + y), alone.at(x, y)) << curves[i].name << " at " << x << "," << y;
  }
  EXPECT_NE(accuracy_cost::tradeoff_chart({curves[0]}, text, w, h, true).pixels,
            accuracy_cost::tradeoff_chart({curves[0]}, text, w, h, false).pixels) << "the legend is drawn only when asked";
  EXPECT_THROW(accuracy_cost::tradeoff_panels(curves, text, 0), glass::Error);
}

TEST(AccuracyCostPictures, AContactSheetHoldsEveryPanelAndRefusesMixedSizes) {
  const glass::Image red(40, 30, glm::vec4(1, 0, 0, 1)), blue(40, 30, glm::vec4(0, 0, 1, 1));
  const glass::Image sheet = accuracy_cost::contact_sheet("two", {{"red", red}, {"blue", blue}, {"red", red}}, 2);
  EXPECT_GE(sheet.width, 2 * 40);
  EXPECT_GE(sheet.height, 2 * 30);
  // Some pixel of each colour survives (the labels cover only a corner of each panel).
  const auto has = [&](glm::vec4 c) { return std::find(sheet.pixels.begin(), sheet.pixels.end(), c) != sheet.pixels.end(); };
  EXPECT_TRUE(has(glm::vec4(1, 0, 0, 1)));
  EXPECT_TRUE(has(glm::vec4(0, 0, 1, 1)));
  EXPECT_THROW(accuracy_cost::contact_sheet("mixed", {{"red", red}, {"small", glass::Image(20, 30)}}, 2), glass::Error);
}

}  // namespace
