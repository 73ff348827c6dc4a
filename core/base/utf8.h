// UTF-8 checks for names that leave the program as text (JSON reports, projects, glTF). File and
// joint names are bytes on Linux and in BVH files; JSON and glTF require valid UTF-8.
#pragma once

#include <string>
#include <string_view>

namespace choros {

// True when `text` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool IsValidUtf8(std::string_view text);

// `text` with every byte that is not part of a well-formed UTF-8 sequence replaced by U+FFFD, so
// it can be shown or written where UTF-8 is required. Valid text is returned unchanged.
std::string ToValidUtf8(std::string_view text);

}  // namespace choros
