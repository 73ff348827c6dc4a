// Running out of memory in the solvers' worker threads: a thread that cannot start makes the team
// smaller (same answer), an allocation that fails in a worker is an error naming the cause, never
// std::terminate (exit 134). Each case runs in a death test's child under an address-space limit.
#include <gtest/gtest.h>
#include <malloc.h>
#include <pthread.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/analysis/pin_edits.h"
#include "core/analysis/segmentation.h"
#include "tests/analysis/synthetic_dance.h"

namespace choros {
namespace {

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

// A new thread's stack: 16 MB, larger than the 8 MB stacks glibc keeps cached from the threads the
// parent ran (the fork inherits them, and a thread reusing one would need no new mapping).
constexpr std::size_t kStackBytes = std::size_t{16} << 20;

// Limits this process's address space to what is mapped now plus `headroom_bytes`. Before that,
// `heap_bytes` of heap are taken and freed again without going back to the system, so that
// allocations up to that much (each below 32 MB, on any thread) succeed while new mappings, such
// as a new thread's stack, get only the headroom.
void LimitAddressSpace(std::size_t heap_bytes, std::size_t headroom_bytes) {
  pthread_attr_t attributes;
  if (pthread_attr_init(&attributes) != 0 ||
      pthread_attr_setstacksize(&attributes, kStackBytes) != 0 ||
      pthread_setattr_default_np(&attributes) != 0) {
    std::_Exit(3);
  }
  mallopt(M_ARENA_MAX, 1);              // every thread allocates from the main heap
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks up to 32 MB come from it, not from mmap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and freed heap stays mapped
  std::vector<void*> blocks;
  for (std::size_t taken = 0; taken < heap_bytes; taken += std::size_t{1} << 20) {
    blocks.push_back(std::malloc(std::size_t{1} << 20));
  }
  for (void* block : blocks) std::free(block);
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  long pages = 0;
  if (statm == nullptr || std::fscanf(statm, "%ld", &pages) != 1) std::_Exit(3);
  std::fclose(statm);
  const rlim_t limit = static_cast<rlim_t>(pages) * 4096 + static_cast<rlim_t>(headroom_bytes);
  const rlimit rl{limit, limit};
  if (setrlimit(RLIMIT_AS, &rl) != 0) std::_Exit(3);
}

// A dance long enough (4,500 frames) for the pin-edit passes to use two threads.
const testing::SyntheticDance& Dance() {
  static const testing::SyntheticDance dance = [] {
    testing::SyntheticDanceSettings s;
    s.periods = 100;
    s.joint_count = 4;
    return testing::MakeSyntheticDance(s);
  }();
  return dance;
}

SegmentationSettings TwoThreads() {
  SegmentationSettings settings;
  settings.thread_count = 2;
  return settings;
}

// In the child: heap for everything (64 MB) but no room for a second thread's stack. The search
// and a solver build then run on the calling thread alone, with the parent's answers.
void SolveWithoutRoomForThreads(const SegmentationProblem& problem, double energy,
                                double solver_energy) {
  LimitAddressSpace(std::size_t{64} << 20, std::size_t{1} << 20);
  Result<Segmentation> solved = problem.Solve({});
  if (!solved) {
    std::fprintf(stderr, "search: %s\n", solved.error().message.c_str());
    std::_Exit(2);
  }
  Result<PinEditSolver> solver = PinEditSolver::Build(problem, {});
  Result<Segmentation> edited = solver ? solver->Solve({}) : solver.error();
  if (!edited) {
    std::fprintf(stderr, "pin edits: %s\n", edited.error().message.c_str());
    std::_Exit(2);
  }
  std::fprintf(stderr, "energies %s\n",
               solved->energy == energy && edited->energy == solver_energy ? "equal" : "differ");
  std::_Exit(0);
}

TEST(WorkerThreadsDeathTest, ThreadsThatCannotStartLeaveTheSameAnswer) {
  Result<SegmentationProblem> problem = SegmentationProblem::Build(Dance().clip, TwoThreads());
  ASSERT_TRUE(problem.ok()) << problem.error().message;
  Result<Segmentation> reference = problem->Solve({});
  ASSERT_TRUE(reference.ok());
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, {});
  ASSERT_TRUE(solver.ok());
  Result<Segmentation> solver_reference = solver->Solve({});
  ASSERT_TRUE(solver_reference.ok());
  EXPECT_EXIT(SolveWithoutRoomForThreads(*problem, reference->energy, solver_reference->energy),
              ::testing::ExitedWithCode(0), "energies equal");
}

// In the child: `heap` bytes of heap and `headroom` bytes for new mappings, then a solver build and
// a rebase. Exit 0 saying "built", or "out of memory" when refused with SegmentationProblem's
// message; 2 for another error.
void BuildSolverUnderALimit(const SegmentationProblem& problem, std::size_t heap,
                            std::size_t headroom) {
  LimitAddressSpace(heap, headroom);
  Result<PinEditSolver> solver = PinEditSolver::Build(problem, {});
  Status status = solver ? solver->Rebase({Dance().clip.frame_count() / 2}) : solver.error();
  if (status.ok()) {
    std::fprintf(stderr, "built\n");
    std::_Exit(0);
  }
  const bool named = status.error().message.find("not enough memory") != std::string::npos;
  std::fprintf(stderr, "%s: %s\n", named ? "out of memory" : "other error",
               status.error().message.c_str());
  std::_Exit(named ? 0 : 2);
}

// Room for the worker thread's stack, then less memory than the build needs, running out at
// different points (the tables, a worker's row buffers, the layer between two steps, which often
// runs on the worker thread): each build completes (the parent's free heap may be enough) or is
// refused with the message; none aborts (before, several of these ended in std::terminate).
TEST(WorkerThreadsDeathTest, PinEditSolverOutOfMemoryIsAnError) {
  Result<SegmentationProblem> problem = SegmentationProblem::Build(Dance().clip, TwoThreads());
  ASSERT_TRUE(problem.ok()) << problem.error().message;
  Result<PinEditSolver> solver = PinEditSolver::Build(*problem, {});
  ASSERT_TRUE(solver.ok());
  const std::size_t tables = solver->table_bytes();
  const std::size_t mb = std::size_t{1} << 20;
  for (const std::size_t headroom : {17 * mb, 18 * mb, 20 * mb, 22 * mb, 24 * mb, 28 * mb}) {
    EXPECT_EXIT(BuildSolverUnderALimit(*problem, 0, headroom), ::testing::ExitedWithCode(0),
                "built|out of memory")
        << "headroom " << headroom << " bytes, tables " << tables << " bytes";
  }
  for (int part = 1; part <= 4; ++part) {
    const std::size_t heap = tables * part / 4;
    EXPECT_EXIT(BuildSolverUnderALimit(*problem, heap, 17 * mb), ::testing::ExitedWithCode(0),
                "built|out of memory")
        << "heap " << heap << " bytes, tables " << tables << " bytes";
  }
}

#endif

}  // namespace
}  // namespace choros
