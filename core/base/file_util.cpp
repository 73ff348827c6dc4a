#include "core/base/file_util.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>

namespace choros {
namespace {

namespace fs = std::filesystem;

// Temporary files of writes in progress, for RemovePendingTemporaryFiles in a signal handler: a
// slot is claimed (1), its path copied, then published (2); while its write is being committed
// (3) a handler leaves it alone. Only lock-free atomics and unlink(), so the handler stays
// async-signal-safe.
constexpr size_t kPendingSlots = 16;
constexpr size_t kMaxPendingPath = 4096;
struct PendingSlot {
  std::atomic<int> state{0};
  std::array<char, kMaxPendingPath> path{};
};
std::array<PendingSlot, kPendingSlots> g_pending;

enum SlotState : int { kFree = 0, kClaimed = 1, kWriting = 2, kCommitting = 3 };

// -1 when the path is too long or every slot is taken (the write is then not cleaned on a signal).
int ClaimSlot(const std::string& temp) {
  if (temp.size() >= kMaxPendingPath) return -1;
  for (size_t i = 0; i < g_pending.size(); ++i) {
    int expected = kFree;
    if (!g_pending[i].state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(g_pending[i].path.data(), temp.c_str(), temp.size() + 1);
    g_pending[i].state.store(kWriting, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void SetSlot(int slot, SlotState state) {
  if (slot >= 0) g_pending[static_cast<size_t>(slot)].state.store(state, std::memory_order_release);
}

std::string Errno() { return std::strerror(errno); }

// ".NAME.tmp-": the prefix of every temporary file of NAME.
std::string TempPrefix(const fs::path& target) {
  return "." + target.filename().string() + ".tmp-";
}

// Removes temporary files of `target` whose writer no longer runs (killed with SIGKILL, or a
// crash): the name holds the writer's process id, and a file still being written is recent.
void RemoveStaleTemporaryFiles(const fs::path& dir, const fs::path& target) {
  const std::string prefix = TempPrefix(target);
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return;
  const std::time_t now = std::time(nullptr);
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return;
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    long pid = 0;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    const auto [end, error] = std::from_chars(first, last, pid);
    if (error != std::errc() || end == first || end == last || *end != '-' || pid <= 0) continue;
    if (static_cast<pid_t>(pid) == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours)
    struct stat info {};
    if (::lstat(it->path().c_str(), &info) != 0 || !S_ISREG(info.st_mode)) continue;
    if (now - info.st_mtime < 60) continue;  // a writer in another PID namespace may be at work
    ::unlink(it->path().c_str());
  }
}

// The file a write replaces: a symlink's target, else the path itself.
fs::path WriteTarget(const std::string& path) {
  std::error_code ec;
  const fs::path given(path);
  if (fs::is_symlink(fs::symlink_status(given, ec))) {
    const fs::path resolved = fs::canonical(given, ec);
    if (!ec) return resolved;
  }
  return given;
}

// One file written beside its target, not yet renamed over it.
struct PreparedFile {
  std::string path;  // as the caller named it, for messages
  fs::path target;
  fs::path temp;
  int slot = -1;
};

void Discard(PreparedFile& file) {
  ::unlink(file.temp.c_str());
  SetSlot(file.slot, kFree);
  file.slot = -1;
}

Status Prepare(const std::string& path, std::string_view bytes, const TaskContext& task,
               PreparedFile& out) {
  out.path = path;
  out.target = WriteTarget(path);
  fs::path dir = out.target.parent_path();
  if (dir.empty()) dir = ".";
  RemoveStaleTemporaryFiles(dir, out.target);
  std::random_device rd;
  std::error_code ec;
  out.temp = fs::absolute(dir / (TempPrefix(out.target) + std::to_string(::getpid()) + "-" +
                                 std::to_string(rd() % 1000000)),
                          ec);
  if (ec) out.temp = dir / (TempPrefix(out.target) + std::to_string(::getpid()));
  out.slot = ClaimSlot(out.temp.string());
  const int fd = ::open(out.temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const std::string why = Errno();
    SetSlot(out.slot, kFree);
    out.slot = -1;
    return MakeFileError(path, 0, 0, "cannot write: " + why);
  }
  const auto fail = [&](const std::string& why) {
    ::close(fd);
    Discard(out);
    return MakeFileError(path, 0, 0, why);
  };
  // A replaced file keeps its permissions (a private 0600 stays private) and, if we may, owner.
  struct stat existing {};
  if (::stat(out.target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
    // Fails unless we may give the file away; the replacement is then ours, with the old bits.
    const int owner_kept = ::fchown(fd, existing.st_uid, existing.st_gid);
    static_cast<void>(owner_kept);
    if (::fchmod(fd, existing.st_mode & 07777) != 0) {
      return fail("cannot keep the file's permissions: " + Errno());
    }
  }
  constexpr size_t kChunk = size_t{1} << 20;
  size_t written = 0;
  while (written < bytes.size()) {
    if (task.Cancelled()) {
      ::close(fd);
      Discard(out);
      return CancelledError();
    }
    const size_t want = std::min(kChunk, bytes.size() - written);
    const ssize_t n = ::write(fd, bytes.data() + written, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("write failed: " + Errno());
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) return fail("write failed: " + Errno());
  if (::close(fd) != 0) {
    const std::string why = Errno();
    Discard(out);
    return MakeFileError(path, 0, 0, "write failed: " + why);
  }
  return Status::Ok();
}

// Holds SIGINT, SIGTERM and SIGHUP back in this thread for its lifetime.
class HeldSignals {
 public:
  HeldSignals() {
    sigset_t held;
    sigemptyset(&held);
    sigaddset(&held, SIGINT);
    sigaddset(&held, SIGTERM);
    sigaddset(&held, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

 private:
  sigset_t previous_{};
};

}  // namespace

Status CheckRegularFile(const std::string& path, std::string_view what) {
  const std::string cannot = "cannot open " + std::string(what) + ": ";
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    return MakeFileError(path, 0, 0, cannot + std::strerror(errno));
  if (S_ISREG(info.st_mode)) return Status::Ok();
  if (S_ISDIR(info.st_mode)) return MakeFileError(path, 0, 0, cannot + "it is a directory");
  const char* kind = S_ISFIFO(info.st_mode)                           ? "a FIFO (named pipe)"
                     : S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode) ? "a device"
                     : S_ISSOCK(info.st_mode)                         ? "a socket"
                                                                      : "a special file";
  return MakeFileError(path, 0, 0, cannot + "it is " + kind + ", not a regular file");
}

Result<std::string> ReadFileBytes(const std::string& path, std::uint64_t max_bytes) {
  if (Status s = CheckRegularFile(path); !s) return s.error();
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return MakeFileError(path, 0, 0, std::string("cannot open file: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return MakeFileError(path, 0, 0, "cannot determine the file size");
  if (static_cast<std::uint64_t>(size) > max_bytes) {
    return MakeFileError(path, 0, 0,
                         "file is too large (" + std::to_string(size) + " bytes, limit " +
                             std::to_string(max_bytes) + ")");
  }
  std::string bytes(static_cast<size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(bytes.data(), size)) return MakeFileError(path, 0, 0, "read error");
  return bytes;
}

Status WriteFileAtomically(const std::string& path, std::string_view bytes,
                           const TaskContext& task) {
  return WriteFilesAtomically({{path, bytes}}, task);
}

Status WriteFilesAtomically(const std::vector<std::pair<std::string, std::string_view>>& files,
                            const TaskContext& task) {
  std::vector<PreparedFile> prepared(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    if (Status s = Prepare(files[i].first, files[i].second, task, prepared[i]); !s) {
      for (size_t j = 0; j < i; ++j) Discard(prepared[j]);
      return s;
    }
  }
  const HeldSignals held;
  if (task.Cancelled()) {
    for (PreparedFile& file : prepared) Discard(file);
    return CancelledError();
  }
  for (PreparedFile& file : prepared) SetSlot(file.slot, kCommitting);
  for (size_t i = 0; i < prepared.size(); ++i) {
    PreparedFile& file = prepared[i];
    if (std::rename(file.temp.c_str(), file.target.c_str()) != 0) {
      const std::string why = Errno();
      for (size_t j = i; j < prepared.size(); ++j) Discard(prepared[j]);
      return MakeFileError(file.path, 0, 0, "cannot replace file: " + why);
    }
    SetSlot(file.slot, kFree);
  }
  return Status::Ok();
}

void RemovePendingTemporaryFiles() noexcept {
  for (PendingSlot& slot : g_pending) {
    int expected = kWriting;
    // Claimed back so a later Discard or rename only finds the file gone.
    if (slot.state.compare_exchange_strong(expected, kClaimed)) {
      ::unlink(slot.path.data());
      slot.state.store(kWriting, std::memory_order_release);
    }
  }
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

Status CheckOutputFiles(const std::vector<OutputFile>& outputs,
                        const std::vector<std::string>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& out = outputs[i];
    const std::string cannot = "cannot write the " + out.what + ": ";
    if (out.path.empty()) return MakeError("the " + out.what + " has no file name");
    const fs::path target = WriteTarget(out.path);
    struct stat info {};
    if (::stat(target.c_str(), &info) == 0) {
      if (S_ISDIR(info.st_mode)) return MakeFileError(out.path, 0, 0, cannot + "it is a folder");
      if (!S_ISREG(info.st_mode)) {
        return MakeFileError(out.path, 0, 0, cannot + "it is not a regular file");
      }
    }
    fs::path dir = target.parent_path();
    const std::string shown_dir = dir.empty() ? "." : dir.string();
    if (dir.empty()) dir = ".";
    struct stat dir_info {};
    if (::stat(dir.c_str(), &dir_info) != 0) {
      return MakeFileError(out.path, 0, 0,
                           cannot + "the folder '" + shown_dir + "' does not exist");
    }
    if (!S_ISDIR(dir_info.st_mode)) {
      return MakeFileError(out.path, 0, 0, cannot + "'" + shown_dir + "' is not a folder");
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
      return MakeFileError(out.path, 0, 0, cannot + "the folder '" + shown_dir + "': " + Errno());
    }
    for (const std::string& input : inputs) {
      if (SameFile(out.path, input)) {
        return MakeFileError(out.path, 0, 0,
                             "the " + out.what + " is the input " + input +
                                 " (the same file); writing it would destroy the input, so "
                                 "write it elsewhere");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      std::error_code ea, eb;
      const fs::path a = fs::weakly_canonical(target, ea);
      const fs::path b = fs::weakly_canonical(WriteTarget(outputs[j].path), eb);
      if (SameFile(out.path, outputs[j].path) || (!ea && !eb && a == b)) {
        return MakeFileError(out.path, 0, 0,
                             "the " + out.what + " and the " + outputs[j].what +
                                 " are the same file; give them different names");
      }
    }
  }
  return Status::Ok();
}

std::string FileExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace choros
