// Runs a benchmark body in a forked child so that its CPU time and peak memory are its own.
#pragma once

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

namespace choros::bench {

// VmRSS or VmHWM (the peak) of this process in MB, from /proc/self/status.
inline double StatusMegabytes(const char* key) {
  std::FILE* status = std::fopen("/proc/self/status", "r");
  if (status == nullptr) return 0.0;
  char line[256];
  double kb = 0.0;
  const size_t key_length = std::strlen(key);
  while (std::fgets(line, sizeof line, status) != nullptr) {
    if (std::strncmp(line, key, key_length) == 0) kb = std::atof(line + key_length + 1);
  }
  std::fclose(status);
  return kb / 1024.0;
}

struct ChildRun {
  bool ok = false;
  double cpu_s = 0.0;
  double added_mb = 0.0;  // the child's peak RSS above its RSS when `run` started
  double answer = 0.0;    // what `run` returned (a checksum of its result)
};

// Runs `run` in a forked child; the child sends back its answer through a pipe.
inline ChildRun InChild(const std::function<double()>& run) {
  ChildRun out;
  int fds[2];
  if (pipe(fds) != 0) return out;
  const pid_t pid = fork();
  if (pid < 0) return out;
  if (pid == 0) {
    close(fds[0]);
    // Free heap pages inherited from the parent go back to the system, so that reusing them counts;
    // then the peak starts at the current RSS (not the parent's peak): "5" to clear_refs resets it.
    malloc_trim(0);
    if (std::FILE* clear = std::fopen("/proc/self/clear_refs", "w")) {
      std::fputs("5", clear);
      std::fclose(clear);
    }
    const double start_mb = StatusMegabytes("VmRSS");
    double answer[2] = {run(), 0.0};
    answer[1] = StatusMegabytes("VmHWM") - start_mb;
    if (write(fds[1], answer, sizeof answer) != static_cast<ssize_t>(sizeof answer)) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  double answer[2] = {0.0, 0.0};
  const bool got = read(fds[0], answer, sizeof answer) == static_cast<ssize_t>(sizeof answer);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return out;
  out.ok = got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  out.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  out.answer = answer[0];
  out.added_mb = answer[1];
  return out;
}

}  // namespace choros::bench
