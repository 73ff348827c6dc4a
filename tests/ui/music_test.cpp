// Music in the editor against a click track of known tempo: the waveform peaks against brute
// force, tempo and beat markers at the clicks, the beat-synced dance (seams on the beat grid, the
// same dance as RunProject on the saved project), the project round trip, errors naming the file,
// silent playback without an audio device, and a screenshot of the music track.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <thread>

#include "core/project/pipeline.h"
#include "core/project/staged_pipeline.h"
#include "tests/tempo/click_track.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/language.h"
#include "ui/controllers/music_controller.h"
#include "ui/controllers/music_player.h"
#include "ui/controllers/playback_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/data/core_adapters.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"
#include "ui/main_window.h"
#include "ui/views/inspector.h"
#include "ui/views/music_track.h"
#include "ui/views/timeline_view.h"
#include "ui/workers/music_loader.h"

namespace choros::ui {
namespace {

constexpr double kFps = 30.0;

// ---- Pure parts -------------------------------------------------------------------------------

TEST(WaveformPeaks, RangeEqualsBruteForceAtEveryZoom) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> amplitude(-1.0F, 1.0F);
  std::vector<float> samples(100'003);
  for (float& s : samples) s = amplitude(rng);
  const double rate = 8000.0;
  const WaveformPeaks peaks = WaveformPeaks::Build(samples, rate);
  ASSERT_FALSE(peaks.empty());
  EXPECT_GT(peaks.level_count(), 4);
  EXPECT_NEAR(peaks.duration_s(), samples.size() / rate, 1e-9);
  std::uniform_real_distribution<double> start(0.0, samples.size() / rate);
  for (int trial = 0; trial < 300; ++trial) {
    const double begin_s = start(rng);
    const double span_s = std::pow(10.0, -3.0 + 4.0 * (trial / 300.0));  // 1 ms .. 10 s
    const auto [lo, hi] = peaks.Range(begin_s, begin_s + span_s);
    // Bin precision: the true extremes of the range lie within [lo, hi], and [lo, hi] is
    // reached less than the range's own length (or one base bin) beyond either end.
    const auto first = static_cast<size_t>(begin_s * rate);
    const auto last = std::min(samples.size(), static_cast<size_t>((begin_s + span_s) * rate) + 1);
    const auto [true_lo, true_hi] =
        std::minmax_element(samples.begin() + static_cast<long>(first),
                            samples.begin() + static_cast<long>(std::max(first + 1, last)));
    EXPECT_LE(lo, *true_lo);
    EXPECT_GE(hi, *true_hi);
    const size_t pad = static_cast<size_t>(span_s * rate) + WaveformPeaks::kBaseBinSamples;
    const auto [pad_lo, pad_hi] = std::minmax_element(
        samples.begin() + static_cast<long>(first > pad ? first - pad : 0),
        samples.begin() + static_cast<long>(std::min(samples.size(), last + pad)));
    EXPECT_GE(lo, *pad_lo);
    EXPECT_LE(hi, *pad_hi);
  }
  EXPECT_EQ(peaks.Range(-5.0, -1.0), std::make_pair(0.0F, 0.0F));
  EXPECT_EQ(peaks.Range(1000.0, 1001.0), std::make_pair(0.0F, 0.0F));
  EXPECT_TRUE(WaveformPeaks::Build({}, rate).empty());
  EXPECT_TRUE(WaveformPeaks::Build(samples, 0.0).empty());
}

TEST(DownbeatIndices, EveryNthBeatFromTheBeatNearestTheDownbeat) {
  const std::vector<double> beats = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5};
  EXPECT_EQ(DownbeatIndices(beats, 0.0, 4), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(DownbeatIndices(beats, 1.45, 4), (std::vector<int>{2, 6}));    // nearest: beat 2
  EXPECT_EQ(DownbeatIndices(beats, 9.0, 3), (std::vector<int>{2, 5, 8}));  // past the end: last
  EXPECT_TRUE(DownbeatIndices(beats, 0.0, 0).empty());
  EXPECT_TRUE(DownbeatIndices({}, 0.0, 4).empty());
}

TEST(BeatSyncSettings, InvalidValuesNameTheirKey) {
  PipelineSettings settings;
  settings.music.emplace();
  settings.music->path = "/music/click.wav";
  ASSERT_TRUE(ValidateSettings(settings).ok());
  PipelineSettings bad = settings;
  bad.music->bpm = 5.0;
  ASSERT_FALSE(ValidateSettings(bad).ok());
  EXPECT_NE(ValidateSettings(bad).error().message.find("music.bpm"), std::string::npos);
  bad = settings;
  bad.music->tempo_factor = 3.0;
  EXPECT_FALSE(ValidateSettings(bad).ok());
  bad = settings;
  bad.music->downbeat_s = -1.0;
  EXPECT_FALSE(ValidateSettings(bad).ok());
}

// ---- Loading ----------------------------------------------------------------------------------

struct MusicFiles {
  QTemporaryDir dir;
  tempo::testing::ClickTrack click;
  QString click_path;
  MusicFiles() {
    QDir(dir.path()).mkpath(QStringLiteral("music"));
    click_path = dir.filePath(QStringLiteral("music/click120.wav"));
    EXPECT_TRUE(tempo::testing::WriteAudio(click_path.toStdString(),
                                           tempo::testing::RenderClickTrack(click),
                                           click.sample_rate_hz, "wav"));
  }
};

// The tracked beat nearest to `t` (seconds).
double NearestBeat(const std::vector<double>& beats, double t) {
  double best = 1e9;
  for (const double b : beats) best = std::abs(b - t) < std::abs(best - t) ? b : best;
  return best;
}

TEST(MusicLoader, ClickTrackTempoWithinOnePercentAndBeatsOnTheClicks) {
  MusicFiles files;
  MusicSettings music;
  music.path = files.click_path.toStdString();
  std::vector<double> progress;
  std::atomic<bool> cancel{false};
  Result<MusicData> data =
      LoadMusicData(music, TaskContext(&cancel, [&](double f) { progress.push_back(f); }));
  ASSERT_TRUE(data.ok()) << data.error().Format();
  EXPECT_NEAR(data->duration_s, files.click.duration_s, 1e-3);
  EXPECT_EQ(data->sample_rate_hz, 44100.0);
  const tempo::TempoAnalysis& tempo = data->analysis->tempo;
  EXPECT_NEAR(tempo.bpm, files.click.bpm, files.click.bpm * 0.01);
  const std::vector<double> clicks = tempo::testing::ClickBeatTimes(files.click);
  ASSERT_GE(tempo.beat_times_s.size(), clicks.size() - 2);
  for (const double beat : tempo.beat_times_s) {
    EXPECT_LT(std::abs(beat - NearestBeat(clicks, beat)), 1.0 / kFps) << "beat at " << beat;
  }
  ASSERT_FALSE(progress.empty());
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  // The waveform has the clicks' loudness where they are and silence between them.
  EXPECT_GT(data->peaks.Range(clicks[3], clicks[3] + 0.01).second, 0.3F);
  const auto [lo, hi] = data->peaks.Range(clicks[3] + 0.1, clicks[3] + 0.3);
  EXPECT_EQ(lo, 0.0F);
  EXPECT_EQ(hi, 0.0F);
  // The same analysis as the CLI's (AnalyzeMusic reads the file itself).
  Result<tempo::TempoAnalysis> cli = AnalyzeMusic(music, std::nullopt);
  ASSERT_TRUE(cli.ok());
  EXPECT_EQ(cli->beat_times_s, tempo.beat_times_s);
  EXPECT_EQ(cli->bpm, tempo.bpm);
  // Cancelled before it starts: a cancelled error, no result.
  cancel.store(true);
  Result<MusicData> cancelled = LoadMusicData(music, TaskContext(&cancel, {}));
  ASSERT_FALSE(cancelled.ok());
  EXPECT_TRUE(IsCancelledError(cancelled.error()));
}

TEST(MusicLoader, MissingShortOrCorruptFilesAreErrorsNamingTheFile) {
  MusicFiles files;
  MusicSettings music;
  music.path = files.dir.filePath(QStringLiteral("nope.wav")).toStdString();
  Result<MusicData> missing = LoadMusicData(music);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().Format().find("nope.wav"), std::string::npos);
  const QString corrupt = test::WriteTempFile(QStringLiteral("broken.wav"), "RIFF0000WAVEjunk");
  music.path = corrupt.toStdString();
  Result<MusicData> broken = LoadMusicData(music);
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().Format().find("broken.wav"), std::string::npos)
      << broken.error().Format();
  tempo::testing::ClickTrack short_track;
  short_track.duration_s = 2.0;
  const QString short_path = files.dir.filePath(QStringLiteral("short.wav"));
  ASSERT_TRUE(tempo::testing::WriteAudio(short_path.toStdString(),
                                         tempo::testing::RenderClickTrack(short_track),
                                         short_track.sample_rate_hz, "wav"));
  music.path = short_path.toStdString();
  Result<MusicData> too_short = LoadMusicData(music);
  ASSERT_FALSE(too_short.ok());
  EXPECT_NE(too_short.error().Format().find("short.wav"), std::string::npos)
      << too_short.error().Format();
}

// ---- Controller, track and inspector ------------------------------------------------------------

struct MusicViews {
  Document document;
  Inspector inspector;
  TimelineView timeline;
  MusicTrack track{&timeline};
  MusicController music{&document, nullptr, &inspector, &track};

  MusicViews() {
    timeline.resize(1200, 160);
    TimelineData data;
    data.frame_rate_hz = kFps;
    TimelineTrack take;
    take.name = "take";
    take.frame_count = static_cast<int>(20.0 * kFps);
    data.tracks.push_back(take);
    timeline.SetData(data);
    track.resize(1200, track.sizeHint().height());
  }
  bool WaitReady(int timeout_ms = 60000) {
    return test::WaitUntil([&] { return !music.busy(); }, timeout_ms);
  }
};

TEST(MusicController, LoadShowsTempoWaveformAndBeatMarkersAtTheClicks) {
  MusicFiles files;
  MusicViews v;
  QSignalSpy ready(&v.music, &MusicController::musicReady);
  QSignalSpy busy(&v.music, &MusicController::busyChanged);
  ASSERT_TRUE(v.music.LoadFile(files.click_path));
  EXPECT_TRUE(v.music.busy());
  ASSERT_TRUE(v.WaitReady());
  ASSERT_EQ(ready.count(), 1);
  EXPECT_GE(busy.count(), 2);
  ASSERT_TRUE(v.document.music() != nullptr);
  ASSERT_TRUE(v.document.settings().music.has_value());
  EXPECT_EQ(v.document.settings().music->path, files.click_path.toStdString());
  EXPECT_TRUE(v.document.undo_stack()->canUndo());
  // Inspector: the tempo read-out.
  auto* tempo_label = v.inspector.findChild<QLabel*>(QStringLiteral("beat_sync.tempo"));
  ASSERT_NE(tempo_label, nullptr);
  const double bpm = v.document.music()->analysis->tempo.bpm;
  EXPECT_NEAR(bpm, 120.0, 1.2);
  EXPECT_TRUE(tempo_label->text().startsWith(QString::number(bpm, 'f', 2)))
      << tempo_label->text().toStdString();

  // Track: visible, a marker at every click within one frame, downbeats every 4th beat.
  EXPECT_FALSE(v.track.isHidden());
  const std::vector<double> clicks = tempo::testing::ClickBeatTimes(files.click);
  const std::vector<double>& beats = v.document.music()->analysis->tempo.beat_times_s;
  for (const double click : clicks) {
    const int beat = v.track.BeatAt(v.track.TimeToX(click), v.timeline.pixels_per_frame());
    ASSERT_GE(beat, 0) << "no beat marker within a frame of the click at " << click;
    EXPECT_LT(std::abs(beats[static_cast<size_t>(beat)] - click), 1.0 / kFps);
  }
  ASSERT_GE(v.track.downbeats().size(), 2U);
  EXPECT_EQ(v.track.downbeats()[1] - v.track.downbeats()[0], 4);

  // The painted track: the downbeat colour at a downbeat's column, the waveform at a click.
  const QImage image = v.track.grab().toImage();
  const double downbeat_t = beats[static_cast<size_t>(v.track.downbeats()[1])];
  const int x = static_cast<int>(std::round(v.track.TimeToX(downbeat_t)));
  const QColor line = image.pixelColor(x, image.height() / 2 - 20);
  EXPECT_GT(line.red(), 200);
  EXPECT_GT(line.green(), 150);
  EXPECT_LT(line.blue(), 120);

  // Undo removes the music (track hidden), redo brings it back without decoding again.
  v.document.undo_stack()->undo();
  EXPECT_FALSE(v.document.settings().music.has_value());
  EXPECT_EQ(v.document.music(), nullptr);
  EXPECT_TRUE(v.track.isHidden());
  v.document.undo_stack()->redo();
  EXPECT_FALSE(v.music.busy());
  ASSERT_NE(v.document.music(), nullptr);

  // A manual tempo re-tracks the beats at it; the read-out follows.
  PipelineSettings settings = v.document.settings();
  settings.music->bpm = 60.0;
  v.document.SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(v.music.busy());
  ASSERT_TRUE(v.WaitReady());
  EXPECT_NEAR(v.document.music()->analysis->tempo.bpm, 60.0, 0.6);
  EXPECT_TRUE(tempo_label->text().startsWith(QStringLiteral("60")))
      << tempo_label->text().toStdString();

  v.music.RemoveMusic();
  EXPECT_FALSE(v.document.settings().music.has_value());
  EXPECT_TRUE(v.track.isHidden());
}

TEST(MusicController, CorruptFileReportsAnErrorNamingItAndChangesNothing) {
  MusicViews v;
  const QString corrupt = test::WriteTempFile(QStringLiteral("corrupt_song.ogg"),
                                              QByteArray("OggS") + QByteArray(4000, '\x7f'));
  QSignalSpy errors(&v.music, &MusicController::errorOccurred);
  ASSERT_TRUE(v.music.LoadFile(corrupt));
  ASSERT_TRUE(v.WaitReady());
  ASSERT_EQ(errors.count(), 1);
  const QString message = errors.front().at(1).toString();
  EXPECT_TRUE(message.contains(QStringLiteral("corrupt_song.ogg"))) << message.toStdString();
  EXPECT_FALSE(v.document.settings().music.has_value());
  EXPECT_EQ(v.document.music(), nullptr);
  EXPECT_FALSE(v.document.undo_stack()->canUndo());
  EXPECT_TRUE(v.track.isHidden());
}

TEST(MusicController, CancelKeepsThePreviousMusic) {
  MusicFiles files;
  MusicViews v;
  QSignalSpy status(&v.music, &MusicController::statusMessage);
  QSignalSpy ready(&v.music, &MusicController::musicReady);
  std::unique_ptr<QWidget> face(v.music.CreateStatusWidget(nullptr));
  auto* cancel = face->findChild<QToolButton*>(QStringLiteral("musicCancel"));
  ASSERT_NE(cancel, nullptr);
  EXPECT_TRUE(face->isHidden()) << "the status face shows only while music is analysed";
  ASSERT_TRUE(v.music.LoadFile(files.click_path));
  EXPECT_TRUE(v.music.busy());
  EXPECT_TRUE(face->isVisible());
  // The result reaches the UI thread only through its event loop: Cancel before any event is
  // processed always stops the load, however fast the worker was.
  cancel->click();
  EXPECT_FALSE(v.music.busy()) << "Cancel takes effect at once; the worker finishes unseen";
  EXPECT_FALSE(face->isVisible());
  bool said = false;
  for (const QList<QVariant>& args : status) said |= args.at(0).toString().contains("cancelled");
  EXPECT_TRUE(said);
  // The dropped job's result never arrives, however long we wait.
  test::Pump(1500);
  EXPECT_EQ(ready.count(), 0);
  EXPECT_EQ(v.document.music(), nullptr);
  EXPECT_FALSE(v.document.settings().music.has_value());
  EXPECT_FALSE(v.document.undo_stack()->canUndo());
  // The next load goes through.
  ASSERT_TRUE(v.music.LoadFile(files.click_path));
  ASSERT_TRUE(v.WaitReady());
  EXPECT_EQ(ready.count(), 1);
  EXPECT_NE(v.document.music(), nullptr);
  EXPECT_TRUE(v.document.settings().music.has_value());
}

// ---- The editor with the real pipeline --------------------------------------------------------

bool WaitIdle(MainWindow& window, MusicController& music) {
  return test::WaitUntil(
      [&] {
        const auto& result = window.document()->result();
        return !music.busy() && window.recompute()->idle() && result != nullptr &&
               result->has_dance();
      },
      180000);
}

TEST(MusicEditor, BeatSyncedDanceHasItsSeamsOnTheClicksAndEqualsTheProjectPipeline) {
  MusicFiles files;
  MainWindow window(test::QuietWindowOptions());
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  auto* music = window.findChild<MusicController*>(QStringLiteral("musicController"));
  ASSERT_NE(music, nullptr);
  ASSERT_TRUE(WaitIdle(window, *music));
  ASSERT_FALSE(window.document()->result()->beat_plan.has_value());
  ASSERT_TRUE(music->LoadFile(files.click_path));
  ASSERT_TRUE(WaitIdle(window, *music));
  ASSERT_TRUE(
      test::WaitUntil([&] { return window.document()->result()->beat_plan.has_value(); }, 180000));
  ASSERT_TRUE(WaitIdle(window, *music));
  const PipelineResult& result = *window.document()->result();
  const BeatSyncPlan& plan = *result.beat_plan;
  const Dance& dance = *result.dance;
  // As long as the music; every seam on the plan's grid, and on a click within one frame.
  EXPECT_EQ(dance.clip.frame_count(), static_cast<int>(std::lround(files.click.duration_s * kFps)));
  EXPECT_EQ(dance.seams, plan.seams);
  ASSERT_GE(dance.seams.size(), 5U);
  const std::vector<double> clicks = tempo::testing::ClickBeatTimes(files.click);
  for (const int seam : dance.seams) {
    const double t = seam / kFps;
    EXPECT_LE(std::abs(t - NearestBeat(clicks, t)), 1.0 / kFps + 1e-9) << "seam at frame " << seam;
  }
  // The plan's beats per pattern is shown in the inspector; the dance equals RunProject's.
  auto* tempo_label = window.findChild<QLabel*>(QStringLiteral("beat_sync.tempo"));
  ASSERT_NE(tempo_label, nullptr);
  EXPECT_TRUE(tempo_label->text().contains(
      QStringLiteral("%1 beats / pattern").arg(plan.beats_per_pattern)))
      << tempo_label->text().toStdString();
  Project project = DocumentToProject(*window.document());
  project.takes[0].path = "sample.bvh";  // the generated take has no file; the clip is given
  std::vector<Clip> takes = {*window.document()->takes()[0].clip};
  Result<ProjectRun> run = RunProjectWithTakes(project, std::move(takes));
  ASSERT_TRUE(run.ok()) << run.error().Format();
  ASSERT_TRUE(run->beat_plan.has_value());
  EXPECT_EQ(run->dance.seams, dance.seams);
  EXPECT_EQ(run->dance.walk.patterns, dance.walk.patterns);
  EXPECT_TRUE(run->dance.clip.values == dance.clip.values);

  // Beats per pattern set to 2: the recompute lays a new grid of 2 beats (30 frames).
  PipelineSettings settings = window.document()->settings();
  settings.music->beats_per_pattern = 2;
  window.document()->SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(test::WaitUntil(
      [&] {
        const auto& r = window.document()->result();
        return window.recompute()->idle() && r && r->beat_plan &&
               r->beat_plan->beats_per_pattern == 2;
      },
      180000));
  const std::vector<int>& seams = window.document()->result()->dance->seams;
  for (size_t i = 1; i < seams.size(); ++i) EXPECT_NEAR(seams[i] - seams[i - 1], 30, 1);

  // Beat sync off: the music stays (track, playback) but the dance no longer follows it.
  settings.music->beat_sync = false;
  window.document()->SetSettings(settings, PipelineStage::kSynthesis);
  ASSERT_TRUE(test::WaitUntil(
      [&] {
        const auto& r = window.document()->result();
        return window.recompute()->idle() && r && r->has_dance() && !r->beat_plan;
      },
      180000));
  EXPECT_NE(window.document()->music(), nullptr);
}

TEST(MusicEditor, ProjectRoundTripKeepsTheMusicAndItsSettings) {
  MusicFiles files;
  MainWindow window(test::QuietWindowOptions());
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  auto* music = window.findChild<MusicController*>(QStringLiteral("musicController"));
  auto* projects = window.findChild<ProjectController*>();
  ASSERT_NE(music, nullptr);
  ASSERT_NE(projects, nullptr);
  projects->SetRecoveryDir(files.dir.filePath(QStringLiteral("recovery")));
  ASSERT_TRUE(music->LoadFile(files.click_path));
  ASSERT_TRUE(WaitIdle(window, *music));
  PipelineSettings settings = window.document()->settings();
  settings.music->beat_locked = true;
  settings.music->beats_per_pattern = 4;
  settings.music->downbeat_s = 1.0;
  settings.music->tempo_factor = 1.0;
  window.document()->SetSettings(settings, PipelineStage::kSynthesis);
  const MusicSettings before = *window.document()->settings().music;
  const QString path = files.dir.filePath(QStringLiteral("dance.choros"));
  ASSERT_TRUE(projects->SaveAs(path));
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray text = file.readAll();
  EXPECT_TRUE(text.contains("\"music/click120.wav\"")) << text.toStdString();  // relative
  EXPECT_TRUE(text.contains("\"beat_sync\": true")) << text.toStdString();

  projects->hooks().ask_save_changes = [] { return ProjectController::SaveChoice::kDiscard; };
  ASSERT_TRUE(projects->NewProject());
  EXPECT_FALSE(window.document()->settings().music.has_value());
  EXPECT_EQ(window.document()->music(), nullptr);
  ASSERT_TRUE(test::OpenProjectAndWait(*projects, path));
  ASSERT_TRUE(window.document()->settings().music.has_value());
  const MusicSettings& after = *window.document()->settings().music;
  EXPECT_EQ(after.path, before.path);
  EXPECT_EQ(after.bpm, before.bpm);
  EXPECT_EQ(after.tempo_factor, before.tempo_factor);
  EXPECT_EQ(after.beats_per_pattern, 4);
  EXPECT_TRUE(after.beat_locked);
  EXPECT_EQ(after.downbeat_s, 1.0);
  EXPECT_TRUE(after.beat_sync);
  // The controller decodes the project's music again: waveform and beats come back.
  ASSERT_TRUE(test::WaitUntil([&] { return window.document()->music() != nullptr; }, 60000));
  EXPECT_EQ(window.document()->music()->path, files.click_path.toStdString());
  auto* inspector = window.findChild<Inspector*>();
  ASSERT_NE(inspector, nullptr);
  ASSERT_TRUE(inspector->settings().music.has_value());
  EXPECT_TRUE(inspector->settings().music->beat_locked);
  EXPECT_EQ(inspector->settings().music->downbeat_s, 1.0);
}

TEST(MusicEditor, PlaybackWithoutAnAudioDeviceStaysSilentAndKeepsPlaying) {
  MusicFiles files;
  MainWindow window(test::QuietWindowOptions());
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  auto* music = window.findChild<MusicController*>(QStringLiteral("musicController"));
  auto* player = window.findChild<MusicPlayer*>(QStringLiteral("musicPlayer"));
  ASSERT_NE(music, nullptr);
  ASSERT_NE(player, nullptr);
  ASSERT_TRUE(music->LoadFile(files.click_path));
  ASSERT_TRUE(WaitIdle(window, *music));
  window.document()->SetViewSource(ViewSource::kDance);
  window.document()->SetCurrentFrame(45);
  EXPECT_EQ(player->TargetPositionMs(), 1500);
  QSignalSpy status(player, &MusicPlayer::statusMessage);
  window.playback()->Play();
  ASSERT_TRUE(test::WaitUntil([&] { return window.document()->current_frame() > 60; }, 10000));
  window.playback()->Pause();
  EXPECT_FALSE(player->sounding());
  if (!player->audio_available()) {
    // Told once, not per frame.
    ASSERT_EQ(status.count(), 1);
    EXPECT_TRUE(status.front().at(0).toString().contains(QStringLiteral("No audio output")));
  }
  // Mute is a toggle in the Playback menu either way.
  player->mute_action()->trigger();
  EXPECT_TRUE(player->mute_action()->isChecked());
}

TEST(MusicEditor, DroppingAnAudioFileLoadsItAsMusicBesideTheTake) {
  MusicFiles files;
  MainWindow window(test::QuietWindowOptions());
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  auto* music = window.findChild<MusicController*>(QStringLiteral("musicController"));
  ASSERT_NE(music, nullptr);
  QMimeData data;
  data.setUrls({QUrl::fromLocalFile(files.click_path)});
  QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  ASSERT_TRUE(WaitIdle(window, *music));
  EXPECT_EQ(window.document()->takes().size(), 1U);  // the take stays
  ASSERT_TRUE(window.document()->settings().music.has_value());
  EXPECT_EQ(window.document()->settings().music->path, files.click_path.toStdString());
  ASSERT_NE(window.document()->music(), nullptr);
  // File > Load Music and Remove Music are in the File menu; Remove empties it again.
  QMenu* file = window.menuBar()->actions().front()->menu();
  EXPECT_TRUE(file->actions().contains(music->load_action()));
  EXPECT_TRUE(file->actions().contains(music->remove_action()));
  music->remove_action()->trigger();
  EXPECT_FALSE(window.document()->settings().music.has_value());
  EXPECT_EQ(window.document()->music(), nullptr);
}

TEST(MusicEditor, ScreenshotOfTheTimelineWithWaveformAndBeats) {
  MusicFiles files;
  MainWindow window(test::QuietWindowOptions());
  window.resize(1500, 950);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  auto* music = window.findChild<MusicController*>(QStringLiteral("musicController"));
  ASSERT_NE(music, nullptr);
  ASSERT_TRUE(music->LoadFile(files.click_path));
  ASSERT_TRUE(WaitIdle(window, *music));
  ASSERT_TRUE(
      test::WaitUntil([&] { return window.document()->result()->beat_plan.has_value(); }, 180000));
  window.document()->SetViewSource(ViewSource::kDance);
  window.document()->SetCurrentFrame(100);
  test::Pump(200);
  auto* track = window.findChild<MusicTrack*>();
  ASSERT_NE(track, nullptr);
  ASSERT_TRUE(track->isVisible());
  QWidget* panel = track->parentWidget();
  const QString path =
      test::SaveScreenshot(panel->grab().toImage(), QStringLiteral("music_timeline"));
  test::SaveScreenshot(window.GrabImage(), QStringLiteral("music_window"));
  auto* inspector = window.findChild<Inspector*>();
  ASSERT_NE(inspector, nullptr);
  inspector->ensureWidgetVisible(inspector->Group(SettingGroup::kBeatSync));
  test::Pump(100);
  test::SaveScreenshot(inspector->grab().toImage(), QStringLiteral("music_inspector"));
  EXPECT_FALSE(QImage(path).isNull());
}
// The Tempo line of the inspector at the default size: whole (it was cut at "stretch"), and in
// Greek after a live switch, with a decimal comma (it stayed English with a decimal point).
TEST(MusicEditor, TempoLineIsWholeAndFollowsTheLanguage) {
  MusicFiles files;
  ASSERT_EQ(InstallTranslator(QStringLiteral("en")), QStringLiteral("en"));
  MainWindow window(test::QuietWindowOptions());
  window.resize(1600, 1000);
  window.show();
  ASSERT_TRUE(window.OpenInitial(QString()));
  auto* music = window.findChild<MusicController*>(QStringLiteral("musicController"));
  ASSERT_NE(music, nullptr);
  ASSERT_TRUE(music->LoadFile(files.click_path));
  ASSERT_TRUE(WaitIdle(window, *music));
  ASSERT_TRUE(
      test::WaitUntil([&] { return window.document()->result()->beat_plan.has_value(); }, 180000));
  ASSERT_TRUE(WaitIdle(window, *music));
  auto* inspector = window.findChild<Inspector*>();
  auto* tempo_label = window.findChild<QLabel*>(QStringLiteral("beat_sync.tempo"));
  ASSERT_NE(inspector, nullptr);
  ASSERT_NE(tempo_label, nullptr);
  const auto expect_whole = [&](const char* when) {
    inspector->ensureWidgetVisible(inspector->Group(SettingGroup::kBeatSync));
    test::Pump(200);
    const int needed = tempo_label->heightForWidth(tempo_label->contentsRect().width());
    EXPECT_LE(needed, tempo_label->contentsRect().height())
        << when << ": " << tempo_label->text().toStdString();
    // Each line fits the label's width once wrapped (no word wider than the label).
    EXPECT_LE(tempo_label->minimumSizeHint().width(), tempo_label->width()) << when;
  };
  const double bpm = window.document()->music()->analysis->tempo.bpm;
  ASSERT_TRUE(tempo_label->text().contains(QStringLiteral("stretch")))
      << tempo_label->text().toStdString();
  expect_whole("English");
  test::SaveScreenshot(inspector->grab().toImage(), QStringLiteral("music_tempo_line_english"));

  SwitchLanguage(QStringLiteral("el"));
  test::Pump(300);
  const QString greek = tempo_label->text();
  EXPECT_TRUE(greek.startsWith(QLocale(QStringLiteral("el")).toString(bpm, 'f', 2)))
      << greek.toStdString();
  EXPECT_TRUE(greek.contains(QStringLiteral("επιμήκυνση"))) << greek.toStdString();
  EXPECT_FALSE(greek.contains(QStringLiteral("stretch"))) << greek.toStdString();
  EXPECT_FALSE(greek.contains(QStringLiteral("confidence"))) << greek.toStdString();
  expect_whole("Greek");
  test::SaveScreenshot(inspector->grab().toImage(), QStringLiteral("music_tempo_line_greek"));
  SwitchLanguage(QStringLiteral("en"));
  test::Pump(300);
  EXPECT_TRUE(tempo_label->text().startsWith(QString::number(bpm, 'f', 2)))
      << tempo_label->text().toStdString();
  QSettings().remove(QLatin1String(kLanguageSettingKey));
}

}  // namespace
}  // namespace choros::ui
