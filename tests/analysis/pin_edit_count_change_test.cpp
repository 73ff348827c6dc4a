// PinEditSolver when a drag moves a period count off its tables' middle penalty (the hull edges
// next to the count move past it): answered by the tables' other penalties, another count's
// tables, a warm-started hull walk or the full search, and every answer must equal
// SegmentationProblem::Solve on the same pins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/analysis/pin_edits.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

std::string Names(const std::vector<int>& pins) {
  std::string s = "{";
  for (size_t i = 0; i < pins.size(); ++i) s += (i ? ", " : "") + std::to_string(pins[i]);
  return s + "}";
}

// Random drags (a new pin or a base pin moved over +-1.5 periods in random steps, the base kept
// through each drag as the editor does, some drags committed by a rebase) on noisy synthetic takes,
// tiled and free start, the rule's three counts and one fixed count: each position's answer has the
// full search's period count and energy and holds every pin. The count-change path must be taken
// (some counts moved off their middle penalty, some answered by a walk) and the full search must
// stay rare.
TEST(PinEditCountChange, RandomDragsMatchTheFullSearch) {
  std::mt19937 rng(20261220);
  PinEditStats total;
  int positions = 0, drags = 0;
  for (const unsigned seed : {3u, 11u}) {
    testing::SyntheticDanceSettings ds;
    ds.seed = seed;
    ds.periods = 60;
    ds.period_s = 1.0;
    ds.joint_count = 8;
    ds.noise_deg = 2.0;
    ds.period_jitter = 0.06;
    const testing::SyntheticDance dance = testing::MakeSyntheticDance(ds);
    for (const bool free_start : {false, true}) {
      SegmentationSettings settings;
      settings.free_start = free_start;
      Result<SegmentationProblem> problem = SegmentationProblem::Build(dance.clip, settings);
      ASSERT_TRUE(problem.ok()) << problem.error().message;
      Result<Segmentation> unpinned = problem->Solve({});
      ASSERT_TRUE(unpinned.ok()) << unpinned.error().message;
      const std::vector<int>& b = unpinned->boundaries;
      const int last = static_cast<int>(b.size()) - 2;
      const int period = static_cast<int>(std::lround(unpinned->nominal_period_frames));
      std::uniform_int_distribution<int> boundary(2, last - 1), jitter(-4, 4), step(3, 9);
      for (const std::optional<int> periods :
           {std::optional<int>(), std::optional<int>(unpinned->periods)}) {
        std::vector<int> base = {b[static_cast<size_t>(boundary(rng))] + jitter(rng),
                                 b[static_cast<size_t>(boundary(rng))] + jitter(rng)};
        std::sort(base.begin(), base.end());
        base.erase(std::unique(base.begin(), base.end()), base.end());
        PinEditSettings pe;
        pe.periods = periods;
        Result<PinEditSolver> solver = PinEditSolver::Build(*problem, base, pe);
        ASSERT_TRUE(solver.ok()) << solver.error().message;
        for (int drag = 0; drag < 6; ++drag) {
          ++drags;
          // Drag a base pin (odd drags) or a new pin placed near a boundary.
          const bool move = drag % 2 == 1 && !base.empty();
          const size_t moved = move ? rng() % base.size() : 0;
          const int start =
              move ? base[moved] : b[static_cast<size_t>(boundary(rng))] + jitter(rng);
          const int direction = rng() % 2 == 0 ? 1 : -1;
          std::vector<int> pins, dropped;  // dropped: the last position the solver could satisfy
          for (int offset = 0; std::abs(offset) <= 3 * period / 2;
               offset += direction * step(rng)) {
            pins = base;
            const int frame = std::clamp(start + offset, 0, problem->frame_count());
            if (move) {
              pins[moved] = frame;
            } else {
              pins.push_back(frame);
            }
            std::sort(pins.begin(), pins.end());
            pins.erase(std::unique(pins.begin(), pins.end()), pins.end());
            const std::string where = "seed " + std::to_string(seed) + (free_start ? " free" : "") +
                                      (periods ? " fixed" : " rule") + " base " + Names(base) +
                                      " pins " + Names(pins);
            Result<Segmentation> full = problem->Solve(pins, periods);
            PinEditStats stats;
            Result<Segmentation> fast = solver->Solve(pins, {}, &stats);
            ++positions;
            total.local += stats.local;
            total.walked += stats.walked;
            total.full += stats.full;
            total.moved += stats.moved;
            ASSERT_EQ(full.ok(), fast.ok())
                << where << ": " << (full.ok() ? fast.error().message : full.error().message);
            if (!full.ok()) {
              EXPECT_EQ(fast.error().message, full.error().message) << where;
              continue;
            }
            dropped = pins;
            EXPECT_EQ(fast->periods, full->periods) << where;
            EXPECT_NEAR(fast->energy, full->energy, 1e-9 * (1.0 + full->energy)) << where;
            EXPECT_EQ(fast->candidate_periods_tried, full->candidate_periods_tried) << where;
            for (const int pin : pins) {
              EXPECT_NE(std::find(fast->boundaries.begin(), fast->boundaries.end(), pin),
                        fast->boundaries.end())
                  << where << ": pin " << pin << " is not a boundary";
            }
          }
          // Every other drag is committed: the tables move to its last feasible position (the
          // editor refuses a drop that cannot be satisfied).
          if (drag % 2 == 0 && !dropped.empty()) {
            ASSERT_TRUE(solver->Rebase(dropped).ok()) << "rebase on " << Names(dropped);
            base = solver->base_pins();
          }
        }
      }
    }
  }
  const std::string counts =
      std::to_string(total.local) + " local, " + std::to_string(total.walked) + " walked, " +
      std::to_string(total.full) + " full, " + std::to_string(total.moved) + " moved, " +
      std::to_string(positions) + " positions in " + std::to_string(drags) + " drags";
  EXPECT_GT(positions, 300) << counts;
  // The count-change path is taken, walks included; with feasible bases the full search is rare
  // (none on these takes when this was written: 637 local, 97 walked, 160 moved).
  EXPECT_GT(total.moved, 10) << counts;
  EXPECT_GT(total.walked, 0) << counts;
  EXPECT_LE(100 * total.full, total.local + total.walked) << counts;
  RecordProperty("answers", counts);
}

}  // namespace
}  // namespace choros
