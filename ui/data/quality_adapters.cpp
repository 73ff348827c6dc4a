#include "ui/data/quality_adapters.h"

#include <algorithm>

namespace choros::ui {

namespace {

std::vector<SeamQualityInfo> SeamInfos(const FidelityReport& report) {
  std::vector<SeamQualityInfo> seams;
  seams.reserve(report.seams.size());
  for (const SeamQuality& seam : report.seams) {
    seams.push_back({seam.frame, seam.pose_jump_ratio, seam.peak_acceleration_ratio,
                     seam.foot_sliding_ratio, seam.rough()});
  }
  return seams;
}

}  // namespace

DanceQualityData MakeDanceQualityData(const FidelityReport& report) {
  DanceQualityData data;
  data.measured = true;
  data.joints_moved_pct = report.joints_moved_pct;
  data.joints_moved_far_pct = report.joints_moved_far_pct;
  data.lean_change_deg = report.lean_change_deg;
  data.lean_change_p95_deg = report.lean_change_p95_deg;
  data.foot_sliding_ratio = report.foot_sliding_ratio;
  data.planted_ratio = report.planted_ratio;
  data.seam_speed_ratio = report.seam_speed_ratio;
  data.seam_acceleration_ratio = report.seam_acceleration_ratio;
  data.knee_speed_ratio = report.knee_speed_ratio;
  data.seams = SeamInfos(report);
  data.worst_seam = report.WorstSeam();
  return data;
}

void AddSeamQuality(const Dance& dance, const FidelityReport* report, TimelineData& data) {
  const bool has_dance = std::any_of(data.tracks.begin(), data.tracks.end(),
                                     [](const TimelineTrack& track) { return track.synthesised; });
  if (!has_dance) return;
  data.foot_contacts = dance.contacts;
  data.seam_quality = report != nullptr ? SeamInfos(*report) : std::vector<SeamQualityInfo>();
}

}  // namespace choros::ui
