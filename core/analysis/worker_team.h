// A team of worker threads for one parallel pass of the segmentation and pin-edit solvers.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

namespace choros::internal {

// Collects the first exception a worker thread throws, to be rethrown on the calling thread (an
// exception leaving a std::thread's function would call std::terminate).
class FirstError {
 public:
  void Capture() noexcept {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    failed_.store(true);
  }
  [[nodiscard]] bool failed() const noexcept { return failed_.load(); }
  void Rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

// Runs work(id, size) for id in [0, size), id 0 on the calling thread, after start(size) has run
// on the calling thread. size is at most `threads`: as many as could be started, since a thread
// that cannot start (no memory for its stack or state: std::system_error, std::bad_alloc) makes
// the team smaller, not the process abort. Callers split their work by `size` and get the same
// answer for any size. The first exception of start or of any work is rethrown here once every
// thread has joined (work that waits on the others, e.g. at a barrier, must catch its own).
template <typename Start, typename Work>
void RunTeam(int threads, Start start, Work work) {
  std::atomic<int> size{0};  // 0 until the team is known
  FirstError error;
  const auto run = [&](int id) {
    try {
      work(id, size.load());
    } catch (...) {
      error.Capture();
    }
  };
  std::vector<std::thread> pool;
  try {
    pool.reserve(static_cast<size_t>(threads > 1 ? threads - 1 : 0));
    for (int t = 1; t < threads; ++t) {
      pool.emplace_back([&size, &run, t] {
        size.wait(0);
        if (t < size.load()) run(t);
      });
    }
  } catch (const std::system_error&) {  // thread start failed: a smaller team
  } catch (const std::bad_alloc&) {
  }
  const int team = static_cast<int>(pool.size()) + 1;
  try {
    start(team);
  } catch (...) {
    error.Capture();
  }
  size.store(error.failed() ? 1 : team);  // a failed start releases the threads without work
  size.notify_all();
  if (!error.failed()) run(0);
  for (std::thread& thread : pool) thread.join();
  error.Rethrow();
}

}  // namespace choros::internal
