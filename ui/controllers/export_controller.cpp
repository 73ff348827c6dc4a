#include "ui/controllers/export_controller.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProgressDialog>
#include <QSaveFile>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <memory>

#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"
#include "core/project/staged_pipeline.h"
#include "ui/commands/edit_operations.h"
#include "ui/document/document.h"

namespace choros::ui {
namespace {

struct PatternRow {
  int take = 0;
  int id = 0;
  int start_frame = 0;
  int end_frame = 0;
  bool pinned_start = false;
};

std::vector<PatternRow> PatternRows(const Document& document, int take) {
  std::vector<PatternRow> rows;
  const std::shared_ptr<const PipelineResult>& result = document.result();
  const std::vector<int> b = EditOperations::CurrentBoundaries(document, take);
  const std::vector<int>& pins = document.pinned_boundaries()[static_cast<size_t>(take)];
  for (size_t k = 0; k + 1 < b.size(); ++k) {
    PatternRow row;
    row.take = take;
    row.id = result ? result->PatternIdOf(take, static_cast<int>(k)) : -1;
    row.start_frame = b[k];
    row.end_frame = b[k + 1];
    row.pinned_start = std::find(pins.begin(), pins.end(), b[k]) != pins.end();
    rows.push_back(row);
  }
  return rows;
}

double TakeRate(const Document& document, int take) {
  const Take& t = document.takes()[static_cast<size_t>(take)];
  return t.clip ? t.clip->frame_rate_hz : 30.0;
}

}  // namespace

ExportController::ExportController(Document* document, ProjectMaker make_project,
                                   QWidget* dialog_parent, QObject* parent)
    : QObject(parent),
      document_(document),
      make_project_(std::move(make_project)),
      dialog_parent_(dialog_parent) {
  export_dance_ = new QAction(this);
  export_dance_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::Key_E));
  connect(export_dance_, &QAction::triggered, this, &ExportController::ShowExportDialog);
  export_segmentation_ = new QAction(this);
  connect(export_segmentation_, &QAction::triggered, this,
          &ExportController::ShowSegmentationDialog);
  Retranslate();
  connect(document_, &Document::resultChanged, this, &ExportController::UpdateActions);
  connect(document_, &Document::takesChanged, this, &ExportController::UpdateActions);
  UpdateActions();
}

void ExportController::Retranslate() {
  export_dance_->setText(tr("E&xport Dance…"));
  export_dance_->setToolTip(tr("Write the dance as BVH, glTF or GLB (scale, mesh, frame range); "
                               "the same bytes as choros-cli synth (%1)")
                                .arg(export_dance_->shortcut().toString(QKeySequence::NativeText)));
  export_segmentation_->setText(tr("Export Se&gmentation…"));
  export_segmentation_->setToolTip(tr("Write the pattern boundaries of every take as JSON or CSV"));
}

void ExportController::UpdateActions() {
  const bool has_dance = document_->result() && document_->result()->has_dance();
  export_dance_->setEnabled(has_dance);
  export_segmentation_->setEnabled(document_->result() != nullptr);
}

Status ExportController::ExportProjectDance(const Project& project, const ExportOptions& options,
                                            const TaskContext& task) {
  const std::string path = options.path.toStdString();
  // As choros-cli synth checks it, before the pipeline runs: the file can be written and is none
  // of the project's takes, music or character.
  std::vector<OutputFile> outputs;
  for (const std::string& file : SavedFiles(path)) {
    outputs.push_back({file, "dance"});
  }
  if (Status s = CheckOutputFiles(outputs, ProjectInputFiles(project)); !s) return s;
  Result<ProjectRun> run = RunProject(project, task.Sub(0.0, 0.95));
  if (!run.ok()) return run.error();
  // As choros-cli synth writes it: the project's root motion arrangement applied.
  Result<WrittenDance> written = DanceAsWritten(run->dance, project.synthesis);
  if (!written.ok()) return written.error();
  const Clip& dance = written->clip;
  SaveOptions save;
  save.scale = options.scale;
  save.mesh = options.mesh;
  Status status;
  if (options.whole_dance(dance.frame_count())) {
    status = SaveClip(path, dance, save);
  } else {
    const int end = options.end_frame < 0 ? dance.frame_count()
                                          : std::min(options.end_frame, dance.frame_count());
    if (options.first_frame < 0 || options.first_frame >= end) {
      return MakeError("the frame range " + std::to_string(options.first_frame) + "-" +
                       std::to_string(end) + " holds no frame of the dance");
    }
    status = SaveClip(path, dance.Slice(FrameRange{options.first_frame, end}), save);
  }
  task.Report(1.0);
  return status;
}

bool ExportController::ExportDance(const ExportOptions& options, bool show_progress) {
  const QString title = tr("Cannot export the dance");
  Result<Project> project = make_project_(options.path);
  if (!project.ok()) {
    emit errorOccurred(title, QString::fromStdString(project.error().Format()));
    return false;
  }
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  auto progress = std::make_shared<std::atomic<double>>(0.0);
  auto status = std::make_shared<Status>();
  QThread* thread =
      QThread::create([project = std::move(project).value(), options, cancel, progress, status] {
        const TaskContext task(cancel.get(), [progress](double f) { progress->store(f); });
        *status = ExportProjectDance(project, options, task);
      });
  std::unique_ptr<QProgressDialog> dialog;
  if (show_progress) {
    dialog = std::make_unique<QProgressDialog>(
        tr("Exporting %1…").arg(QFileInfo(options.path).fileName()), tr("Cancel"), 0, 1000,
        dialog_parent_);
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setMinimumDuration(300);
    connect(dialog.get(), &QProgressDialog::canceled, this, [cancel] { cancel->store(true); });
  }
  QEventLoop loop;
  QTimer poll;
  connect(&poll, &QTimer::timeout, this, [&] {
    if (dialog) dialog->setValue(static_cast<int>(progress->load() * 1000.0));
  });
  connect(thread, &QThread::finished, &loop, &QEventLoop::quit);
  poll.start(50);
  thread->start();
  loop.exec();
  thread->wait();
  delete thread;
  if (dialog) dialog->reset();
  if (!status->ok()) {
    if (IsCancelledError(status->error())) {
      emit statusMessage(tr("Export cancelled"));
    } else {
      emit errorOccurred(title, QString::fromStdString(status->error().Format()));
    }
    return false;
  }
  emit statusMessage(tr("Exported %1").arg(QFileInfo(options.path).fileName()));
  return true;
}

void ExportController::ShowExportDialog() {
  const std::shared_ptr<const PipelineResult>& result = document_->result();
  if (!result || !result->has_dance()) return;
  const Clip* dance = result->dance_clip();
  ExportDialog dialog(dance->frame_count(), dance->frame_rate_hz, dialog_parent_);
  dialog.SetOptions(last_options_);
  if (dialog.exec() != QDialog::Accepted) return;
  last_options_ = dialog.options();
  ExportDance(last_options_);
}

QByteArray ExportController::SegmentationJson(const Document& document) {
  QJsonArray takes;
  for (int t = 0; t < static_cast<int>(document.takes().size()); ++t) {
    const double rate = TakeRate(document, t);
    QJsonArray patterns;
    for (const PatternRow& row : PatternRows(document, t)) {
      patterns.append(
          QJsonObject{{QStringLiteral("id"), row.id},
                      {QStringLiteral("start_frame"), row.start_frame},
                      {QStringLiteral("end_frame"), row.end_frame},
                      {QStringLiteral("length_frames"), row.end_frame - row.start_frame},
                      {QStringLiteral("start_s"), row.start_frame / rate},
                      {QStringLiteral("length_s"), (row.end_frame - row.start_frame) / rate},
                      {QStringLiteral("pinned_start"), row.pinned_start}});
    }
    QJsonArray boundaries;
    for (const int b : EditOperations::CurrentBoundaries(document, t)) boundaries.append(b);
    const size_t ti = static_cast<size_t>(t);
    takes.append(QJsonObject{{QStringLiteral("name"), document.TakeName(t)},
                             {QStringLiteral("path"), document.takes()[ti].path},
                             {QStringLiteral("frame_rate_hz"), rate},
                             {QStringLiteral("manual"), !document.boundary_overrides()[ti].empty()},
                             {QStringLiteral("boundaries"), boundaries},
                             {QStringLiteral("patterns"), patterns}});
  }
  return QJsonDocument(QJsonObject{{QStringLiteral("takes"), takes}}).toJson();
}

QByteArray ExportController::SegmentationCsv(const Document& document) {
  QByteArray csv = "take,pattern_id,start_frame,end_frame,length_frames,start_s,length_s,pinned\n";
  for (int t = 0; t < static_cast<int>(document.takes().size()); ++t) {
    const double rate = TakeRate(document, t);
    QString name = document.TakeName(t);
    name.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    for (const PatternRow& row : PatternRows(document, t)) {
      const int length = row.end_frame - row.start_frame;
      csv += QStringLiteral("\"%1\",%2,%3,%4,%5,%6,%7,%8\n")
                 .arg(name)
                 .arg(row.id)
                 .arg(row.start_frame)
                 .arg(row.end_frame)
                 .arg(length)
                 .arg(row.start_frame / rate, 0, 'f', 6)
                 .arg(length / rate, 0, 'f', 6)
                 .arg(row.pinned_start ? 1 : 0)
                 .toUtf8();
    }
  }
  return csv;
}

bool ExportController::ExportSegmentation(const QString& path) {
  const bool csv =
      QFileInfo(path).suffix().compare(QStringLiteral("csv"), Qt::CaseInsensitive) == 0;
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(csv ? SegmentationCsv(*document_) : SegmentationJson(*document_)) < 0 ||
      !file.commit()) {
    emit errorOccurred(tr("Cannot export the segmentation"),
                       tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  emit statusMessage(tr("Exported %1").arg(QFileInfo(path).fileName()));
  return true;
}

void ExportController::ShowSegmentationDialog() {
  const QString path = QFileDialog::getSaveFileName(dialog_parent_, tr("Export Segmentation"),
                                                    QString(), tr("JSON (*.json);;CSV (*.csv)"));
  if (!path.isEmpty()) ExportSegmentation(path);
}

}  // namespace choros::ui
