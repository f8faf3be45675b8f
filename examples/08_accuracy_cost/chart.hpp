// Lesson 8's pictures: the accuracy/cost trade-off chart, contact sheets, difference heat maps.
//
// Drawn with OpenImageIO only (ImageBufAlgo::render_text and render_box, DejaVu Sans) plus
// a few lines of coverage arithmetic for the curves and markers, so that every picture is
// the same bit for bit on every run: no randomness, no clock, no dependence on addresses.
// Each function returns a glass::Image of linear RGBA; glass::save_image does the sRGB
// encoding and the all-or-nothing write.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <glass.hpp>

namespace accuracy_cost {

struct ChartPoint {
  std::string label{};       // the setting's name, drawn beside its marker
  double time_relative = 1;  // time / the time of the knob's cheapest setting; finite, > 0
  double error = 0;          // RMSE against the reference in linear [0, 1] units; 0 = the reference
};

struct ChartCurve {
  std::string name{};                // the knob, as the legend lists it
  std::vector<ChartPoint> points{};  // in the order the settings step up
};

struct ChartText {
  std::string title{}, subtitle{}, x_label{}, y_label{};
};

namespace chart_detail {

using Align = OIIO::ImageBufAlgo::TextAlignX;
using VAlign = OIIO::ImageBufAlgo::TextAlignY;
inline constexpr const char* kFont = "DejaVuSans";
inline constexpr const char* kBold = "DejaVuSans-Bold";

// "'text'", built by appending (GCC 12 warns falsely, -Wrestrict, on "'" + s + "'").
inline std::string quoted(const std::string& s) {
  std::string out = "'";
  out += s;
  out += '\'';
  return out;
}

inline std::string number(double v, const char* format = "%g") {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, v);
  return buffer.data();
}

inline std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

[[noreturn]] inline void font_failed(const std::string& what, const std::string& detail) {
  std::string message = "accuracy_cost: ";
  message += what;
  message += " failed (is fonts-dejavu-core installed?)";
  if (!detail.empty()) message += ": " + detail;
  throw glass::Error(message);
}

// The text's extent relative to the left end of its baseline (y down: ybegin < 0 is the ascent).
inline OIIO::ROI text_box(const std::string& s, int size, const char* font = kFont) {
  if (s.empty()) return OIIO::ROI(0, 0, 0, 0);
  const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(s, size, font);
  if (!box.defined()) font_failed("text_size for " + quoted(s), "");
  return box;
}

inline void draw_text(OIIO::ImageBuf& buf, int x, int y, const std::string& s, int size, glm::vec4 color,
                      Align align = Align::Left, const char* font = kFont, OIIO::ROI clip = {}) {
  if (s.empty()) return;
  if (!OIIO::ImageBufAlgo::render_text(buf, x, y, s, size, font, {&color[0], 4}, align, VAlign::Baseline, 0, clip))
    font_failed("render_text for " + quoted(s), buf.geterror());
}

// Fills [x0, x1) x [y0, y1) with an "over" of colour (alpha = its opacity); ROI-clipped.
inline void draw_box(OIIO::ImageBuf& buf, int x0, int y0, int x1, int y1, glm::vec4 color, OIIO::ROI clip = {}) {
  if (x1 <= x0 || y1 <= y0) return;
  if (!OIIO::ImageBufAlgo::render_box(buf, x0, y0, x1 - 1, y1 - 1, {&color[0], 4}, true, clip))
    throw glass::Error("accuracy_cost: render_box failed: " + buf.geterror());
}

inline OIIO::ImageBuf to_buf(const glass::Image& image) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT));
  buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return buf;
}

inline glass::Image from_buf(const OIIO::ImageBuf& buf) {
  glass::Image image(buf.spec().width, buf.spec().height);
  buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return image;
}

// ---- The chart's canvas ----------------------------------------------------------------
// The chart is composed in display (sRGB-encoded) values and decoded to linear once at
// the end, so that anti-aliased edges and text blend as every chart on screen does (in
// sRGB) and the colours are the palettes' published sRGB values.

inline glm::vec3 hex(unsigned rgb) {
  return glm::vec3(float((rgb >> 16) & 255u), float((rgb >> 8) & 255u), float(rgb & 255u)) / 255.0f;
}

inline void blend(glass::Image& canvas, int x, int y, glm::vec3 color, float alpha) {
  if (x < 0 || y < 0 || x >= canvas.width || y >= canvas.height || !(alpha > 0)) return;
  glm::vec4& p = canvas.at(x, y);
  p = glm::vec4(glm::mix(glm::vec3(p), color, std::min(alpha, 1.0f)), 1.0f);
}

inline void fill_rect(glass::Image& canvas, int x0, int y0, int x1, int y1, glm::vec3 color) {
  for (int y = std::max(y0, 0); y < std::min(y1, canvas.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, canvas.width); ++x) canvas.at(x, y) = glm::vec4(color, 1);
}

struct Dash {
  float on = 0, off = 0;  // pixels along the line; on == 0: solid
};

// A polyline `width` px thick with round joins: per pixel the coverage of the nearest
// segment (distance from the pixel centre to the segment, a 1 px ramp at the edge), the
// maximum over segments so that joins are not blended twice.
inline void draw_polyline(glass::Image& canvas, const std::vector<glm::vec2>& points, float width, glm::vec3 color,
                          Dash dash = {}) {
  if (points.empty()) return;
  const float half = width / 2;
  glm::vec2 lo = points[0], hi = points[0];
  for (const glm::vec2& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const int x0 = std::max(0, int(std::floor(lo.x - half - 2))), y0 = std::max(0, int(std::floor(lo.y - half - 2)));
  const int x1 = std::min(canvas.width, int(std::ceil(hi.x + half + 2)));
  const int y1 = std::min(canvas.height, int(std::ceil(hi.y + half + 2)));
  if (x1 <= x0 || y1 <= y0) return;
  const int w = x1 - x0;
  std::vector<float> coverage(std::size_t(w) * std::size_t(y1 - y0), 0.0f);
  const float period = dash.on + dash.off;
  float arc = 0;  // the length of the polyline before this segment, for the dash phase
  for (std::size_t i = 0; i + 1 < points.size() || (points.size() == 1 && i == 0); ++i) {
    const glm::vec2 a = points[i], b = points.size() == 1 ? a : points[i + 1];
    const float length = glm::distance(a, b);
    const int sx0 = std::max(x0, int(std::floor(std::min(a.x, b.x) - half - 2)));
    const int sx1 = std::min(x1, int(std::ceil(std::max(a.x, b.x) + half + 2)));
    const int sy0 = std::max(y0, int(std::floor(std::min(a.y, b.y) - half - 2)));
    const int sy1 = std::min(y1, int(std::ceil(std::max(a.y, b.y) + half + 2)));
    for (int y = sy0; y < sy1; ++y)
      for (int x = sx0; x < sx1; ++x) {
        const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
        const float t = length > 0 ? std::clamp(glm::dot(p - a, b - a) / (length * length), 0.0f, 1.0f) : 0.0f;
        float c = std::clamp(half + 0.5f - glm::distance(p, a + t * (b - a)), 0.0f, 1.0f);
        if (dash.on > 0 && period > 0) {
          const float phase = std::fmod(arc + t * length, period);
          c *= std::clamp(0.5f + std::max(std::min(phase, dash.on - phase), phase - period), 0.0f, 1.0f);
        }
        float& cell = coverage[std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0)];
        cell = std::max(cell, c);
      }
    arc += length;
  }
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(canvas, x, y, color, coverage[std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0)]);
}

// A convex polygon, anti-aliased by 4x4 samples per pixel.
inline void fill_convex(glass::Image& canvas, const std::vector<glm::vec2>& polygon, glm::vec3 color) {
  glm::vec2 lo = polygon[0], hi = polygon[0];
  for (const glm::vec2& p : polygon) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const auto inside = [&](glm::vec2 p) {
    bool negative = false, positive = false;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      const float cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      negative = negative || cross < 0;
      positive = positive || cross > 0;
    }
    return !(negative && positive);
  };
  for (int y = int(std::floor(lo.y)); y < int(std::ceil(hi.y)); ++y)
    for (int x = int(std::floor(lo.x)); x < int(std::ceil(hi.x)); ++x) {
      int covered = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) covered += inside({float(x) + (float(i) + 0.5f) / 4, float(y) + (float(j) + 0.5f) / 4});
      blend(canvas, x, y, color, float(covered) / 16);
    }
}

// Marker shapes, all convex: circle, square, triangle up, diamond, triangle down, hexagon;
// `r` is about the radius of the circle of the same visual weight.
inline constexpr int kMarkerShapes = 6;

inline std::vector<glm::vec2> marker_polygon(int shape, glm::vec2 centre, float r) {
  std::vector<glm::vec2> polygon;
  const auto ring = [&](int n, float radius, float start_degrees) {
    for (int i = 0; i < n; ++i) {
      const float a = glm::radians(start_degrees + 360.0f * float(i) / float(n));
      polygon.push_back(centre + radius * glm::vec2(std::cos(a), std::sin(a)));  // y down
    }
  };
  switch (shape % kMarkerShapes) {
    case 0: ring(32, r, 0); break;
    case 1: ring(4, r * 1.2f, 45); break;
    case 2: ring(3, r * 1.45f, -90); break;
    case 3: ring(4, r * 1.35f, 0); break;
    case 4: ring(3, r * 1.45f, 90); break;
    default: ring(6, r * 1.15f, 0); break;
  }
  return polygon;
}

// The same polygon grown by `by` pixels measured perpendicular to its edges (the outline).
inline std::vector<glm::vec2> grow(std::vector<glm::vec2> polygon, glm::vec2 centre, float by) {
  float inradius = 1e9f;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()], e = glm::normalize(b - a);
    const glm::vec2 d = centre - a;
    inradius = std::min(inradius, std::abs(e.x * d.y - e.y * d.x));
  }
  for (glm::vec2& p : polygon) p = centre + (p - centre) * ((inradius + by) / inradius);
  return polygon;
}

// A colour dark enough to read as text on white: scaled down to a luma of at most 0.45
// (Rec. 709 weights on the sRGB values; yellow becomes olive, blue stays blue).
inline glm::vec3 ink(glm::vec3 c) {
  const float luma = glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f));
  return luma > 0.45f ? c * (0.45f / luma) : c;
}

// One curve's look. Colours: Okabe & Ito's colour-blind-safe palette (2008, "Color
// Universal Design"), yellow last because it is faint on white, with Tol's wine and a
// mid grey added: ten hues. Then every ten curves the line changes (solid, dashed,
// dotted) and the marker shape steps on, so 30 curves still differ.
struct Style {
  glm::vec3 color{0};
  int marker = 0;
  Dash dash;
};

inline Style curve_style(std::size_t i, float scale) {
  static constexpr std::array<unsigned, 10> kPalette = {0x0072B2, 0xE69F00, 0x009E73, 0xD55E00, 0xCC79A7,
                                                        0x56B4E9, 0x000000, 0x882255, 0x7F7F7F, 0xF0E442};
  const std::size_t line = (i / kPalette.size()) % 3;
  const Dash dash = line == 0 ? Dash{} : line == 1 ? Dash{9 * scale, 5 * scale} : Dash{2 * scale, 4 * scale};
  return {hex(kPalette[i % kPalette.size()]), int(i % kMarkerShapes), dash};
}

inline void draw_marker(glass::Image& canvas, const Style& style, glm::vec2 centre, float r, float outline) {
  const std::vector<glm::vec2> polygon = marker_polygon(style.marker, centre, r);
  fill_convex(canvas, grow(polygon, centre, outline), style.color * 0.55f);
  fill_convex(canvas, polygon, style.color);
}

struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

inline float overlap(const Box& a, const Box& b) {
  return std::max(0.0f, std::min(a.x1, b.x1) - std::max(a.x0, b.x0)) * std::max(0.0f, std::min(a.y1, b.y1) - std::max(a.y0, b.y0));
}

inline float area(const Box& a) { return (a.x1 - a.x0) * (a.y1 - a.y0); }

// Tick labels: decades as plain decimals down to 0.0001 ("0.001"), then "1e-05" style.
inline std::string decade_label(int k, int mantissa = 1) {
  const double value = mantissa * std::pow(10.0, k);
  if (k >= 0 || k < -4) return number(value, k >= 0 && k <= 6 ? "%.0f" : "%.0e");
  return "0." + std::string(std::size_t(-k - 1), '0') + std::to_string(mantissa);
}

inline std::string time_label(double t) { return number(t, "%g") + "x"; }

}  // namespace chart_detail

// The trade-off chart: x = time relative to the knob's cheapest setting (log2), y = error
// (log10), one curve per knob. Errors of exactly 0 (the reference itself) cannot sit on a
// log axis; they go on a band below the lowest decade labelled "0 (reference)".
namespace chart_detail {

// Display (sRGB-encoded) values to linear, once, at the end of every picture.
inline glass::Image decoded(glass::Image image) {
  for (glm::vec4& p : image.pixels)
    p = glm::vec4(glass::srgb_to_linear(p.r), glass::srgb_to_linear(p.g), glass::srgb_to_linear(p.b), 1.0f);
  return image;
}

// tradeoff_chart in display values (tradeoff_panels composes several before decoding).
inline glass::Image tradeoff_display(const std::vector<ChartCurve>& curves, const ChartText& text, int width, int height,
                                     bool legend) {
  namespace cd = chart_detail;
  using cd::Align;
  if (width < 480 || height < 320 || width > 8192 || height > 8192)
    throw glass::Error("tradeoff_chart: size " + cd::size_text(width, height) + " is outside 480x320 .. 8192x8192");
  std::vector<double> xs, ys;  // log2 time, log10 error (positive errors)
  bool has_zero = false;
  for (const ChartCurve& curve : curves)
    for (const ChartPoint& p : curve.points) {
      std::string where = "tradeoff_chart: curve " + cd::quoted(curve.name);
      where += " point " + cd::quoted(p.label);
      if (!std::isfinite(p.time_relative) || p.time_relative <= 0)
        throw glass::Error(where + ": time_relative = " + cd::number(p.time_relative) + ", must be finite and > 0");
      if (!std::isfinite(p.error) || p.error < 0)
        throw glass::Error(where + ": error = " + cd::number(p.error) + ", must be finite and >= 0 (an RMSE)");
      xs.push_back(std::log2(p.time_relative));
      if (p.error > 0) ys.push_back(std::log10(p.error));
      has_zero = has_zero || p.error == 0;
    }
  const bool empty = xs.empty();

  // Ranges in log units, padded so markers clear the frame, at least one octave / decade.
  const auto range = [](const std::vector<double>& v, double lo, double hi, double pad, double min_span) {
    if (!v.empty()) lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
    const double padding = pad + 0.05 * (hi - lo);
    lo -= padding, hi += padding;
    if (hi - lo < min_span) {
      const double mid = (lo + hi) / 2;
      lo = mid - min_span / 2, hi = mid + min_span / 2;
    }
    return std::pair<double, double>(lo, hi);
  };
  // (Plain doubles, not structured bindings: clang before 16 cannot capture those in a lambda.)
  const std::pair<double, double> x_range = range(xs, -1, 2, 0.2, 1.2);
  const std::pair<double, double> y_range = range(ys, -3, ys.empty() && has_zero ? -1 : 0, 0.15, 1.2);
  const double xlo = x_range.first, xhi = x_range.second, ylo = y_range.first, yhi = y_range.second;

  // Sizes scale with the picture; 1600 x 1000 is 1.
  const float s = std::clamp(std::min(float(width) / 1600, float(height) / 1000), 0.75f, 3.0f);
  const auto px = [s](float v) { return std::max(1, int(std::lround(v * s))); };
  const int title_size = px(30), subtitle_size = std::max(13, px(18)), axis_size = std::max(13, px(18));
  const int tick_size = std::max(12, px(16)), minor_size = std::max(11, px(13)), point_size = std::max(11, px(14));
  const int legend_size = std::max(13, px(17));
  const float line_width = 2.5f * s, marker_r = 6 * s;

  // Ticks: value in log units and the label ("" for a grid line only).
  struct Tick {
    double at = 0;
    std::string label;
    bool major = true;
  };
  std::vector<Tick> xticks, yticks;
  for (int k = int(std::ceil(xlo)); k <= int(std::floor(xhi)); ++k)
    xticks.push_back({double(k), cd::time_label(std::ldexp(1.0, k)), true});
  const double octave_px = double(width) * 0.7 / (xhi - xlo);  // roughly; the grid's density only
  for (int k = int(std::floor(xlo)); k <= int(std::floor(xhi)); ++k)
    for (double m : {1.25, 1.5, 1.75}) {
      const double at = k + std::log2(m);
      if (at > xlo && at < xhi && (m == 1.5 ? octave_px >= 60 : octave_px >= 200))
        xticks.push_back({at, m == 1.5 ? cd::time_label(m * std::ldexp(1.0, k)) : "", false});
    }
  for (int k = int(std::ceil(ylo)); k <= int(std::floor(yhi)); ++k) yticks.push_back({double(k), cd::decade_label(k), true});
  for (int k = int(std::floor(ylo)); k <= int(std::floor(yhi)); ++k)
    for (int m = 2; m <= 9; ++m) {
      const double at = k + std::log10(double(m));
      if (at > ylo && at < yhi) yticks.push_back({at, m == 2 || m == 5 ? cd::decade_label(k, m) : "", false});
    }
  const std::string zero_label = "0 (reference)";

  // Layout: title and subtitle, the y label above the axis, the legend right of the plot.
  int tick_width = 0;
  for (const Tick& t : yticks) tick_width = std::max(tick_width, cd::text_box(t.label, t.major ? tick_size : minor_size).width());
  if (has_zero) tick_width = std::max(tick_width, cd::text_box(zero_label, tick_size).width());
  int legend_text = 0;
  for (const ChartCurve& curve : curves) legend_text = std::max(legend_text, cd::text_box(curve.name, legend_size).width());
  const int sample = px(40), pad = px(12);
  const int legend_width = curves.empty() || !legend ? 0 : std::clamp(legend_text + sample + 3 * pad, px(150), int(0.32f * float(width)));
  const int left = px(16) + tick_width + px(12), right = width - (legend_width > 0 ? legend_width + px(40) : px(30));
  const int top = px(122), bottom = height - px(84);
  const int zero_band = has_zero ? px(52) : 0, log_bottom = bottom - zero_band;
  const float zero_y = float(bottom) - float(zero_band) / 2;
  const auto map_x = [&](double lx) { return float(left + (lx - xlo) / (xhi - xlo) * (right - left)); };
  const auto map_y = [&](double ly) { return float(log_bottom - (ly - ylo) / (yhi - ylo) * (log_bottom - top)); };
  const auto position = [&](const ChartPoint& p) {
    return glm::vec2(map_x(std::log2(p.time_relative)), p.error > 0 ? map_y(std::log10(p.error)) : zero_y);
  };
  // Minor labels only where a decade / an octave has room for them.
  const bool minor_y_labels = map_y(ylo) - map_y(ylo + 1) >= 120 * s;
  const bool minor_x_labels = map_x(xlo + 1) - map_x(xlo) >= 150 * s;

  // ---- Shapes (display values) ----
  const glm::vec3 white(1), grid_major = cd::hex(0xD4D4D4), grid_minor = cd::hex(0xEEEEEE), axis = cd::hex(0x404040);
  const glm::vec3 dark = cd::hex(0x202020), grey = cd::hex(0x666666);
  glass::Image canvas(width, height, glm::vec4(white, 1));
  if (has_zero) cd::fill_rect(canvas, left, log_bottom, right, bottom, cd::hex(0xF3F3F3));
  for (int pass = 0; pass < 2; ++pass) {  // minor grid lines first, major ones over them
    for (const Tick& t : xticks)
      if (t.major == (pass == 1)) {
        const int x = int(std::floor(map_x(t.at)));
        cd::fill_rect(canvas, x, top, x + 1, bottom, t.major ? grid_major : grid_minor);
      }
    for (const Tick& t : yticks)
      if (t.major == (pass == 1)) {
        const int y = int(std::floor(map_y(t.at)));
        cd::fill_rect(canvas, left, y, right, y + 1, t.major ? grid_major : grid_minor);
      }
  }
  if (has_zero)  // the axis break: a dashed line between the log scale and the zero band
    cd::draw_polyline(canvas, {{float(left), float(log_bottom) + 0.5f}, {float(right), float(log_bottom) + 0.5f}}, 1.2f * s,
                      cd::hex(0x909090), {6 * s, 4 * s});
  cd::fill_rect(canvas, left, top, right, top + 1, cd::hex(0xC8C8C8));  // the frame
  cd::fill_rect(canvas, right - 1, top, right, bottom, cd::hex(0xC8C8C8));
  cd::fill_rect(canvas, left - px(2), top, left, bottom + px(2), axis);  // the axes
  cd::fill_rect(canvas, left - px(2), bottom, right, bottom + px(2), axis);
  for (const Tick& t : xticks)
    if (t.major) {
      const int x = int(std::floor(map_x(t.at)));
      cd::fill_rect(canvas, x, bottom, x + px(2), bottom + px(8), axis);
    }
  for (const Tick& t : yticks)
    if (t.major) {
      const int y = int(std::floor(map_y(t.at)));
      cd::fill_rect(canvas, left - px(8), y, left, y + px(2), axis);
    }
  if (has_zero) cd::fill_rect(canvas, left - px(8), int(zero_y), left, int(zero_y) + px(2), axis);

  std::vector<std::vector<glm::vec2>> paths(curves.size());
  for (std::size_t c = 0; c < curves.size(); ++c) {
    for (const ChartPoint& p : curves[c].points) paths[c].push_back(position(p));
    const cd::Style style = cd::curve_style(c, s);
    if (paths[c].size() > 1) cd::draw_polyline(canvas, paths[c], line_width, style.color, style.dash);
  }
  for (std::size_t c = 0; c < curves.size(); ++c)  // markers over every line
    for (const glm::vec2& p : paths[c]) cd::draw_marker(canvas, cd::curve_style(c, s), p, marker_r, 1.2f * s);

  // The legend, outside the plot at the right: a line sample with its marker, the name.
  const int legend_x0 = right + px(28), legend_x1 = legend_x0 + legend_width;
  const int row = curves.empty() ? 0 : std::min(px(32), (bottom - top - 2 * pad) / int(curves.size()));
  const int legend_y1 = top + 2 * pad + row * int(curves.size());
  if (!curves.empty() && legend) {
    cd::fill_rect(canvas, legend_x0, top, legend_x1, top + 1, cd::hex(0xC8C8C8));
    cd::fill_rect(canvas, legend_x0, legend_y1 - 1, legend_x1, legend_y1, cd::hex(0xC8C8C8));
    cd::fill_rect(canvas, legend_x0, top, legend_x0 + 1, legend_y1, cd::hex(0xC8C8C8));
    cd::fill_rect(canvas, legend_x1 - 1, top, legend_x1, legend_y1, cd::hex(0xC8C8C8));
  }
  for (std::size_t c = 0; c < curves.size() && legend; ++c) {
    const cd::Style style = cd::curve_style(c, s);
    const float y = float(top + pad + row * int(c)) + float(row) / 2, x = float(legend_x0 + pad);
    cd::draw_polyline(canvas, {{x, y}, {x + float(sample), y}}, line_width, style.color, style.dash);
    cd::draw_marker(canvas, style, {x + float(sample) / 2, y}, marker_r, 1.2f * s);
  }

  // Point labels: for each point in turn the candidate spot around its marker (right
  // first, then left, above, below, the diagonals) that overlaps least with the labels
  // already placed, every marker, the lines and the plot's edge.
  struct Label {
    cd::Box box;
    int x = 0, y = 0;  // baseline start
    std::string text;
    glm::vec3 color{0};
  };
  std::vector<Label> labels;
  std::vector<cd::Box> markers;
  std::vector<glm::vec2> line_samples;
  for (const auto& path : paths) {
    for (const glm::vec2& p : path) markers.push_back({p.x - marker_r - 2, p.y - marker_r - 2, p.x + marker_r + 2, p.y + marker_r + 2});
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const int n = std::max(1, int(glm::distance(path[i], path[i + 1]) / 3));
      for (int j = 0; j <= n; ++j) line_samples.push_back(glm::mix(path[i], path[i + 1], float(j) / float(n)));
    }
  }
  const cd::Box plot{float(left + 2), float(top + 2), float(right - 2), float(bottom - 2)};
  const int label_pad = px(2);
  for (std::size_t c = 0; c < curves.size(); ++c)
    for (std::size_t i = 0; i < curves[c].points.size(); ++i) {
      const std::string& name = curves[c].points[i].label;
      if (name.empty()) continue;
      const OIIO::ROI extent = cd::text_box(name, point_size);
      const float w = float(extent.width() + 2 * label_pad), h = float(extent.height() + 2 * label_pad);
      const glm::vec2 p = paths[c][i];
      const float d = marker_r + 4 * s;
      const float e = d * 0.7f;  // the diagonals' offset
      const std::array<glm::vec2, 8> corners = {  // top-left corners: right, left, above, below, then the diagonals
          glm::vec2(p.x + d, p.y - h / 2),     glm::vec2(p.x - d - w, p.y - h / 2), glm::vec2(p.x - w / 2, p.y - d - h),
          glm::vec2(p.x - w / 2, p.y + d),     glm::vec2(p.x + e, p.y - e - h),     glm::vec2(p.x + e, p.y + e),
          glm::vec2(p.x - e - w, p.y - e - h), glm::vec2(p.x - e - w, p.y + e)};
      float best_score = 0;
      cd::Box best;
      for (std::size_t k = 0; k < corners.size(); ++k) {
        const cd::Box box{corners[k].x, corners[k].y, corners[k].x + w, corners[k].y + h};
        float score = 0.5f * float(k) * s + 20 * (cd::area(box) - cd::overlap(box, plot));
        for (const Label& l : labels) score += 4 * cd::overlap(box, l.box);
        for (const cd::Box& m : markers) score += 2 * cd::overlap(box, m);
        for (const glm::vec2& q : line_samples)
          if (q.x > box.x0 - 1 && q.x < box.x1 + 1 && q.y > box.y0 - 1 && q.y < box.y1 + 1) score += 6 * s;
        if (k == 0 || score < best_score) best_score = score, best = box;
      }
      // Nothing fits inside (a tiny plot): keep the best spot, pushed inside the frame.
      const float dx = std::max(0.0f, plot.x0 - best.x0) - std::max(0.0f, best.x1 - plot.x1);
      const float dy = std::max(0.0f, plot.y0 - best.y0) - std::max(0.0f, best.y1 - plot.y1);
      best = {best.x0 + dx, best.y0 + dy, best.x1 + dx, best.y1 + dy};
      labels.push_back({best, int(std::lround(best.x0)) + label_pad - extent.xbegin, int(std::lround(best.y0)) + label_pad - extent.ybegin,
                        name, cd::ink(cd::curve_style(c, s).color)});
    }

  // ---- Text ----
  OIIO::ImageBuf buf = cd::to_buf(canvas);
  const auto rgba = [](glm::vec3 c, float a = 1) { return glm::vec4(c, a); };
  cd::draw_text(buf, left, px(42), text.title, title_size, rgba(dark), Align::Left, cd::kBold);
  cd::draw_text(buf, left, px(72), text.subtitle, subtitle_size, rgba(grey));
  cd::draw_text(buf, px(16), top - px(14), text.y_label, axis_size, rgba(dark));
  cd::draw_text(buf, (left + right) / 2, height - px(20), text.x_label, axis_size, rgba(dark), Align::Center);
  const OIIO::ROI digit = cd::text_box("0", tick_size);
  const int centre_to_baseline = -(digit.ybegin + digit.yend) / 2;  // baseline offset that centres digits on a line
  for (const Tick& t : yticks)
    if (!t.label.empty() && (t.major || minor_y_labels))
      cd::draw_text(buf, left - px(12), int(std::lround(map_y(t.at))) + centre_to_baseline, t.label, t.major ? tick_size : minor_size,
                    rgba(t.major ? dark : grey), Align::Right);
  if (has_zero)
    cd::draw_text(buf, left - px(12), int(std::lround(zero_y)) + centre_to_baseline, zero_label, tick_size, rgba(dark),
                  Align::Right);
  for (const Tick& t : xticks)
    if (!t.label.empty() && (t.major || minor_x_labels))
      cd::draw_text(buf, int(std::lround(map_x(t.at))), bottom + px(30), t.label, t.major ? tick_size : minor_size,
                    rgba(t.major ? dark : grey), Align::Center);
  if (empty) cd::draw_text(buf, (left + right) / 2, (top + bottom) / 2, "no data", px(32), rgba(grey), Align::Center);
  for (const Label& l : labels) {
    cd::draw_box(buf, int(std::floor(l.box.x0)), int(std::floor(l.box.y0)), int(std::ceil(l.box.x1)), int(std::ceil(l.box.y1)),
                 rgba(white, 0.8f));
    cd::draw_text(buf, l.x, l.y, l.text, point_size, rgba(l.color));
  }
  const OIIO::ROI legend_clip(legend_x0, legend_x1 - pad / 2, top, legend_y1);
  for (std::size_t c = 0; c < curves.size() && legend; ++c)
    cd::draw_text(buf, legend_x0 + 2 * pad + sample, top + pad + row * int(c) + row / 2 + centre_to_baseline, curves[c].name,
                  legend_size, rgba(dark), Align::Left, cd::kFont, legend_clip);

  return cd::from_buf(buf);
}

}  // namespace chart_detail

inline glass::Image tradeoff_chart(const std::vector<ChartCurve>& curves, const ChartText& text, int width = 1600,
                                   int height = 1000, bool legend = true) {
  return chart_detail::decoded(chart_detail::tradeoff_display(curves, text, width, height, legend));
}

// The trade-off as small multiples: one tradeoff_chart per knob (curve), each with its own axes,
// ranges and labels, titled with the knob's name and without a legend, in a grid `columns` wide
// under the title and subtitle. Nine curves on one plot cross and crowd; side by side each reads.
inline glass::Image tradeoff_panels(const std::vector<ChartCurve>& curves, const ChartText& text, int columns = 3,
                                    int panel_width = 640, int panel_height = 440) {
  namespace cd = chart_detail;
  if (columns < 1) throw glass::Error("tradeoff_panels: columns = " + std::to_string(columns) + ", must be >= 1");
  const int n = int(curves.size()), cols = std::max(1, std::min(columns, n)), rows = (n + cols - 1) / cols;
  const int gap = 12, header = 96;
  const int width = std::max(cols * (panel_width + gap) - gap, 480), height = header + rows * (panel_height + gap);
  glass::Image sheet(width, height, glm::vec4(1));
  for (int i = 0; i < n; ++i) {
    const ChartCurve& curve = curves[std::size_t(i)];
    const glass::Image panel =
        cd::tradeoff_display({curve}, {curve.name, "", text.x_label, text.y_label}, panel_width, panel_height, false);
    const int x0 = (i % cols) * (panel_width + gap), y0 = header + (i / cols) * (panel_height + gap);
    for (int y = 0; y < panel_height; ++y)
      for (int x = 0; x < panel_width; ++x) sheet.at(x0 + x, y0 + y) = panel.at(x, y);
  }
  OIIO::ImageBuf buf = cd::to_buf(sheet);
  const OIIO::ROI header_clip(0, width, 0, header);  // the text stays out of the panels
  cd::draw_text(buf, 16, 40, text.title, 30, glm::vec4(cd::hex(0x202020), 1), cd::Align::Left, cd::kBold, header_clip);
  cd::draw_text(buf, 16, 72, text.subtitle, 18, glm::vec4(cd::hex(0x666666), 1), cd::Align::Left, cd::kFont, header_clip);
  return cd::decoded(cd::from_buf(buf));
}

// Panels of one size in a grid `columns` wide under a title bar, each labelled in its
// top-left corner with white text on a dark translucent box, readable on any image.
inline glass::Image contact_sheet(const std::string& title, const std::vector<std::pair<std::string, glass::Image>>& panels,
                                  int columns) {
  namespace cd = chart_detail;
  if (columns < 1) throw glass::Error("contact_sheet " + cd::quoted(title) + ": columns = " + std::to_string(columns) + ", must be >= 1");
  const int gap = 4, bar = 40, title_size = 24;
  const int w = panels.empty() ? 0 : panels[0].second.width, h = panels.empty() ? 0 : panels[0].second.height;
  for (const auto& [label, panel] : panels) {
    if (panel.width != w || panel.height != h) {
      std::string message = "contact_sheet " + cd::quoted(title) + ": panel " + cd::quoted(label);
      message += " is " + cd::size_text(panel.width, panel.height) + ", the first panel " + cd::quoted(panels[0].first);
      message += " is " + cd::size_text(w, h) + "; all panels must be the same size";
      throw glass::Error(message);
    }
    if (w <= 0 || h <= 0 || panel.pixels.size() != std::size_t(w) * std::size_t(h))
      throw glass::Error("contact_sheet " + cd::quoted(title) + ": panel " + cd::quoted(label) + " is " +
                         cd::size_text(panel.width, panel.height) + " with " + std::to_string(panel.pixels.size()) + " pixels");
  }
  const int n = int(panels.size()), cols = std::max(1, std::min(columns, n)), rows = (n + cols - 1) / cols;
  const int sheet_width = n == 0 ? cd::text_box(title, title_size).width() + 20 : cols * (w + gap) - gap;
  const int sheet_height = n == 0 ? bar : bar + gap + rows * (h + gap) - gap;
  OIIO::ImageBuf sheet(OIIO::ImageSpec(std::max(sheet_width, 1), sheet_height, 4, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(sheet, {0.25f, 0.25f, 0.25f, 1.0f});  // as texture_filtering's sheet
  cd::draw_box(sheet, 0, 0, sheet.spec().width, bar, {0.05f, 0.05f, 0.05f, 1.0f});
  const OIIO::ROI cap = cd::text_box("Ag", title_size);
  cd::draw_text(sheet, 10, bar / 2 - (cap.ybegin + cap.yend) / 2, title, title_size, glm::vec4(1));
  const int label_size = std::clamp(w / 18, 12, 22), label_pad = std::max(3, label_size / 4);
  const OIIO::ROI label_cap = cd::text_box("Ag", label_size);
  for (int i = 0; i < n; ++i) {
    const int x0 = (i % cols) * (w + gap), y0 = bar + gap + (i / cols) * (h + gap);
    const OIIO::ROI roi(x0, x0 + w, y0, y0 + h, 0, 1, 0, 4);
    sheet.set_pixels(roi, OIIO::TypeDesc::FLOAT, panels[std::size_t(i)].second.pixels.data());
    const std::string& label = panels[std::size_t(i)].first;
    if (label.empty()) continue;
    const OIIO::ROI extent = cd::text_box(label, label_size);
    const int bx = x0 + 6, by = y0 + 6, baseline = by + label_pad - label_cap.ybegin;
    // 85% black: the box is blended in linear light, where 60% over white would still read as light grey.
    cd::draw_box(sheet, bx, by, bx + extent.xend + 2 * label_pad, baseline + label_cap.yend + label_pad, {0, 0, 0, 0.85f}, roi);
    cd::draw_text(sheet, bx + label_pad, baseline, label, label_size, glm::vec4(1), cd::Align::Left, cd::kFont, roi);
  }
  return cd::from_buf(sheet);
}

// The largest absolute difference over r, g, b in 8-bit sRGB levels (what a viewer of
// the saved PNGs sees): |round(255 srgb(clamp(a))) - round(255 srgb(clamp(b)))|.
inline int srgb8_difference(const glass::vec4& a, const glass::vec4& b) {
  int largest = 0;
  for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(int(glass::encode_srgb8(a[c])) - int(glass::encode_srgb8(b[c]))));
  return largest;
}

// The heat map's colour (linear RGBA) for a difference of `levels`: matplotlib's
// "inferno" (van der Walt & Smith, perceptually uniform, monotonic in lightness, readable
// in grey and by colour-blind viewers) from black at 0 over its eleven tenth-stops, then
// on to white at `full_scale_levels` and beyond, so saturated pixels stand out.
inline glass::vec4 heat_color(double levels, double full_scale_levels = 32) {
  if (!std::isfinite(full_scale_levels) || full_scale_levels <= 0)
    throw glass::Error("heat_color: full_scale_levels = " + chart_detail::number(full_scale_levels) + ", must be finite and > 0");
  static constexpr std::array<unsigned, 12> kRamp = {0x000000, 0x160B39, 0x420A68, 0x6A176E, 0x932667, 0xBC3754,
                                                     0xDD513A, 0xF37819, 0xFCA50A, 0xF6D746, 0xFCFFA4, 0xFFFFFF};
  const double t = levels > 0 ? std::min(levels / full_scale_levels, 1.0) : 0.0;  // NaN → 0
  const double f = t * double(kRamp.size() - 1);
  const std::size_t i = std::min(std::size_t(f), kRamp.size() - 2);
  const glm::vec3 srgb = glm::mix(chart_detail::hex(kRamp[i]), chart_detail::hex(kRamp[i + 1]), float(f - double(i)));
  return {glass::srgb_to_linear(srgb.r), glass::srgb_to_linear(srgb.g), glass::srgb_to_linear(srgb.b), 1.0f};
}

inline glass::Image heat_map(const glass::Image& image, const glass::Image& reference, double full_scale_levels = 32) {
  if (image.width != reference.width || image.height != reference.height || image.pixels.size() != reference.pixels.size())
    throw glass::Error("heat_map: the image is " + chart_detail::size_text(image.width, image.height) + " but the reference is " +
                       chart_detail::size_text(reference.width, reference.height));
  std::array<glass::vec4, 256> colors;
  for (int d = 0; d < 256; ++d) colors[std::size_t(d)] = heat_color(d, full_scale_levels);
  glass::Image map(image.width, image.height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    map.pixels[i] = colors[std::size_t(srgb8_difference(image.pixels[i], reference.pixels[i]))];
  return map;
}

// The heat map's legend: the ramp as a bar, "0", full scale / 2 and full scale under it,
// "levels of 255" after the last; white text on the sheets' dark grey.
inline glass::Image heat_map_legend(double full_scale_levels = 32, int width = 400, int height = 60) {
  namespace cd = chart_detail;
  if (width < 160 || height < 36 || width > 8192 || height > 2048)
    throw glass::Error("heat_map_legend: size " + cd::size_text(width, height) + " is outside 160x36 .. 8192x2048");
  heat_color(0, full_scale_levels);  // validates full_scale_levels
  const int pad = std::max(4, height / 12), size = std::clamp(int(float(height) * 0.3f), 10, 28);
  const std::string caption = "levels of 255";
  const int x0 = pad, x1 = width - pad - cd::text_box(caption, size).width() - size / 2;
  const int bar_top = pad, bar_bottom = height - 2 * pad - size, baseline = height - pad;
  OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(buf, {0.25f, 0.25f, 0.25f, 1.0f});
  for (int x = x0; x < x1; ++x) {
    const glass::vec4 c = heat_color(full_scale_levels * (double(x - x0) + 0.5) / double(x1 - x0), full_scale_levels);
    cd::draw_box(buf, x, bar_top, x + 1, bar_bottom, c);
  }
  cd::draw_text(buf, x0, baseline, "0", size, glm::vec4(1));
  cd::draw_text(buf, (x0 + x1) / 2, baseline, cd::number(full_scale_levels / 2), size, glm::vec4(1), cd::Align::Center);
  cd::draw_text(buf, x1, baseline, cd::number(full_scale_levels), size, glm::vec4(1), cd::Align::Right);
  cd::draw_text(buf, x1 + size / 2, baseline, caption, size, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  return cd::from_buf(buf);
}

}  // namespace accuracy_cost
