#include "tests/ui/test_support.h"
#include "core/project/staged_pipeline.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEvent>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "ui/controllers/file_controller.h"
#include "ui/controllers/project_controller.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"

namespace choros::ui::test {

std::shared_ptr<const Clip> MakeSwingClip(int frames, double fps, const std::string& name) {
  Clip clip;
  clip.name = name;
  clip.frame_rate_hz = fps;
  auto add = [&](const std::string& joint_name, int parent, Eigen::Vector3d offset,
                 std::vector<Channel> channels, bool end_site = false) {
    Joint joint;
    joint.name = joint_name;
    joint.parent = parent;
    joint.offset = offset;
    joint.channels = std::move(channels);
    joint.end_site = end_site;
    clip.skeleton.joints.push_back(joint);
  };
  const std::vector<Channel> root = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                                     Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
  const std::vector<Channel> rot = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
  add("Hips", -1, {0, 90, 0}, root);
  add("Spine", 0, {0, 50, 0}, rot);
  add("Head", 1, {0, 20, 0}, {}, true);
  add("LeftArm", 1, {20, 0, 0}, rot);
  add("LeftHand", 3, {40, 0, 0}, {}, true);
  add("RightArm", 1, {-20, 0, 0}, rot);
  add("RightHand", 5, {-40, 0, 0}, {}, true);
  add("LeftLeg", 0, {10, 0, 0}, rot);
  add("LeftFoot", 7, {0, -90, 0}, {}, true);
  add("RightLeg", 0, {-10, 0, 0}, rot);
  add("RightFoot", 9, {0, -90, 0}, {}, true);
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Zero(frames, clip.skeleton.channel_count());
  for (int f = 0; f < frames; ++f) {
    const double phase = 2.0 * M_PI * f / (fps * 1.2);
    clip.values(f, 0) = 30.0 * std::sin(phase * 0.25);
    clip.values(f, 1) = 90.0 + 3.0 * std::sin(2 * phase);
    clip.values(f, 2) = f * 0.5;
    clip.values(f, 5) = 20.0 * std::sin(phase * 0.5);  // yaw
    for (int arm : {3, 5}) {
      const int column = clip.skeleton.joints[static_cast<size_t>(arm)].first_channel;
      clip.values(f, column) = 45.0 * std::sin(phase + arm);
    }
    for (int leg : {7, 9}) {
      const int column = clip.skeleton.joints[static_cast<size_t>(leg)].first_channel + 1;
      clip.values(f, column) = 25.0 * std::sin(phase + leg);
    }
  }
  return std::make_shared<const Clip>(std::move(clip));
}

QString WriteTempFile(const QString& file_name, const QByteArray& text) {
  static QTemporaryDir dir;
  const QString path = dir.filePath(file_name);
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
  file.write(text);
  return path;
}

QByteArray SmallBvh(int frames) {
  QByteArray text =
      "HIERARCHY\n"
      "ROOT Hips\n"
      "{\n"
      "  OFFSET 0 0 0\n"
      "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "  JOINT Spine\n"
      "  {\n"
      "    OFFSET 0 10 0\n"
      "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "    End Site\n"
      "    {\n"
      "      OFFSET 0 10 0\n"
      "    }\n"
      "  }\n"
      "}\n"
      "MOTION\n";
  text += "Frames: " + QByteArray::number(frames) + "\n";
  text += "Frame Time: 0.0333333\n";
  for (int f = 0; f < frames; ++f) {
    text += "0 90 " + QByteArray::number(f) + " 0 0 0 " + QByteArray::number(f % 30) + " 0 0\n";
  }
  return text;
}

bool WaitUntil(const std::function<bool()>& condition, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (!condition() && clock.elapsed() < timeout_ms) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  return condition();
}

void Pump(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
}

namespace {
bool g_timing = false;
SlowestEvent g_slowest;
std::vector<std::pair<qint64, QString>> g_slow;            // (ms, what)
std::map<QString, std::pair<qint64, int>> g_paint_totals;  // class -> (ns, paints)
constexpr qint64 kSlowEventMs = 20;
qint64 g_event_ns = 0;

QString Describe(const QObject* receiver, const QEvent* event) {
  return QStringLiteral("event %1 -> %2(%3)")
      .arg(static_cast<int>(event->type()))
      .arg(QString::fromLatin1(receiver->metaObject()->className()), receiver->objectName());
}
}  // namespace

void StartEventTiming() {
  g_slowest = {};
  g_slow.clear();
  g_paint_totals.clear();
  g_event_ns = 0;
  g_timing = true;
}

SlowestEvent StopEventTiming() {
  g_timing = false;
  std::stable_sort(g_slow.begin(), g_slow.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t i = 0; i < g_slow.size() && i < 10; ++i) {
    g_slowest.slow << QStringLiteral("%1 ms: %2").arg(g_slow[i].first).arg(g_slow[i].second);
  }
  std::vector<std::pair<QString, std::pair<qint64, int>>> totals(g_paint_totals.begin(),
                                                                 g_paint_totals.end());
  std::stable_sort(totals.begin(), totals.end(),
                   [](const auto& a, const auto& b) { return a.second.first > b.second.first; });
  for (const auto& [name, total] : totals) {
    g_slowest.paint_totals << QStringLiteral("%1 %2 ms / %3 paints")
                                  .arg(name)
                                  .arg(total.first / 1000000)
                                  .arg(total.second);
  }
  return g_slowest;
}

qint64 EventTimeNs() { return g_event_ns; }

void RecordEvent(qint64 ns, const QObject* receiver, const QEvent* event) {
  if (!g_timing) return;
  const qint64 ms = ns / 1000000;
  if (event->type() != QEvent::Paint) g_event_ns += ns;  // paints nest in window updates
  if (event->type() == QEvent::Paint) {
    auto& total = g_paint_totals[QString::fromLatin1(receiver->metaObject()->className())];
    total.first += ns;
    ++total.second;
    if (ms > g_slowest.paint_ms) {
      g_slowest.paint_ms = ms;
      g_slowest.paint_what = QString::fromLatin1(receiver->metaObject()->className());
    }
    return;
  }
  if (ms >= kSlowEventMs) g_slow.emplace_back(ms, Describe(receiver, event));
  if (ms <= g_slowest.ms) return;
  g_slowest.ms = ms;
  g_slowest.what = Describe(receiver, event);
}

QString SaveScreenshot(const QImage& image, const QString& name) {
  QString dir = qEnvironmentVariable("CHOROS_TEST_OUTPUT_DIR");
  if (dir.isEmpty()) dir = QStringLiteral(CHOROS_BINARY_DIR "/ui_screenshots");
  QDir().mkpath(dir);
  const QString path = QDir(dir).filePath(name + QStringLiteral(".png"));
  EXPECT_TRUE(image.save(path)) << path.toStdString();
  return path;
}

MainWindowOptions QuietWindowOptions() {
  MainWindowOptions options;
  options.restore_layout = false;
  options.error_dialogs = false;
  return options;
}

bool WaitForDance(MainWindow& window, int timeout_ms) {
  return WaitUntil(
      [&] {
        const auto& result = window.document()->result();
        return window.recompute()->idle() && result != nullptr && result->has_dance();
      },
      timeout_ms);
}

bool WaitForLoads(MainWindow& window, int timeout_ms) {
  return WaitUntil([&] { return !window.files()->loading(); }, timeout_ms);
}

bool OpenAndWait(MainWindow& window, const QString& path, bool add, int timeout_ms) {
  FileController* files = window.files();
  std::optional<bool> loaded;  // this path's loadFinished (a take's or a project's)
  const auto record = [&loaded, &path](const QString& file, bool ok) {
    if (file == path && !loaded.has_value()) loaded = ok;
  };
  const QMetaObject::Connection take_connection =
      QObject::connect(files, &FileController::loadFinished, record);
  const QMetaObject::Connection project_connection =
      QObject::connect(window.projects(), &ProjectController::loadFinished, record);
  const bool accepted = add ? files->AddTakeFile(path) : files->OpenFile(path);
  const bool finished = WaitForLoads(window, timeout_ms);
  QObject::disconnect(take_connection);
  QObject::disconnect(project_connection);
  EXPECT_TRUE(finished) << "loading " << path.toStdString() << " did not end";
  return accepted && finished && loaded.value_or(false);
}

bool WaitForProject(ProjectController& projects, int timeout_ms) {
  const bool idle = WaitUntil([&] { return !projects.loading(); }, timeout_ms);
  EXPECT_TRUE(idle) << "the project load did not end";
  return idle;
}

namespace {
// `start` (OpenProject, OfferRecovery) and the wait; true when `start` returned true and a load
// finished ok for `path` (any path when empty).
bool StartAndWait(ProjectController& projects, const QString& path,
                  const std::function<bool()>& start, int timeout_ms) {
  std::optional<bool> loaded;
  const QMetaObject::Connection connection = QObject::connect(
      &projects, &ProjectController::loadFinished, [&](const QString& file, bool ok) {
        if ((path.isEmpty() || file == path) && !loaded.has_value()) loaded = ok;
      });
  const bool accepted = start();
  const bool finished = WaitForProject(projects, timeout_ms);
  QObject::disconnect(connection);
  return accepted && finished && loaded.value_or(false);
}
}  // namespace

bool OpenProjectAndWait(ProjectController& projects, const QString& path, int timeout_ms) {
  return StartAndWait(
      projects, path, [&] { return projects.OpenProject(path); }, timeout_ms);
}

bool RecoverAndWait(ProjectController& projects, int timeout_ms) {
  return StartAndWait(
      projects, QString(), [&] { return projects.OfferRecovery(); }, timeout_ms);
}

}  // namespace choros::ui::test
