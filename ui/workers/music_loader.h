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
#include "ui/data/music_data.h"

namespace choros::ui {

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
