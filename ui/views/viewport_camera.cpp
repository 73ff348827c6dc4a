#include "ui/views/viewport_camera.h"

#include <QtMath>
#include <algorithm>
#include <cmath>

namespace choros::ui {

QVector3D OrbitCamera::EyePosition() const {
  const float yaw = qDegreesToRadians(yaw_deg_);
  const float pitch = qDegreesToRadians(pitch_deg_);
  const QVector3D offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                         std::cos(pitch) * std::cos(yaw));
  return target_ + distance_ * offset;
}

QMatrix4x4 OrbitCamera::ViewMatrix() const {
  QMatrix4x4 view;
  // Straight up or down the up vector degenerates; the pitch clamp keeps us off the pole, and the
  // top preset uses a tiny offset so lookAt stays well defined.
  view.lookAt(EyePosition(), target_, QVector3D(0.0f, 1.0f, 0.0f));
  return view;
}

QMatrix4x4 OrbitCamera::ProjectionMatrix(float aspect) const {
  QMatrix4x4 projection;
  const float near_plane = std::max(distance_ * 0.01f, scene_extent_ * 0.001f);
  const float far_plane = distance_ + scene_extent_ * 60.0f;
  projection.perspective(vertical_fov_deg_, std::max(aspect, 0.01f), near_plane, far_plane);
  return projection;
}

void OrbitCamera::SetDistance(float distance) {
  distance_ = std::clamp(distance, scene_extent_ * 0.02f, scene_extent_ * 200.0f);
}

void OrbitCamera::SetAngles(float yaw_deg, float pitch_deg) {
  yaw_deg_ = std::fmod(yaw_deg, 360.0f);
  pitch_deg_ = std::clamp(pitch_deg, -89.5f, 89.5f);
}

void OrbitCamera::Orbit(float dx_px, float dy_px) {
  constexpr float kDegreesPerPixel = 0.4f;
  SetAngles(yaw_deg_ - dx_px * kDegreesPerPixel, pitch_deg_ + dy_px * kDegreesPerPixel);
}

void OrbitCamera::Pan(float dx_px, float dy_px, float viewport_height_px) {
  const QMatrix4x4 view = ViewMatrix();
  const QVector3D right(view(0, 0), view(0, 1), view(0, 2));
  const QVector3D up(view(1, 0), view(1, 1), view(1, 2));
  // World units per pixel at the target's depth.
  const float units_per_px = 2.0f * distance_ * std::tan(qDegreesToRadians(vertical_fov_deg_) / 2) /
                             std::max(viewport_height_px, 1.0f);
  target_ += (-dx_px * right + dy_px * up) * units_per_px;
}

void OrbitCamera::Zoom(float steps) { SetDistance(distance_ * std::pow(0.85f, steps)); }

void OrbitCamera::Frame(const QVector3D& center, float radius, float aspect) {
  target_ = center;
  const float half_fov = qDegreesToRadians(vertical_fov_deg_) / 2;
  const float half_fov_h = std::atan(std::tan(half_fov) * std::max(aspect, 0.01f));
  const float fit = std::min(half_fov, half_fov_h);
  SetDistance(std::max(radius, 1e-6f) / std::sin(fit) * 1.05f);
}

void OrbitCamera::ApplyPreset(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::kFront:
      SetAngles(0.0f, 0.0f);
      break;
    case CameraPreset::kBack:
      SetAngles(180.0f, 0.0f);
      break;
    case CameraPreset::kSide:
      SetAngles(90.0f, 0.0f);
      break;
    case CameraPreset::kOtherSide:
      SetAngles(-90.0f, 0.0f);
      break;
    case CameraPreset::kTop:
      SetAngles(0.0f, 89.5f);
      break;
  }
}

}  // namespace choros::ui
