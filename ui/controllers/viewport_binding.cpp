#include "ui/controllers/viewport_binding.h"

#include "ui/document/document.h"
#include "ui/views/viewport.h"

namespace choros::ui {

ViewportBinding::ViewportBinding(Document* document, QObject* parent)
    : QObject(parent), document_(document) {}

const Clip* ViewportBinding::displayed_clip() const { return document_->displayed_clip(); }

bool ViewportBinding::showing_dance() const { return document_->showing_dance(); }

int ViewportBinding::current_frame() const { return document_->current_frame(); }

int ViewportBinding::selected_joint() const { return document_->selected_joint(); }

int ViewportBinding::current_pattern() const { return document_->current_pattern(); }

QString ViewportBinding::current_take_name() const {
  return document_->TakeName(document_->current_take());
}

const std::shared_ptr<const LoadedCharacter>& ViewportBinding::character() const {
  return document_->character();
}

const CharacterDance& ViewportBinding::character_dance() const {
  return document_->character_dance();
}

void ViewportBinding::Connect(Viewport* viewport) {
  connect(document_, &Document::displayedClipChanged, viewport, &Viewport::OnClipChanged);
  connect(document_, &Document::currentFrameChanged, viewport, &Viewport::OnFrameChanged);
  connect(document_, &Document::resultChanged, viewport, qOverload<>(&Viewport::update));
  connect(document_, &Document::selectedJointChanged, viewport, qOverload<>(&Viewport::update));
  connect(viewport, &Viewport::jointPicked, document_, &Document::SetSelectedJoint);
  connect(viewport, &Viewport::frameRequested, document_, &Document::SetCurrentFrame);
  connect(document_, &Document::characterChanged, viewport, &Viewport::OnCharacterChanged);
  connect(document_, &Document::characterDanceChanged, viewport,
          &Viewport::OnCharacterDanceChanged);
}

Viewport* CreateViewport(Document* document, QWidget* parent) {
  auto* binding = new ViewportBinding(document);
  auto* viewport = new Viewport(binding, parent);
  binding->setParent(viewport);
  binding->Connect(viewport);
  return viewport;
}

}  // namespace choros::ui
