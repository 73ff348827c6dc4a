#include "ui/controllers/project_mapping.h"

#include <QFileInfo>
#include <QUndoStack>
#include <memory>

#include "core/io/clip_io.h"

namespace choros::ui {

Project DocumentToProject(const Document& document) {
  Project project;
  const std::vector<Take>& takes = document.takes();
  for (size_t t = 0; t < takes.size(); ++t) {
    ProjectTake take;
    take.path = takes[t].path.toStdString();
    if (t < document.pinned_boundaries().size()) {
      take.edits.pinned_boundaries = document.pinned_boundaries()[t];
    }
    if (t < document.boundary_overrides().size() && !document.boundary_overrides()[t].empty()) {
      take.edits.manual_boundaries = document.boundary_overrides()[t];
    }
    project.takes.push_back(std::move(take));
  }
  project.segmentation = document.settings().segmentation;
  project.segmentation.pinned_frames.clear();  // per take in a project
  project.synthesis = document.settings().synthesis;
  project.music = document.settings().music;
  return project;
}

Result<LoadedProject> LoadProjectForEditor(const Project& project) {
  if (project.takes.empty()) return MakeError("the project has no takes");
  LoadedProject loaded;
  for (const ProjectTake& take : project.takes) {
    LoadOptions options;
    options.animation = take.animation;
    Result<Clip> clip = LoadClip(take.path, options);
    if (!clip.ok()) {
      Error error = clip.error();
      if (error.file.empty()) error.file = take.path;
      return error;
    }
    if (clip->name.empty()) {
      clip->name = QFileInfo(QString::fromStdString(take.path)).completeBaseName().toStdString();
    }
    loaded.takes.push_back(Take{QFileInfo(QString::fromStdString(take.path)).absoluteFilePath(),
                                std::make_shared<const Clip>(std::move(clip).value())});
    loaded.pinned_boundaries.push_back(take.edits.pinned_boundaries);
    loaded.manual_boundaries.push_back(take.edits.manual_boundaries.value_or(std::vector<int>()));
  }
  loaded.settings.segmentation = project.segmentation;
  loaded.settings.synthesis = project.synthesis;
  loaded.settings.music = project.music;
  return loaded;
}

void ApplyToDocument(LoadedProject loaded, Document& document) {
  document.ResetTakes(loaded.takes.front());
  for (size_t t = 1; t < loaded.takes.size(); ++t) document.AddTake(loaded.takes[t]);
  document.SetSettings(loaded.settings, PipelineStage::kSegmentation);
  for (size_t t = 0; t < loaded.takes.size(); ++t) {
    document.SetTakeEdits(static_cast<int>(t), loaded.pinned_boundaries[t],
                          loaded.manual_boundaries[t]);
  }
  document.undo_stack()->clear();
}

std::string DocumentStateText(const Document& document) {
  return SerializeProject(DocumentToProject(document), "/nonexistent-project-dir");
}

}  // namespace choros::ui
