// TimelineView: the bottom dock. One track per take with its patterns as coloured clips (colour =
// graph node), the synthesised dance as a track of clips in walk order with its seams, a ruler in
// seconds and frames, and a playhead. Once the dance is measured, seams rougher than the recording
// are marked red (their figures in the tool tip), and a thin strip per foot (L, R) under the dance
// track shows the frames where that foot is planted.
//
// Interaction: LMB on the ruler or on empty track space scrubs (frameScrubbed); LMB on a clip
// selects its pattern (patternClicked); wheel zooms around the cursor, Ctrl+wheel scrolls,
// Alt+wheel steps the playhead, MMB drag pans; Home = view all; Up/Down = previous/next pattern
// boundary of the active track. The widget never changes its own data: the owner answers the
// signals by calling the setters (so selection and playhead stay in the document).
//
// Boundary drags: over an interior boundary of a take track the cursor becomes a resize cursor;
// LMB drags it (Alt held at the press: "only this boundary"). The view draws the dragged line with
// a frame readout and the owner's feedback (SetDragFeedback), keeps the frame strictly between the
// boundary's neighbours as they were at the press, and reports boundaryDragStarted / Moved (once
// per new frame) / Dropped; Escape or CancelBoundaryDrag() ends it with boundaryDragCancelled. New
// data arriving mid-drag (the re-optimised result) is drawn under the line; the drag goes on.
#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "ui/data/view_data.h"

namespace choros::ui {

class TimelineView : public QWidget {
  Q_OBJECT

 public:
  struct ClipHit {
    int track = 0;
    int clip = 0;  // index in the track's clips
    int pattern_id = 0;
    QRectF rect;  // widget coordinates
  };
  struct BoundaryHit {
    int track = 0;
    int boundary = 0;  // 0 = start of clip 0, i = end of clip i-1
    int frame = 0;
  };

  explicit TimelineView(QWidget* parent = nullptr);

  void SetData(TimelineData data);
  [[nodiscard]] const TimelineData& data() const { return data_; }
  // Does not emit frameScrubbed (it is how the document moves the playhead during playback).
  void SetPlayheadFrame(int frame);
  [[nodiscard]] int playhead_frame() const { return playhead_frame_; }
  void SetSelectedPattern(int pattern_id);  // -1 = none
  [[nodiscard]] int selected_pattern() const { return selected_pattern_; }
  void SetPinnedPatterns(std::vector<int> pattern_ids);
  // Track whose boundaries Up/Down visit; defaults to the dance if present, else the first take.
  void SetActiveTrack(int track);
  [[nodiscard]] int ActiveTrack() const;

  // View transform: x = header width + (frame - first visible frame) * pixels per frame.
  [[nodiscard]] double FrameToX(double frame) const;
  [[nodiscard]] double XToFrame(double x) const;
  [[nodiscard]] double pixels_per_frame() const { return pixels_per_frame_; }
  [[nodiscard]] double first_visible_frame() const { return first_visible_frame_; }
  [[nodiscard]] double LastVisibleFrame() const;
  void ZoomAround(double x, double factor);
  void ScrollByPixels(double dx);

  [[nodiscard]] QRectF TrackRect(int track) const;  // the clip lane of a track
  // The strip of foot `foot` (0 left, 1 right) under the dance track where its planted frames are
  // drawn; empty without a dance or without contacts.
  [[nodiscard]] QRectF ContactStripRect(int foot) const;
  // Index into the dance track's seam_quality of the seam mark at `pos` (nullopt: none there).
  [[nodiscard]] std::optional<int> SeamQualityAt(QPointF pos) const;
  // The tool tip of a seam mark: its figures, in the interface locale.
  [[nodiscard]] QString SeamToolTip(const SeamQualityInfo& seam) const;
  [[nodiscard]] std::vector<ClipHit> ClipRects() const;
  [[nodiscard]] std::optional<ClipHit> ClipAt(QPointF pos) const;
  // The boundary of `track` nearest to x within tolerance_px (for boundary dragging).
  [[nodiscard]] std::optional<BoundaryHit> BoundaryAt(double x, int track,
                                                      double tolerance_px = 4.0) const;
  // Boundaries of the active track strictly before / after `frame` (nullopt at the ends).
  [[nodiscard]] std::optional<int> PreviousBoundary(int frame) const;
  [[nodiscard]] std::optional<int> NextBoundary(int frame) const;
  // The interior take boundary a press at `pos` would drag (nullopt: none there).
  [[nodiscard]] std::optional<BoundaryHit> DraggableBoundaryAt(QPointF pos) const;

  // The boundary drag in progress.
  struct BoundaryDrag {
    BoundaryHit hit;    // track, boundary index, frame at the press
    int frame = 0;      // where it is now
    int min_frame = 0;  // limits: strictly between the neighbours at the press
    int max_frame = 0;
    bool only_this = false;  // Alt-drag
  };
  [[nodiscard]] const std::optional<BoundaryDrag>& boundary_drag() const { return drag_; }
  // Text under the frame readout while dragging; `feasible` false draws the line as refused.
  void SetDragFeedback(const QString& text, bool feasible);
  [[nodiscard]] const QString& drag_feedback() const { return drag_feedback_; }
  [[nodiscard]] bool drag_feasible() const { return drag_feasible_; }
  // Ends the drag without a drop (emits boundaryDragCancelled). No-op when not dragging.
  void CancelBoundaryDrag();

  // The texts painted for a clip of `frames` frames ("42 f · 1,40 s" in Greek), at the playhead
  // ("320  10,67 s") and on the ruler for `seconds`: numbers in the current locale (tests read
  // them).
  [[nodiscard]] QString ClipLengthText(int frames) const;
  [[nodiscard]] QString PlayheadText() const;
  // `step_s`: the ruler's label spacing (labels keep a decimal while it is below a second).
  [[nodiscard]] static QString RulerSecondsText(double seconds, double step_s = 1.0);

  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override;

 public slots:
  void viewAll();
  void goToPreviousBoundary();
  void goToNextBoundary();

 signals:
  void frameScrubbed(int frame);
  void patternClicked(int pattern_id);
  void boundaryDragStarted(int track, int boundary, int frame, bool only_this);
  void boundaryDragMoved(int track, int boundary, int frame, bool only_this);
  void boundaryDropped(int track, int boundary, int frame, bool only_this);
  void boundaryDragCancelled(int track, int boundary);
  // The view transform (first visible frame, pixels per frame or width) may have changed: views
  // drawn on the same time axis (the music track) repaint.
  void viewChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  bool event(QEvent* event) override;
  void changeEvent(QEvent* event) override;  // repaints for a new language or locale

 private:
  void Retranslate();  // the tool tip (the tracks' texts call tr() when painted)
  [[nodiscard]] int TotalFrames() const;
  [[nodiscard]] std::vector<int> boundaries(int track) const;
  [[nodiscard]] int ClampFrame(double frame) const;
  void ScrubTo(double x);
  void ClampView();
  void PaintRuler(QPainter& painter) const;
  void PaintTrack(QPainter& painter, int track) const;
  void PaintClip(QPainter& painter, const TimelineClip& clip, const QRectF& rect) const;
  void PaintSeams(QPainter& painter, const TimelineTrack& track, const QRectF& lane) const;
  void PaintContacts(QPainter& painter) const;
  [[nodiscard]] int DanceTrack() const;  // index of the synthesised track, -1 without one
  [[nodiscard]] bool ShowToolTipAt(const QPoint& pos, const QPoint& global_pos);
  void PaintDrag(QPainter& painter) const;
  void UpdateHoverCursor(QPointF pos);

  TimelineData data_;
  std::vector<int> pinned_patterns_;
  int playhead_frame_ = 0;
  int selected_pattern_ = -1;
  int active_track_ = -1;  // -1 = automatic
  double first_visible_frame_ = 0.0;
  double pixels_per_frame_ = 2.0;
  bool scrubbing_ = false;
  bool panning_ = false;
  double pan_last_x_ = 0.0;
  bool viewed_all_ = true;  // keep "view all" across resizes until the user zooms
  std::optional<BoundaryDrag> drag_;
  QString drag_feedback_;
  bool drag_feasible_ = true;
  bool resize_cursor_ = false;  // the hover cursor is the boundary one
};

}  // namespace choros::ui
