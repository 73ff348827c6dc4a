#include "ui/controllers/character_retargeter.h"

#include <optional>

#include "core/retarget/joint_map.h"
#include "core/retarget/retarget.h"
#include "ui/document/document.h"
#include "ui/workers/character_loader.h"

namespace choros::ui {

CharacterRetargeter::CharacterRetargeter(Document* document, QObject* parent)
    : QObject(parent), document_(document) {
  setObjectName(QStringLiteral("characterRetargeter"));
  connect(&job_, &BackgroundJob::progressChanged, this, &CharacterRetargeter::progressChanged);
  connect(document_, &Document::characterChanged, this, &CharacterRetargeter::Restart);
  connect(document_, &Document::displayedClipChanged, this, &CharacterRetargeter::Restart);
  connect(document_, &Document::characterMapChanged, this, &CharacterRetargeter::Restart);
}

void CharacterRetargeter::Cancel() {
  if (job_.Cancel()) emit busyChanged(false);
}

void CharacterRetargeter::Restart() {
  const bool was_busy = job_.Cancel();
  const std::shared_ptr<const LoadedCharacter> character = document_->character();
  const Clip* displayed = document_->displayed_clip();
  if (document_->character_dance().clip != nullptr ||
      !document_->character_dance().note.isEmpty()) {
    document_->SetCharacterDance({});
  }
  if (character == nullptr || displayed == nullptr || displayed->frame_count() == 0) {
    if (was_busy) emit busyChanged(false);
    return;
  }
  // The worker needs the clip for as long as it runs, whatever the document does meanwhile.
  auto source = std::make_shared<const Clip>(*displayed);
  auto result = std::make_shared<std::optional<Result<RetargetResult>>>();
  const std::shared_ptr<const JointMap> edited = document_->character_map();
  if (!was_busy) emit busyChanged(true);
  job_.Start(
      tr("Retargeting onto %1").arg(character->name()),
      [source, character, edited, result](const TaskContext& task) {
        const RigView source_rig = MakeRigView(source->skeleton, "the displayed clip");
        const RigView target_rig = MakeRigView(character->character);
        Result<JointMap> map =
            edited != nullptr ? Result<JointMap>(*edited) : AutoMapJoints(source_rig, target_rig);
        if (edited != nullptr) {
          if (Status s = CheckJointMap(*edited, source_rig, target_rig, "the joint map"); !s) {
            map = s.error();
          }
        }
        if (!map.ok()) {
          *result = Result<RetargetResult>(map.error());
          return;
        }
        *result = Retarget(*source, character->character, *map, RetargetSettings{}, task);
      },
      [this, displayed, character, edited, result] {
        emit busyChanged(false);
        if (document_->character() != character || document_->displayed_clip() != displayed ||
            document_->character_map() != edited) {
          return;
        }
        Result<RetargetResult> retargeted = std::move(**result);
        if (!retargeted.ok() && IsCancelledError(retargeted.error())) return;
        CharacterDance dance;
        dance.retargeted_from = displayed;
        if (retargeted.ok()) {
          dance.clip = std::make_shared<const Clip>(std::move(retargeted->clip));
          dance.scale = retargeted->report.scale;
        } else {
          dance.note = QString::fromStdString(retargeted.error().message);
        }
        document_->SetCharacterDance(std::move(dance));
      });
}

}  // namespace choros::ui
