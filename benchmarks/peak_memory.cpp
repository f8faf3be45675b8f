// glass_peak_memory: the peak resident memory of one Phong-shaded draw of a UV sphere of
// about --triangles triangles at 1920x1080, as the kernel counts it (VmHWM in
// /proc/self/status), with what the big pieces take by their sizes. One draw per process,
// so the peak is that draw's: scripts/peak_memory.sh runs it for 400,000 and 4,000,000.
//
//   glass_peak_memory [--triangles N] [--threads T]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <glass.hpp>

namespace {

// VmRSS or VmHWM in MiB.
double status_mib(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(std::string(key).size())) / 1024.0;
  return 0;
}

double mib(std::size_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

long parse(const char* flag, const char* text, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (*end != '\0' || v < lo || v > hi) {
    std::fprintf(stderr, "glass_peak_memory: %s %s: expected a whole number from %ld to %ld\n", flag, text, lo, hi);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  long triangles = 400000;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--triangles" && i + 1 < argc) triangles = parse("--triangles", argv[++i], 1000, 100000000);
    else if (a == "--threads" && i + 1 < argc) threads = int(parse("--threads", argv[++i], 0, glass::kMaxThreads));
    else {
      std::fprintf(stderr, "usage: glass_peak_memory [--triangles N] [--threads T]\n");
      return 2;
    }
  }
  try {
    const double at_start = status_mib("VmRSS:");
    // A UV sphere has 2·segments·(rings − 1) triangles; segments = 2·rings keeps them square.
    const int rings = std::max(3, int(std::lround(std::sqrt(double(triangles) / 4.0))));
    const glass::Mesh mesh = glass::make_uv_sphere(2 * rings, rings);
    const std::size_t mesh_bytes =
        mesh.vertices.size() * sizeof(glass::MeshVertex) + mesh.indices.size() * sizeof(std::uint32_t);

    const int width = 1920, height = 1080;
    glass::RenderTarget target(width, height);
    target.clear();
    glass::Lights lights{.ambient = glass::vec3(0.05f), .points = {{.position = glass::vec3(3, 4, 5)}}, .directionals = {}};
    const glm::mat4 projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 100.0f);
    const glm::mat4 view = glm::lookAt(glass::vec3(0, 0, 3.2f), glass::vec3(0), glass::vec3(0, 1, 0));
    glass::PhongShader shader;
    shader.view_projection = projection * view;
    shader.lights = &lights;
    shader.material.specular = glass::vec3(0.3f);
    shader.eye = glass::vec3(0, 0, 3.2f);
    const double before_draw = status_mib("VmHWM:");
    const glass::DrawStats stats = glass::draw(target, mesh, shader, {.cull = glass::Cull::back, .threads = threads});
    const double peak = status_mib("VmHWM:");

    using Out = glass::VertexOut<glass::PhongShader::Varyings>;
    std::printf("triangles %zu, vertices %zu, threads %d, %llu fragments shaded\n", mesh.indices.size() / 3,
                mesh.vertices.size(), glass::resolve_threads(threads),
                static_cast<unsigned long long>(stats.fragments_shaded));
    using SetUp = glass::SetUpTriangle<glass::varying_count<glass::PhongShader::Varyings>>;
    const auto row = [](const std::string& what, std::size_t bytes) {
      std::printf("  %-58s %8.1f MiB\n", what.c_str(), mib(bytes));
    };
    row("mesh (MeshVertex " + std::to_string(sizeof(glass::MeshVertex)) + " B, indices)", mesh_bytes);
    row("shaded vertices (VertexOut " + std::to_string(sizeof(Out)) + " B)", mesh.vertices.size() * sizeof(Out));
    row("set-up triangles, one batch (" + std::to_string(glass::kBatchTriangles) + " x " +
            std::to_string(sizeof(SetUp)) + " B; threads > 1)",
        glass::kBatchTriangles * sizeof(SetUp));
    row("target (RGBA float + depth float)", std::size_t(width) * height * 20);
    std::printf("  resident at start %.1f MiB, peak before the draw %.1f MiB, peak %.1f MiB (VmHWM)\n", at_start,
                before_draw, peak);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glass_peak_memory: %s\n", e.what());
    return 1;
  }
  return 0;
}
