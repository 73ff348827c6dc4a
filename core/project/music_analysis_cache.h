// Tempo analyses of music files, tagged with what they were made for and shared between threads:
// the editor's music loader and its recompute pipeline both ask the cache, so a song is analysed
// once. The analysis is the one RunProject makes (AnalyzeMusic in core/project/pipeline.h), so a
// beat-synced dance from either equals the CLI's.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/project/project.h"
#include "core/tempo/tempo.h"

namespace choros {

// The tempo analysis of one music file for one manual tempo and tempo factor.
struct MusicAnalysis {
  std::string path;
  std::optional<double> bpm;  // the manual tempo it was made with
  double tempo_factor = 1.0;
  tempo::TempoAnalysis tempo;
  // True when it was made for what `music` asks (path, manual tempo, factor).
  [[nodiscard]] bool Matches(const MusicSettings& music) const;
  // The analysis `tempo` of `music`, tagged with what it was made for.
  static std::shared_ptr<MusicAnalysis> Of(const MusicSettings& music, tempo::TempoAnalysis tempo);
};

// Thread-safe: the first to ask for a music analyses it, whoever asks for the same music meanwhile
// waits for that result instead of analysing again (a song takes seconds). Keyed by path, manual
// tempo, factor and the file's size and modification time; keeps the last kKeep analyses.
class MusicAnalysisCache {
 public:
  static constexpr std::size_t kKeep = 4;
  using Compute = std::function<Result<tempo::TempoAnalysis>()>;

  // `music.path` must not be empty. Waiting polls task's cancellation; errors are not cached.
  Result<std::shared_ptr<const MusicAnalysis>> GetOrCompute(const MusicSettings& music,
                                                            const Compute& compute,
                                                            const TaskContext& task = {});
  // The finished analysis for `music`, null if none.
  [[nodiscard]] std::shared_ptr<const MusicAnalysis> Find(const MusicSettings& music) const;

 private:
  struct Entry {
    std::string stamp;                              // path, tempo, factor, file size and time
    std::shared_ptr<const MusicAnalysis> analysis;  // null while being computed
  };
  mutable std::mutex mutex_;
  std::condition_variable finished_;
  std::vector<Entry> entries_;  // oldest first
};

}  // namespace choros
