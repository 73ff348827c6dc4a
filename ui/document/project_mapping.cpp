#include "ui/document/project_mapping.h"

#include <QUndoStack>
#include <algorithm>
#include <memory>

#include "core/base/task.h"
#include "core/project/staged_pipeline.h"
#include "ui/data/loaded_character.h"
#include "ui/document/document.h"
#include "ui/workers/project_loader.h"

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
