// Seam transitions, foot contacts and foot locking on small made-up clips with known answers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/sample/sample_dance.h"
#include "core/synthesis/contacts.h"
#include "core/synthesis/fidelity.h"
#include "core/synthesis/foot_lock.h"
#include "core/synthesis/synthesize.h"
#include "core/synthesis/transitions.h"
#include "tests/synthesis/test_util.h"

namespace choros {
namespace {

// The sample dance's true period starts and its end: the boundaries of its patterns.
std::vector<int> TrueBoundaries(const SampleDance& dance) {
  std::vector<int> boundaries = dance.period_starts;
  boundaries.push_back(dance.dance_end_frame);
  return boundaries;
}

TEST(TransitionWeights, StartAtTheCutAndVanishSmoothly) {
  EXPECT_DOUBLE_EQ(TransitionValueWeight(0.0), 1.0);
  EXPECT_DOUBLE_EQ(TransitionValueWeight(1.0), 0.0);
  EXPECT_DOUBLE_EQ(TransitionSlopeWeight(0.0), 0.0);
  EXPECT_DOUBLE_EQ(TransitionSlopeWeight(1.0), 0.0);
  const double h = 1e-5;
  // Value basis: zero slope at both ends; slope basis: slope 1 at the cut, 0 at the end.
  EXPECT_NEAR((TransitionValueWeight(h) - TransitionValueWeight(0.0)) / h, 0.0, 1e-3);
  EXPECT_NEAR((TransitionValueWeight(1.0) - TransitionValueWeight(1.0 - h)) / h, 0.0, 1e-3);
  EXPECT_NEAR((TransitionSlopeWeight(h) - TransitionSlopeWeight(0.0)) / h, 1.0, 1e-3);
  EXPECT_NEAR((TransitionSlopeWeight(1.0) - TransitionSlopeWeight(1.0 - h)) / h, 0.0, 1e-3);
}

// Two constant halves joined at frame 30: the arm's Z rotation jumps from 10 to 40 degrees, the
// root height from 1.0 to 1.2. The continuation frames say each side would have stayed put.
Clip SteppedClip(std::vector<SeamFrames>& seams) {
  Clip clip = testing::ArmClip(60, testing::kRootRotationYxz);
  for (int f = 0; f < 60; ++f) {
    clip.values(f, 1) = f < 30 ? 1.0 : 1.2;
    clip.values(f, 6) = f < 30 ? 10.0 : 40.0;
  }
  seams = {SeamFrames{30, clip.values.row(29), clip.values.row(30)}};
  return clip;
}

TEST(ApplySeamTransitions, MeetsHalfwayAndLeavesFramesBeyondTheWindowAlone) {
  std::vector<SeamFrames> seams;
  Clip clip = SteppedClip(seams);
  const Clip before = clip;
  TransitionSettings settings;
  settings.max_half_width_s = 0.3;  // 9 frames at 30 fps
  Result<std::vector<int>> widths = ApplySeamTransitions(clip, seams, settings);
  ASSERT_TRUE(widths.ok()) << widths.error().message;
  ASSERT_EQ(widths->size(), 1u);
  EXPECT_EQ((*widths)[0], 9);
  // Beyond the window: untouched.
  for (int f : {0, 20, 39, 59}) EXPECT_EQ(clip.values.row(f), before.values.row(f)) << f;
  // Across the cut: the two sides meet at the mean, without a step.
  EXPECT_NEAR(0.5 * (clip.values(29, 1) + clip.values(30, 1)), 1.1, 1e-9);
  EXPECT_LT(std::abs(clip.values(30, 1) - clip.values(29, 1)), 0.03);
  // The arm rotation (a full Euler triple) is corrected as a rotation: the angle between the two
  // frames of the cut is small, and the frames stay on the path between the two poses.
  const Eigen::Matrix3d a = JointLocalRotation(clip.skeleton.joints[1], clip.values.row(29));
  const Eigen::Matrix3d b = JointLocalRotation(clip.skeleton.joints[1], clip.values.row(30));
  EXPECT_LT(Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI, 4.0);
  for (int f = 21; f < 39; ++f) {
    EXPECT_GE(clip.values(f, 6), 10.0 - 1e-9);
    EXPECT_LE(clip.values(f, 6), 40.0 + 1e-9);
    EXPECT_LE(clip.values(f, 6), clip.values(f + 1, 6) + 1e-9) << "monotonic at " << f;
  }
}

TEST(ApplySeamTransitions, ASmallGapGetsAShortTransitionUnderAnAccelerationBudget) {
  std::vector<SeamFrames> seams;
  Clip clip = SteppedClip(seams);
  TransitionSettings settings;
  settings.min_half_width_s = 0.1;
  settings.acceleration_budget = 1e6;  // anything goes: the shortest
  Result<std::vector<int>> widths = ApplySeamTransitions(clip, seams, settings);
  ASSERT_TRUE(widths.ok());
  EXPECT_EQ((*widths)[0], 3);
  clip = SteppedClip(seams);
  settings.acceleration_budget = 1e-6;  // nothing fits: the longest
  widths = ApplySeamTransitions(clip, seams, settings);
  ASSERT_TRUE(widths.ok());
  EXPECT_EQ((*widths)[0], 9);
}

TEST(ApplySeamTransitions, RefusesBadSeams) {
  std::vector<SeamFrames> seams;
  Clip clip = SteppedClip(seams);
  seams[0].frame = 0;
  EXPECT_FALSE(ApplySeamTransitions(clip, seams, {}).ok());
  seams[0].frame = 30;
  seams[0].outgoing_next.resize(3);
  EXPECT_EQ(ApplySeamTransitions(clip, seams, {}).error().message,
            "seam 0 has frames of the wrong channel count");
  TransitionSettings bad;
  bad.max_half_width_s = std::nan("");
  EXPECT_FALSE(ApplySeamTransitions(clip, {}, bad).ok());
}

TEST(SolveTwoBone, PutsTheAnkleOnTheTargetAndBendsTheKneeForwards) {
  const Eigen::Vector3d hip(0, 1, 0), knee(0, 0.5, 0.05), ankle(0, 0, 0);
  const Eigen::Vector3d axis(1, 0, 0);  // the knee bends about X
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.1, 0.1, 0.0), Eigen::Vector3d(0.0, 0.2, 0.2),
        Eigen::Vector3d(0, 0.02, 0)}) {
    const TwoBoneSolution s = SolveTwoBone(hip, knee, ankle, target, axis);
    EXPECT_TRUE(s.reached);
    const Eigen::Vector3d new_knee = hip + s.hip_delta * (knee - hip);
    const Eigen::Vector3d new_ankle = new_knee + s.hip_delta * s.knee_delta * (ankle - knee);
    EXPECT_LT((new_ankle - target).norm(), 1e-9);
    // Bone lengths kept.
    EXPECT_NEAR((new_knee - hip).norm(), (knee - hip).norm(), 1e-12);
    EXPECT_NEAR((new_ankle - new_knee).norm(), (ankle - knee).norm(), 1e-12);
  }
  // Out of reach: stretched towards the target, not reached.
  EXPECT_FALSE(SolveTwoBone(hip, knee, ankle, Eigen::Vector3d(0, -5, 0), axis).reached);
}

// A root travelling forwards with one bent leg under it (120 fps): the foot goes along with the
// root, as a swinging foot does.
Clip TravellingLeg(int frames) {
  Clip clip;
  const std::vector<Channel> rotations{Channel::kZrotation, Channel::kXrotation,
                                       Channel::kYrotation};
  Joint root{"Hips", -1, {0, 0, 0}, {}, 0, false};
  root.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                   Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
  clip.skeleton.joints = {root,
                          {"LeftUpLeg", 0, {0.1, 0, 0}, rotations, 0, false},
                          {"LeftLeg", 1, {0, -0.5, 0}, rotations, 0, false},
                          {"LeftFoot", 2, {0, -0.5, 0}, rotations, 0, false},
                          {"LeftFoot_end", 3, {0, 0, 0.1}, {}, 0, true}};
  clip.skeleton.AssignChannelColumns();
  clip.frame_rate_hz = 120.0;
  clip.values = Eigen::MatrixXd::Zero(frames, clip.skeleton.channel_count());
  const double bend = 20.0;
  for (int f = 0; f < frames; ++f) {
    clip.values(f, 1) = std::cos(bend * M_PI / 180.0);  // the foot at height 0
    clip.values(f, 2) = 0.01 * f;                       // 1.2 units per second forwards
    clip.values(f, 7) = -bend;                          // hip X
    clip.values(f, 10) = 2 * bend;                      // knee X
    clip.values(f, 13) = -bend;                         // ankle X
  }
  return clip;
}

Eigen::Vector3d AnklePosition(const Clip& clip, int frame) {
  WorldPose pose;
  ComputeWorldPose(clip.skeleton, clip.values.row(frame), pose);
  return pose.positions.col(3);
}

// Before a locked run the foot is still swinging: it takes on the run's correction as an offset
// to its own motion, and is not pulled to where it will be held while it is still travelling
// (that snapped the knee straight at seams of the CMU takes).
TEST(LockFeet, ASwingingFootTakesOnTheCorrectionWithoutBeingDraggedToTheHold) {
  const int n = 120, run_begin = 60, run_end = 100;
  const Clip take = TravellingLeg(n);
  FootContacts contacts;
  contacts.legs[0] = {1, 2, 3, -1};
  contacts.planted[0].assign(n, 0);
  contacts.heights[0].assign(n, 0.2);
  for (int f = run_begin; f < run_end; ++f) {
    contacts.planted[0][static_cast<size_t>(f)] = 1;
    contacts.heights[0][static_cast<size_t>(f)] = 0.0;
  }
  contacts.floor_band = 0.02;
  contacts.body_height = 1.0;
  contacts.leg_length = 1.0;
  std::vector<SourceSpan> entries(1);
  entries[0].source = {0, n};
  entries[0].output_frames = n;
  std::vector<std::uint8_t> changed(n, 0);
  for (int f = 55; f < 70; ++f) changed[static_cast<size_t>(f)] = 1;  // a transition window
  Clip dance = take;
  Result<FootLockReport> report = LockFeet(dance, entries, {take}, {contacts}, changed, {},
                                           {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->locked_runs, 1);
  // Held in place over the changed frames of the run.
  const Eigen::Vector3d held = AnklePosition(dance, run_begin);
  for (int f = run_begin; f < 70; ++f) {
    EXPECT_LT((AnklePosition(dance, f) - held).norm(), 1e-6) << "frame " << f;
  }
  // On the way in, the foot moves by at most the correction it has on landing.
  const double landing = (held - AnklePosition(take, run_begin)).norm();
  ASSERT_GT(landing, 0.01);
  for (int f = 0; f < run_begin; ++f) {
    EXPECT_LE((AnklePosition(dance, f) - AnklePosition(take, f)).norm(), landing + 1e-6)
        << "frame " << f;
  }
  // Far from the run the leg is the recording's.
  EXPECT_LT((AnklePosition(dance, 10) - AnklePosition(take, 10)).norm(), 1e-9);
}

// Where the walk plays a recorded successor the dance is the recording: that join is no cut, and
// counts in none of the seam figures.
TEST(MeasureFidelity, ARecordedSuccessorIsNoCut) {
  SampleDanceSettings sample;
  sample.periods = 6;
  const SampleDance dance = GenerateSampleDance(sample).value();
  const int half = dance.clip.frame_count() / 2;
  std::vector<SourceSpan> entries(2);
  entries[0].source = {0, half};
  entries[0].output_frames = half;
  entries[1].source = {half, dance.clip.frame_count()};
  entries[1].output_begin = half;
  entries[1].output_frames = dance.clip.frame_count() - half;
  const FidelityReport report = MeasureFidelity({dance.clip}, entries, dance.clip, {half}, {});
  ASSERT_EQ(report.seams.size(), 1u);
  EXPECT_FALSE(report.seams[0].cut);
  EXPECT_FALSE(report.seams[0].rough());
  EXPECT_EQ(report.WorstSeam(), -1);
  EXPECT_EQ(report.seam_speed_ratio, 0.0);  // no frame near a cut
  EXPECT_NEAR(report.foot_sliding_ratio, 1.0, 1e-12);
  EXPECT_NEAR(report.planted_ratio, 1.0, 1e-12);
}

// The built-in sample dance walks and steps with planted feet; its legs are found by name.
TEST(FootContacts, SampleDanceHasPlantedFeetAndTheLockKeepsThemAtSeams) {
  SampleDanceSettings sample;
  sample.periods = 8;
  const SampleDance dance = GenerateSampleDance(sample).value();
  const FootContacts contacts = DetectFootContacts(dance.clip, {});
  ASSERT_TRUE(contacts.found(0));
  ASSERT_TRUE(contacts.found(1));
  int planted = 0;
  for (std::uint8_t p : contacts.planted[0]) planted += p;
  EXPECT_GT(planted, dance.clip.frame_count() / 10);
  EXPECT_LT(planted, dance.clip.frame_count());

  const std::vector<int> boundaries = TrueBoundaries(dance);
  SynthesisSettings settings;
  settings.output_frames = 3 * dance.clip.frame_count();
  settings.walk.seed = 3;
  Result<Dance> locked = SynthesizeDance({dance.clip}, {boundaries}, settings, {});
  ASSERT_TRUE(locked.ok()) << locked.error().message;
  settings.stitch.foot_lock = false;
  Result<Dance> free = SynthesizeDance({dance.clip}, {boundaries}, settings, {});
  ASSERT_TRUE(free.ok());
  const FidelityReport with_lock =
      MeasureFidelity(locked->patterns.takes, locked->entries, locked->clip, locked->seams, {});
  const FidelityReport without =
      MeasureFidelity(free->patterns.takes, free->entries, free->clip, free->seams, {});
  EXPECT_LE(with_lock.foot_sliding_ratio, 1.1);
  EXPECT_LE(with_lock.foot_sliding_ratio, without.foot_sliding_ratio + 1e-9);
  EXPECT_GE(with_lock.planted_ratio, 0.95);
  EXPECT_LE(with_lock.joints_moved_pct, 1.0);
  EXPECT_LE(with_lock.lean_change_p95_deg, 1.0);
  EXPECT_GT(locked->foot_lock.locked_runs, 0);
  EXPECT_EQ(locked->contacts[0].size(), static_cast<size_t>(locked->clip.frame_count()));
}

// Denoising a noisy take: judged against the same dance without noise (same seed), the dancer's
// lean is the clean one, so the filter removed noise without tilting the body.
TEST(SynthesizeDance, DenoisingIsARotationFilterAndKeepsTheLean) {
  SampleDanceSettings sample;
  sample.periods = 8;
  sample.noise_deg = 0.0;
  const SampleDance clean = GenerateSampleDance(sample).value();
  sample.noise_deg = 2.0;
  const SampleDance noisy = GenerateSampleDance(sample).value();
  ASSERT_EQ(clean.clip.frame_count(), noisy.clip.frame_count());
  const std::vector<int> boundaries = TrueBoundaries(noisy);
  SynthesisSettings settings;
  settings.output_frames = 2 * noisy.clip.frame_count();
  Result<Dance> raw = SynthesizeDance({noisy.clip}, {boundaries}, settings, {});
  settings.stitch.denoise = true;
  Result<Dance> denoised = SynthesizeDance({noisy.clip}, {boundaries}, settings, {});
  ASSERT_TRUE(raw.ok() && denoised.ok());
  EXPECT_GT(denoised->metrics.filter_rms_deg, 0.1);  // it filtered
  const FidelityReport noisy_lean =
      MeasureFidelity({clean.clip}, raw->entries, raw->clip, raw->seams, {});
  const FidelityReport denoised_lean =
      MeasureFidelity({clean.clip}, denoised->entries, denoised->clip, denoised->seams, {});
  EXPECT_LE(denoised_lean.lean_change_deg, 1.0);
  EXPECT_LT(denoised_lean.lean_change_p95_deg, noisy_lean.lean_change_p95_deg);
  EXPECT_LT(denoised_lean.joints_moved_pct, noisy_lean.joints_moved_pct);
}

}  // namespace
}  // namespace choros

namespace choros {
namespace {

// What the editor's Stitching plot shows: per channel, the largest jump across a seam beyond the
// motion's own step (the step between the seam's two frames minus the mean of the steps on either
// side), in the patterns as cut (the same cuts, nothing blended) and in the stitched dance.
// Stitching must shrink it on the rotation channels of the sample dance.
TEST(SynthesizeDance, TransitionsShrinkTheLargestStepAcrossASeam) {
  SampleDanceSettings sample;
  sample.periods = 10;
  sample.noise_deg = 0.0;  // the jumps, not the capture noise
  const SampleDance dance = GenerateSampleDance(sample).value();
  const std::vector<int> boundaries = TrueBoundaries(dance);
  SynthesisSettings settings;
  settings.output_frames = 3 * dance.clip.frame_count();
  settings.walk.seed = 2;
  Result<Dance> stitched = SynthesizeDance({dance.clip}, {boundaries}, settings, {});
  ASSERT_TRUE(stitched.ok()) << stitched.error().message;
  AssemblySettings as_cut;  // the same cuts (cut search), nothing blended
  as_cut.seam_blend_s = 0.0;
  as_cut.seam_search_s = settings.stitch.cut_search_s;
  Result<AssembledDance> cut =
      AssembleDance(stitched->patterns, stitched->walk.patterns, stitched->clip.frame_count(), {},
                    as_cut, {}, stitched->sources.get());
  ASSERT_TRUE(cut.ok());
  ASSERT_EQ(cut->seams.size(), stitched->seams.size());
  double before_total = 0.0, after_total = 0.0;
  for (const Joint& joint : dance.clip.skeleton.joints) {
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (!IsRotation(joint.channels[c])) continue;
      const int column = joint.first_channel + static_cast<int>(c);
      double before = 0.0, after = 0.0;
      const auto jump = [&](const Clip& clip, int seam) {
        const Eigen::VectorXd x = clip.values.col(column);
        if (seam < 2 || seam + 1 >= x.size()) return 0.0;
        return std::abs((x[seam] - x[seam - 1]) -
                        0.5 * ((x[seam - 1] - x[seam - 2]) + (x[seam + 1] - x[seam])));
      };
      for (size_t i = 0; i < cut->seams.size(); ++i) {
        ASSERT_EQ(cut->seams[i], stitched->seams[i]);
        before = std::max(before, jump(cut->clip, cut->seams[i]));
        after = std::max(after, jump(stitched->clip, stitched->seams[i]));
      }
      before_total += before;
      after_total += after;
      EXPECT_LE(after, std::max(before, 1.0)) << joint.name << " channel " << c;
    }
  }
  EXPECT_LT(after_total, 0.5 * before_total);
}

}  // namespace
}  // namespace choros
