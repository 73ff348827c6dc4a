// The document as the viewport's ViewportSource: answers its questions from the document and tells
// it of the document's changes; the viewport's requests (a picked joint, Alt+wheel frames) go to
// the document.
#pragma once

#include <QObject>

#include "ui/views/viewport_source.h"

class QWidget;

namespace choros::ui {

class Document;
class Viewport;

class ViewportBinding : public QObject, public ViewportSource {
 public:
  // `document` must outlive the binding.
  explicit ViewportBinding(Document* document, QObject* parent = nullptr);

  [[nodiscard]] const Clip* displayed_clip() const override;
  [[nodiscard]] bool showing_dance() const override;
  [[nodiscard]] int current_frame() const override;
  [[nodiscard]] int selected_joint() const override;
  [[nodiscard]] int current_pattern() const override;
  [[nodiscard]] QString current_take_name() const override;
  [[nodiscard]] const std::shared_ptr<const LoadedCharacter>& character() const override;
  [[nodiscard]] const CharacterDance& character_dance() const override;

  // Connects the document's signals to `viewport` (made with this binding as its source) and the
  // viewport's requests to the document.
  void Connect(Viewport* viewport);

 private:
  Document* document_;
};

// A Viewport showing `document` (which must outlive it); it owns its binding.
Viewport* CreateViewport(Document* document, QWidget* parent = nullptr);

}  // namespace choros::ui
