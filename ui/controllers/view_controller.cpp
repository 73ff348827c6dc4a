#include "ui/controllers/view_controller.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QSettings>
#include <QSignalBlocker>

#include "core/project/staged_pipeline.h"
#include "ui/document/document.h"
#include "ui/views/viewport.h"

namespace choros::ui {
namespace {

QString WithShortcut(const QString& text, const QAction* action) {
  return QStringLiteral("%1 (%2)").arg(text, action->shortcut().toString(QKeySequence::NativeText));
}

}  // namespace

ViewController::ViewController(Document* document, Viewport* viewport, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport) {
  source_group_ = new QActionGroup(this);
  show_take_ = new QAction(source_group_);
  show_take_->setCheckable(true);
  show_take_->setChecked(true);
  show_take_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::Key_1));
  show_dance_ = new QAction(source_group_);
  show_dance_->setCheckable(true);
  show_dance_->setShortcut(QKeySequence(Qt::ControlModifier | Qt::Key_2));
  connect(show_take_, &QAction::triggered, this,
          [this] { document_->SetViewSource(ViewSource::kTake); });
  connect(show_dance_, &QAction::triggered, this,
          [this] { document_->SetViewSource(ViewSource::kDance); });
  connect(document_, &Document::resultChanged, this, &ViewController::UpdateSourceActions);
  connect(document_, &Document::displayedClipChanged, this, &ViewController::UpdateSourceActions);

  QSettings settings;
  follow_root_ = new QAction(this);
  follow_root_->setCheckable(true);
  follow_root_->setShortcut(QKeySequence(Qt::ShiftModifier | Qt::Key_F));
  trajectory_ = new QAction(this);
  trajectory_->setCheckable(true);
  trajectory_->setChecked(settings.value(QStringLiteral("viewport/trajectory"), true).toBool());
  maya_navigation_ = new QAction(this);
  maya_navigation_->setCheckable(true);
  maya_navigation_->setChecked(
      settings.value(QStringLiteral("viewport/mayaNavigation"), false).toBool());
  Retranslate();

  if (viewport_ != nullptr) {
    connect(follow_root_, &QAction::toggled, viewport_, &Viewport::SetFollowRoot);
    connect(trajectory_, &QAction::toggled, viewport_, &Viewport::SetShowTrajectory);
    viewport_->SetShowTrajectory(trajectory_->isChecked());
    auto apply_navigation = [this](bool maya) {
      viewport_->SetNavigationStyle(maya ? NavigationStyle::kMaya : NavigationStyle::kBlender);
      viewport_->update();
    };
    apply_navigation(maya_navigation_->isChecked());
    connect(maya_navigation_, &QAction::toggled, viewport_, apply_navigation);
  } else {
    for (QAction* action : {follow_root_, trajectory_, maya_navigation_}) action->setEnabled(false);
  }
  connect(trajectory_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue(QStringLiteral("viewport/trajectory"), on); });
  connect(maya_navigation_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue(QStringLiteral("viewport/mayaNavigation"), on); });
  UpdateSourceActions();
}

void ViewController::Retranslate() {
  show_take_->setText(tr("Source &Take"));
  show_take_->setToolTip(WithShortcut(tr("Show the captured take"), show_take_));
  show_dance_->setText(tr("Synthesised &Dance"));
  show_dance_->setToolTip(WithShortcut(tr("Show the synthesised dance"), show_dance_));
  follow_root_->setText(tr("&Follow Root"));
  follow_root_->setToolTip(WithShortcut(tr("Camera travels with the dancer"), follow_root_));
  trajectory_->setText(tr("Root &Trajectory"));
  trajectory_->setToolTip(tr("Show the path of the root on the ground"));
  maya_navigation_->setText(tr("&Maya Navigation (Alt+LMB/MMB/RMB)"));
  maya_navigation_->setToolTip(
      tr("Alt+LMB orbit, Alt+MMB pan, Alt+RMB zoom instead of Blender's MMB, Shift+MMB, wheel"));
  if (take_selector_ != nullptr) take_selector_->setToolTip(tr("Current take"));
}

void ViewController::UpdateSourceActions() {
  const bool has_dance = document_->result() && document_->result()->has_dance();
  show_dance_->setEnabled(has_dance);
  const QSignalBlocker block_take(show_take_);
  const QSignalBlocker block_dance(show_dance_);
  (document_->showing_dance() ? show_dance_ : show_take_)->setChecked(true);
}

QComboBox* ViewController::CreateTakeSelector(QWidget* parent) {
  auto* box = new QComboBox(parent);
  box->setObjectName(QStringLiteral("takeSelector"));
  take_selector_ = box;
  box->setToolTip(tr("Current take"));
  box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  auto refill = [this, box] {
    const QSignalBlocker block(box);
    box->clear();
    for (int t = 0; t < static_cast<int>(document_->takes().size()); ++t) {
      box->addItem(document_->TakeName(t));
    }
    box->setCurrentIndex(document_->current_take());
    box->setEnabled(box->count() > 1);
  };
  connect(document_, &Document::takesChanged, box, refill);
  connect(document_, &Document::currentTakeChanged, box, [box](int take) {
    const QSignalBlocker block(box);
    box->setCurrentIndex(take);
  });
  connect(box, qOverload<int>(&QComboBox::activated), document_, &Document::SetCurrentTake);
  refill();
  return box;
}

}  // namespace choros::ui
