#include "ui/controllers/project_mapping.h"

#include <QFileInfo>
#include <QUndoStack>
#include <algorithm>
#include <memory>

#include "core/base/task.h"
#include "core/io/clip_io.h"
#include "ui/workers/character_loader.h"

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
  if (const std::shared_ptr<const LoadedCharacter>& character = document.character()) {
    ProjectCharacter stored;
    stored.path = character->path.toStdString();
    if (document.character_map() != nullptr) stored.joint_map = *document.character_map();
    project.character = std::move(stored);
  }
  return project;
}

Result<LoadedProject> LoadProjectForEditor(const Project& project, const TaskContext& task) {
  if (project.takes.empty()) return MakeError("the project has no takes");
  // One progress range over all takes, each take's share its file's size.
  std::vector<double> weights;
  double total = 0.0;
  for (const ProjectTake& take : project.takes) {
    weights.push_back(static_cast<double>(
        std::max<qint64>(1, QFileInfo(QString::fromStdString(take.path)).size())));
    total += weights.back();
  }
  LoadedProject loaded;
  double done = 0.0;
  for (size_t t = 0; t < project.takes.size(); ++t) {
    const ProjectTake& take = project.takes[t];
    if (task.Cancelled()) return CancelledError();
    LoadOptions options;
    options.animation = take.animation;
    options.task = task.Sub(done / total, (done + weights[t]) / total);
    Result<Clip> clip = LoadClip(take.path, options);
    if (!clip.ok()) {
      Error error = clip.error();
      if (IsCancelledError(error)) return error;
      if (error.file.empty()) error.file = take.path;
      return error;
    }
    done += weights[t];
    task.Report(done / total);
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
  if (project.character) {
    Result<LoadedCharacter> character =
        ReadCharacter(QString::fromStdString(project.character->path), task.Sub(1.0, 1.0));
    if (!character.ok() && IsCancelledError(character.error())) return character.error();
    if (character.ok()) {
      loaded.character = std::make_shared<const LoadedCharacter>(std::move(*character));
      if (project.character->joint_map) {
        loaded.character_map = std::make_shared<const JointMap>(*project.character->joint_map);
      }
    } else {
      loaded.character_note =
          "the character could not be read and is left out: " + character.error().Format();
    }
  }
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
  document.SetCharacterMap(loaded.character_map);
  document.SetCharacter(loaded.character);
  document.undo_stack()->clear();
}

std::string DocumentStateText(const Document& document) {
  return SerializeProject(DocumentToProject(document), "/nonexistent-project-dir");
}

}  // namespace choros::ui
