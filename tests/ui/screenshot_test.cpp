// `choros --screenshot`: the real executable in a child process, with and without OpenGL.
#include <gtest/gtest.h>

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>

#include "tests/ui/test_support.h"

namespace choros::ui {
namespace {

struct ChildRun {
  int exit_code = -1;
  QString stderr_text;
};

ChildRun RunChoros(const QStringList& arguments, bool offscreen) {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  if (offscreen) env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  process.setProcessEnvironment(env);
  process.start(QStringLiteral(CHOROS_BINARY_DIR "/bin/choros"), arguments);
  EXPECT_TRUE(process.waitForStarted(10000));
  EXPECT_TRUE(process.waitForFinished(170000));
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromLocal8Bit(process.readAllStandardError())};
}

QString OutputPath(const QString& name) {
  // SaveScreenshot picks the folder; reuse it by saving a placeholder first.
  QImage placeholder(1, 1, QImage::Format_RGB32);
  const QString path = test::SaveScreenshot(placeholder, name);
  QFile::remove(path);
  return path;
}

TEST(Screenshot, RendersTheSampleDanceAndExitsZero) {
  const QString out = OutputPath(QStringLiteral("choros_screenshot"));
  const ChildRun run =
      RunChoros({QStringLiteral("--screenshot"), out, QStringLiteral("--size"),
                 QStringLiteral("1280x800"), QStringLiteral("--frame"), QStringLiteral("40")},
                false);
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text.toStdString();
  const QImage image(out);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(1280, 800));
}

TEST(Screenshot, WithoutOpenGlTheWindowStillRendersWithAMessage) {
  const QString out = OutputPath(QStringLiteral("choros_screenshot_offscreen"));
  const ChildRun run = RunChoros(
      {QStringLiteral("--screenshot"), out, QStringLiteral("--size"), QStringLiteral("1000x700")},
      true);
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text.toStdString();
  EXPECT_FALSE(QImage(out).isNull());
}

TEST(Screenshot, BadFileExitsNonZeroNamingTheFile) {
  const QString bad = test::WriteTempFile(QStringLiteral("not_a_take.bvh"), "HIERARCHY\nROOT\n");
  const QString out = OutputPath(QStringLiteral("never_written"));
  const ChildRun run = RunChoros({QStringLiteral("--screenshot"), out, bad}, true);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(run.stderr_text.contains(QStringLiteral("not_a_take.bvh")))
      << run.stderr_text.toStdString();
  EXPECT_FALSE(QFileInfo::exists(out));
}

TEST(Screenshot, RejectsMalformedSize) {
  const ChildRun run = RunChoros({QStringLiteral("--screenshot"), QStringLiteral("/tmp/x.png"),
                                  QStringLiteral("--size"), QStringLiteral("huge")},
                                 true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.stderr_text.contains(QStringLiteral("--size"))) << run.stderr_text.toStdString();
}

}  // namespace
}  // namespace choros::ui
