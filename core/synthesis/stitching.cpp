#include "core/synthesis/stitching.h"

#include "core/base/fftw_lock.h"

#include <fftw3.h>

#include <Eigen/Geometry>
#include <cmath>
#include <mutex>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/synthesis/channel_layout.h"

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
  if (!std::isfinite(transition_s) || transition_s < 0.0) {
    return MakeError("the transition length must be 0 seconds or more");
  }
  if (!std::isfinite(cut_search_s) || cut_search_s < 0.0) {
    return MakeError("the cut search must be a duration of 0 seconds or more");
  }
  return Status::Ok();
}

const char* SeamTransitionName(SeamTransition transition) {
  switch (transition) {
    case SeamTransition::kInertialize:
      return "inertialize";
    case SeamTransition::kRaisedCosine:
      return "raised-cosine";
    case SeamTransition::kEulerLowPass:
      return "euler-lowpass";
  }
  return "inertialize";
}

std::optional<SeamTransition> ParseSeamTransition(std::string_view name) {
  for (SeamTransition t : {SeamTransition::kInertialize, SeamTransition::kRaisedCosine,
                           SeamTransition::kEulerLowPass}) {
    if (name == SeamTransitionName(t)) return t;
  }
  return std::nullopt;
}

Result<StitchReport> DenoiseClip(Clip& clip, const StitchSettings& settings, int up_axis,
                                 const TaskContext& task) {
  if (Status s = settings.Validate(); !s.ok()) return s.error();
  if (Status s = clip.Validate(); !s.ok()) return s.error();
  if (up_axis < 0 || up_axis > 2) return MakeError("the up axis must be 0 (X), 1 (Y) or 2 (Z)");
  StitchReport report;
  const int n = clip.frame_count();
  if (n < 3) return report;
  const Skeleton& skeleton = clip.skeleton;
  const std::vector<JointRotations> layout = RotationLayout(skeleton);
  LowPassPlan plan(n);
  const int root_joint = MotionRootJoint(clip);
  Eigen::MatrixXd& values = clip.values;
  double squared_sum = 0.0;
  long long counted = 0;
  Eigen::VectorXd series(n);
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    if (task.Cancelled()) return CancelledError();
    task.Report(static_cast<double>(j) / static_cast<double>(skeleton.joints.size()));
    const Joint& joint = skeleton.joints[j];
    const bool root = static_cast<int>(j) == root_joint;
    const double rotation_hz =
        root ? settings.root_orientation_cutoff_hz : settings.joint_cutoff_hz;
    const double position_hz =
        root ? settings.root_translation_cutoff_hz : settings.joint_cutoff_hz;
    const JointRotations& rotations = layout[j];
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const Channel channel = joint.channels[c];
      if (IsScale(channel) || (IsRotation(channel) && rotations.euler_triple)) continue;
      Eigen::Ref<Eigen::VectorXd> column = values.col(joint.first_channel + static_cast<int>(c));
      plan.Apply(column, clip.frame_rate_hz, IsRotation(channel) ? rotation_hz : position_hz,
                 IsRotation(channel));
    }
    if (!rotations.euler_triple) continue;
    // Quaternions (and the root's heading) of every frame, made continuous.
    Eigen::MatrixXd q(n, 4);
    Eigen::VectorXd heading(n);
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (int f = 0; f < n; ++f) {
      Eigen::Matrix3d r = JointLocalRotation(joint, values.row(f));
      if (root) {
        heading[f] = Heading(r, up_axis);
        if (f > 0) heading[f] = NearestAlias(heading[f], heading[f - 1]);
        r = AxisRotation(up_axis, -heading[f]) * r;
      }
      Eigen::Quaterniond quat(r);
      if (f > 0 && quat.dot(previous) < 0.0) quat.coeffs() *= -1.0;
      previous = quat;
      q.row(f) = quat.coeffs().transpose();
    }
    for (int k = 0; k < 4; ++k) {
      series = q.col(k);
      plan.Apply(series, clip.frame_rate_hz, rotation_hz, false);
      q.col(k) = series;
    }
    if (root) plan.Apply(heading, clip.frame_rate_hz, rotation_hz, false);
    for (int f = 0; f < n; ++f) {
      Eigen::Quaterniond quat(Eigen::Vector4d(q.row(f).transpose()));
      if (quat.norm() < 1e-9) continue;
      quat.normalize();
      Eigen::Matrix3d r = quat.toRotationMatrix();
      if (root) r = AxisRotation(up_axis, heading[f]) * r;
      const Eigen::Vector3d own(values(f, rotations.columns[0]), values(f, rotations.columns[1]),
                                values(f, rotations.columns[2]));
      const Eigen::Vector3d euler = MatrixToEuler(rotations.axes, r, own);
      for (int k = 0; k < 3; ++k) {
        const double d = euler[k] - own[k];
        squared_sum += d * d;
        ++counted;
        values(f, rotations.columns[k]) = euler[k];
      }
    }
  }
  report.filter_rms_deg = counted > 0 ? std::sqrt(squared_sum / counted) : 0.0;
  task.Report(1.0);
  return report;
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
