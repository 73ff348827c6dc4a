#include "ui/views/character_renderer.h"

#include <QOpenGLBuffer>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <map>

#include "core/retarget/character_mesh.h"
#include "ui/views/studio_lighting.h"

namespace choros::ui {
namespace {

// %1: the palette size. Joint indices arrive as floats (exact below 2^24).
constexpr const char* kSkinnedVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;
layout(location = 3) in vec4 a_joints;
layout(location = 4) in vec4 a_weights;
uniform mat4 u_joints[%1];
uniform mat4 u_model_view;
uniform mat4 u_projection;
out vec3 v_normal;
out vec3 v_position;
out vec2 v_texcoord;
void main() {
  mat4 skin = a_weights.x * u_joints[int(a_joints.x)] + a_weights.y * u_joints[int(a_joints.y)] +
              a_weights.z * u_joints[int(a_joints.z)] + a_weights.w * u_joints[int(a_joints.w)];
  vec4 view_position = u_model_view * skin * vec4(a_position, 1.0);
  v_position = view_position.xyz;
  v_normal = mat3(u_model_view) * (mat3(skin) * a_normal);
  v_texcoord = a_texcoord;
  gl_Position = u_projection * view_position;
}
)";

// The stick figure's studio lighting (studio_lighting.h) on the material's base colour, a little
// softer in its highlights (a textured surface, not a glossy bone): head, lighting, main.
constexpr const char* kSkinnedFragmentHead = R"(#version 330 core
in vec3 v_normal;
in vec3 v_position;
in vec2 v_texcoord;
uniform vec4 u_base_color;
uniform bool u_textured;
uniform sampler2D u_texture;
out vec4 frag_color;
)";
constexpr const char* kSkinnedFragmentMain = R"(
void main() {
  vec3 base = u_base_color.rgb;
  if (u_textured) base *= texture(u_texture, v_texcoord).rgb;
  vec3 n = normalize(v_normal);
  vec3 v = normalize(-v_position);
  if (dot(n, v) < 0.0) n = -n;  // double-sided: light the inside of open meshes too
  frag_color = vec4(StudioLight(base, n, v, vec3(0.22, 0.18, 0.62), vec2(0.12, 0.20)), 1.0);
}
)";

constexpr int kFloatsPerVertex = 16;  // position 3, normal 3, texcoord 2, joints 4, weights 4

}  // namespace

struct CharacterRenderer::Primitive {
  QOpenGLVertexArrayObject vao;
  QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
  int index_count = 0;
  QVector4D base_color;
  int texture = -1;
};

CharacterRenderer::CharacterRenderer() = default;
CharacterRenderer::~CharacterRenderer() = default;

bool CharacterRenderer::Upload(const CharacterMeshData& mesh, const std::vector<QImage>& images,
                               QString* error) {
  Release();
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (context == nullptr) {
    if (error != nullptr) *error = QStringLiteral("no current OpenGL context");
    return false;
  }
  gl_ = context->extraFunctions();
  std::map<int, int> slot_of_joint;
  for (const CharacterPrimitive& primitive : mesh.primitives) {
    for (size_t v = 0; v < primitive.joints.size(); ++v) {
      for (int k = 0; k < 4; ++k) {
        if (primitive.weights[v][k] <= 0.0f) continue;
        const int joint = primitive.joints[v][static_cast<size_t>(k)];
        if (slot_of_joint.emplace(joint, static_cast<int>(palette_.size())).second) {
          palette_.push_back(joint);
        }
      }
    }
  }
  GLint max_components = 0;
  gl_->glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &max_components);
  const int palette_size = std::max<int>(1, static_cast<int>(palette_.size()));
  if (palette_size * 16 + 64 > max_components) {
    if (error != nullptr) {
      *error = QStringLiteral("the character's mesh uses %1 joints; this OpenGL holds %2")
                   .arg(palette_size)
                   .arg((max_components - 64) / 16);
    }
    palette_.clear();
    return false;
  }
  program_ = std::make_unique<QOpenGLShaderProgram>();
  const QString vertex = QString::fromLatin1(kSkinnedVertex).arg(palette_size);
  if (!program_->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) ||
      !program_->addShaderFromSourceCode(
          QOpenGLShader::Fragment,
          QByteArray(kSkinnedFragmentHead) + kStudioLightingGlsl + kSkinnedFragmentMain) ||
      !program_->link()) {
    if (error != nullptr) {
      *error = QStringLiteral("the skinned shader does not compile: %1").arg(program_->log());
    }
    Release();
    return false;
  }
  for (const QImage& image : images) {
    GLuint name = 0;
    if (!image.isNull()) {
      const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
      gl_->glGenTextures(1, &name);
      gl_->glBindTexture(GL_TEXTURE_2D, name);
      gl_->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      // Row 0 of the image is glTF's v = 0, which is GL's first row: no flip.
      gl_->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.width(), rgba.height(), 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, rgba.constBits());
      gl_->glGenerateMipmap(GL_TEXTURE_2D);
      gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      gl_->glBindTexture(GL_TEXTURE_2D, 0);
    }
    textures_.push_back(name);
  }
  std::vector<float> interleaved;
  for (const CharacterPrimitive& primitive : mesh.primitives) {
    auto out = std::make_unique<Primitive>();
    interleaved.clear();
    interleaved.reserve(primitive.positions.size() * kFloatsPerVertex);
    const bool has_uv = primitive.texcoords.size() == primitive.positions.size();
    for (size_t v = 0; v < primitive.positions.size(); ++v) {
      const Eigen::Vector3f& p = primitive.positions[v];
      const Eigen::Vector3f& n = primitive.normals[v];
      const Eigen::Vector2f uv = has_uv ? primitive.texcoords[v] : Eigen::Vector2f::Zero();
      interleaved.insert(interleaved.end(),
                         {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), uv.x(), uv.y()});
      for (int k = 0; k < 4; ++k) {
        const bool used = primitive.weights[v][k] > 0.0f;
        interleaved.push_back(
            used ? static_cast<float>(slot_of_joint.at(primitive.joints[v][static_cast<size_t>(k)]))
                 : 0.0f);
      }
      for (int k = 0; k < 4; ++k) interleaved.push_back(primitive.weights[v][k]);
    }
    out->vao.create();
    out->vao.bind();
    out->vertices.create();
    out->vertices.bind();
    out->vertices.allocate(interleaved.data(),
                           static_cast<int>(interleaved.size() * sizeof(float)));
    out->indices.create();
    out->indices.bind();
    out->indices.allocate(primitive.indices.data(),
                          static_cast<int>(primitive.indices.size() * sizeof(std::uint32_t)));
    const int stride = kFloatsPerVertex * static_cast<int>(sizeof(float));
    const int sizes[] = {3, 3, 2, 4, 4};
    int offset = 0;
    for (GLuint attribute = 0; attribute < 5; ++attribute) {
      gl_->glEnableVertexAttribArray(attribute);
      gl_->glVertexAttribPointer(
          attribute, sizes[attribute], GL_FLOAT, GL_FALSE, stride,
          reinterpret_cast<void*>(static_cast<quintptr>(offset * sizeof(float))));
      offset += sizes[attribute];
    }
    out->vao.release();
    out->index_count = static_cast<int>(primitive.indices.size());
    out->base_color = QVector4D(primitive.base_color.x(), primitive.base_color.y(),
                                primitive.base_color.z(), primitive.base_color.w());
    const bool textured = primitive.texture >= 0 &&
                          primitive.texture < static_cast<int>(textures_.size()) &&
                          textures_[static_cast<size_t>(primitive.texture)] != 0 && has_uv;
    out->texture = textured ? primitive.texture : -1;
    primitives_.push_back(std::move(out));
  }
  return true;
}

void CharacterRenderer::Draw(const QMatrix4x4& view, const QMatrix4x4& projection,
                             const QMatrix4x4& model,
                             const std::vector<Eigen::Matrix4f>& skinning) {
  if (!uploaded() || program_ == nullptr) return;
  palette_data_.assign(std::max<size_t>(1, palette_.size()) * 16, 0.0f);
  for (size_t slot = 0; slot < palette_.size(); ++slot) {
    const size_t joint = static_cast<size_t>(palette_[slot]);
    if (joint >= skinning.size()) continue;
    std::copy(skinning[joint].data(), skinning[joint].data() + 16,
              palette_data_.begin() + static_cast<std::ptrdiff_t>(slot * 16));
  }
  program_->bind();
  const QMatrix4x4 model_view = view * model;
  program_->setUniformValue("u_model_view", model_view);
  program_->setUniformValue("u_projection", projection);
  program_->setUniformValue("u_texture", 0);
  const int joints = program_->uniformLocation("u_joints");
  gl_->glUniformMatrix4fv(joints, static_cast<GLsizei>(palette_data_.size() / 16), GL_FALSE,
                          palette_data_.data());
  gl_->glActiveTexture(GL_TEXTURE0);
  for (const std::unique_ptr<Primitive>& primitive : primitives_) {
    program_->setUniformValue("u_base_color", primitive->base_color);
    program_->setUniformValue("u_textured", primitive->texture >= 0);
    gl_->glBindTexture(GL_TEXTURE_2D, primitive->texture >= 0
                                          ? textures_[static_cast<size_t>(primitive->texture)]
                                          : 0);
    primitive->vao.bind();
    gl_->glDrawElements(GL_TRIANGLES, primitive->index_count, GL_UNSIGNED_INT, nullptr);
    primitive->vao.release();
  }
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
  program_->release();
}

void CharacterRenderer::Release() {
  primitives_.clear();  // the VAOs and buffers destroy themselves with the context current
  if (gl_ != nullptr) {
    for (unsigned name : textures_) {
      if (name != 0) gl_->glDeleteTextures(1, &name);
    }
  }
  textures_.clear();
  palette_.clear();
  program_.reset();
}

}  // namespace choros::ui
