// A large synthetic take for the loading tests (tests/io, tests/ui): a chain of joints with smooth
// motion, as big as asked, written with core's writers to make files of a chosen size.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/motion/clip.h"

namespace choros::testing {

// A chain of `joints` joints (the root with positions, every joint ZXY rotations) and an End
// Site, over `frames` frames of smooth motion at `frame_rate_hz`.
inline Clip MakeChainClip(int joints, int frames, double frame_rate_hz) {
  Clip clip;
  for (int j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = "joint" + std::to_string(j);
    joint.parent = j - 1;
    joint.offset = Eigen::Vector3d(0.0, j == 0 ? 0.0 : 10.0, 0.0);
    if (j == 0) joint.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
    joint.channels.insert(joint.channels.end(),
                          {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation});
    clip.skeleton.joints.push_back(joint);
  }
  Joint end;
  end.name = "end";
  end.parent = joints - 1;
  end.offset = Eigen::Vector3d(0.0, 5.0, 0.0);
  end.end_site = true;
  clip.skeleton.joints.push_back(end);
  clip.skeleton.AssignChannelColumns();
  clip.values.resize(frames, clip.skeleton.channel_count());
  for (Eigen::Index f = 0; f < frames; ++f) {
    for (Eigen::Index c = 0; c < clip.values.cols(); ++c) {
      clip.values(f, c) =
          20.0 * std::sin(0.05 * static_cast<double>(f) + 0.3 * static_cast<double>(c));
    }
  }
  clip.frame_rate_hz = frame_rate_hz;
  return clip;
}

}  // namespace choros::testing
