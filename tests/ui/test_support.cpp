#include "tests/ui/test_support.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEvent>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>
#include <cmath>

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
  const std::vector<Channel> root = {Channel::kXposition, Channel::kYposition,
                                     Channel::kZposition, Channel::kZrotation,
                                     Channel::kXrotation, Channel::kYrotation};
  const std::vector<Channel> rot = {Channel::kZrotation, Channel::kXrotation,
                                    Channel::kYrotation};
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
}  // namespace

void StartEventTiming() {
  g_slowest = {};
  g_timing = true;
}

SlowestEvent StopEventTiming() {
  g_timing = false;
  return g_slowest;
}

void RecordEvent(qint64 ns, const QObject* receiver, const QEvent* event) {
  if (g_timing && event->type() == QEvent::Paint && ns / 1000000 > g_slowest.paint_ms) {
    g_slowest.paint_ms = ns / 1000000;
    g_slowest.paint_what = QString::fromLatin1(receiver->metaObject()->className());
  }
  if (!g_timing || event->type() == QEvent::Paint || ns / 1000000 <= g_slowest.ms) return;
  g_slowest.ms = ns / 1000000;
  g_slowest.what = QStringLiteral("event %1 -> %2(%3)")
                       .arg(static_cast<int>(event->type()))
                       .arg(QString::fromLatin1(receiver->metaObject()->className()),
                            receiver->objectName());
}

QString SaveScreenshot(const QImage& image, const QString& name) {
  QString dir = qEnvironmentVariable("CHOROS_TEST_OUTPUT_DIR");
  if (dir.isEmpty()) dir = QStringLiteral(CHOROS_BINARY_DIR "/ui_screenshots");
  QDir().mkpath(dir);
  const QString path = QDir(dir).filePath(name + QStringLiteral(".png"));
  EXPECT_TRUE(image.save(path)) << path.toStdString();
  return path;
}

}  // namespace choros::ui::test
