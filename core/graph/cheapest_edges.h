// The candidate edges of a motion graph in ascending (W(u, v), u, v) order, as a stable sort of all
// n^2 ordered pairs gives them, without holding the n^2 pairs or the n x n cost matrix.
//
// Each source node u keeps the next few of its own candidates in (W, v) order, selected from its
// row of costs W(u, .) (twice as many at each refill, so a source read to depth k costs
// O(log k) rows), and a heap merges the sources. Memory: O(n * chunk) besides one row; time: one
// row per source to start, then O(log n) per candidate read. When W is a distance of points
// (CostRows::point_dimension), a refill asks a k-d tree of the targets (target_index.h) for the
// next few instead of reading a row: near-linear time when the cheap targets are few or copies. A
// source can be dropped once the caller needs none of its remaining candidates (a full out-degree),
// which frees its buffer, and a target closed once no edge into it is wanted (a full in-degree),
// which later refills skip.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <queue>
#include <vector>

#include "core/base/task.h"
#include "core/graph/target_index.h"

namespace choros {

// Rows of transition costs: W(u, v) for the n x n ordered pairs, computed on demand.
class CostRows {
 public:
  virtual ~CostRows() = default;
  [[nodiscard]] virtual int size() const = 0;
  // Writes W(u, v) for every v in [0, size()) to row[v].
  virtual void Row(int u, double* row) const = 0;
  [[nodiscard]] virtual double Cost(int u, int v) const = 0;
  // Optional: with a dimension above 0, W(u, v) is the Euclidean distance of SourcePoint(u) and
  // TargetPoint(v) (point_dimension() coordinates each), Cost computing it to within a relative
  // 1e-9 from the two points' values alone. Then refills search a k-d tree of the target points
  // (TargetIndex) instead of reading a whole row; otherwise every refill reads Row.
  [[nodiscard]] virtual int point_dimension() const { return 0; }
  [[nodiscard]] virtual const double* SourcePoint(int /*u*/) const { return nullptr; }
  [[nodiscard]] virtual const double* TargetPoint(int /*v*/) const { return nullptr; }
};

// The rows of a dense n x n matrix (borrowed).
class MatrixCostRows final : public CostRows {
 public:
  explicit MatrixCostRows(const Eigen::MatrixXd& costs) : costs_(costs) {}
  [[nodiscard]] int size() const override { return static_cast<int>(costs_.rows()); }
  void Row(int u, double* row) const override {
    for (int v = 0; v < size(); ++v) row[v] = costs_(u, v);
  }
  [[nodiscard]] double Cost(int u, int v) const override { return costs_(u, v); }

 private:
  const Eigen::MatrixXd& costs_;
};

struct CandidateEdge {
  double cost = 0.0;
  int from = 0;
  int to = 0;
};

// The order of the full sort: (cost, from, to) lexicographically, with operator< on the costs.
[[nodiscard]] inline bool CheaperEdge(const CandidateEdge& a, const CandidateEdge& b) {
  if (a.cost < b.cost) return true;
  if (b.cost < a.cost) return false;
  if (a.from != b.from) return a.from < b.from;
  return a.to < b.to;
}

class CheapestEdges {
 public:
  // Candidates u->v with active[u], active[v] and v not in forbidden[u] (each list ascending);
  // forbidden may be empty (nothing forbidden). Computes one row per active source; stops early
  // when `task` is cancelled (then cancelled() is true and the order is incomplete).
  // `rows` is borrowed for the lifetime of this object.
  CheapestEdges(const CostRows& rows, const std::vector<bool>& active,
                const std::vector<std::vector<int>>& forbidden, int first_chunk,
                const TaskContext& task);

  // The next candidate in order; false when none is left (or the order was cancelled).
  bool Next(CandidateEdge& edge);
  // No further candidate from `from`, or into `to` (those already returned stay returned).
  void Drop(int from);
  void CloseTarget(int to);

  // Whether every cost read so far was finite.
  [[nodiscard]] bool finite() const { return finite_; }
  [[nodiscard]] bool cancelled() const { return cancelled_; }
  // Rows computed so far (starts and refills), for tests and benchmarks.
  [[nodiscard]] std::size_t rows_computed() const { return rows_computed_; }

 private:
  using Candidate = RankedTarget;
  struct Source {
    std::vector<Candidate> buffer;  // ascending (cost, to), from `next` on not yet returned
    std::size_t next = 0;
    int chunk = 0;           // how many the next refill selects
    bool exhausted = false;  // no candidate beyond `buffer`
    bool dropped = false;
  };
  struct Later {
    bool operator()(const CandidateEdge& a, const CandidateEdge& b) const {
      return CheaperEdge(b, a);
    }
  };

  // Refills `from`'s buffer with the candidates after `after` (all of them when null): from the
  // k-d tree with points, else from the source's row.
  void Refill(int from, const Candidate* after);
  // Moves `from` past its returned head and queues its next candidate, if any.
  void Advance(int from);
  void Queue(int from);

  const CostRows& rows_;
  const std::vector<bool> active_;
  const std::vector<std::vector<int>> forbidden_;
  std::vector<Source> sources_;
  std::vector<bool> closed_;  // per target
  std::priority_queue<CandidateEdge, std::vector<CandidateEdge>, Later> heap_;
  std::vector<double> row_;
  std::vector<Candidate> scratch_;
  std::unique_ptr<TargetIndex> index_;  // with points: the open targets, closed ones removed
  int pending_ = -1;  // source of the candidate Next returned last, not yet advanced
  bool finite_ = true;
  bool cancelled_ = false;
  std::size_t rows_computed_ = 0;
};

}  // namespace choros
