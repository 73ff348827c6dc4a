#include "ui/controllers/language.h"

#include <QAbstractBarSeries>
#include <QAbstractButton>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGroupBox>
#include <QHash>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenu>
#include <QMutex>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBox>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>
#include <QUndoView>
#include <QValueAxis>
#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

namespace choros::ui {
namespace {

class LanguageText {
  Q_DECLARE_TR_FUNCTIONS(LanguageText)
};

// Where a translated text came from: the arguments of QCoreApplication::translate.
struct SourceKey {
  QByteArray context;
  QByteArray source;
  QByteArray disambiguation;
  int n = -1;

  // One source whatever the count: a plural text is matched through its %n template.
  [[nodiscard]] bool SameSource(const SourceKey& other) const {
    return context == other.context && source == other.source &&
           disambiguation == other.disambiguation && (n < 0) == (other.n < 0);
  }
};

// How a shown text was made: its source and the arguments put into it.
struct Memo {
  SourceKey key;
  QStringList names;   // placeholder groups ("p1", "pn", ...)
  QStringList values;  // their arguments, parallel to names
};

// A known text with %1..%99 (or %n) placeholders, as an anchored pattern.
struct Template {
  QRegularExpression pattern;
  QStringList names;  // group names in order of first appearance ("p1", "pn", ...)
  SourceKey key;
  int literal_length = 0;
};

const QRegularExpression& PlaceholderPattern() {
  static const QRegularExpression pattern(QStringLiteral("%L?(\\d{1,2}|n)"));
  return pattern;
}

std::optional<Template> MakeTemplate(const QString& text, const SourceKey& key) {
  QString pattern;
  QStringList names;
  int literal_letters = 0;
  int literal_length = 0;
  qsizetype last = 0;
  const auto add_literal = [&](QStringView literal) {
    pattern += QRegularExpression::escape(literal.toString());
    literal_length += static_cast<int>(literal.size());
    for (QChar c : literal) literal_letters += c.isLetter() ? 1 : 0;
  };
  QRegularExpressionMatchIterator it = PlaceholderPattern().globalMatch(text);
  while (it.hasNext()) {
    const QRegularExpressionMatch match = it.next();
    add_literal(QStringView(text).mid(last, match.capturedStart() - last));
    const QString name = QStringLiteral("p") + match.captured(1);
    if (names.contains(name)) {
      pattern += QStringLiteral("\\k<%1>").arg(name);
    } else {
      names << name;
      pattern += QStringLiteral("(?<%1>.*?)").arg(name);
    }
    last = match.capturedEnd();
  }
  if (names.isEmpty()) return std::nullopt;
  add_literal(QStringView(text).mid(last));
  // "%1 s" or "%1: %2" would match nearly anything: a template needs words of its own.
  if (literal_letters < 3) return std::nullopt;
  Template result{QRegularExpression(QRegularExpression::anchoredPattern(pattern),
                                     QRegularExpression::DotMatchesEverythingOption),
                  names, key, literal_length};
  if (!result.pattern.isValid()) return std::nullopt;
  return result;
}

// Installed once, in front of the language's .qm: hands out the translation and remembers which
// source produced every text it handed out (in each language), for RetranslateText.
class RecordingTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation,
                    int n) const override {
    if (source == nullptr || *source == '\0') return {};
    QString result;
    {
      QMutexLocker lock(&mutex_);
      if (inner_) result = inner_->translate(context, source, disambiguation, n);
      const QString text = result.isEmpty() ? QString::fromUtf8(source) : result;
      QList<SourceKey>& sources = known_[text];
      SourceKey key{context, source, disambiguation, n};
      if (std::none_of(sources.cbegin(), sources.cend(),
                       [&](const SourceKey& known) { return known.SameSource(key); })) {
        sources.push_back(std::move(key));
        ++known_count_;
      }
    }
    return result;
  }
  bool isEmpty() const override { return false; }  // else installTranslator posts no event

  void SetInner(std::unique_ptr<QTranslator> inner) {
    QMutexLocker lock(&mutex_);
    inner_ = std::move(inner);
  }

  // The source of `text`: exact, a template with its arguments, or nullopt. A text several sources
  // share ("Motion graph" in the inspector and "Motion Graph" in the main window are both
  // "Γράφος κίνησης") is given the source whose context is the class of `owner` or of its nearest
  // ancestor: tr() takes its context from the class that calls it, and that class built the text.
  std::optional<Memo> Match(const QString& text, const QObject* owner = nullptr) const {
    if (text.isEmpty()) return std::nullopt;
    QList<SourceKey> exact;
    std::vector<Template> templates;
    {
      QMutexLocker lock(&mutex_);
      const auto it = known_.constFind(text);
      if (it != known_.constEnd()) {
        for (const SourceKey& key : *it) {
          if (key.n < 0) exact.push_back(key);
        }
      }
      if (templates_size_ != known_count_) RebuildTemplates();
      templates = templates_;
    }
    if (!exact.isEmpty()) {
      std::vector<const SourceKey*> candidates;
      for (const SourceKey& key : exact) candidates.push_back(&key);
      return Memo{*Nearest(candidates, owner), {}, {}};
    }
    // The most specific templates that match (templates_ is sorted by literal length).
    std::vector<const Template*> matching;
    for (const Template& t : templates) {
      if (!matching.empty() && t.literal_length < matching.front()->literal_length) break;
      if (t.pattern.match(text).hasMatch()) matching.push_back(&t);
    }
    if (matching.empty()) return std::nullopt;
    std::vector<const SourceKey*> candidates;
    for (const Template* t : matching) candidates.push_back(&t->key);
    const SourceKey* chosen = Nearest(candidates, owner);
    const Template& t = **std::find_if(matching.begin(), matching.end(),
                                       [&](const Template* m) { return &m->key == chosen; });
    const QRegularExpressionMatch match = t.pattern.match(text);
    Memo memo{t.key, t.names, {}};
    for (const QString& name : t.names) memo.values << match.captured(name);
    return memo;
  }

  // The text of `memo` in the current language.
  static QString Apply(const Memo& memo) {
    const qsizetype n_index = memo.names.indexOf(QStringLiteral("pn"));
    const int n = memo.key.n >= 0 && n_index >= 0 ? memo.values[n_index].toInt() : memo.key.n;
    const QString translated = Translate(memo.key, n);
    QString out;
    qsizetype last = 0;
    QRegularExpressionMatchIterator it = PlaceholderPattern().globalMatch(translated);
    while (it.hasNext()) {
      const QRegularExpressionMatch p = it.next();
      const qsizetype index = memo.names.indexOf(QStringLiteral("p") + p.captured(1));
      out += QStringView(translated).mid(last, p.capturedStart() - last);
      out += index >= 0 ? memo.values[index] : p.captured(0);
      last = p.capturedEnd();
    }
    out += QStringView(translated).mid(last);
    return out;
  }

  QString Retranslate(const QString& text, const QObject* owner = nullptr) const {
    if (const std::optional<Memo> memo = Match(text, owner)) return Apply(*memo);
    // "Tool tip (Ctrl+K)": the shortcut appended to a translated text.
    const qsizetype open = text.lastIndexOf(QStringLiteral(" ("));
    if (open > 0 && text.endsWith(QLatin1Char(')'))) {
      const QString head = text.left(open);
      const QString translated = Retranslate(head, owner);
      if (translated != head) return translated + text.mid(open);
    }
    return text;
  }

 private:
  static QString Translate(const SourceKey& key, int n) {
    return QCoreApplication::translate(
        key.context.constData(), key.source.constData(),
        key.disambiguation.isEmpty() ? nullptr : key.disambiguation.constData(), n);
  }

  // The candidate whose context is the class (or a base class) of `owner` or of its nearest
  // ancestor; the first one recorded when no ancestor names any.
  static const SourceKey* Nearest(const std::vector<const SourceKey*>& candidates,
                                  const QObject* owner) {
    if (candidates.size() == 1) return candidates.front();
    for (const QObject* o = owner; o != nullptr; o = o->parent()) {
      for (const QMetaObject* meta = o->metaObject(); meta != nullptr; meta = meta->superClass()) {
        for (const SourceKey* key : candidates) {
          if (key->context == meta->className()) return key;
        }
      }
    }
    return candidates.front();
  }

  void RebuildTemplates() const {  // mutex_ held
    templates_.clear();
    for (auto it = known_.constBegin(); it != known_.constEnd(); ++it) {
      if (!it.key().contains(QLatin1Char('%'))) continue;
      for (const SourceKey& key : it.value()) {
        if (std::optional<Template> t = MakeTemplate(it.key(), key)) {
          templates_.push_back(std::move(*t));
        }
      }
    }
    // The most specific template first.
    std::stable_sort(
        templates_.begin(), templates_.end(),
        [](const Template& a, const Template& b) { return a.literal_length > b.literal_length; });
    templates_size_ = known_count_;
  }

  mutable QMutex mutex_;
  std::unique_ptr<QTranslator> inner_;
  mutable QHash<QString, QList<SourceKey>> known_;  // every source of each text handed out
  mutable qsizetype known_count_ = 0;               // sources in known_
  mutable std::vector<Template> templates_;
  mutable qsizetype templates_size_ = -1;
};

RecordingTranslator* g_translator = nullptr;
QString g_language = QStringLiteral("en");

// QAction derives its tool tip from the text unless one was set; leave derived ones alone.
bool IsDerivedToolTip(const QAction& action) {
  QString stripped = action.text();
  stripped.remove(QStringLiteral("..."));
  stripped.remove(QChar(0x2026));
  for (qsizetype i = 0; i < stripped.size(); ++i) {
    if (stripped[i] == QLatin1Char('&')) stripped.remove(i, 1);
  }
  return action.toolTip() == stripped.trimmed();
}

// Every text an object shows remembers its source (a dynamic property per text slot), so a text
// shared by two sources ("Motion graph" and "Motion Graph" are both "Γράφος κίνησης") goes back to
// the right one. Layout: last text shown, context, source, disambiguation, n, then name/value
// pairs.
QStringList EncodeMemo(const QString& shown, const Memo& memo) {
  QStringList fields{shown, QString::fromUtf8(memo.key.context), QString::fromUtf8(memo.key.source),
                     QString::fromUtf8(memo.key.disambiguation), QString::number(memo.key.n)};
  for (qsizetype i = 0; i < memo.names.size(); ++i) fields << memo.names[i] << memo.values[i];
  return fields;
}

std::optional<Memo> DecodeMemo(const QStringList& fields, const QString& shown) {
  if (fields.size() < 5 || fields[0] != shown) return std::nullopt;  // changed since: re-match
  Memo memo{
      {fields[1].toUtf8(), fields[2].toUtf8(), fields[3].toUtf8(), fields[4].toInt()}, {}, {}};
  for (qsizetype i = 5; i + 1 < fields.size(); i += 2) {
    memo.names << fields[i];
    memo.values << fields[i + 1];
  }
  return memo;
}

// Retranslates one text slot of `owner` (`slot` names it, e.g. "text" or "item3").
template <typename Get, typename Set>
void Update(QObject* owner, const QByteArray& slot, Get get, Set set) {
  const QString before = get();
  if (before.isEmpty() || g_translator == nullptr) return;
  const QByteArray property = QByteArrayLiteral("_choros_tr_") + slot;
  std::optional<Memo> memo =
      owner != nullptr ? DecodeMemo(owner->property(property.constData()).toStringList(), before)
                       : std::nullopt;
  if (!memo) memo = g_translator->Match(before, owner);
  if (!memo) {
    // e.g. a tool tip with its shortcut
    const QString after = g_translator->Retranslate(before, owner);
    if (after != before) set(after);
    return;
  }
  const QString after = RecordingTranslator::Apply(*memo);
  if (owner != nullptr) owner->setProperty(property.constData(), EncodeMemo(after, *memo));
  if (after != before) set(after);
}

template <typename Get, typename Set>
void Update(Get get, Set set) {
  Update(nullptr, QByteArray(), get, set);
}

void RetranslateChart(QChart* chart) {
  Update(
      chart, QByteArrayLiteral("title"), [&] { return chart->title(); },
      [&](const QString& t) { chart->setTitle(t); });
  for (QAbstractAxis* axis : chart->axes()) {
    Update(
        axis, QByteArrayLiteral("titleText"), [&] { return axis->titleText(); },
        [&](const QString& t) { axis->setTitleText(t); });
  }
  for (QAbstractSeries* series : chart->series()) {
    Update(
        series, QByteArrayLiteral("name"), [&] { return series->name(); },
        [&](const QString& t) { series->setName(t); });
    if (auto* bars = qobject_cast<QAbstractBarSeries*>(series)) {
      for (QBarSet* set : bars->barSets()) {
        Update(
            set, QByteArrayLiteral("label"), [&] { return set->label(); },
            [&](const QString& t) { set->setLabel(t); });
      }
    }
  }
}

void RetranslateWidget(QWidget* w) {
  Update(
      w, QByteArrayLiteral("windowTitle"), [&] { return w->windowTitle(); },
      [&](const QString& t) { w->setWindowTitle(t); });
  Update(
      w, QByteArrayLiteral("toolTip"), [&] { return w->toolTip(); },
      [&](const QString& t) { w->setToolTip(t); });
  Update(
      w, QByteArrayLiteral("statusTip"), [&] { return w->statusTip(); },
      [&](const QString& t) { w->setStatusTip(t); });
  Update(
      w, QByteArrayLiteral("whatsThis"), [&] { return w->whatsThis(); },
      [&](const QString& t) { w->setWhatsThis(t); });
  if (auto* menu = qobject_cast<QMenu*>(w)) {
    Update(
        menu, QByteArrayLiteral("title"), [&] { return menu->title(); },
        [&](const QString& t) { menu->setTitle(t); });
  } else if (auto* label = qobject_cast<QLabel*>(w)) {
    Update(
        label, QByteArrayLiteral("text"), [&] { return label->text(); },
        [&](const QString& t) { label->setText(t); });
  } else if (auto* button = qobject_cast<QAbstractButton*>(w)) {
    auto* tool = qobject_cast<QToolButton*>(w);
    if (tool == nullptr || tool->defaultAction() == nullptr) {
      Update(
          button, QByteArrayLiteral("text"), [&] { return button->text(); },
          [&](const QString& t) { button->setText(t); });
    }
  } else if (auto* group = qobject_cast<QGroupBox*>(w)) {
    Update(
        group, QByteArrayLiteral("title"), [&] { return group->title(); },
        [&](const QString& t) { group->setTitle(t); });
  } else if (auto* line = qobject_cast<QLineEdit*>(w)) {
    Update(
        line, QByteArrayLiteral("placeholderText"), [&] { return line->placeholderText(); },
        [&](const QString& t) { line->setPlaceholderText(t); });
  } else if (auto* combo = qobject_cast<QComboBox*>(w)) {
    const QSignalBlocker blocker(combo);  // the current text changes, the choice does not
    for (int i = 0; i < combo->count(); ++i) {
      Update(
          combo, QByteArrayLiteral("itemText") + QByteArray::number(i),
          [&] { return combo->itemText(i); }, [&](const QString& t) { combo->setItemText(i, t); });
      Update(
          combo, QByteArrayLiteral("itemData") + QByteArray::number(i),
          [&] { return combo->itemData(i, Qt::ToolTipRole).toString(); },
          [&](const QString& t) { combo->setItemData(i, t, Qt::ToolTipRole); });
    }
  } else if (auto* tabs = qobject_cast<QTabWidget*>(w)) {
    for (int i = 0; i < tabs->count(); ++i) {
      Update(
          tabs, QByteArrayLiteral("tabText") + QByteArray::number(i),
          [&] { return tabs->tabText(i); }, [&](const QString& t) { tabs->setTabText(i, t); });
      Update(
          tabs, QByteArrayLiteral("tabToolTip") + QByteArray::number(i),
          [&] { return tabs->tabToolTip(i); },
          [&](const QString& t) { tabs->setTabToolTip(i, t); });
    }
  } else if (auto* box = qobject_cast<QToolBox*>(w)) {
    for (int i = 0; i < box->count(); ++i) {
      Update(
          box, QByteArrayLiteral("itemText") + QByteArray::number(i),
          [&] { return box->itemText(i); }, [&](const QString& t) { box->setItemText(i, t); });
    }
  } else if (auto* undo_view = qobject_cast<QUndoView*>(w)) {
    Update(
        undo_view, QByteArrayLiteral("emptyLabel"), [&] { return undo_view->emptyLabel(); },
        [&](const QString& t) { undo_view->setEmptyLabel(t); });
    undo_view->viewport()->update();
  } else if (auto* progress = qobject_cast<QProgressBar*>(w)) {
    Update(
        progress, QByteArrayLiteral("format"), [&] { return progress->format(); },
        [&](const QString& t) { progress->setFormat(t); });
  } else if (auto* status = qobject_cast<QStatusBar*>(w)) {
    Update(
        status, QByteArrayLiteral("currentMessage"), [&] { return status->currentMessage(); },
        [&](const QString& t) { status->showMessage(t, 8000); });
  } else if (auto* chart_view = qobject_cast<QChartView*>(w)) {
    if (chart_view->chart() != nullptr) RetranslateChart(chart_view->chart());
  }
  if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) {
    Update(
        spin, QByteArrayLiteral("specialValueText"), [&] { return spin->specialValueText(); },
        [&](const QString& t) { spin->setSpecialValueText(t); });
    if (auto* s = qobject_cast<QSpinBox*>(w)) {
      Update(
          s, QByteArrayLiteral("prefix"), [&] { return s->prefix(); },
          [&](const QString& t) { s->setPrefix(t); });
      Update(
          s, QByteArrayLiteral("suffix"), [&] { return s->suffix(); },
          [&](const QString& t) { s->setSuffix(t); });
    } else if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) {
      Update(
          d, QByteArrayLiteral("prefix"), [&] { return d->prefix(); },
          [&](const QString& t) { d->setPrefix(t); });
      Update(
          d, QByteArrayLiteral("suffix"), [&] { return d->suffix(); },
          [&](const QString& t) { d->setSuffix(t); });
    }
  }
}

void RetranslateObject(QObject* object) {
  if (auto* action = qobject_cast<QAction*>(object)) {
    const bool derived_tip = IsDerivedToolTip(*action);
    Update(
        action, QByteArrayLiteral("text"), [&] { return action->text(); },
        [&](const QString& t) { action->setText(t); });
    if (!derived_tip) {
      Update(
          action, QByteArrayLiteral("toolTip"), [&] { return action->toolTip(); },
          [&](const QString& t) { action->setToolTip(t); });
    }
    Update(
        action, QByteArrayLiteral("statusTip"), [&] { return action->statusTip(); },
        [&](const QString& t) { action->setStatusTip(t); });
  } else if (auto* widget = qobject_cast<QWidget*>(object)) {
    RetranslateWidget(widget);
  } else if (auto* stack = qobject_cast<QUndoStack*>(object)) {
    for (int i = 0; i < stack->count(); ++i) {
      // The stack owns its commands; only their (display) text changes.
      auto* command = const_cast<QUndoCommand*>(stack->command(i));
      Update([&] { return command->text(); }, [&](const QString& t) { command->setText(t); });
    }
  }
}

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
  std::unique_ptr<QTranslator> inner;
  if (language != QStringLiteral("en")) {
    inner = std::make_unique<QTranslator>();
    if (!inner->load(QStringLiteral(":/i18n/choros_%1.qm").arg(language))) {
      inner.reset();
      language = QStringLiteral("en");
    }
  }
  if (g_translator == nullptr) g_translator = new RecordingTranslator;
  g_translator->SetInner(std::move(inner));
  // Re-installing posts QEvent::LanguageChange to every widget.
  QCoreApplication::removeTranslator(g_translator);
  QCoreApplication::installTranslator(g_translator);
  QLocale::setDefault(language == QStringLiteral("en") ? QLocale::system() : QLocale(language));
  g_language = language;
  return language;
}

QString CurrentLanguage() { return g_language; }

QString RetranslateText(const QString& text) {
  return g_translator != nullptr ? g_translator->Retranslate(text) : text;
}

void RetranslateTree(QObject* root) {
  if (root == nullptr) return;
  RetranslateObject(root);
  for (QObject* child : root->findChildren<QObject*>()) RetranslateObject(child);
}

QString SwitchLanguage(const QString& setting) {
  QSettings().setValue(QLatin1String(kLanguageSettingKey), setting);
  const QString language = InstallTranslator(setting);
  for (QWidget* window : QApplication::topLevelWidgets()) {
    // Numbers too: a window without a locale of its own takes the new default and hands it down,
    // so every spin box reformats (and parses what is typed) in the new locale.
    if (!window->testAttribute(Qt::WA_SetLocale)) window->unsetLocale();
    RetranslateTree(window);
    window->update();
  }
  return language;
}

QMenu* CreateLanguageMenu(QWidget* parent) {
  auto* menu = new QMenu(LanguageText::tr("&Language"), parent);
  menu->setObjectName(QStringLiteral("languageMenu"));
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
    action->setObjectName(QStringLiteral("language_") + code);
    group->addAction(action);
    QObject::connect(action, &QAction::triggered, menu, [code = code] { SwitchLanguage(code); });
  }
  return menu;
}

}  // namespace choros::ui
