#include "core/project/music_analysis_cache.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace choros {

bool MusicAnalysis::Matches(const MusicSettings& music) const {
  return path == music.path && bpm == music.bpm && tempo_factor == music.tempo_factor;
}

std::shared_ptr<MusicAnalysis> MusicAnalysis::Of(const MusicSettings& music,
                                                 tempo::TempoAnalysis tempo) {
  auto analysis = std::make_shared<MusicAnalysis>();
  analysis->path = music.path;
  analysis->bpm = music.bpm;
  analysis->tempo_factor = music.tempo_factor;
  analysis->tempo = std::move(tempo);
  return analysis;
}

namespace {

std::string Stamp(const MusicSettings& music) {
  std::error_code error;
  const auto size = std::filesystem::file_size(music.path, error);
  const auto time = std::filesystem::last_write_time(music.path, error);
  return music.path + '\n' + (music.bpm ? std::to_string(*music.bpm) : std::string("-")) + '\n' +
         std::to_string(music.tempo_factor) + '\n' + std::to_string(error ? 0 : size) + '\n' +
         std::to_string(error ? 0 : time.time_since_epoch().count());
}

}  // namespace

Result<std::shared_ptr<const MusicAnalysis>> MusicAnalysisCache::GetOrCompute(
    const MusicSettings& music, const Compute& compute, const TaskContext& task) {
  const std::string stamp = Stamp(music);
  auto find = [this, &stamp] {
    return std::find_if(entries_.begin(), entries_.end(),
                        [&stamp](const Entry& e) { return e.stamp == stamp; });
  };
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    auto it = find();
    if (it != entries_.end() && it->analysis) return it->analysis;
    if (it == entries_.end()) break;
    // Someone else is analysing this music: wait for it (or for its failure, then try here).
    finished_.wait_for(lock, std::chrono::milliseconds(50));
    if (task.Cancelled()) return CancelledError();
  }
  entries_.push_back(Entry{stamp, nullptr});
  lock.unlock();
  Result<tempo::TempoAnalysis> tempo = compute();
  lock.lock();
  auto it = find();
  if (!tempo) {
    if (it != entries_.end()) entries_.erase(it);
    finished_.notify_all();
    return tempo.error();
  }
  std::shared_ptr<const MusicAnalysis> analysis =
      MusicAnalysis::Of(music, std::move(tempo).value());
  if (it != entries_.end()) it->analysis = analysis;
  size_t finished = 0;
  for (const Entry& e : entries_) finished += e.analysis != nullptr;
  for (auto e = entries_.begin(); e != entries_.end() && finished > kKeep;) {
    if (e->analysis != nullptr && e->analysis != analysis) {
      e = entries_.erase(e);
      --finished;
    } else {
      ++e;
    }
  }
  finished_.notify_all();
  return std::shared_ptr<const MusicAnalysis>(std::move(analysis));
}

std::shared_ptr<const MusicAnalysis> MusicAnalysisCache::Find(const MusicSettings& music) const {
  const std::string stamp = Stamp(music);
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Entry& e : entries_) {
    if (e.stamp == stamp) return e.analysis;
  }
  return nullptr;
}

}  // namespace choros
