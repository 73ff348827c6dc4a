// Document: the editor's state. Every view reads it and every edit goes through it (later through
// QUndoCommands pushed on undo_stack()); it emits a signal for each kind of change so views refresh
// only what changed. Owns no widgets and no threads: the RecomputeController watches the signals
// and feeds pipeline results back through SetPipelineResult().
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "ui/data/character_dance.h"
#include "ui/data/take.h"

// Declared only, so that the many files that include this header do not compile the pipeline's
// headers: include those where their types are used.
namespace choros {
struct Clip;               // core/motion/clip.h
struct FidelityReport;     // core/synthesis/fidelity.h
struct JointMap;           // core/retarget/joint_map.h
class MusicAnalysisCache;  // core/project/music_analysis_cache.h
struct PipelineInput;      // core/project/staged_pipeline.h
struct PipelineResult;     // core/project/staged_pipeline.h
struct PipelineSettings;   // core/project/settings.h
enum class PipelineStage;  // core/project/staged_pipeline.h
}  // namespace choros

namespace choros::ui {

struct LoadedCharacter;  // ui/data/loaded_character.h
struct MusicData;        // ui/data/music_data.h

// What the viewport and the transport show.
enum class ViewSource { kTake, kDance };

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  // --- Takes -------------------------------------------------------------------------------------
  // Replaces every take with `take` (File > Open); clears results, selection and the undo stack.
  void ResetTakes(Take take);
  // Appends a take (File > Add Take). Its skeleton must match the first take's (checked by the
  // pipeline, which reports a mismatch as an error).
  void AddTake(Take take);
  // Removes the last take (undo of Add Take; ui/commands). Needs at least two takes.
  void RemoveLastTake();
  // Forgets every take, result and edit (File > New Project); clears the undo stack.
  void ClearTakes();
  [[nodiscard]] const std::vector<Take>& takes() const { return takes_; }
  [[nodiscard]] int current_take() const { return current_take_; }
  void SetCurrentTake(int take);
  [[nodiscard]] const Take* current_take_ptr() const;
  [[nodiscard]] QString TakeName(int take) const;

  // --- Pipeline ----------------------------------------------------------------------------------
  [[nodiscard]] const PipelineSettings& settings() const { return *settings_; }
  // Replaces the settings; `first_affected` is the earliest stage whose output they change.
  void SetSettings(const PipelineSettings& settings, PipelineStage first_affected);
  // User-edited boundaries of a take (empty = use the segmentation's). Re-runs synthesis only.
  void SetBoundaryOverride(int take, std::vector<int> boundaries);
  [[nodiscard]] const std::vector<std::vector<int>>& boundary_overrides() const {
    return boundary_overrides_;
  }
  // Per-take edits (ui/commands change them): `pinned` frames the optimiser must make boundaries,
  // `manual` boundaries replacing the segmentation (empty = none). Re-runs what they affect.
  void SetTakeEdits(int take, std::vector<int> pinned, std::vector<int> manual);
  [[nodiscard]] const std::vector<std::vector<int>>& pinned_boundaries() const {
    return pinned_boundaries_;
  }
  // Null until the first pipeline run finished.
  [[nodiscard]] const std::shared_ptr<const PipelineResult>& result() const { return result_; }
  void SetPipelineResult(std::shared_ptr<const PipelineResult> result);
  // How faithful the current result's dance is to the takes, measured on a worker after the result
  // arrived (FidelityMeter); null until then, and without a dance. A new result clears it.
  [[nodiscard]] const std::shared_ptr<const FidelityReport>& fidelity() const { return fidelity_; }
  // Stores the measurement of `of`; ignored unless `of` is still the current result.
  void SetFidelity(const PipelineResult* of, std::shared_ptr<const FidelityReport> report);
  // The input for a run from `first_stage` (reuses the current result for earlier stages).
  [[nodiscard]] PipelineInput MakePipelineInput(PipelineStage first_stage) const;

  // --- View --------------------------------------------------------------------------------------
  [[nodiscard]] ViewSource view_source() const { return view_source_; }
  void SetViewSource(ViewSource source);
  // The clip the viewport shows: the current take, or the dance (falls back to the take while no
  // dance exists). Null when nothing is loaded.
  [[nodiscard]] const Clip* displayed_clip() const;
  [[nodiscard]] bool showing_dance() const;
  [[nodiscard]] int frame_count() const;
  [[nodiscard]] double frame_rate_hz() const;
  [[nodiscard]] int current_frame() const { return current_frame_; }
  // Clamped to [0, frame_count).
  void SetCurrentFrame(int frame);
  // Pattern id (graph node) under the current frame, -1 when unknown.
  [[nodiscard]] int current_pattern() const;
  // Frames where patterns start in the displayed clip (segment boundaries or dance seams).
  [[nodiscard]] std::vector<int> DisplayedBoundaries() const;

  // --- Selection ---------------------------------------------------------------------------------
  [[nodiscard]] int selected_pattern() const { return selected_pattern_; }
  void SetSelectedPattern(int pattern);  // -1 clears
  [[nodiscard]] int selected_joint() const { return selected_joint_; }
  void SetSelectedJoint(int joint);  // -1 clears

  // --- Music -------------------------------------------------------------------------------------
  // The decoded music (waveform and tempo analysis, MusicController) for settings().music; null
  // when none is loaded. Its settings are in settings().music (undoable), this is only their data.
  [[nodiscard]] const std::shared_ptr<const MusicData>& music() const { return music_; }
  void SetMusic(std::shared_ptr<const MusicData> music);
  // Tempo analyses shared by the MusicController and the pipeline's beat stage (never null).
  [[nodiscard]] const std::shared_ptr<MusicAnalysisCache>& music_cache() const {
    return music_cache_;
  }

  // --- Character ---------------------------------------------------------------------------------
  // The rigged character the dance is shown on (File > Load Character); null when none. Saved in
  // the project (its path) with character_map(); loading one replaces the previous one.
  [[nodiscard]] const std::shared_ptr<const LoadedCharacter>& character() const {
    return character_;
  }
  void SetCharacter(std::shared_ptr<const LoadedCharacter> character);  // null unloads
  // The user's joint map from the takes' skeleton onto the character (File > Joint Map, edits go
  // through ui/commands); null = the automatic map (AutoMapJoints). Saved in the project.
  [[nodiscard]] const std::shared_ptr<const JointMap>& character_map() const {
    return character_map_;
  }
  void SetCharacterMap(std::shared_ptr<const JointMap> map);
  // The displayed clip retargeted onto the character (CharacterRetargeter), null while none is
  // ready; a new character or displayed clip clears it.
  [[nodiscard]] const CharacterDance& character_dance() const { return character_dance_; }
  void SetCharacterDance(CharacterDance dance);

  QUndoStack* undo_stack() { return &undo_stack_; }

 signals:
  void takesChanged();
  void currentTakeChanged(int take);
  // A pipeline re-run is needed from `first_stage` on.
  void recomputeRequested(choros::PipelineStage first_stage);
  void settingsChanged();
  void takeEditsChanged(int take);
  void resultChanged();
  void fidelityChanged();
  void displayedClipChanged();
  void currentFrameChanged(int frame);
  void selectedPatternChanged(int pattern);
  void selectedJointChanged(int joint);
  void musicChanged();
  void characterChanged();
  void characterDanceChanged();
  void characterMapChanged();

 private:
  // ResetTakes and ClearTakes: `takes` (none or one) replace every take; results, edits,
  // selection, playhead and history of the old ones are forgotten.
  void ReplaceTakes(std::vector<Take> takes);
  void ClampFrame();

  std::vector<Take> takes_;
  int current_take_ = -1;
  std::unique_ptr<PipelineSettings> settings_;  // never null (held apart for the declaration)
  std::vector<std::vector<int>> boundary_overrides_;
  std::vector<std::vector<int>> pinned_boundaries_;  // parallel to takes_
  std::shared_ptr<const PipelineResult> result_;
  std::shared_ptr<const FidelityReport> fidelity_;
  ViewSource view_source_ = ViewSource::kTake;
  int current_frame_ = 0;
  int selected_pattern_ = -1;
  int selected_joint_ = -1;
  std::shared_ptr<const MusicData> music_;
  std::shared_ptr<MusicAnalysisCache> music_cache_;  // never null
  std::shared_ptr<const LoadedCharacter> character_;
  CharacterDance character_dance_;
  std::shared_ptr<const JointMap> character_map_;
  QUndoStack undo_stack_;
};

}  // namespace choros::ui
