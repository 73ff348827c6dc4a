// Shared by the libFuzzer harnesses: a scratch file for front ends that only read paths, and the
// invariant check that turns a broken promise into a crash libFuzzer records.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace choros::fuzz {

// Stops the run with `what` on stderr; libFuzzer saves the input as crash-*.
[[noreturn]] inline void Fail(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
  std::abort();
}

inline std::string_view AsText(const std::uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// One file per process and extension, rewritten for every input: in /dev/shm when it exists (no
// disk traffic), else in TMPDIR. The path is stable so a reader that caches by path still sees
// each input, and the file is removed at exit.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& extension) {
    const char* tmp = std::getenv("TMPDIR");
    const std::string dir = access("/dev/shm", W_OK) == 0      ? "/dev/shm"
                            : (tmp != nullptr && *tmp != '\0') ? tmp
                                                               : "/tmp";
    path_ = dir + "/choros_fuzz_" + std::to_string(getpid()) + "." + extension;
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() { std::remove(path_.c_str()); }

  // Replaces the file's contents with `bytes`; false when it cannot be written.
  bool Write(std::string_view bytes) const {
    std::FILE* file = std::fopen(path_.c_str(), "wb");
    if (file == nullptr) return false;
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    return std::fclose(file) == 0 && written;
  }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace choros::fuzz
