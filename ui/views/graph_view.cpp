#include "ui/views/graph_view.h"

#include <QEvent>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QStyleOptionGraphicsItem>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <numbers>
#include <utility>

#include "ui/data/pattern_palette.h"
#include "ui/util/number_format.h"

namespace choros::ui {
namespace {

constexpr double kNodeRadius = 20.0;
constexpr int kUpcomingTransitions = 3;
const QColor kCurrentColor(255, 112, 67);  // the timeline's playhead colour

enum class EdgeState { kNormal, kFaded, kTraversed, kUpcoming };

QPointF Rotate(QPointF v, double radians) {
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

QPointF Normalized(QPointF v) {
  const double length = std::hypot(v.x(), v.y());
  return length > 0 ? v / length : QPointF(1, 0);
}

}  // namespace

class GraphNodeItem : public QGraphicsItem {
 public:
  GraphNodeItem(const GraphNodeInfo& info) : info_(info) {
    setAcceptHoverEvents(true);
    setZValue(2);
  }
  [[nodiscard]] int pattern_id() const { return info_.pattern_id; }
  // Each repaints the node only when its look changes: during playback only the nodes that stop
  // or start being current are redrawn, not the whole graph.
  void setSelectedNode(bool selected) {
    if (selected_ == selected) return;
    selected_ = selected;
    update();
  }
  void setCurrent(bool current) {
    if (current_ == current) return;
    current_ = current;
    update();
  }

  QRectF boundingRect() const override {
    const double r = kNodeRadius + 8;  // the glow of the current node, and its antialiasing
    return {-r, -r, 2 * r, 2 * r};
  }
  QPainterPath shape() const override {
    QPainterPath path;
    path.addEllipse(QPointF(0, 0), kNodeRadius, kNodeRadius);
    return path;
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    painter->setRenderHint(QPainter::Antialiasing);
    QColor fill = info_.excluded ? QColor(90, 90, 94) : PatternColor(info_.pattern_id);
    if (current_) {
      painter->setPen(Qt::NoPen);
      painter->setBrush(
          QColor(kCurrentColor.red(), kCurrentColor.green(), kCurrentColor.blue(), 90));
      painter->drawEllipse(QPointF(0, 0), kNodeRadius + 6, kNodeRadius + 6);
      fill = fill.lighter(135);
    }
    QPen outline(fill.darker(170), 1.5);
    if (current_) outline = QPen(kCurrentColor, 3);
    if (selected_) outline = QPen(QColor(255, 255, 255), 2.5);
    painter->setPen(outline);
    painter->setBrush(fill);
    painter->drawEllipse(QPointF(0, 0), kNodeRadius, kNodeRadius);
    QFont font = painter->font();
    font.setBold(true);
    painter->setFont(font);
    painter->setPen(QColor(250, 250, 250));
    painter->drawText(QRectF(-kNodeRadius, -kNodeRadius, 2 * kNodeRadius, 2 * kNodeRadius),
                      Qt::AlignCenter, QStringLiteral("P%1").arg(info_.pattern_id));
    if (info_.excluded) {
      painter->setPen(QPen(QColor(230, 80, 80), 2));
      painter->drawLine(QPointF(-12, -12), QPointF(12, 12));
    }
  }

 private:
  GraphNodeInfo info_;
  bool selected_ = false;
  bool current_ = false;
};

class GraphEdgeItem : public QGraphicsItem {
 public:
  GraphEdgeItem(const GraphEdgeInfo& info, QColor color) : info_(info), color_(color) {
    setZValue(1);
  }
  [[nodiscard]] const GraphEdgeInfo& info() const { return info_; }
  [[nodiscard]] EdgeState state() const { return state_; }
  void setState(EdgeState state) {
    if (state_ == state) return;
    state_ = state;
    setZValue(state == EdgeState::kTraversed || state == EdgeState::kUpcoming ? 1.5 : 1.0);
    update();
  }
  // `center` of the whole layout: self-loops point away from it.
  void setGeometry(QPointF from, QPointF to, QPointF center) {
    prepareGeometryChange();
    path_ = QPainterPath();
    QPointF tip_direction;
    if (info_.from_pattern == info_.to_pattern) {
      const QPointF out = Normalized(from - center);
      const QPointF start = from + Rotate(out, -0.45) * kNodeRadius;
      end_ = from + Rotate(out, 0.45) * kNodeRadius;
      const QPointF c1 = from + Rotate(out, -0.55) * kNodeRadius * 3.2;
      const QPointF c2 = from + Rotate(out, 0.55) * kNodeRadius * 3.2;
      path_.moveTo(start);
      path_.cubicTo(c1, c2, end_);
      tip_direction = Normalized(end_ - c2);
    } else {
      // Bend to the right of the direction so u->v and v->u stay apart.
      const QPointF delta = to - from;
      const QPointF normal = Normalized(QPointF(-delta.y(), delta.x()));
      const double length = std::hypot(delta.x(), delta.y());
      const QPointF control = (from + to) / 2 + normal * (0.12 * length);
      const QPointF start = from + Normalized(control - from) * kNodeRadius;
      end_ = to + Normalized(control - to) * (kNodeRadius + 1);
      path_.moveTo(start);
      path_.quadTo(control, end_);
      tip_direction = Normalized(end_ - control);
    }
    const QPointF side(-tip_direction.y(), tip_direction.x());
    const double head_length = 10.0;
    arrow_ = QPolygonF({end_, end_ - tip_direction * head_length + side * head_length * 0.45,
                        end_ - tip_direction * head_length - side * head_length * 0.45});
  }

  QRectF boundingRect() const override {
    return path_.boundingRect().united(arrow_.boundingRect()).adjusted(-6, -6, 6, 6);
  }
  QPainterPath shape() const override {
    QPainterPathStroker stroker;
    stroker.setWidth(6);
    return stroker.createStroke(path_);
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    painter->setRenderHint(QPainter::Antialiasing);
    QColor color = color_;
    double width = 1.6;
    Qt::PenStyle style = Qt::SolidLine;
    if (info_.origin == GraphEdgeOrigin::kUser) style = Qt::DashLine;
    if (info_.origin == GraphEdgeOrigin::kRelaxed) style = Qt::DashDotLine;
    switch (state_) {
      case EdgeState::kNormal:
        break;
      case EdgeState::kFaded:
        color.setAlpha(70);
        break;
      case EdgeState::kTraversed:
        width = 3.6;
        break;
      case EdgeState::kUpcoming:
        color = QColor(245, 245, 245);
        width = 2.6;
        style = Qt::DotLine;
        break;
    }
    QPen pen(color, width, style, Qt::RoundCap);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path_);
    painter->setPen(Qt::NoPen);
    painter->setBrush(color);
    painter->drawPolygon(arrow_);
    if (info_.origin == GraphEdgeOrigin::kUser) {
      // A small diamond at the middle marks hand-added edges even when they are dotted.
      const QPointF mid = path_.pointAtPercent(0.5);
      painter->setBrush(QColor(200, 120, 255));
      painter->drawPolygon(QPolygonF(
          {mid + QPointF(0, -5), mid + QPointF(5, 0), mid + QPointF(0, 5), mid + QPointF(-5, 0)}));
    }
  }

 private:
  GraphEdgeInfo info_;
  QColor color_;
  EdgeState state_ = EdgeState::kNormal;
  QPainterPath path_;
  QPolygonF arrow_;
  QPointF end_;
};

GraphView::GraphView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setRenderHint(QPainter::Antialiasing);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Only the items that change are repainted (a played frame changes at most a few nodes and
  // edges); the legend is drawn over whatever region is exposed, and panning repaints everything
  // (scrollContentsBy) so the legend never scrolls with the scene.
  setViewportUpdateMode(QGraphicsView::MinimalViewportUpdate);
  setDragMode(QGraphicsView::NoDrag);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  Retranslate();
}

void GraphView::Retranslate() {
  setToolTip(
      tr("Motion graph: click a node to select its pattern.\n"
         "Wheel: zoom, MMB drag: pan, Home: frame all, F: frame selected"));
}

GraphView::~GraphView() = default;

void GraphView::SetGraph(GraphViewData graph) {
  graph_ = std::move(graph);
  RebuildScene();
}

void GraphView::SetWalk(std::vector<int> walk) {
  walk_ = std::move(walk);
  current_walk_index_ = std::min(current_walk_index_, static_cast<int>(walk_.size()) - 1);
  IndexWalk();
  UpdatePlaybackStyles();
}

void GraphView::IndexWalk() {
  walk_edges_.assign(walk_.size() > 0 ? walk_.size() - 1 : 0, -1);
  first_traversal_.assign(edges_.size(), -1);
  std::map<std::pair<int, int>, int> edge_of;
  for (size_t e = 0; e < edges_.size(); ++e) {
    edge_of.emplace(std::pair(edges_[e]->info().from_pattern, edges_[e]->info().to_pattern),
                    static_cast<int>(e));
  }
  for (size_t j = 0; j < walk_edges_.size(); ++j) {
    const auto it = edge_of.find(std::pair(walk_[j], walk_[j + 1]));
    if (it == edge_of.end()) continue;
    walk_edges_[j] = it->second;
    int& first = first_traversal_[static_cast<size_t>(it->second)];
    if (first < 0) first = static_cast<int>(j);
  }
  int max_id = -1;
  for (const GraphNodeInfo& info : graph_.nodes) max_id = std::max(max_id, info.pattern_id);
  walk_totals_ = CountWalk(walk_, max_id + 1, static_cast<int>(walk_.size()) - 1);
}

void GraphView::SetCurrentWalkIndex(int index) {
  const int clamped = std::clamp(index, -1, static_cast<int>(walk_.size()) - 1);
  if (clamped == current_walk_index_) return;
  current_walk_index_ = clamped;
  UpdatePlaybackStyles();
}

void GraphView::SetSelectedPattern(int pattern_id) {
  if (pattern_id == selected_pattern_) return;
  selected_pattern_ = pattern_id;
  for (GraphNodeItem* node : nodes_) node->setSelectedNode(node->pattern_id() == pattern_id);
}

GraphNodeItem* GraphView::NodeItem(int pattern_id) const {
  for (GraphNodeItem* node : nodes_) {
    if (node->pattern_id() == pattern_id) return node;
  }
  return nullptr;
}

QPointF GraphView::NodeCenter(int pattern_id) const {
  const GraphNodeItem* node = NodeItem(pattern_id);
  return node != nullptr ? node->pos() : QPointF();
}

void GraphView::RebuildScene() {
  scene()->clear();
  nodes_.clear();
  edges_.clear();
  const int n = static_cast<int>(graph_.nodes.size());
  // Circle in take order with a one-slot gap between takes, so each take reads as an arc.
  int take_changes = 0;
  for (int i = 1; i < n; ++i) {
    if (graph_.nodes[static_cast<size_t>(i)].take_index !=
        graph_.nodes[static_cast<size_t>(i - 1)].take_index) {
      ++take_changes;
    }
  }
  const bool several_takes = take_changes > 0;
  const int slot_count = n + (several_takes ? take_changes + 1 : 0);
  const double radius = std::max(110.0, slot_count * (2.6 * kNodeRadius) / (2 * std::numbers::pi));
  int slot = 0;
  for (int i = 0; i < n; ++i) {
    const GraphNodeInfo& info = graph_.nodes[static_cast<size_t>(i)];
    if (i > 0 && info.take_index != graph_.nodes[static_cast<size_t>(i - 1)].take_index) ++slot;
    const double angle =
        -std::numbers::pi / 2 + 2 * std::numbers::pi * slot / std::max(slot_count, 1);
    auto* item = new GraphNodeItem(info);
    item->setPos(radius * std::cos(angle), radius * std::sin(angle));
    item->setSelectedNode(info.pattern_id == selected_pattern_);
    scene()->addItem(item);
    nodes_.push_back(item);
    ++slot;
  }
  min_cost_ = 0.0;
  max_cost_ = 0.0;
  if (!graph_.edges.empty()) {
    const auto [lo, hi] = std::minmax_element(
        graph_.edges.begin(), graph_.edges.end(),
        [](const GraphEdgeInfo& a, const GraphEdgeInfo& b) { return a.cost < b.cost; });
    min_cost_ = lo->cost;
    max_cost_ = hi->cost;
  }
  for (const GraphEdgeInfo& info : graph_.edges) {
    const GraphNodeItem* from = NodeItem(info.from_pattern);
    const GraphNodeItem* to = NodeItem(info.to_pattern);
    if (from == nullptr || to == nullptr) continue;
    auto* item = new GraphEdgeItem(info, CostColor(info.cost, min_cost_, max_cost_));
    item->setGeometry(from->pos(), to->pos(), QPointF(0, 0));
    scene()->addItem(item);
    edges_.push_back(item);
  }
  // A generous scene rect so MMB panning can move past the graph.
  const QRectF bounds = scene()->itemsBoundingRect();
  const double margin = std::max(bounds.width(), bounds.height()) * 2 + 400;
  scene()->setSceneRect(bounds.adjusted(-margin, -margin, margin, margin));
  IndexWalk();
  UpdatePlaybackStyles();
  frameAll();
  viewport()->update();
}

void GraphView::UpdatePlaybackStyles() {
  // O(edges) per change of the walk index, via the walk indexed by IndexWalk(); items whose look
  // stays the same are not touched, so they are not repainted.
  const bool playing = current_walk_index_ >= 0 && !walk_.empty();
  const int current = playing ? walk_[static_cast<size_t>(current_walk_index_)] : -1;
  for (GraphNodeItem* node : nodes_) node->setCurrent(node->pattern_id() == current);
  std::vector<EdgeState> states(edges_.size(), playing ? EdgeState::kFaded : EdgeState::kNormal);
  if (playing) {
    for (size_t e = 0; e < edges_.size(); ++e) {
      const int first = first_traversal_[e];
      if (first >= 0 && first < current_walk_index_) states[e] = EdgeState::kTraversed;
    }
    const int end =
        std::min(current_walk_index_ + kUpcomingTransitions, static_cast<int>(walk_edges_.size()));
    for (int j = current_walk_index_; j < end; ++j) {
      const int e = walk_edges_[static_cast<size_t>(j)];
      if (e >= 0) states[static_cast<size_t>(e)] = EdgeState::kUpcoming;
    }
  }
  for (size_t e = 0; e < edges_.size(); ++e) edges_[e]->setState(states[e]);
}

int GraphView::TraversedEdgeCount() const {
  return static_cast<int>(std::count_if(edges_.begin(), edges_.end(), [](const GraphEdgeItem* e) {
    return e->state() == EdgeState::kTraversed;
  }));
}

int GraphView::UpcomingEdgeCount() const {
  return static_cast<int>(std::count_if(edges_.begin(), edges_.end(), [](const GraphEdgeItem* e) {
    return e->state() == EdgeState::kUpcoming;
  }));
}

QString GraphView::NodeToolTip(int pattern_id) const {
  const GraphNodeItem* node = NodeItem(pattern_id);
  if (node == nullptr) return QString();
  const GraphNodeInfo& info = graph_.nodes[static_cast<size_t>(
      std::find(nodes_.begin(), nodes_.end(), node) - nodes_.begin())];
  int in_degree = 0;
  int out_degree = 0;
  for (const GraphEdgeInfo& edge : graph_.edges) {
    if (edge.to_pattern == info.pattern_id) ++in_degree;
    if (edge.from_pattern == info.pattern_id) ++out_degree;
  }
  const WalkCounts total = info.pattern_id < static_cast<int>(walk_totals_.size())
                               ? walk_totals_[static_cast<size_t>(info.pattern_id)]
                               : WalkCounts{};
  QString text = tr("<b>Pattern P%1</b> &nbsp; take %2, %3 frames<br>"
                    "in-degree %4, out-degree %5 (cap D = %6)<br>"
                    "M = %7 traversals, F = %8 revisits (whole walk)")
                     .arg(info.pattern_id)
                     .arg(info.take_index + 1)
                     .arg(info.length_frames)
                     .arg(in_degree)
                     .arg(out_degree)
                     .arg(graph_.max_degree)
                     .arg(total.traversals)
                     .arg(total.revisits);
  if (current_walk_index_ >= 0) {
    const std::vector<WalkCounts> so_far =
        CountWalk(walk_, static_cast<int>(walk_totals_.size()), current_walk_index_);
    const WalkCounts s = info.pattern_id < static_cast<int>(so_far.size())
                             ? so_far[static_cast<size_t>(info.pattern_id)]
                             : WalkCounts{};
    text += tr("<br>M = %1, F = %2 at the playhead").arg(s.traversals).arg(s.revisits);
  }
  if (info.excluded) text += tr("<br><i>excluded from the walk</i>");
  return text;
}

bool GraphView::viewportEvent(QEvent* event) {
  // Hover texts are written when one is about to show, not for every node on every change of the
  // walk index (a ten-minute take has hundreds of nodes).
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    for (QGraphicsItem* item : items(help->pos())) {
      if (auto* node = dynamic_cast<GraphNodeItem*>(item)) {
        node->setToolTip(NodeToolTip(node->pattern_id()));
        break;
      }
    }
  }
  return QGraphicsView::viewportEvent(event);
}

void GraphView::scrollContentsBy(int dx, int dy) {
  QGraphicsView::scrollContentsBy(dx, dy);
  viewport()->update();  // the legend stays put in the viewport
}

void GraphView::FrameRect(const QRectF& scene_rect) {
  if (scene_rect.isEmpty()) return;
  // The graph goes where the legend is not: above it or right of it, whichever shows it larger
  // (a narrow dock stacks the legend's samples in one tall column).
  const QRectF view = viewport()->rect();
  const QRect legend = LegendLayout().panel;
  constexpr double kGap = 4.0;
  const QRectF above(view.left(), view.top(), view.width(), legend.top() - kGap - view.top());
  const QRectF beside(legend.right() + kGap, view.top(), view.right() - legend.right() - kGap,
                      view.height());
  const auto fit_scale = [&](const QRectF& target) {
    if (target.width() <= 1.0 || target.height() <= 1.0) return 0.0;
    return std::min(target.width() / scene_rect.width(), target.height() / scene_rect.height());
  };
  const bool use_above = fit_scale(above) >= fit_scale(beside);
  QRectF target = use_above ? above : beside;
  double s = std::max(fit_scale(target), 0.0);
  if (s <= 0.0) {  // no room beside the legend either: cover it rather than show nothing
    target = view;
    s = fit_scale(view);
  }
  // Never magnify a small graph beyond 1.6x: nodes would look bloated.
  s = std::min(s, 1.6);
  if (s <= 0.0) return;
  resetTransform();
  scale(s, s);
  // centerOn puts a scene point at the viewport's centre: shift it so that the graph's centre
  // lands at the target's.
  centerOn(scene_rect.center() + (view.center() - target.center()) / s);
}

void GraphView::frameAll() {
  const QRectF bounds = scene()->itemsBoundingRect();
  FrameRect(bounds.adjusted(-20, -20, 20, 20));
  framed_all_ = true;
}

void GraphView::frameSelected() {
  const GraphNodeItem* node = NodeItem(selected_pattern_);
  if (node == nullptr) {
    frameAll();
    return;
  }
  QRectF rect = node->sceneBoundingRect();
  for (const GraphEdgeItem* edge : edges_) {
    if (edge->info().from_pattern == selected_pattern_ ||
        edge->info().to_pattern == selected_pattern_) {
      rect = rect.united(NodeItem(edge->info().from_pattern)->sceneBoundingRect());
      rect = rect.united(NodeItem(edge->info().to_pattern)->sceneBoundingRect());
    }
  }
  FrameRect(rect.adjusted(-30, -30, 30, 30));
  framed_all_ = false;
}

void GraphView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    panning_ = true;
    pan_last_ = event->position().toPoint();
    viewport()->setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  if (event->button() == Qt::LeftButton) {
    for (QGraphicsItem* item : items(event->position().toPoint())) {
      if (auto* node = dynamic_cast<GraphNodeItem*>(item)) {
        emit nodeClicked(node->pattern_id());
        event->accept();
        return;
      }
    }
  }
  QGraphicsView::mousePressEvent(event);
}

void GraphView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_) {
    const QPoint pos = event->position().toPoint();
    const QPoint delta = pos - pan_last_;
    pan_last_ = pos;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
    framed_all_ = false;
    event->accept();
    return;
  }
  QGraphicsView::mouseMoveEvent(event);
}

void GraphView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton && panning_) {
    panning_ = false;
    viewport()->unsetCursor();
    event->accept();
    return;
  }
  QGraphicsView::mouseReleaseEvent(event);
}

void GraphView::wheelEvent(QWheelEvent* event) {
  const int delta = event->angleDelta().y();
  if (delta == 0) return;
  const double factor = std::pow(1.2, delta / 120.0);
  const double zoom = transform().m11() * factor;
  if (zoom < 0.05 || zoom > 8.0) return;
  scale(factor, factor);
  framed_all_ = false;
  event->accept();
}

bool GraphView::event(QEvent* event) {
  // F and Home are the graph's own while it has focus (the window has F as Frame Selected too).
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->modifiers() == Qt::NoModifier &&
        (key->key() == Qt::Key_F || key->key() == Qt::Key_Home)) {
      event->accept();
      return true;
    }
  }
  return QGraphicsView::event(event);
}

void GraphView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Home) {
    frameAll();
  } else if (event->key() == Qt::Key_F) {
    frameSelected();
  } else {
    QGraphicsView::keyPressEvent(event);
    return;
  }
  event->accept();
}

void GraphView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (framed_all_) frameAll();
}

void GraphView::drawBackground(QPainter* painter, const QRectF& rect) {
  painter->fillRect(rect, palette().color(QPalette::Base));
  // A faint node-editor grid.
  const double step = 40.0;
  QPen pen(palette().color(QPalette::AlternateBase).lighter(115), 0);
  painter->setPen(pen);
  const double left = std::floor(rect.left() / step) * step;
  const double top = std::floor(rect.top() / step) * step;
  for (double x = left; x < rect.right(); x += step)
    painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
  for (double y = top; y < rect.bottom(); y += step)
    painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
}

GraphLegendLayout GraphView::LegendLayout() const {
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  const QFontMetrics metrics(small);
  const auto text_width = [&](const QString& text) { return metrics.horizontalAdvance(text) + 2; };
  GraphLegendLayout layout;
  const int line_height = metrics.height() + 2;
  layout.line_height = line_height;
  constexpr int kMargin = 8;       // viewport edge to panel
  constexpr int kPad = 8;          // panel edge to content
  constexpr int kSampleLine = 34;  // a sample's line (28 px) and its gap before the text
  constexpr int kColumnGap = 14;
  constexpr int kMinColumnOffset = 112;
  constexpr int kBarWidth = 110;
  constexpr int kMinBarWidth = 40;
  // Row 0: "cost W", the gradient, the cost range.
  const QString cost_label = tr("cost W");
  const QString range = QStringLiteral("%1 - %2").arg(FormatSignificant(min_cost_, 3),
                                                      FormatSignificant(max_cost_, 3));
  const int bar_offset = std::max(52, text_width(cost_label) + 6);
  const int row0_rest = bar_offset + 6 + text_width(range);  // all of row 0 but the bar
  // Then the samples, in drawForeground's order; the "current" node marker is the last.
  const QString samples[] = {tr("automatic"), tr("user-added"), tr("relaxed"),
                             tr("traversed"), tr("upcoming"),   tr("current")};
  int column_text[2] = {0, 0};
  int widest_text = 0;
  for (size_t i = 0; i < std::size(samples); ++i) {
    column_text[i % 2] = std::max(column_text[i % 2], text_width(samples[i]));
    widest_text = std::max(widest_text, text_width(samples[i]));
  }
  // Two columns when they fit the viewport, else one (longer Greek texts in a narrow dock).
  const int column1_offset = std::max(kMinColumnOffset, kSampleLine + column_text[0] + kColumnGap);
  const int two_columns_width =
      std::max(row0_rest + kBarWidth, column1_offset + kSampleLine + column_text[1]);
  const int available = viewport()->width() - 2 * kMargin - 2 * kPad;
  const bool two_columns = two_columns_width <= available;
  const int rows = 1 + (two_columns ? 3 : static_cast<int>(std::size(samples)));
  const int bar_width =
      two_columns ? kBarWidth : std::clamp(available - row0_rest, kMinBarWidth, kBarWidth);
  const int content_width =
      two_columns ? two_columns_width : std::max(row0_rest + bar_width, kSampleLine + widest_text);
  const int height = rows * line_height + 8;
  layout.panel =
      QRect(kMargin, viewport()->height() - height - kMargin, content_width + 2 * kPad, height);
  const int left = layout.panel.left() + kPad;
  const int top = layout.panel.top() + 4;
  layout.cost_bar = QRect(left + bar_offset, top + 4, bar_width, line_height - 8);
  layout.texts.push_back({cost_label, QRect(left, top, text_width(cost_label), line_height)});
  layout.texts.push_back(
      {range, QRect(layout.cost_bar.right() + 6, top, text_width(range), line_height)});
  for (size_t i = 0; i < std::size(samples); ++i) {
    const int column = two_columns ? static_cast<int>(i % 2) : 0;
    const int row = 1 + (two_columns ? static_cast<int>(i / 2) : static_cast<int>(i));
    const int x = left + (column == 1 ? column1_offset : 0) + kSampleLine;
    const int width = two_columns ? column_text[column] : widest_text;
    layout.texts.push_back({samples[i], QRect(x, top + row * line_height, width, line_height)});
  }
  return layout;
}

void GraphView::drawForeground(QPainter* painter, const QRectF&) {
  // The legend in viewport coordinates, bottom left.
  const GraphLegendLayout layout = LegendLayout();
  painter->save();
  painter->resetTransform();
  painter->setRenderHint(QPainter::Antialiasing);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter->setFont(small);
  QColor panel = palette().color(QPalette::Window);
  panel.setAlpha(215);
  painter->setPen(palette().color(QPalette::Mid));
  painter->setBrush(panel);
  painter->drawRoundedRect(layout.panel, 4, 4);
  QLinearGradient gradient(layout.cost_bar.topLeft(), layout.cost_bar.topRight());
  gradient.setColorAt(0, CostColor(0, 0, 1));
  gradient.setColorAt(1, CostColor(1, 0, 1));
  painter->fillRect(layout.cost_bar, gradient);
  // Each sample's line (or the current node's ring) sits left of its text.
  const QColor neutral(180, 180, 180);
  struct Sample {
    Qt::PenStyle style;
    QColor color;
    double width;
  };
  const Sample samples[] = {{Qt::SolidLine, neutral, 1.6},
                            {Qt::DashLine, neutral, 1.6},
                            {Qt::DashDotLine, neutral, 1.6},
                            {Qt::SolidLine, neutral, 3.6},
                            {Qt::DotLine, QColor(245, 245, 245), 2.6}};
  for (size_t i = 2; i < layout.texts.size(); ++i) {
    const QRect& text_rect = layout.texts[i].rect;
    const int x = text_rect.left() - 34;
    const int y = text_rect.center().y();
    if (i - 2 < std::size(samples)) {
      const Sample& sample = samples[i - 2];
      painter->setPen(QPen(sample.color, sample.width, sample.style));
      painter->drawLine(x, y, x + 28, y);
    } else {
      painter->setPen(QPen(kCurrentColor, 3));
      painter->setBrush(Qt::NoBrush);
      painter->drawEllipse(QPoint(x + 14, y), 5, 5);
    }
  }
  painter->setPen(palette().color(QPalette::WindowText));
  for (const GraphLegendLayout::Text& text : layout.texts) {
    painter->drawText(text.rect, Qt::AlignLeft | Qt::AlignVCenter, text.text);
  }
  painter->restore();
}

void GraphView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange) {
    viewport()->update();
  }
  QGraphicsView::changeEvent(event);
}

}  // namespace choros::ui
