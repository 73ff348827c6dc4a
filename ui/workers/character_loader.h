// CharacterLoader: File > Load Character's worker. Reads a rigged character (core LoadCharacter:
// glTF/GLB, FBX/DAE and the other Assimp formats, BVH skeletons) and, for glTF/GLB, its skinned
// mesh (LoadCharacterMesh) with the base colour images decoded, on a BackgroundJob (progress and
// Cancel like the take loader; a second load supersedes the first). The result reaches the handler
// on the UI thread; cancelled or superseded loads never do.
//
// A glTF/GLB whose mesh cannot be read fails as a whole (the error names the file), so a broken
// file never enters the document; other formats load with their skeleton only and say so in
// LoadedCharacter::mesh_note.
#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <vector>

#include "core/base/result.h"
#include "core/retarget/character.h"
#include "core/retarget/character_mesh.h"
#include "ui/data/loaded_character.h"
#include "ui/workers/background_job.h"

namespace choros::ui {

// Reads `path` (blocking): what the worker runs. Exposed for tests and the command line.
Result<LoadedCharacter> ReadCharacter(const QString& path, const TaskContext& task = {});

class CharacterLoader : public QObject {
  Q_OBJECT

 public:
  using Handler = std::function<void(const QString& path, Result<LoadedCharacter> character)>;
  explicit CharacterLoader(Handler handler, QObject* parent = nullptr);

  void Load(const QString& path);
  void Cancel();
  [[nodiscard]] bool busy() const { return job_.running(); }

 signals:
  void busyChanged(bool busy);
  void progressChanged(double fraction, const QString& label);
  void cancelled(const QString& path);

 private:
  Handler handler_;
  QString current_;
  BackgroundJob job_;
};

}  // namespace choros::ui
