#include "ui/workers/clip_loader.h"

#include <QDir>
#include <QFileInfo>
#include <memory>
#include <optional>

#include "core/base/task.h"

#include "core/io/clip_io.h"

namespace choros::ui {

ClipLoader::ClipLoader(Handler handler, QObject* parent)
    : QObject(parent), handler_(std::move(handler)) {
  setObjectName(QStringLiteral("clipLoader"));
  connect(&job_, &BackgroundJob::progressChanged, this, &ClipLoader::progressChanged);
}

double ClipLoader::progress() const { return job_.progress(); }

void ClipLoader::Load(const QString& path, bool replace) {
  if (replace) DropAll();
  queue_.push_back(Request{path, replace});
  if (!job_.running()) StartNext();
}

void ClipLoader::Cancel() {
  const QString path =
      job_.running() ? current_.path : (queue_.empty() ? QString() : queue_.front().path);
  if (!busy()) return;
  DropAll();
  SetBusy(false);
  emit cancelled(path);
}

void ClipLoader::DropAll() {
  queue_.clear();
  job_.Cancel();
}

void ClipLoader::SetBusy(bool busy) {
  if (busy == busy_shown_) return;
  busy_shown_ = busy;
  emit busyChanged(busy);
}

void ClipLoader::StartNext() {
  if (job_.running() || queue_.empty()) return;
  current_ = queue_.front();
  queue_.pop_front();
  const Request request = current_;
  const std::string path = QDir::toNativeSeparators(request.path).toStdString();
  // Written by the worker, read by Deliver after the thread finished.
  auto result = std::make_shared<std::optional<Result<Clip>>>();
  SetBusy(true);
  job_.Start(
      tr("Loading %1").arg(QFileInfo(request.path).fileName()),
      [result, path](const TaskContext& task) {
        LoadOptions options;
        options.task = task;
        *result = LoadClip(path, options);
      },
      [this, request, result] { Deliver(request, std::move(**result)); });
}

void ClipLoader::Deliver(const Request& request, Result<Clip> result) {
  if (!result.ok() && IsCancelledError(result.error())) {  // cancelled without Cancel(): no news
    StartNext();
    if (!job_.running()) SetBusy(false);
    return;
  }
  if (!result.ok()) queue_.clear();
  // Idle before the handler runs: it may show a modal error (a nested event loop) or start the
  // next request itself.
  if (queue_.empty()) SetBusy(false);
  handler_(request, std::move(result));
  StartNext();
}

}  // namespace choros::ui
