#include "ui/views/music_track.h"

#include <QContextMenuEvent>
#include <QEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "core/project/music_analysis_cache.h"
#include "ui/data/music_data.h"
#include "ui/util/number_format.h"
#include "ui/views/timeline_view.h"

namespace choros::ui {
namespace {

constexpr int kTrackHeightPx = 58;
const QColor kWaveColor(96, 165, 250);
const QColor kBeatColor(226, 232, 240, 160);
const QColor kDownbeatColor(250, 204, 21, 220);
const QColor kPlayheadColor(255, 112, 67);

}  // namespace

MusicTrack::MusicTrack(TimelineView* timeline, QWidget* parent)
    : QWidget(parent), timeline_(timeline) {
  setObjectName(QStringLiteral("musicTrack"));
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  connect(timeline_, &TimelineView::viewChanged, this, qOverload<>(&QWidget::update));
  setVisible(false);
  Retranslate();
}

void MusicTrack::Retranslate() {
  setToolTip(
      tr("Music: click to scrub, wheel to zoom like the timeline,\n"
         "right-click a beat to make it the downbeat"));
}

void MusicTrack::SetMusic(std::shared_ptr<const MusicData> music) {
  if (music == music_) return;
  music_ = std::move(music);
  setVisible(music_ != nullptr);
  update();
}

void MusicTrack::SetDownbeats(std::vector<int> beat_indices) {
  if (beat_indices == downbeats_) return;
  downbeats_ = std::move(beat_indices);
  update();
}

void MusicTrack::SetPlayheadFrame(int frame) {
  if (frame == playhead_frame_) return;
  playhead_frame_ = frame;
  if (isVisible()) update();
}

double MusicTrack::FrameRate() const {
  const double fps = timeline_->data().frame_rate_hz;
  return fps > 0.0 ? fps : 30.0;
}

double MusicTrack::HeaderWidth() const {
  return timeline_->FrameToX(timeline_->first_visible_frame());
}

double MusicTrack::TimeToX(double seconds) const {
  return timeline_->FrameToX(seconds * FrameRate());
}

double MusicTrack::XToTime(double x) const { return timeline_->XToFrame(x) / FrameRate(); }

int MusicTrack::BeatAt(double x, double tolerance_px) const {
  if (!music_) return -1;
  const std::vector<double>& beats = music_->analysis->tempo.beat_times_s;
  const double t = XToTime(x);
  const auto it = std::lower_bound(beats.begin(), beats.end(), t);
  int best = -1;
  double best_px = tolerance_px;
  for (auto candidate : {it - 1, it}) {
    if (candidate < beats.begin() || candidate >= beats.end()) continue;
    const double px = std::abs(TimeToX(*candidate) - x);
    if (px <= best_px) {
      best_px = px;
      best = static_cast<int>(candidate - beats.begin());
    }
  }
  return best;
}

QSize MusicTrack::sizeHint() const { return {600, kTrackHeightPx}; }

QSize MusicTrack::minimumSizeHint() const { return {200, kTrackHeightPx}; }

void MusicTrack::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const QPalette& pal = palette();
  painter.fillRect(rect(), pal.color(QPalette::Base));
  const double header = HeaderWidth();
  const double lane_top = 4.0;
  const double lane_height = height() - 8.0;
  const double mid = lane_top + lane_height / 2.0;
  if (music_) {
    // The music's extent, then one min/max bar per pixel column.
    const double x0 = std::max(header, TimeToX(0.0));
    const double x1 = std::min<double>(width(), TimeToX(music_->duration_s));
    painter.fillRect(QRectF(x0, lane_top, std::max(0.0, x1 - x0), lane_height),
                     pal.color(QPalette::AlternateBase));
    painter.setPen(QPen(kWaveColor, 1.0));
    const double half = lane_height / 2.0 - 1.0;
    for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
      const auto [lo, hi] = music_->peaks.Range(XToTime(x), XToTime(x + 1.0));
      if (lo == 0.0F && hi == 0.0F) continue;
      const double top = mid - std::clamp(static_cast<double>(hi), -1.0, 1.0) * half;
      const double bottom = mid - std::clamp(static_cast<double>(lo), -1.0, 1.0) * half;
      painter.drawLine(QPointF(x + 0.5, top), QPointF(x + 0.5, std::max(bottom, top + 1.0)));
    }
    // Beats: thin ticks top and bottom; downbeats: a full-height line.
    const std::vector<double>& beats = music_->analysis->tempo.beat_times_s;
    const double first_t = XToTime(header);
    const double last_t = XToTime(width());
    auto begin = std::lower_bound(beats.begin(), beats.end(), first_t);
    auto end = std::upper_bound(beats.begin(), beats.end(), last_t);
    // Ticks closer than 3 px merge into a grey band: skip them when zoomed far out.
    const double beat_px = beats.size() > 1 ? (TimeToX(beats.back()) - TimeToX(beats.front())) /
                                                  static_cast<double>(beats.size() - 1)
                                            : 100.0;
    if (beat_px >= 3.0) {
      painter.setPen(QPen(kBeatColor, 1.0));
      for (auto it = begin; it != end; ++it) {
        const double x = std::round(TimeToX(*it)) + 0.5;
        painter.drawLine(QPointF(x, lane_top), QPointF(x, lane_top + 9));
        painter.drawLine(QPointF(x, lane_top + lane_height - 9),
                         QPointF(x, lane_top + lane_height));
      }
    }
    painter.setPen(QPen(kDownbeatColor, 1.5));
    for (const int index : downbeats_) {
      if (index < 0 || index >= static_cast<int>(beats.size())) continue;
      const double t = beats[static_cast<size_t>(index)];
      if (t < first_t || t > last_t) continue;
      const double x = std::round(TimeToX(t)) + 0.5;
      painter.drawLine(QPointF(x, lane_top), QPointF(x, lane_top + lane_height));
    }
  }
  // Header column, as the timeline's.
  painter.fillRect(QRectF(0, 0, header, height()), pal.color(QPalette::Window));
  painter.setPen(pal.color(QPalette::Mid));
  painter.drawLine(QPointF(header - 0.5, 0), QPointF(header - 0.5, height()));
  painter.drawLine(QPointF(0, 0.5), QPointF(width(), 0.5));
  if (music_) {
    const QRectF label(8, lane_top, header - 14, lane_height);
    painter.setPen(pal.color(QPalette::WindowText));
    const QString name = QString::fromStdString(music_->path).section(QLatin1Char('/'), -1);
    painter.drawText(
        label.adjusted(0, 3, 0, 0), Qt::AlignLeft | Qt::AlignTop,
        painter.fontMetrics().elidedText(name, Qt::ElideMiddle, static_cast<int>(label.width())));
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    painter.setFont(small);
    painter.setPen(pal.color(QPalette::PlaceholderText));
    painter.drawText(label.adjusted(0, 0, 0, -4), Qt::AlignLeft | Qt::AlignBottom,
                     tr("%1 BPM").arg(FormatFixed(music_->analysis->tempo.bpm, 1)));
  }
  const double x = timeline_->FrameToX(playhead_frame_);
  if (x >= header - 1 && x <= width()) {
    painter.setPen(QPen(kPlayheadColor, 1.5));
    painter.drawLine(QPointF(x, 0), QPointF(x, height()));
  }
}

void MusicTrack::ScrubTo(double x) {
  const double frame = std::floor(timeline_->XToFrame(std::max(x, HeaderWidth())));
  if (!std::isfinite(frame)) return;
  emit frameScrubbed(std::max(0, static_cast<int>(frame)));
}

void MusicTrack::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    scrubbing_ = true;
    ScrubTo(event->position().x());
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void MusicTrack::mouseMoveEvent(QMouseEvent* event) {
  if (scrubbing_) ScrubTo(event->position().x());
}

void MusicTrack::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) scrubbing_ = false;
}

void MusicTrack::wheelEvent(QWheelEvent* event) {
  const QPoint angle = event->angleDelta();
  const int steps_eighths = angle.y() != 0 ? angle.y() : angle.x();
  if (steps_eighths == 0) return;
  const double notches = steps_eighths / 120.0;
  if (event->modifiers() & Qt::ControlModifier) {
    timeline_->ScrollByPixels(-notches * 80.0);
  } else {
    timeline_->ZoomAround(event->position().x(), std::pow(1.25, notches));
  }
  event->accept();
}

void MusicTrack::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange) update();
  QWidget::changeEvent(event);
}

void MusicTrack::contextMenuEvent(QContextMenuEvent* event) {
  const int beat = BeatAt(event->pos().x(), 12.0);
  if (beat < 0 || !music_) return;
  const double t = music_->analysis->tempo.beat_times_s[static_cast<size_t>(beat)];
  QMenu menu(this);
  QAction* set =
      menu.addAction(tr("Make Beat %1 (%2 s) the Downbeat").arg(beat).arg(FormatFixed(t, 3)));
  if (menu.exec(event->globalPos()) == set) emit downbeatPicked(t);
}

}  // namespace choros::ui
