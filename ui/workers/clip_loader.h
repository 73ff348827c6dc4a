// ClipLoader: reads motion files (core LoadClip: BVH, FBX, COLLADA, glTF) on worker threads so the
// window stays responsive, with progress and Cancel (a TaskStatusWidget binds to its signals). Each
// load is a BackgroundJob (one QThread per load, an atomic cancel flag, progress polled twenty
// times a second; a 60 MB BVH loads in ~0.15 s; superseded loads finish in the background and are
// dropped).
//
// Requests run one at a time in the order given. A replacing request (File > Open) cancels the
// running and queued ones first, so a second Open while one loads replaces it; an adding request
// (Add Take) waits behind them. A failed load drops the requests queued after it (as the
// synchronous loops stopped at the first failure). Results reach the handler on the UI thread;
// cancelled or superseded loads never do. Pure transport: what a loaded clip does to the document
// is the handler's business (FileController).
#pragma once

#include <QObject>
#include <QString>
#include <deque>
#include <functional>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "ui/workers/background_job.h"

namespace choros::ui {

class ClipLoader : public QObject {
  Q_OBJECT

 public:
  struct Request {
    QString path;
    bool replace = true;  // Open (replace the takes) rather than Add Take
  };
  // Called on the UI thread with each finished request's clip or error (the error exactly as
  // LoadClip returns it).
  using Handler = std::function<void(const Request& request, Result<Clip> clip)>;

  explicit ClipLoader(Handler handler, QObject* parent = nullptr);
  // Cancels everything and waits for the worker threads (a load inside Assimp's parser finishes
  // that parse first: BackgroundJob's destructor).
  ~ClipLoader() override = default;

  void Load(const QString& path, bool replace);
  // Cancels the running load and drops the queued ones; emits cancelled() if there were any.
  void Cancel();
  // True while a load runs or waits; superseded loads still finishing do not count.
  [[nodiscard]] bool busy() const { return job_.running() || !queue_.empty(); }
  // The running load's latest progress in [0, 1] (0 when idle).
  [[nodiscard]] double progress() const;

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);
  // Cancel() stopped the load of `path`.
  void cancelled(const QString& path);

 private:
  void DropAll();
  void StartNext();
  void Deliver(const Request& request, Result<Clip> result);
  void SetBusy(bool busy);

  Handler handler_;
  std::deque<Request> queue_;
  Request current_;    // the running load's request (valid while job_.running())
  BackgroundJob job_;  // the running load
  bool busy_shown_ = false;
};

}  // namespace choros::ui
