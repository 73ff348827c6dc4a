// The joint map in the editor: File > Joint Map's table (rows, unmapped joints flagged, a combo per
// row), its edits on the undo stack re-retargeting the character, Save Map / Load Map, and the
// character with its map in the project (a missing character file names the project and the
// file). The KayKit Knight (CC0) from ../shared/data/characters; the tests skip without it.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <cmath>

#include "core/retarget/joint_map.h"
#include "core/sample/sample_dance.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/character_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/dialogs/joint_map_dialog.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"
#include "ui/workers/character_loader.h"

namespace choros::ui {
namespace {

QString KnightPath() {
  return QString::fromUtf8(CHOROS_SHARED_DIR) +
         QStringLiteral("/data/characters/KayKit_Knight.glb");
}

// A document holding the sample dance as its take and the Knight (loaded through the controller,
// an undo step), retargeted.
struct Fixture {
  Document document;
  CharacterController characters{&document, nullptr, nullptr};

  bool Load(const QString& character = KnightPath()) {
    Result<SampleDance> sample = GenerateSampleDance({});
    if (!sample.ok()) return false;
    document.ResetTakes(Take{QString(), std::make_shared<const Clip>(std::move(sample->clip))});
    QSignalSpy finished(&characters, &CharacterController::loadFinished);
    characters.LoadFile(character);
    if (!test::WaitUntil([&] { return !finished.isEmpty(); }, 60000)) return false;
    return finished.front().front().toBool() && WaitForDance();
  }
  bool WaitForDance() {
    return test::WaitUntil([&] { return document.character_dance().clip != nullptr; }, 60000);
  }
  std::shared_ptr<const Clip> dance() const { return document.character_dance().clip; }
};

int RowOf(const QTableWidget& table, const QString& target) {
  for (int r = 0; r < table.rowCount(); ++r) {
    if (table.item(r, JointMapDialog::kTargetColumn)->text() == target) return r;
  }
  return -1;
}

double MaxDifference(const Clip& a, const Clip& b) {
  if (a.values.rows() != b.values.rows() || a.values.cols() != b.values.cols()) return INFINITY;
  return (a.values - b.values).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(JointMapDialog, ListsTheDeformingJointsAndFlagsTheUnmapped) {
  if (!QFile::exists(KnightPath())) GTEST_SKIP() << "shared data not available";
  Fixture f;
  ASSERT_TRUE(f.Load());
  f.characters.joint_map_action()->trigger();
  JointMapDialog* dialog = f.characters.joint_map_dialog();
  ASSERT_TRUE(dialog->isVisible());
  test::Pump(50);
  ASSERT_TRUE(dialog->shown_map().has_value()) << dialog->summary().toStdString();
  const RigView target = MakeRigView(f.document.character()->character);
  int deforming = 0;
  for (int j = 0; j < target.size(); ++j) deforming += target.usable[static_cast<size_t>(j)];
  QTableWidget* table = dialog->table();
  ASSERT_EQ(table->rowCount(), deforming);  // the IK and control bones are not listed
  EXPECT_LT(deforming, target.size());
  const JointMap& map = *dialog->shown_map();
  int unmapped = 0;
  for (int r = 0; r < table->rowCount(); ++r) {
    const std::string name = table->item(r, JointMapDialog::kTargetColumn)->text().toStdString();
    const bool listed_unmapped = std::find(map.unmapped_targets.begin(), map.unmapped_targets.end(),
                                           name) != map.unmapped_targets.end();
    QTableWidgetItem* status = table->item(r, JointMapDialog::kStatusColumn);
    EXPECT_EQ(status->data(Qt::UserRole).toBool(), !listed_unmapped) << name;
    EXPECT_EQ(status->background().style() != Qt::NoBrush, listed_unmapped) << name;
    auto* combo = qobject_cast<QComboBox*>(table->cellWidget(r, JointMapDialog::kSourceColumn));
    ASSERT_NE(combo, nullptr);
    EXPECT_EQ(combo->currentIndex() == 0, listed_unmapped) << name;
    unmapped += listed_unmapped ? 1 : 0;
  }
  EXPECT_EQ(unmapped, static_cast<int>(map.unmapped_targets.size()));
  EXPECT_TRUE(dialog->summary().contains(
      QStringLiteral("%1 of %2").arg(deforming - unmapped).arg(deforming)))
      << dialog->summary().toStdString();
  // A screenshot of the table, for the README and the review.
  dialog->resize(720, 640);
  test::Pump(50);
  test::SaveScreenshot(dialog->grab().toImage(), QStringLiteral("joint_map_dialog"));
}

TEST(JointMapDialog, EditingARowReRetargetsAndEntersTheProjectAndUndoRestores) {
  if (!QFile::exists(KnightPath())) GTEST_SKIP() << "shared data not available";
  Fixture f;
  ASSERT_TRUE(f.Load());
  EXPECT_EQ(f.document.undo_stack()->count(), 1);  // Load Character
  const std::shared_ptr<const Clip> automatic = f.dance();
  const std::string automatic_state = DocumentStateText(f.document);
  EXPECT_NE(automatic_state.find("KayKit_Knight.glb"), std::string::npos);
  EXPECT_EQ(automatic_state.find("joint_map"), std::string::npos);

  JointMapDialog* dialog = f.characters.joint_map_dialog();
  test::Pump(50);
  ASSERT_TRUE(dialog->shown_map().has_value());
  // The character's head follows nothing: through its row's combo, as a user would.
  const JointPair head =
      *std::find_if(dialog->shown_map()->pairs.begin(), dialog->shown_map()->pairs.end(),
                    [](const JointPair& p) { return p.role == "head"; });
  const int row = RowOf(*dialog->table(), QString::fromStdString(head.target));
  ASSERT_GE(row, 0);
  auto* combo =
      qobject_cast<QComboBox*>(dialog->table()->cellWidget(row, JointMapDialog::kSourceColumn));
  ASSERT_NE(combo, nullptr);
  EXPECT_EQ(combo->currentText().toStdString(), head.source);
  combo->setCurrentIndex(0);
  emit combo->activated(0);
  ASSERT_NE(f.document.character_map(), nullptr);
  EXPECT_EQ(f.document.undo_stack()->count(), 2);
  EXPECT_EQ(f.document.undo_stack()->undoText().toStdString(), "Unmap " + head.target);
  for (const JointPair& p : f.document.character_map()->pairs) EXPECT_NE(p.target, head.target);
  // In the project, inline.
  const Project project = DocumentToProject(f.document);
  ASSERT_TRUE(project.character.has_value());
  ASSERT_TRUE(project.character->joint_map.has_value());
  EXPECT_EQ(project.character->joint_map->pairs.size(), dialog->shown_map()->pairs.size() - 1);
  // Re-retargeted in the background: the head now keeps its rest pose.
  ASSERT_TRUE(f.WaitForDance());
  const std::shared_ptr<const Clip> edited = f.dance();
  EXPECT_GT(MaxDifference(*edited, *automatic), 1e-3);
  test::Pump(50);
  const int flagged_row = RowOf(*dialog->table(), QString::fromStdString(head.target));
  EXPECT_FALSE(dialog->table()
                   ->item(flagged_row, JointMapDialog::kStatusColumn)
                   ->data(Qt::UserRole)
                   .toBool());

  // Mapped again from the same joint through SetSource: the same dance as the automatic map.
  ASSERT_TRUE(
      dialog->SetSource(QString::fromStdString(head.target), QString::fromStdString(head.source)));
  ASSERT_TRUE(f.WaitForDance());
  EXPECT_LE(MaxDifference(*f.dance(), *automatic), 1e-9);

  // Undo twice: the automatic map again, the project without a map, the same dance.
  f.document.undo_stack()->undo();
  f.document.undo_stack()->undo();
  EXPECT_EQ(f.document.character_map(), nullptr);
  EXPECT_EQ(DocumentStateText(f.document), automatic_state);
  ASSERT_TRUE(f.WaitForDance());
  EXPECT_LE(MaxDifference(*f.dance(), *automatic), 1e-9);
  // And redo the unmapping.
  f.document.undo_stack()->redo();
  ASSERT_TRUE(f.WaitForDance());
  EXPECT_LE(MaxDifference(*f.dance(), *edited), 1e-9);
}

TEST(JointMapDialog, SavesAndLoadsMapFilesAndRefusesABadOne) {
  if (!QFile::exists(KnightPath())) GTEST_SKIP() << "shared data not available";
  Fixture f;
  ASSERT_TRUE(f.Load());
  JointMapDialog* dialog = f.characters.joint_map_dialog();
  test::Pump(50);
  ASSERT_TRUE(dialog->shown_map().has_value());
  const JointPair first = dialog->shown_map()->pairs.front();
  ASSERT_TRUE(dialog->SetSource(QString::fromStdString(first.target), QString()));
  test::Pump(50);
  const JointMap edited = *dialog->shown_map();
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("knight_map.json"));
  dialog->SetSaveDialog([&] { return dir.filePath(QStringLiteral("knight_map")); });
  dialog->findChild<QPushButton*>(QStringLiteral("saveJointMap"))->click();
  ASSERT_TRUE(QFile::exists(path));  // ".json" added

  dialog->UseAutomaticMap();
  EXPECT_EQ(f.document.character_map(), nullptr);
  dialog->SetOpenDialog([&] { return path; });
  dialog->findChild<QPushButton*>(QStringLiteral("loadJointMap"))->click();
  ASSERT_NE(f.document.character_map(), nullptr);
  ASSERT_EQ(f.document.character_map()->pairs.size(), edited.pairs.size());
  for (size_t i = 0; i < edited.pairs.size(); ++i) {
    EXPECT_EQ(f.document.character_map()->pairs[i].target, edited.pairs[i].target);
    EXPECT_EQ(f.document.character_map()->pairs[i].source, edited.pairs[i].source);
  }
  const int steps = f.document.undo_stack()->count();

  // A map naming a joint the dance's skeleton does not have: refused, naming the file and joint.
  const QString bad = dir.filePath(QStringLiteral("bad.json"));
  QFile file(bad);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(R"({"joints": [{"source": "NoSuchJoint", "target": ")" +
             QByteArray::fromStdString(first.target) + R"("}]})");
  file.close();
  QSignalSpy errors(dialog, &JointMapDialog::errorOccurred);
  EXPECT_FALSE(dialog->LoadMap(bad));
  ASSERT_EQ(errors.size(), 1);
  const QString message = errors.front().at(1).toString();
  EXPECT_TRUE(message.contains(bad) && message.contains(QStringLiteral("'NoSuchJoint'")))
      << message.toStdString();
  EXPECT_EQ(f.document.undo_stack()->count(), steps);
}

TEST(JointMapDialog, TheProjectKeepsTheCharacterAndItsMapAndOpensWithoutAMissingOne) {
  if (!QFile::exists(KnightPath())) GTEST_SKIP() << "shared data not available";
  QTemporaryDir dir;
  const QString knight = dir.filePath(QStringLiteral("chars/Knight.glb"));
  ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("chars")));
  ASSERT_TRUE(QFile::copy(KnightPath(), knight));
  Fixture f;
  ASSERT_TRUE(f.Load(knight));
  JointMapDialog* dialog = f.characters.joint_map_dialog();
  test::Pump(50);
  ASSERT_TRUE(dialog->shown_map().has_value());
  ASSERT_TRUE(
      dialog->SetSource(QString::fromStdString(dialog->shown_map()->pairs.back().target), {}));
  ProjectController projects(&f.document, nullptr);
  projects.SetRecoveryDir(dir.filePath(QStringLiteral("recovery")));
  EXPECT_TRUE(projects.dirty());
  const QString path = dir.filePath(QStringLiteral("dance.choros"));
  ASSERT_TRUE(projects.SaveAs(path));
  QFile saved(path);
  ASSERT_TRUE(saved.open(QIODevice::ReadOnly));
  const QByteArray text = saved.readAll();
  EXPECT_TRUE(text.contains("\"path\": \"chars/Knight.glb\"")) << text.toStdString();
  EXPECT_TRUE(text.contains("\"joint_map\"")) << text.toStdString();

  {
    Document other;
    CharacterController other_characters(&other, nullptr, nullptr);
    ProjectController opener(&other, nullptr);
    opener.SetRecoveryDir(dir.filePath(QStringLiteral("recovery")));
    ASSERT_TRUE(test::OpenProjectAndWait(opener, path));
    ASSERT_NE(other.character(), nullptr);
    ASSERT_NE(other.character_map(), nullptr);
    // The same character and map (the generated take was written beside the project).
    EXPECT_EQ(other.character()->path.toStdString(), DocumentToProject(f.document).character->path);
    const auto pairs_only = [](JointMap map) {  // unmapped_targets is derived, not stored
      map.unmapped_targets.clear();
      return JointMapJson(map);
    };
    EXPECT_EQ(pairs_only(*other.character_map()), pairs_only(*f.document.character_map()));
    EXPECT_FALSE(opener.dirty());
    EXPECT_TRUE(test::WaitUntil([&] { return other.character_dance().clip != nullptr; }, 60000));
  }
  // The character's file is gone: the project opens without it and says which file of which
  // project.
  ASSERT_TRUE(QFile::remove(knight));
  Document other;
  ProjectController opener(&other, nullptr);
  opener.SetRecoveryDir(dir.filePath(QStringLiteral("recovery")));
  QSignalSpy left_out(&opener, &ProjectController::characterLeftOut);
  QSignalSpy status(&opener, &ProjectController::statusMessage);
  ASSERT_TRUE(test::OpenProjectAndWait(opener, path));
  EXPECT_EQ(other.character(), nullptr);
  EXPECT_EQ(other.takes().size(), 1u);
  ASSERT_EQ(left_out.size(), 1);
  const QString message = left_out.front().front().toString();
  EXPECT_EQ(message.toStdString(), path.toStdString() + ": the character '" +
                                       QFileInfo(knight).absoluteFilePath().toStdString() +
                                       "' was not found; the project opens without it");
  bool in_status = false;
  for (const QList<QVariant>& args : status)
    in_status = in_status || args.front().toString().contains(message);
  EXPECT_TRUE(in_status);
  EXPECT_TRUE(opener.dirty());  // saving now would drop the character: the user is asked first
}

}  // namespace choros::ui
