#include "render/canvas.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>

namespace pendular::render {
namespace {

// GLSL 1.20 (any OpenGL 2.1 context) with generic attributes; location 0 is the position.
constexpr const char* sphere_vertex_shader = R"(#version 120
attribute vec3 center;
attribute float radius;
attribute vec3 colour;
attribute vec2 corner;
uniform mat4 view;
uniform mat4 projection;
uniform float perspective;
varying vec3 v_point;
varying vec3 v_center;
varying float v_radius;
varying vec3 v_colour;
void main() {
  vec4 c = view * vec4(center, 1.0);
  // The quad sits at the center's depth; under perspective the silhouette is wider than the radius.
  float d2 = dot(c.xyz, c.xyz);
  float s = perspective > 0.5 ? 1.15 * radius * sqrt(d2 / max(d2 - radius * radius, 1e-30)) : 1.02 * radius;
  v_point = c.xyz + vec3(corner * s, 0.0);
  v_center = c.xyz;
  v_radius = radius;
  v_colour = colour;
  gl_Position = projection * vec4(v_point, 1.0);
}
)";

constexpr const char* sphere_fragment_shader = R"(#version 120
uniform mat4 projection;
uniform float perspective;
varying vec3 v_point;
varying vec3 v_center;
varying float v_radius;
varying vec3 v_colour;
void main() {
  vec3 origin = perspective > 0.5 ? vec3(0.0) : vec3(v_point.xy, v_center.z + 2.0 * v_radius);
  vec3 direction = perspective > 0.5 ? normalize(v_point) : vec3(0.0, 0.0, -1.0);
  vec3 oc = origin - v_center;
  float b = dot(direction, oc);
  float disc = b * b - (dot(oc, oc) - v_radius * v_radius);
  if (disc < 0.0) discard;
  vec3 hit = origin + (-b - sqrt(disc)) * direction;
  vec3 n = (hit - v_center) / v_radius;
  vec3 light = normalize(vec3(0.35, 0.45, 0.82));
  vec3 halfway = normalize(light + vec3(0.0, 0.0, 1.0));
  float diffuse = max(dot(n, light), 0.0);
  float highlight = pow(max(dot(n, halfway), 0.0), 40.0);
  gl_FragColor = vec4(min(v_colour * (0.3 + 0.7 * diffuse) + vec3(0.2 * highlight), vec3(1.0)), 1.0);
  vec4 clip = projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
}
)";

constexpr const char* flat_vertex_shader = R"(#version 120
attribute vec2 position;
attribute vec3 colour;
uniform vec2 size;
varying vec3 v_colour;
void main() {
  v_colour = colour;
  gl_Position = vec4(2.0 * position.x / size.x - 1.0, 1.0 - 2.0 * position.y / size.y, 0.0, 1.0);
}
)";

constexpr const char* flat_fragment_shader = R"(#version 120
varying vec3 v_colour;
void main() { gl_FragColor = vec4(v_colour, 1.0); }
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw ImageError(std::string("render: a shader did not compile: ") + log);
  }
  return shader;
}

GLuint link(const char* vertex, const char* fragment, const std::vector<const char*>& attributes) {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, vertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment));
  for (std::size_t a = 0; a < attributes.size(); ++a)
    glBindAttribLocation(program, static_cast<GLuint>(a), attributes[a]);
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw ImageError(std::string("render: a shader program did not link: ") + log);
  }
  return program;
}

}  // namespace

struct Canvas::Programs {
  GLuint sphere = 0, flat = 0;
};

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw ImageError("render: canvas size must be 1..16384 pixels a side");
  buffer_.assign(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context) throw ImageError("render: OSMesa could not create an off-screen OpenGL context");
  context_ = context;
  if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    throw ImageError("render: OSMesa could not bind the off-screen buffer");
  }
  programs_ = std::make_unique<Programs>();
  programs_->sphere = link(sphere_vertex_shader, sphere_fragment_shader, {"center", "radius", "colour", "corner"});
  programs_->flat = link(flat_vertex_shader, flat_fragment_shader, {"position", "colour"});
  glViewport(0, 0, width, height);
}

Canvas::~Canvas() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

std::string Canvas::renderer_name() const { return reinterpret_cast<const char*>(glGetString(GL_RENDERER)); }

void Canvas::clear(const Rgb& colour) {
  glClearColor(colour.x(), colour.y(), colour.z(), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Canvas::spheres(const std::vector<Eigen::Vector3f>& centers, const std::vector<float>& radii,
                     const std::vector<Rgb>& colours, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                     bool perspective) {
  if (centers.empty()) return;
  // Two triangles a sphere, each vertex carrying the sphere's data and its quad corner.
  constexpr float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
  const std::size_t vertices = 6 * centers.size();
  std::vector<float> center(3 * vertices), radius(vertices), colour(3 * vertices), corner(2 * vertices);
  for (std::size_t s = 0; s < centers.size(); ++s)
    for (std::size_t k = 0; k < 6; ++k) {
      const std::size_t v = 6 * s + k;
      for (int a = 0; a < 3; ++a) {
        center[3 * v + static_cast<std::size_t>(a)] = centers[s][a];
        colour[3 * v + static_cast<std::size_t>(a)] = colours[s][a];
      }
      radius[v] = radii[s];
      corner[2 * v] = corners[k][0];
      corner[2 * v + 1] = corners[k][1];
    }
  const GLuint program = programs_->sphere;
  glUseProgram(program);
  glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, view.data());  // Eigen is column-major
  glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE, projection.data());
  glUniform1f(glGetUniformLocation(program, "perspective"), perspective ? 1.0f : 0.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, center.data());
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 0, radius.data());
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, colour.data());
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, 0, corner.data());
  for (GLuint a = 0; a < 4; ++a) glEnableVertexAttribArray(a);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices));
  for (GLuint a = 0; a < 4; ++a) glDisableVertexAttribArray(a);
  glDisable(GL_DEPTH_TEST);
}

void Canvas::pixel_triangles(const std::vector<Eigen::Vector2f>& vertices, const std::vector<Rgb>& colours) {
  if (vertices.empty()) return;
  const GLuint program = programs_->flat;
  glUseProgram(program);
  glUniform2f(glGetUniformLocation(program, "size"), static_cast<float>(width_), static_cast<float>(height_));
  glDisable(GL_DEPTH_TEST);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector2f), vertices.data());
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Rgb), colours.data());
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  glDisableVertexAttribArray(0);
  glDisableVertexAttribArray(1);
}

Image Canvas::read() const {
  glFinish();
  Image image(width_, height_);
  // OSMesa's buffer holds the bottom row first.
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t from = 4 * (static_cast<std::size_t>(height_ - 1 - y) * static_cast<std::size_t>(width_) +
                                    static_cast<std::size_t>(x));
      const std::size_t to =
          3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
      for (int c = 0; c < 3; ++c)
        image.rgb[to + static_cast<std::size_t>(c)] = buffer_[from + static_cast<std::size_t>(c)];
    }
  return image;
}

Image downsample(const Image& image, int factor) {
  if (factor <= 1) return image;
  Image out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx)
            sum += image.rgb[3 * (static_cast<std::size_t>(y * factor + dy) * static_cast<std::size_t>(image.width) +
                                  static_cast<std::size_t>(x * factor + dx)) +
                             static_cast<std::size_t>(c)];
        out.rgb[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)) +
                static_cast<std::size_t>(c)] = static_cast<std::uint8_t>((sum + n / 2) / n);
      }
  return out;
}

}  // namespace pendular::render
