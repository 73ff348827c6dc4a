// Helpers for the UI tests: small synthetic takes, files, event-loop waiting, screenshots.
#pragma once

#include <QEvent>
#include <QImage>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>

#include "core/motion/clip.h"
#include "ui/main_window.h"

namespace choros::ui {
class ProjectController;
}

namespace choros::ui::test {

// A 5-joint stick figure swinging its arms: `frames` frames at `fps`, named `name`.
std::shared_ptr<const Clip> MakeSwingClip(int frames, double fps = 30.0,
                                          const std::string& name = "swing");

// Writes `text` to a fresh file in a per-test temporary folder and returns its path.
QString WriteTempFile(const QString& file_name, const QByteArray& text);

// A small valid BVH (2 joints, `frames` frames).
QByteArray SmallBvh(int frames);

// Processes events until `condition` holds or `timeout_ms` passed; returns the condition.
bool WaitUntil(const std::function<bool()>& condition, int timeout_ms);
// Processes events for `ms` milliseconds.
void Pump(int ms);

// Saves `image` as CHOROS_TEST_OUTPUT_DIR (or <build>/ui_screenshots)/<name>.png; returns the path.
QString SaveScreenshot(const QImage& image, const QString& name);

// The slowest top-level event delivered on the UI thread between Start and Stop (test_main's
// QApplication times every event): how long it took and "EventType -> ClassName(objectName)".
struct SlowestEvent {
  qint64 ms = 0;
  QString what;
  qint64 paint_ms = 0;  // the slowest widget paint (also when nested in a window update)
  QString paint_what;
  // Every top-level event of 20 ms or more, "12 ms: event 77 -> QMainWindow(mainWindow)", slowest
  // first (at most 10), so a failure says what was slow, not only the worst.
  QStringList slow;
  // Time spent painting, per widget class, slowest first: "Viewport 812 ms / 75 paints".
  QStringList paint_totals;
};
void StartEventTiming();
SlowestEvent StopEventTiming();
// Nanoseconds spent delivering top-level events so far (between Start and Stop): a gap between
// two timer ticks minus the growth of this is time the thread spent outside event handlers.
qint64 EventTimeNs();
// Called by test_main's QApplication::notify override.
void RecordEvent(qint64 ns, const QObject* receiver, const QEvent* event);

// Main-window options for tests: no saved layout restored, errors without modal dialogs.
MainWindowOptions QuietWindowOptions();

// Waits until the recompute is idle and the document holds a synthesised dance.
bool WaitForDance(MainWindow& window, int timeout_ms = 120000);

// Takes load on a worker thread (FileController / ClipLoader, projects through ProjectController /
// ProjectLoader). WaitForLoads processes events until no take or project is loading or queued;
// false on timeout.
bool WaitForLoads(MainWindow& window, int timeout_ms = 60000);
// FileController::OpenFile (or AddTakeFile with `add`) followed by WaitForLoads: true when the
// file was accepted and loaded into the document (false after errorOccurred).
bool OpenAndWait(MainWindow& window, const QString& path, bool add = false, int timeout_ms = 60000);

// The project equivalents for a ProjectController on its own: WaitForProject processes events
// until no project loads (false on timeout); OpenProjectAndWait is OpenProject followed by it, true
// when the project was accepted and replaced the document (its loadFinished said ok). Without
// `path`'s loadFinished (cancelled, superseded) it is false. A recovery restore that the opened
// project offers is waited for too.
bool WaitForProject(ProjectController& projects, int timeout_ms = 60000);
bool OpenProjectAndWait(ProjectController& projects, const QString& path, int timeout_ms = 60000);
// OfferRecovery followed by WaitForProject: true when a restore was queued and applied.
bool RecoverAndWait(ProjectController& projects, int timeout_ms = 60000);

}  // namespace choros::ui::test
