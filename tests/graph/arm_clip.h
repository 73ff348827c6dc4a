// A tiny skeleton for the graph tests: root (6 channels, Y up) -> arm -> End Site.
#pragma once

#include "core/motion/clip.h"

namespace choros::testing {

// `frames` frames of zeros on the root -> arm -> tip skeleton (arm `arm_length` long), named "arm".
inline Clip ArmClip(int frames, double arm_length = 1.0) {
  Clip clip;
  Joint root{"root",
             -1,
             {0, 0, 0},
             {Channel::kXposition, Channel::kYposition, Channel::kZposition, Channel::kZrotation,
              Channel::kYrotation, Channel::kXrotation},
             0,
             false};
  Joint arm{"arm", 0,    {0, 1, 0}, {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
            0,     false};
  Joint tip{"arm_end", 1, {arm_length, 0, 0}, {}, 0, true};
  clip.skeleton.joints = {root, arm, tip};
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Zero(frames, 9);
  clip.name = "arm";
  return clip;
}

}  // namespace choros::testing
