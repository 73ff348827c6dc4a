#include "core/graph/cheapest_edges.h"

#include <algorithm>
#include <cmath>

namespace choros {
namespace {

// Rows between two looks at the cancel flag.
constexpr int kRowsPerCancelCheck = 64;

}  // namespace

CheapestEdges::CheapestEdges(const CostRows& rows, const std::vector<bool>& active,
                             const std::vector<std::vector<int>>& forbidden, int first_chunk,
                             const TaskContext& task)
    : rows_(rows),
      active_(active),
      forbidden_(forbidden),
      sources_(static_cast<std::size_t>(rows.size())),
      closed_(static_cast<std::size_t>(rows.size()), false),
      row_(rows.point_dimension() > 0 ? 0 : static_cast<std::size_t>(rows.size())) {
  const int n = rows.size();
  if (rows.point_dimension() > 0) index_ = std::make_unique<TargetIndex>(rows, active);
  for (int u = 0; u < n; ++u) {
    if (u % kRowsPerCancelCheck == 0 && task.Cancelled()) {
      cancelled_ = true;
      heap_ = {};
      return;
    }
    Source& source = sources_[static_cast<std::size_t>(u)];
    source.chunk = std::max(1, first_chunk);
    if (!active_[static_cast<std::size_t>(u)]) {
      source.dropped = true;
      continue;
    }
    Refill(u, nullptr);
    Queue(u);
  }
}

void CheapestEdges::Refill(int from, const Candidate* after) {
  Source& source = sources_[static_cast<std::size_t>(from)];
  static const std::vector<int> kNone;
  const std::vector<int>& forbidden =
      forbidden_.empty() ? kNone : forbidden_[static_cast<std::size_t>(from)];
  if (index_ != nullptr) {
    ++rows_computed_;
    source.exhausted = index_->Select(from, after, static_cast<std::size_t>(source.chunk),
                                      forbidden, source.buffer);
    for (const Candidate& c : source.buffer) {
      if (!std::isfinite(c.cost)) finite_ = false;
    }
    source.next = 0;
    source.chunk = 2 * source.chunk;
    return;
  }
  rows_.Row(from, row_.data());
  ++rows_computed_;
  const auto less = [](const Candidate& a, const Candidate& b) { return CheaperTarget(a, b); };
  auto next_forbidden = forbidden.begin();
  scratch_.clear();
  const int n = rows_.size();
  for (int v = 0; v < n; ++v) {
    const double cost = row_[static_cast<std::size_t>(v)];
    if (!std::isfinite(cost)) finite_ = false;
    while (next_forbidden != forbidden.end() && *next_forbidden < v) ++next_forbidden;
    if (next_forbidden != forbidden.end() && *next_forbidden == v) continue;
    if (!active_[static_cast<std::size_t>(v)] || closed_[static_cast<std::size_t>(v)]) continue;
    const Candidate candidate{cost, v};
    if (after != nullptr && !less(*after, candidate)) continue;
    scratch_.push_back(candidate);
  }
  const std::size_t chunk = static_cast<std::size_t>(source.chunk);
  source.exhausted = scratch_.size() <= chunk;
  if (!source.exhausted) {
    std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(chunk),
                     scratch_.end(), less);
    scratch_.resize(chunk);
  }
  std::sort(scratch_.begin(), scratch_.end(), less);
  source.buffer.assign(scratch_.begin(), scratch_.end());
  source.next = 0;
  source.chunk = 2 * source.chunk;
}

void CheapestEdges::Queue(int from) {
  const Source& source = sources_[static_cast<std::size_t>(from)];
  if (source.next < source.buffer.size()) {
    const Candidate& head = source.buffer[source.next];
    heap_.push({head.cost, from, head.to});
  }
}

void CheapestEdges::Advance(int from) {
  Source& source = sources_[static_cast<std::size_t>(from)];
  ++source.next;
  if (source.next == source.buffer.size() && !source.exhausted) {
    const Candidate last = source.buffer.back();
    Refill(from, &last);
  }
  if (source.next == source.buffer.size()) {
    source.buffer = {};
    source.next = 0;
    return;
  }
  Queue(from);
}

bool CheapestEdges::Next(CandidateEdge& edge) {
  if (pending_ >= 0) {
    if (!sources_[static_cast<std::size_t>(pending_)].dropped) Advance(pending_);
    pending_ = -1;
  }
  while (!heap_.empty()) {
    const CandidateEdge top = heap_.top();
    heap_.pop();
    if (sources_[static_cast<std::size_t>(top.from)].dropped) continue;
    if (closed_[static_cast<std::size_t>(top.to)]) {
      Advance(top.from);
      continue;
    }
    edge = top;
    pending_ = top.from;
    return true;
  }
  return false;
}

void CheapestEdges::Drop(int from) {
  Source& source = sources_[static_cast<std::size_t>(from)];
  source.dropped = true;
  source.buffer = {};
  source.next = 0;
}

void CheapestEdges::CloseTarget(int to) {
  closed_[static_cast<std::size_t>(to)] = true;
  if (index_ != nullptr) index_->Close(to);
}

}  // namespace choros
