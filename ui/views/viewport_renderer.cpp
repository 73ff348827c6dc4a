#include "ui/views/viewport_renderer.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QtMath>
#include <algorithm>
#include <cmath>
#include <string>

#include "ui/views/studio_lighting.h"
#include "ui/views/viewport.h"

namespace choros::ui {
namespace {

constexpr const char* kShadedVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model_view;
uniform mat3 u_normal;  // inverse transpose of u_model_view's 3x3 part, computed once per draw
uniform mat4 u_projection;
out vec3 v_normal;
out vec3 v_position;
void main() {
  vec4 view_position = u_model_view * vec4(a_position, 1.0);
  v_position = view_position.xyz;
  v_normal = u_normal * a_normal;
  gl_Position = u_projection * view_position;
}
)";

// The studio lighting (studio_lighting.h) on the bone colour; the shader is kShadedFragmentHead,
// the lighting function, then kShadedFragmentMain.
constexpr const char* kShadedFragmentHead = R"(#version 330 core
in vec3 v_normal;
in vec3 v_position;
uniform vec3 u_color;
out vec4 frag_color;
)";
constexpr const char* kShadedFragmentMain = R"(
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(-v_position);
  frag_color = vec4(StudioLight(u_color, n, v, vec3(0.18, 0.17, 0.70), vec2(0.30, 0.30)), 1.0);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_split;          // vertices after it (when >= 0) are the future part of a path
uniform float u_future_alpha;  // their alpha factor
out vec4 v_color;
out vec3 v_world;
void main() {
  v_world = a_position;
  v_color = a_color;
  if (u_split >= 0 && gl_VertexID > u_split) v_color.a *= u_future_alpha;
  gl_Position = u_projection * u_view * vec4(a_position, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec4 v_color;
in vec3 v_world;
uniform vec3 u_fade_center;
uniform float u_fade_radius;
out vec4 frag_color;
void main() {
  float alpha = v_color.a;
  if (u_fade_radius > 0.0) {
    float d = length(v_world.xz - u_fade_center.xz);
    alpha *= 1.0 - smoothstep(0.35 * u_fade_radius, u_fade_radius, d);
  }
  frag_color = vec4(v_color.rgb, alpha);
}
)";

constexpr const char* kBackgroundVertex = R"(#version 330 core
out float v_height;
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_height = corner.y * 0.5;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.9999, 1.0);
}
)";

constexpr const char* kBackgroundFragment = R"(#version 330 core
in float v_height;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag_color;
void main() {
  frag_color = vec4(mix(u_bottom, u_top, smoothstep(0.0, 1.0, v_height)), 1.0);
}
)";

// A soft dark disc on the ground: grounds the dancer without a shadow map.
constexpr const char* kShadowVertex = R"(#version 330 core
uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec3 u_center;
uniform float u_radius;
out vec2 v_local;
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_local = corner;
  vec3 world = u_center + vec3(corner.x * u_radius, 0.0, corner.y * u_radius);
  gl_Position = u_projection * u_view * vec4(world, 1.0);
}
)";

constexpr const char* kShadowFragment = R"(#version 330 core
in vec2 v_local;
uniform float u_opacity;
out vec4 frag_color;
void main() {
  float r = length(v_local);
  frag_color = vec4(0.0, 0.0, 0.0, u_opacity * (1.0 - smoothstep(0.0, 1.0, r)));
}
)";

bool Build(QOpenGLShaderProgram& program, const char* vertex, const char* fragment,
           const char* name, QString* error) {
  if (!program.addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) ||
      !program.addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) || !program.link()) {
    if (error != nullptr) {
      *error = QStringLiteral("the %1 shader does not compile: %2").arg(name, program.log());
    }
    return false;
  }
  return true;
}

void AppendVertex(std::vector<float>& out, const QVector3D& p, const QVector3D& n) {
  out.insert(out.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

// Unit sphere at the origin, `rings` x `segments` quads.
void SphereMesh(int rings, int segments, std::vector<float>& vertices,
                std::vector<unsigned>& indices) {
  const int kRings = rings;
  const int kSegments = segments;
  for (int r = 0; r <= kRings; ++r) {
    const float phi = static_cast<float>(M_PI) * static_cast<float>(r) / kRings;
    for (int s = 0; s <= kSegments; ++s) {
      const float theta = 2.0f * static_cast<float>(M_PI) * static_cast<float>(s) / kSegments;
      const QVector3D p(std::sin(phi) * std::cos(theta), std::cos(phi),
                        std::sin(phi) * std::sin(theta));
      AppendVertex(vertices, p, p);
    }
  }
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      const unsigned a = static_cast<unsigned>(r * (kSegments + 1) + s);
      const unsigned b = a + kSegments + 1;
      indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
}

// Open unit cylinder from y = 0 to y = 1, radius 1 (the spheres cap it into a capsule).
void CylinderMesh(int segments, std::vector<float>& vertices, std::vector<unsigned>& indices) {
  const int kSegments = segments;
  for (int s = 0; s <= kSegments; ++s) {
    const float theta = 2.0f * static_cast<float>(M_PI) * static_cast<float>(s) / kSegments;
    const QVector3D n(std::cos(theta), 0.0f, std::sin(theta));
    AppendVertex(vertices, n, n);
    AppendVertex(vertices, n + QVector3D(0.0f, 1.0f, 0.0f), n);
  }
  for (int s = 0; s < kSegments; ++s) {
    const unsigned a = static_cast<unsigned>(2 * s);
    indices.insert(indices.end(), {a, a + 1, a + 2, a + 2, a + 1, a + 3});
  }
}

QVector3D Rgb(const QColor& c) {
  return QVector3D(static_cast<float>(c.redF()), static_cast<float>(c.greenF()),
                   static_cast<float>(c.blueF()));
}

}  // namespace

ViewportRenderer::ViewportRenderer() = default;
ViewportRenderer::~ViewportRenderer() = default;

bool ViewportRenderer::Initialize(QString* error) {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (context == nullptr) {
    if (error != nullptr) *error = QStringLiteral("no current OpenGL context");
    return false;
  }
  const QSurfaceFormat format = context->format();
  if (context->isOpenGLES() || format.majorVersion() < 3 ||
      (format.majorVersion() == 3 && format.minorVersion() < 3)) {
    if (error != nullptr) {
      *error = QStringLiteral("OpenGL 3.3 is required, this context is %1.%2")
                   .arg(format.majorVersion())
                   .arg(format.minorVersion());
    }
    return false;
  }
  gl_ = context->extraFunctions();
  const auto* renderer = gl_->glGetString(GL_RENDERER);
  renderer_name_ = renderer != nullptr
                       ? QString::fromLatin1(reinterpret_cast<const char*>(renderer))
                       : QString();
  software_ = IsSoftwareRenderer(renderer_name_);
  static const std::string shaded_fragment =
      std::string(kShadedFragmentHead) + kStudioLightingGlsl + kShadedFragmentMain;
  if (!Build(shaded_, kShadedVertex, shaded_fragment.c_str(), "shaded", error) ||
      !Build(lines_, kLineVertex, kLineFragment, "line", error) ||
      !Build(background_, kBackgroundVertex, kBackgroundFragment, "background", error) ||
      !Build(shadow_, kShadowVertex, kShadowFragment, "shadow", error)) {
    return false;
  }
  std::vector<float> vertices;
  std::vector<unsigned> indices;
  // A software rasteriser transforms every vertex on the CPU: coarser meshes there (the shading is
  // per pixel, so the silhouettes are all that changes).
  SphereMesh(software_ ? 8 : 14, software_ ? 12 : 24, vertices, indices);
  UploadMesh(sphere_, vertices, indices);
  vertices.clear();
  indices.clear();
  CylinderMesh(software_ ? 10 : 20, vertices, indices);
  UploadMesh(cylinder_, vertices, indices);

  for (LineMesh* mesh : {&stream_lines_, &grid_lines_, &path_lines_}) {
    mesh->vao.create();
    mesh->vao.bind();
    mesh->buffer.create();
    mesh->buffer.setUsagePattern(mesh == &stream_lines_ ? QOpenGLBuffer::StreamDraw
                                                        : QOpenGLBuffer::StaticDraw);
    mesh->buffer.bind();
    gl_->glEnableVertexAttribArray(0);
    gl_->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    gl_->glEnableVertexAttribArray(1);
    gl_->glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                               reinterpret_cast<void*>(sizeof(QVector3D)));
    mesh->vao.release();
  }
  empty_vao_.create();
  initialized_ = true;
  return true;
}

void ViewportRenderer::UploadMesh(Mesh& mesh, const std::vector<float>& interleaved,
                                  const std::vector<unsigned>& indices) {
  mesh.vao.create();
  mesh.vao.bind();
  mesh.vertices.create();
  mesh.vertices.bind();
  mesh.vertices.allocate(interleaved.data(), static_cast<int>(interleaved.size() * sizeof(float)));
  mesh.indices.create();
  mesh.indices.bind();
  mesh.indices.allocate(indices.data(), static_cast<int>(indices.size() * sizeof(unsigned)));
  gl_->glEnableVertexAttribArray(0);
  gl_->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl_->glEnableVertexAttribArray(1);
  gl_->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                             reinterpret_cast<void*>(3 * sizeof(float)));
  mesh.vao.release();
  mesh.index_count = static_cast<int>(indices.size());
}

void ViewportRenderer::BeginFrame(int width_px, int height_px, const QMatrix4x4& view,
                                  const QMatrix4x4& projection) {
  view_ = view;
  projection_ = projection;
  gl_->glViewport(0, 0, width_px, height_px);
  gl_->glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  gl_->glClearDepthf(1.0f);
  gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_->glEnable(GL_DEPTH_TEST);
  gl_->glDepthFunc(GL_LEQUAL);
  gl_->glDepthMask(GL_TRUE);
  gl_->glDisable(GL_CULL_FACE);
  gl_->glEnable(GL_BLEND);
  // Colour blends as usual; alpha stays 1 so the read-back frame is opaque.
  gl_->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

void ViewportRenderer::DrawBackground(const QColor& top, const QColor& bottom) {
  gl_->glDepthMask(GL_FALSE);
  background_.bind();
  background_.setUniformValue("u_top", Rgb(top));
  background_.setUniformValue("u_bottom", Rgb(bottom));
  empty_vao_.bind();
  gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
  empty_vao_.release();
  background_.release();
  gl_->glDepthMask(GL_TRUE);
}

void ViewportRenderer::DrawGrid(const QVector3D& center, float height, float minor_spacing,
                                int minor_per_major, float fade_radius) {
  const float major = minor_spacing * static_cast<float>(minor_per_major);
  const float snap_x = std::round(center.x() / major) * major;
  const float snap_z = std::round(center.z() / major) * major;
  const int half_lines = static_cast<int>(std::ceil(fade_radius / minor_spacing));
  const float half = static_cast<float>(half_lines) * minor_spacing;
  const GridKey key{snap_x, snap_z, height, minor_spacing, minor_per_major, half_lines};
  if (!(key == grid_key_) || grid_lines_.count == 0) {
    grid_key_ = key;
    UploadLines(grid_lines_, GridVertices(snap_x, snap_z, height, minor_spacing, minor_per_major,
                                          half_lines, half));
  }
  gl_->glDepthMask(GL_FALSE);
  DrawLineMesh(grid_lines_, GL_LINES, center, fade_radius, -1, 1.0f);
  gl_->glDepthMask(GL_TRUE);
}

std::vector<LineVertex> ViewportRenderer::GridVertices(float snap_x, float snap_z, float height,
                                                       float minor_spacing, int minor_per_major,
                                                       int half_lines, float half) {
  std::vector<LineVertex> vertices;
  vertices.reserve(static_cast<size_t>(8 * half_lines + 8));
  const QVector4D minor_color(0.50f, 0.50f, 0.52f, 0.16f);
  const QVector4D major_color(0.60f, 0.60f, 0.62f, 0.34f);
  for (int i = -half_lines; i <= half_lines; ++i) {
    const float offset = static_cast<float>(i) * minor_spacing;
    const bool is_major = i % minor_per_major == 0;
    const float x = snap_x + offset;
    const float z = snap_z + offset;
    // World axes are drawn in colour below; skip their grid line.
    const bool x_axis = std::abs(z) < minor_spacing * 0.01f;
    const bool z_axis = std::abs(x) < minor_spacing * 0.01f;
    const QVector4D color = is_major ? major_color : minor_color;
    if (!z_axis) {
      vertices.push_back({QVector3D(x, height, snap_z - half), color});
      vertices.push_back({QVector3D(x, height, snap_z + half), color});
    }
    if (!x_axis) {
      vertices.push_back({QVector3D(snap_x - half, height, z), color});
      vertices.push_back({QVector3D(snap_x + half, height, z), color});
    }
  }
  const QVector4D red(0.85f, 0.30f, 0.30f, 0.65f);
  const QVector4D blue(0.30f, 0.50f, 0.90f, 0.65f);
  vertices.push_back({QVector3D(snap_x - half, height, 0.0f), red});
  vertices.push_back({QVector3D(snap_x + half, height, 0.0f), red});
  vertices.push_back({QVector3D(0.0f, height, snap_z - half), blue});
  vertices.push_back({QVector3D(0.0f, height, snap_z + half), blue});
  return vertices;
}

void ViewportRenderer::DrawShadow(const QVector3D& center, float radius, float opacity) {
  gl_->glDepthMask(GL_FALSE);
  shadow_.bind();
  shadow_.setUniformValue("u_view", view_);
  shadow_.setUniformValue("u_projection", projection_);
  shadow_.setUniformValue("u_center", center);
  shadow_.setUniformValue("u_radius", radius);
  shadow_.setUniformValue("u_opacity", opacity);
  empty_vao_.bind();
  // Two triangles covering the quad [-1, 1]^2 (the vertex shader maps ids 0..2 to one triangle
  // that covers [-1, 3]^2, so one triangle is enough and the corner past 1 is transparent).
  gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
  empty_vao_.release();
  shadow_.release();
  gl_->glDepthMask(GL_TRUE);
}

void ViewportRenderer::UploadLines(LineMesh& mesh, const std::vector<LineVertex>& vertices) {
  mesh.buffer.bind();
  mesh.buffer.allocate(vertices.data(), static_cast<int>(vertices.size() * sizeof(LineVertex)));
  mesh.buffer.release();
  mesh.count = static_cast<int>(vertices.size());
}

void ViewportRenderer::DrawLineMesh(LineMesh& mesh, unsigned mode, const QVector3D& fade_center,
                                    float fade_radius, int split, float future_alpha) {
  if (mesh.count == 0) return;
  lines_.bind();
  lines_.setUniformValue("u_view", view_);
  lines_.setUniformValue("u_projection", projection_);
  lines_.setUniformValue("u_fade_center", fade_center);
  lines_.setUniformValue("u_fade_radius", fade_radius);
  lines_.setUniformValue("u_split", split);
  lines_.setUniformValue("u_future_alpha", future_alpha);
  mesh.vao.bind();
  gl_->glDrawArrays(mode, 0, mesh.count);
  mesh.vao.release();
  lines_.release();
}

void ViewportRenderer::DrawLines(const std::vector<LineVertex>& vertices, unsigned mode,
                                 const QVector3D& fade_center, float fade_radius) {
  if (vertices.empty()) return;
  UploadLines(stream_lines_, vertices);
  DrawLineMesh(stream_lines_, mode, fade_center, fade_radius, -1, 1.0f);
}

void ViewportRenderer::SetPath(quint64 revision, const std::vector<LineVertex>& vertices) {
  UploadLines(path_lines_, vertices);
  path_revision_ = revision;
}

void ViewportRenderer::DrawPath(int split, float future_alpha) {
  DrawLineMesh(path_lines_, GL_LINE_STRIP, QVector3D(), 0.0f, std::max(split, 0), future_alpha);
}

void ViewportRenderer::DrawMesh(const Mesh& mesh, const QMatrix4x4& model, const QVector3D& color) {
  const QMatrix4x4 model_view = view_ * model;
  shaded_.setUniformValue("u_model_view", model_view);
  shaded_.setUniformValue("u_normal", model_view.normalMatrix());
  shaded_.setUniformValue("u_color", color);
  gl_->glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
}

void ViewportRenderer::DrawSpheres(const std::vector<ShadedSphere>& spheres) {
  if (spheres.empty()) return;
  shaded_.bind();
  shaded_.setUniformValue("u_projection", projection_);
  sphere_.vao.bind();
  for (const ShadedSphere& sphere : spheres) {
    QMatrix4x4 model;
    model.translate(sphere.center);
    model.scale(sphere.radius);
    DrawMesh(sphere_, model, sphere.color);
  }
  sphere_.vao.release();
  shaded_.release();
}

void ViewportRenderer::DrawCapsules(const std::vector<ShadedCapsule>& capsules) {
  if (capsules.empty()) return;
  shaded_.bind();
  shaded_.setUniformValue("u_projection", projection_);
  cylinder_.vao.bind();
  for (const ShadedCapsule& capsule : capsules) {
    const QVector3D axis = capsule.to - capsule.from;
    const float length = axis.length();
    if (length <= 1e-6f) continue;
    QMatrix4x4 model;
    model.translate(capsule.from);
    model.rotate(QQuaternion::rotationTo(QVector3D(0.0f, 1.0f, 0.0f), axis / length));
    model.scale(capsule.radius, length, capsule.radius);
    DrawMesh(cylinder_, model, capsule.color);
  }
  cylinder_.vao.release();
  sphere_.vao.bind();
  for (const ShadedCapsule& capsule : capsules) {
    for (const QVector3D& end : {capsule.from, capsule.to}) {
      QMatrix4x4 model;
      model.translate(end);
      model.scale(capsule.radius);
      DrawMesh(sphere_, model, capsule.color);
    }
  }
  sphere_.vao.release();
  shaded_.release();
}

void ViewportRenderer::EndFrame() {
  gl_->glDisable(GL_DEPTH_TEST);
  gl_->glDepthMask(GL_TRUE);
  gl_->glBindVertexArray(0);
}

}  // namespace choros::ui
