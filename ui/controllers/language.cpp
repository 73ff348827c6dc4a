#include "ui/controllers/language.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTranslator>

namespace choros::ui {
namespace {

class LanguageText {
  Q_DECLARE_TR_FUNCTIONS(LanguageText)
};

QTranslator* g_translator = nullptr;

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
  const QString language = ResolveLanguage(chosen, QLocale::system().name());
  if (g_translator != nullptr) {
    QCoreApplication::removeTranslator(g_translator);
    delete g_translator;
    g_translator = nullptr;
  }
  if (language == QStringLiteral("en")) return language;
  auto* translator = new QTranslator;
  if (!translator->load(QStringLiteral(":/i18n/choros_%1.qm").arg(language))) {
    delete translator;
    return QStringLiteral("en");
  }
  QCoreApplication::installTranslator(translator);
  g_translator = translator;
  QLocale::setDefault(QLocale(language));
  return language;
}

QMenu* CreateLanguageMenu(QWidget* parent) {
  auto* menu = new QMenu(LanguageText::tr("&Language"), parent);
  auto* group = new QActionGroup(menu);
  const QString current =
      QSettings().value(QLatin1String(kLanguageSettingKey), QStringLiteral("system")).toString();
  const std::pair<QString, QString> choices[] = {
      {QStringLiteral("system"), LanguageText::tr("System")},
      {QStringLiteral("en"), QStringLiteral("English")},
      {QStringLiteral("el"), QStringLiteral("Ελληνικά")},
  };
  for (const auto& [code, label] : choices) {
    QAction* action = menu->addAction(label);
    action->setCheckable(true);
    action->setChecked(code == current);
    action->setData(code);
    group->addAction(action);
    QObject::connect(action, &QAction::triggered, menu, [parent, code = code] {
      QSettings().setValue(QLatin1String(kLanguageSettingKey), code);
      QMessageBox::information(parent, LanguageText::tr("Language"),
                               LanguageText::tr("The language changes when Choros starts again."));
    });
  }
  return menu;
}

}  // namespace choros::ui
