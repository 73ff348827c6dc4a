// A music file as the editor holds it: its waveform envelope for the timeline's music track and its
// tempo analysis. What LoadMusicData (ui/workers/music_loader.h) makes, the document keeps and the
// music track draws. Pure C++, no Qt.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace choros {
struct MusicAnalysis;  // core/project/music_analysis_cache.h
}  // namespace choros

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

}  // namespace choros::ui
