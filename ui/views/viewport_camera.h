// OrbitCamera: the viewport's turntable camera (Y up), as in Blender and Maya. Pure maths on Qt's
// vector types so it can be unit tested without a GL context.
#pragma once

#include <QMatrix4x4>
#include <QVector3D>

namespace choros::ui {

enum class CameraPreset { kFront, kBack, kSide, kOtherSide, kTop };

class OrbitCamera {
 public:
  [[nodiscard]] QMatrix4x4 ViewMatrix() const;
  [[nodiscard]] QMatrix4x4 ProjectionMatrix(float aspect) const;
  [[nodiscard]] QVector3D EyePosition() const;
  [[nodiscard]] QVector3D target() const { return target_; }
  [[nodiscard]] float distance() const { return distance_; }
  [[nodiscard]] float yaw_deg() const { return yaw_deg_; }
  [[nodiscard]] float pitch_deg() const { return pitch_deg_; }
  [[nodiscard]] float vertical_fov_deg() const { return vertical_fov_deg_; }

  void SetTarget(const QVector3D& target) { target_ = target; }
  void SetDistance(float distance);
  void SetAngles(float yaw_deg, float pitch_deg);
  // Turntable orbit by a mouse delta in pixels.
  void Orbit(float dx_px, float dy_px);
  // Moves the target in the view plane so the point under the cursor follows the mouse.
  void Pan(float dx_px, float dy_px, float viewport_height_px);
  // Positive steps zoom in (one wheel notch = one step).
  void Zoom(float steps);
  // Centres `center` and backs off until a sphere of `radius` fits the view.
  void Frame(const QVector3D& center, float radius, float aspect);
  void ApplyPreset(CameraPreset preset);
  // Near/far planes scale with the scene so centimetre and metre rigs both render.
  void SetSceneScale(float scene_extent) { scene_extent_ = scene_extent; }

 private:
  QVector3D target_{0.0f, 1.0f, 0.0f};
  float distance_ = 5.0f;
  float yaw_deg_ = 30.0f;    // about +Y; 0 = looking from +Z (the front of a BVH rig)
  float pitch_deg_ = 15.0f;  // elevation above the ground plane
  float vertical_fov_deg_ = 35.0f;
  float scene_extent_ = 2.0f;
};

}  // namespace choros::ui
