// MusicPlayer: plays the loaded music with the dance (Qt Multimedia), following the transport.
//
// Music time 0 is frame 0 of the synthesised dance, so the music sounds while the viewport shows
// the dance and playback runs forwards; it pauses with the transport, when a take is shown, when
// shuttling backwards, and past its end. Its rate follows the speed presets and the shuttle.
// The animation keeps its own clock (PlaybackController); the player follows it: every played
// frame compares the audio position with the frame's time and seeks when they drift apart by more
// than kMaxDriftMs (also how scrubbing, jumps and loops reach the audio).
//
// Without an audio output (a headless machine, CI) no media player is made: the dance plays
// silently and statusMessage says so once. Media errors do the same; nothing blocks or throws.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <memory>

class QAction;
class QAudioOutput;
class QMediaPlayer;

namespace choros::ui {

class Document;
class PlaybackController;

class MusicPlayer : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxDriftMs = 80;

  MusicPlayer(Document* document, PlaybackController* playback, QObject* parent = nullptr);
  ~MusicPlayer() override;

  QAction* mute_action() { return mute_; }
  // Sets the action's texts with tr() again (the main window calls it on a language change).
  void Retranslate();
  // False when there is no audio output (or the media backend failed): playback stays silent.
  [[nodiscard]] bool audio_available() const { return player_ != nullptr; }
  // True while the music is meant to sound (the audio may still be starting).
  [[nodiscard]] bool sounding() const { return sounding_; }
  // Where the music should be for the current frame, in ms (-1 without music).
  [[nodiscard]] qint64 TargetPositionMs() const;

 signals:
  void statusMessage(const QString& message);

 private:
  bool EnsurePlayer();
  void LoadSource();
  void Update();

  Document* document_;
  PlaybackController* playback_;
  QMediaPlayer* player_ = nullptr;
  QAudioOutput* output_ = nullptr;
  QAction* mute_ = nullptr;
  QString source_path_;
  QElapsedTimer since_seek_;  // the audio position settles after a seek or a start
  bool sounding_ = false;
  bool player_failed_ = false;
  bool told_silent_ = false;
};

}  // namespace choros::ui
