// Foot contacts of a recording: when each foot is planted on the floor. Detected on the source
// takes, carried to the synthesised dance through the frames it copies, and restored there by
// foot locking (foot_lock.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/motion/legs.h"

namespace choros {

struct ContactSettings {
  // A foot is planted while its joint is within this fraction of the body height above its floor
  // level (the foot's 1st height percentile over the take) ...
  double height_fraction = 0.02;
  // ... and moves horizontally slower than this many leg lengths per second.
  double speed_legs_per_s = 0.3;
  int up_axis = 1;  // 0 X, 1 Y, 2 Z
  [[nodiscard]] Status Validate() const;
};

struct FootContacts {
  std::array<LegChain, 2> legs;                      // left, right (FindLegs)
  std::array<std::vector<std::uint8_t>, 2> planted;  // per foot, per frame (empty: leg not found)
  std::array<std::vector<double>, 2> heights;        // per foot, per frame: the ankle's height
  std::array<double, 2> floor_height{0.0, 0.0};      // per foot, skeleton units along up
  double floor_band = 0.0;   // a foot within this height above its floor level is on the floor
  double body_height = 0.0;  // median over frames of the body's vertical extent, skeleton units
  double leg_length = 0.0;   // hip to knee plus knee to ankle (left leg, else right), frame 0
  [[nodiscard]] bool found(int foot) const { return !planted[static_cast<size_t>(foot)].empty(); }
};

// Contacts of one take. Runs shorter than 0.05 s are dropped and gaps up to 0.05 s filled, so a
// planted foot does not flicker. Takes without recognisable legs give no contacts (found() false).
FootContacts DetectFootContacts(const Clip& clip, const ContactSettings& settings);
// The same from the clip's world positions (frames x 3 joints, as WorldPositions returns).
FootContacts DetectFootContacts(const Clip& clip, const Eigen::MatrixXd& world_positions,
                                const ContactSettings& settings);

// Vertical extent (max minus min joint height along up_axis) of every frame: the body height is its
// median. World positions: frames x 3 joints, as WorldPositions returns.
double BodyHeight(const Eigen::MatrixXd& world_positions, int up_axis);

}  // namespace choros
