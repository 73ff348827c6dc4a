// The whole synthesis pipeline: patterns -> motion graph -> snake walk -> assembly -> stitching ->
// metrics. One call for the CLI, the editor's background worker and the beat-sync stage.
#pragma once

#include <memory>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/graph/motion_graph.h"
#include "core/graph/pattern.h"
#include "core/synthesis/assembly.h"
#include "core/synthesis/contacts.h"
#include "core/synthesis/foot_lock.h"
#include "core/synthesis/loop.h"
#include "core/synthesis/metrics.h"
#include "core/synthesis/root_motion.h"
#include "core/synthesis/source_analysis.h"
#include "core/synthesis/stitching.h"
#include "core/synthesis/walk.h"

namespace choros {

struct SynthesisSettings {
  // Exactly this many frames (> 0); the last pattern is cut. A loop (walk.loop) lasts the nearest
  // length a closed walk of whole patterns reaches (Walk::frames), usually exactly this.
  int output_frames = 0;
  GraphSettings graph;
  GraphEdits edits;
  WalkSettings walk;
  AssemblySettings assembly;  // assembly.up_axis is overridden by graph.up_axis
  StitchSettings stitch;      // transitions, denoising, foot locking
  // Optional per-walk-entry lengths in frames (beat sync); entries beyond it keep their own length.
  std::vector<int> target_frames;
  // How the written dance carries its root motion (DanceAsWritten); Dance::clip keeps the hips'.
  RootMotion root_motion = RootMotion::kHips;
  [[nodiscard]] Status Validate() const;
  friend bool operator==(const SynthesisSettings&, const SynthesisSettings&) = default;
};

struct Dance {
  Clip clip;  // the synthesised motion, output_frames frames
  PatternSet patterns;
  MotionGraph graph;
  Walk walk;
  std::vector<int> seams;           // first output frame of every walk entry after the first
  std::vector<SourceSpan> entries;  // where every output frame comes from
  // Per foot (0 left, 1 right), per output frame: planted in the source frame it came from
  // (empty without foot contacts).
  std::array<std::vector<std::uint8_t>, 2> contacts;
  FootLockReport foot_lock;
  // The analysis of the takes the dance was made with: pass it to the next synthesis of the same
  // takes (an edit of the graph or the walk) to skip it.
  std::shared_ptr<const SourceAnalysis> sources;
  DanceMetrics metrics;
  // A loop (settings.walk.loop): the clip starts within the first pattern of the closed walk
  // (SnakeWalk's cycle) and ends just before the same source frame of it, so the last frame flows
  // into the first. `walk.patterns` is the cycle with its first pattern again at the end (its two
  // halves are the first and the last entry; walk.frames is the loop's length), and `loop` is
  // how the root moves per repetition.
  bool looped = false;
  LoopDisplacement loop;
};

// Runs every stage. A loop stitches the walk's cycle between copies of itself so that the seam
// back to its first pattern is made like the others (see Dance::looped). Progress: graph 0-5%,
// walk 5-10%, assembly and stitching 10-95%, metrics.
// Stitching: the seam transitions of settings.stitch.transition, then the optional denoiser, then
// foot locking (all three in stitching.h, transitions.h, foot_lock.h).
// `sources`: AnalyzeSources of the takes with the graph's up axis, or null to compute it (one that
// does not fit the takes is recomputed).
Result<Dance> SynthesizeDance(const std::vector<Clip>& takes,
                              const std::vector<std::vector<int>>& boundaries,
                              const SynthesisSettings& settings, const TaskContext& task,
                              std::shared_ptr<const SourceAnalysis> sources = nullptr);

// The dance as it is written to a file: Dance::clip with settings.root_motion applied
// (ApplyRootMotion), and the loop's displacement as that clip carries it (no travel in place).
struct WrittenDance {
  Clip clip;
  LoopDisplacement loop;  // meaningful when the dance is a loop
};
Result<WrittenDance> DanceAsWritten(const Dance& dance, const SynthesisSettings& settings);

// The stages after the pattern set, for callers that keep a PatternSet (and maybe a graph) alive.
Result<Dance> SynthesizeFromPatterns(PatternSet patterns, const SynthesisSettings& settings,
                                     const TaskContext& task,
                                     std::shared_ptr<const SourceAnalysis> sources = nullptr);

}  // namespace choros
