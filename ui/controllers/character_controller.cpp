#include "ui/controllers/character_controller.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QToolButton>

#include "core/base/file_util.h"
#include "core/base/task.h"
#include "core/project/project.h"
#include "core/retarget/character_export.h"
#include "ui/commands/character_commands.h"
#include "ui/controllers/character_retargeter.h"
#include "ui/dialogs/joint_map_dialog.h"
#include "ui/document/document.h"
#include "ui/document/project_mapping.h"
#include "ui/views/task_status_widget.h"
#include "ui/views/viewport.h"
#include "ui/workers/character_loader.h"

namespace choros::ui {

CharacterController::CharacterController(Document* document, Viewport* viewport,
                                         QWidget* dialog_parent, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), dialog_parent_(dialog_parent) {
  setObjectName(QStringLiteral("characterController"));
  loader_ = new CharacterLoader(
      [this](const QString& path, Result<LoadedCharacter> loaded) {
        Finish(path, std::move(loaded));
      },
      this);
  // The displayed clip follows onto the character (retargeted on a worker) whenever either changes.
  new CharacterRetargeter(document_, this);
  connect(loader_, &CharacterLoader::busyChanged, this, &CharacterController::busyChanged);
  connect(loader_, &CharacterLoader::progressChanged, this, &CharacterController::progressChanged);
  connect(loader_, &CharacterLoader::cancelled, this, [this](const QString& path) {
    emit statusMessage(tr("Loading %1 cancelled").arg(QFileInfo(path).fileName()));
  });

  load_ = new QAction(this);
  load_->setObjectName(QStringLiteral("loadCharacterAction"));
  connect(load_, &QAction::triggered, this, [this] {
    const QString filter = OpenFilter();
    const QString path =
        open_dialog_
            ? open_dialog_(filter)
            : QFileDialog::getOpenFileName(dialog_parent_, tr("Load Character"), QString(), filter);
    if (!path.isEmpty()) LoadFile(path);
  });
  unload_ = new QAction(this);
  unload_->setObjectName(QStringLiteral("unloadCharacterAction"));
  connect(unload_, &QAction::triggered, this, &CharacterController::Unload);
  joint_map_ = new QAction(this);
  joint_map_->setObjectName(QStringLiteral("jointMapAction"));
  connect(joint_map_, &QAction::triggered, this, [this] {
    JointMapDialog* dialog = joint_map_dialog();
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
  });

  export_ = new QAction(this);
  export_->setObjectName(QStringLiteral("exportCharacterAction"));
  connect(export_, &QAction::triggered, this, [this] {
    const QString filter = tr("GLB (*.glb);;FBX (*.fbx)");
    const QString path =
        save_dialog_ ? save_dialog_(filter)
                     : QFileDialog::getSaveFileName(dialog_parent_, tr("Export Dance on Character"),
                                                    QString(), filter);
    if (!path.isEmpty()) ExportTo(path);
  });
  connect(&export_job_, &BackgroundJob::progressChanged, this,
          &CharacterController::progressChanged);
  connect(document_, &Document::characterDanceChanged, this, &CharacterController::UpdateActions);

  QSettings settings;
  skeleton_ = new QAction(this);
  skeleton_->setObjectName(QStringLiteral("characterSkeletonAction"));
  skeleton_->setCheckable(true);
  skeleton_->setChecked(
      settings.value(QStringLiteral("viewport/characterSkeleton"), false).toBool());
  overlay_ = new QAction(this);
  overlay_->setObjectName(QStringLiteral("overlayCharacterAction"));
  overlay_->setCheckable(true);
  overlay_->setChecked(
      settings.value(QStringLiteral("viewport/characterOverlaid"), false).toBool());
  connect(skeleton_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue(QStringLiteral("viewport/characterSkeleton"), on); });
  connect(overlay_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue(QStringLiteral("viewport/characterOverlaid"), on); });
  Retranslate();
  if (viewport_ != nullptr) {
    viewport_->SetShowCharacterSkeleton(skeleton_->isChecked());
    viewport_->SetCharacterOverlaid(overlay_->isChecked());
    connect(skeleton_, &QAction::toggled, viewport_, &Viewport::SetShowCharacterSkeleton);
    connect(overlay_, &QAction::toggled, viewport_, &Viewport::SetCharacterOverlaid);
  }
  connect(document_, &Document::characterChanged, this, &CharacterController::UpdateActions);
  UpdateActions();
}

void CharacterController::Retranslate() {
  load_->setText(tr("Load &Character…"));
  load_->setToolTip(tr("Show the dance on a rigged character (glTF/GLB, FBX, DAE or BVH)"));
  unload_->setText(tr("&Unload Character"));
  joint_map_->setText(tr("Joint &Map…"));
  joint_map_->setToolTip(
      tr("Show and edit which joint of the dance each joint of the character follows"));
  export_->setText(tr("Export Dance on &Character…"));
  export_->setToolTip(
      tr("Save the clip shown in the viewport, retargeted onto the character, as "
         "GLB with the character's mesh, skin and textures"));
  skeleton_->setText(tr("Character &Skeleton"));
  skeleton_->setToolTip(tr("Draw the character's skeleton over its mesh"));
  overlay_->setText(tr("&Overlay Character"));
  overlay_->setToolTip(tr("Draw the character where the source dancer is, instead of beside it"));
}

CharacterController::~CharacterController() = default;

QString CharacterController::OpenFilter() {
  return tr(
      "Characters (*.glb *.gltf *.fbx *.dae *.bvh);;glTF (*.glb *.gltf);;FBX (*.fbx);;"
      "COLLADA (*.dae);;BVH skeleton (*.bvh);;All files (*)");
}

void CharacterController::LoadFile(const QString& path) { loader_->Load(path); }

JointMapDialog* CharacterController::joint_map_dialog() {
  if (joint_map_dialog_ == nullptr) {
    joint_map_dialog_ = new JointMapDialog(document_, dialog_parent_);
    joint_map_dialog_->setWindowFlag(Qt::Tool);
    connect(joint_map_dialog_, &JointMapDialog::errorOccurred, this,
            &CharacterController::errorOccurred);
    connect(joint_map_dialog_, &JointMapDialog::statusMessage, this,
            &CharacterController::statusMessage);
    connect(this, &QObject::destroyed, joint_map_dialog_, &QObject::deleteLater);
  }
  return joint_map_dialog_;
}

void CharacterController::Unload() {
  if (document_->character() == nullptr) return;
  document_->undo_stack()->push(
      new SetCharacterCommand(document_, nullptr, nullptr, tr("Unload Character")));
  emit statusMessage(tr("Character unloaded"));
}

void CharacterController::Cancel() {
  loader_->Cancel();
  if (export_job_.Cancel()) emit busyChanged(false);
}

bool CharacterController::busy() const { return loader_->busy() || export_job_.running(); }

bool CharacterController::ExportTo(const QString& path) {
  const std::shared_ptr<const LoadedCharacter> character = document_->character();
  const std::shared_ptr<const Clip> clip = document_->character_dance().clip;
  if (character == nullptr || clip == nullptr) return false;
  const std::string native = QDir::toNativeSeparators(path).toStdString();
  // Refused before the export starts, as choros-cli does: the file must be writable and none of
  // the project's takes, music or character.
  if (Status s =
          CheckOutputFiles({{native, "dance"}}, ProjectInputFiles(DocumentToProject(*document_)));
      !s) {
    emit errorOccurred(tr("Export failed"), QString::fromStdString(s.error().Format()));
    emit exportFinished(false);
    return false;
  }
  auto status = std::make_shared<Status>(Status::Ok());
  emit busyChanged(true);
  export_job_.Start(
      tr("Exporting %1").arg(QFileInfo(path).fileName()),
      [character, clip, native,
       fbx = QFileInfo(path).suffix().compare(QStringLiteral("fbx"), Qt::CaseInsensitive) == 0,
       status](const TaskContext& task) {
        // .fbx: binary FBX (any character); anything else: the glTF character's own GLB.
        *status = fbx ? SaveCharacterFbx(native, character->character, *clip,
                                         CharacterExportOptions{}, task)
                      : SaveCharacterGlb(native, character->character, *clip,
                                         CharacterExportOptions{}, task);
      },
      [this, path, status] {
        emit busyChanged(loader_->busy());
        if (!status->ok() && IsCancelledError(status->error())) return;
        if (!status->ok()) {
          emit errorOccurred(tr("Export failed"), QString::fromStdString(status->error().Format()));
          emit exportFinished(false);
          return;
        }
        emit statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
        emit exportFinished(true);
      });
  return true;
}

void CharacterController::Finish(const QString& path, Result<LoadedCharacter> loaded) {
  if (!loaded.ok()) {
    emit errorOccurred(tr("Cannot load the character"),
                       QString::fromStdString(loaded.error().Format()));
    emit loadFinished(false);
    return;
  }
  auto character = std::make_shared<const LoadedCharacter>(std::move(*loaded));
  document_->undo_stack()->push(new SetCharacterCommand(
      document_, character, nullptr, tr("Load Character %1").arg(character->name())));
  QString message = tr("Character %1: %2 joints, %3 triangles")
                        .arg(QFileInfo(path).fileName())
                        .arg(character->character.joint_count())
                        .arg(character->mesh.triangle_count());
  if (!character->mesh_note.isEmpty()) message += QStringLiteral(" — ") + character->mesh_note;
  emit statusMessage(message);
  emit loadFinished(true);
}

void CharacterController::UpdateActions() {
  const bool loaded = document_->character() != nullptr;
  unload_->setEnabled(loaded);
  joint_map_->setEnabled(loaded);
  // GLB needs a mesh (SaveCharacterGlb refuses a BVH skeleton, naming it); .fbx takes any
  // character.
  export_->setEnabled(loaded && document_->character_dance().clip != nullptr);
  skeleton_->setEnabled(viewport_ != nullptr);
  overlay_->setEnabled(viewport_ != nullptr);
}

QWidget* CharacterController::CreateStatusWidget(QWidget* parent) {
  auto* widget = new TaskStatusWidget(
      this, [] { return tr("Stop loading the character"); }, parent);
  widget->setObjectName(QStringLiteral("characterStatus"));
  widget->cancel_button()->setObjectName(QStringLiteral("characterCancel"));
  QSizePolicy policy = widget->sizePolicy();
  policy.setRetainSizeWhenHidden(true);
  widget->setSizePolicy(policy);
  widget->setVisible(busy());
  connect(this, &CharacterController::busyChanged, widget, &QWidget::setVisible);
  return widget;
}

}  // namespace choros::ui
