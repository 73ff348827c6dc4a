#include "core/synthesis/stitching.h"

#include "core/base/fftw_lock.h"

#include <fftw3.h>

#include <cmath>
#include <mutex>

#include "core/motion/rotation.h"

namespace choros {
namespace {

// FFTW's planner is not thread-safe (execution on distinct buffers is): one process-wide lock.
std::mutex& PlannerMutex() { return FftwPlannerMutex(); }

// One r2c/c2r plan pair for a padded length, reused over the channels of a clip.
class LowPassPlan {
 public:
  explicit LowPassPlan(int n) : n_(n), padded_(SmoothFftSize(n)) {
    real_ = static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<size_t>(padded_)));
    spectrum_ = static_cast<fftw_complex*>(
        fftw_malloc(sizeof(fftw_complex) * static_cast<size_t>(padded_ / 2 + 1)));
    std::lock_guard<std::mutex> lock(PlannerMutex());
    forward_ = fftw_plan_dft_r2c_1d(padded_, real_, spectrum_, FFTW_ESTIMATE);
    backward_ = fftw_plan_dft_c2r_1d(padded_, spectrum_, real_, FFTW_ESTIMATE);
  }
  ~LowPassPlan() {
    {
      std::lock_guard<std::mutex> lock(PlannerMutex());
      fftw_destroy_plan(forward_);
      fftw_destroy_plan(backward_);
    }
    fftw_free(real_);
    fftw_free(spectrum_);
  }
  LowPassPlan(const LowPassPlan&) = delete;
  LowPassPlan& operator=(const LowPassPlan&) = delete;

  void Apply(Eigen::Ref<Eigen::VectorXd> series, double frame_rate_hz, double cutoff_hz,
             bool unwrap_degrees) {
    if (n_ < 3) return;
    if (unwrap_degrees) UnwrapDegrees(series);
    const double first = series[0];
    const double slope = (series[n_ - 1] - first) / (n_ - 1);
    for (int i = 0; i < n_; ++i) real_[i] = series[i] - (first + slope * i);
    for (int i = n_; i < padded_; ++i) real_[i] = 0.0;
    fftw_execute(forward_);
    const double keep = cutoff_hz * padded_ / frame_rate_hz;
    const int bins = padded_ / 2 + 1;
    const int first_zeroed = keep >= bins ? bins : static_cast<int>(std::floor(keep)) + 1;
    for (int k = first_zeroed; k < bins; ++k) spectrum_[k][0] = spectrum_[k][1] = 0.0;
    fftw_execute(backward_);
    const double scale = 1.0 / padded_;
    for (int i = 0; i < n_; ++i) series[i] = real_[i] * scale + (first + slope * i);
  }

 private:
  int n_;
  int padded_;
  double* real_ = nullptr;
  fftw_complex* spectrum_ = nullptr;
  fftw_plan forward_ = nullptr;
  fftw_plan backward_ = nullptr;
};

}  // namespace

Status StitchSettings::Validate() const {
  for (double hz : {root_orientation_cutoff_hz, root_translation_cutoff_hz, joint_cutoff_hz}) {
    if (!std::isfinite(hz) || hz <= 0.0) {
      return MakeError("filter cutoffs must be positive frequencies in Hz");
    }
  }
  return Status::Ok();
}

int SmoothFftSize(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

void LowPassSeries(Eigen::Ref<Eigen::VectorXd> series, double frame_rate_hz, double cutoff_hz,
                   bool unwrap_degrees) {
  LowPassPlan plan(static_cast<int>(series.size()));
  plan.Apply(series, frame_rate_hz, cutoff_hz, unwrap_degrees);
}

Result<StitchReport> StitchClip(Clip& clip, const std::vector<int>& seams,
                                const StitchSettings& settings, const TaskContext& task,
                                int seam_margin_frames) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (Status s = clip.Validate(); !s.ok()) return s.error();
  StitchReport report;
  if (!settings.enabled) return report;
  const int n = clip.frame_count();
  std::vector<bool> near_seam(n, false);
  for (int seam : seams) {
    for (int f = std::max(0, seam - seam_margin_frames - 1);
         f < std::min(n, seam + seam_margin_frames + 1); ++f) {
      near_seam[f] = true;
    }
  }
  LowPassPlan plan(n);
  Eigen::VectorXd before;
  double squared_sum = 0.0;
  long long counted = 0;
  const Skeleton& skeleton = clip.skeleton;
  const int channels = skeleton.channel_count();
  int done = 0;
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      if (task.Cancelled()) return CancelledError();
      const Channel channel = joint.channels[i];
      const bool rotation = IsRotation(channel);
      double cutoff = settings.joint_cutoff_hz;
      if (j == 0) {
        cutoff = IsPosition(channel) ? settings.root_translation_cutoff_hz
                                     : settings.root_orientation_cutoff_hz;
      }
      Eigen::Ref<Eigen::VectorXd> series =
          clip.values.col(joint.first_channel + static_cast<int>(i));
      if (rotation) {
        UnwrapDegrees(series);
        before = series;
      }
      plan.Apply(series, clip.frame_rate_hz, cutoff, false);
      if (rotation) {
        for (int f = 0; f < n; ++f) {
          if (near_seam[f]) continue;
          const double d = series[f] - before[f];
          squared_sum += d * d;
          ++counted;
        }
      }
      task.Report(static_cast<double>(++done) / channels);
    }
  }
  report.filter_rms_deg = counted > 0 ? std::sqrt(squared_sum / counted) : 0.0;
  return report;
}

}  // namespace choros
