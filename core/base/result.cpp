#include "core/base/result.h"

namespace choros {

std::string Error::Format() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  out += message;
  return out;
}

Error MakeError(std::string message) { return Error{std::move(message), {}, 0, 0}; }

Error MakeFileError(std::string file, int line, int column, std::string message) {
  return Error{std::move(message), std::move(file), line, column};
}

}  // namespace choros
