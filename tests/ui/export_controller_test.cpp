// File > Export: the editor's dance export gives the same bytes as choros-cli synth on the saved
// project (and as RunProject + SaveClip, the calls the CLI makes), for BVH and GLB with scale and
// mesh options; frame ranges; the segmentation as JSON and CSV.
#include "ui/controllers/export_controller.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "core/io/clip_io.h"
#include "core/project/pipeline.h"
#include "core/project/staged_pipeline.h"
#include "tests/tempo/click_track.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/project_controller.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/document/document.h"

#include "core/sample/sample_dance.h"

namespace choros::ui {
namespace {

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
  return file.readAll();
}

struct ExportFixture {
  QTemporaryDir dir;
  Document document;
  ProjectController projects{&document, nullptr};
  ExportController exports{
      &document, [this](const QString& path) { return projects.MakeProject(path); }, nullptr};
  QString project_path;

  ExportFixture() {
    Result<SampleDance> sample = GenerateSampleDance(SampleDanceSettings{});
    EXPECT_TRUE(sample.ok());
    const QString take = dir.filePath(QStringLiteral("sample.bvh"));
    EXPECT_TRUE(SaveClip(take.toStdString(), sample->clip).ok());
    Result<Clip> loaded = LoadClip(take.toStdString());
    EXPECT_TRUE(loaded.ok());
    document.ResetTakes(Take{take, std::make_shared<const Clip>(std::move(loaded).value())});
    PipelineSettings settings = document.settings();
    settings.synthesis.output_frames = 400;
    settings.synthesis.walk.seed = 3;
    document.SetSettings(settings, PipelineStage::kSegmentation);
    project_path = dir.filePath(QStringLiteral("dance.choros"));
    EXPECT_TRUE(projects.SaveAs(project_path));
  }

  // What the CLI's calls produce for the saved project.
  QByteArray Reference(const QString& out, const SaveOptions& options) {
    Result<Project> project = LoadProject(project_path.toStdString());
    EXPECT_TRUE(project.ok()) << project.error().Format();
    Result<ProjectRun> run = RunProject(*project);
    EXPECT_TRUE(run.ok()) << run.error().Format();
    EXPECT_TRUE(SaveClip(out.toStdString(), run->dance.clip, options).ok());
    return ReadAll(out);
  }
};

// The mesh box is for glTF only: disabled while the format is BVH, from the first show on.
TEST(ExportDialog, MeshBoxIsDisabledForBvh) {
  ExportDialog dialog(100, 30.0, nullptr);
  auto* mesh = dialog.findChild<QCheckBox*>();
  auto* format = dialog.findChild<QComboBox*>();
  ASSERT_NE(mesh, nullptr);
  ASSERT_NE(format, nullptr);
  ASSERT_EQ(format->currentData().toString(), QStringLiteral("bvh"));
  EXPECT_FALSE(mesh->isEnabled());
  format->setCurrentIndex(format->findData(QStringLiteral("glb")));
  EXPECT_TRUE(mesh->isEnabled());
  format->setCurrentIndex(format->findData(QStringLiteral("bvh")));
  EXPECT_FALSE(mesh->isEnabled());
}

TEST(ExportController, DanceBytesEqualTheProjectPipeline) {
  ExportFixture f;
  ExportOptions options;
  options.path = f.dir.filePath(QStringLiteral("gui.bvh"));
  ASSERT_TRUE(f.exports.ExportDance(options, /*show_progress=*/true));
  const QByteArray gui = ReadAll(options.path);
  EXPECT_GT(gui.size(), 1000);
  EXPECT_EQ(gui, f.Reference(f.dir.filePath(QStringLiteral("ref.bvh")), SaveOptions{}));
  Result<Clip> back = LoadClip(options.path.toStdString());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frame_count(), 400);

  ExportOptions glb;
  glb.path = f.dir.filePath(QStringLiteral("gui.glb"));
  glb.scale = 0.01;
  glb.mesh = false;
  ASSERT_TRUE(f.exports.ExportDance(glb, false));
  SaveOptions save;
  save.scale = 0.01;
  save.mesh = false;
  EXPECT_EQ(ReadAll(glb.path), f.Reference(f.dir.filePath(QStringLiteral("ref.glb")), save));
}

TEST(ExportController, DanceBytesEqualChorosCli) {
  const QString cli = QStringLiteral(CHOROS_BINARY_DIR "/bin/choros-cli");
  if (!QFileInfo::exists(cli)) GTEST_SKIP() << "choros-cli is not built in " CHOROS_BINARY_DIR;
  ExportFixture f;
  ExportOptions options;
  options.path = f.dir.filePath(QStringLiteral("gui.bvh"));
  ASSERT_TRUE(f.exports.ExportDance(options, false));
  const QString out = f.dir.filePath(QStringLiteral("cli.bvh"));
  QProcess process;
  process.start(cli, {QStringLiteral("synth"), f.project_path, QStringLiteral("-o"), out});
  ASSERT_TRUE(process.waitForFinished(300000));
  ASSERT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  const QByteArray gui = ReadAll(options.path);
  EXPECT_GT(gui.size(), 1000);
  EXPECT_EQ(gui, ReadAll(out));

  // GLB (default scale, with the stick-figure mesh) as well.
  ExportOptions glb;
  glb.path = f.dir.filePath(QStringLiteral("gui.glb"));
  ASSERT_TRUE(f.exports.ExportDance(glb, false));
  const QString cli_glb = f.dir.filePath(QStringLiteral("cli.glb"));
  process.start(cli, {QStringLiteral("synth"), f.project_path, QStringLiteral("-o"), cli_glb});
  ASSERT_TRUE(process.waitForFinished(300000));
  ASSERT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  EXPECT_EQ(ReadAll(glb.path), ReadAll(cli_glb));
}

TEST(ExportController, BeatSyncedDanceBytesEqualChorosCli) {
  const QString cli = QStringLiteral(CHOROS_BINARY_DIR "/bin/choros-cli");
  if (!QFileInfo::exists(cli)) GTEST_SKIP() << "choros-cli is not built in " CHOROS_BINARY_DIR;
  ExportFixture f;
  const tempo::testing::ClickTrack click;  // 120 BPM, 20 s
  const QString music_path = f.dir.filePath(QStringLiteral("click.wav"));
  ASSERT_TRUE(tempo::testing::WriteAudio(music_path.toStdString(),
                                         tempo::testing::RenderClickTrack(click),
                                         click.sample_rate_hz, "wav"));
  PipelineSettings settings = f.document.settings();
  MusicSettings music;
  music.path = music_path.toStdString();
  music.beats_per_pattern = 4;
  settings.music = music;
  settings.synthesis.output_frames = 0;  // as long as the music
  f.document.SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(f.projects.SaveAs(f.project_path));
  ExportOptions options;
  options.path = f.dir.filePath(QStringLiteral("gui_music.bvh"));
  ASSERT_TRUE(f.exports.ExportDance(options, false));
  const QString out = f.dir.filePath(QStringLiteral("cli_music.bvh"));
  QProcess process;
  process.start(cli, {QStringLiteral("synth"), f.project_path, QStringLiteral("-o"), out});
  ASSERT_TRUE(process.waitForFinished(300000));
  ASSERT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
  const QByteArray gui = ReadAll(options.path);
  EXPECT_EQ(gui, ReadAll(out));
  EXPECT_EQ(gui, f.Reference(f.dir.filePath(QStringLiteral("ref_music.bvh")), SaveOptions{}));
  Result<Clip> back = LoadClip(options.path.toStdString());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frame_count(),
            static_cast<int>(std::lround(click.duration_s * back->frame_rate_hz)));
  // The synced dance differs from the unsynced one: the music really was applied.
  settings.music->beat_sync = false;
  settings.synthesis.output_frames = back->frame_count();
  f.document.SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(f.projects.SaveAs(f.project_path));
  ExportOptions unsynced = options;
  unsynced.path = f.dir.filePath(QStringLiteral("gui_unsynced.bvh"));
  ASSERT_TRUE(f.exports.ExportDance(unsynced, false));
  EXPECT_NE(ReadAll(unsynced.path), gui);
}

TEST(ExportController, FrameRangeAndErrors) {
  ExportFixture f;
  ExportOptions options;
  options.path = f.dir.filePath(QStringLiteral("range.bvh"));
  options.first_frame = 10;
  options.end_frame = 50;
  ASSERT_TRUE(f.exports.ExportDance(options, false));
  Result<Clip> back = LoadClip(options.path.toStdString());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frame_count(), 40);

  QStringList errors;
  QObject::connect(&f.exports, &ExportController::errorOccurred,
                   [&](const QString&, const QString& message) { errors << message; });
  options.path = f.dir.filePath(QStringLiteral("bad.xyz"));
  options.first_frame = 0;
  options.end_frame = -1;
  EXPECT_FALSE(f.exports.ExportDance(options, false));
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(QStringLiteral("xyz"))) << errors[0].toStdString();
}

// Exporting over one of the project's takes is refused before anything runs, as choros-cli
// refuses it, and the take is left as it was.
TEST(ExportController, RefusesToWriteOverATake) {
  ExportFixture f;
  const QString take = f.dir.filePath(QStringLiteral("sample.bvh"));
  const QByteArray before = ReadAll(take);
  QStringList errors;
  QObject::connect(&f.exports, &ExportController::errorOccurred,
                   [&](const QString&, const QString& message) { errors << message; });
  ExportOptions options;
  options.path = take;
  EXPECT_FALSE(f.exports.ExportDance(options, false));
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(QStringLiteral("is the input"))) << errors[0].toStdString();
  EXPECT_TRUE(errors[0].contains(QStringLiteral("sample.bvh"))) << errors[0].toStdString();
  EXPECT_EQ(ReadAll(take), before);
}

TEST(ExportController, SegmentationAsJsonAndCsv) {
  Document document;
  document.ResetTakes(Take{QStringLiteral("/data/a.bvh"), test::MakeSwingClip(120, 30.0)});
  auto result = std::make_shared<PipelineResult>();
  result->boundaries = {{0, 30, 75, 120}};
  document.SetPipelineResult(result);
  document.SetTakeEdits(0, {75}, {});
  const QByteArray csv = ExportController::SegmentationCsv(document);
  EXPECT_EQ(csv,
            "take,pattern_id,start_frame,end_frame,length_frames,start_s,length_s,pinned\n"
            "\"a.bvh\",0,0,30,30,0.000000,1.000000,0\n"
            "\"a.bvh\",1,30,75,45,1.000000,1.500000,0\n"
            "\"a.bvh\",2,75,120,45,2.500000,1.500000,1\n");
  const QJsonObject json =
      QJsonDocument::fromJson(ExportController::SegmentationJson(document)).object();
  const QJsonObject take = json[QStringLiteral("takes")].toArray()[0].toObject();
  EXPECT_EQ(take[QStringLiteral("boundaries")].toArray().size(), 4);
  EXPECT_EQ(take[QStringLiteral("frame_rate_hz")].toDouble(), 30.0);
  const QJsonObject last = take[QStringLiteral("patterns")].toArray()[2].toObject();
  EXPECT_EQ(last[QStringLiteral("start_frame")].toInt(), 75);
  EXPECT_EQ(last[QStringLiteral("length_s")].toDouble(), 1.5);
  EXPECT_TRUE(last[QStringLiteral("pinned_start")].toBool());

  QTemporaryDir dir;
  ExportController exports(&document, {}, nullptr);
  ASSERT_TRUE(exports.ExportSegmentation(dir.filePath(QStringLiteral("seg.csv"))));
  EXPECT_EQ(ReadAll(dir.filePath(QStringLiteral("seg.csv"))), csv);
}

}  // namespace
}  // namespace choros::ui
