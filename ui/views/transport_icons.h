// Transport and window icons. The SVGs in resources/icons are the source of truth; when the Qt SVG
// image plugin is missing (it is optional on Linux) the same shapes are painted here instead, so
// the buttons never come out blank.
#pragma once

#include <QIcon>
#include <QString>

namespace choros::ui {

// name: "play", "pause", "to_start", "to_end", "step_back", "step_forward", "loop", "open",
// "choros" (the application icon).
QIcon TransportIcon(const QString& name);

}  // namespace choros::ui
