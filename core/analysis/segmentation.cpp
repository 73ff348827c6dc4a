#include "core/analysis/segmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <new>
#include <string>

#include "core/analysis/segmentation_internal.h"

namespace choros {

namespace {

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

using internal::EndRanges;
using internal::Ends;
using internal::Feasible;
using internal::SearchResult;

std::string BoundsText(int q, int lmin, int lmax, int n) {
  return std::to_string(q) + " periods of " + std::to_string(lmin) + " to " + std::to_string(lmax) +
         " frames cannot cover " + std::to_string(n) + " frames";
}

}  // namespace

namespace internal {

Ends EndRanges(int n, int lmax, bool free_start, int lead_in, int tail) {
  const int begin = std::clamp(lead_in, 0, n), end = std::clamp(n - tail, begin, n);
  if (!free_start) return {begin, begin, end, end};
  return {begin, std::min(begin + lmax - 1, end), std::max(begin, end - lmax + 1), end};
}

Ends EndRanges(const SegmentationProblem::Data& d) {
  return EndRanges(d.frame_count, d.max_length, d.free_start, d.lead_in, d.tail);
}

int LastSegmentMaxLength(const SegmentationProblem::Data& d) {
  const int remainder = d.clip_frame_count - d.frame_count * d.decimation;
  return remainder > 0 ? d.max_length - 1 : d.max_length;
}

bool Feasible(int q, int lmin, int lmax, const Ends& e) {
  if (q < 2) return false;
  const long long shortest = static_cast<long long>(q) * lmin,
                  longest = static_cast<long long>(q) * lmax;
  return shortest <= e.end_hi - e.start_lo && longest >= e.end_lo - e.start_hi;
}

}  // namespace internal

Status SegmentationSettings::Validate() const {
  if (Status s = period.Validate(); !s) return s;
  if (!std::isfinite(tolerance) || tolerance <= 0.0 || tolerance >= 1.0) {
    return MakeError("tolerance must be between 0 and 1 (exclusive), got " +
                     FormatNumber(tolerance));
  }
  if (periods && period_s)
    return MakeError("give either a period count or a period length, not both");
  if (periods && *periods < 2) {
    return MakeError("the period count must be at least 2, got " + std::to_string(*periods));
  }
  if (period_s && (!std::isfinite(*period_s) || *period_s <= 0.0)) {
    return MakeError("the period length must be finite and > 0 s");
  }
  if (!std::isfinite(q_rule_tolerance) || q_rule_tolerance < 0.0) {
    return MakeError("the period-count rule tolerance must be finite and >= 0");
  }
  if (!std::isfinite(q_rule_extra_pair_factor) || q_rule_extra_pair_factor < 0.0) {
    return MakeError("the period-count rule extra pair factor must be finite and >= 0");
  }
  if (!std::isfinite(lead_in_speed) || lead_in_speed < 0.0 || lead_in_speed >= 1.0) {
    return MakeError("the lead-in speed must be at least 0 and below 1, got " +
                     FormatNumber(lead_in_speed));
  }
  if (!std::isfinite(step_weight) || step_weight < 0.0) {
    return MakeError("the step weight must be finite and >= 0");
  }
  if (thread_count < 1) return MakeError("the thread count must be at least 1");
  if (decimation < 0) return MakeError("the decimation factor must be >= 0 (0 = automatic)");
  return Status::Ok();
}

namespace {

// SegmentationSettings::step_weight: phi = z-scored heights and vertical velocities of both feet.
void AddStepStateTerm(const Eigen::MatrixXd& foot_heights, double weight,
                      internal::DistanceTable& table) {
  const int n = static_cast<int>(foot_heights.rows());
  Eigen::MatrixXd phi(n, 4);
  for (int t = 0; t < n; ++t) {
    const int before = std::max(0, t - 1), after = std::min(n - 1, t + 1);
    for (int side = 0; side < 2; ++side) {
      phi(t, side) = foot_heights(t, side);
      phi(t, 2 + side) =
          (foot_heights(after, side) - foot_heights(before, side)) / std::max(1, after - before);
    }
  }
  for (int c = 0; c < 4; ++c) {
    const double mean = phi.col(c).mean();
    const double sd = std::sqrt((phi.col(c).array() - mean).square().mean());
    // A foot that never moves carries no step state.
    phi.col(c) =
        sd > 1e-9 ? Eigen::VectorXd((phi.col(c).array() - mean) / sd) : Eigen::VectorXd::Zero(n);
  }
  // Median of the finite distances (a sample of at most ~100k, the table can hold millions).
  std::vector<float> sample;
  const size_t stride = std::max<size_t>(1, table.values.size() / 100000);
  for (size_t i = 0; i < table.values.size(); i += stride) {
    if (std::isfinite(table.values[i])) sample.push_back(table.values[i]);
  }
  if (sample.empty()) return;
  std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2),
                   sample.end());
  const double scale = weight * static_cast<double>(sample[sample.size() / 2]) / 8.0 * 0.5;
  const int range = table.range;
  std::vector<float> left(static_cast<size_t>(range)), right(static_cast<size_t>(range));
  for (int b = table.first_b; b < table.first_b + table.b_count; ++b) {
    float* block = table.values.data() + static_cast<size_t>(b - table.first_b) * range * range;
    for (int i = 0; i < range; ++i) {
      const int a = b - (table.min_length + i);
      // c = n is the clip end: its state is that of the last frame.
      const int c = std::min(b + table.min_length + i, n - 1);
      left[static_cast<size_t>(i)] =
          a < 0 ? 0.0f : static_cast<float>(scale * (phi.row(a) - phi.row(b)).squaredNorm());
      right[static_cast<size_t>(i)] =
          static_cast<float>(scale * (phi.row(b) - phi.row(c)).squaredNorm());
    }
    for (int i = 0; i < range; ++i) {
      float* row = block + static_cast<size_t>(i) * range;
      for (int j = 0; j < range; ++j)
        row[j] += left[static_cast<size_t>(i)] + right[static_cast<size_t>(j)];
    }
  }
}

}  // namespace

namespace {

// SegmentationProblem::Build for valid settings.
Result<std::shared_ptr<SegmentationProblem::Data>> BuildData(const Clip& clip,
                                                             const SegmentationSettings& settings,
                                                             const TaskContext& ctx) {
  using Data = SegmentationProblem::Data;
  Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(clip, settings.signal);
  if (!signal) return signal.error();
  auto data = std::make_shared<Data>();
  const int factor =
      settings.decimation > 0
          ? settings.decimation
          : std::max(1, static_cast<int>(std::floor(clip.frame_rate_hz / 30.0 + 1e-6)));
  data->decimation = std::min(factor, std::max(1, clip.frame_count()));
  data->clip_frame_count = clip.frame_count();
  // End jumps (a T-pose frame) are lead-in and tail whenever the lead-in is trimmed at all.
  const MotionSpan jumps = settings.lead_in_speed > 0.0
                               ? WithoutEndJumps(*signal, clip.frame_rate_hz)
                               : MotionSpan{0, clip.frame_count()};
  if (data->decimation > 1) {
    // Box-filter and decimate: analysis frame r is the mean of clip frames [r f, r f + f).
    const int f = data->decimation;
    const Eigen::Index rows = signal->rows() / f;
    Eigen::MatrixXd reduced(rows, signal->cols());
    for (Eigen::Index r = 0; r < rows; ++r)
      reduced.row(r) = signal->middleRows(r * f, f).colwise().mean();
    signal = std::move(reduced);
  }
  const double analysis_rate_hz = clip.frame_rate_hz / data->decimation;
  const int n = static_cast<int>(signal->rows());
  data->frame_count = n;
  data->frame_rate_hz = analysis_rate_hz;
  data->free_start = settings.free_start;
  data->q_rule_tolerance = settings.q_rule_tolerance;
  data->q_rule_extra_pair_factor = settings.q_rule_extra_pair_factor;
  data->thread_count = settings.thread_count;
  const bool overridden = settings.periods.has_value() || settings.period_s.has_value();
  data->periods_overridden = overridden;
  // Foot heights for the step-state term.
  const FootJoints feet = FindFootJoints(clip.skeleton);
  const bool use_feet = settings.step_weight > 0.0 && feet.found() &&
                        settings.signal.up_axis >= 0 && settings.signal.up_axis <= 2 && n >= 2;
  const Eigen::MatrixXd foot_heights =
      use_feet ? FootHeights(clip, feet, settings.signal.up_axis, data->decimation)
               : Eigen::MatrixXd();
  Result<Spectrum> spectrum = EstimatePeriod(*signal, analysis_rate_hz, settings.period);
  if (spectrum) {
    data->spectrum = std::move(spectrum).value();
  } else if (!overridden) {
    return spectrum.error();
  } else {
    data->spectrum.frame_count = n;  // overrides work even when the band holds no peak
  }

  // The lead-in and tail where the dancer barely moves (lead_in_speed), with or without free start.
  MotionSpan span{0, n};
  if (settings.lead_in_speed > 0.0) {
    span = FindMotionSpan(*signal, analysis_rate_hz, settings.lead_in_speed);
    const int f = data->decimation;
    span.begin = std::max(span.begin, (jumps.begin + f - 1) / f);
    span.end = std::min(span.end, jumps.end / f);
    if (span.end <= span.begin) span = MotionSpan{0, n};
  }
  // p0, P^ and the candidate counts for a lead-in and tail; none feasible -> empty candidates.
  struct Plan {
    int lead_in = 0, tail = 0, p0 = 0, lmin = 0, lmax = 0, samples = 0;
    double nominal = 0.0;
    std::vector<int> candidates;
  };
  const auto plan = [&](int lead_in, int tail) {
    Plan out;
    out.lead_in = lead_in;
    out.tail = tail;
    const int active = n - lead_in - tail;
    const bool trimmed = lead_in > 0 || tail > 0;
    if (settings.periods) {
      out.p0 = *settings.periods;
      out.nominal = static_cast<double>(active) / out.p0;
    } else if (settings.period_s) {
      out.nominal = *settings.period_s * analysis_rate_hz;
      out.p0 = static_cast<int>(std::lround(active / out.nominal));
    } else {
      out.nominal = data->spectrum.nominal_period_frames;
      out.p0 =
          trimmed ? static_cast<int>(std::lround(active / out.nominal)) : data->spectrum.peak_bin;
    }
    out.lmin = static_cast<int>(std::floor((1.0 - settings.tolerance) * out.nominal));
    out.lmax = static_cast<int>(std::ceil((1.0 + settings.tolerance) * out.nominal));
    out.samples = static_cast<int>(std::lround(out.nominal));
    const std::vector<int> tried = settings.periods
                                       ? std::vector<int>{out.p0}
                                       : std::vector<int>{out.p0 - 1, out.p0, out.p0 + 1};
    const Ends ends = EndRanges(n, out.lmax, settings.free_start, lead_in, tail);
    for (int q : tried) {
      if (out.lmin >= 2 && Feasible(q, out.lmin, out.lmax, ends)) out.candidates.push_back(q);
    }
    return out;
  };
  Plan chosen = plan(span.begin, n - span.end);
  if (chosen.candidates.empty() && (chosen.lead_in > 0 || chosen.tail > 0)) chosen = plan(0, 0);
  const double nominal = chosen.nominal;
  const int lmin = chosen.lmin, lmax = chosen.lmax, samples = chosen.samples;
  if (lmin < 2 || samples < 2) {
    return MakeError("the period is too short: " + FormatNumber(nominal) +
                     " frames (segments need at least 2 frames)");
  }
  if (lmax - lmin + 1 > 255) {
    return MakeError("the period is too long for the tolerance: " +
                     std::to_string(lmax - lmin + 1) + " candidate lengths (at most 255)");
  }
  if (overridden && 2 * lmin > n) {
    return MakeError("the period override does not fit: the clip (" + std::to_string(n) +
                     " frames) is shorter than two periods of at least " + std::to_string(lmin) +
                     " frames");
  }
  data->nominal_period_frames = nominal;
  data->min_length = lmin;
  data->max_length = lmax;
  data->resample_length = settings.distance == SegmentDistance::kResample ? samples : 0;
  data->lead_in = chosen.lead_in;
  data->tail = chosen.tail;
  data->candidates = chosen.candidates;
  if (data->candidates.empty()) {
    return MakeError(
        std::string(overridden ? "the period override does not fit: " : "infeasible bounds: ") +
        BoundsText(chosen.p0, lmin, lmax, n));
  }
  internal::DistanceTableSpec spec;
  spec.min_length = lmin;
  spec.max_length = lmax;
  spec.resample_length = samples;
  spec.distance = settings.distance;
  spec.thread_count = settings.thread_count;
  Result<internal::DistanceTable> table = BuildDistanceTable(*signal, spec, ctx);
  if (!table) return table.error();
  data->table = std::move(table).value();
  if (use_feet) AddStepStateTerm(foot_heights, settings.step_weight, data->table);
  // The spectrum reports periods in clip frames (bins are cycles per clip whatever the rate).
  data->spectrum.nominal_period_frames *= data->decimation;
  for (SpectralPeak& peak : data->spectrum.alternatives) peak.period_frames *= data->decimation;
  ctx.Report(1.0);
  return data;
}

}  // namespace

Result<SegmentationProblem> SegmentationProblem::Build(const Clip& clip,
                                                       const SegmentationSettings& settings,
                                                       const TaskContext& ctx) {
  if (Status s = settings.Validate(); !s) return s.error();
  // Out of memory is an answer for the user (a take too long for this machine), not a crash.
  try {
    Result<std::shared_ptr<Data>> data = BuildData(clip, settings, ctx);
    if (!data) return data.error();
    SegmentationProblem problem;
    problem.data_ = std::move(data).value();
    return problem;
  } catch (const std::bad_alloc&) {
    return internal::OutOfMemoryError(clip.frame_count());
  }
}

namespace internal {

Error OutOfMemoryError(int clip_frames) {
  return MakeError("not enough memory to segment " + std::to_string(clip_frames) +
                   " frames; close other programs or segment a shorter part of the take");
}

Result<std::vector<int>> AnalysisPins(const SegmentationProblem::Data& d,
                                      const std::vector<int>& pinned_frames,
                                      std::vector<int>& clip_pins) {
  clip_pins = pinned_frames;
  std::sort(clip_pins.begin(), clip_pins.end());
  clip_pins.erase(std::unique(clip_pins.begin(), clip_pins.end()), clip_pins.end());
  std::vector<int> pins;
  for (int pin : clip_pins) {
    if (pin < 0 || pin > d.clip_frame_count) {
      return MakeError("pinned frame " + std::to_string(pin) + " is outside the clip (0 to " +
                       std::to_string(d.clip_frame_count) + ")");
    }
    pins.push_back(std::min(
        d.frame_count, static_cast<int>(std::lround(static_cast<double>(pin) / d.decimation))));
  }
  pins.erase(std::unique(pins.begin(), pins.end()), pins.end());
  return pins;
}

PinRule RuleOf(const SegmentationProblem::Data& d, const std::vector<int>& candidates) {
  PinRule rule;
  rule.frame_count = d.frame_count;
  rule.clip_frame_count = d.clip_frame_count;
  rule.decimation = d.decimation;
  rule.min_length = d.min_length;
  rule.max_length = d.max_length;
  rule.free_start = d.free_start;
  rule.lead_in = d.lead_in;
  rule.tail = d.tail;
  rule.periods = candidates;
  return rule;
}

Status CheckPins(const SegmentationProblem::Data& d, const std::vector<int>& candidates,
                 const std::vector<int>& clip_pins) {
  const PinRule rule = RuleOf(d, candidates);
  const PinVerdict verdict = CheckPinFeasibility(rule, clip_pins);
  if (verdict.feasible()) return Status::Ok();
  return MakeError(PinVerdictMessage(rule, verdict));
}

Result<std::vector<int>> SolveCandidates(const SegmentationProblem::Data& d,
                                         std::optional<int> periods) {
  if (!periods) return d.candidates;
  if (!Feasible(*periods, d.min_length, d.max_length, EndRanges(d))) {
    return MakeError("the period override does not fit: " +
                     BoundsText(*periods, d.min_length, d.max_length, d.frame_count));
  }
  return std::vector<int>{*periods};
}

Result<Segmentation> FinishSolve(const SegmentationProblem::Data& d,
                                 const std::vector<int>& candidates, std::vector<SearchResult> all,
                                 const std::vector<int>& pins, const std::vector<int>& clip_pins) {
  const int n = d.frame_count;
  const int f = d.decimation;
  const auto pair_terms = [&](const SearchResult& r) {
    std::vector<double> terms;
    for (size_t k = 1; k + 1 < r.boundaries.size(); ++k) {
      terms.push_back(d.table.Distance(r.boundaries[k - 1], r.boundaries[k], r.boundaries[k + 1]));
    }
    return terms;
  };
  Segmentation out;
  std::vector<SearchResult> results;
  for (size_t c = 0; c < candidates.size() && c < all.size(); ++c) {
    if (!all[c].feasible) continue;
    double energy = 0.0;
    for (double term : pair_terms(all[c])) energy += term;
    all[c].energy = energy;
    out.candidate_periods_tried.push_back(candidates[c]);
    out.candidate_mean_energies.push_back(energy / (candidates[c] - 1));
    results.push_back(std::move(all[c]));
  }
  if (results.empty()) {
    // The rule refuses before any search; a search finding nothing where it allows one is a bug,
    // still reported with the rule's sentence.
    const PinRule rule = RuleOf(d, candidates);
    PinVerdict verdict = CheckPinFeasibility(rule, clip_pins);
    if (verdict.feasible()) {
      verdict.code =
          pins.empty() ? PinVerdict::Code::kBoundsInfeasible : PinVerdict::Code::kNoBoundarySet;
    }
    return MakeError(PinVerdictMessage(rule, verdict));
  }
  // p-1/p/p+1 rule (see SegmentationSettings::q_rule_tolerance): start from the smallest q; a
  // larger q replaces the current choice only when its mean pair energy is within the tolerance of
  // the smallest AND the pairs it adds cost no more than the current choice's median pair energy
  // (times q_rule_extra_pair_factor). The mean alone barely moves when one bad extra pair (a
  // lead-in cut into a period of its own) is spread over many periods.
  const double smallest =
      *std::min_element(out.candidate_mean_energies.begin(), out.candidate_mean_energies.end());
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const auto near_best = [&](size_t c) {
    return out.candidate_mean_energies[c] <= smallest * (1.0 + d.q_rule_tolerance) + 1e-12;
  };
  size_t chosen = 0;
  for (size_t c = 0; c < results.size(); ++c) {
    if (near_best(c)) {
      chosen = c;
      break;
    }
  }
  for (size_t c = chosen + 1; c < results.size(); ++c) {
    if (!near_best(c)) continue;
    const double added = results[c].energy - results[chosen].energy;
    const int extra =
        static_cast<int>(results[c].boundaries.size() - results[chosen].boundaries.size());
    const double typical = median(pair_terms(results[chosen]));
    if (added <= extra * typical * d.q_rule_extra_pair_factor + 1e-12) chosen = c;
  }
  const SearchResult& best = results[chosen];
  out.boundaries = best.boundaries;
  out.periods = static_cast<int>(best.boundaries.size()) - 1;
  out.pair_energies = pair_terms(best);
  out.energy = best.energy;
  if (f > 1) {
    // Back to clip frames: pins exactly, the clip end exactly, the rest scaled.
    for (int& b : out.boundaries) {
      const int analysis = b;
      b = analysis == n ? d.clip_frame_count : analysis * f;
      for (int pin : clip_pins) {
        if (std::lround(static_cast<double>(pin) / f) == analysis) b = pin;
      }
    }
  }
  out.nominal_period_frames = d.nominal_period_frames * f;
  out.min_length = d.min_length * f;
  out.max_length = d.max_length * f;
  out.resample_length = d.resample_length;
  out.decimation = f;
  out.candidate_periods = d.candidates;
  out.lead_in_frames = d.lead_in * f;
  out.tail_frames = d.tail > 0 ? d.clip_frame_count - (n - d.tail) * f : 0;
  out.spectrum = d.spectrum;
  return out;
}

}  // namespace internal

Result<Segmentation> SegmentationProblem::Solve(const std::vector<int>& pinned_frames,
                                                std::optional<int> periods,
                                                const TaskContext& ctx) const {
  try {
    return SolveUnchecked(pinned_frames, periods, ctx);
  } catch (const std::bad_alloc&) {
    return internal::OutOfMemoryError(data_->clip_frame_count);
  }
}

Result<Segmentation> SegmentationProblem::SolveUnchecked(const std::vector<int>& pinned_frames,
                                                         std::optional<int> periods,
                                                         const TaskContext& ctx) const {
  const Data& d = *data_;
  std::vector<int> clip_pins;
  Result<std::vector<int>> pins = internal::AnalysisPins(d, pinned_frames, clip_pins);
  if (!pins) return pins.error();
  Result<std::vector<int>> candidates = internal::SolveCandidates(d, periods);
  if (!candidates) return candidates.error();
  if (Status s = internal::CheckPins(d, *candidates, clip_pins); !s) return s.error();
  const PinRule rule = internal::RuleOf(d, *candidates);
  std::vector<SearchResult> results;
  for (size_t c = 0; c < candidates->size(); ++c) {
    const TaskContext sub = ctx.Sub(static_cast<double>(c) / candidates->size(),
                                    static_cast<double>(c + 1) / candidates->size());
    if (!PinsFeasible(rule, *pins, (*candidates)[c])) {
      results.emplace_back();  // the rule's verdict: no search
      continue;
    }
    Result<SearchResult> r = internal::FullSearch(d, (*candidates)[c], *pins, sub);
    if (!r) return r.error();
    results.push_back(std::move(r).value());
  }
  Result<Segmentation> out =
      internal::FinishSolve(d, *candidates, std::move(results), *pins, clip_pins);
  if (out) ctx.Report(1.0);
  return out;
}

double SegmentationProblem::Distance(int a, int b, int c) const {
  return data_->table.Distance(a, b, c);
}
int SegmentationProblem::decimation() const { return data_->decimation; }
int SegmentationProblem::frame_count() const { return data_->frame_count; }
int SegmentationProblem::min_length() const { return data_->min_length; }
int SegmentationProblem::max_length() const { return data_->max_length; }
int SegmentationProblem::resample_length() const { return data_->resample_length; }
double SegmentationProblem::nominal_period_frames() const { return data_->nominal_period_frames; }
bool SegmentationProblem::free_start() const { return data_->free_start; }
int SegmentationProblem::lead_in() const { return data_->lead_in; }
int SegmentationProblem::tail() const { return data_->tail; }
const Spectrum& SegmentationProblem::spectrum() const { return data_->spectrum; }
const std::vector<int>& SegmentationProblem::candidate_periods() const { return data_->candidates; }
std::size_t SegmentationProblem::table_bytes() const {
  return data_->table.values.size() * sizeof(float);
}

Result<Segmentation> SegmentClip(const Clip& clip, const SegmentationSettings& settings,
                                 const TaskContext& ctx) {
  Result<SegmentationProblem> problem =
      SegmentationProblem::Build(clip, settings, ctx.Sub(0.0, 0.9));
  if (!problem) return problem.error();
  return problem->Solve(settings.pinned_frames, std::nullopt, ctx.Sub(0.9, 1.0));
}

Result<std::vector<Segmentation>> SegmentClips(const std::vector<Clip>& clips,
                                               const SegmentationSettings& settings,
                                               const TaskContext& ctx) {
  std::vector<Segmentation> out;
  for (size_t i = 0; i < clips.size(); ++i) {
    const TaskContext sub =
        ctx.Sub(static_cast<double>(i) / clips.size(), static_cast<double>(i + 1) / clips.size());
    Result<Segmentation> s = SegmentClip(clips[i], settings, sub);
    if (!s) {
      if (IsCancelledError(s.error())) return s.error();
      const std::string name =
          clips[i].name.empty() ? "take " + std::to_string(i + 1) : clips[i].name;
      return MakeError(name + ": " + s.error().message);
    }
    out.push_back(std::move(s).value());
  }
  return out;
}

}  // namespace choros
