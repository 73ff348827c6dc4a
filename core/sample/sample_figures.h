// The figure library of the sample dance: every variant as a function of the beat within the
// figure, in the figure frame (u along the line of dance, v to the dancer's left, heights above the
// ground). Internal to the sample module.
#pragma once

#include <array>

namespace choros::sample {

inline constexpr int kFigureVariantCount = 6;
inline constexpr double kFigureBeats = 8.0;
// Distance every figure travels along the line of dance; the same for every variant so the
// circle's radius is fixed by the turn per period.
inline constexpr double kFigureStrideCm = 60.0;

struct FootPose {
  double u_cm = 0, v_cm = 0, ankle_height_cm = 0;
  double yaw_deg = 0;    // about +Y, relative to the line of dance (positive turns left)
  double pitch_deg = 0;  // positive points the toes down
  bool planted = true;   // on the ground and not moving
};

struct FigurePose {
  std::array<FootPose, 2> feet;  // kLeft, kRight
  double pelvis_u_cm = 0, pelvis_v_cm = 0, hips_height_cm = 0;
  double pelvis_yaw_deg = 0, pelvis_pitch_deg = 0,
         pelvis_roll_deg = 0;  // roll > 0 drops the right hip
  double spine_twist_deg = 0, spine_lean_deg = 0, spine_side_deg = 0;
  double head_yaw_deg = 0;    // relative to the line of dance
  double head_pitch_deg = 0;  // positive looks down
  double hands_raise_cm = 0;  // held hands above their basic height
  double hands_forward_cm = 0;
};

// `beat` in [0, kFigureBeats]; beat 0 and beat kFigureBeats give the same pose (the latter moved
// kFigureStrideCm forward, and a spin's yaws 360 degrees on).
FigurePose EvaluateFigure(int variant, double beat);

}  // namespace choros::sample
