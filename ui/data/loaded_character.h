// A rigged character as the editor holds it: what CharacterLoader reads (ui/workers), the document
// keeps and the viewport draws. Plain data; reading one is the loader's business.
#pragma once

#include <QImage>
#include <QString>
#include <vector>

#include "core/retarget/character.h"
#include "core/retarget/character_mesh.h"

namespace choros::ui {

struct LoadedCharacter {
  QString path;
  Character character;
  CharacterMeshData mesh;      // no primitives when the format's mesh is not drawn
  std::vector<QImage> images;  // mesh.images decoded (a null image when undecodable)
  QString mesh_note;           // why there is no mesh, when there is none
  [[nodiscard]] QString name() const;
  // Scene-space height of the rest-pose skin (or skeleton without a mesh), and its lowest point.
  float rest_height = 1.0f;
  float rest_floor = 0.0f;
};

}  // namespace choros::ui
