// The dance retargeted onto the loaded character, as the editor holds it.
#pragma once

#include <QString>
#include <memory>

namespace choros {
struct Clip;  // core/motion/clip.h
}  // namespace choros

namespace choros::ui {

// A clip retargeted onto the loaded character (the CharacterRetargeter makes it, the document holds
// it, the viewport draws it), for the clip `retargeted_from` (compared with the displayed clip: a
// clip of another source is not shown). No clip: the character stands at rest.
struct CharacterDance {
  const Clip* retargeted_from = nullptr;
  std::shared_ptr<const Clip> clip;  // on CharacterClipSkeleton(character, ...)
  double scale = 1.0;                // character leg length / source leg length
  QString note;                      // why there is none (a retargeting error), if so
};

}  // namespace choros::ui
