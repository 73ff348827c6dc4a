// MusicTrack: the music's row under the timeline's tracks: its waveform (one min/max bar per pixel
// column from precomputed peaks, so painting never touches the samples), its tracked beats as
// ticks and the downbeats (where patterns start) as stronger lines, and the playhead.
//
// It has no time axis of its own: it follows the TimelineView it is given (FrameToX, zoom and
// scroll, the timeline's viewChanged signal), so a beat sits exactly above or below the dance
// frame it falls on. Music time 0 is frame 0 of the dance.
//
// Interaction: LMB scrubs (frameScrubbed); the wheel zooms and scrolls the timeline as over the
// timeline itself; the context menu sets the downbeat to the beat under the cursor
// (downbeatPicked). Like every view it never changes its own data: the owner calls the setters.
#pragma once

#include <QWidget>
#include <memory>
#include <vector>

namespace choros::ui {

class TimelineView;
struct MusicData;

class MusicTrack : public QWidget {
  Q_OBJECT

 public:
  explicit MusicTrack(TimelineView* timeline, QWidget* parent = nullptr);

  // Null hides the track.
  void SetMusic(std::shared_ptr<const MusicData> music);
  [[nodiscard]] const std::shared_ptr<const MusicData>& music() const { return music_; }
  // Indices into the music's beat times that are drawn as downbeats.
  void SetDownbeats(std::vector<int> beat_indices);
  [[nodiscard]] const std::vector<int>& downbeats() const { return downbeats_; }
  void SetPlayheadFrame(int frame);

  // The timeline's transform at the music's time `seconds` (frames at the timeline's rate).
  [[nodiscard]] double TimeToX(double seconds) const;
  [[nodiscard]] double XToTime(double x) const;
  // Index of the beat nearest to x within tolerance_px, -1 if none.
  [[nodiscard]] int BeatAt(double x, double tolerance_px = 6.0) const;

  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override;

 signals:
  void frameScrubbed(int frame);
  void downbeatPicked(double seconds);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void changeEvent(QEvent* event) override;  // repaints for a new language or locale

 private:
  void Retranslate();  // the tool tip (the tempo and the context menu call tr() when shown)
  [[nodiscard]] double FrameRate() const;
  [[nodiscard]] double HeaderWidth() const;
  void ScrubTo(double x);

  TimelineView* timeline_;
  std::shared_ptr<const MusicData> music_;
  std::vector<int> downbeats_;
  int playhead_frame_ = 0;
  bool scrubbing_ = false;
};

}  // namespace choros::ui
