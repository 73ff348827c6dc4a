// ExportController: File > Export Dance… (BVH, glTF, GLB with scale, mesh and frame range) and
// File > Export Segmentation… (JSON or CSV).
//
// The dance is exported from the project of the current state through core RunProject + SaveClip,
// the same calls choros-cli synth makes, so a saved project gives the same bytes from the editor
// and from the command line. The run happens on a worker thread behind a progress dialog with
// Cancel; the window keeps repainting.
#pragma once

#include <QByteArray>
#include <QObject>
#include <functional>

#include "core/base/result.h"
#include "core/base/task.h"
#include "core/project/project.h"
#include "ui/dialogs/export_dialog.h"

class QAction;
class QWidget;

namespace choros::ui {

class Document;

class ExportController : public QObject {
  Q_OBJECT

 public:
  // `make_project` gives the project of the current state for a file path (ProjectController).
  using ProjectMaker = std::function<Result<Project>(const QString& path)>;
  ExportController(Document* document, ProjectMaker make_project, QWidget* dialog_parent,
                   QObject* parent = nullptr);

  QAction* export_dance_action() { return export_dance_; }
  QAction* export_segmentation_action() { return export_segmentation_; }
  // Sets the actions' texts with tr() again (the main window calls it on a language change).
  void Retranslate();

  // Runs the project and writes the dance (pure; any thread).
  static Status ExportProjectDance(const Project& project, const ExportOptions& options,
                                   const TaskContext& task = {});
  // Exports the document's dance on a worker thread with a progress dialog (none when
  // `show_progress` is false); false on error (reported) or cancel.
  bool ExportDance(const ExportOptions& options, bool show_progress = true);

  // The segmentation the editor shows: per take its boundaries and patterns (ids, frames, seconds,
  // pinned / manual flags).
  [[nodiscard]] static QByteArray SegmentationJson(const Document& document);
  [[nodiscard]] static QByteArray SegmentationCsv(const Document& document);
  // Writes JSON or CSV by the extension of `path`.
  bool ExportSegmentation(const QString& path);

 signals:
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);

 private:
  void ShowExportDialog();
  void ShowSegmentationDialog();
  void UpdateActions();

  Document* document_;
  ProjectMaker make_project_;
  QWidget* dialog_parent_;
  ExportOptions last_options_;
  QAction* export_dance_ = nullptr;
  QAction* export_segmentation_ = nullptr;
};

}  // namespace choros::ui
