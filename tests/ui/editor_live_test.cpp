// The editor end to end: the sample fills the timeline and the graph; changing D or the seed
// re-runs the pipeline and updates graph and dance; clicking a graph node selects its clip.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/graph_view.h"
#include "ui/views/timeline_view.h"

namespace choros::ui {
namespace {

int SourceClips(const TimelineView& timeline) {
  int clips = 0;
  for (const TimelineView::ClipHit& hit : timeline.ClipRects()) clips += hit.track == 0;
  return clips;
}

TEST(EditorLive, SampleFillsTimelineAndGraphWithOnePerPattern) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  const int periods = static_cast<int>(window.document()->result()->boundaries[0].size()) - 1;
  EXPECT_EQ(periods, 16);  // the sample's default: 16 periods
  auto* timeline = window.findChild<TimelineView*>();
  auto* graph = window.findChild<GraphView*>();
  ASSERT_NE(timeline, nullptr);
  ASSERT_NE(graph, nullptr);
  EXPECT_EQ(SourceClips(*timeline), periods);
  EXPECT_EQ(graph->NodeItemCount(), periods);
}

TEST(EditorLive, ChangingDegreeOrSeedUpdatesGraphAndDance) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  const auto before = window.document()->result();
  const size_t edges_before = before->dance->graph.edges.size();

  PipelineSettings settings = window.document()->settings();
  settings.synthesis.graph.max_degree = 2;
  window.document()->SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(test::WaitUntil([&] { return window.document()->result() != before; }, 60000));
  ASSERT_TRUE(test::WaitForDance(window));
  const auto after_degree = window.document()->result();
  for (int u = 0; u < after_degree->dance->graph.node_count; ++u) {
    EXPECT_LE(static_cast<int>(after_degree->dance->graph.out[u].size()), 2 + 1);  // cap (+relaxed)
  }
  EXPECT_NE(after_degree->dance->graph.edges.size(), edges_before);

  settings.synthesis.walk.seed = 12345;
  window.document()->SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(test::WaitUntil([&] { return window.document()->result() != after_degree; }, 60000));
  ASSERT_TRUE(test::WaitForDance(window));
  const auto after_seed = window.document()->result();
  EXPECT_NE(after_seed->dance->walk.patterns, after_degree->dance->walk.patterns);
}

TEST(EditorLive, ClickingAGraphNodeSelectsItsClip) {
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  ASSERT_TRUE(test::WaitForDance(window));
  auto* timeline = window.findChild<TimelineView*>();
  auto* graph = window.findChild<GraphView*>();
  ASSERT_NE(timeline, nullptr);
  ASSERT_NE(graph, nullptr);
  QApplication::processEvents();
  const QPoint at = graph->mapFromScene(graph->NodeCenter(5));
  QMouseEvent press(QEvent::MouseButtonPress, at, graph->viewport()->mapToGlobal(at),
                    Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(graph->viewport(), &press);
  QMouseEvent release(QEvent::MouseButtonRelease, at, graph->viewport()->mapToGlobal(at),
                      Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(graph->viewport(), &release);
  QApplication::processEvents();
  EXPECT_EQ(window.document()->selected_pattern(), 5);
  EXPECT_EQ(timeline->selected_pattern(), 5);
}

}  // namespace
}  // namespace choros::ui
