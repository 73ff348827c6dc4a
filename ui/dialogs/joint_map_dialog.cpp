#include "ui/dialogs/joint_map_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <memory>

#include "core/motion/clip.h"
#include "ui/commands/character_commands.h"
#include "ui/data/loaded_character.h"
#include "ui/document/document.h"

namespace choros::ui {
namespace {

// Amber, translucent so it reads on the light and the dark theme alike.
QColor UnmappedColour() { return QColor(235, 150, 20, 90); }

QString MapFilter() { return JointMapDialog::tr("Joint map (*.json)"); }

}  // namespace

JointMapDialog::JointMapDialog(Document* document, QWidget* parent)
    : QDialog(parent), document_(document) {
  setObjectName(QStringLiteral("jointMapDialog"));
  setWindowTitle(tr("Joint Map"));
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("jointMapSummary"));
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("jointMapTable"));
  table_->setColumnCount(4);
  table_->setHorizontalHeaderLabels(
      {tr("Character joint"), tr("Role"), tr("Source joint"), tr("Status")});
  table_->verticalHeader()->hide();
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table_, 1);

  auto* buttons = new QHBoxLayout;
  load_ = new QPushButton(tr("Load Map…"), this);
  load_->setObjectName(QStringLiteral("loadJointMap"));
  load_->setToolTip(tr("Read a joint map file (the JSON choros-cli --map reads)"));
  save_ = new QPushButton(tr("Save Map…"), this);
  save_->setObjectName(QStringLiteral("saveJointMap"));
  save_->setToolTip(tr("Write the map shown as JSON, for choros-cli --map"));
  automatic_ = new QPushButton(tr("Automatic"), this);
  automatic_->setObjectName(QStringLiteral("automaticJointMap"));
  automatic_->setToolTip(tr("Forget the edits: map the joints by name and structure again"));
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
  buttons->addWidget(load_);
  buttons->addWidget(save_);
  buttons->addWidget(automatic_);
  buttons->addStretch(1);
  buttons->addWidget(close);
  layout->addLayout(buttons);
  resize(640, 560);

  connect(close, &QDialogButtonBox::rejected, this, &QDialog::close);
  connect(load_, &QPushButton::clicked, this, [this] {
    const QString path = open_dialog_ ? open_dialog_()
                                      : QFileDialog::getOpenFileName(this, tr("Load Joint Map"),
                                                                     QString(), MapFilter());
    if (!path.isEmpty()) LoadMap(path);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    QString path = save_dialog_ ? save_dialog_()
                                : QFileDialog::getSaveFileName(this, tr("Save Joint Map"),
                                                               QString(), MapFilter());
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
    SaveMap(path);
  });
  connect(automatic_, &QPushButton::clicked, this, &JointMapDialog::UseAutomaticMap);
  for (auto signal : {&Document::characterChanged, &Document::characterMapChanged,
                      &Document::takesChanged, &Document::characterDanceChanged}) {
    // Queued: an edit arrives from a row's combo, which the rebuild replaces.
    connect(document_, signal, this, &JointMapDialog::Rebuild, Qt::QueuedConnection);
  }
  Rebuild();
}

bool JointMapDialog::Ready() const {
  return document_->character() != nullptr && !document_->takes().empty() &&
         document_->takes().front().clip != nullptr;
}

QString JointMapDialog::summary() const { return summary_->text(); }

void JointMapDialog::Rebuild() {
  shown_.reset();
  problem_.clear();
  if (!Ready()) {
    problem_ = document_->character() == nullptr ? tr("Load a character to map its joints.")
                                                 : tr("Open a take to map its joints.");
  } else {
    const Take& take = document_->takes().front();
    source_rig_ = MakeRigView(take.clip->skeleton, document_->TakeName(0).toStdString());
    target_rig_ = MakeRigView(document_->character()->character);
    if (document_->character_map() != nullptr) {
      shown_ = *document_->character_map();
      ListUnmappedTargets(*shown_, target_rig_);
    } else {
      Result<JointMap> automatic = AutoMapJoints(source_rig_, target_rig_);
      if (automatic.ok()) {
        shown_ = std::move(*automatic);
      } else {
        problem_ = QString::fromStdString(automatic.error().Format());
      }
    }
  }
  const std::vector<JointMapRow> rows =
      shown_ ? JointMapTable(*shown_, target_rig_) : std::vector<JointMapRow>();
  table_->clearContents();
  table_->setRowCount(static_cast<int>(rows.size()));
  QStringList sources{tr("(none)")};
  for (int j = 0; j < source_rig_.size() && shown_; ++j) {
    if (source_rig_.usable[static_cast<size_t>(j)]) {
      sources << QString::fromStdString(source_rig_.names[static_cast<size_t>(j)]);
    }
  }
  int unmapped = 0;
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const JointMapRow& row = rows[static_cast<size_t>(r)];
    const QString target = QString::fromStdString(row.target);
    const bool mapped = !row.source.empty();
    unmapped += mapped ? 0 : 1;
    auto* name = new QTableWidgetItem(target);
    auto* role = new QTableWidgetItem(QString::fromStdString(row.role));
    auto* status =
        new QTableWidgetItem(mapped ? tr("mapped") : tr("unmapped: keeps its rest pose"));
    status->setData(Qt::UserRole, mapped);
    for (QTableWidgetItem* item : {name, role, status}) {
      if (!mapped) item->setBackground(UnmappedColour());
    }
    table_->setItem(r, kTargetColumn, name);
    table_->setItem(r, kRoleColumn, role);
    table_->setItem(r, kStatusColumn, status);
    auto* combo = new QComboBox(table_);
    combo->setObjectName(QStringLiteral("sourceJoint_") + target);
    combo->addItems(sources);
    combo->setCurrentIndex(mapped ? std::max(0, combo->findText(QString::fromStdString(row.source)))
                                  : 0);
    combo->setToolTip(tr("The joint of the takes' skeleton that %1 follows").arg(target));
    connect(combo, &QComboBox::activated, this, [this, target, combo](int index) {
      SetSource(target, index <= 0 ? QString() : combo->itemText(index));
    });
    table_->setCellWidget(r, kSourceColumn, combo);
  }
  QString text;
  if (!problem_.isEmpty()) {
    text = problem_;
  } else {
    text = tr("%1 of %2 deforming joints of %3 mapped from %4 (%5).")
               .arg(static_cast<int>(rows.size()) - unmapped)
               .arg(static_cast<int>(rows.size()))
               .arg(document_->character()->name(), document_->TakeName(0),
                    document_->character_map() != nullptr ? tr("edited map") : tr("automatic map"));
    if (unmapped > 0) text += QLatin1Char(' ') + tr("Unmapped joints keep their rest pose.");
    const QString note = document_->character_dance().note;
    if (!note.isEmpty()) text += QLatin1Char('\n') + tr("Retargeting failed: %1").arg(note);
  }
  summary_->setText(text);
  load_->setEnabled(Ready());
  save_->setEnabled(shown_.has_value());
  automatic_->setEnabled(document_->character_map() != nullptr);
}

bool JointMapDialog::SetSource(const QString& target, const QString& source) {
  if (!shown_) return false;
  const std::string target_name = target.toStdString();
  const std::vector<JointMapRow> rows = JointMapTable(*shown_, target_rig_);
  const auto row = std::find_if(rows.begin(), rows.end(),
                                [&](const JointMapRow& r) { return r.target == target_name; });
  if (row == rows.end() || row->source == source.toStdString()) return false;
  auto map = std::make_shared<const JointMap>(
      WithJointPair(*shown_, target_name, source.toStdString(), target_rig_));
  const QString text =
      source.isEmpty() ? tr("Unmap %1").arg(target) : tr("Map %1 from %2").arg(target, source);
  document_->undo_stack()->push(new SetJointMapCommand(document_, std::move(map), text));
  return true;
}

bool JointMapDialog::LoadMap(const QString& path) {
  if (!Ready()) return false;
  Result<JointMap> map =
      ReadJointMap(QDir::toNativeSeparators(path).toStdString(), source_rig_, target_rig_);
  if (!map.ok()) {
    emit errorOccurred(tr("Cannot load the joint map"),
                       QString::fromStdString(map.error().Format()));
    return false;
  }
  document_->undo_stack()->push(
      new SetJointMapCommand(document_, std::make_shared<const JointMap>(std::move(*map)),
                             tr("Load Joint Map %1").arg(QFileInfo(path).fileName())));
  emit statusMessage(tr("Joint map %1 loaded").arg(QFileInfo(path).fileName()));
  return true;
}

bool JointMapDialog::SaveMap(const QString& path) {
  if (!shown_) return false;
  if (Status s = WriteJointMap(QDir::toNativeSeparators(path).toStdString(), *shown_); !s) {
    emit errorOccurred(tr("Cannot save the joint map"), QString::fromStdString(s.error().Format()));
    return false;
  }
  emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)));
  return true;
}

void JointMapDialog::UseAutomaticMap() {
  if (document_->character_map() == nullptr) return;
  document_->undo_stack()->push(
      new SetJointMapCommand(document_, nullptr, tr("Automatic Joint Map")));
}

}  // namespace choros::ui
