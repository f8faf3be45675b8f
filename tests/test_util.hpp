// Helpers the tests share: golden-image comparison and the no-NaN property.
#pragma once

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glass.hpp>

namespace glass::testing {

inline std::filesystem::path output_dir() {
  std::filesystem::path dir = GLASS_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir;
}

// Exact comparison of a render, as saved (8-bit sRGB PNG), with images/golden/<name>.png.
// The render is always written to test_output/<name>.png; on a mismatch a diff image
// (absolute difference, scaled ×16) goes beside it. With GLASS_UPDATE_GOLDEN=1 the golden
// image is rewritten and the test fails, so an update is always a deliberate commit.
inline ::testing::AssertionResult matches_golden(const RenderTarget& target, const std::string& name) {
  const std::filesystem::path rendered = output_dir() / (name + ".png");
  const std::filesystem::path golden = std::filesystem::path(GLASS_IMAGES_DIR) / "golden" / (name + ".png");
  target.save(rendered);
  if (const char* update = std::getenv("GLASS_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::filesystem::copy_file(rendered, golden, std::filesystem::copy_options::overwrite_existing);
    return ::testing::AssertionFailure() << "GLASS_UPDATE_GOLDEN=1: rewrote " << golden;
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure() << "no golden image " << golden << " (render: " << rendered << ")";
  OIIO::ImageBuf a(rendered.string()), b(golden.string());
  if (!a.read(0, 0, true, OIIO::TypeDesc::FLOAT) || !b.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    return ::testing::AssertionFailure() << "cannot read " << rendered << " or " << golden;
  if (a.spec().width != b.spec().width || a.spec().height != b.spec().height ||
      a.spec().nchannels != b.spec().nchannels)
    return ::testing::AssertionFailure() << "size or channels differ: " << rendered << " vs " << golden;
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, 0.0f, 0.0f);
  if (r.nfail == 0 && !r.error) return ::testing::AssertionSuccess();
  const std::filesystem::path diff = output_dir() / (name + "_diff.png");
  OIIO::ImageBuf d = OIIO::ImageBufAlgo::absdiff(a, b);
  d = OIIO::ImageBufAlgo::mul(d, 16.0f);
  d.write(diff.string());
  return ::testing::AssertionFailure() << r.nfail << " pixels differ from " << golden << " (max error " << r.maxerror
                                       << " at " << r.maxx << "," << r.maxy << "); render " << rendered << ", diff "
                                       << diff;
}

// Two images equal bit for bit (NaN counts as different), or where the first difference is.
inline ::testing::AssertionResult same_pixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return ::testing::AssertionFailure() << "sizes differ";
  std::size_t differ = 0, first = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    if (a.pixels[i] != b.pixels[i] && differ++ == 0) first = i;
  if (differ == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << differ << " pixels differ, the first at (" << first % std::size_t(a.width)
                                       << ", " << first / std::size_t(a.width) << ")";
}

// An image (render()'s) as a target, for matches_golden.
inline RenderTarget as_target(const Image& image) {
  RenderTarget t(image.width, image.height, TargetOptions{.depth = false});
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) t.color(x, y) = image.at(x, y);
  return t;
}

// No NaN or infinity reached the colour or depth buffer.
inline ::testing::AssertionResult all_finite(const RenderTarget& target) {
  for (int y = 0; y < target.height(); ++y)
    for (int x = 0; x < target.width(); ++x) {
      const vec4 c = target.color(x, y);
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a) ||
          (target.has_depth() && !std::isfinite(target.depth(x, y))))
        return ::testing::AssertionFailure() << "non-finite value at pixel " << x << "," << y;
    }
  return ::testing::AssertionSuccess();
}

// What both tangent generators promise for every vertex: a finite, unit tangent orthogonal to the
// (usable) normal, w = ±1, and a unit bitangent orthogonal to both (to 1e-6).
inline ::testing::AssertionResult well_formed_frames(const Mesh& m) {
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const MeshVertex& v = m.vertices[i];
    const vec3 t(v.tangent), n = unit_normal(v.normal), b = bitangent(v.normal, v.tangent);
    if (!std::isfinite(v.tangent.x) || !std::isfinite(v.tangent.y) || !std::isfinite(v.tangent.z) || !std::isfinite(v.tangent.w))
      return ::testing::AssertionFailure() << "vertex " << i << " tangent not finite";
    if (std::abs(glm::length(t) - 1.0f) > 1e-6f)
      return ::testing::AssertionFailure() << "vertex " << i << " tangent length " << glm::length(t);
    if (std::abs(glm::dot(t, n)) > 1e-6f)
      return ::testing::AssertionFailure() << "vertex " << i << " tangent·normal " << glm::dot(t, n);
    if (v.tangent.w != 1.0f && v.tangent.w != -1.0f)
      return ::testing::AssertionFailure() << "vertex " << i << " w " << v.tangent.w;
    if (std::abs(glm::length(b) - 1.0f) > 1e-6f || std::abs(glm::dot(b, t)) > 1e-6f || std::abs(glm::dot(b, n)) > 1e-6f)
      return ::testing::AssertionFailure() << "vertex " << i << " bitangent not orthonormal";
  }
  return ::testing::AssertionSuccess();
}

// The message of the glass::Error that f() throws, or "(no error)".
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace glass::testing
