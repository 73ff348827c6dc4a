#include "ui/controllers/language.h"

#include <QActionGroup>
#include <QApplication>
#include <QCoreApplication>
#include <QEvent>
#include <QLocale>
#include <QMenu>
#include <QSettings>
#include <QTranslator>
#include <memory>

namespace choros::ui {
namespace {

class LanguageText {
  Q_DECLARE_TR_FUNCTIONS(LanguageText)
};

// View > Language: its title and "System" follow the language; the languages' own names do not.
class LanguageMenu : public QMenu {
 public:
  explicit LanguageMenu(QWidget* parent) : QMenu(parent) {
    setObjectName(QStringLiteral("languageMenu"));
    auto* group = new QActionGroup(this);
    const QString current =
        QSettings().value(QLatin1String(kLanguageSettingKey), QStringLiteral("system")).toString();
    const std::pair<QString, QString> choices[] = {
        {QStringLiteral("system"), QString()},
        {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("el"), QStringLiteral("Ελληνικά")},
    };
    for (const auto& [code, label] : choices) {
      QAction* action = addAction(label);
      action->setCheckable(true);
      action->setChecked(code == current);
      action->setData(code);
      action->setObjectName(QStringLiteral("language_") + code);
      group->addAction(action);
      connect(action, &QAction::triggered, this, [code = code] { SwitchLanguage(code); });
      if (code == QStringLiteral("system")) system_ = action;
    }
    Retranslate();
  }

 protected:
  void changeEvent(QEvent* event) override {
    if (event->type() == QEvent::LanguageChange) Retranslate();
    QMenu::changeEvent(event);
  }

 private:
  void Retranslate() {
    setTitle(LanguageText::tr("&Language"));
    system_->setText(LanguageText::tr("System"));
  }

  QAction* system_ = nullptr;
};

std::unique_ptr<QTranslator> g_translator;
QString g_language = QStringLiteral("en");

}  // namespace

QString ResolveLanguage(const QString& setting, const QString& system_locale_name) {
  if (setting == QStringLiteral("en") || setting == QStringLiteral("el")) return setting;
  return system_locale_name.startsWith(QStringLiteral("el")) ? QStringLiteral("el")
                                                             : QStringLiteral("en");
}

QString InstallTranslator(const QString& setting) {
  const QString chosen =
      setting.isEmpty() ? QSettings()
                              .value(QLatin1String(kLanguageSettingKey), QStringLiteral("system"))
                              .toString()
                        : setting;
  QString language = ResolveLanguage(chosen, QLocale::system().name());
  std::unique_ptr<QTranslator> translator;
  if (language != QStringLiteral("en")) {
    translator = std::make_unique<QTranslator>();
    if (!translator->load(QStringLiteral(":/i18n/choros_%1.qm").arg(language))) {
      translator.reset();
      language = QStringLiteral("en");
    }
  }
  // Each of these posts QEvent::LanguageChange (English is the source text: no translator).
  if (g_translator) QCoreApplication::removeTranslator(g_translator.get());
  g_translator = std::move(translator);
  if (g_translator) QCoreApplication::installTranslator(g_translator.get());
  QLocale::setDefault(language == QStringLiteral("en") ? QLocale::system() : QLocale(language));
  g_language = language;
  return language;
}

QString CurrentLanguage() { return g_language; }

QString SwitchLanguage(const QString& setting) {
  QSettings().setValue(QLatin1String(kLanguageSettingKey), setting);
  const QString previous = g_language;
  const QString language = InstallTranslator(setting);
  for (QWidget* window : QApplication::topLevelWidgets()) {
    // Numbers too: a window without a locale of its own takes the new default and hands it down,
    // so every spin box reformats (and parses what is typed) in the new locale.
    if (!window->testAttribute(Qt::WA_SetLocale)) window->unsetLocale();
  }
  if (language == previous) {
    // No translator changed ("system" resolving to the language in use): nothing was posted.
    QEvent event(QEvent::LanguageChange);
    QCoreApplication::sendEvent(QCoreApplication::instance(), &event);
  }
  // The application posts one event to every top-level widget when its own arrives: two rounds.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
  return language;
}

QMenu* CreateLanguageMenu(QWidget* parent) { return new LanguageMenu(parent); }

}  // namespace choros::ui
