// The Viewport's character: its upload, pose, placement and drawing (the rest of the Viewport is
// in viewport.cpp).
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <algorithm>

#include "core/retarget/character_mesh.h"
#include "core/retarget/retarget.h"
#include "ui/data/character_dance.h"
#include "ui/data/loaded_character.h"
#include "ui/views/character_renderer.h"
#include "ui/views/viewport.h"
#include "ui/views/viewport_renderer.h"

namespace choros::ui {
namespace {

// The character's own bones: one colour, apart from the source's left/right colours.
const QVector3D kCharacterBoneColor(0.45f, 0.86f, 0.58f);

QVector3D Translation(const Eigen::Matrix4d& m) {
  return QVector3D(static_cast<float>(m(0, 3)), static_cast<float>(m(1, 3)),
                   static_cast<float>(m(2, 3)));
}

}  // namespace

void Viewport::SetShowCharacterSkeleton(bool show) {
  show_character_skeleton_ = show;
  update();
}

void Viewport::SetCharacterOverlaid(bool overlaid) {
  character_overlaid_ = overlaid;
  if (source_->character() != nullptr) FrameDancer();
  update();
}

void Viewport::OnCharacterChanged() {
  character_dirty_ = true;
  character_error_.clear();
  character_world_.clear();
  UpdateCharacterPose();
  if (source_->character() != nullptr) FrameDancer();
  update();
}

const Clip* Viewport::CharacterDanceClip() const {
  const CharacterDance& dance = source_->character_dance();
  const std::shared_ptr<const LoadedCharacter>& loaded = source_->character();
  if (loaded == nullptr || dance.clip == nullptr || clip_ == nullptr ||
      dance.retargeted_from != clip_ || dance.clip->frame_count() != clip_->frame_count()) {
    return nullptr;
  }
  return dance.clip.get();
}

void Viewport::OnCharacterDanceChanged() {
  character_world_.clear();
  character_origin_ = QVector3D();
  if (const Clip* dance = CharacterDanceClip()) {
    // The centre of the character's path: where its joints are on average, over up to 200 frames
    // (its root may stay on the floor while the hips travel).
    const Character& character = source_->character()->character;
    const int step = std::max(1, dance->frame_count() / 200);
    QVector3D sum;
    int count = 0;
    for (int f = 0; f < dance->frame_count(); f += step) {
      Result<std::vector<JointLocalTransform>> pose = CharacterLocalPose(character, *dance, f);
      if (!pose.ok()) continue;
      for (const Eigen::Matrix4d& world : CharacterWorldMatrices(character, *pose)) {
        sum += Translation(world);
        ++count;
      }
    }
    if (count > 0) character_origin_ = sum / static_cast<float>(count);
  }
  UpdateCharacterPose();
  update();
}

void Viewport::UpdateCharacterPose() {
  const std::shared_ptr<const LoadedCharacter>& loaded = source_->character();
  if (loaded == nullptr) {
    character_world_.clear();
    return;
  }
  if (const Clip* dance = CharacterDanceClip()) {
    const int frame = std::clamp(source_->current_frame(), 0, dance->frame_count() - 1);
    Result<std::vector<JointLocalTransform>> pose =
        CharacterLocalPose(loaded->character, *dance, frame);
    if (pose.ok()) {
      character_world_ = CharacterWorldMatrices(loaded->character, *pose);
      return;
    }
  }
  // No retargeted dance (yet): the character stands in its rest pose.
  character_world_ = CharacterRestMatrices(loaded->character);
}

QMatrix4x4 Viewport::CharacterModel() const {
  QMatrix4x4 model;
  const std::shared_ptr<const LoadedCharacter>& loaded = source_->character();
  if (loaded == nullptr || !pose_valid_) return model;
  // Beside the dancer: a body width (about 0.6 of the height, arms included) to its +X side.
  const float beside = character_overlaid_ ? 0.0f : extent_ * 0.6f;
  // As tall as the dancer's rest pose: a stylised character (the Knight's legs are a third of
  // its height) then reads at the dancer's size, and takes the steps its own legs take.
  const float scale = extent_ / std::max(loaded->rest_height, 1e-6f);
  if (CharacterDanceClip() != nullptr && !root_path_.empty()) {
    // Dancing: the centre of its path on the centre of the dancer's. Its steps are its own legs'
    // (shorter for the Knight), so its path is a scaled copy of the dancer's about that centre,
    // and the two stay near each other however far the dance travels.
    QVector3D centre;
    for (const QVector3D& p : root_path_) centre += p;
    centre /= static_cast<float>(root_path_.size());
    model.translate(centre.x() + beside, ground_height_, centre.z());
    model.scale(scale);
    model.translate(-character_origin_.x(), -loaded->rest_floor, -character_origin_.z());
    return model;
  }
  // At rest: beside wherever the dancer is.
  const Eigen::Vector3d rest_root = loaded->character.RestPosition(0);
  model.translate(static_cast<float>(pose_.positions(0, 0)) + beside, ground_height_,
                  static_cast<float>(pose_.positions(2, 0)));
  model.scale(scale);
  model.translate(static_cast<float>(-rest_root.x()), -loaded->rest_floor,
                  static_cast<float>(-rest_root.z()));
  return model;
}

QPointF Viewport::CharacterScreenCenter() const {
  const std::shared_ptr<const LoadedCharacter>& loaded = source_->character();
  if (loaded == nullptr) return QPointF(-1, -1);
  if (character_world_.empty()) return QPointF(-1, -1);
  const QVector3D root = Translation(character_world_[0]);
  const QVector3D middle(root.x(), loaded->rest_floor + loaded->rest_height / 2, root.z());
  return Project(CharacterModel().map(middle));
}

QString Viewport::CharacterHudLine() const {
  const std::shared_ptr<const LoadedCharacter>& loaded = source_->character();
  if (loaded == nullptr) return {};
  QString line = CharacterDanceClip() != nullptr ? tr("%1 · dancing").arg(loaded->name())
                                                 : tr("%1 · rest pose").arg(loaded->name());
  const QString& note = source_->character_dance().note;
  if (!note.isEmpty()) line += QStringLiteral(" · ") + note;
  if (!character_error_.isEmpty()) line += QStringLiteral(" · ") + character_error_;
  return line;
}

void Viewport::PaintCharacter() {
  character_drawn_ = false;
  const std::shared_ptr<const LoadedCharacter>& loaded = source_->character();
  if (loaded == nullptr) {
    if (character_renderer_ != nullptr && character_renderer_->uploaded())
      character_renderer_->Release();
    return;
  }
  if (character_dirty_ && character_renderer_ != nullptr) {
    character_dirty_ = false;
    character_renderer_->Release();
    if (!loaded->mesh.primitives.empty()) {
      QString error;
      if (!character_renderer_->Upload(loaded->mesh, loaded->images, &error))
        character_error_ = error;
    } else {
      character_error_ = loaded->mesh_note;
    }
  }
  if (character_world_.size() != loaded->character.joints.size()) return;
  const QMatrix4x4 model = CharacterModel();
  const QVector3D root = Translation(character_world_[0]);
  const QVector3D feet = model.map(QVector3D(root.x(), loaded->rest_floor, root.z()));
  if (!character_overlaid_) {
    renderer_->DrawShadow(QVector3D(feet.x(), ground_height_ + extent_ * 0.002f, feet.z()),
                          extent_ * 0.28f, 0.45f);
  }
  const bool mesh = character_renderer_ != nullptr && character_renderer_->uploaded();
  if (mesh) {
    QMatrix4x4 flip;
    flip.scale(1.0f, -1.0f, 1.0f);
    character_renderer_->Draw(camera_.ViewMatrix(), flip * camera_.ProjectionMatrix(Aspect()),
                              model, SkinningMatrices(loaded->character, character_world_));
    character_drawn_ = true;
  }
  // The character's skeleton: over the mesh (x-ray) when asked, and always without a mesh. IK
  // targets and control bones deform nothing and are left out.
  if (!show_character_skeleton_ && mesh) return;
  const float bone_radius = extent_ * (mesh ? 0.010f : 0.019f);
  std::vector<ShadedCapsule> bones;
  std::vector<ShadedSphere> joints;
  for (int j = 0; j < loaded->character.joint_count(); ++j) {
    const CharacterJoint& joint = loaded->character.joints[static_cast<size_t>(j)];
    if (!joint.deforming) continue;
    const QVector3D position = model.map(Translation(character_world_[static_cast<size_t>(j)]));
    joints.push_back({position, bone_radius * 1.4f, kCharacterBoneColor * 1.08f});
    if (joint.parent >= 0 &&
        loaded->character.joints[static_cast<size_t>(joint.parent)].deforming) {
      const QVector3D parent =
          model.map(Translation(character_world_[static_cast<size_t>(joint.parent)]));
      bones.push_back({parent, position, bone_radius, kCharacterBoneColor * 0.85f});
    }
  }
  if (mesh) context_->functions()->glDisable(GL_DEPTH_TEST);
  renderer_->DrawCapsules(bones);
  renderer_->DrawSpheres(joints);
  if (mesh) context_->functions()->glEnable(GL_DEPTH_TEST);
}

}  // namespace choros::ui
