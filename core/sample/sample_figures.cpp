#include "core/sample/sample_figures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/sample/sample_rig.h"

namespace choros::sample {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalfStanceCm = 9.0;  // feet under the hips
constexpr double kToeOutDeg = 6.0;     // feet turn out a little (left foot positive)
constexpr double kHipsHeightCm = 92.0;

double DegToRad(double degrees) { return degrees * kPi / 180.0; }

// C2 ease from 0 to 1.
double Smoother(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (s * (6 * s - 15) + 10);
}
// Smooth bump: 0 outside (0, 1), 1 at 0.5, zero slope at both ends.
double Bump(double s) {
  if (s <= 0 || s >= 1) return 0;
  const double v = std::sin(kPi * s);
  return v * v;
}

struct FootStep {
  int foot;
  double begin_beat, end_beat;
  double to_u_cm, to_v_cm, to_yaw_deg;
  double lift_cm;     // ankle lift at mid-swing
  double reach_cm;    // forward overshoot at mid-swing (kicks, brushes)
  double point_deg;   // toes pointed down at mid-swing
  bool bears_weight;  // the body moves onto this foot after it lands
};

// A smooth bump of `amount` over the beats [begin, end].
struct Accent {
  double begin, end, amount;
};

struct FigureDesign {
  std::vector<FootStep> steps;
  double dip_cm = 2.5;  // knees give after each weight-bearing landing
  double squat_cm = 0;  // deep knee bend over [squat_begin, squat_end]
  double squat_begin = 0, squat_end = 0;
  std::vector<Accent> lean_deg;  // extra forward lean (negative: back) over beat windows
  std::vector<Accent> hands_cm;  // held hands raised over beat windows
};

// A plant relative to a moving centre: `side_cm` to the dancer's left (negative: right) and
// `forward_cm` ahead of it, for a body facing `yaw_deg`.
FootStep Plant(int foot, double begin, double end, double centre_u, double yaw_deg, double side_cm,
               double forward_cm, double lift, bool weight) {
  const double a = DegToRad(yaw_deg);
  const double u = centre_u + side_cm * -std::sin(a) + forward_cm * std::cos(a);
  const double v = side_cm * std::cos(a) + forward_cm * std::sin(a);
  const double toe_out = foot == kLeft ? kToeOutDeg : -kToeOutDeg;
  return {foot, begin, end, u, v, yaw_deg + toe_out, lift, 0, 12, weight};
}

FootStep Step(int foot, double begin, double end, double u, double v, double lift, bool weight) {
  return {foot, begin, end, u, v, foot == kLeft ? kToeOutDeg : -kToeOutDeg, lift, 0, 12, weight};
}

constexpr double kL = kHalfStanceCm;
constexpr double kD = kFigureStrideCm;

std::vector<FigureDesign> MakeDesigns() {
  std::vector<FigureDesign> d(kFigureVariantCount);
  // 0 basic: S R forward, Q L up behind it, Q R forward, S L through; the free right knee lifts
  // and the foot comes down beside.
  d[0].steps = {Step(kRight, 0.0, 1.5, 26, -kL, 7, true), Step(kLeft, 2.0, 2.9, 20, kL, 6, true),
                Step(kRight, 3.0, 3.9, 40, -kL, 6, true), Step(kLeft, 4.0, 5.5, kD, kL, 8, true),
                Step(kRight, 6.0, 7.8, kD, -kL, 20, false)};
  d[0].steps.back().point_deg = 30;
  d[0].steps.back().reach_cm = 10;
  // 1 cross: R forward, L crosses in front, rock back onto R, L forward, R brushes through.
  d[1].steps = {Step(kRight, 0.0, 1.5, 24, -kL, 7, true),
                {kLeft, 2.0, 2.9, 32, -3, -22, 7, 0, 12, true},
                Step(kRight, 3.0, 3.9, 17, -11, 5, true),
                Step(kLeft, 4.0, 5.5, kD, kL, 8, true),
                Step(kRight, 6.0, 7.8, kD, -kL, 12, false)};
  d[1].steps.back().reach_cm = 12;
  d[1].steps.back().point_deg = 25;
  d[1].lean_deg = {{1.8, 3.0, 5}, {2.9, 4.6, -9}};
  // 2 kick: stamping quick steps, then the free right leg kicks forward and comes back beside
  // while the body leans back and the hands rise.
  d[2].steps = {Step(kRight, 0.0, 1.5, 26, -kL, 7, true), Step(kLeft, 2.0, 2.9, 20, kL, 11, true),
                Step(kRight, 3.0, 3.9, 40, -kL, 11, true), Step(kLeft, 4.0, 5.5, kD, kL, 7, true),
                Step(kRight, 5.9, 7.8, kD, -kL, 30, false)};
  d[2].steps.back().reach_cm = 38;
  d[2].steps.back().point_deg = 40;
  d[2].dip_cm = 3.5;
  d[2].lean_deg = {{1.5, 4.3, 7}, {5.6, 7.9, -10}};
  d[2].hands_cm = {{1.6, 4.4, -7}, {5.4, 7.9, 9}};
  // 3 grapevine: turn to face the centre (left), side, behind, side, then turn back and close.
  d[3].steps = {Plant(kRight, 0.0, 1.5, 16, 55, -kL, 0, 7, true),
                Plant(kLeft, 2.0, 2.9, 24, 55, -3, -8, 6, true),
                Plant(kRight, 3.0, 3.9, 38, 55, -kL, 0, 6, true),
                Step(kLeft, 4.0, 5.5, kD, kL, 7, true), Step(kRight, 6.0, 7.8, kD, -kL, 9, false)};
  // 4 dip: the basic travel with a deep knee bend on the slow step.
  d[4].steps = d[0].steps;
  d[4].steps.back().lift_cm = 10;
  d[4].squat_cm = 24;
  d[4].squat_begin = 0.4;
  d[4].squat_end = 3.0;
  d[4].lean_deg = {{0.4, 3.0, 14}};
  // 5 spin: four turning steps to the right (clockwise), a quarter turn each, with the hands up;
  // the steps are evenly spaced (each foot turns half a turn in the air) and the free foot closes
  // early so the figure ends standing as it began.
  d[5].steps = {Plant(kRight, 0.0, 1.6, 12, -90, -kL, 0, 7, true),
                Plant(kLeft, 1.8, 3.2, 26, -180, kL, 0, 7, true),
                Plant(kRight, 3.3, 4.6, 40, -270, -kL, 0, 7, true),
                Plant(kLeft, 4.7, 6.0, kD, -360, kL, 0, 7, true),
                Plant(kRight, 6.2, 7.2, kD, -360, -kL, 0, 8, false)};
  d[5].hands_cm = {{0.5, 7.2, 14}};
  return d;
}

const std::vector<FigureDesign>& Designs() {
  static const std::vector<FigureDesign> designs = MakeDesigns();
  return designs;
}

struct FootState {
  FootPose pose;
  // Where the foot counts for the body's balance: without overshoot and eased over a longer
  // window (the body follows a step more slowly than the foot moves), ending before the figure
  // does so the figure boundary stays the same for every variant.
  double balance_u = 0, balance_v = 0, balance_yaw = 0;
};

FootState EvaluateFoot(const FigureDesign& design, int foot, double beat) {
  FootState state;
  FootPose& p = state.pose;
  p.u_cm = 0;
  p.v_cm = foot == kLeft ? kL : -kL;
  p.yaw_deg = foot == kLeft ? kToeOutDeg : -kToeOutDeg;
  p.ankle_height_cm = kAnkleHeightCm;
  state.balance_u = p.u_cm;
  state.balance_v = p.v_cm;
  state.balance_yaw = p.yaw_deg;
  double from_u = p.u_cm, from_v = p.v_cm, from_yaw = p.yaw_deg;  // the previous plant
  bool pose_done = false;  // the foot is swinging or waits for a later step
  for (const FootStep& step : design.steps) {
    if (step.foot != foot) continue;
    const double span =
        std::min(1.6 * (step.end_beat - step.begin_beat), kFigureBeats - step.begin_beat);
    const double slow = Smoother((beat - step.begin_beat) / span);
    state.balance_u += (step.to_u_cm - from_u) * slow;
    state.balance_v += (step.to_v_cm - from_v) * slow;
    state.balance_yaw += (step.to_yaw_deg - from_yaw) * slow;
    if (!pose_done && beat >= step.end_beat) {
      p.u_cm = step.to_u_cm;
      p.v_cm = step.to_v_cm;
      p.yaw_deg = step.to_yaw_deg;
    } else if (!pose_done) {
      pose_done = true;
      if (beat > step.begin_beat) {
        const double s = (beat - step.begin_beat) / (step.end_beat - step.begin_beat);
        const double e = Smoother(s);
        const double arc = std::sin(kPi * s);
        const double yaw = from_yaw + (step.to_yaw_deg - from_yaw) * e;
        const double a = DegToRad(yaw);
        const double overshoot = step.reach_cm * Bump(s);
        p.u_cm = from_u + (step.to_u_cm - from_u) * e + overshoot * std::cos(a);
        p.v_cm = from_v + (step.to_v_cm - from_v) * e + overshoot * std::sin(a);
        p.yaw_deg = yaw;
        p.ankle_height_cm = kAnkleHeightCm + step.lift_cm * arc;
        p.pitch_deg = step.point_deg * arc;
        p.planted = false;
      }
    }
    from_u = step.to_u_cm;
    from_v = step.to_v_cm;
    from_yaw = step.to_yaw_deg;
  }
  return state;
}

// Share of the body weight on the right foot: 1 while the left foot swings, 0 while the right one
// does, shifting gradually from late in one swing to early in the next (cyclic over the figure).
double RightWeight(const FigureDesign& design, double beat) {
  struct Hold {
    double begin, end, value;
  };
  std::vector<Hold> holds;
  for (int shift = -1; shift <= 1; ++shift) {
    for (const FootStep& s : design.steps) {
      const double margin = 0.3 * (s.end_beat - s.begin_beat);
      holds.push_back({s.begin_beat + margin + shift * kFigureBeats,
                       s.end_beat - margin + shift * kFigureBeats, s.foot == kLeft ? 1.0 : 0.0});
    }
  }
  std::sort(holds.begin(), holds.end(),
            [](const Hold& a, const Hold& b) { return a.begin < b.begin; });
  for (size_t i = 0; i + 1 < holds.size(); ++i) {
    const Hold& a = holds[i];
    const Hold& b = holds[i + 1];
    if (beat >= a.begin && beat <= a.end) return a.value;
    if (beat > a.end && beat < b.begin) {
      return a.value + (b.value - a.value) * Smoother((beat - a.end) / (b.begin - a.end));
    }
  }
  return 0.0;
}

// Sum of cyclic bumps so the figure joins itself at its boundary.
double CyclicBump(double beat, double begin, double end) {
  double total = 0;
  for (int shift = -1; shift <= 1; ++shift) {
    total += Bump((beat + shift * kFigureBeats - begin) / (end - begin));
  }
  return total;
}

}  // namespace

FigurePose EvaluateFigure(int variant, double beat) {
  const FigureDesign& design =
      Designs()[static_cast<size_t>(std::clamp(variant, 0, kFigureVariantCount - 1))];
  FigurePose pose;
  const FootState left = EvaluateFoot(design, kLeft, beat);
  const FootState right = EvaluateFoot(design, kRight, beat);
  pose.feet = {left.pose, right.pose};

  // Balance: the pelvis rides between the feet, leaning towards the one carrying the weight.
  const double w = RightWeight(design, beat);
  const double mid_u = 0.5 * (left.balance_u + right.balance_u);
  const double mid_v = 0.5 * (left.balance_v + right.balance_v);
  const double support_u = w * right.balance_u + (1 - w) * left.balance_u;
  const double support_v = w * right.balance_v + (1 - w) * left.balance_v;
  pose.pelvis_u_cm = mid_u + 0.35 * (support_u - mid_u) + 2.0;
  pose.pelvis_v_cm = mid_v + 0.40 * (support_v - mid_v);

  // The pelvis faces between the feet and turns a little with the leading leg.
  const double facing_deg = 0.5 * (left.balance_yaw + right.balance_yaw);
  const double facing = DegToRad(facing_deg);
  const double lead_cm = (left.balance_u - right.balance_u) * std::cos(facing) +
                         (left.balance_v - right.balance_v) * std::sin(facing);
  const double twist = std::clamp(-0.25 * lead_cm, -9.0, 9.0);
  pose.pelvis_yaw_deg = facing_deg + twist;
  pose.pelvis_roll_deg = 3.0 * (1 - 2 * w);
  pose.pelvis_pitch_deg = 4.0;

  // Knees give after every weight-bearing landing; the body rises while the free leg works.
  double height = kHipsHeightCm;
  double nod = 0;
  for (const FootStep& s : design.steps) {
    if (!s.bears_weight) continue;
    const double b = CyclicBump(beat, s.end_beat - 0.1, s.end_beat + 0.9);
    height -= design.dip_cm * b;
    nod += 2.0 * b;
  }
  height += 1.5 * CyclicBump(beat, 6.0, 8.0);
  double squat = 0;
  if (design.squat_cm > 0) squat = CyclicBump(beat, design.squat_begin, design.squat_end);
  height -= design.squat_cm * squat;
  pose.hips_height_cm = height;

  pose.spine_twist_deg = -0.7 * twist;
  double lean = 0;
  for (const Accent& a : design.lean_deg) lean += a.amount * CyclicBump(beat, a.begin, a.end);
  double hands = 0;
  for (const Accent& a : design.hands_cm) hands += a.amount * CyclicBump(beat, a.begin, a.end);
  pose.spine_lean_deg = 3.0 + lean;
  pose.spine_side_deg = -0.5 * pose.pelvis_roll_deg;
  pose.head_yaw_deg = facing_deg;
  pose.head_pitch_deg = nod - 0.6 * lean;
  // Held hands swing gently forward on the slow counts and back on the quick ones.
  pose.hands_forward_cm = 3.0 * std::sin(2 * kPi * beat / 4.0);
  pose.hands_raise_cm = hands;
  return pose;
}

}  // namespace choros::sample
