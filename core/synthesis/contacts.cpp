#include "core/synthesis/contacts.h"

#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/synthesis/metrics.h"

namespace choros {
namespace {

// Fills gaps and drops runs of at most `frames` frames.
void CleanRuns(std::vector<std::uint8_t>& planted, int frames) {
  const int n = static_cast<int>(planted.size());
  for (std::uint8_t value : {std::uint8_t{0}, std::uint8_t{1}}) {
    // value 0: fill short gaps of 0 between 1s; value 1: drop short runs of 1.
    int f = 0;
    while (f < n) {
      if (planted[f] != value) {
        ++f;
        continue;
      }
      int end = f;
      while (end < n && planted[end] == value) ++end;
      const bool inner = f > 0 && end < n;
      if (end - f <= frames && (value == 1 || inner)) {
        std::fill(planted.begin() + f, planted.begin() + end, static_cast<std::uint8_t>(1 - value));
      }
      f = end;
    }
  }
}

}  // namespace

Status ContactSettings::Validate() const {
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  if (!std::isfinite(height_fraction) || height_fraction <= 0.0 || height_fraction >= 1.0) {
    return MakeError("the contact height band must be a fraction of the body height in (0, 1)");
  }
  if (!std::isfinite(speed_legs_per_s) || speed_legs_per_s <= 0.0) {
    return MakeError("the contact speed limit must be a positive number of leg lengths per second");
  }
  return Status::Ok();
}

double BodyHeight(const Eigen::MatrixXd& world, int up_axis) {
  const Eigen::Index joints = world.cols() / 3;
  std::vector<double> extents;
  extents.reserve(static_cast<size_t>(world.rows()));
  for (Eigen::Index f = 0; f < world.rows(); ++f) {
    double lo = world(f, up_axis), hi = lo;
    for (Eigen::Index j = 1; j < joints; ++j) {
      lo = std::min(lo, world(f, 3 * j + up_axis));
      hi = std::max(hi, world(f, 3 * j + up_axis));
    }
    extents.push_back(hi - lo);
  }
  return Quantile(std::move(extents), 0.5);
}

FootContacts DetectFootContacts(const Clip& clip, const ContactSettings& settings) {
  return DetectFootContacts(clip, WorldPositions(clip), settings);
}

FootContacts DetectFootContacts(const Clip& clip, const Eigen::MatrixXd& world,
                                const ContactSettings& settings) {
  FootContacts contacts;
  contacts.legs = FindLegs(clip.skeleton);
  const int n = clip.frame_count();
  if (n < 2 || !settings.Validate() || world.rows() != n) return contacts;
  const int up = settings.up_axis, h1 = (up + 1) % 3, h2 = (up + 2) % 3;
  contacts.body_height = BodyHeight(world, up);
  const auto point = [&](int f, int joint) -> Eigen::Vector3d {
    return world.block<1, 3>(f, 3 * joint).transpose();
  };
  for (const LegChain& leg : contacts.legs) {
    if (!leg.valid()) continue;
    contacts.leg_length = (point(0, leg.knee) - point(0, leg.hip)).norm() +
                          (point(0, leg.ankle) - point(0, leg.knee)).norm();
    break;
  }
  if (contacts.body_height <= 0.0 || contacts.leg_length <= 0.0) return contacts;
  const double band = settings.height_fraction * contacts.body_height;
  contacts.floor_band = band;
  const double speed_limit = settings.speed_legs_per_s * contacts.leg_length / clip.frame_rate_hz;
  const int short_run = std::max(1, static_cast<int>(std::lround(0.05 * clip.frame_rate_hz)));
  for (int s = 0; s < 2; ++s) {
    const LegChain& leg = contacts.legs[static_cast<size_t>(s)];
    if (!leg.valid()) continue;
    std::vector<double> heights(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) heights[static_cast<size_t>(f)] = world(f, 3 * leg.ankle + up);
    const double floor = Quantile(heights, 0.01);
    contacts.heights[static_cast<size_t>(s)] = heights;
    contacts.floor_height[static_cast<size_t>(s)] = floor;
    std::vector<std::uint8_t>& planted = contacts.planted[static_cast<size_t>(s)];
    planted.assign(static_cast<size_t>(n), 0);
    for (int f = 0; f < n; ++f) {
      // Central difference (one-sided at the ends) of the horizontal position.
      const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
      const Eigen::Vector3d d = point(b, leg.ankle) - point(a, leg.ankle);
      const double speed = std::hypot(d[h1], d[h2]) / (b - a);
      planted[static_cast<size_t>(f)] =
          heights[static_cast<size_t>(f)] <= floor + band && speed <= speed_limit ? 1 : 0;
    }
    CleanRuns(planted, short_run);
  }
  return contacts;
}

}  // namespace choros
