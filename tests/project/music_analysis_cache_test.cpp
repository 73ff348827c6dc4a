// The music analysis cache: concurrent asks for one music analyse it once, another tempo is
// another analysis, errors are not kept, and a cancelled waiter stops waiting.
#include "core/project/music_analysis_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

namespace choros {
namespace {

TEST(MusicAnalysisCache, ConcurrentAsksForOneMusicAnalyseItOnce) {
  MusicAnalysisCache cache;
  MusicSettings music;
  music.path = "/nonexistent/song.wav";
  std::atomic<int> computed{0};
  auto compute = [&]() -> Result<tempo::TempoAnalysis> {
    ++computed;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    tempo::TempoAnalysis analysis;
    analysis.bpm = 100.0;
    return analysis;
  };
  std::shared_ptr<const MusicAnalysis> a;
  std::shared_ptr<const MusicAnalysis> b;
  std::thread first([&] { a = cache.GetOrCompute(music, compute).value(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::thread second([&] { b = cache.GetOrCompute(music, compute).value(); });
  first.join();
  second.join();
  EXPECT_EQ(computed.load(), 1);
  EXPECT_EQ(a, b);
  EXPECT_EQ(cache.Find(music), a);
  EXPECT_TRUE(a->Matches(music));
  // Another tempo is another analysis; errors are not kept.
  music.bpm = 90.0;
  EXPECT_EQ(cache.Find(music), nullptr);
  auto fail = []() -> Result<tempo::TempoAnalysis> { return MakeError("broken"); };
  EXPECT_FALSE(cache.GetOrCompute(music, fail).ok());
  EXPECT_TRUE(cache.GetOrCompute(music, compute).ok());
  EXPECT_EQ(computed.load(), 2);
  // A waiter whose task is cancelled stops waiting.
  music.bpm = 80.0;
  std::atomic<bool> cancel{true};
  std::thread slow([&] { (void)cache.GetOrCompute(music, compute); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  Result<std::shared_ptr<const MusicAnalysis>> waited =
      cache.GetOrCompute(music, compute, TaskContext(&cancel, {}));
  slow.join();
  ASSERT_FALSE(waited.ok());
  EXPECT_TRUE(IsCancelledError(waited.error()));
}

}  // namespace
}  // namespace choros
