#include "ui/views/graph_view.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

#include "tests/ui/views_test_util.h"

namespace choros::ui {
namespace {

// Nine patterns over two takes (0-4, 5-8): each take's own successor chain, a few cross edges, a
// self-loop, one relaxed and one user-added edge.
GraphViewData MakeGraph() {
  GraphViewData graph;
  graph.max_degree = 10;
  for (int i = 0; i < 9; ++i) graph.nodes.push_back({i, i < 5 ? 0 : 1, 60 + i});
  const auto add = [&](int from, int to, double cost, GraphEdgeOrigin origin) {
    graph.edges.push_back({from, to, cost, origin});
  };
  for (int i = 0; i < 4; ++i) add(i, i + 1, 10.0 + i, GraphEdgeOrigin::kAutomatic);
  for (int i = 5; i < 8; ++i) add(i, i + 1, 12.0 + i, GraphEdgeOrigin::kAutomatic);
  add(4, 0, 30.0, GraphEdgeOrigin::kAutomatic);
  add(8, 5, 28.0, GraphEdgeOrigin::kAutomatic);
  add(3, 3, 8.0, GraphEdgeOrigin::kAutomatic);   // self-loop
  add(1, 0, 22.0, GraphEdgeOrigin::kAutomatic);  // opposite of 0->1
  add(2, 6, 35.0, GraphEdgeOrigin::kAutomatic);
  add(4, 5, 44.0, GraphEdgeOrigin::kRelaxed);
  add(8, 0, 40.0, GraphEdgeOrigin::kUser);
  return graph;
}

class GraphViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ApplyDarkTheme(&view_);
    view_.resize(520, 520);
    view_.SetGraph(MakeGraph());
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
  }
  GraphView view_;
};

TEST_F(GraphViewTest, HasOneItemPerNodeAndEdge) {
  EXPECT_EQ(view_.NodeItemCount(), 9);
  EXPECT_EQ(view_.EdgeItemCount(), 14);
  // Edges to unknown patterns are dropped rather than drawn to nowhere.
  GraphViewData graph = MakeGraph();
  graph.edges.push_back({2, 42, 1.0, GraphEdgeOrigin::kAutomatic});
  view_.SetGraph(graph);
  EXPECT_EQ(view_.EdgeItemCount(), 14);
}

TEST_F(GraphViewTest, LayoutIsDeterministicAndSpreadsTheNodes) {
  const QPointF p0 = view_.NodeCenter(0);
  view_.SetGraph(MakeGraph());
  EXPECT_EQ(view_.NodeCenter(0), p0);
  for (int a = 0; a < 9; ++a) {
    for (int b = a + 1; b < 9; ++b) {
      const QPointF d = view_.NodeCenter(a) - view_.NodeCenter(b);
      EXPECT_GT(std::hypot(d.x(), d.y()), 40.0) << a << " " << b;  // two radii apart
    }
  }
}

TEST_F(GraphViewTest, ClickOnNodeEmitsItsId) {
  QSignalSpy clicked(&view_, &GraphView::nodeClicked);
  const QPoint pos = view_.mapFromScene(view_.NodeCenter(6));
  QTest::mouseClick(view_.viewport(), Qt::LeftButton, {}, pos);
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 6);
  // Empty space emits nothing.
  QTest::mouseClick(view_.viewport(), Qt::LeftButton, {}, view_.mapFromScene(QPointF(0, 0)));
  EXPECT_EQ(clicked.count(), 1);
}

TEST_F(GraphViewTest, HoverTextShowsDegreesAndWalkCounts) {
  // Walk 0 1 2 6 7 8 0 1 0: 0 is entered 3 times (the start counts); 8->0, 0->1 and 1->0 each
  // leave towards an already-visited node, so F(8) = F(0) = F(1) = 1.
  view_.SetWalk({0, 1, 2, 6, 7, 8, 0, 1, 0});
  const QString text = view_.NodeToolTip(0);
  EXPECT_TRUE(text.contains("M = 3 traversals, F = 1 revisits")) << text.toStdString();
  EXPECT_TRUE(text.contains("in-degree 3, out-degree 1")) << text.toStdString();
  EXPECT_TRUE(view_.NodeToolTip(1).contains("M = 2 traversals, F = 1 revisits"));
  EXPECT_TRUE(view_.NodeToolTip(8).contains("M = 1 traversals, F = 1 revisits"));
  EXPECT_TRUE(view_.NodeToolTip(3).contains("M = 0 traversals, F = 0 revisits"));
}

TEST_F(GraphViewTest, PlaybackMarksTraversedAndUpcomingEdges) {
  view_.SetWalk({0, 1, 2, 6, 7, 8, 0, 1, 0});
  EXPECT_EQ(view_.TraversedEdgeCount(), 0);
  EXPECT_EQ(view_.UpcomingEdgeCount(), 0);
  view_.SetCurrentWalkIndex(3);  // at node 6; 0->1, 1->2, 2->6 done; 6->7, 7->8, 8->0 next
  EXPECT_EQ(view_.TraversedEdgeCount(), 3);
  EXPECT_EQ(view_.UpcomingEdgeCount(), 3);
  EXPECT_TRUE(view_.NodeToolTip(6).contains("M = 1, F = 0 at the playhead"));
  view_.SetSelectedPattern(2);
  SaveScreenshot(&view_, "graph_view_playback");
  view_.SetCurrentWalkIndex(-1);
  EXPECT_EQ(view_.TraversedEdgeCount(), 0);
}

TEST_F(GraphViewTest, WheelZoomsAndHomeFramesAll) {
  const double framed = view_.transform().m11();
  const QPoint center = view_.viewport()->rect().center();
  QWheelEvent wheel(center, view_.viewport()->mapToGlobal(center), QPoint(), QPoint(0, 240),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view_.viewport(), &wheel);
  EXPECT_NEAR(view_.transform().m11(), framed * 1.44, 1e-6);
  QTest::keyClick(&view_, Qt::Key_Home);
  EXPECT_NEAR(view_.transform().m11(), framed, 1e-9);
  view_.SetSelectedPattern(3);
  QTest::keyClick(&view_, Qt::Key_F);
  EXPECT_GT(view_.transform().m11(), framed);
  SaveScreenshot(&view_, "graph_view_framed_selected");
}

// Framed (on a new graph, Home, a resize) the graph sits beside or above the legend, never under
// it, also in a narrow dock where the legend stacks its samples in one tall column.
TEST(GraphViewLegend, FramedGraphLeavesTheLegendFree) {
  GraphViewData ring;
  ring.max_degree = 4;
  for (int i = 0; i < 16; ++i) ring.nodes.push_back({i, 0, 48});
  for (int i = 0; i < 16; ++i) {
    ring.edges.push_back({i, (i + 1) % 16, 10.0 + i, GraphEdgeOrigin::kAutomatic});
    ring.edges.push_back({i, i, 5.0, GraphEdgeOrigin::kAutomatic});
  }
  for (const GraphViewData& graph : {MakeGraph(), ring}) {
    for (const QSize size : {QSize(240, 330), QSize(300, 260), QSize(590, 300), QSize(420, 420)}) {
      SCOPED_TRACE(testing::Message()
                   << graph.nodes.size() << " nodes in " << size.width() << "x" << size.height());
      GraphView view;
      ApplyDarkTheme(&view);
      view.resize(size);
      view.SetGraph(graph);
      view.show();
      ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
      QApplication::processEvents();
      const QRect legend = view.LegendLayout().panel;
      ASSERT_TRUE(view.viewport()->rect().contains(legend));
      const double radius_px = 20.0 * view.transform().m11();
      EXPECT_GT(radius_px, 4.0);  // still a readable graph
      for (const GraphNodeInfo& node : graph.nodes) {
        const QPointF center = view.mapFromScene(view.NodeCenter(node.pattern_id));
        const QRectF disc(center - QPointF(radius_px, radius_px),
                          QSizeF(2 * radius_px, 2 * radius_px));
        EXPECT_FALSE(disc.intersects(QRectF(legend))) << "node " << node.pattern_id;
        EXPECT_TRUE(QRectF(view.viewport()->rect()).contains(disc)) << "node " << node.pattern_id;
      }
      if (size == QSize(240, 330)) SaveScreenshot(&view, "graph_view_narrow_legend");
    }
  }
}

}  // namespace
}  // namespace choros::ui
