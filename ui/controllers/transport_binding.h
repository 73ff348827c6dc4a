// The transport bar bound to the document (displayed clip, playhead) and the playback (actions,
// speed, shuttle rate): the bar only shows what it is told and asks through its signals.
#pragma once

class QWidget;

namespace choros::ui {

class Document;
class PlaybackController;
class TransportBar;

// A TransportBar with the playback's buttons and speed presets, kept in step with `document` and
// `playback` (both must outlive it).
TransportBar* CreateTransportBar(Document* document, PlaybackController* playback, QWidget* parent);

}  // namespace choros::ui
