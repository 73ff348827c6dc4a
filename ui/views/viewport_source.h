// What the Viewport shows, read when it paints or is told of a change: the displayed clip, the
// playhead, the selection, the HUD's names and the character. An interface so that the view sees
// plain data; ViewportBinding (ui/controllers) implements it over the document.
#pragma once

#include <QString>
#include <memory>

namespace choros {
struct Clip;  // core/motion/clip.h
}  // namespace choros

namespace choros::ui {

struct CharacterDance;   // ui/data/character_dance.h
struct LoadedCharacter;  // ui/data/loaded_character.h

class ViewportSource {
 public:
  virtual ~ViewportSource() = default;
  // The clip shown (a take or the dance); null when nothing is loaded. Valid until the next
  // Viewport::OnClipChanged.
  [[nodiscard]] virtual const Clip* displayed_clip() const = 0;
  [[nodiscard]] virtual bool showing_dance() const = 0;
  [[nodiscard]] virtual int current_frame() const = 0;
  [[nodiscard]] virtual int selected_joint() const = 0;  // -1: none
  // Pattern id under the playhead, -1 when unknown.
  [[nodiscard]] virtual int current_pattern() const = 0;
  // The HUD's name of the current take.
  [[nodiscard]] virtual QString current_take_name() const = 0;
  // The rigged character (null: none) and the displayed clip retargeted onto it.
  [[nodiscard]] virtual const std::shared_ptr<const LoadedCharacter>& character() const = 0;
  [[nodiscard]] virtual const CharacterDance& character_dance() const = 0;
};

}  // namespace choros::ui
