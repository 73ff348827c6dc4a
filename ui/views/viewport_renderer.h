// ViewportRenderer: the OpenGL 3.3 core resources and draw calls of the 3D viewport (shaded
// spheres and capsules, lines, gradient background, fading ground grid, blob shadow). Knows nothing
// about clips; the Viewport widget turns poses into these primitives. Every call needs the widget's
// context current.
#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QString>
#include <QVector3D>
#include <QVector4D>
#include <memory>
#include <vector>

class QOpenGLExtraFunctions;

namespace choros::ui {

struct LineVertex {
  QVector3D position;
  QVector4D color;  // straight (not premultiplied) RGBA
};

struct ShadedSphere {
  QVector3D center;
  float radius = 1.0f;
  QVector3D color;  // linear-ish RGB in [0, 1]
};

struct ShadedCapsule {
  QVector3D from;
  QVector3D to;
  float radius = 1.0f;
  QVector3D color;
};

class ViewportRenderer {
 public:
  ViewportRenderer();
  ~ViewportRenderer();

  // Compiles shaders and uploads meshes. On failure returns false and explains why.
  bool Initialize(QString* error);
  [[nodiscard]] bool initialized() const { return initialized_; }

  void BeginFrame(int width_px, int height_px, const QMatrix4x4& view,
                  const QMatrix4x4& projection);
  void DrawBackground(const QColor& top, const QColor& bottom);
  // Ground grid in the y = height plane around `center` (snapped to the major spacing so the lines
  // do not swim when the camera follows the dancer), fading out at `fade_radius`.
  void DrawGrid(const QVector3D& center, float height, float minor_spacing, int minor_per_major,
                float fade_radius);
  void DrawShadow(const QVector3D& center, float radius, float opacity);
  // mode: GL_LINES or GL_LINE_STRIP. Vertices fade out beyond fade_radius from fade_center (<= 0:
  // no fade). Uploads the vertices on every call: for small, changing sets.
  void DrawLines(const std::vector<LineVertex>& vertices, unsigned mode,
                 const QVector3D& fade_center = {}, float fade_radius = 0.0f);
  // The root trajectory stays on the GPU: `revision` names its contents, so a caller uploads it
  // only when path_revision() differs (once per displayed clip, not once per frame: a 10-minute
  // take has 18,000 vertices).
  void SetPath(quint64 revision, const std::vector<LineVertex>& vertices);
  [[nodiscard]] quint64 path_revision() const { return path_revision_; }
  // The path as a line strip; the vertices after `split` have their alpha times `future_alpha`.
  void DrawPath(int split, float future_alpha);
  // GL_RENDERER, and whether it is a software rasteriser (coarser meshes are used there).
  [[nodiscard]] const QString& renderer_name() const { return renderer_name_; }
  [[nodiscard]] bool software() const { return software_; }
  void DrawSpheres(const std::vector<ShadedSphere>& spheres);
  void DrawCapsules(const std::vector<ShadedCapsule>& capsules);
  // Restores the state QPainter expects (called before the HUD is painted).
  void EndFrame();

 private:
  struct Mesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int index_count = 0;
  };
  struct LineMesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer buffer{QOpenGLBuffer::VertexBuffer};
    int count = 0;
  };
  struct GridKey {
    float snap_x = 0, snap_z = 0, height = 0, minor_spacing = 0;
    int minor_per_major = 0, half_lines = 0;
    bool operator==(const GridKey&) const = default;
  };
  void UploadMesh(Mesh& mesh, const std::vector<float>& interleaved,
                  const std::vector<unsigned>& indices);
  void DrawMesh(const Mesh& mesh, const QMatrix4x4& model, const QVector3D& color);
  static void UploadLines(LineMesh& mesh, const std::vector<LineVertex>& vertices);
  void DrawLineMesh(LineMesh& mesh, unsigned mode, const QVector3D& fade_center, float fade_radius,
                    int split, float future_alpha);
  static std::vector<LineVertex> GridVertices(float snap_x, float snap_z, float height,
                                              float minor_spacing, int minor_per_major,
                                              int half_lines, float half);

  bool initialized_ = false;
  QOpenGLExtraFunctions* gl_ = nullptr;
  QOpenGLShaderProgram shaded_;
  QOpenGLShaderProgram lines_;
  QOpenGLShaderProgram background_;
  QOpenGLShaderProgram shadow_;
  Mesh sphere_;
  Mesh cylinder_;
  LineMesh stream_lines_;  // DrawLines
  LineMesh grid_lines_;    // re-uploaded only when GridKey changes
  GridKey grid_key_;
  LineMesh path_lines_;
  quint64 path_revision_ = 0;  // 0: nothing uploaded
  QString renderer_name_;
  bool software_ = false;
  QOpenGLVertexArrayObject empty_vao_;  // for attribute-less full-screen passes
  QMatrix4x4 view_;
  QMatrix4x4 projection_;
};

}  // namespace choros::ui
