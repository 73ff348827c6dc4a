// Application-level setup shared by the editor executable and the UI tests: organisation names for
// QSettings, the resources of the static choros_ui library, and the dark Fusion look animators know
// from DCC tools.
#pragma once

#include <QSize>
#include <QString>

class QApplication;

namespace choros::ui {

class MainWindow;

void InitEditorApplication(QApplication& app);

struct ScreenshotOptions {
  QString output_path;
  QString input_path;  // empty = the built-in sample
  int frame = -1;      // -1 = a frame in the middle of the displayed clip
  QSize size{1600, 1000};
  int timeout_ms = 600000;
  QString character_path;  // a character to show the dance on (File > Load Character); "" = none
};

// Opens, loads, waits for the pipeline to finish, shows the dance when there is one (on the
// character when one is given, once it is retargeted), renders the frame and saves the whole
// window. Returns the process exit code (0 on success; messages on
// stderr otherwise).
int RunScreenshot(const ScreenshotOptions& options);

// Spins the event loop until the window's pipeline is idle or `timeout_ms` passed; true when idle.
bool WaitForPipeline(MainWindow& window, int timeout_ms);

}  // namespace choros::ui
