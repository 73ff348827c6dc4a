// The editor's language: English source strings, a Greek translation (translations/choros_el.ts,
// compiled into the library as :/i18n/choros_el.qm). Chosen from the system locale unless the user
// picked one in View > Language (QSettings "language": "system", "en" or "el"), applied at the next
// start (widgets build their texts once).
#pragma once

#include <QString>

class QMenu;
class QWidget;

namespace choros::ui {

inline constexpr char kLanguageSettingKey[] = "language";

// "en" or "el" for a setting value ("system" resolves through `system_locale_name`, e.g. "el_GR").
QString ResolveLanguage(const QString& setting, const QString& system_locale_name);

// Installs the translator of the language from QSettings (or of `setting` when not empty) on the
// application, replacing the one installed before. Returns the language code applied.
QString InstallTranslator(const QString& setting = QString());

// View > Language: System / English / Ελληνικά, radio actions that store the setting.
QMenu* CreateLanguageMenu(QWidget* parent);

}  // namespace choros::ui
