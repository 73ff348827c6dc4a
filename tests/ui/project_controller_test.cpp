// Projects in the editor: save / open round trip of the whole document state, errors (corrupt,
// newer, missing take) that leave the document unchanged, takes that moved, autosave and recovery.
#include "ui/controllers/project_controller.h"
#include "core/project/staged_pipeline.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include "tests/ui/test_support.h"
#include "ui/commands/edit_operations.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"

namespace choros::ui {
namespace {

QString WriteFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
  file.write(bytes);
  return path;
}

struct Fixture {
  QTemporaryDir dir;
  Document document;
  ProjectController projects{&document, nullptr};
  QString take_a;
  QString take_b;

  Fixture() {
    projects.SetRecoveryDir(dir.filePath(QStringLiteral("recovery")));
    QDir(dir.path()).mkpath(QStringLiteral("takes"));
    take_a = WriteFile(dir.filePath(QStringLiteral("takes/a.bvh")), test::SmallBvh(120));
    take_b = WriteFile(dir.filePath(QStringLiteral("takes/b.bvh")), test::SmallBvh(90));
    projects.hooks().ask_restore = [](const QString&) { return true; };
    projects.hooks().locate_take = [](const QString&) { return QString(); };
  }

  // Two takes with edits and non-default settings, as a user leaves them.
  void MakeEditedState() {
    document.ResetTakes(Take{take_a, test::MakeSwingClip(120)});
    EditOperations::AddTake(document, Take{take_b, test::MakeSwingClip(90)});
    document.SetTakeEdits(0, {40}, {});
    document.SetTakeEdits(1, {}, {0, 30, 60, 90});
    PipelineSettings settings = document.settings();
    settings.synthesis.walk.seed = 42;
    settings.synthesis.walk.start_pattern = 2;
    settings.synthesis.walk.end_pattern = 1;
    settings.synthesis.walk.pins = {WalkPin{3, 0}};
    settings.synthesis.edits.excluded_patterns = {4};
    settings.synthesis.edits.added_edges = {EdgeRef{0, 3}};
    settings.synthesis.edits.removed_edges = {EdgeRef{1, 1}};
    settings.synthesis.output_frames = 300;
    settings.segmentation.q_rule_tolerance = 0.08;
    EditOperations::ChangeSettings(document, settings, PipelineStage::kSegmentation,
                                   QStringLiteral("settings"));
  }
};

TEST(ProjectController, SaveThenOpenRestoresTheExactState) {
  Fixture f;
  f.MakeEditedState();
  const std::string state = DocumentStateText(f.document);
  EXPECT_TRUE(f.projects.dirty());
  const QString path = f.dir.filePath(QStringLiteral("dance.choros"));
  ASSERT_TRUE(f.projects.SaveAs(path));
  EXPECT_FALSE(f.projects.dirty());
  EXPECT_EQ(f.projects.project_path(), QFileInfo(path).absoluteFilePath());
  // Takes are stored relative to the project.
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray text = file.readAll();
  EXPECT_TRUE(text.contains("takes/a.bvh")) << text.toStdString();
  EXPECT_FALSE(text.contains(f.dir.path().toUtf8())) << text.toStdString();

  Document other;
  ProjectController opener(&other, nullptr);
  opener.SetRecoveryDir(f.dir.filePath(QStringLiteral("recovery")));
  ASSERT_TRUE(test::OpenProjectAndWait(opener, path));
  EXPECT_EQ(DocumentStateText(other), state);
  EXPECT_EQ(other.undo_stack()->count(), 0);
  EXPECT_FALSE(opener.dirty());
  ASSERT_EQ(other.takes().size(), 2u);
  EXPECT_EQ(other.takes()[1].clip->frame_count(), 90);
}

TEST(ProjectController, CorruptOrNewerProjectsChangeNothing) {
  Fixture f;
  f.MakeEditedState();
  const std::string state = DocumentStateText(f.document);
  const int undo_count = f.document.undo_stack()->count();
  QSignalSpy errors(&f.projects, &ProjectController::errorOccurred);

  const QString corrupt = WriteFile(f.dir.filePath(QStringLiteral("corrupt.choros")),
                                    "{\n  \"format\": \"choros-project\",\n  \"takes\": [,]\n}\n");
  EXPECT_FALSE(f.projects.OpenProject(corrupt));
  ASSERT_EQ(errors.count(), 1);
  const QString corrupt_message = errors.takeFirst().at(1).toString();
  EXPECT_TRUE(corrupt_message.startsWith(corrupt + QStringLiteral(":3:")))
      << corrupt_message.toStdString();

  const QString newer = WriteFile(f.dir.filePath(QStringLiteral("newer.choros")),
                                  "{\"format\": \"choros-project\", \"schema_version\": 99}");
  EXPECT_FALSE(f.projects.OpenProject(newer));
  ASSERT_EQ(errors.count(), 1);
  const QString newer_message = errors.takeFirst().at(1).toString();
  EXPECT_TRUE(
      newer_message.contains(QStringLiteral("was written by a newer Choros (project schema 99")))
      << newer_message.toStdString();

  EXPECT_EQ(DocumentStateText(f.document), state);
  EXPECT_EQ(f.document.undo_stack()->count(), undo_count);
  EXPECT_TRUE(f.projects.project_path().isEmpty());
}

TEST(ProjectController, MovedTakesAreAskedForAndCancelChangesNothing) {
  Fixture f;
  f.MakeEditedState();
  const QString path = f.dir.filePath(QStringLiteral("dance.choros"));
  ASSERT_TRUE(f.projects.SaveAs(path));
  const QString moved = f.dir.filePath(QStringLiteral("moved_b.bvh"));
  ASSERT_TRUE(QFile::rename(f.take_b, moved));

  Document other;
  other.ResetTakes(Take{f.take_a, test::MakeSwingClip(50)});
  const std::string before = DocumentStateText(other);
  ProjectController opener(&other, nullptr);
  opener.SetRecoveryDir(f.dir.filePath(QStringLiteral("recovery")));
  QStringList asked;
  opener.hooks().locate_take = [&](const QString& missing) {
    asked << missing;
    return QString();  // cancelled
  };
  QSignalSpy errors(&opener, &ProjectController::errorOccurred);
  EXPECT_FALSE(opener.OpenProject(path));
  EXPECT_EQ(asked, QStringList{QFileInfo(f.take_b).absoluteFilePath()});
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.at(0).at(1).toString().contains(QStringLiteral("b.bvh' was not found")));
  EXPECT_EQ(DocumentStateText(other), before);

  opener.hooks().locate_take = [&](const QString&) { return moved; };
  ASSERT_TRUE(test::OpenProjectAndWait(opener, path));
  ASSERT_EQ(other.takes().size(), 2u);
  EXPECT_EQ(other.takes()[1].path, QFileInfo(moved).absoluteFilePath());
  EXPECT_TRUE(opener.dirty());  // the new place is saved with the next Save
}

// A music file that moved is asked for like a take; without an answer the project still opens,
// without its music, says so in the status bar and counts as changed.
TEST(ProjectController, MovedMusicIsAskedForAndCanBeLeftOut) {
  Fixture f;
  f.MakeEditedState();
  const QString song = WriteFile(f.dir.filePath(QStringLiteral("song.wav")), QByteArray("RIFF"));
  PipelineSettings settings = f.document.settings();
  MusicSettings music;
  music.path = QFileInfo(song).absoluteFilePath().toStdString();
  music.bpm = 120.0;
  music.beats_per_pattern = 4;
  settings.music = music;
  EditOperations::ChangeSettings(f.document, settings, PipelineStage::kSynthesis,
                                 QStringLiteral("music"));
  const QString path = f.dir.filePath(QStringLiteral("dance.choros"));
  ASSERT_TRUE(f.projects.SaveAs(path));
  const QString moved = f.dir.filePath(QStringLiteral("moved_song.wav"));
  ASSERT_TRUE(QFile::rename(song, moved));

  for (const bool answer : {true, false}) {
    Document other;
    ProjectController opener(&other, nullptr);
    opener.SetRecoveryDir(f.dir.filePath(QStringLiteral("recovery")));
    QStringList asked;
    opener.hooks().locate_music = [&](const QString& missing) {
      asked << missing;
      return answer ? moved : QString();
    };
    QSignalSpy errors(&opener, &ProjectController::errorOccurred);
    QSignalSpy status(&opener, &ProjectController::statusMessage);
    ASSERT_TRUE(test::OpenProjectAndWait(opener, path)) << answer;
    EXPECT_EQ(errors.count(), 0);
    EXPECT_EQ(asked, QStringList{QFileInfo(song).absoluteFilePath()});
    ASSERT_EQ(other.takes().size(), 2u);
    EXPECT_TRUE(opener.dirty());
    ASSERT_GE(status.count(), 1);
    const QString last = status.last().at(0).toString();
    if (answer) {
      ASSERT_TRUE(other.settings().music.has_value());
      EXPECT_EQ(QString::fromStdString(other.settings().music->path),
                QFileInfo(moved).absoluteFilePath());
      EXPECT_EQ(other.settings().music->beats_per_pattern, 4);
      EXPECT_FALSE(last.contains(QStringLiteral("not found"))) << last.toStdString();
    } else {
      EXPECT_FALSE(other.settings().music.has_value());
      EXPECT_TRUE(last.contains(QStringLiteral("song.wav was not found"))) << last.toStdString();
    }
  }
}

TEST(ProjectController, AutosaveWritesARecoveryFileThatRestores) {
  Fixture f;
  f.MakeEditedState();
  const std::string state = DocumentStateText(f.document);
  const QString recovery = f.projects.AutosaveFile();
  EXPECT_FALSE(QFileInfo::exists(recovery));
  f.projects.SetAutosaveInterval(200);
  ASSERT_TRUE(test::WaitUntil([&] { return QFileInfo::exists(recovery); }, 5000));
  EXPECT_FALSE(f.projects.Autosave());  // nothing new since the last autosave

  // A new session (the editor crashed) finds it and restores it as unsaved changes.
  Document restored;
  ProjectController session(&restored, nullptr);
  session.SetRecoveryDir(f.projects.recovery_dir());
  bool asked = false;
  session.hooks().ask_restore = [&](const QString& file) {
    asked = file == recovery;
    return true;
  };
  ASSERT_TRUE(test::RecoverAndWait(session));
  EXPECT_TRUE(asked);
  EXPECT_EQ(DocumentStateText(restored), state);
  EXPECT_TRUE(session.dirty());

  // Saving removes the recovery file.
  ASSERT_TRUE(session.SaveAs(f.dir.filePath(QStringLiteral("saved.choros"))));
  EXPECT_FALSE(QFileInfo::exists(recovery));
}

TEST(ProjectController, RecoveryOlderThanTheProjectIsNotOffered) {
  Fixture f;
  f.MakeEditedState();
  const QString path = f.dir.filePath(QStringLiteral("dance.choros"));
  ASSERT_TRUE(f.projects.SaveAs(path));
  EditOperations::PinEndPattern(f.document, 0);
  ASSERT_TRUE(f.projects.Autosave());
  const QString recovery = f.projects.AutosaveFile();
  ASSERT_TRUE(QFileInfo::exists(recovery));
  const std::string edited = DocumentStateText(f.document);

  // Newer than the project: offered when the project is opened, and restored.
  Document other;
  ProjectController opener(&other, nullptr);
  opener.SetRecoveryDir(f.projects.recovery_dir());
  int offers = 0;
  opener.hooks().ask_restore = [&](const QString&) {
    ++offers;
    return true;
  };
  ASSERT_TRUE(test::OpenProjectAndWait(opener, path));
  EXPECT_EQ(offers, 1);
  EXPECT_EQ(DocumentStateText(other), edited);

  // Older than the project (the project was saved after it): not offered.
  QFile touch(recovery);
  ASSERT_TRUE(touch.open(QIODevice::ReadWrite));
  ASSERT_TRUE(touch.setFileTime(QDateTime::currentDateTime().addSecs(-3600),
                                QFileDevice::FileModificationTime));
  touch.close();
  Document third;
  ProjectController later(&third, nullptr);
  later.SetRecoveryDir(f.projects.recovery_dir());
  later.hooks().ask_restore = opener.hooks().ask_restore;
  ASSERT_TRUE(test::OpenProjectAndWait(later, path));
  EXPECT_EQ(offers, 1);
}

TEST(ProjectController, GeneratedTakesAreWrittenBesideTheProject) {
  Fixture f;
  f.document.ResetTakes(Take{QString(), test::MakeSwingClip(60, 30.0, "my sample")});
  const QString path = f.dir.filePath(QStringLiteral("sample.choros"));
  ASSERT_TRUE(f.projects.SaveAs(path));
  EXPECT_TRUE(QFileInfo::exists(f.dir.filePath(QStringLiteral("my_sample.bvh"))));
  Document other;
  ProjectController opener(&other, nullptr);
  ASSERT_TRUE(test::OpenProjectAndWait(opener, path));
  ASSERT_EQ(other.takes().size(), 1u);
  EXPECT_EQ(other.takes()[0].clip->frame_count(), 60);
}

TEST(ProjectController, OpeningATakeForgetsTheProjectFile) {
  Fixture f;
  f.MakeEditedState();
  ASSERT_TRUE(f.projects.SaveAs(f.dir.filePath(QStringLiteral("dance.choros"))));
  EXPECT_FALSE(f.projects.project_path().isEmpty());
  EditOperations::AddTake(f.document, Take{f.take_a, test::MakeSwingClip(30)});  // same project
  EXPECT_FALSE(f.projects.project_path().isEmpty());
  f.document.ResetTakes(Take{f.take_b, test::MakeSwingClip(90)});  // File > Open of a take
  EXPECT_TRUE(f.projects.project_path().isEmpty());
}

TEST(ProjectController, NewProjectEmptiesTheDocument) {
  Fixture f;
  f.MakeEditedState();
  f.projects.hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kCancel; };
  EXPECT_FALSE(f.projects.NewProject());
  EXPECT_EQ(f.document.takes().size(), 2u);
  f.projects.hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
  EXPECT_TRUE(f.projects.NewProject());
  EXPECT_TRUE(f.document.takes().empty());
  EXPECT_EQ(f.document.undo_stack()->count(), 0);
}

}  // namespace
}  // namespace choros::ui
