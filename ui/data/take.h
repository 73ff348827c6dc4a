// A take as the editor holds it: the loaded clip and the file it came from.
#pragma once

#include <QString>
#include <memory>

namespace choros {
struct Clip;  // core/motion/clip.h
}  // namespace choros

namespace choros::ui {

struct Take {
  QString path;  // empty for generated takes (the built-in sample)
  std::shared_ptr<const Clip> clip;
};

}  // namespace choros::ui
