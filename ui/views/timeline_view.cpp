#include "ui/views/timeline_view.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "ui/data/pattern_palette.h"
#include "ui/util/number_format.h"

namespace choros::ui {
namespace {

constexpr double kHeaderWidthPx = 116.0;
constexpr double kRulerHeightPx = 34.0;
constexpr double kTrackHeightPx = 40.0;
constexpr double kTrackGapPx = 6.0;
constexpr double kMaxPixelsPerFrame = 48.0;
constexpr double kMinTickSpacingPx = 90.0;
const QColor kPlayheadColor(255, 112, 67);
const QColor kSeamColor(255, 204, 92);
const QColor kDragColor(120, 220, 255);
const QColor kRefusedColor(255, 90, 90);
const QColor kRoughSeamColor(235, 52, 52);
const QColor kPlantedColor(96, 200, 140);
constexpr double kContactStripPx = 6.0;  // one strip per foot under the dance track
constexpr double kContactGapPx = 3.0;
constexpr double kSeamHitPx = 6.0;  // tool tips of seam marks within this distance
constexpr double kBoundaryGrabPx = 4.0;

}  // namespace

QString TimelineView::RulerSecondsText(double seconds, double step_s) {
  // Every ruler step is a multiple of 0.1 s: one decimal whenever the step is below a second, so
  // neighbouring labels never read the same.
  return QStringLiteral("%1 s").arg(FormatFixed(seconds, step_s < 1.0 - 1e-9 ? 1 : 0));
}

QString TimelineView::ClipLengthText(int frames) const {
  return tr("%1 f · %2 s").arg(frames).arg(FormatFixed(frames / data_.frame_rate_hz, 2));
}

QString TimelineView::PlayheadText() const {
  return tr("%1  %2 s")
      .arg(playhead_frame_)
      .arg(FormatFixed(playhead_frame_ / data_.frame_rate_hz, 2));
}

void TimelineView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange) update();
  QWidget::changeEvent(event);
}

TimelineView::TimelineView(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  Retranslate();
}

void TimelineView::Retranslate() {
  setToolTip(
      tr("Timeline: click the ruler to scrub, click a pattern to select it.\n"
         "Drag a boundary to pin it there and re-optimise the others,\n"
         "Alt+drag to move only that boundary, Escape cancels the drag.\n"
         "Wheel: zoom, Ctrl+Wheel: scroll, Alt+Wheel: step, Home: view all,\n"
         "Up/Down: previous/next pattern boundary"));
}

void TimelineView::SetData(TimelineData data) {
  const bool had_contacts = data_.has_contacts();
  data_ = std::move(data);
  if (data_.has_contacts() != had_contacts) updateGeometry();  // the strips need room
  if (!(data_.frame_rate_hz > 0.0)) data_.frame_rate_hz = 30.0;
  if (drag_) {
    const int track = drag_->hit.track;
    if (track >= static_cast<int>(data_.tracks.size()) ||
        data_.tracks[static_cast<size_t>(track)].synthesised) {
      CancelBoundaryDrag();
    }
  }
  playhead_frame_ = ClampFrame(playhead_frame_);
  if (viewed_all_) {
    viewAll();
  } else {
    ClampView();
    update();
  }
}

void TimelineView::SetPlayheadFrame(int frame) {
  const int clamped = ClampFrame(frame);
  if (clamped == playhead_frame_) return;
  playhead_frame_ = clamped;
  update();
}

void TimelineView::SetSelectedPattern(int pattern_id) {
  if (selected_pattern_ == pattern_id) return;
  selected_pattern_ = pattern_id;
  update();
}

void TimelineView::SetPinnedPatterns(std::vector<int> pattern_ids) {
  pinned_patterns_ = std::move(pattern_ids);
  update();
}

void TimelineView::SetActiveTrack(int track) { active_track_ = track; }

int TimelineView::ActiveTrack() const {
  const int track_count = static_cast<int>(data_.tracks.size());
  if (active_track_ >= 0 && active_track_ < track_count) return active_track_;
  for (int i = 0; i < track_count; ++i) {
    if (data_.tracks[static_cast<size_t>(i)].synthesised) return i;
  }
  return track_count > 0 ? 0 : -1;
}

double TimelineView::FrameToX(double frame) const {
  return kHeaderWidthPx + (frame - first_visible_frame_) * pixels_per_frame_;
}

double TimelineView::XToFrame(double x) const {
  return first_visible_frame_ + (x - kHeaderWidthPx) / pixels_per_frame_;
}

double TimelineView::LastVisibleFrame() const { return XToFrame(width()); }

int TimelineView::TotalFrames() const {
  int frames = 0;
  for (const TimelineTrack& track : data_.tracks) {
    frames = std::max(frames, track.frame_count);
    if (!track.clips.empty()) frames = std::max(frames, track.clips.back().end_frame);
  }
  return frames;
}

int TimelineView::ClampFrame(double frame) const {
  const int last = std::max(TotalFrames() - 1, 0);
  if (!std::isfinite(frame)) return 0;
  return std::clamp(static_cast<int>(std::floor(frame)), 0, last);
}

void TimelineView::viewAll() {
  const double lane_px = std::max(width() - kHeaderWidthPx - 12.0, 50.0);
  const int frames = std::max(TotalFrames(), 1);
  pixels_per_frame_ = std::min(lane_px / frames, kMaxPixelsPerFrame);
  first_visible_frame_ = 0.0;
  viewed_all_ = true;
  update();
  emit viewChanged();
}

void TimelineView::ClampView() {
  const double lane_px = std::max(width() - kHeaderWidthPx, 50.0);
  const int frames = std::max(TotalFrames(), 1);
  const double min_ppf = 0.5 * lane_px / frames;
  pixels_per_frame_ =
      std::clamp(pixels_per_frame_, std::min(min_ppf, kMaxPixelsPerFrame), kMaxPixelsPerFrame);
  const double visible_frames = lane_px / pixels_per_frame_;
  const double max_first = std::max(frames - 0.5 * visible_frames, 0.0);
  // Never before 0 s: there is nothing to see there.
  first_visible_frame_ = std::clamp(first_visible_frame_, 0.0, max_first);
  emit viewChanged();
}

void TimelineView::ZoomAround(double x, double factor) {
  if (!(factor > 0.0)) return;
  const double anchor_frame = XToFrame(x);
  pixels_per_frame_ *= factor;
  ClampView();
  first_visible_frame_ = anchor_frame - (x - kHeaderWidthPx) / pixels_per_frame_;
  ClampView();
  viewed_all_ = false;
  update();
}

void TimelineView::ScrollByPixels(double dx) {
  first_visible_frame_ += dx / pixels_per_frame_;
  ClampView();
  viewed_all_ = false;
  update();
}

QRectF TimelineView::TrackRect(int track) const {
  const double top = kRulerHeightPx + kTrackGapPx + track * (kTrackHeightPx + kTrackGapPx);
  return {kHeaderWidthPx, top, std::max(width() - kHeaderWidthPx, 0.0), kTrackHeightPx};
}

int TimelineView::DanceTrack() const {
  for (int t = 0; t < static_cast<int>(data_.tracks.size()); ++t) {
    if (data_.tracks[static_cast<size_t>(t)].synthesised) return t;
  }
  return -1;
}

QRectF TimelineView::ContactStripRect(int foot) const {
  const int dance = DanceTrack();
  if (dance < 0 || foot < 0 || foot > 1) return {};
  if (data_.foot_contacts[static_cast<size_t>(foot)].empty()) return {};
  // In the gap under the dance lane (the dance is the last track, so nothing else is drawn there).
  const QRectF lane = TrackRect(dance);
  const double top = lane.bottom() + kContactGapPx + foot * (kContactStripPx + kContactGapPx);
  return {lane.left(), top, lane.width(), kContactStripPx};
}

std::optional<int> TimelineView::SeamQualityAt(QPointF pos) const {
  const int dance = DanceTrack();
  if (dance < 0 || pos.x() < kHeaderWidthPx) return std::nullopt;
  const QRectF lane = TrackRect(dance);
  if (pos.y() < lane.top() - 2 || pos.y() > lane.bottom() + 2) return std::nullopt;
  const std::vector<SeamQualityInfo>& seams = data_.seam_quality;
  std::optional<int> best;
  double best_distance = kSeamHitPx;
  for (int i = 0; i < static_cast<int>(seams.size()); ++i) {
    const double distance = std::abs(FrameToX(seams[static_cast<size_t>(i)].frame) - pos.x());
    // Rough seams win ties: they are the ones worth reading.
    if (distance < best_distance ||
        (best && distance == best_distance && seams[static_cast<size_t>(i)].rough)) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

QString TimelineView::SeamToolTip(const SeamQualityInfo& seam) const {
  const QString title = seam.rough ? tr("Seam at frame %1: rougher than the recording")
                                   : tr("Seam at frame %1: as smooth as the recording");
  return title.arg(seam.frame) + QLatin1Char('\n') +
         tr("Pose jump: %1× the recording's 99.5th percentile")
             .arg(FormatFixed(seam.pose_jump_ratio, 2)) +
         QLatin1Char('\n') +
         tr("Peak acceleration: %1× the recording's 99.5th percentile")
             .arg(FormatFixed(seam.peak_acceleration_ratio, 2)) +
         QLatin1Char('\n') +
         tr("Foot sliding: %1× the recording's").arg(FormatFixed(seam.foot_sliding_ratio, 2));
}

bool TimelineView::ShowToolTipAt(const QPoint& pos, const QPoint& global_pos) {
  if (DanceTrack() < 0) return false;
  if (const std::optional<int> seam = SeamQualityAt(pos)) {
    QToolTip::showText(global_pos, SeamToolTip(data_.seam_quality[static_cast<size_t>(*seam)]),
                       this);
    return true;
  }
  for (int foot = 0; foot < 2; ++foot) {
    const QRectF strip = ContactStripRect(foot).adjusted(0, -1, 0, 1);
    if (strip.isEmpty() || !strip.contains(pos)) continue;
    const std::vector<std::uint8_t>& planted = data_.foot_contacts[static_cast<size_t>(foot)];
    const int frame = ClampFrame(XToFrame(pos.x()));
    const bool down =
        frame < static_cast<int>(planted.size()) && planted[static_cast<size_t>(frame)];
    const QString text = foot == 0 ? (down ? tr("Left foot planted at frame %1")
                                           : tr("Left foot in the air at frame %1"))
                                   : (down ? tr("Right foot planted at frame %1")
                                           : tr("Right foot in the air at frame %1"));
    QToolTip::showText(global_pos, text.arg(frame), this);
    return true;
  }
  return false;
}

std::vector<TimelineView::ClipHit> TimelineView::ClipRects() const {
  std::vector<ClipHit> hits;
  for (int t = 0; t < static_cast<int>(data_.tracks.size()); ++t) {
    const QRectF lane = TrackRect(t);
    const std::vector<TimelineClip>& clips = data_.tracks[static_cast<size_t>(t)].clips;
    for (int c = 0; c < static_cast<int>(clips.size()); ++c) {
      const TimelineClip& clip = clips[static_cast<size_t>(c)];
      const double x0 = FrameToX(clip.begin_frame);
      const double x1 = FrameToX(clip.end_frame);
      hits.push_back(
          {t, c, clip.pattern_id, QRectF(x0, lane.top() + 2, x1 - x0, lane.height() - 4)});
    }
  }
  return hits;
}

std::optional<TimelineView::ClipHit> TimelineView::ClipAt(QPointF pos) const {
  if (pos.x() < kHeaderWidthPx) return std::nullopt;
  for (const ClipHit& hit : ClipRects()) {
    // Clips are half-open: the right edge belongs to the next clip.
    const QRectF& r = hit.rect;
    if (pos.x() >= r.left() && pos.x() < r.right() && pos.y() >= r.top() && pos.y() < r.bottom()) {
      return hit;
    }
  }
  return std::nullopt;
}

std::vector<int> TimelineView::boundaries(int track) const {
  std::vector<int> frames;
  if (track < 0 || track >= static_cast<int>(data_.tracks.size())) return frames;
  for (const TimelineClip& clip : data_.tracks[static_cast<size_t>(track)].clips) {
    if (frames.empty() || frames.back() != clip.begin_frame) frames.push_back(clip.begin_frame);
    frames.push_back(clip.end_frame);
  }
  return frames;
}

std::optional<TimelineView::BoundaryHit> TimelineView::BoundaryAt(double x, int track,
                                                                  double tolerance_px) const {
  const std::vector<int> frames = boundaries(track);
  std::optional<BoundaryHit> best;
  double best_distance = tolerance_px;
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    const double distance = std::abs(FrameToX(frames[static_cast<size_t>(i)]) - x);
    if (distance <= best_distance) {
      best_distance = distance;
      best = BoundaryHit{track, i, frames[static_cast<size_t>(i)]};
    }
  }
  return best;
}

std::optional<TimelineView::BoundaryHit> TimelineView::DraggableBoundaryAt(QPointF pos) const {
  if (pos.x() < kHeaderWidthPx) return std::nullopt;
  for (int t = 0; t < static_cast<int>(data_.tracks.size()); ++t) {
    if (data_.tracks[static_cast<size_t>(t)].synthesised) continue;
    const QRectF lane = TrackRect(t);
    if (pos.y() < lane.top() || pos.y() >= lane.bottom()) continue;
    const std::optional<BoundaryHit> hit = BoundaryAt(pos.x(), t, kBoundaryGrabPx);
    const int count = static_cast<int>(boundaries(t).size());
    if (hit && hit->boundary > 0 && hit->boundary < count - 1) return hit;
    return std::nullopt;
  }
  return std::nullopt;
}

void TimelineView::SetDragFeedback(const QString& text, bool feasible) {
  drag_feedback_ = text;
  drag_feasible_ = feasible;
  if (drag_) update();
}

void TimelineView::CancelBoundaryDrag() {
  if (!drag_) return;
  const BoundaryHit hit = drag_->hit;
  drag_.reset();
  update();
  emit boundaryDragCancelled(hit.track, hit.boundary);
}

void TimelineView::UpdateHoverCursor(QPointF pos) {
  const bool over = DraggableBoundaryAt(pos).has_value();
  if (over == resize_cursor_) return;
  resize_cursor_ = over;
  if (over) {
    setCursor(Qt::SizeHorCursor);
  } else {
    unsetCursor();
  }
}

std::optional<int> TimelineView::PreviousBoundary(int frame) const {
  const std::vector<int> frames = boundaries(ActiveTrack());
  for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
    if (*it < frame) return *it;
  }
  return std::nullopt;
}

std::optional<int> TimelineView::NextBoundary(int frame) const {
  for (int boundary : boundaries(ActiveTrack())) {
    // The end of the last clip is exclusive; the playhead stops on its last frame.
    const int reachable = ClampFrame(boundary);
    if (reachable > frame) return reachable;
  }
  return std::nullopt;
}

void TimelineView::goToPreviousBoundary() {
  if (const std::optional<int> frame = PreviousBoundary(playhead_frame_)) {
    playhead_frame_ = *frame;
    update();
    emit frameScrubbed(*frame);
  }
}

void TimelineView::goToNextBoundary() {
  if (const std::optional<int> frame = NextBoundary(playhead_frame_)) {
    playhead_frame_ = *frame;
    update();
    emit frameScrubbed(*frame);
  }
}

QSize TimelineView::sizeHint() const {
  const int tracks = std::max(static_cast<int>(data_.tracks.size()), 2);
  const int dance = DanceTrack();
  const double strips =
      dance >= 0 && data_.has_contacts() ? 2 * (kContactStripPx + kContactGapPx) : 0.0;
  return {960,
          static_cast<int>(kRulerHeightPx + tracks * (kTrackHeightPx + kTrackGapPx) + strips + 16)};
}

QSize TimelineView::minimumSizeHint() const {
  return {320, static_cast<int>(kRulerHeightPx + kTrackHeightPx + 2 * kTrackGapPx)};
}

void TimelineView::ScrubTo(double x) {
  const int frame = ClampFrame(XToFrame(x) + 0.5);
  if (frame == playhead_frame_ && scrubbing_) return;
  playhead_frame_ = frame;
  update();
  emit frameScrubbed(frame);
}

void TimelineView::mousePressEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (event->button() == Qt::MiddleButton) {
    panning_ = true;
    pan_last_x_ = pos.x();
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() != Qt::LeftButton || pos.x() < kHeaderWidthPx) return;
  if (drag_) return;
  if (const std::optional<BoundaryHit> hit = DraggableBoundaryAt(pos)) {
    const std::vector<int> frames = boundaries(hit->track);
    const size_t i = static_cast<size_t>(hit->boundary);
    drag_ = BoundaryDrag{*hit, hit->frame, frames[i - 1] + 1, frames[i + 1] - 1,
                         (event->modifiers() & Qt::AltModifier) != 0};
    drag_feedback_.clear();
    drag_feasible_ = true;
    setFocus(Qt::MouseFocusReason);  // Escape must reach the drag
    setCursor(Qt::SizeHorCursor);
    update();
    emit boundaryDragStarted(hit->track, hit->boundary, hit->frame, drag_->only_this);
    return;
  }
  if (pos.y() >= kRulerHeightPx) {
    if (const std::optional<ClipHit> hit = ClipAt(pos)) {
      selected_pattern_ = hit->pattern_id;
      update();
      emit patternClicked(hit->pattern_id);
      return;
    }
  }
  // The first frame of a scrub always emits, even when the playhead is already there.
  scrubbing_ = false;
  ScrubTo(pos.x());
  scrubbing_ = true;
}

void TimelineView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (panning_) {
    ScrollByPixels(pan_last_x_ - pos.x());
    pan_last_x_ = pos.x();
  } else if (drag_) {
    const double wanted = std::round(XToFrame(pos.x()));
    const int frame =
        std::isfinite(wanted)
            ? static_cast<int>(std::clamp(wanted, static_cast<double>(drag_->min_frame),
                                          static_cast<double>(drag_->max_frame)))
            : drag_->frame;
    if (frame != drag_->frame) {
      drag_->frame = frame;
      update();
      emit boundaryDragMoved(drag_->hit.track, drag_->hit.boundary, frame, drag_->only_this);
    }
  } else if (scrubbing_) {
    ScrubTo(pos.x());
  } else if (event->buttons() == Qt::NoButton) {
    UpdateHoverCursor(pos);
  }
}

void TimelineView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    panning_ = false;
    unsetCursor();
  }
  if (event->button() == Qt::LeftButton) {
    scrubbing_ = false;
    if (drag_) {
      const BoundaryDrag drag = *drag_;
      drag_.reset();
      resize_cursor_ = false;
      UpdateHoverCursor(event->position());
      update();
      emit boundaryDropped(drag.hit.track, drag.hit.boundary, drag.frame, drag.only_this);
    }
  }
}

bool TimelineView::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    if (ShowToolTipAt(help->pos(), help->globalPos())) return true;
  }
  // Escape during a drag is the drag's, not the window's (Pipeline > Cancel has it as a shortcut).
  if (event->type() == QEvent::ShortcutOverride && drag_ &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    event->accept();
    return true;
  }
  return QWidget::event(event);
}

void TimelineView::wheelEvent(QWheelEvent* event) {
  // Alt swaps the wheel axis on some platforms: read whichever component moved.
  const QPoint angle = event->angleDelta();
  const int steps_eighths = angle.y() != 0 ? angle.y() : angle.x();
  if (steps_eighths == 0) return;
  const double notches = steps_eighths / 120.0;
  const Qt::KeyboardModifiers mods = event->modifiers();
  if (mods & Qt::AltModifier) {
    const int frame = ClampFrame(playhead_frame_ + (notches > 0 ? 1 : -1));
    if (frame != playhead_frame_) {
      playhead_frame_ = frame;
      update();
      emit frameScrubbed(frame);
    }
  } else if (mods & Qt::ControlModifier) {
    ScrollByPixels(-notches * 80.0);
  } else {
    ZoomAround(event->position().x(), std::pow(1.25, notches));
  }
  event->accept();
}

void TimelineView::keyPressEvent(QKeyEvent* event) {
  if (drag_ && event->key() == Qt::Key_Escape) {
    CancelBoundaryDrag();
    resize_cursor_ = false;
    unsetCursor();
    event->accept();
    return;
  }
  switch (event->key()) {
    case Qt::Key_Home:
      viewAll();
      break;
    case Qt::Key_Up:
      goToPreviousBoundary();
      break;
    case Qt::Key_Down:
      goToNextBoundary();
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  event->accept();
}

void TimelineView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (viewed_all_) {
    viewAll();
  } else {
    ClampView();
  }
}

// ---- painting ----------------------------------------------------------------------------------

void TimelineView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing, true);
  const QPalette& pal = palette();
  painter.fillRect(rect(), pal.color(QPalette::Base));

  for (int t = 0; t < static_cast<int>(data_.tracks.size()); ++t) PaintTrack(painter, t);
  PaintContacts(painter);
  PaintRuler(painter);

  // Header column (drawn last among the static parts so clips scroll under it).
  const QRectF header(0, 0, kHeaderWidthPx, height());
  painter.fillRect(header, pal.color(QPalette::Window));
  painter.setPen(pal.color(QPalette::Mid));
  painter.drawLine(QPointF(kHeaderWidthPx - 0.5, 0), QPointF(kHeaderWidthPx - 0.5, height()));
  QFont name_font = font();
  for (int t = 0; t < static_cast<int>(data_.tracks.size()); ++t) {
    const TimelineTrack& track = data_.tracks[static_cast<size_t>(t)];
    const QRectF lane = TrackRect(t);
    const QRectF label(8, lane.top(), kHeaderWidthPx - 14, lane.height());
    name_font.setBold(t == ActiveTrack());
    painter.setFont(name_font);
    painter.setPen(pal.color(QPalette::WindowText));
    // The dance track is named when painted, so it follows the interface language.
    const QString name = track.synthesised ? tr("Dance") : QString::fromStdString(track.name);
    const QString elided =
        painter.fontMetrics().elidedText(name, Qt::ElideMiddle, static_cast<int>(label.width()));
    painter.drawText(label.adjusted(0, 3, 0, 0), Qt::AlignLeft | Qt::AlignTop, elided);
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    painter.setFont(small);
    painter.setPen(pal.color(QPalette::PlaceholderText));
    const QString detail = track.synthesised ? tr("%1 seams").arg(track.seam_frames.size())
                                             : tr("%1 patterns").arg(track.clips.size());
    painter.drawText(label.adjusted(0, 0, 0, -4), Qt::AlignLeft | Qt::AlignBottom, detail);
  }
  for (int foot = 0; foot < 2; ++foot) {
    const QRectF strip = ContactStripRect(foot);
    if (strip.isEmpty()) continue;
    QFont tiny = font();
    tiny.setPixelSize(static_cast<int>(kContactStripPx + kContactGapPx));
    painter.setFont(tiny);
    painter.setPen(pal.color(QPalette::PlaceholderText));
    // "L" / "R": the feet's initials, as on a dope sheet.
    painter.drawText(QRectF(8, strip.top() - kContactGapPx, kHeaderWidthPx - 16,
                            strip.height() + 2 * kContactGapPx),
                     Qt::AlignRight | Qt::AlignVCenter, foot == 0 ? tr("L") : tr("R"));
  }
  painter.setFont(font());
  painter.setPen(pal.color(QPalette::PlaceholderText));
  painter.drawText(QRectF(8, 0, kHeaderWidthPx - 12, kRulerHeightPx),
                   Qt::AlignLeft | Qt::AlignVCenter,
                   tr("%1 fps").arg(FormatSignificant(data_.frame_rate_hz, 4)));

  PaintDrag(painter);

  // Playhead over everything.
  const double x = FrameToX(playhead_frame_);
  if (x >= kHeaderWidthPx - 1) {
    painter.setPen(QPen(kPlayheadColor, 1.5));
    painter.drawLine(QPointF(x, kRulerHeightPx - 8), QPointF(x, height()));
    QPainterPath handle;
    handle.moveTo(x - 6, kRulerHeightPx - 16);
    handle.lineTo(x + 6, kRulerHeightPx - 16);
    handle.lineTo(x + 6, kRulerHeightPx - 8);
    handle.lineTo(x, kRulerHeightPx - 2);
    handle.lineTo(x - 6, kRulerHeightPx - 8);
    handle.closeSubpath();
    painter.fillPath(handle, kPlayheadColor);
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    painter.setFont(small);
    const QString label = PlayheadText();
    const QRectF label_rect(x + 8, kRulerHeightPx - 17, 120, 14);
    painter.fillRect(
        label_rect.adjusted(-2, 0, -120 + painter.fontMetrics().horizontalAdvance(label) + 4, 0),
        pal.color(QPalette::Window));
    painter.setPen(kPlayheadColor);
    painter.drawText(label_rect, Qt::AlignLeft | Qt::AlignVCenter, label);
  }
  if (hasFocus()) {
    painter.setPen(QPen(pal.color(QPalette::Highlight), 1));
    painter.drawRect(QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5));
  }
}

void TimelineView::PaintDrag(QPainter& painter) const {
  if (!drag_) return;
  const QRectF lane = TrackRect(drag_->hit.track);
  const QColor color = drag_feasible_ ? kDragColor : kRefusedColor;
  painter.save();
  painter.setClipRect(QRectF(kHeaderWidthPx, 0, width() - kHeaderWidthPx, height()));
  // Where the boundary was at the press, then where it is now.
  const double origin_x = FrameToX(drag_->hit.frame);
  painter.setPen(QPen(palette().color(QPalette::WindowText), 1, Qt::DashLine));
  painter.drawLine(QPointF(origin_x, lane.top()), QPointF(origin_x, lane.bottom()));
  const double x = FrameToX(drag_->frame);
  painter.setPen(QPen(color, 2.5));
  painter.drawLine(QPointF(x, kRulerHeightPx), QPointF(x, lane.bottom() + 4));
  QPainterPath grip;
  grip.addRoundedRect(QRectF(x - 3, lane.center().y() - 9, 6, 18), 2, 2);
  painter.fillPath(grip, color);

  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  const int delta = drag_->frame - drag_->hit.frame;
  const QString readout = tr("Frame %1 (%2%3) · %4 s")
                              .arg(drag_->frame)
                              .arg(delta >= 0 ? QStringLiteral("+") : QString())
                              .arg(delta)
                              .arg(FormatFixed(drag_->frame / data_.frame_rate_hz, 2));
  const QString mode = drag_->only_this ? tr("Only this boundary") : tr("Pin, re-optimise others");
  const QString detail = drag_feedback_.isEmpty() ? mode : drag_feedback_;
  const QFontMetricsF metrics(small);
  const double text_w =
      std::min(std::max(metrics.horizontalAdvance(readout), metrics.horizontalAdvance(detail)) + 12,
               std::max(width() - kHeaderWidthPx - 8, 60.0));
  const double box_h = 2 * metrics.height() + 8;
  // Below the lane when there is room, else above it; right of the line unless that overflows.
  double box_x = x + 8;
  if (box_x + text_w > width() - 4) box_x = std::max(kHeaderWidthPx + 2, x - 8 - text_w);
  double box_y = lane.bottom() + 6;
  if (box_y + box_h > height() - 2) box_y = std::max(kRulerHeightPx + 2, lane.top() - box_h - 4);
  const QRectF box(box_x, box_y, text_w, box_h);
  painter.setPen(QPen(color, 1));
  painter.setBrush(palette().color(QPalette::ToolTipBase));
  painter.drawRoundedRect(box, 3, 3);
  painter.setPen(palette().color(QPalette::ToolTipText));
  const QRectF text_box = box.adjusted(6, 4, -6, -4);
  painter.drawText(text_box, Qt::AlignLeft | Qt::AlignTop,
                   metrics.elidedText(readout, Qt::ElideRight, text_box.width()));
  painter.setPen(drag_feasible_ ? palette().color(QPalette::ToolTipText) : kRefusedColor);
  painter.drawText(text_box, Qt::AlignLeft | Qt::AlignBottom,
                   metrics.elidedText(detail, Qt::ElideRight, text_box.width()));
  painter.restore();
}

void TimelineView::PaintRuler(QPainter& painter) const {
  const QPalette& pal = palette();
  const QRectF ruler(kHeaderWidthPx, 0, width() - kHeaderWidthPx, kRulerHeightPx);
  painter.fillRect(ruler, pal.color(QPalette::Window).lighter(112));
  painter.setPen(pal.color(QPalette::Mid));
  painter.drawLine(QPointF(ruler.left(), ruler.bottom() - 0.5),
                   QPointF(ruler.right(), ruler.bottom() - 0.5));

  const double fps = data_.frame_rate_hz;
  constexpr double kStepsS[] = {0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800};
  double step_s = kStepsS[std::size(kStepsS) - 1];
  for (double candidate : kStepsS) {
    if (candidate * fps * pixels_per_frame_ >= kMinTickSpacingPx) {
      step_s = candidate;
      break;
    }
  }
  const double minor_s = step_s / 5.0;
  const double first_s =
      std::max(0.0, std::floor(XToFrame(kHeaderWidthPx) / fps / minor_s) * minor_s);
  const double last_s = XToFrame(width()) / fps;
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  painter.save();
  painter.setClipRect(ruler);
  for (int i = 0;; ++i) {
    const double t_s = first_s + i * minor_s;
    if (t_s > last_s) break;
    const double x = std::round(FrameToX(t_s * fps)) + 0.5;
    const double major_ratio = t_s / step_s;
    const bool major = std::abs(major_ratio - std::round(major_ratio)) < 1e-6;
    painter.setPen(major ? pal.color(QPalette::WindowText) : pal.color(QPalette::Mid));
    painter.drawLine(QPointF(x, kRulerHeightPx - (major ? 12 : 5)), QPointF(x, kRulerHeightPx - 1));
    if (major) {
      painter.setPen(pal.color(QPalette::WindowText));
      painter.drawText(QPointF(x + 4, 13), RulerSecondsText(t_s, step_s));
      painter.setPen(pal.color(QPalette::PlaceholderText));
      painter.drawText(QPointF(x + 4, 25),
                       QString::number(static_cast<long long>(std::llround(t_s * fps))));
    }
  }
  painter.restore();
}

void TimelineView::PaintTrack(QPainter& painter, int t) const {
  const TimelineTrack& track = data_.tracks[static_cast<size_t>(t)];
  const QRectF lane = TrackRect(t);
  const QPalette& pal = palette();
  painter.save();
  painter.setClipRect(lane.adjusted(0, -2, 0, 2));
  painter.fillRect(lane, pal.color(QPalette::AlternateBase));
  // The take's extent, including frames no pattern covers (lead-in, tail).
  const int frames =
      std::max(track.frame_count, track.clips.empty() ? 0 : track.clips.back().end_frame);
  const QRectF extent(FrameToX(0), lane.top() + 2, frames * pixels_per_frame_, lane.height() - 4);
  painter.fillRect(extent, pal.color(QPalette::Window).lighter(125));
  // What free start left out, named where there is room for the word.
  const TrimmedRanges trimmed = TrimmedRangesOf(track);
  painter.setPen(pal.color(QPalette::PlaceholderText));
  const QFontMetrics metrics(font());
  const auto label = [&](int begin, int end, const QString& text) {
    const QRectF gap(FrameToX(begin), lane.top() + 2, (end - begin) * pixels_per_frame_,
                     lane.height() - 4);
    if (gap.width() >= metrics.horizontalAdvance(text) + 8)
      painter.drawText(gap, Qt::AlignCenter, text);
  };
  if (trimmed.has_lead_in()) label(0, trimmed.lead_in_end, tr("lead-in"));
  if (trimmed.has_tail()) label(trimmed.tail_begin, trimmed.frame_count, tr("tail"));
  for (const TimelineClip& clip : track.clips) {
    const double x0 = FrameToX(clip.begin_frame);
    const double x1 = FrameToX(clip.end_frame);
    if (x1 < kHeaderWidthPx || x0 > width()) continue;
    PaintClip(painter, clip, QRectF(x0, lane.top() + 2, x1 - x0, lane.height() - 4));
  }
  if (track.synthesised) PaintSeams(painter, track, lane);
  painter.restore();
}

void TimelineView::PaintSeams(QPainter& painter, const TimelineTrack& track,
                              const QRectF& lane) const {
  const auto mark = [&](double x, const QColor& color, double half_width, double depth) {
    painter.setPen(QPen(color, 1.5));
    painter.drawLine(QPointF(x, lane.top()), QPointF(x, lane.bottom()));
    QPainterPath marker;
    marker.moveTo(x - half_width, lane.top());
    marker.lineTo(x + half_width, lane.top());
    marker.lineTo(x, lane.top() + depth);
    marker.closeSubpath();
    painter.fillPath(marker, color);
  };
  for (int seam : track.seam_frames) mark(FrameToX(seam), kSeamColor, 4, 6);
  // Rough seams over the plain ones, larger and with a foot triangle too, so they read at a glance.
  for (const SeamQualityInfo& seam : data_.seam_quality) {
    if (!seam.rough) continue;
    const double x = FrameToX(seam.frame);
    if (x < kHeaderWidthPx - 8 || x > width() + 8) continue;
    mark(x, kRoughSeamColor, 6, 10);
    QPainterPath foot;
    foot.moveTo(x - 5, lane.bottom());
    foot.lineTo(x + 5, lane.bottom());
    foot.lineTo(x, lane.bottom() - 8);
    foot.closeSubpath();
    painter.fillPath(foot, kRoughSeamColor);
  }
}

void TimelineView::PaintContacts(QPainter& painter) const {
  const int first = std::max(0, static_cast<int>(std::floor(XToFrame(kHeaderWidthPx))));
  const int last_visible = static_cast<int>(std::ceil(LastVisibleFrame()));
  painter.save();
  painter.setClipRect(QRectF(kHeaderWidthPx, 0, width() - kHeaderWidthPx, height()));
  for (int foot = 0; foot < 2; ++foot) {
    const QRectF strip = ContactStripRect(foot);
    if (strip.isEmpty()) continue;
    const std::vector<std::uint8_t>& planted = data_.foot_contacts[static_cast<size_t>(foot)];
    const int end = std::min(static_cast<int>(planted.size()), last_visible + 1);
    const double x_end = FrameToX(static_cast<double>(planted.size()));
    painter.fillRect(QRectF(FrameToX(0), strip.top(), x_end - FrameToX(0), strip.height()),
                     palette().color(QPalette::AlternateBase));
    // One rectangle per run of planted frames, so a zoomed-out strip costs no more than its runs.
    for (int f = first; f < end;) {
      if (!planted[static_cast<size_t>(f)]) {
        ++f;
        continue;
      }
      int run_end = f;
      while (run_end < static_cast<int>(planted.size()) && planted[static_cast<size_t>(run_end)]) {
        ++run_end;
      }
      const double x0 = FrameToX(f), x1 = FrameToX(run_end);
      painter.fillRect(QRectF(x0, strip.top(), std::max(x1 - x0, 1.0), strip.height()),
                       kPlantedColor);
      f = run_end;
    }
  }
  painter.restore();
}

void TimelineView::PaintClip(QPainter& painter, const TimelineClip& clip,
                             const QRectF& rect) const {
  const bool selected = clip.pattern_id == selected_pattern_;
  QColor fill = PatternColor(clip.pattern_id);
  if (selected_pattern_ >= 0 && !selected) fill = fill.darker(135);
  const QRectF body = rect.adjusted(0.5, 0.5, -0.5, -0.5);
  painter.setPen(QPen(selected ? QColor(255, 255, 255) : fill.darker(170), selected ? 2.0 : 1.0));
  painter.setBrush(fill);
  painter.drawRoundedRect(body, 3, 3);

  const bool pinned = std::find(pinned_patterns_.begin(), pinned_patterns_.end(),
                                clip.pattern_id) != pinned_patterns_.end();
  double text_right = body.right() - 4;
  if (pinned && body.width() > 14) {
    // A drawing-pin glyph in the top-right corner.
    const QPointF head(body.right() - 8, body.top() + 7);
    painter.setPen(QPen(QColor(30, 30, 30), 1.5));
    painter.drawLine(head, head + QPointF(-4, 8));
    painter.setPen(QPen(QColor(20, 20, 20), 1));
    painter.setBrush(QColor(240, 72, 72));
    painter.drawEllipse(head, 3.5, 3.5);
    text_right -= 14;
  }
  if (body.width() < 18) return;
  const QRectF text_rect(body.left() + 5, body.top() + 1, text_right - body.left() - 5,
                         body.height() - 2);
  QFont bold = font();
  bold.setBold(true);
  painter.setFont(bold);
  painter.setPen(QColor(250, 250, 250));
  const QString id = QStringLiteral("P%1").arg(clip.pattern_id);
  painter.drawText(text_rect, Qt::AlignLeft | Qt::AlignTop, id);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  painter.setPen(QColor(235, 235, 235, 220));
  const int frames = clip.length_frames();
  QString length = ClipLengthText(frames);
  if (painter.fontMetrics().horizontalAdvance(length) > text_rect.width())
    length = QString::number(frames);
  if (painter.fontMetrics().horizontalAdvance(length) <= text_rect.width()) {
    painter.drawText(text_rect, Qt::AlignLeft | Qt::AlignBottom, length);
  }
}

}  // namespace choros::ui
