#include "ui/workers/character_loader.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <limits>
#include <optional>

#include "core/base/task.h"

namespace choros::ui {
namespace {

// Height and floor of the rest pose: over the skinned vertices, or the joints without a mesh.
void MeasureRest(LoadedCharacter& loaded) {
  float lo = std::numeric_limits<float>::max();
  float hi = -lo;
  if (!loaded.mesh.primitives.empty()) {
    const std::vector<Eigen::Matrix4f> skinning =
        SkinningMatrices(loaded.character, CharacterRestMatrices(loaded.character));
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals;
    for (const CharacterPrimitive& primitive : loaded.mesh.primitives) {
      SkinPrimitive(primitive, skinning, positions, normals);
      for (const Eigen::Vector3f& p : positions) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
      }
    }
  } else {
    for (int j = 0; j < loaded.character.joint_count(); ++j) {
      const float y = static_cast<float>(loaded.character.RestPosition(j).y());
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  if (hi > lo) {
    loaded.rest_height = hi - lo;
    loaded.rest_floor = lo;
  }
}

}  // namespace

Result<LoadedCharacter> ReadCharacter(const QString& path, const TaskContext& task) {
  const std::string native = QDir::toNativeSeparators(path).toStdString();
  task.Report(0.05);
  Result<Character> character = LoadCharacter(native);
  if (!character.ok()) return character.error();
  if (task.Cancelled()) return CancelledError();
  task.Report(0.5);
  LoadedCharacter loaded;
  loaded.path = path;
  loaded.character = std::move(*character);
  if (loaded.character.format == CharacterFormat::kBvh) {
    loaded.mesh_note = QObject::tr("A BVH skeleton has no mesh: its skeleton is shown.");
  } else {
    Result<CharacterMeshData> mesh = LoadCharacterMesh(loaded.character);
    if (mesh.ok()) {
      loaded.mesh = std::move(*mesh);
    } else if (loaded.character.format == CharacterFormat::kGltf) {
      return mesh.error();
    } else {
      // An FBX/DAE without a skinned mesh (a mocap file loaded as its skeleton).
      loaded.mesh_note = QObject::tr("%1: its skeleton is shown.")
                             .arg(QString::fromStdString(mesh.error().message));
    }
  }
  if (task.Cancelled()) return CancelledError();
  task.Report(0.8);
  for (const CharacterImage& image : loaded.mesh.images) {
    QImage decoded;
    decoded.loadFromData(image.bytes.data(), static_cast<int>(image.bytes.size()));
    loaded.images.push_back(decoded.convertToFormat(QImage::Format_RGBA8888));
  }
  MeasureRest(loaded);
  task.Report(1.0);
  return loaded;
}

CharacterLoader::CharacterLoader(Handler handler, QObject* parent)
    : QObject(parent), handler_(std::move(handler)) {
  setObjectName(QStringLiteral("characterLoader"));
  connect(&job_, &BackgroundJob::progressChanged, this, &CharacterLoader::progressChanged);
}

void CharacterLoader::Load(const QString& path) {
  current_ = path;
  auto result = std::make_shared<std::optional<Result<LoadedCharacter>>>();
  emit busyChanged(true);
  job_.Start(
      tr("Loading character %1").arg(QFileInfo(path).fileName()),
      [result, path](const TaskContext& task) { *result = ReadCharacter(path, task); },
      [this, path, result] {
        emit busyChanged(false);
        Result<LoadedCharacter> loaded = std::move(**result);
        if (!loaded.ok() && IsCancelledError(loaded.error())) return;
        handler_(path, std::move(loaded));
      });
}

void CharacterLoader::Cancel() {
  if (!job_.Cancel()) return;
  emit busyChanged(false);
  emit cancelled(current_);
}

}  // namespace choros::ui
