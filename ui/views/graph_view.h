// GraphView: the motion graph as a node editor (right dock). Patterns are nodes on a circle in
// take order (deterministic), directed edges carry arrowheads, self-loops sit outside the circle,
// edge colour encodes the cost W(u, v) (legend in the corner), automatic / relaxed / user edges
// differ in dash style. During playback the current node is lit, traversed transitions are bold
// and the next few are dotted.
//
// Navigation (node-editor conventions): wheel zoom around the cursor, MMB drag pan, Home frames
// everything, F frames the selected node and its neighbours. LMB on a node emits nodeClicked; the
// owner answers with SetSelectedPattern so the selection lives in the document.
#pragma once

#include <QGraphicsView>
#include <QRect>
#include <QString>
#include <vector>

#include "ui/data/view_data.h"

namespace choros::ui {

class GraphNodeItem;
class GraphEdgeItem;

// The corner legend, laid out from its texts in the current language and font (viewport
// coordinates): the panel, the cost gradient bar, and every text with the rect it is drawn in. The
// edge and node samples sit in two columns, or in one when two would not fit the viewport.
struct GraphLegendLayout {
  struct Text {
    QString text;
    QRect rect;
  };
  QRect panel;
  QRect cost_bar;
  std::vector<Text> texts;  // "cost W", the cost range, then the edge and node samples
  int line_height = 0;
};

class GraphView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit GraphView(QWidget* parent = nullptr);
  ~GraphView() override;

  void SetGraph(GraphViewData graph);
  [[nodiscard]] const GraphViewData& graph() const { return graph_; }
  // The snake walk (pattern ids in order) and the entry being played (-1 = not playing).
  void SetWalk(std::vector<int> walk);
  void SetCurrentWalkIndex(int index);
  [[nodiscard]] int current_walk_index() const { return current_walk_index_; }
  void SetSelectedPattern(int pattern_id);  // -1 = none
  [[nodiscard]] int selected_pattern() const { return selected_pattern_; }

  [[nodiscard]] int NodeItemCount() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] int EdgeItemCount() const { return static_cast<int>(edges_.size()); }
  // Scene position of a node's centre (a null point for an unknown id).
  [[nodiscard]] QPointF NodeCenter(int pattern_id) const;
  // The hover text of a node: id, take, length, in/out degree, M and F.
  [[nodiscard]] QString NodeToolTip(int pattern_id) const;
  // Edges drawn bold (traversed) / dotted (upcoming) for the current walk index.
  [[nodiscard]] int TraversedEdgeCount() const;
  [[nodiscard]] int UpcomingEdgeCount() const;
  // The legend as drawForeground paints it: sized so that its widest text fits.
  [[nodiscard]] GraphLegendLayout LegendLayout() const;

  [[nodiscard]] QSize sizeHint() const override { return {420, 420}; }

 public slots:
  void frameAll();
  void frameSelected();

 signals:
  void nodeClicked(int pattern_id);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool event(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void drawBackground(QPainter* painter, const QRectF& rect) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;
  bool viewportEvent(QEvent* event) override;
  void scrollContentsBy(int dx, int dy) override;
  void changeEvent(QEvent* event) override;  // repaints the legend for a new language or locale

 private:
  void Retranslate();  // the tool tip (the legend calls tr() when painted)
  void RebuildScene();
  void IndexWalk();
  void UpdatePlaybackStyles();
  [[nodiscard]] GraphNodeItem* NodeItem(int pattern_id) const;
  void FrameRect(const QRectF& scene_rect);

  GraphViewData graph_;
  std::vector<int> walk_;
  int current_walk_index_ = -1;
  int selected_pattern_ = -1;
  double min_cost_ = 0.0;
  double max_cost_ = 1.0;
  std::vector<GraphNodeItem*> nodes_;  // owned by the scene, parallel to graph_.nodes
  std::vector<GraphEdgeItem*> edges_;  // owned by the scene, one per drawn edge
  // The walk indexed once per walk or graph (IndexWalk): the edge item each transition j ->
  // j + 1 takes (-1 = not drawn), the first transition through each edge item, and M / F over
  // the whole walk per pattern id.
  std::vector<int> walk_edges_;
  std::vector<int> first_traversal_;
  std::vector<WalkCounts> walk_totals_;
  bool panning_ = false;
  QPoint pan_last_;
  bool framed_all_ = true;  // keep everything framed across resizes until the user navigates
};

}  // namespace choros::ui
