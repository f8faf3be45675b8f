// Bad input, one row of docs/bad-input.md's table per test: for every loader (OBJ, glTF, images),
// every writer (save_image, RenderTarget::save), the RenderTarget constructor and the
// examples' command lines, what a user gets from a missing, empty, truncated, mistyped,
// out-of-range, absurdly sized or non-UTF-8 input. What must hold for each: a glass::Error
// (any other exception, a crash or an attempt to allocate gigabytes fails the test) whose
// message names the file (and line) or the value; for a program, a non-zero exit with the
// message on stderr; and no output file, half-written or temporary, left behind.
//
// Cases already covered by a test of their own (obj_test, gltf_test, image_test,
// render_target_test) are not repeated here; the table cites those tests by name.
// Every file is written by the test itself into test_output/bad_input/<test name>/.
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <geometry/gltf.hpp>
#include <geometry/obj.hpp>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;
using glass::vec4;

// An attempt to allocate what a lying header claims must show as a test failure (std::bad_alloc
// instead of glass::Error), never as a machine out of memory: the process may map at most 4 GiB.
// Not under the sanitizers, which reserve terabytes of shadow address space.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GLASS_BAD_INPUT_NO_RLIMIT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define GLASS_BAD_INPUT_NO_RLIMIT 1
#endif
#endif
#ifdef GLASS_BAD_INPUT_NO_RLIMIT
const bool address_space_limited = false;
#else
const bool address_space_limited = [] {
  const rlim_t limit = rlim_t(4) << 30;
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) != 0 || (r.rlim_max != RLIM_INFINITY && r.rlim_max < limit)) return false;
  r.rlim_cur = limit;
  return setrlimit(RLIMIT_AS, &r) == 0;
}();
#endif

// test_output/bad_input/<this test's name>/, empty.
fs::path own_dir() {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = glass::testing::output_dir() / "bad_input" / (std::string(t->test_suite_name()) + "." + t->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_bytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The message of the glass::Error `f` throws; "(no error)" if it throws none. Any other
// exception propagates and fails the test. GLASS_PRINT_ERRORS=1 prints each message (to
// refresh docs/bad-input.md's table from what the user really reads).
std::string error_of(const std::function<void()>& f) {
  std::string message = "(no error)";
  try {
    f();
  } catch (const glass::Error& e) {
    message = e.what();
  }
  if (const char* print = std::getenv("GLASS_PRINT_ERRORS"); print && std::string(print) == "1")
    std::printf("  %s: %s\n", ::testing::UnitTest::GetInstance()->current_test_info()->name(), message.c_str());
  return message;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The message after the file's name (which holds the test's name, and so sizes like "100000x100000").
std::string after(const std::string& message, const fs::path& p) {
  const std::size_t at = message.find(p.string());
  return at == std::string::npos ? std::string() : message.substr(at + p.string().size());
}

// The names in `dir`, sorted: what a failed call left behind.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A file name with the bytes 0xff 0xfe, which are not UTF-8 (std::filesystem::path takes the
// std::string's bytes as they are on POSIX).
fs::path non_utf8(const fs::path& dir, const std::string& extension) {
  return dir / fs::path(std::string("bad_\xff\xfe_name") + extension);
}

// ---- bytes of small files ----

std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16 & 0xff), char(v >> 8 & 0xff), char(v & 0xff)};
}
std::string le16(std::uint32_t v) { return {char(v & 0xff), char(v >> 8 & 0xff)}; }
std::string le32(std::uint32_t v) { return le16(v & 0xffff) + le16(v >> 16); }

// CRC-32 as PNG defines it (ISO 3309, polynomial 0xedb88320, PNG spec section 5.5).
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

// A well-formed PNG header for a w×h 8-bit RGB image (IHDR with a correct CRC), an IDAT holding
// an empty zlib stream (far too few pixels), and IEND: only the header's size is absurd.
std::string png_header(std::uint32_t w, std::uint32_t h) {
  const std::string ihdr = be32(w) + be32(h) + std::string{8, 2, 0, 0, 0};
  const std::string empty_zlib = {'\x78', '\x9c', '\x03', '\x00', '\x00', '\x00', '\x00', '\x01'};
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", empty_zlib) +
         png_chunk("IEND", "");
}

// The 18-byte TGA header (Truevision TGA 2.0, "Image type 2": uncompressed true-colour, 24 bits),
// which has no checksum, and no pixels at all. TGA's sizes are 16-bit: 65535 is its largest.
std::string tga_header(std::uint32_t w, std::uint32_t h) {
  return std::string{0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0} + le16(w) + le16(h) + std::string{24, 0x20};
}

// BITMAPFILEHEADER + BITMAPINFOHEADER for a w×h 24-bit BI_RGB bitmap, and no pixels.
std::string bmp_header(std::uint32_t w, std::uint32_t h) {
  return std::string("BM") + le32(54) + le32(0) + le32(54) + le32(40) + le32(w) + le32(h) + le16(1) + le16(24) +
         le32(0) + le32(0) + le32(2835) + le32(2835) + le32(0) + le32(0);
}

std::string small_png_bytes(const fs::path& dir) {
  const fs::path p = dir / "small.png";
  glass::save_image(p, glass::Image(4, 4, vec4(0.5f, 0.25f, 1, 1)));
  std::string bytes = read_bytes(p);
  fs::remove(p);
  return bytes;
}

// ---- a glTF triangle ----

// POSITION (0,0,0) (1,0,0) (0,1,0) as floats, bytes 0..35; indices 0 1 2 as u16, bytes 36..41.
std::string triangle_bin() {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[4] = {0, 1, 2, 0};
  std::string bin(44, '\0');
  std::memcpy(bin.data(), positions, 36);
  std::memcpy(bin.data() + 36, indices, 8);
  return bin;
}

const std::string kPositionAccessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})";
const std::string kIndexAccessor = R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"})";

// The triangle's JSON; `buffer` is the buffer's members before byteLength (a uri, or "" in a .glb).
std::string triangle_json(const std::string& buffer, const std::string& positions = kPositionAccessor,
                          const std::string& indices = kIndexAccessor, int index_accessor = 1) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":)" +
         std::to_string(index_accessor) + R"(}]}],"buffers":[{)" + buffer +
         R"("byteLength":44}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
         R"({"buffer":0,"byteOffset":36,"byteLength":6}],"accessors":[)" +
         positions + "," + indices + "]}";
}

std::string base64(const std::string& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const auto byte = [&](std::size_t k) { return k < in.size() ? unsigned(static_cast<unsigned char>(in[k])) : 0u; };
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out.push_back(abc[v >> 18 & 63]);
    out.push_back(abc[v >> 12 & 63]);
    out.push_back(i + 1 < in.size() ? abc[v >> 6 & 63] : '=');
    out.push_back(i + 2 < in.size() ? abc[v & 63] : '=');
  }
  return out;
}

std::string data_uri() { return R"("uri":"data:application/octet-stream;base64,)" + base64(triangle_bin()) + R"(",)"; }

// A .glb (Binary glTF: 12-byte header, JSON chunk padded with spaces, BIN chunk).
std::string glb_bytes(std::string json) {
  while (json.size() % 4) json.push_back(' ');
  const std::string bin = triangle_bin();
  return "glTF" + le32(2) + le32(std::uint32_t(12 + 8 + json.size() + 8 + bin.size())) + le32(std::uint32_t(json.size())) +
         "JSON" + json + le32(std::uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
}

std::string gltf_error(const fs::path& p) {
  return error_of([&] { glass::load_gltf(p); });
}
std::string obj_error(const fs::path& p) {
  return error_of([&] { glass::load_obj(p); });
}
std::string image_error(const fs::path& p) {
  return error_of([&] { glass::load_image(p); });
}

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// ======================================================================================
// OBJ (missing file, empty file, index out of range, zero index, NaN: see obj_test's ObjErrors)
// ======================================================================================

// A file cut off inside a face or a vertex line is an error at that line, not a shorter mesh.
TEST(BadInputObj, TruncatedMidLineNamesFileAndLine) {
  const fs::path dir = own_dir();
  const fs::path face = dir / "cut_face.obj", vertex = dir / "cut_vertex.obj";
  write_bytes(face, kTriangleObj + "f 1 2");
  write_bytes(vertex, "v 0 0 0\nv 1 0 0\nv 0 1");
  EXPECT_TRUE(contains(obj_error(face), face.string() + ":4: a face needs at least three corners")) << obj_error(face);
  EXPECT_TRUE(contains(obj_error(vertex), vertex.string() + ":3: a position needs x y z")) << obj_error(vertex);
}

// Binary data (a PNG renamed .obj) has no face line: refused as a file with nothing to draw.
TEST(BadInputObj, APngRenamedObjIsRefusedNamingIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "picture.obj";
  write_bytes(p, small_png_bytes(dir));
  EXPECT_TRUE(contains(obj_error(p), p.string() + ": no faces")) << obj_error(p);
}

// Binary garbage that happens to start a line with "f " or "v " is a malformed line, at its line.
TEST(BadInputObj, BinaryGarbageInAFaceLineNamesTheLine) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "garbage.obj";
  write_bytes(p, kTriangleObj + std::string("f \x01\xff\x89PNG\0\x1a 2 3\n", 14));
  EXPECT_TRUE(contains(obj_error(p), p.string() + ":4: bad face corner")) << obj_error(p);
}

// A coordinate beyond float's range (1e39 is finite as a double, infinite as the float a Mesh
// stores) must be refused like "inf", not become an infinite vertex.
TEST(BadInputObj, ACoordinateBeyondFloatRangeNamesFileAndLine) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "huge_coordinate.obj";
  write_bytes(p, kTriangleObj + "v 1e39 0 0\nf 1 2 4\n");
  const std::string e = obj_error(p);
  EXPECT_TRUE(contains(e, p.string() + ":4:") && contains(e, "1e39")) << e;
}

// Counts past what an int holds (an index of 10^12, a coordinate of 1e400) are malformed, with the value.
TEST(BadInputObj, HugeIndicesAndNumbersNameTheValue) {
  const fs::path dir = own_dir();
  const fs::path index = dir / "huge_index.obj", max_index = dir / "max_index.obj", number = dir / "huge_number.obj";
  write_bytes(index, kTriangleObj + "f 1 2 1000000000000\n");
  write_bytes(max_index, kTriangleObj + "f 1 2 2147483647\n");
  write_bytes(number, kTriangleObj + "vt 0 1e400\nf 1 2 3\n");
  EXPECT_TRUE(contains(obj_error(index), index.string() + ":4: bad face corner '1000000000000'")) << obj_error(index);
  EXPECT_TRUE(contains(obj_error(max_index), max_index.string() + ":4: position index 2147483647 out of range"))
      << obj_error(max_index);
  EXPECT_TRUE(contains(obj_error(number), number.string() + ":4: '1e400' is not a number")) << obj_error(number);
}

// A path that is a directory is refused as a file that cannot be opened.
TEST(BadInputObj, ADirectoryIsRefusedNamingIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "folder.obj";
  fs::create_directories(p);
  EXPECT_TRUE(contains(obj_error(p), glass::detail::in_quotes(p.string()) + " is a folder, not an OBJ file")) << obj_error(p);
}

// A non-UTF-8 file name is only bytes: the file loads, and a missing one is named by its bytes.
TEST(BadInputObj, NonUtf8PathLoadsAndIsNamedWhenMissing) {
  const fs::path dir = own_dir();
  const fs::path p = non_utf8(dir, ".obj");
  write_bytes(p, kTriangleObj + "f 1 2 3\n");
  EXPECT_EQ(glass::load_obj(p).meshes.at(0).mesh.indices.size(), 3u);
  const fs::path missing = non_utf8(dir, "_missing.obj");
  EXPECT_TRUE(contains(obj_error(missing), missing.string())) << obj_error(missing);
}

// ======================================================================================
// glTF (missing, truncated JSON, accessor and index out of range, missing texture: see
// gltf_test's Gltf.ErrorsNameTheFileAndWhatIsWrong)
// ======================================================================================

// The triangle itself loads: every refusal below is the one change it names.
TEST(BadInputGltf, TheReferenceTriangleLoads) {
  const fs::path dir = own_dir();
  write_bytes(dir / "triangle.gltf", triangle_json(data_uri()));
  write_bytes(dir / "triangle.glb", glb_bytes(triangle_json("")));
  EXPECT_EQ(glass::load_gltf(dir / "triangle.gltf").meshes.at(0).mesh.indices.size(), 3u);
  EXPECT_EQ(glass::load_gltf(dir / "triangle.glb").meshes.at(0).mesh.indices.size(), 3u);
}

TEST(BadInputGltf, AnEmptyFileNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "empty.gltf";
  write_bytes(p, "");
  EXPECT_TRUE(contains(gltf_error(p), p.string())) << gltf_error(p);
}

// A .glb cut anywhere (inside the header, the JSON chunk, the BIN chunk, one byte short) is refused.
TEST(BadInputGltf, ATruncatedGlbNamesIt) {
  const fs::path dir = own_dir();
  const std::string whole = glb_bytes(triangle_json(""));
  for (std::size_t cut : {std::size_t(4), std::size_t(11), std::size_t(20), whole.size() / 2, whole.size() - 1}) {
    const fs::path p = dir / ("cut_" + std::to_string(cut) + ".glb");
    write_bytes(p, whole.substr(0, cut));
    EXPECT_TRUE(contains(gltf_error(p), p.string())) << cut << " bytes: " << gltf_error(p);
  }
}

// A PNG named .gltf or .glb, and JSON that is not glTF, are refused naming the file.
TEST(BadInputGltf, WrongTypeNamesIt) {
  const fs::path dir = own_dir();
  const std::string png = small_png_bytes(dir);
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"picture.gltf", png}, {"picture.glb", png}, {"array.gltf", "[1, 2, 3]"}, {"no_asset.gltf", "{}"}}) {
    const fs::path p = dir / name;
    write_bytes(p, bytes);
    EXPECT_TRUE(contains(gltf_error(p), p.string())) << name << ": " << gltf_error(p);
  }
}

// A primitive naming an accessor that does not exist: tinygltf's words, which do not give the number.
TEST(BadInputGltf, AnAccessorIndexOutOfRangeNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "accessor_7.gltf";
  write_bytes(p, triangle_json(data_uri(), kPositionAccessor, kIndexAccessor, 7));
  EXPECT_TRUE(contains(gltf_error(p), p.string()) && contains(gltf_error(p), "indices accessor out of bounds"))
      << gltf_error(p);
}

// A buffer file that is not there: tinygltf's message, naming the .bin and the .gltf.
TEST(BadInputGltf, AMissingBufferFileNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "lost_buffer.gltf";
  write_bytes(p, triangle_json(R"("uri":"lost_buffer.bin",)"));
  const std::string e = gltf_error(p);
  EXPECT_TRUE(contains(e, p.string()) && contains(e, "lost_buffer.bin")) << e;
}

// A buffer file shorter than its byteLength is refused, not read past its end.
TEST(BadInputGltf, AShortBufferFileNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "short_buffer.gltf";
  write_bytes(dir / "short_buffer.bin", triangle_bin().substr(0, 20));
  write_bytes(p, triangle_json(R"("uri":"short_buffer.bin",)"));
  const std::string e = gltf_error(p);
  EXPECT_TRUE(contains(e, p.string())) << e;
}

// An accessor claiming 2^31 elements of a 36-byte bufferView: out of bounds, with the count.
TEST(BadInputGltf, AnAbsurdAccessorCountNamesTheCount) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "count_2_31.gltf";
  write_bytes(p, triangle_json(data_uri(), R"({"bufferView":0,"componentType":5126,"count":2147483648,"type":"VEC3"})"));
  const std::string e = gltf_error(p);
  EXPECT_TRUE(contains(after(e, p), "2147483648 elements") && contains(e, "out of bounds")) << e;
}

// An accessor without a bufferView reads as zeros (glTF), but 2^31 of them is 100 GB of
// vertices: it must be refused with the count, not allocated.
// Refused from the count, before anything is allocated (kMaxGltfZeroAccessorCount).
TEST(BadInputGltf, AnAbsurdPositionCountWithoutABufferViewNamesTheCount) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "zero_positions_2_31.gltf";
  write_bytes(p, triangle_json(data_uri(), R"({"componentType":5126,"count":2147483648,"type":"VEC3"})"));
  const std::string e = gltf_error(p);  // a std::bad_alloc escaping would fail the test
  EXPECT_TRUE(contains(after(e, p), "no bufferView and 2147483648 elements")) << e;
}

// Indices without a bufferView (2^31 zeros): tinygltf refuses them, naming the accessor.
TEST(BadInputGltf, IndicesWithoutABufferViewAreRefused) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "zero_indices_2_31.gltf";
  write_bytes(p, triangle_json(data_uri(), kPositionAccessor, R"({"componentType":5125,"count":2147483648,"type":"SCALAR"})"));
  const std::string e = gltf_error(p);
  EXPECT_TRUE(contains(after(e, p), "accessor[1] invalid bufferView")) << e;
}

// A non-UTF-8 file name is only bytes: the file loads, and a missing one is named by its bytes.
TEST(BadInputGltf, NonUtf8PathLoadsAndIsNamedWhenMissing) {
  const fs::path dir = own_dir();
  const fs::path p = non_utf8(dir, ".gltf");
  write_bytes(p, triangle_json(data_uri()));
  EXPECT_EQ(glass::load_gltf(p).meshes.at(0).mesh.indices.size(), 3u);
  const fs::path missing = non_utf8(dir, "_missing.glb");
  EXPECT_TRUE(contains(gltf_error(missing), missing.string())) << gltf_error(missing);
}

// ======================================================================================
// Images: load_image and load_texture (missing, truncated PNG: see image_test's LoadImage tests)
// ======================================================================================

TEST(BadInputImage, AnEmptyFileNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "empty.png";
  write_bytes(p, "");
  EXPECT_TRUE(contains(image_error(p), p.string())) << image_error(p);
}

// Text named .png: OpenImageIO's verdict, naming the file (LoadImage.AFileThatIsNotAnImageIsAnError
// checks only that it throws).
TEST(BadInputImage, ATextFileNamedPngNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "text.png";
  write_bytes(p, "this is not a PNG\n");
  EXPECT_TRUE(contains(image_error(p), p.string())) << image_error(p);
}

// A PNG whose IHDR (CRC correct) claims 100000x100000: refused from the header with the size,
// before 100000² texels (160 GB as floats) are allocated; load_texture says the same.
TEST(BadInputImage, APngHeaderClaiming100000x100000IsRefusedWithTheSize) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "huge.png";
  write_bytes(p, png_header(100000, 100000));
  for (const std::string& e : {image_error(p), error_of([&] { glass::load_texture(p); })})
    EXPECT_TRUE(contains(after(e, p), "header says 100000x100000, out of range")) << e;
}

// Within the per-side limit (32768) but over the texel limit (2^28): 20000x20000 is refused too.
TEST(BadInputImage, APngHeaderOverTheTexelLimitIsRefusedWithTheSize) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "too_many_texels.png";
  write_bytes(p, png_header(20000, 20000));
  const std::string e = image_error(p);
  EXPECT_TRUE(contains(after(e, p), "header says 20000x20000, out of range") && contains(e, "268435456 texels")) << e;
}

// TGA has no checksum: an 18-byte header claiming 65535x65535 (its largest) and no pixels.
TEST(BadInputImage, ATgaHeaderClaiming65535x65535IsRefusedWithTheSize) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "huge.tga";
  write_bytes(p, tga_header(65535, 65535));
  const std::string e = image_error(p);
  EXPECT_TRUE(contains(after(e, p), "header says 65535x65535, out of range")) << e;
}

// A BMP header claiming 100000x100000 and no pixels: OpenImageIO's BMP reader refuses it itself
// (in its words); 20000x20000 passes OpenImageIO and meets Glass's limit.
TEST(BadInputImage, ABmpHeaderClaiming100000x100000IsRefusedWithTheSize) {
  const fs::path dir = own_dir();
  const fs::path huge = dir / "huge.bmp", big = dir / "big.bmp";
  write_bytes(huge, bmp_header(100000, 100000));
  write_bytes(big, bmp_header(20000, 20000));
  EXPECT_TRUE(contains(after(image_error(huge), huge), "Invalid image size 100000 x 100000")) << image_error(huge);
  EXPECT_TRUE(contains(after(image_error(big), big), "header says 20000x20000, out of range")) << image_error(big);
}

// A header of a sane size over too few pixels (a 64x64 BMP with none) is a read error, named.
TEST(BadInputImage, AHeaderWithoutItsPixelsNamesIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "no_pixels.bmp";
  write_bytes(p, bmp_header(64, 64));
  EXPECT_TRUE(contains(image_error(p), p.string())) << image_error(p);
}

// An extension no reader knows, on a missing file and on a text file: named.
TEST(BadInputImage, AnUnknownExtensionNamesIt) {
  const fs::path dir = own_dir();
  const fs::path missing = dir / "picture.xyz", text = dir / "notes.xyz";
  write_bytes(text, "just text\n");
  EXPECT_TRUE(contains(image_error(missing), "cannot read image '" + missing.string() + "': no such file"))
      << image_error(missing);
  EXPECT_TRUE(contains(image_error(text), text.string())) << image_error(text);
}

// A directory where an image should be is refused, named.
TEST(BadInputImage, ADirectoryIsRefusedNamingIt) {
  const fs::path dir = own_dir();
  const fs::path p = dir / "folder.png";
  fs::create_directories(p);
  EXPECT_TRUE(contains(image_error(p), "cannot read image '" + p.string() + "': it is a folder")) << image_error(p);
}

// A non-UTF-8 file name is only bytes: the image saves and loads back, and a missing one is named.
TEST(BadInputImage, NonUtf8PathRoundTripsAndIsNamedWhenMissing) {
  const fs::path dir = own_dir();
  const fs::path p = non_utf8(dir, ".png");
  glass::save_image(p, glass::Image(3, 2, vec4(1, 1, 1, 1)));
  EXPECT_EQ(glass::load_image(p).at(2, 1), vec4(1, 1, 1, 1));
  const fs::path missing = non_utf8(dir, "_missing.png");
  EXPECT_TRUE(contains(image_error(missing), "cannot read image '" + missing.string() + "': no such file"))
      << image_error(missing);
  EXPECT_TRUE(contains(error_of([&] { glass::load_texture(missing); }), missing.string()));
}

// ======================================================================================
// Saving: save_image and RenderTarget::save (RenderTarget.AFailedSaveThrowsAndLeavesNoFile
// checks that a missing folder and an unknown extension throw)
// ======================================================================================

// Each failure names the path, and the folder it was to go in holds nothing new: no file, no temporary.
void expect_refused_and_nothing_written(const fs::path& dir, const fs::path& target, const std::string& why,
                                        const std::vector<std::string>& before) {
  const glass::RenderTarget t(4, 4);
  for (const std::string& e : {error_of([&] { t.save(target); }), error_of([&] { glass::save_image(target, t.image()); })})
    EXPECT_TRUE(contains(e, "cannot save image '" + target.string() + "'") && contains(e, why)) << e;
  EXPECT_EQ(entries(dir), before) << "a file was left in " << dir;
}

TEST(BadInputSave, AnUnknownExtensionNamesItAndWritesNothing) {
  const fs::path dir = own_dir();
  expect_refused_and_nothing_written(dir, dir / "render.webq", "unknown extension '.webq'", {});
  expect_refused_and_nothing_written(dir, dir / "render", "unknown extension ''", {});
}

TEST(BadInputSave, AMissingDirectoryNamesItAndWritesNothing) {
  const fs::path dir = own_dir();
  expect_refused_and_nothing_written(dir, dir / "no_such_folder" / "render.png",
                                     "the folder '" + (dir / "no_such_folder").string() + "' does not exist", {});
}

// A path that is a directory (empty, so rename could not replace it either): refused, nothing left beside it.
TEST(BadInputSave, APathThatIsADirectoryNamesItAndWritesNothing) {
  const fs::path dir = own_dir();
  fs::create_directories(dir / "render.png");
  fs::create_directories(dir / "render.exr");
  expect_refused_and_nothing_written(dir, dir / "render.png", "it is a folder", {"render.exr", "render.png"});
  expect_refused_and_nothing_written(dir, dir / "render.exr", "it is a folder", {"render.exr", "render.png"});
  EXPECT_TRUE(fs::is_empty(dir / "render.png"));
}

// A folder under a regular file (ENOTDIR) can never be written, even by root.
TEST(BadInputSave, AFolderUnderARegularFileNamesItAndWritesNothing) {
  const fs::path dir = own_dir();
  write_bytes(dir / "plain_file", "x");
  expect_refused_and_nothing_written(dir, dir / "plain_file" / "render.png",
                                     "'" + (dir / "plain_file").string() + "' is not a folder", {"plain_file"});
  EXPECT_EQ(read_bytes(dir / "plain_file"), "x");
}

// A read-only location: /proc refuses new files even to root (a chmod'ed folder would not).
TEST(BadInputSave, AReadOnlyLocationNamesIt) {
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc";
  const glass::RenderTarget t(4, 4);
  const fs::path p = "/proc/glass_bad_input_render.png";
  const std::string e = error_of([&] { t.save(p); });
  EXPECT_TRUE(contains(e, "cannot save image '" + p.string() + "': cannot create the temporary file")) << e;
  EXPECT_FALSE(fs::exists(p));
}

// An Image is a plain struct: 0x0, or a size its pixels do not match, is refused before OpenImageIO reads past them.
TEST(BadInputSave, AnImageWhosePixelsDoNotMatchItsSizeIsRefused) {
  const fs::path dir = own_dir();
  glass::Image empty;
  glass::Image lying(4, 4);
  lying.width = 8;
  const std::string e0 = error_of([&] { glass::save_image(dir / "empty.png", empty); });
  const std::string e1 = error_of([&] { glass::save_image(dir / "lying.png", lying); });
  EXPECT_TRUE(contains(e0, (dir / "empty.png").string()) && contains(e0, "0x0")) << e0;
  EXPECT_TRUE(contains(e1, (dir / "lying.png").string()) && contains(e1, "8x4 but has 16 pixels")) << e1;
  EXPECT_TRUE(fs::is_empty(dir));
}

// ======================================================================================
// RenderTarget and Image sizes (0x0, negative, 100000x100000: see
// RenderTarget.AbsurdSizesAreRefusedWithTheValue)
// ======================================================================================

// One past kMaxViewportSize on either side is refused with the value; the largest is accepted in principle.
TEST(BadInputRenderTarget, OnePastTheMaximumViewportIsRefusedWithTheValue) {
  for (const auto& size : {std::pair{glass::kMaxViewportSize + 1, 1}, {1, glass::kMaxViewportSize + 1}}) {
    const int w = size.first, h = size.second;
    const std::string e = error_of([&] { (void)glass::RenderTarget(w, h); });
    EXPECT_TRUE(contains(e, std::to_string(w) + "x" + std::to_string(h)) && contains(e, "1 to 16384 per side")) << e;
  }
  EXPECT_EQ(glass::RenderTarget(glass::kMaxViewportSize, 1).width(), glass::kMaxViewportSize);
}

// Image's own limits: 0x0, negative, 100000x100000, and 20000x20000 (per side fine, 4·10^8 texels too many).
TEST(BadInputRenderTarget, AbsurdImageSizesAreRefusedWithTheValue) {
  for (const auto& size : {std::pair{0, 0}, {-1, 5}, {100000, 100000}, {20000, 20000}}) {
    const int w = size.first, h = size.second;
    const std::string e = error_of([&] { (void)glass::Image(w, h); });
    EXPECT_TRUE(contains(e, "image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range")) << e;
  }
}

// ======================================================================================
// The command-line tools: the examples' programs, run as subprocesses
// ======================================================================================

struct ProgramRun {
  bool exited = false;  // false: killed by a signal (a crash)
  int code = -1;
  std::string err;
};

std::string shell_quoted(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  q += '\'';
  return q;
}

// build/<x>/tests/bad_input_test → build/<x>/examples/<name>.
fs::path example(const std::string& name) {
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "examples" / name;
}

ProgramRun run(const fs::path& program, const std::vector<std::string>& args, const fs::path& log_dir) {
  std::string command = shell_quoted(program.string());
  for (const std::string& a : args) {  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on " " + s
    command += ' ';
    command += shell_quoted(a);
  }
  const fs::path err = log_dir / "stderr.txt";
  command += " >";
  command += shell_quoted((log_dir / "stdout.txt").string());
  command += " 2>";
  command += shell_quoted(err.string());
  const int status = std::system(command.c_str());
  ProgramRun r;
  r.exited = status != -1 && WIFEXITED(status);
  r.code = r.exited ? WEXITSTATUS(status) : -1;
  r.err = read_bytes(err);
  if (const char* print = std::getenv("GLASS_PRINT_ERRORS"); print && std::string(print) == "1")
    std::printf("  %s: exit %d, stderr: %s", ::testing::UnitTest::GetInstance()->current_test_info()->name(), r.code,
                r.err.c_str());
  fs::remove(log_dir / "stdout.txt");
  fs::remove(err);
  return r;
}

const std::vector<std::string> kExamples = {"hello_texture", "photo_cube",     "texture_filtering", "shading_models",
                                            "lit_texture",   "normal_mapping", "lod_normal_map"};

// An output folder under a regular file cannot be made: every example exits 1 (no crash), says
// why on stderr under its name, naming the folder, and writes nothing.
TEST(BadInputExamples, AnOutputFolderUnderARegularFileExitsNonZeroNamingIt) {
  const fs::path dir = own_dir();
  write_bytes(dir / "plain_file", "x");
  const fs::path logs = dir / "logs";
  fs::create_directories(logs);
  int ran = 0;
  for (const std::string& name : kExamples) {
    if (!fs::exists(example(name))) continue;
    ++ran;
    const fs::path out = dir / "plain_file" / "out";
    const ProgramRun r = run(example(name), {out.string()}, logs);
    EXPECT_TRUE(r.exited && r.code != 0) << name << " exit " << r.code;
    EXPECT_TRUE(contains(r.err, name + ": ") && contains(r.err, out.string())) << name << ": " << r.err;
  }
  if (ran == 0) GTEST_SKIP() << "no example built beside " << example("");
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"logs", "plain_file"}));
  EXPECT_EQ(read_bytes(dir / "plain_file"), "x");
}

// An output folder in /proc, which refuses new entries even to root: exit 1, the folder named.
TEST(BadInputExamples, AnOutputFolderInProcExitsNonZeroNamingIt) {
  if (!fs::exists(example("hello_texture"))) GTEST_SKIP() << "hello_texture not built";
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc";
  const fs::path dir = own_dir();
  const ProgramRun r = run(example("hello_texture"), {"/proc/glass_bad_input_out"}, dir);
  EXPECT_TRUE(r.exited && r.code != 0) << "exit " << r.code;
  EXPECT_TRUE(contains(r.err, "hello_texture: ") && contains(r.err, "/proc/glass_bad_input_out")) << r.err;
  EXPECT_FALSE(fs::exists("/proc/glass_bad_input_out"));
}

// The output file's name taken by a directory: the render is made, the save fails, exit 1 naming
// the file, and neither a file nor the temporary is left in the folder.
TEST(BadInputExamples, AnOutputFileThatIsADirectoryExitsNonZeroAndLeavesNoFile) {
  if (!fs::exists(example("hello_texture"))) GTEST_SKIP() << "hello_texture not built";
  const fs::path dir = own_dir();
  const fs::path out = dir / "out", logs = dir / "logs";
  fs::create_directories(out / "hello_texture.png");
  fs::create_directories(logs);
  const ProgramRun r = run(example("hello_texture"), {out.string()}, logs);
  EXPECT_TRUE(r.exited && r.code != 0) << "exit " << r.code;
  EXPECT_TRUE(contains(r.err, "hello_texture: cannot save image '" + (out / "hello_texture.png").string() + "': it is a folder"))
      << r.err;
  EXPECT_EQ(entries(out), std::vector<std::string>{"hello_texture.png"});
  EXPECT_TRUE(fs::is_empty(out / "hello_texture.png"));
}

// lod_normal_map's resolution argument, out of range or not a number: exit 1 with a message,
// no crash, nothing written. (The range error names the value; see docs/bad-input.md's table for
// what "abc" gives.)
TEST(BadInputExamples, LodNormalMapRefusesABadResolution) {
  if (!fs::exists(example("lod_normal_map"))) GTEST_SKIP() << "lod_normal_map not built";
  const fs::path dir = own_dir();
  for (const std::string resolution : {"0", "5000", "abc", "12abc"}) {
    const fs::path out = dir / ("out_" + resolution);
    const ProgramRun r = run(example("lod_normal_map"), {out.string(), resolution}, dir);
    EXPECT_TRUE(r.exited && r.code != 0) << resolution << ": exit " << r.code;
    EXPECT_TRUE(contains(r.err, "lod_normal_map: ")) << resolution << ": " << r.err;
    if (resolution == "0" || resolution == "5000") {
      EXPECT_TRUE(contains(r.err, "n must be in 1..4096, got " + resolution)) << r.err;
    } else {  // not a whole number: named as given, never read as far as it goes ("12abc" is not 12)
      EXPECT_TRUE(contains(r.err, "the resolution must be a whole number, got '" + resolution + "'")) << r.err;
    }
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << resolution << ": wrote into " << out;
  }
}

}  // namespace
