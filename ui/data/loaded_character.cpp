#include "ui/data/loaded_character.h"

#include <QFileInfo>

namespace choros::ui {

QString LoadedCharacter::name() const { return QFileInfo(path).completeBaseName(); }

}  // namespace choros::ui
