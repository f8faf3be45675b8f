#include "gl_renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>

namespace glass::bench {

namespace {

const char* kPackages = " (Debian: install libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0)";

// Glass's formulas in GLSL 330, shared by both stages. Each is the C++ function of the same
// name, operation for operation (reflectance.hpp, normal_map.hpp, tangents.cpp); the branches
// of safe_normalize for vectors shorter than 1e-18 or longer than 1e18 are left out (their
// rescaling never happens in these scenes: every normal and direction is near unit length).
const char* kCommon = R"(
uniform mat4 u_model, u_view_projection;
uniform mat3 u_normals;
uniform float u_mirror;
uniform vec3 u_eye, u_ambient, u_light_position, u_light_color, u_light_attenuation;
uniform vec3 u_diffuse, u_specular;
uniform float u_shininess;

vec3 safe_normalize(vec3 v, vec3 fallback) {
  float len = length(v);
  if (len >= 1e-18 && len <= 1e18) return v / len;
  return fallback;
}
float lambert(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
float blinn_phong_specular(vec3 n, vec3 l, vec3 v, float s) {
  if (dot(n, l) <= 0.0) return 0.0;
  vec3 h = safe_normalize(l + v, n);
  float nh = max(dot(n, h), 0.0);
  return s == 0.0 ? 1.0 : pow(nh, s);
}
float attenuation(float d) {
  float k = u_light_attenuation.x + u_light_attenuation.y * d + u_light_attenuation.z * d * d;
  return k > 0.0 ? 1.0 / k : 1.0;
}
vec3 reflected(vec3 diffuse, vec3 n, vec3 l, vec3 v) {
  return diffuse * lambert(n, l) + u_specular * blinn_phong_specular(n, l, v, u_shininess);
}
// shade() with one point light (and SceneShader's light(), the same sum in the same order).
vec3 shade(vec3 diffuse, vec3 p, vec3 n) {
  vec3 v = safe_normalize(u_eye - p, n);
  vec3 c = u_ambient * diffuse;
  vec3 to_light = u_light_position - p;
  float d = length(to_light);
  if (d > 0.0) c += u_light_color * attenuation(d) * reflected(diffuse, n, safe_normalize(to_light, vec3(0, 0, 1)), v);
  return c;
}
)";

const char* kVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;
#if defined(GOURAUD_TEXTURED)
out vec3 v_diffuse_light;
out vec2 v_uv;
#elif defined(PHONG_TEXTURED) || defined(PHONG) || defined(STUDENT) || defined(PBR)
out vec3 v_world_position;
out vec3 v_normal;
out vec2 v_uv;
#elif defined(NORMAL_MAPPED)
out vec2 v_uv;
out vec3 v_world_position;
out vec3 v_normal;
out vec4 v_tangent;
#elif defined(HELLO_TEXTURE)
out vec2 v_uv;
#endif
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
#if defined(HELLO_TEXTURE)
  gl_Position = u_view_projection * vec4(a_position, 1.0);  // u_view_projection holds projection·view·model
  v_uv = a_uv;
#else
  gl_Position = u_view_projection * world;
#endif
#if defined(GOURAUD_TEXTURED)
  // SceneShader::split_light without specular: ambient + radiance·lambert.
  vec3 n = safe_normalize(u_normals * a_normal, vec3(0, 0, 1));
  vec3 p = vec3(world);
  vec3 diffuse = u_ambient;
  vec3 to_light = u_light_position - p;
  float d = length(to_light);
  if (d > 0.0) diffuse += u_light_color * attenuation(d) * lambert(n, safe_normalize(to_light, vec3(0, 0, 1)));
  v_diffuse_light = diffuse;
  v_uv = a_uv;
#elif defined(PHONG_TEXTURED) || defined(PHONG) || defined(STUDENT) || defined(PBR)
  v_world_position = vec3(world);
  v_normal = u_normals * a_normal;
  v_uv = a_uv;
#elif defined(NORMAL_MAPPED)
  vec3 t = safe_normalize(mat3(u_model) * a_tangent.xyz, vec3(0));
  v_uv = a_uv;
  v_world_position = vec3(world);
  v_normal = u_normals * a_normal;
  v_tangent = vec4(t, a_tangent.w * u_mirror);
#endif
}
)";

const char* kFragment = R"(
uniform sampler2D u_base_color;
uniform sampler2D u_normal_map;
out vec4 o_color;
#if defined(GOURAUD_TEXTURED)
in vec3 v_diffuse_light;
in vec2 v_uv;
#elif defined(PHONG_TEXTURED) || defined(PHONG) || defined(STUDENT) || defined(PBR)
in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;
#if defined(PBR)
// shading/pbr.hpp, operation for operation: glTF's Appendix B with one point light, no textures
// (emissive 0, occlusion 1).
uniform float u_metallic, u_roughness;
const float kPi = 3.14159265358979323846;
float ggx_distribution(float n_dot_h, float alpha) {
  float a2 = alpha * alpha;
  if (!(n_dot_h > 0.0) || !(a2 > 0.0)) return 0.0;
  float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}
float smith_visibility(float n_dot_l, float n_dot_v, float alpha) {
  float a2 = alpha * alpha, nl = abs(n_dot_l), nv = abs(n_dot_v);
  float masking = nl + sqrt(a2 + (1.0 - a2) * nl * nl);
  float shadowing = nv + sqrt(a2 + (1.0 - a2) * nv * nv);
  return 1.0 / (masking * shadowing);
}
vec3 schlick_fresnel(vec3 f0, float v_dot_h) {
  float g = 1.0 - min(abs(v_dot_h), 1.0);
  float w = g * g * g * g * g;
  return f0 + (vec3(1.0) - f0) * w;
}
vec3 pbr_brdf(vec3 base, float metallic, float roughness, vec3 n, vec3 l, vec3 v) {
  float n_dot_l = dot(n, l);
  if (!(n_dot_l > 0.0)) return vec3(0.0);
  float n_dot_v = dot(n, v);
  vec3 h = safe_normalize(l + v, n);
  float alpha = roughness * roughness;
  vec3 c_diff = base * (1.0 - metallic);
  vec3 f0 = vec3(0.04) * (1.0 - metallic) + base * metallic;
  vec3 fresnel = schlick_fresnel(f0, dot(v, h));
  vec3 diffuse = (vec3(1.0) - fresnel) * c_diff * (1.0 / kPi);
  float d = ggx_distribution(dot(n, h), alpha);
  if (d == 0.0) return diffuse;
  return diffuse + fresnel * (d * smith_visibility(n_dot_l, n_dot_v, alpha));
}
vec3 pbr_shade(vec3 p, vec3 n) {
  vec3 v = safe_normalize(u_eye - p, n);
  vec3 base = max(u_diffuse, vec3(0.0));
  float metallic = clamp(u_metallic, 0.0, 1.0), roughness = clamp(u_roughness, 0.0, 1.0);
  vec3 c = u_ambient * base;
  vec3 to_light = u_light_position - p;
  float d = length(to_light);
  if (d > 0.0) {
    vec3 l = safe_normalize(to_light, vec3(0, 0, 1));
    c += u_light_color * attenuation(d) * pbr_brdf(base, metallic, roughness, n, l, v) * max(dot(n, l), 0.0);
  }
  return c;
}
#endif
#elif defined(NORMAL_MAPPED)
in vec2 v_uv;
in vec3 v_world_position;
in vec3 v_normal;
in vec4 v_tangent;
// tangents.cpp: Duff et al. 2017's frame from the normal alone.
vec3 orthonormal_tangent_from_normal(vec3 n) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  return vec3(1.0 + s * n.x * n.x * a, s * n.x * n.y * a, -s * n.x);
}
// tangents.cpp's tangent_frame: Gram-Schmidt T against N, B = cross(N, T)·sign(w).
mat3 tangent_frame(vec3 n, vec3 t, float w) {
  vec3 normal = safe_normalize(n, vec3(0, 0, 1));
  vec3 along = t - normal * dot(normal, t);
  float len = length(along);
  vec3 tangent = len > 1e-3 * length(t) ? along / len : orthonormal_tangent_from_normal(normal);
  return mat3(tangent, cross(normal, tangent) * (w < 0.0 ? -1.0 : 1.0), normal);
}
// normal_map.hpp's decode_normal (OpenGL convention) with normalize_or's scaling.
vec3 decode_normal(vec4 texel) {
  vec3 v = texel.rgb * 2.0 - 1.0;
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m > 0.0)) return vec3(0, 0, 1);
  vec3 s = v / m;
  float l = length(s);
  if (!(m * l >= 1.0 / 64.0)) return vec3(0, 0, 1);
  return s / l;
}
#elif defined(HELLO_TEXTURE)
in vec2 v_uv;
#endif
#if defined(EXACT_LOD) && !defined(HELLO_TEXTURE)
// Glass's λ (GlLod::exact): texture_grad(sampler, uv, f.dFdx().uv, f.dFdy().uv). GL's dFdy is per
// row up, Glass's per row down: the sign does not change the footprint's length.
vec4 sample_texture(sampler2D t, vec2 uv) {
  float inv_w = gl_FragCoord.w;
  vec2 q = uv * inv_w;
  vec2 dx = (dFdx(q) - uv * dFdx(inv_w)) / inv_w, dy = (dFdy(q) - uv * dFdy(inv_w)) / inv_w;
  vec2 size = vec2(textureSize(t, 0));
  return textureLod(t, uv, log2(max(length(dx * size), length(dy * size))));
}
#else
vec4 sample_texture(sampler2D t, vec2 uv) { return texture(t, uv); }
#endif
void main() {
#if defined(UNLIT)
  o_color = vec4(u_diffuse, 1.0);
#elif defined(GOURAUD_TEXTURED)
  o_color = vec4(u_diffuse * sample_texture(u_base_color, v_uv).rgb * v_diffuse_light, 1.0);
#elif defined(PHONG_TEXTURED)
  vec3 n = safe_normalize(v_normal, vec3(0, 0, 1));
  o_color = vec4(shade(u_diffuse * sample_texture(u_base_color, v_uv).rgb, v_world_position, n), 1.0);
#elif defined(PHONG)
  vec3 n = safe_normalize(v_normal, vec3(0, 0, 1));
  o_color = vec4(shade(u_diffuse, v_world_position, n), 1.0);
#elif defined(NORMAL_MAPPED)
  mat3 tbn = tangent_frame(v_normal, v_tangent.xyz, v_tangent.w);
  vec3 n = tbn * decode_normal(sample_texture(u_normal_map, v_uv));
  o_color = vec4(shade(u_diffuse, v_world_position, n), 1.0);
#elif defined(PBR)
  vec3 n = safe_normalize(v_normal, vec3(0, 0, 1));
  o_color = vec4(pbr_shade(v_world_position, n), 1.0);
#elif defined(HELLO_TEXTURE)
  o_color = texture(u_base_color, v_uv);
#elif defined(STUDENT)
  // student_shader.hpp, line for line
  vec3 n = normalize(v_normal);
  vec3 l = normalize(u_light_position - v_world_position);
  vec3 v = normalize(u_eye - v_world_position);
  vec3 h = normalize(l + v);
  vec3 albedo = texture(u_base_color, v_uv).rgb;
  float diffuse = max(dot(n, l), 0.0);
  float lobe = pow(max(dot(n, h), 0.0), u_shininess);
  o_color = vec4(albedo * (u_ambient + diffuse * u_light_color) + u_specular * lobe * u_light_color, 1.0);
#endif
}
)";

const char* shading_define(Shading s) {
  switch (s) {
    case Shading::unlit: return "#define UNLIT\n";
    case Shading::gouraud_textured: return "#define GOURAUD_TEXTURED\n";
    case Shading::phong_textured: return "#define PHONG_TEXTURED\n";
    case Shading::normal_mapped: return "#define NORMAL_MAPPED\n";
    case Shading::phong: return "#define PHONG\n";
    case Shading::hello_texture: return "#define HELLO_TEXTURE\n";
    case Shading::student: return "#define STUDENT\n";
    case Shading::pbr: return "#define PBR\n";
  }
  return "";
}

std::string egl_error() {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%04x", unsigned(eglGetError()));
  return buffer;
}

GLuint compile(GLenum stage, const std::string& source, const std::string& scene) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    std::string message = "GlRenderer: the ";
    message += stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
    message += " shader of scene " + scene + " does not compile: ";
    message += log;
    throw Error(message);
  }
  return shader;
}

GLint gl_wrap(Wrap w) {
  switch (w) {
    case Wrap::repeat: return GL_REPEAT;
    case Wrap::mirrored_repeat: return GL_MIRRORED_REPEAT;
    case Wrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case Wrap::clamp_to_border: return GL_CLAMP_TO_BORDER;
  }
  return GL_REPEAT;
}

GLint gl_min_filter(const SamplerState& s) {
  const bool lin = s.min_filter == Filter::linear;
  switch (s.mip_filter) {
    case MipFilter::none: return lin ? GL_LINEAR : GL_NEAREST;
    case MipFilter::nearest: return lin ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::linear: return lin ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
  }
  return GL_LINEAR;
}

}  // namespace

struct GlRenderer::State {
  int width = 0, height = 0;
  GlOptions options;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string renderer, version;
  GLuint framebuffer = 0, color = 0, depth = 0;
  // The loaded scene.
  GLuint program = 0, vao = 0, vbo = 0, ibo = 0, base_color = 0, normal_map = 0;
  GLsizei index_count = 0;
  vec4 clear_color{0, 0, 0, 1};

  void release_scene() {
    if (program) glDeleteProgram(program);
    if (vao) glDeleteVertexArrays(1, &vao);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
    if (base_color) glDeleteTextures(1, &base_color);
    if (normal_map) glDeleteTextures(1, &normal_map);
    program = vao = vbo = ibo = base_color = normal_map = 0;
  }
};

GlRenderer::GlRenderer(int width, int height, GlOptions options) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.width = width, s.height = height, s.options = options;
  const GlColorBuffer color = options.color;
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);  // llvmpipe, not a GPU's render node, unless the user says otherwise

  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_extensions || !std::strstr(client_extensions, "EGL_EXT_platform_base") ||
      !std::strstr(client_extensions, "EGL_MESA_platform_surfaceless"))
    throw Error(std::string("GlRenderer: EGL has no surfaceless platform (EGL_EXT_platform_base and "
                            "EGL_MESA_platform_surfaceless are needed; client extensions: ") +
                (client_extensions && *client_extensions ? client_extensions : "none") + ")" + kPackages);
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) throw Error(std::string("GlRenderer: no eglGetPlatformDisplayEXT") + kPackages);
  s.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (s.display == EGL_NO_DISPLAY || !eglInitialize(s.display, &major, &minor))
    throw Error("GlRenderer: eglInitialize on the surfaceless platform failed (EGL error " + egl_error() + ")" +
                kPackages);
  const char* extensions = eglQueryString(s.display, EGL_EXTENSIONS);
  if (!extensions || !std::strstr(extensions, "EGL_KHR_surfaceless_context"))
    throw Error(std::string("GlRenderer: the EGL display lacks EGL_KHR_surfaceless_context") + kPackages);
  if (!eglBindAPI(EGL_OPENGL_API)) throw Error("GlRenderer: eglBindAPI(EGL_OPENGL_API) failed" + std::string(kPackages));

  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(s.display, config_attributes, &config, 1, &configs) || configs < 1)
    throw Error("GlRenderer: no EGL config renders OpenGL (EGL error " + egl_error() + ")" + kPackages);
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  s.context = eglCreateContext(s.display, config, EGL_NO_CONTEXT, context_attributes);
  if (s.context == EGL_NO_CONTEXT)
    throw Error("GlRenderer: no OpenGL 3.3 core context (EGL error " + egl_error() + ")" + kPackages);
  if (!eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context))
    throw Error("GlRenderer: eglMakeCurrent without a surface failed (EGL error " + egl_error() + ")");
  s.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  s.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));

  // Glass's depth convention: clip z in [0, w], window depth = z/w (GL 4.5 / ARB_clip_control).
  GLint gl_major = 0, gl_minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &gl_major);
  glGetIntegerv(GL_MINOR_VERSION, &gl_minor);
  bool clip_control = gl_major > 4 || (gl_major == 4 && gl_minor >= 5);
  GLint extension_count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extension_count);
  for (GLint i = 0; i < extension_count && !clip_control; ++i)
    clip_control = std::strcmp(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))),
                               "GL_ARB_clip_control") == 0;
  if (!clip_control) throw Error("GlRenderer: " + s.renderer + " has no glClipControl (GL 4.5 or ARB_clip_control)");
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);

  glGenRenderbuffers(1, &s.color);
  glBindRenderbuffer(GL_RENDERBUFFER, s.color);
  glRenderbufferStorage(GL_RENDERBUFFER, color == GlColorBuffer::rgba32f ? GL_RGBA32F : GL_SRGB8_ALPHA8, width, height);
  glGenRenderbuffers(1, &s.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, s.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glGenFramebuffers(1, &s.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("GlRenderer: the colour + DEPTH_COMPONENT32F framebuffer is incomplete on " + s.renderer);
  if (color == GlColorBuffer::srgb8) glEnable(GL_FRAMEBUFFER_SRGB);  // encode on write (and on clear)
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);  // DrawOptions::depth_compare's default
  glDepthMask(GL_TRUE);
  glFrontFace(GL_CCW);
  glDisable(GL_DITHER);
  glDisable(GL_MULTISAMPLE);
}

GlRenderer::~GlRenderer() {
  State& s = *state_;
  if (s.context != EGL_NO_CONTEXT) {
    s.release_scene();
    if (s.framebuffer) glDeleteFramebuffers(1, &s.framebuffer);
    if (s.color) glDeleteRenderbuffers(1, &s.color);
    if (s.depth) glDeleteRenderbuffers(1, &s.depth);
    eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(s.display, s.context);
  }
  if (s.display != EGL_NO_DISPLAY) eglTerminate(s.display);
}

const std::string& GlRenderer::renderer() const { return state_->renderer; }
const std::string& GlRenderer::version() const { return state_->version; }
bool GlRenderer::is_llvmpipe() const { return state_->renderer.find("llvmpipe") != std::string::npos; }

namespace {

GLuint upload_texture(const Texture& texture, const SamplerState& sampler) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  // Glass's own chain, level by level (level 0's row 0 is v = 0, as GL's), so both filter the
  // same texels; without a mip filter only level 0 exists, as texture2D reads it.
  const int levels = sampler.mip_filter == MipFilter::none ? 1 : texture.level_count();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int k = 0; k < levels; ++k) {
    const MipLevel& level = texture.level(k);
    glTexImage2D(GL_TEXTURE_2D, k, GL_RGBA32F, level.width, level.height, 0, GL_RGBA, GL_FLOAT, level.texels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gl_min_filter(sampler));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, sampler.mag_filter == Filter::linear ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(sampler.wrap_u));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(sampler.wrap_v));
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &sampler.border_color[0]);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, sampler.lod_bias);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, sampler.min_lod);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, sampler.max_lod);
  return name;
}

}  // namespace

void GlRenderer::load(const StandardScene& scene) { load(scene, state_->options.lod); }

void GlRenderer::load(const StandardScene& scene, GlLod lod) {
  State& s = *state_;
  if (scene.width != s.width || scene.height != s.height)
    throw Error("GlRenderer::load: scene " + scene.name + " is " + std::to_string(scene.width) + "x" +
                std::to_string(scene.height) + ", the renderer " + std::to_string(s.width) + "x" +
                std::to_string(s.height));
  if (scene.lights.points.size() != 1 || !scene.lights.directionals.empty())
    throw Error("GlRenderer::load: scene " + scene.name + " must have one point light and no directional ones");
  if (scene.material.specular_model != Specular::blinn_phong)
    throw Error("GlRenderer::load: scene " + scene.name + " must use Blinn-Phong specular");
  s.release_scene();

  std::string header = std::string("#version 330 core\n") + shading_define(scene.shading);
  if (lod == GlLod::exact) header += "#define EXACT_LOD\n";
  header += kCommon;
  const GLuint vs = compile(GL_VERTEX_SHADER, header + kVertex, scene.name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, header + kFragment, scene.name);
  s.program = glCreateProgram();
  glAttachShader(s.program, vs);
  glAttachShader(s.program, fs);
  glLinkProgram(s.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(s.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(s.program, sizeof log, nullptr, log);
    throw Error("GlRenderer: the program of scene " + scene.name + " does not link: " + log);
  }

  // The Mesh as Glass draws it: MeshVertex as it lies in memory (12 packed floats).
  glGenVertexArrays(1, &s.vao);
  glBindVertexArray(s.vao);
  glGenBuffers(1, &s.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(scene.mesh.vertices.size() * sizeof(MeshVertex)),
               scene.mesh.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &s.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(scene.mesh.indices.size() * sizeof(std::uint32_t)),
               scene.mesh.indices.data(), GL_STATIC_DRAW);
  const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(MeshVertex, position));
  attribute(1, 3, offsetof(MeshVertex, normal));
  attribute(2, 2, offsetof(MeshVertex, uv));
  attribute(3, 4, offsetof(MeshVertex, tangent));
  s.index_count = GLsizei(scene.mesh.indices.size());

  if (scene.base_color.width() > 0 && scene.shading != Shading::unlit && scene.shading != Shading::phong &&
      scene.shading != Shading::normal_mapped && scene.shading != Shading::pbr) {
    glActiveTexture(GL_TEXTURE0);
    s.base_color = upload_texture(scene.base_color, scene.sampler);
  }
  if (scene.shading == Shading::normal_mapped) {
    glActiveTexture(GL_TEXTURE1);
    s.normal_map = upload_texture(scene.normal_map, scene.sampler);
  }
  glActiveTexture(GL_TEXTURE0);

  glUseProgram(s.program);
  const auto location = [&](const char* name) { return glGetUniformLocation(s.program, name); };
  const mat4 vp = scene.shading == Shading::hello_texture ? scene.view_projection() * scene.model : scene.view_projection();
  const mat3 normals = normal_matrix(scene.model);
  const PointLight& light = scene.lights.points[0];
  glUniformMatrix4fv(location("u_model"), 1, GL_FALSE, &scene.model[0][0]);
  glUniformMatrix4fv(location("u_view_projection"), 1, GL_FALSE, &vp[0][0]);
  glUniformMatrix3fv(location("u_normals"), 1, GL_FALSE, &normals[0][0]);
  glUniform1f(location("u_mirror"), glm::determinant(mat3(scene.model)) < 0 ? -1.0f : 1.0f);
  glUniform3fv(location("u_eye"), 1, &scene.eye[0]);
  glUniform3fv(location("u_ambient"), 1, &scene.lights.ambient[0]);
  glUniform3fv(location("u_light_position"), 1, &light.position[0]);
  glUniform3fv(location("u_light_color"), 1, &light.color[0]);
  glUniform3f(location("u_light_attenuation"), light.constant, light.linear, light.quadratic);
  glUniform3fv(location("u_diffuse"), 1, &scene.material.diffuse[0]);
  glUniform3fv(location("u_specular"), 1, &scene.material.specular[0]);
  glUniform1f(location("u_shininess"), scene.material.shininess);
  if (scene.shading == Shading::pbr) {  // the base colour in u_diffuse
    glUniform3fv(location("u_diffuse"), 1, &scene.pbr.base_color[0]);
    glUniform1f(location("u_metallic"), scene.pbr.metallic);
    glUniform1f(location("u_roughness"), scene.pbr.roughness);
  }
  glUniform1i(location("u_base_color"), 0);
  glUniform1i(location("u_normal_map"), 1);
  if (s.base_color) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s.base_color);
  }
  if (s.normal_map) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, s.normal_map);
    glActiveTexture(GL_TEXTURE0);
  }

  if (scene.cull == Cull::none) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(scene.cull == Cull::back ? GL_BACK : GL_FRONT);
  }
  s.clear_color = scene.clear_color;
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw Error("GlRenderer::load: GL error " + std::to_string(error) + " uploading scene " + scene.name);
}

void GlRenderer::draw_frame() {
  State& s = *state_;
  glClearColor(s.clear_color.r, s.clear_color.g, s.clear_color.b, s.clear_color.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, s.index_count, GL_UNSIGNED_INT, nullptr);
}

void GlRenderer::finish() { glFinish(); }

double GlRenderer::time_ms_per_frame(int warmup, int frames) {
  for (int i = 0; i < warmup; ++i) draw_frame(), finish();
  std::vector<double> ms;
  for (int i = 0; i < std::max(frames, 1); ++i) {
    const auto start = std::chrono::steady_clock::now();
    draw_frame(), finish();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return median(ms);
}

Image GlRenderer::read_image() {
  const State& s = *state_;
  const std::size_t count = std::size_t(s.width) * std::size_t(s.height);
  std::vector<vec4> rows(count);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  if (s.options.color == GlColorBuffer::rgba32f) {
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_FLOAT, rows.data());
  } else {
    // The stored bytes, as they are: with GL_FRAMEBUFFER_SRGB off, reading converts nothing.
    glDisable(GL_FRAMEBUFFER_SRGB);
    std::vector<std::uint8_t> bytes(count * 4);
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    glEnable(GL_FRAMEBUFFER_SRGB);
    for (std::size_t i = 0; i < count; ++i)
      rows[i] = vec4(srgb_to_linear(float(bytes[i * 4]) / 255), srgb_to_linear(float(bytes[i * 4 + 1]) / 255),
                     srgb_to_linear(float(bytes[i * 4 + 2]) / 255), float(bytes[i * 4 + 3]) / 255);
  }
  Image image(s.width, s.height);
  for (int y = 0; y < s.height; ++y)  // GL's row 0 is the bottom one; Glass's the top one
    std::copy_n(rows.begin() + std::ptrdiff_t(s.height - 1 - y) * s.width, s.width,
                image.pixels.begin() + std::ptrdiff_t(y) * s.width);
  return image;
}

}  // namespace glass::bench
