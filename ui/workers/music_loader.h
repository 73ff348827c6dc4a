// Loading music for the editor: decode once, keep a min/max envelope for the timeline's waveform
// and the tempo analysis the beat plan follows. Pure C++ over core/tempo so it runs on a worker
// thread (MusicController) and in tests; no Qt.
//
// The analysis is the one choros-cli makes for the same project (core/project/pipeline.h
// MusicTempoSettings + tempo::AnalyzeTempo on the same decoded signal), shared with the recompute
// pipeline through core/project/music_analysis_cache.h, so the editor's beat-synced dance and its
// export equal the CLI's.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/project/music_analysis_cache.h"
#include "core/project/project.h"

namespace choros::ui {

// Min/max envelope of a mono signal at several resolutions (level 0: kBaseBinSamples samples per
// bin, each next level kLevelFactor times coarser), so a waveform paints one min/max pair per pixel
// column at any zoom by combining a few bins of the coarsest level that is still fine enough.
class WaveformPeaks {
 public:
  static constexpr int kBaseBinSamples = 32;
  static constexpr int kLevelFactor = 4;

  WaveformPeaks() = default;
  // `samples` in [-1, 1]; an empty signal or a rate <= 0 gives empty peaks.
  static WaveformPeaks Build(const std::vector<float>& samples, double sample_rate_hz);

  [[nodiscard]] bool empty() const { return levels_.empty(); }
  [[nodiscard]] double duration_s() const;
  [[nodiscard]] int level_count() const { return static_cast<int>(levels_.size()); }
  // Lowest and highest sample in [begin_s, end_s) at bin precision (the bins read may reach less
  // than the range's own length, or one base bin, beyond either end); (0, 0) outside the signal.
  // Cost: O(bins of the chosen level in the range), a handful per pixel column.
  [[nodiscard]] std::pair<float, float> Range(double begin_s, double end_s) const;

 private:
  struct Level {
    long long bin_samples = 0;
    std::vector<float> min;
    std::vector<float> max;
  };
  std::vector<Level> levels_;
  double sample_rate_hz_ = 0.0;
  long long sample_count_ = 0;
};

// A music file as the editor holds it.
struct MusicData {
  std::string path;
  double duration_s = 0.0;
  double sample_rate_hz = 0.0;
  WaveformPeaks peaks;
  std::shared_ptr<const MusicAnalysis> analysis;  // never null in a loaded MusicData
};

// Decodes `music.path` (any format libsndfile reads), builds the waveform peaks and analyses the
// tempo. Progress: decoding 0-25%, peaks 25-30%, tempo 30-100%. With `reuse` of the same file the
// decoded waveform is kept and only the tempo is analysed again (for a new manual tempo or
// factor); the samples are then decoded once more for the analysis. Errors name the file (missing,
// undecodable, too short for a tempo); cancelled work returns CancelledError().
// With `cache` the analysis is taken from (or shared through) it.
Result<MusicData> LoadMusicData(const MusicSettings& music, const TaskContext& task = {},
                                const MusicData* reuse = nullptr,
                                MusicAnalysisCache* cache = nullptr);

// The beats that start a bar of `beats_per_pattern` beats (the pattern starts of the beat grid):
// indices into `beat_times_s`, counted from the beat nearest to `downbeat_s` (0 = the first beat),
// in both directions. `beats_per_pattern` <= 0 gives none.
std::vector<int> DownbeatIndices(const std::vector<double>& beat_times_s, double downbeat_s,
                                 int beats_per_pattern);

}  // namespace choros::ui
