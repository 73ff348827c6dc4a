#include "ui/controllers/transport_binding.h"

#include "ui/controllers/playback_controller.h"
#include "ui/document/document.h"
#include "ui/views/transport_bar.h"

namespace choros::ui {

TransportBar* CreateTransportBar(Document* document, PlaybackController* playback,
                                 QWidget* parent) {
  TransportActions actions;
  actions.to_start = playback->to_start_action();
  actions.step_back = playback->step_back_action();
  actions.play_pause = playback->play_pause_action();
  actions.step_forward = playback->step_forward_action();
  actions.to_end = playback->to_end_action();
  actions.loop = playback->loop_action();
  auto* bar = new TransportBar(actions, PlaybackController::SpeedPresets(), parent);
  QObject::connect(bar, &TransportBar::frameRequested, document, &Document::SetCurrentFrame);
  QObject::connect(bar, &TransportBar::speedChosen, playback, &PlaybackController::SetSpeed);
  const auto show_clip = [bar, document] {
    bar->SetClip(document->frame_count(), document->frame_rate_hz(), document->current_frame());
  };
  const auto show_rate = [bar, playback] {
    bar->SetRate(playback->rate(), playback->playing(), playback->shuttle());
  };
  QObject::connect(document, &Document::displayedClipChanged, bar, show_clip);
  QObject::connect(document, &Document::currentFrameChanged, bar, &TransportBar::SetFrame);
  QObject::connect(playback, &PlaybackController::rateChanged, bar, show_rate);
  QObject::connect(playback, &PlaybackController::playingChanged, bar, show_rate);
  show_clip();
  show_rate();
  return bar;
}

}  // namespace choros::ui
