// choros: the desktop editor. `choros [FILE...]` opens FILE, a .choros project or a take (or the
// built-in sample dance), and adds further files as takes;
// `choros --screenshot OUT.png [--frame N] [--size WxH] [FILE]` renders one frame and exits;
// `--character CHARACTER` shows the dance on a rigged character (File > Load Character).
#include <QApplication>
#include <QCommandLineParser>
#include <cstdio>

#include "ui/controllers/character_controller.h"
#include "ui/editor_app.h"
#include "ui/main_window.h"

int main(int argc, char* argv[]) {
  QApplication app(argc, argv);
  choros::ui::InitEditorApplication(app);

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Segments a periodic dance into its motion patterns and synthesises new seamless dances."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      QStringLiteral("file"),
      QStringLiteral("A .choros project or a take (BVH, FBX, DAE, glTF) to open; further takes "
                     "are added. Default: the sample dance."),
      QStringLiteral("[FILE...]"));
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QStringLiteral("Render one frame of the window to OUT.png "
                                                     "after the pipeline finished, then exit."),
                                      QStringLiteral("OUT.png"));
  const QCommandLineOption frame(QStringLiteral("frame"),
                                 QStringLiteral("Frame to show (default: the middle)."),
                                 QStringLiteral("N"));
  const QCommandLineOption size(QStringLiteral("size"),
                                QStringLiteral("Window size for --screenshot (default 1600x1000)."),
                                QStringLiteral("WxH"));
  const QCommandLineOption character(QStringLiteral("character"),
                                     QStringLiteral("A rigged character (glTF/GLB, FBX, DAE, BVH) "
                                                    "to show the dance on."),
                                     QStringLiteral("CHARACTER"));
  parser.addOptions({screenshot, frame, size, character});
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  const QString file = files.isEmpty() ? QString() : files.first();

  if (parser.isSet(screenshot)) {
    choros::ui::ScreenshotOptions options;
    options.output_path = parser.value(screenshot);
    options.input_path = file;
    options.character_path = parser.value(character);
    if (parser.isSet(frame)) {
      bool ok = false;
      options.frame = parser.value(frame).toInt(&ok);
      if (!ok || options.frame < 0) {
        std::fprintf(stderr, "choros: --frame needs a frame number >= 0\n");
        return 2;
      }
    }
    if (parser.isSet(size)) {
      const QStringList parts = parser.value(size).split(QLatin1Char('x'));
      bool ok_w = false;
      bool ok_h = false;
      const int w = parts.size() == 2 ? parts[0].toInt(&ok_w) : 0;
      const int h = parts.size() == 2 ? parts[1].toInt(&ok_h) : 0;
      if (!ok_w || !ok_h || w < 200 || h < 150) {
        std::fprintf(stderr, "choros: --size needs WxH, at least 200x150 (e.g. 1600x1000)\n");
        return 2;
      }
      options.size = QSize(w, h);
    }
    return choros::ui::RunScreenshot(options);
  }

  choros::ui::MainWindow window;
  window.show();
  window.OpenInitial(files);
  if (parser.isSet(character)) window.characters()->LoadFile(parser.value(character));
  return QApplication::exec();
}
