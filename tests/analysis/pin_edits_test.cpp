#include "core/analysis/pin_edits.h"

#include <gtest/gtest.h>

#include <atomic>
#include <random>

#include "core/analysis/segmentation_reference.h"
#include "core/sample/sample_dance.h"
#include "tests/analysis/segmentation_brute_force.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

using testing::BruteForce;
using testing::MakeSyntheticDance;
using testing::SyntheticDance;
using testing::SyntheticDanceSettings;

constexpr double kInf = std::numeric_limits<double>::infinity();

SyntheticDance Dance(unsigned seed, int periods, double period_s, double noise_deg,
                     int joints = 4) {
  SyntheticDanceSettings s;
  s.seed = seed;
  s.periods = periods;
  s.period_s = period_s;
  s.noise_deg = noise_deg;  // noisy: many near-optimal boundary sets
  s.joint_count = joints;
  s.period_jitter = 0.08;
  return MakeSyntheticDance(s);
}

bool Contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// One random pin edit: add a frame, move a pin, or remove a pin (pins stay sorted and unique).
std::vector<int> RandomEdit(std::vector<int> pins, int frames, std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 2), frame(0, frames), shift(-40, 40);
  const int k = pins.empty() ? 0 : kind(rng);
  if (k == 0 || pins.size() < 1) {
    pins.push_back(frame(rng));
  } else {
    const size_t i = std::uniform_int_distribution<size_t>(0, pins.size() - 1)(rng);
    if (k == 1) {
      pins[i] = std::clamp(pins[i] + shift(rng), 0, frames);
    } else {
      pins.erase(pins.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  std::sort(pins.begin(), pins.end());
  pins.erase(std::unique(pins.begin(), pins.end()), pins.end());
  return pins;
}

// The solver's answer for `periods` periods equals the brute-force minimum (same feasibility).
void ExpectSameAsBruteForce(const SegmentationProblem& problem, const PinEditSolver& solver,
                            const std::vector<int>& pins, int periods, const std::string& where) {
  BruteForce brute{problem, periods, pins, kInf, {}};
  brute.Run();
  Result<Segmentation> fast = solver.Solve(pins);
  ASSERT_EQ(brute.best < kInf, fast.ok()) << where;
  if (fast.ok()) {
    EXPECT_NEAR(fast->energy, brute.best, 1e-9 * (1.0 + brute.best)) << where;
  }
}

// The solver's answer equals the full search's: same feasibility, same energy (to rounding), pins
// honoured, and the reported energy is that of the reported boundaries.
void ExpectSameAsFullSearch(const SegmentationProblem& problem, const PinEditSolver& solver,
                            const std::vector<int>& pins, std::optional<int> periods,
                            const std::string& where, int& feasible_cases) {
  Result<Segmentation> full = problem.Solve(pins, periods);
  Result<Segmentation> fast = solver.Solve(pins);
  ASSERT_EQ(full.ok(), fast.ok()) << where
                                  << (full.ok() ? fast.error().message : full.error().message);
  if (!full.ok()) {
    EXPECT_EQ(fast.error().message, full.error().message) << where;
    return;
  }
  ++feasible_cases;
  EXPECT_EQ(fast->periods, full->periods) << where;
  EXPECT_NEAR(fast->energy, full->energy, 1e-9 * (1.0 + full->energy)) << where;
  EXPECT_EQ(fast->candidate_periods_tried, full->candidate_periods_tried) << where;
  EXPECT_EQ(fast->candidate_periods, full->candidate_periods) << where;
  for (int pin : pins) EXPECT_TRUE(Contains(fast->boundaries, pin)) << where << " pin " << pin;
  double sum = 0.0;
  for (size_t k = 1; k + 1 < fast->boundaries.size(); ++k) {
    sum += problem.Distance(fast->boundaries[k - 1], fast->boundaries[k], fast->boundaries[k + 1]);
  }
  EXPECT_NEAR(sum, fast->energy, 1e-9 * (1.0 + sum)) << where;
}

TEST(PinEditSolver, RejectsInvalidSettingsAndPins) {
  const SyntheticDance dance = Dance(1, 5, 0.9, 2.0);
  SegmentationSettings settings;
  settings.period_s = 0.9;
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
  ASSERT_TRUE(problem.ok());
  PinEditSettings bad;
  bad.periods = 1;
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, {}, bad);
  ASSERT_FALSE(solver.ok());
  EXPECT_EQ(solver.error().message, "the period count must be at least 2, got 1");
  bad.periods = 40;
  solver = PinEditSolver::Build(*problem, {}, bad);
  ASSERT_FALSE(solver.ok());
  EXPECT_EQ(solver.error().message, problem->Solve({}, 40).error().message);
  solver = PinEditSolver::Build(*problem, {-3});
  ASSERT_FALSE(solver.ok());
  EXPECT_EQ(solver.error().message, "pinned frame -3 is outside the clip (0 to " +
                                        std::to_string(dance.clip.frame_count()) + ")");
  solver = PinEditSolver::Build(*problem, {});
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  Result<Segmentation> r = solver->Solve({dance.clip.frame_count() + 1});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, problem->Solve({dance.clip.frame_count() + 1}).error().message);
  // Infeasible pins: the same sentence as the full search.
  r = solver->Solve({40, 42});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, problem->Solve({40, 42}).error().message);
}

// Random small problems, random pin sets and random edit sequences: every answer equals the brute
// force minimum, the straightforward reference DP and the full search; with and without rebasing,
// both distances, free start, fixed and rule-chosen period counts, three random bases each.
TEST(PinEditSolver, MatchesBruteForceReferenceAndFullSearchUnderRandomEdits) {
  int feasible = 0, brute_checked = 0, reference_checked = 0;
  std::mt19937 rng(20261212);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const SyntheticDance dance = Dance(seed, 5, 0.9, 8.0);
    Result<Eigen::MatrixXd> signal = PrepareSegmentationSignal(dance.clip);
    ASSERT_TRUE(signal.ok());
    for (SegmentDistance distance : {SegmentDistance::kResample, SegmentDistance::kLag}) {
      for (bool free_start : {false, true}) {
        SegmentationSettings settings;
        settings.distance = distance;
        settings.free_start = free_start;
        settings.period_s = 0.9;
        Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
        ASSERT_TRUE(problem.ok()) << problem.error().message;
        const int n = problem->frame_count();
        for (int round = 0; round < 3; ++round) {
          for (std::optional<int> periods : {std::optional<int>(), std::optional<int>(5)}) {
            PinEditSettings pe;
            pe.periods = periods;
            std::vector<int> pins = RandomEdit({}, n, rng);
            Result<PinEditSolver> solver = PinEditSolver::Build(*problem, pins, pe);
            ASSERT_TRUE(solver.ok()) << solver.error().message;
            for (int step = 0; step < 12; ++step) {
              const std::string where = "seed " + std::to_string(seed) + " free " +
                                        std::to_string(free_start) + " round " +
                                        std::to_string(round) + " step " + std::to_string(step);
              const std::vector<int> edited = RandomEdit(pins, n, rng);
              ExpectSameAsFullSearch(*problem, *solver, edited, periods, where, feasible);
              if (periods && step % 3 == 0) {
                ExpectSameAsBruteForce(*problem, *solver, edited, *periods, where);
                ++brute_checked;
              }
              if (periods && step % 4 == 1) {
                ReferenceProblem ref;
                ref.periods = *periods;
                ref.min_length = problem->min_length();
                ref.max_length = problem->max_length();
                ref.resample_length =
                    static_cast<int>(std::lround(problem->nominal_period_frames()));
                ref.distance = distance;
                ref.free_start = free_start;
                ref.lead_in = problem->lead_in();
                ref.tail = problem->tail();
                ref.pinned_frames = edited;
                const ReferenceResult expected = ReferenceSegment(*signal, ref);
                Result<Segmentation> fast = solver->Solve(edited);
                ASSERT_EQ(expected.feasible, fast.ok()) << where;
                if (fast.ok()) {
                  EXPECT_NEAR(fast->energy, expected.energy, 1e-4 * (1.0 + expected.energy))
                      << where;
                }
                ++reference_checked;
              }
              // Half of the edits are committed (rebase), the others stay edits of an older base.
              if (step % 2 == 1) {
                ASSERT_TRUE(solver->Rebase(edited).ok());
                EXPECT_EQ(solver->base_pins(), edited);
                ExpectSameAsFullSearch(*problem, *solver, edited, periods, where + " rebased",
                                       feasible);
              }
              pins = edited;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(feasible, 300);
  EXPECT_GT(brute_checked, 50);
  EXPECT_GT(reference_checked, 40);
}

// Free start with a trimmed lead-in and tail (SegmentationSettings::lead_in_speed): the b_0 and b_p
// windows move inward; random edits, pins in the lead-in and tail included (refused with the same
// sentence as the full search), equal the full search and brute force.
TEST(PinEditSolver, MatchesFullSearchWithATrimmedLeadInAndTail) {
  int feasible = 0, refused = 0, brute_checked = 0;
  std::mt19937 rng(20261218);
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const SyntheticDance dance = testing::SmallDanceWithLeadInAndTail(seed);
    for (SegmentDistance distance : {SegmentDistance::kResample, SegmentDistance::kLag}) {
      SegmentationSettings settings;
      settings.distance = distance;
      settings.free_start = true;
      settings.period_s = 0.9;
      Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
      ASSERT_TRUE(problem.ok()) << problem.error().message;
      ASSERT_GT(problem->lead_in(), 0);
      ASSERT_GT(problem->tail(), 0);
      const int n = problem->frame_count();
      for (std::optional<int> periods : {std::optional<int>(), std::optional<int>(4)}) {
        PinEditSettings pe;
        pe.periods = periods;
        std::vector<int> pins;
        Result<PinEditSolver> solver = PinEditSolver::Build(*problem, pins, pe);
        ASSERT_TRUE(solver.ok()) << solver.error().message;
        for (int step = 0; step < 16; ++step) {
          const std::string where =
              "seed " + std::to_string(seed) + " step " + std::to_string(step);
          const std::vector<int> edited = RandomEdit(pins, n, rng);
          const int before = feasible;
          ExpectSameAsFullSearch(*problem, *solver, edited, periods, where, feasible);
          refused += feasible == before ? 1 : 0;
          if (periods && step % 4 == 0) {
            ExpectSameAsBruteForce(*problem, *solver, edited, *periods, where);
            ++brute_checked;
          }
          if (step % 2 == 1) {
            ASSERT_TRUE(solver->Rebase(edited).ok());
          }
          pins = edited;
        }
      }
    }
  }
  EXPECT_GT(feasible, 10);
  EXPECT_GT(refused, 5);
  EXPECT_GE(brute_checked, 8);
}

// The smallest period counts (2 and 3: one or two pairs, no inner backward layer) against brute
// force, every pin set of up to two pins on a grid.
TEST(PinEditSolver, SmallestPeriodCountsMatchBruteForce) {
  const SyntheticDance dance = Dance(5, 3, 0.9, 6.0);
  int counts_checked = 0;
  for (bool free_start : {false, true}) {
    SegmentationSettings settings;
    settings.free_start = free_start;
    settings.periods = 3;
    Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
    ASSERT_TRUE(problem.ok()) << problem.error().message;
    const int n = problem->frame_count();
    for (int q : {2, 3}) {
      if (!problem->Solve({}, q).ok()) continue;
      PinEditSettings pe;
      pe.periods = q;
      Result<PinEditSolver> solver = PinEditSolver::Build(*problem, {n / 2}, pe);
      ASSERT_TRUE(solver.ok()) << solver.error().message;
      int feasible = 0;
      for (int a = 0; a <= n; a += 7) {
        for (int b = a; b <= n; b += 11) {
          const std::vector<int> pins = a == b ? std::vector<int>{a} : std::vector<int>{a, b};
          BruteForce brute{*problem, q, pins, kInf, {}};
          brute.Run();
          Result<Segmentation> fast = solver->Solve(pins);
          ASSERT_EQ(brute.best < kInf, fast.ok()) << "q " << q << " pins " << a << " " << b;
          if (!fast.ok()) continue;
          ++feasible;
          EXPECT_NEAR(fast->energy, brute.best, 1e-9 * (1.0 + brute.best))
              << "q " << q << " pins " << a << " " << b;
        }
      }
      EXPECT_GT(feasible, 3) << "q " << q;
      ++counts_checked;
    }
  }
  EXPECT_GE(counts_checked, 3);
}

// A longer clip (40 periods), so solves run in the middle with several checkpoints on each side:
// drags of one pin over +-1.5 periods, added pins anywhere, removals, every answer against the full
// search, the base kept fixed through each drag as the editor does.
TEST(PinEditSolver, DragsAddsAndRemovalsOnALongerClipMatchTheFullSearch) {
  const SyntheticDance dance = Dance(9, 40, 1.0, 4.0, 6);
  for (bool free_start : {false, true}) {
    SegmentationSettings settings;
    settings.free_start = free_start;
    Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
    ASSERT_TRUE(problem.ok()) << problem.error().message;
    Result<Segmentation> unpinned = problem->Solve({});
    ASSERT_TRUE(unpinned.ok());
    const int p = unpinned->periods;
    const std::vector<int>& b = unpinned->boundaries;
    PinEditSettings pe;
    pe.periods = p;
    std::vector<int> pins = {b[10] + 3, b[25] - 2};
    Result<PinEditSolver> solver = PinEditSolver::Build(*problem, pins, pe);
    ASSERT_TRUE(solver.ok()) << solver.error().message;
    int feasible = 0;
    // Drag the second pin: the base (pins at drag start) stays, every position is one solve.
    for (int offset = -45; offset <= 45; offset += 5) {
      std::vector<int> dragged = {pins[0], pins[1] + offset};
      ExpectSameAsFullSearch(*problem, *solver, dragged, p, "drag " + std::to_string(offset),
                             feasible);
    }
    // Added pins across the whole clip, including near both ends.
    for (int frame : {1, 17, b[3] + 7, b[18] + 11, b[33] - 5, dance.clip.frame_count() - 9,
                      dance.clip.frame_count()}) {
      std::vector<int> added = pins;
      added.push_back(frame);
      ExpectSameAsFullSearch(*problem, *solver, added, p, "add " + std::to_string(frame), feasible);
    }
    // Removals and a far move.
    ExpectSameAsFullSearch(*problem, *solver, {pins[0]}, p, "remove second", feasible);
    ExpectSameAsFullSearch(*problem, *solver, {pins[1]}, p, "remove first", feasible);
    ExpectSameAsFullSearch(*problem, *solver, {}, p, "remove both", feasible);
    ExpectSameAsFullSearch(*problem, *solver, {pins[0], b[36] + 4}, p, "far move", feasible);
    EXPECT_GT(feasible, 25);
    // The rule-chosen count is kept exactly too (three tables).
    Result<PinEditSolver> rule = PinEditSolver::Build(*problem, pins);
    ASSERT_TRUE(rule.ok());
    EXPECT_EQ(rule->periods(), problem->candidate_periods());
    EXPECT_GT(rule->table_bytes(), solver->table_bytes());
    for (int offset : {-30, 0, 12, 40}) {
      ExpectSameAsFullSearch(*problem, *rule, {pins[0] + offset, pins[1]}, std::nullopt,
                             "rule " + std::to_string(offset), feasible);
      Result<Segmentation> full = problem->Solve({pins[0] + offset, pins[1]});
      Result<Segmentation> fast = rule->Solve({pins[0] + offset, pins[1]});
      ASSERT_TRUE(full.ok() && fast.ok());
      EXPECT_EQ(fast->boundaries, full->boundaries);
      EXPECT_EQ(fast->pair_energies.size(), full->pair_energies.size());
      EXPECT_EQ(fast->candidate_mean_energies.size(), full->candidate_mean_energies.size());
    }
  }
}

TEST(PinEditSolver, KeepsClipFramePinsOfDecimatedTakes) {
  SyntheticDanceSettings s;
  s.periods = 10;
  s.frame_rate_hz = 120.0;  // analysed at 30 fps (decimation 4)
  s.joint_count = 4;
  const SyntheticDance dance = MakeSyntheticDance(s);
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok());
  ASSERT_EQ(problem->decimation(), 4);
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, {});
  ASSERT_TRUE(solver.ok());
  for (const std::vector<int>& pins :
       {std::vector<int>{401}, std::vector<int>{401, 1203}, std::vector<int>{}}) {
    Result<Segmentation> full = problem->Solve(pins);
    Result<Segmentation> fast = solver->Solve(pins);
    ASSERT_TRUE(full.ok() && fast.ok());
    EXPECT_EQ(fast->boundaries, full->boundaries);
    EXPECT_EQ(fast->decimation, 4);
    for (int pin : pins) EXPECT_TRUE(Contains(fast->boundaries, pin));
  }
}

TEST(PinEditSolver, CancelledBuildFailsAndCancelledRebasesStayExact) {
  const SyntheticDance dance = Dance(4, 30, 1.0, 2.0);
  Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, {});
  ASSERT_TRUE(problem.ok());
  ASSERT_EQ(problem->candidate_periods().size(), 3u);
  std::atomic<bool> cancel{true};
  Result<PinEditSolver> cancelled =
      PinEditSolver::Build(*problem, {}, {}, TaskContext(&cancel, nullptr));
  ASSERT_FALSE(cancelled.ok());
  EXPECT_TRUE(IsCancelledError(cancelled.error()));
  cancel = false;
  std::vector<double> progress;
  Result<PinEditSolver> solver = PinEditSolver::Build(
      *problem, {}, {}, TaskContext(&cancel, [&](double f) { progress.push_back(f); }));
  ASSERT_TRUE(solver.ok());
  ASSERT_GT(progress.size(), 3u);
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  EXPECT_FALSE(solver->stale());
  const auto expect_exact = [&](const std::vector<int>& pins, const std::string& where) {
    Result<Segmentation> full = problem->Solve(pins);
    Result<Segmentation> fast = solver->Solve(pins);
    ASSERT_TRUE(full.ok() && fast.ok()) << where;
    EXPECT_EQ(fast->boundaries, full->boundaries) << where;
    EXPECT_EQ(fast->periods, full->periods) << where;
  };
  // Cancelled before it starts: nothing changes.
  cancel = true;
  Status rebase = solver->Rebase({200}, TaskContext(&cancel, nullptr));
  ASSERT_FALSE(rebase.ok());
  EXPECT_TRUE(IsCancelledError(rebase.error()));
  EXPECT_FALSE(solver->stale());
  EXPECT_TRUE(solver->base_pins().empty());
  expect_exact({200}, "cancelled before");
  // Cancelled inside the second period count's update: that table is stale (full search), the
  // first is on the new base, the third on the old one; every answer stays exact.
  cancel = false;
  int reports = 0;
  rebase = solver->Rebase({200}, TaskContext(&cancel, [&](double f) {
                            if (f > 0.34 && ++reports == 2) cancel = true;
                          }));
  ASSERT_FALSE(rebase.ok());
  EXPECT_TRUE(IsCancelledError(rebase.error()));
  EXPECT_TRUE(solver->stale());
  cancel = false;
  for (const std::vector<int>& pins : {std::vector<int>{200}, std::vector<int>{200, 420},
                                       std::vector<int>{}, std::vector<int>{77}}) {
    expect_exact(pins, "after a cancelled rebase, " + std::to_string(pins.size()) + " pins");
  }
  ASSERT_TRUE(solver->Rebase({200}).ok());
  EXPECT_FALSE(solver->stale());
  EXPECT_EQ(solver->base_pins(), std::vector<int>{200});
  expect_exact({200, 400}, "rebased");
}

// A long take (200 periods of the sample dance): drags of a pin over +-1 period and added pins in
// the middle are answered from the tables (the penalised optimum certified, no full search) with
// the full search's energies, and the tables grow linearly with the take (twice the frames, twice
// the bytes, where the layered tables grew fourfold).
TEST(PinEditSolver, LongTakeAnswersFromLinearTables) {
  std::vector<std::size_t> bytes;
  std::vector<int> frames;
  for (const int periods : {100, 200}) {
    SampleDanceSettings s;
    s.periods = periods;
    s.turn_deg_per_period = 0.0;
    Result<SampleDance> dance = GenerateSampleDance(s);
    ASSERT_TRUE(dance.ok());
    Result<SegmentationProblem> problem = SegmentationProblem::Build(dance->clip, {});
    ASSERT_TRUE(problem.ok()) << problem.error().message;
    Result<Segmentation> unpinned = problem->Solve({});
    ASSERT_TRUE(unpinned.ok());
    const std::vector<int>& b = unpinned->boundaries;
    const std::vector<int> base = {b[b.size() / 4] + 2};
    Result<PinEditSolver> solver = PinEditSolver::Build(*problem, base);
    ASSERT_TRUE(solver.ok()) << solver.error().message;
    bytes.push_back(solver->table_bytes());
    frames.push_back(problem->frame_count());
    if (periods != 200) continue;
    PinEditStats total;
    int feasible = 0;
    const int middle = b[b.size() / 2];
    for (int offset = -60; offset <= 60; offset += 6) {
      const std::vector<int> edit = {base[0], middle + offset};
      PinEditStats stats;
      Result<Segmentation> fast = solver->Solve(edit, {}, &stats);
      EXPECT_TRUE(fast.ok()) << offset;
      total.local += stats.local;
      total.full += stats.full;
      ExpectSameAsFullSearch(*problem, *solver, edit, std::nullopt,
                             "drag " + std::to_string(offset), feasible);
    }
    EXPECT_GT(feasible, 15);
    EXPECT_GE(total.local, 9 * total.full) << total.local << " local, " << total.full << " full";
  }
  ASSERT_EQ(bytes.size(), 2u);
  const double ratio = static_cast<double>(bytes[1]) / static_cast<double>(bytes[0]);
  const double frame_ratio = static_cast<double>(frames[1] + 1) / (frames[0] + 1);
  // Within 3 %: the values are kept at whole checkpoints (every 4 L_max frames), about 20 of them
  // at 100 periods.
  EXPECT_NEAR(ratio, frame_ratio, 0.03 * frame_ratio);
}

}  // namespace
}  // namespace choros
