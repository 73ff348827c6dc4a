#include "core/base/file_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace choros {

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
  if (!in) return MakeFileError(path, 0, 0, std::string("cannot open file: ") + std::strerror(errno));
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

Status WriteFileAtomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::random_device rd;
  const fs::path temp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return MakeFileError(path, 0, 0, std::string("cannot write: ") + std::strerror(errno));
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      return MakeFileError(path, 0, 0, "write failed: " + why);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    return MakeFileError(path, 0, 0, "write failed: " + why);
  }
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    return MakeFileError(path, 0, 0, "cannot replace file: " + why);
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
