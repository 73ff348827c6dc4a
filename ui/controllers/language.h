// The editor's language: English source strings, a Greek translation (translations/choros_el.ts,
// compiled into the library as :/i18n/choros_el.qm). Chosen from the system locale unless the user
// picked one in View > Language (QSettings "language": "system", "en" or "el").
//
// Switching is live. Most widgets build their texts once, so instead of a retranslateUi() in every
// widget the translator remembers which source string (context, text, disambiguation, plural)
// produced every text it handed out, in either language. RetranslateApplication() then walks every
// widget, action, menu, dock, tab, combo box, spin box affix, chart and undo command and replaces
// each text it recognises: exactly, or as a template whose %1..%9 arguments are carried over
// ("Move Boundary %1 to Frame %2"), or with a trailing " (shortcut)" kept. Each text slot then
// remembers its source, so later switches need no matching. A text several sources share (the
// inspector's "Motion graph" and the main window's "Motion Graph" are both "Γράφος κίνησης") is
// given the source whose tr() context is the class of the object showing it or of its nearest
// ancestor. Texts that came from no tr() (file names, numbers, "English", "Ελληνικά") are left
// alone. Texts painted on demand call tr() at paint time and follow on the next repaint. Numbers
// follow too: the new language's locale becomes the default and every window takes it, so spin
// boxes reformat at once. Widgets also receive QEvent::LanguageChange, posted, so after the texts
// are rewritten (the inspector then re-measures its labels).
#pragma once

#include <QString>

class QMenu;
class QObject;
class QWidget;

namespace choros::ui {

inline constexpr char kLanguageSettingKey[] = "language";

// "en" or "el" for a setting value ("system" resolves through `system_locale_name`, e.g. "el_GR").
QString ResolveLanguage(const QString& setting, const QString& system_locale_name);

// Installs the translator of the language from QSettings (or of `setting` when not empty) on the
// application, replacing the one installed before. Returns the language code applied.
QString InstallTranslator(const QString& setting = QString());

// The language code in use ("en" or "el").
QString CurrentLanguage();

// `text`, produced by tr() in the previous language, in the current one (unchanged when it is not
// a known translated text).
QString RetranslateText(const QString& text);

// Retranslates every text of `root` and its descendants (see the header comment).
void RetranslateTree(QObject* root);

// Stores `setting` ("system", "en", "el"), installs its translator and retranslates every
// top-level widget. Returns the language code applied.
QString SwitchLanguage(const QString& setting);

// View > Language: System / English / Ελληνικά, radio actions that switch at once and store the
// setting.
QMenu* CreateLanguageMenu(QWidget* parent);

}  // namespace choros::ui
