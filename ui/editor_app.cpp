#include "ui/editor_app.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QPalette>
#include <QStyleFactory>
#include <QThread>
#include <QTimer>
#include <cstdio>

#include "core/project/staged_pipeline.h"
#include "ui/controllers/character_controller.h"
#include "ui/controllers/file_controller.h"
#include "ui/controllers/language.h"
#include "ui/controllers/recompute_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/viewport.h"

// Q_INIT_RESOURCE must be used outside any namespace.
static void InitChorosResources() { Q_INIT_RESOURCE(resources); }

namespace choros::ui {
namespace {

// Lets the window's shortcuts through number fields. A focused QLineEdit (the editor of every spin
// box) claims all printable keys and Emacs-style Ctrl keys such as Ctrl+E in ShortcutOverride, so
// Ctrl+E (Export) or F (Frame Selected) did nothing after a click into a number; a spin box uses
// neither letters nor Ctrl keys other than the clipboard, select-all and undo ones.
class NumberFieldShortcutFilter : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::ShortcutOverride) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (widget == nullptr || !InSpinBox(widget)) return false;
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() < Qt::Key_A || key->key() > Qt::Key_Z) return false;
    const Qt::KeyboardModifiers mods = key->modifiers() & ~Qt::KeypadModifier;
    if (mods & (Qt::ControlModifier | Qt::MetaModifier)) {
      switch (key->key()) {
        case Qt::Key_A:
        case Qt::Key_C:
        case Qt::Key_V:
        case Qt::Key_X:
        case Qt::Key_Z:
        case Qt::Key_Y:
          return false;  // the field's own editing keys
        default:
          break;
      }
    }
    event->ignore();  // not claimed: the shortcut map triggers the window's action
    return true;
  }

 private:
  static bool InSpinBox(const QWidget* widget) {
    for (const QWidget* w = widget; w != nullptr && !w->isWindow(); w = w->parentWidget()) {
      if (qobject_cast<const QAbstractSpinBox*>(w) != nullptr) return true;
    }
    return false;
  }
};

}  // namespace

void InitEditorApplication(QApplication& app) {
  InitChorosResources();
  QApplication::setOrganizationName(QStringLiteral("Choros"));
  QApplication::setApplicationName(QStringLiteral("Choros"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  app.setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
  InstallTranslator();  // before any widget builds its texts
  app.installEventFilter(new NumberFieldShortcutFilter(&app));
  QPalette palette;
  const QColor window(0x2b, 0x2d, 0x31);
  const QColor base(0x1e, 0x1f, 0x22);
  const QColor text(0xdc, 0xdc, 0xe0);
  const QColor accent(0x3d, 0x8e, 0xd8);
  palette.setColor(QPalette::Window, window);
  palette.setColor(QPalette::WindowText, text);
  palette.setColor(QPalette::Base, base);
  palette.setColor(QPalette::AlternateBase, QColor(0x26, 0x28, 0x2b));
  palette.setColor(QPalette::ToolTipBase, QColor(0x3a, 0x3c, 0x41));
  palette.setColor(QPalette::ToolTipText, text);
  palette.setColor(QPalette::Text, text);
  palette.setColor(QPalette::Button, QColor(0x35, 0x37, 0x3c));
  palette.setColor(QPalette::ButtonText, text);
  palette.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
  palette.setColor(QPalette::Highlight, accent);
  palette.setColor(QPalette::HighlightedText, Qt::white);
  palette.setColor(QPalette::Link, accent);
  palette.setColor(QPalette::PlaceholderText, QColor(0x80, 0x80, 0x86));
  for (const QPalette::ColorRole role :
       {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
    palette.setColor(QPalette::Disabled, role, QColor(0x6e, 0x6e, 0x74));
  }
  // Fusion etches disabled texts (menu items among them) with a 1 px shadow in Light, which the
  // default palette makes white: on the dark menus the disabled items read as bright as the
  // enabled ones. The shadow takes the background's colour, so only the grey text remains.
  palette.setColor(QPalette::Disabled, QPalette::Light, window);
  app.setPalette(palette);
}

bool WaitForPipeline(MainWindow& window, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  // Takes load on a worker first; the recompute starts once they are in the document.
  while ((window.files()->loading() || !window.recompute()->idle()) &&
         clock.elapsed() < timeout_ms) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(2);
  }
  QApplication::processEvents();
  return !window.files()->loading() && window.recompute()->idle();
}

int RunScreenshot(const ScreenshotOptions& options) {
  MainWindowOptions window_options;
  window_options.restore_layout = false;
  window_options.error_dialogs = false;
  MainWindow window(window_options);
  QObject::connect(&window, &MainWindow::errorShown, [](const QString& title, const QString& m) {
    std::fprintf(stderr, "choros: %s: %s\n", qPrintable(title), qPrintable(m));
  });
  window.resize(options.size);
  window.show();
  bool load_failed = false;
  QObject::connect(window.files(), &FileController::loadFinished,
                   [&load_failed](const QString&, bool ok) { load_failed = load_failed || !ok; });
  if (!window.OpenInitial(options.input_path)) return 1;
  const bool finished = WaitForPipeline(window, options.timeout_ms);
  if (load_failed) return 1;  // the error was printed through errorShown
  if (!finished) {
    std::fprintf(stderr, "choros: the pipeline did not finish within %d ms\n", options.timeout_ms);
    return 1;
  }
  Document* document = window.document();
  if (document->result() && document->result()->has_dance()) {
    document->SetViewSource(ViewSource::kDance);
  }
  if (!options.character_path.isEmpty()) {
    bool character_done = false;
    bool character_ok = false;
    QObject::connect(window.characters(), &CharacterController::loadFinished, [&](bool ok) {
      character_done = true;
      character_ok = ok;
    });
    window.characters()->LoadFile(options.character_path);
    QElapsedTimer clock;
    clock.start();
    // Loaded, then retargeted onto (or the reason it cannot be).
    const auto retargeted = [document] {
      return document->character_dance().clip != nullptr ||
             !document->character_dance().note.isEmpty();
    };
    while ((!character_done || (character_ok && !retargeted())) &&
           clock.elapsed() < options.timeout_ms) {
      QApplication::processEvents(QEventLoop::AllEvents, 20);
      QThread::msleep(2);
    }
    if (!character_ok) return 1;  // the error was printed through errorShown
  }
  const int frame = options.frame >= 0 ? options.frame : document->frame_count() / 2;
  document->SetCurrentFrame(frame);
  if (window.viewport() != nullptr) window.viewport()->FrameDancer();
  // Let layouts settle and the viewport paint once.
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300) QApplication::processEvents(QEventLoop::AllEvents, 20);
  const QImage image = window.GrabImage();
  if (image.isNull() || !image.save(options.output_path)) {
    std::fprintf(stderr, "choros: cannot write the screenshot %s\n",
                 qPrintable(options.output_path));
    return 1;
  }
  std::fprintf(stderr, "choros: saved %s (%dx%d)\n", qPrintable(options.output_path), image.width(),
               image.height());
  return 0;
}

}  // namespace choros::ui
