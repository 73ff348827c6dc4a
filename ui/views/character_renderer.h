// CharacterRenderer: draws a skinned character in the viewport with linear blend skinning on the
// GPU (OpenGL 3.3 core: a vertex shader with a uniform array of joint matrices, the viewport's
// studio lighting, the base colour texture). Uploads a character once (Upload) and draws it per
// frame from the scene-space skinning matrices of its joints (core SkinningMatrices). Every call
// needs the viewport's context current; Release() before the context goes.
#pragma once

#include <Eigen/Core>
#include <QImage>
#include <QMatrix4x4>
#include <QString>
#include <memory>
#include <vector>

class QOpenGLExtraFunctions;
class QOpenGLShaderProgram;

namespace choros {
struct CharacterMeshData;
}  // namespace choros

namespace choros::ui {

class CharacterRenderer {
 public:
  CharacterRenderer();
  ~CharacterRenderer();

  // Uploads the mesh and its decoded images (null images draw untextured). The joint palette is
  // the set of joints the vertices use; more than the vertex shader's uniforms hold is an error
  // (false, `error` explains).
  bool Upload(const CharacterMeshData& mesh, const std::vector<QImage>& images, QString* error);
  [[nodiscard]] bool uploaded() const { return !primitives_.empty(); }
  // `skinning`: world x inverse bind of every character joint (scene space); `model` maps scene
  // space to the viewport's world (display scale and offset).
  void Draw(const QMatrix4x4& view, const QMatrix4x4& projection, const QMatrix4x4& model,
            const std::vector<Eigen::Matrix4f>& skinning);
  // Frees the GL objects (the context must be current).
  void Release();

 private:
  struct Primitive;
  QOpenGLExtraFunctions* gl_ = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> program_;
  std::vector<std::unique_ptr<Primitive>> primitives_;
  std::vector<unsigned> textures_;   // GL names, 0 for images that could not be decoded
  std::vector<int> palette_;         // palette slot -> character joint
  std::vector<float> palette_data_;  // per draw: 16 floats per slot
};

}  // namespace choros::ui
