#include "core/project/segmentation_cache.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace choros {

namespace {

std::vector<int> SortedUnique(std::vector<int> pins) {
  std::sort(pins.begin(), pins.end());
  pins.erase(std::unique(pins.begin(), pins.end()), pins.end());
  return pins;
}

}  // namespace

bool SameProblemSettings(const SegmentationSettings& a, const SegmentationSettings& b) {
  // Pins change the solve, not the problem (its distance table); every other field is compared by
  // the settings' operator==, so a new field can never let a stale table answer for it.
  SegmentationSettings a_problem = a;
  SegmentationSettings b_problem = b;
  a_problem.pinned_frames.clear();
  b_problem.pinned_frames.clear();
  return a_problem == b_problem;
}

SegmentationCache::SegmentationCache() : SegmentationCache(Options{}) {}

SegmentationCache::SegmentationCache(Options options) : options_(options) {}

SegmentationCache::Entry* SegmentationCache::Find(const Clip* take) {
  for (Entry& entry : entries_) {
    if (entry.take.get() == take) return &entry;
  }
  return nullptr;
}

const SegmentationCache::Entry* SegmentationCache::Find(const Clip* take) const {
  for (const Entry& entry : entries_) {
    if (entry.take.get() == take) return &entry;
  }
  return nullptr;
}

Result<Segmentation> SegmentationCache::Segment(const std::shared_ptr<const Clip>& take,
                                                const SegmentationSettings& settings,
                                                const TaskContext& task) {
  assert(take != nullptr);
  const std::vector<int>& pins = settings.pinned_frames;
  Entry* entry = Find(take.get());
  if (entry != nullptr && !SameProblemSettings(entry->settings, settings)) {
    entries_.erase(entries_.begin() + (entry - entries_.data()));  // frees the old table first
    entry = nullptr;
  }
  if (entry == nullptr) {
    // SegmentClip's own two steps, with its progress split.
    Result<SegmentationProblem> problem =
        SegmentationProblem::Build(*take, settings, task.Sub(0.0, 0.9));
    if (!problem) return problem.error();
    ++counters_.problem_builds;
    Entry made;
    made.take = take;
    made.settings = settings;
    made.settings.pinned_frames.clear();
    made.problem = std::move(problem).value();
    made.last_edit = ++edit_clock_;
    entries_.push_back(std::move(made));
    entry = &entries_.back();
    Result<Segmentation> result = entry->problem.Solve(pins, std::nullopt, task.Sub(0.9, 1.0));
    if (!result) return result.error();
    entry->last_pins = pins;
    entry->last_result = *result;
    return result;
  }
  if (entry->last_result && entry->last_pins == pins) {
    ++counters_.reused_results;
    task.Report(1.0);
    return *entry->last_result;
  }
  Result<Segmentation> result = [&]() -> Result<Segmentation> {
    if (entry->solver) {
      ++counters_.solver_solves;
      Result<Segmentation> solved = entry->solver->Solve(pins, task);
      if (solved) task.Report(1.0);
      return solved;
    }
    ++counters_.problem_solves;
    return entry->problem.Solve(pins, std::nullopt, task);
  }();
  if (!result) return result.error();
  entry->last_pins = pins;
  entry->last_result = *result;
  entry->last_edit = ++edit_clock_;
  entry->wants_solver = true;
  entry->rebase_failed = false;
  return result;
}

void SegmentationCache::Retain(const std::vector<std::shared_ptr<const Clip>>& takes) {
  std::erase_if(entries_, [&](const Entry& entry) {
    return std::none_of(takes.begin(), takes.end(),
                        [&](const std::shared_ptr<const Clip>& t) { return t == entry.take; });
  });
}

void SegmentationCache::Clear() { entries_.clear(); }

bool SegmentationCache::NeedsIdleWork(const Entry& entry) const {
  if (!options_.build_solvers) return false;
  if (!entry.solver) return entry.wants_solver;
  if (entry.rebase_failed) return false;
  return entry.solver->stale() || entry.solver->base_pins() != SortedUnique(entry.last_pins);
}

bool SegmentationCache::has_idle_work() const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& entry) { return NeedsIdleWork(entry); });
}

Status SegmentationCache::RunIdleStep(const TaskContext& task) {
  Entry* next = nullptr;
  for (Entry& entry : entries_) {
    if (NeedsIdleWork(entry) && (next == nullptr || entry.last_edit > next->last_edit)) {
      next = &entry;
    }
  }
  if (next == nullptr) return Status::Ok();
  if (task.Cancelled()) {
    ++counters_.cancelled_steps;
    return CancelledError();
  }
  if (!next->solver) {
    Result<PinEditSolver> solver = PinEditSolver::Build(next->problem, next->last_pins, {}, task);
    if (!solver) {
      if (IsCancelledError(solver.error())) {
        ++counters_.cancelled_steps;
        return solver.error();
      }
      ++counters_.failed_steps;
      next->wants_solver = false;  // pin edits of this take keep the full search
      return Status::Ok();
    }
    ++counters_.solver_builds;
    next->solver.emplace(std::move(solver).value());
    EvictSolvers(*next);
    return Status::Ok();
  }
  const Status rebased = next->solver->Rebase(next->last_pins, task);
  if (!rebased.ok()) {
    if (IsCancelledError(rebased.error())) {
      ++counters_.cancelled_steps;
      return rebased;
    }
    ++counters_.failed_steps;
    next->rebase_failed = true;  // the solver stays exact, only slower for far edits
    return Status::Ok();
  }
  ++counters_.rebases;
  return Status::Ok();
}

void SegmentationCache::EvictSolvers(const Entry& keep) {
  while (solver_bytes() > options_.max_solver_bytes) {
    Entry* oldest = nullptr;
    for (Entry& entry : entries_) {
      if (&entry == &keep || !entry.solver) continue;
      if (oldest == nullptr || entry.last_edit < oldest->last_edit) oldest = &entry;
    }
    if (oldest == nullptr) return;
    oldest->solver.reset();
    oldest->wants_solver = false;  // rebuilt after this take's next pin edit
  }
}

bool SegmentationCache::has_entry(const Clip* take) const { return Find(take) != nullptr; }

bool SegmentationCache::solver_ready(const Clip* take) const {
  const Entry* entry = Find(take);
  return entry != nullptr && entry->solver && !NeedsIdleWork(*entry);
}

std::size_t SegmentationCache::solver_bytes() const {
  std::size_t bytes = 0;
  for (const Entry& entry : entries_) {
    if (entry.solver) bytes += entry.solver->table_bytes();
  }
  return bytes;
}

}  // namespace choros
