// CharacterRetargeter: keeps Document::character_dance() in step with the character, its joint map
// and the displayed clip. Whenever one changes it clears the dance (the character stands at rest)
// and retargets the displayed clip onto the character on a worker (core Retarget with the
// document's joint map, checked against both skeletons, or AutoMapJoints without one; a newer
// change supersedes a running job), then hands the clip to the document. A clip that cannot
// be retargeted (a rig whose legs cannot be found) leaves the character at rest with the reason
// in CharacterDance::note.
#pragma once

#include <QObject>

#include "ui/workers/background_job.h"

namespace choros::ui {

class Document;

class CharacterRetargeter : public QObject {
  Q_OBJECT

 public:
  explicit CharacterRetargeter(Document* document, QObject* parent = nullptr);
  [[nodiscard]] bool busy() const { return job_.running(); }

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);

 public slots:
  void Cancel();

 private:
  void Restart();

  Document* document_;
  BackgroundJob job_;
};

}  // namespace choros::ui
