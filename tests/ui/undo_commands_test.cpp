// Undo / redo of every edit: each command, undone then redone, restores the exact document state
// (compared as the canonical project text of the document); drags and quick typing merge into one
// step; the edits are reachable from the GUI (Edit menu, context menus, inspector) and listed in
// the History panel.
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QUndoView>
#include <functional>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/commands/edit_operations.h"
#include "ui/controllers/edit_controller.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"
#include "ui/main_window.h"
#include "ui/views/inspector.h"
#include "ui/views/timeline_view.h"

namespace choros::ui {
namespace {

// A document with two takes of 120 frames, segmented (by hand) into 30-frame patterns.
void SetUpDocument(Document& document) {
  document.ResetTakes(Take{QStringLiteral("/data/a.bvh"), test::MakeSwingClip(120)});
  document.AddTake(Take{QStringLiteral("/data/b.bvh"), test::MakeSwingClip(120)});
  auto result = std::make_shared<PipelineResult>();
  result->boundaries = {{0, 30, 60, 90, 120}, {0, 30, 60, 90, 120}};
  document.SetPipelineResult(result);
  document.undo_stack()->clear();
}

// Runs `edit`, which must push exactly one command that changes the state, then checks that undo
// restores the state before and redo the state after.
void ExpectUndoRedoExact(Document& document, const std::function<bool()>& edit) {
  const std::string before = DocumentStateText(document);
  const int count = document.undo_stack()->count();
  ASSERT_TRUE(edit());
  ASSERT_EQ(document.undo_stack()->count(), count + 1);
  const std::string after = DocumentStateText(document);
  ASSERT_NE(before, after);
  document.undo_stack()->undo();
  EXPECT_EQ(DocumentStateText(document), before);
  document.undo_stack()->redo();
  EXPECT_EQ(DocumentStateText(document), after);
}

TEST(UndoCommands, EveryEditUndoesAndRedoesExactly) {
  Document document;
  SetUpDocument(document);
  Document* d = &document;
  ExpectUndoRedoExact(document, [d] { return EditOperations::MoveBoundary(*d, 0, 2, 64, false); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::MoveBoundary(*d, 1, 1, 25, true); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::SplitAt(*d, 0, 45); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::MergeAt(*d, 1, 2); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::ResetTake(*d, 1); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::SetPatternExcluded(*d, 3, true); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::SetPatternExcluded(*d, 3, false); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::PinStartPattern(*d, 2); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::PinPatternAt(*d, 4, 5); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::PinEndPattern(*d, 1); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::AddEdge(*d, 0, 6); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::RemoveEdge(*d, 2, 3); });
  ExpectUndoRedoExact(document, [d] { return EditOperations::RemoveEdge(*d, 0, 6); });
  ExpectUndoRedoExact(document, [d] {
    return EditOperations::AddTake(*d,
                                   Take{QStringLiteral("/data/c.bvh"), test::MakeSwingClip(90)});
  });
  ExpectUndoRedoExact(document, [d] {
    PipelineSettings settings = d->settings();
    settings.synthesis.walk.seed = 99;
    settings.segmentation.q_rule_tolerance = 0.1;
    return EditOperations::ChangeSettings(*d, settings, PipelineStage::kSegmentation,
                                          QStringLiteral("seed"));
  });
  // Undoing everything gets back to the opened state.
  const int steps = document.undo_stack()->count();
  EXPECT_EQ(steps, 15);
  Document fresh;
  SetUpDocument(fresh);
  document.undo_stack()->setIndex(0);
  EXPECT_EQ(DocumentStateText(document), DocumentStateText(fresh));
  EXPECT_EQ(document.takes().size(), 2u);
}

TEST(UndoCommands, EditsThatDoNotApplyPushNothing) {
  Document document;
  SetUpDocument(document);
  EXPECT_FALSE(EditOperations::MoveBoundary(document, 0, 0, 5, false));   // the first boundary
  EXPECT_FALSE(EditOperations::MoveBoundary(document, 0, 4, 5, false));   // the last one
  EXPECT_FALSE(EditOperations::MoveBoundary(document, 0, 2, 60, false));  // where it already is
  EXPECT_FALSE(EditOperations::SplitAt(document, 0, 60));                 // on a boundary
  EXPECT_FALSE(EditOperations::SplitAt(document, 0, 500));                // outside the take
  EXPECT_FALSE(EditOperations::MergeAt(document, 0, 0));
  EXPECT_FALSE(EditOperations::ResetTake(document, 0));  // nothing to reset
  EXPECT_FALSE(EditOperations::ResetTake(document, 7));  // no such take
  EXPECT_FALSE(EditOperations::SetPatternExcluded(document, 1, false));
  EXPECT_FALSE(EditOperations::PinEndPattern(document, std::nullopt));
  EXPECT_FALSE(EditOperations::RemoveEdge(document, -1, 2));
  Document empty;
  EXPECT_FALSE(EditOperations::AddTake(empty, Take{QString(), test::MakeSwingClip(30)}));
  EXPECT_EQ(document.undo_stack()->count(), 0);
}

TEST(UndoCommands, MoveSemantics) {
  Document document;
  SetUpDocument(document);
  // Pinned move: the new frame is a pin, the optimiser decides the rest (no manual boundaries).
  ASSERT_TRUE(EditOperations::MoveBoundary(document, 0, 2, 64, false));
  EXPECT_EQ(document.pinned_boundaries()[0], std::vector<int>({64}));
  EXPECT_TRUE(document.boundary_overrides()[0].empty());
  // Alt-move: only that boundary moves, the others stay where they are.
  ASSERT_TRUE(EditOperations::MoveBoundary(document, 1, 3, 80, true));
  EXPECT_EQ(document.boundary_overrides()[1], std::vector<int>({0, 30, 60, 80, 120}));
  // A boundary cannot cross its neighbours.
  ASSERT_TRUE(EditOperations::MoveBoundary(document, 1, 1, 500, true));
  EXPECT_EQ(document.boundary_overrides()[1], std::vector<int>({0, 59, 60, 80, 120}));
}

TEST(UndoCommands, ADragIsOneStep) {
  Document document;
  SetUpDocument(document);
  const std::string before = DocumentStateText(document);
  for (int frame = 61; frame <= 70; ++frame) {
    ASSERT_TRUE(EditOperations::MoveBoundary(document, 0, 2, frame, false));
  }
  EXPECT_EQ(document.undo_stack()->count(), 1);
  EXPECT_EQ(document.pinned_boundaries()[0], std::vector<int>({70}));
  EXPECT_EQ(document.undo_stack()->text(0), QStringLiteral("Move Boundary 2 to Frame 70"));
  // Another boundary is another step.
  ASSERT_TRUE(EditOperations::MoveBoundary(document, 0, 1, 20, false));
  EXPECT_EQ(document.undo_stack()->count(), 2);
  document.undo_stack()->undo();
  document.undo_stack()->undo();
  EXPECT_EQ(DocumentStateText(document), before);
}

TEST(UndoCommands, QuickEditsOfOneSettingsGroupMerge) {
  Document document;
  SetUpDocument(document);
  for (int seed = 2; seed < 6; ++seed) {
    PipelineSettings settings = document.settings();
    settings.synthesis.walk.seed = static_cast<std::uint64_t>(seed);
    EditOperations::ChangeSettings(document, settings, PipelineStage::kSynthesis,
                                   QStringLiteral("seed"), static_cast<int>(SettingGroup::kWalk));
  }
  EXPECT_EQ(document.undo_stack()->count(), 1);
  PipelineSettings settings = document.settings();
  settings.synthesis.graph.max_degree = 4;
  EditOperations::ChangeSettings(document, settings, PipelineStage::kSynthesis,
                                 QStringLiteral("degree"), static_cast<int>(SettingGroup::kGraph));
  EXPECT_EQ(document.undo_stack()->count(), 2);
  document.undo_stack()->undo();
  EXPECT_EQ(document.settings().synthesis.walk.seed, 5u);
  document.undo_stack()->undo();
  EXPECT_EQ(document.settings().synthesis.walk.seed, 1u);
}

MainWindowOptions FakePipelineOptions() {
  MainWindowOptions options;
  options.restore_layout = false;
  options.error_dialogs = false;
  options.runner = [](const PipelineInput& input, const TaskContext&) -> Result<PipelineResult> {
    PipelineResult result;
    for (size_t t = 0; t < input.takes.size(); ++t) {
      const bool manual =
          t < input.boundary_overrides.size() && !input.boundary_overrides[t].empty();
      result.boundaries.push_back(manual ? input.boundary_overrides[t]
                                         : std::vector<int>{0, 30, 60, 90, 120});
    }
    return result;
  };
  return options;
}

QAction* FindAction(QMenu* menu, const QString& text) {
  for (QAction* action : menu->actions()) {
    if (action->text() == text) return action;
  }
  return nullptr;
}

TEST(UndoCommands, EditMenuContextMenusAndHistoryPanel) {
  MainWindow window(FakePipelineOptions());
  window.show();
  Document* document = window.document();
  document->ResetTakes(Take{QStringLiteral("/data/a.bvh"), test::MakeSwingClip(120)});
  ASSERT_TRUE(test::WaitUntil([&] { return document->result() != nullptr; }, 10000));
  EditController* edits = window.edits();
  ASSERT_NE(edits, nullptr);

  QMenu* edit = window.menuBar()->actions()[1]->menu();
  QAction* split = FindAction(edit, QStringLiteral("&Split Pattern at Playhead"));
  ASSERT_NE(split, nullptr);
  document->SetCurrentFrame(45);
  ASSERT_TRUE(split->isEnabled());
  split->trigger();
  EXPECT_EQ(document->boundary_overrides()[0], std::vector<int>({0, 30, 45, 60, 90, 120}));
  ASSERT_TRUE(test::WaitUntil([&] { return document->result()->boundaries[0].size() == 6; }, 5000));

  document->SetCurrentFrame(58);  // nearest boundary: 60 (index 3)
  EXPECT_EQ(edits->NearestBoundary(), 3);
  edits->move_boundary_action()->trigger();
  EXPECT_EQ(document->pinned_boundaries()[0], std::vector<int>({58}));

  document->SetSelectedPattern(1);
  edits->exclude_pattern_action()->trigger();
  EXPECT_EQ(document->settings().synthesis.edits.excluded_patterns, std::vector<int>({1}));
  edits->pin_start_action()->trigger();
  EXPECT_EQ(document->settings().synthesis.walk.start_pattern, std::optional<int>(1));

  // The timeline and the graph offer the same actions in their context menus.
  auto* timeline_dock = window.findChild<QDockWidget*>(QStringLiteral("timelineDock"));
  ASSERT_NE(timeline_dock, nullptr);
  auto* timeline = timeline_dock->findChild<TimelineView*>();  // above the music track
  ASSERT_NE(timeline, nullptr);
  EXPECT_TRUE(timeline->actions().contains(split));
  EXPECT_EQ(timeline->contextMenuPolicy(), Qt::ActionsContextMenu);

  auto* history_dock = window.findChild<QDockWidget*>(QStringLiteral("historyDock"));
  ASSERT_NE(history_dock, nullptr);
  auto* history = qobject_cast<QUndoView*>(history_dock->widget());
  ASSERT_NE(history, nullptr);
  EXPECT_EQ(history->stack(), document->undo_stack());
  EXPECT_EQ(document->undo_stack()->count(), 4);
  EXPECT_EQ(document->undo_stack()->text(0), QStringLiteral("Split Pattern at Frame 45"));

  // An inspector edit is an undoable step; undo puts the widgets back.
  auto* inspector = window.findChild<Inspector*>();
  ASSERT_NE(inspector, nullptr);
  PipelineSettings settings = inspector->settings();
  const PipelineSettings original = settings;
  settings.synthesis.graph.max_degree = settings.synthesis.graph.max_degree == 3 ? 4 : 3;
  inspector->SetSettings(settings);
  emit inspector->settingsChanged(settings, SettingGroup::kGraph);
  EXPECT_EQ(document->undo_stack()->count(), 5);
  EXPECT_EQ(document->settings().synthesis.graph.max_degree, settings.synthesis.graph.max_degree);
  document->undo_stack()->undo();
  EXPECT_EQ(inspector->settings().synthesis.graph.max_degree, original.synthesis.graph.max_degree);
  test::SaveScreenshot(window.GrabImage(), QStringLiteral("history_panel"));
}

}  // namespace
}  // namespace choros::ui
