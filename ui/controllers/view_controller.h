// ViewController: what the viewport shows and how it navigates. Take / dance toggle, current take,
// follow-root camera, trajectory, Blender or Maya navigation (remembered in QSettings), camera
// presets. The viewport may be absent (no OpenGL): the actions then only affect the document.
#pragma once

#include <QObject>
#include <vector>

class QAction;
class QActionGroup;
class QComboBox;

namespace choros::ui {

class Document;
class Viewport;

class ViewController : public QObject {
  Q_OBJECT

 public:
  ViewController(Document* document, Viewport* viewport, QObject* parent = nullptr);

  QAction* show_take_action() { return show_take_; }
  QAction* show_dance_action() { return show_dance_; }
  QAction* follow_root_action() { return follow_root_; }
  QAction* trajectory_action() { return trajectory_; }
  QAction* maya_navigation_action() { return maya_navigation_; }
  // Current-take selector for the tool bar (disabled with a single take).
  QComboBox* CreateTakeSelector(class QWidget* parent);
  // Sets the actions' (and the take selector's) texts with tr() again (the main window calls it
  // on a language change).
  void Retranslate();

 private:
  void UpdateSourceActions();

  Document* document_;
  Viewport* viewport_;
  QActionGroup* source_group_ = nullptr;
  QAction* show_take_ = nullptr;
  QAction* show_dance_ = nullptr;
  QAction* follow_root_ = nullptr;
  QAction* trajectory_ = nullptr;
  QAction* maya_navigation_ = nullptr;
  QComboBox* take_selector_ = nullptr;
};

}  // namespace choros::ui
