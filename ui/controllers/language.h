// The editor's language: English source strings, a Greek translation (translations/choros_el.ts,
// compiled into the library as :/i18n/choros_el.qm). Chosen from the system locale unless the user
// picked one in View > Language (QSettings "language": "system", "en" or "el").
//
// Switching is live through Qt's own mechanism: installing the translator sends
// QEvent::LanguageChange to every widget, and each widget that shows texts sets them again with
// tr() in its changeEvent (Retranslate()); the main window does it for its controllers, which are
// QObjects without a changeEvent. Texts painted on demand call tr() at paint time and follow on
// the repaint. Numbers follow too: the new language's locale becomes the default and every window
// takes it, so spin boxes reformat at once.
#pragma once

#include <QString>

class QMenu;
class QWidget;

namespace choros::ui {

inline constexpr char kLanguageSettingKey[] = "language";

// "en" or "el" for a setting value ("system" resolves through `system_locale_name`, e.g. "el_GR").
QString ResolveLanguage(const QString& setting, const QString& system_locale_name);

// Installs the translator of the language from QSettings (or of `setting` when not empty) on the
// application, replacing the one installed before, and makes its locale the default. Returns the
// language code applied. The LanguageChange events it causes are posted (see SwitchLanguage).
QString InstallTranslator(const QString& setting = QString());

// The language code in use ("en" or "el").
QString CurrentLanguage();

// Stores `setting` ("system", "en", "el"), installs its translator, gives every top-level widget
// the new locale and delivers the LanguageChange events at once, so every text has changed when
// it returns. Returns the language code applied.
QString SwitchLanguage(const QString& setting);

// View > Language: System / English / Ελληνικά, radio actions that switch at once and store the
// setting. The menu retranslates its own title.
QMenu* CreateLanguageMenu(QWidget* parent);

}  // namespace choros::ui
