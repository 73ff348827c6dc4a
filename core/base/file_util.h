// File helpers shared by every reader and writer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/base/task.h"

namespace choros {

// Refuses anything that is not an existing regular file (symlinks followed) before it is opened:
// opening a FIFO blocks until a writer appears and a device such as /dev/zero never ends, so every
// reader calls this first. `what` names the file in the message: "PATH: cannot open WHAT: it is a
// FIFO (named pipe), not a regular file"; a missing file gives the system's "No such file or
// directory".
Status CheckRegularFile(const std::string& path, std::string_view what = "file");

// Reads a whole regular file (see CheckRegularFile). Refuses files larger than `max_bytes` with a
// clear error (no huge allocation).
Result<std::string> ReadFileBytes(const std::string& path, std::uint64_t max_bytes = 2ull << 30);

// Writes `bytes` to `path` atomically: a temporary file `.NAME.tmp-PID-NNNNNN` beside it is
// written, flushed and renamed over the target, so an interrupted save never leaves a half-written
// file behind. An existing target keeps its permission bits (and, where allowed, its owner); a new
// one gets 0666 less the umask. A symlink is followed: the file it points at is replaced.
// `task.Cancelled()` is polled between 1 MiB chunks and before the rename: a cancelled write
// removes its temporary file, leaves the target as it was and returns CancelledError(). Stale
// temporary files of the same target left by a process that no longer runs (kill -9) are removed.
Status WriteFileAtomically(const std::string& path, std::string_view bytes,
                           const TaskContext& task = {});

// Several files replaced together: every temporary file is written first (nothing is replaced if
// one fails or the task is cancelled), then they are renamed in the order given with SIGINT,
// SIGTERM and SIGHUP held back, so only SIGKILL or a power loss between two renames can leave a
// mix (write a file that refers to another one last).
Status WriteFilesAtomically(const std::vector<std::pair<std::string, std::string_view>>& files,
                            const TaskContext& task = {});

// Removes the temporary files of writes in progress. Async-signal-safe: for a SIGTERM handler
// (choros-cli calls it, then dies of the signal). Writes in progress fail afterwards.
void RemovePendingTemporaryFiles() noexcept;

// True when both paths name the same existing file: the same device and inode, so hard links,
// symlinks and "./a" against "a" are one file.
bool SameFile(const std::string& a, const std::string& b);

// An output a command will write, and how its messages name it ("output", "report").
struct OutputFile {
  std::string path;
  std::string what;
};

// Checks every output before a command does its work: its folder exists and can be written, the
// path is not a folder or a special file, no output is one of `inputs` (SameFile: the input would
// be overwritten) and no two outputs are the same file. Errors name the file: "PATH: cannot write
// the report: the folder 'nodir' does not exist", "PATH: the output is the input take.bvh (the
// same file); write it elsewhere".
Status CheckOutputFiles(const std::vector<OutputFile>& outputs,
                        const std::vector<std::string>& inputs);

// Lower-case extension without the dot ("bvh", "glb"); empty when there is none.
std::string FileExtension(const std::string& path);

}  // namespace choros
