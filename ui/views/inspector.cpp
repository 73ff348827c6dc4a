#include "ui/views/inspector.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>

namespace choros::ui {
namespace {

QString WithDefault(const QString& text, const QString& default_text) {
  return QStringLiteral("%1\nDefault: %2").arg(text, default_text);
}

QSpinBox* MakeSpin(const char* name, int min, int max, const QString& suffix,
                   const QString& tooltip) {
  auto* spin = new QSpinBox();
  spin->setObjectName(name);
  spin->setRange(min, max);
  spin->setSuffix(suffix);
  spin->setToolTip(tooltip);
  spin->setKeyboardTracking(false);  // emit on Enter / focus out / arrows, not per keystroke
  spin->setAccelerated(true);
  return spin;
}

QDoubleSpinBox* MakeDoubleSpin(const char* name, double min, double max, double step, int decimals,
                               const QString& suffix, const QString& tooltip) {
  auto* spin = new QDoubleSpinBox();
  spin->setObjectName(name);
  spin->setRange(min, max);
  spin->setSingleStep(step);
  spin->setDecimals(decimals);
  spin->setSuffix(suffix);
  spin->setToolTip(tooltip);
  spin->setKeyboardTracking(false);
  spin->setAccelerated(true);
  return spin;
}

QCheckBox* MakeCheck(const char* name, const QString& text, const QString& tooltip) {
  auto* check = new QCheckBox(text);
  check->setObjectName(name);
  check->setToolTip(tooltip);
  return check;
}

QComboBox* MakeCombo(const char* name, const QString& tooltip) {
  auto* combo = new QComboBox();
  combo->setObjectName(name);
  combo->setToolTip(tooltip);
  return combo;
}

QFormLayout* FormOf(QGroupBox* box) {
  return qobject_cast<QFormLayout*>(box->layout()->itemAt(0)->layout());
}

}  // namespace

Inspector::Inspector(QWidget* parent) : QScrollArea(parent) {
  auto* content = new QWidget();
  layout_ = new QVBoxLayout(content);
  layout_->setContentsMargins(6, 6, 6, 6);
  layout_->setSpacing(8);
  groups_.resize(kParameterGroupCount, nullptr);
  buildSegmentation();
  buildGraph();
  buildWalk();
  buildStitching();
  buildOutput();
  buildBeatSync();
  layout_->addStretch(1);
  alignLabels(content);
  for (QWidget* field : content->findChildren<QWidget*>()) {
    if (qobject_cast<QAbstractSpinBox*>(field) != nullptr ||
        qobject_cast<QComboBox*>(field) != nullptr) {
      field->installEventFilter(this);
    }
  }
  setWidget(content);
  setWidgetResizable(true);
  fitWidth();
  setFrameShape(QFrame::NoFrame);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  writeWidgets();
}

QGroupBox* Inspector::group(ParameterGroup g) const { return groups_[static_cast<size_t>(g)]; }

void Inspector::alignLabels(QWidget* content) {
  // One label column width for every group, so the fields line up down the whole inspector.
  const QList<QFormLayout*> forms = content->findChildren<QFormLayout*>();
  std::vector<QWidget*> labels;
  for (QFormLayout* form : forms) {
    for (int row = 0; row < form->rowCount(); ++row) {
      QLayoutItem* item = form->itemAt(row, QFormLayout::LabelRole);
      if (item != nullptr && item->widget() != nullptr) labels.push_back(item->widget());
    }
  }
  int label_width = 0;
  for (QWidget* label : labels) {
    label->setMinimumWidth(0);  // measure the text, not the width set for the last language
    label_width = std::max(label_width, label->sizeHint().width());
  }
  for (QWidget* label : labels) label->setMinimumWidth(label_width);
}

void Inspector::fitWidth() {
  // Never narrower than the labels and fields need: the horizontal scroll bar is off, so clip
  // nothing. The dock follows this minimum, also when a language switch lengthens the labels.
  QWidget* content = widget();
  // Right after new texts the layouts still hold the old sizes (their update is posted): measure
  // each group, then the column of groups.
  for (QGroupBox* box : groups_) box->layout()->activate();
  content->layout()->invalidate();
  content->layout()->activate();
  setMinimumWidth(content->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width());
}

void Inspector::changeEvent(QEvent* event) {
  // Posted after a language switch has rewritten the texts (SwitchLanguage): the labels have
  // their new lengths.
  if (event->type() == QEvent::LanguageChange && widget() != nullptr) {
    // A combo box measures its items once and keeps that size (also for the minimum size the
    // inspector's width comes from): with the new, longer item texts it would cut them
    // ("Καρφιτσωμένο, αλλιώς από το"). A style change is what makes it measure again.
    for (QComboBox* combo : widget()->findChildren<QComboBox*>()) {
      QEvent style_change(QEvent::StyleChange);
      QCoreApplication::sendEvent(combo, &style_change);
    }
    for (QGroupBox* box : groups_) {
      if (auto* reset = box->findChild<QToolButton*>(QString(), Qt::FindDirectChildrenOnly)) {
        reset->setToolTip(resetToolTip(box->title()));
      }
    }
    alignLabels(widget());
    fitWidth();
    emit languageChanged();
  }
  QScrollArea::changeEvent(event);
}

QString Inspector::resetToolTip(const QString& title) {
  return tr("Reset the %1 parameters to their defaults").arg(title.toLower());
}

QGroupBox* Inspector::addGroup(ParameterGroup g, const QString& title, const QString& tooltip) {
  auto* box = new QGroupBox(title);
  // Named like its fields ("graph" for "graph.max_degree"), the same in every language.
  static constexpr const char* kGroupNames[kParameterGroupCount] = {
      "segmentation", "graph", "walk", "stitching", "output", "beat_sync"};
  box->setObjectName(QLatin1String(kGroupNames[static_cast<size_t>(g)]));
  box->setToolTip(tooltip);
  auto* outer = new QVBoxLayout(box);
  outer->setContentsMargins(8, 8, 8, 8);
  outer->setSpacing(4);
  // The reset button sits in the title row (top-right corner), kept there by eventFilter.
  auto* reset = new QToolButton(box);
  reset->setObjectName(QStringLiteral("reset.%1").arg(static_cast<int>(g)));
  reset->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
  reset->setIconSize(QSize(14, 14));
  reset->setAutoRaise(true);
  reset->setToolTip(resetToolTip(title));
  connect(reset, &QToolButton::clicked, this, [this, g] { resetGroup(g); });
  box->installEventFilter(this);
  auto* form = new QFormLayout();
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
  form->setHorizontalSpacing(8);
  form->setVerticalSpacing(4);
  outer->addLayout(form);
  layout_->addWidget(box);
  groups_[static_cast<size_t>(g)] = box;
  return box;
}

bool Inspector::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Wheel) {
    // Scrolling the panel must not edit the field under the cursor: only a focused field takes
    // the wheel, otherwise the panel scrolls.
    auto* field = qobject_cast<QWidget*>(watched);
    if (field != nullptr && !field->hasFocus() &&
        (qobject_cast<QAbstractSpinBox*>(field) != nullptr ||
         qobject_cast<QComboBox*>(field) != nullptr)) {
      QCoreApplication::sendEvent(viewport(), event);
      return true;
    }
  }
  if (event->type() == QEvent::Resize || event->type() == QEvent::Show) {
    if (auto* box = qobject_cast<QGroupBox*>(watched)) {
      if (auto* reset = box->findChild<QToolButton*>(QString(), Qt::FindDirectChildrenOnly)) {
        reset->adjustSize();
        reset->move(box->width() - reset->width() - 2, 0);
        reset->raise();
      }
    }
  }
  return QScrollArea::eventFilter(watched, event);
}

void Inspector::buildSegmentation() {
  QGroupBox* box = addGroup(ParameterGroup::kSegmentation, tr("Segmentation"),
                            tr("How each take is cut into motion patterns (one per period)"));
  QFormLayout* form = FormOf(box);
  periods_override_ = MakeSpin("segmentation.periods_override", 0, 999, QString(),
                               WithDefault(tr("Number of periods p of each take. Auto uses the "
                                              "FFT peak and the p-1/p/p+1 rule; setting it clears "
                                              "the period length."),
                                           tr("Auto")));
  periods_override_->setSpecialValueText(tr("Auto"));
  form->addRow(tr("Periods p"), periods_override_);
  period_override_s_ = MakeDoubleSpin(
      "segmentation.period_override_s", 0.0, 120.0, 0.05, 2, tr(" s"),
      WithDefault(tr("Nominal period length; p follows from the take length. Setting it clears "
                     "the period count."),
                  tr("Auto")));
  period_override_s_->setSpecialValueText(tr("Auto"));
  form->addRow(tr("Period length"), period_override_s_);
  tolerance_percent_ = MakeSpin("segmentation.tolerance", 1, 90, tr(" %"),
                                WithDefault(tr("delta: segment lengths may deviate this much "
                                               "from the nominal period"),
                                            tr("20 %")));
  tolerance_percent_->setPrefix(QStringLiteral("± "));
  form->addRow(tr("Tolerance"), tolerance_percent_);
  distance_ = MakeCombo("segmentation.distance",
                        WithDefault(tr("Distance between consecutive segments. Lag-MSE is a fast "
                                       "approximation for live previews."),
                                    tr("Resample-MSE")));
  distance_->addItem(tr("Resample-MSE (exact)"), static_cast<int>(SegmentDistance::kResampleMse));
  distance_->addItem(tr("Lag-MSE (fast preview)"), static_cast<int>(SegmentDistance::kLagMse));
  form->addRow(tr("Distance"), distance_);
  free_start_ = MakeCheck("segmentation.free_start", tr("Ends float"),
                          WithDefault(tr("Let the first period start, and the last end, anywhere "
                                         "within one period of where the dance starts and ends "
                                         "(instead of exactly there)"),
                                      tr("off")));
  form->addRow(tr("Free start"), free_start_);
  lead_in_speed_ = MakeDoubleSpin(
      "segmentation.lead_in_speed", 0.0, 0.95, 0.05, 2, tr(" × median"),
      WithDefault(tr("Where the dancer moves slower than this fraction of the take's median "
                     "speed at the start and end of the take, that is lead-in and tail, never a "
                     "period. Lower it to keep a slow start; 0 = off (the whole take is danced)."),
                  tr("0.30")));
  lead_in_speed_->setSpecialValueText(tr("Off"));
  form->addRow(tr("Lead-in speed"), lead_in_speed_);
  min_period_s_ =
      MakeDoubleSpin("segmentation.min_period_s", 0.1, 60.0, 0.1, 2, tr(" s"),
                     WithDefault(tr("Shortest period the FFT search considers"), tr("0.80 s")));
  form->addRow(tr("Min period"), min_period_s_);
  max_period_s_ =
      MakeDoubleSpin("segmentation.max_period_s", 0.2, 120.0, 0.5, 2, tr(" s"),
                     WithDefault(tr("Longest period the FFT search considers"), tr("12.00 s")));
  form->addRow(tr("Max period"), max_period_s_);
  step_weight_ = MakeDoubleSpin(
      "segmentation.step_weight", 0.0, 5.0, 0.05, 2, QString(),
      WithDefault(tr("Step anchoring: how strongly consecutive periods must start with the feet in "
                     "the same state (same foot lifting or planted). 0 = off: boundaries follow "
                     "the whole-body pose only. Loosely periodic step dances (salsa) get more "
                     "consistent starts at about 0.15; use it with Free start, without which "
                     "their seams get rougher."),
                  tr("off")));
  step_weight_->setSpecialValueText(tr("Off"));
  form->addRow(tr("Step anchoring"), step_weight_);
  for (QSpinBox* spin : {periods_override_, tolerance_percent_}) {
    connect(spin, &QSpinBox::valueChanged, this, &Inspector::onEdited);
  }
  for (QDoubleSpinBox* spin :
       {period_override_s_, min_period_s_, max_period_s_, step_weight_, lead_in_speed_}) {
    connect(spin, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  }
  connect(distance_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(free_start_, &QCheckBox::toggled, this, &Inspector::onEdited);
}

void Inspector::buildGraph() {
  QGroupBox* box = addGroup(ParameterGroup::kGraph, tr("Motion graph"),
                            tr("Which transitions between patterns the walk may take"));
  QFormLayout* form = FormOf(box);
  max_degree_ = MakeSpin("graph.max_degree", 1, 99, QString(),
                         WithDefault(tr("D: cap on the in- and out-degree of every node while "
                                        "the cheapest edges are inserted"),
                                     QStringLiteral("10")));
  form->addRow(tr("Max degree D"), max_degree_);
  min_out_degree_ = MakeSpin("graph.min_out_degree", 1, 99, QString(),
                             WithDefault(tr("k_min: keep inserting edges until every node has at "
                                            "least this many successors (1 = stop at strong "
                                            "connectivity)"),
                                         QStringLiteral("1")));
  form->addRow(tr("Min out-degree"), min_out_degree_);
  heading_invariant_ = MakeCheck("graph.heading_invariant", tr("Ignore facing direction"),
                                 WithDefault(tr("Remove the root yaw before comparing poses, so "
                                                "a figure may follow one danced facing elsewhere"),
                                             tr("off")));
  form->addRow(tr("Heading"), heading_invariant_);
  connect(max_degree_, &QSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(min_out_degree_, &QSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(heading_invariant_, &QCheckBox::toggled, this, &Inspector::onEdited);
}

void Inspector::buildWalk() {
  QGroupBox* box = addGroup(ParameterGroup::kWalk, tr("Walk"),
                            tr("The snake walk that orders the patterns of the new dance"));
  QFormLayout* form = FormOf(box);
  seed_ = MakeSpin("walk.seed", 0, INT_MAX, QString(),
                   WithDefault(tr("Chooses the start pattern (unless one is set) and breaks "
                                  "ties in seeded-random mode"),
                               QStringLiteral("1")));
  form->addRow(tr("Seed"), seed_);
  start_pattern_ =
      MakeCombo("walk.start_pattern", WithDefault(tr("Pattern the dance starts with"),
                                                  tr("the pinned pattern, else from the seed")));
  form->addRow(tr("Start pattern"), start_pattern_);
  start_pattern_->addItem(tr("Pinned, else from seed"), -1);
  tie_break_ = MakeCombo("walk.tie_break",
                         WithDefault(tr("Equal snake scores: take the cheapest transition, or a "
                                        "seeded random one"),
                                     tr("Cheapest")));
  tie_break_->addItem(tr("Cheapest transition"), static_cast<int>(WalkTieBreak::kCheapest));
  tie_break_->addItem(tr("Seeded random"), static_cast<int>(WalkTieBreak::kSeededRandom));
  form->addRow(tr("Tie-break"), tie_break_);
  loop_ = MakeCheck("walk.loop", tr("Seamless loop"),
                    WithDefault(tr("The walk returns to its first pattern through an edge of the "
                                   "graph and the last frame flows into the first; the length is "
                                   "rounded to whole patterns when no closed walk lasts exactly "
                                   "as long"),
                                tr("off")));
  form->addRow(tr("Loop"), loop_);
  connect(seed_, &QSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(loop_, &QCheckBox::toggled, this, &Inspector::onEdited);
  connect(start_pattern_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(tie_break_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
}

void Inspector::buildStitching() {
  QGroupBox* box = addGroup(ParameterGroup::kStitching, tr("Stitching"),
                            tr("How the seams between patterns are hidden; away from seams the "
                               "dance is the recording"));
  QFormLayout* form = FormOf(box);
  transition_ = MakeCombo("stitching.transition",
                          WithDefault(tr("Seam transition. Inertialization: a short transition on "
                                         "rotations around each seam only. Raised cosine: a blend "
                                         "of every channel. Euler low-pass: the blend, then the "
                                         "paper's filter per Euler channel over the whole dance "
                                         "(tilts turning dancers; for comparison)."),
                                      tr("Inertialization")));
  transition_->addItem(tr("Inertialization"), static_cast<int>(StitchTransition::kInertialize));
  transition_->addItem(tr("Raised cosine"), static_cast<int>(StitchTransition::kRaisedCosine));
  transition_->addItem(tr("Euler low-pass"), static_cast<int>(StitchTransition::kEulerLowPass));
  form->addRow(tr("Transition"), transition_);
  transition_s_ = MakeDoubleSpin("stitching.transition_s", 0.0, 2.0, 0.05, 2, tr(" s"),
                                 WithDefault(tr("Longest time a transition takes on either side "
                                                "of a seam (shorter where the poses agree)"),
                                             tr("0.30 s")));
  form->addRow(tr("Transition length"), transition_s_);
  foot_lock_ = MakeCheck("stitching.foot_lock", tr("Keep planted feet planted"),
                         WithDefault(tr("Hold each foot where the recording plants it while the "
                                        "transitions move the legs (two-bone leg IK)"),
                                     tr("on")));
  form->addRow(tr("Feet"), foot_lock_);
  denoise_ = MakeCheck("stitching.denoise", tr("Denoise"),
                       WithDefault(tr("For noisy (markerless) input: the paper's FFT low-pass over "
                                      "the whole dance, on rotations, then foot locking"),
                                   tr("off")));
  form->addRow(tr("Filter"), denoise_);
  root_orientation_cutoff_hz_ = MakeDoubleSpin(
      "stitching.root_orientation_cutoff_hz", 0.1, 15.0, 0.25, 2, tr(" Hz"),
      WithDefault(tr("Denoising cutoff for the root orientation (paper: 10% of the spectrum)"),
                  tr("3.00 Hz")));
  form->addRow(tr("Root turn cutoff"), root_orientation_cutoff_hz_);
  root_translation_cutoff_hz_ =
      MakeDoubleSpin("stitching.root_translation_cutoff_hz", 0.1, 15.0, 0.25, 2, tr(" Hz"),
                     WithDefault(tr("Denoising cutoff for the root position"), tr("3.00 Hz")));
  form->addRow(tr("Root path cutoff"), root_translation_cutoff_hz_);
  joint_cutoff_hz_ = MakeDoubleSpin(
      "stitching.joint_cutoff_hz", 0.1, 15.0, 0.25, 2, tr(" Hz"),
      WithDefault(tr("Denoising cutoff for every other joint (paper: 20%)"), tr("6.00 Hz")));
  form->addRow(tr("Joint cutoff"), joint_cutoff_hz_);
  in_place_ = MakeCheck("stitching.in_place", tr("Dance in place"),
                        WithDefault(tr("Keep the horizontal root position fixed"), tr("off")));
  form->addRow(tr("Root"), in_place_);
  connect(transition_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(transition_s_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(foot_lock_, &QCheckBox::toggled, this, &Inspector::onEdited);
  connect(denoise_, &QCheckBox::toggled, this, &Inspector::onEdited);
  connect(root_orientation_cutoff_hz_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(root_translation_cutoff_hz_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(joint_cutoff_hz_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(in_place_, &QCheckBox::toggled, this, &Inspector::onEdited);
}

void Inspector::buildOutput() {
  QGroupBox* box =
      addGroup(ParameterGroup::kOutput, tr("Output"),
               tr("Length of the synthesised dance, and how its file carries the travel"));
  QFormLayout* form = FormOf(box);
  const QString tip = WithDefault(tr("Length of the new dance; the walk stops once it is "
                                     "reached. Auto = as long as all takes together."),
                                  tr("Auto"));
  length_s_ = MakeDoubleSpin("output.length_s", 0.0, 36000.0, 1.0, 2, tr(" s"), tip);
  length_s_->setSpecialValueText(tr("Auto"));
  form->addRow(tr("Length"), length_s_);
  length_frames_ = MakeSpin("output.length_frames", 0, 10'000'000, tr(" frames"), tip);
  length_frames_->setSpecialValueText(tr("Auto"));
  form->addRow(tr("in frames"), length_frames_);
  root_motion_ = MakeCombo(
      "output.root_motion",
      WithDefault(tr("How the written dance carries its travel: on the hips, in place (the hips "
                     "keep their first horizontal position, height and heading kept), or on a "
                     "root bone at the floor that carries the horizontal motion and heading "
                     "(Unreal/Unity)"),
                  tr("On the hips")));
  root_motion_->addItem(tr("On the hips"), static_cast<int>(RootMotion::kHips));
  root_motion_->addItem(tr("In place"), static_cast<int>(RootMotion::kInPlace));
  root_motion_->addItem(tr("Root bone"), static_cast<int>(RootMotion::kRootBone));
  form->addRow(tr("Root motion"), root_motion_);
  connect(root_motion_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(length_s_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(length_frames_, &QSpinBox::valueChanged, this, [this](int frames) {
    if (writing_) return;
    // Frames are a view of the seconds: convert, then edit as if the seconds were typed.
    length_s_->setValue(frames / frame_rate_hz_);
  });
}

void Inspector::buildBeatSync() {
  QGroupBox* box = addGroup(ParameterGroup::kBeatSync, tr("Beat sync"),
                            tr("Resample the patterns so the dance follows the music's tempo"));
  QFormLayout* form = FormOf(box);
  music_path_ = new QLineEdit();
  music_path_->setObjectName("beat_sync.music_path");
  music_path_->setPlaceholderText(tr("no music: File > Load Music"));
  music_path_->setClearButtonEnabled(true);
  music_path_->setToolTip(WithDefault(tr("Audio file whose beats the dance follows"), tr("none")));
  auto* browse = new QToolButton();
  browse->setText(QStringLiteral("…"));
  browse->setToolTip(tr("Choose a music file"));
  connect(browse, &QToolButton::clicked, this, &Inspector::browseMusic);
  auto* row = new QHBoxLayout();
  row->setSpacing(2);
  row->addWidget(music_path_, 1);
  row->addWidget(browse);
  form->addRow(tr("Music"), row);
  sync_enabled_ = MakeCheck("beat_sync.enabled", tr("Follow the beat"),
                            WithDefault(tr("Lay the pattern seams on the music's beat grid; off "
                                           "keeps the music for playback only"),
                                        tr("on")));
  form->addRow(tr("Sync"), sync_enabled_);
  tempo_info_ = new QLabel(tr("no music"));
  tempo_info_->setObjectName("beat_sync.tempo");
  tempo_info_->setWordWrap(true);
  tempo_info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  tempo_info_->setToolTip(tr("The tempo the dance follows and the tracker's estimate"));
  form->addRow(tr("Tempo"), tempo_info_);
  bpm_override_ =
      MakeDoubleSpin("beat_sync.bpm_override", 0.0, 400.0, 0.5, 2, tr(" BPM"),
                     WithDefault(tr("Tempo to follow instead of the tracked one (20-400 BPM); "
                                    "the beats are tracked again at this tempo"),
                                 tr("Detected")));
  bpm_override_->setSpecialValueText(tr("Detected"));
  form->addRow(tr("Override"), bpm_override_);
  tempo_factor_ = MakeCombo(
      "beat_sync.tempo_factor",
      WithDefault(tr("Correct a tempo tracked at half or double speed"), QStringLiteral("×1")));
  tempo_factor_->addItem(QStringLiteral("×1"), 1.0);
  tempo_factor_->addItem(tr("×2 (double)"), 2.0);
  tempo_factor_->addItem(tr("×½ (half)"), 0.5);
  form->addRow(tr("Octave"), tempo_factor_);
  mode_ = MakeCombo("beat_sync.mode",
                    WithDefault(tr("Constant tempo: a regular grid at the BPM. Beat-locked: each "
                                   "pattern spans tracked beats, following tempo changes"),
                                tr("Constant tempo")));
  mode_->addItem(tr("Constant tempo"), false);
  mode_->addItem(tr("Beat-locked"), true);
  form->addRow(tr("Mode"), mode_);
  beats_per_pattern_ = MakeCombo("beat_sync.beats_per_pattern",
                                 WithDefault(tr("Beats one pattern spans; Auto picks the value "
                                                "that stretches the motion least"),
                                             tr("Auto")));
  beats_per_pattern_->addItem(tr("Auto"), 0);
  for (int beats : kBeatsPerPatternChoices)
    beats_per_pattern_->addItem(QString::number(beats), beats);
  form->addRow(tr("Beats / pattern"), beats_per_pattern_);
  downbeat_s_ = MakeDoubleSpin(
      "beat_sync.downbeat_s", 0.0, 36000.0, 0.01, 3, tr(" s"),
      WithDefault(tr("Music time where a pattern starts (right-click a beat on the music track "
                     "to pick one)"),
                  tr("Auto")));
  // Auto: the constant grid whose phase fits the tracked beats best (BeatSyncSettings).
  downbeat_s_->setSpecialValueText(tr("Auto"));
  form->addRow(tr("Downbeat"), downbeat_s_);
  connect(music_path_, &QLineEdit::editingFinished, this, &Inspector::onEdited);
  connect(music_path_, &QLineEdit::textChanged, this, [this](const QString& text) {
    if (text.isEmpty()) onEdited();  // the clear button
  });
  connect(sync_enabled_, &QCheckBox::toggled, this, &Inspector::onEdited);
  connect(bpm_override_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
  connect(tempo_factor_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(mode_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(beats_per_pattern_, &QComboBox::currentIndexChanged, this, &Inspector::onEdited);
  connect(downbeat_s_, &QDoubleSpinBox::valueChanged, this, &Inspector::onEdited);
}

void Inspector::setTempoInfo(const QString& text) {
  tempo_info_->setText(text.isEmpty() ? tr("no music") : text);
}

void Inspector::browseMusic() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Music for beat sync"), music_path_->text(),
                                   tr("Audio (*.wav *.flac *.ogg *.mp3 *.aiff);;All files (*)"));
  if (path.isEmpty()) return;
  music_path_->setText(path);
  onEdited();
}

void Inspector::setParameters(const PipelineParameters& parameters) {
  parameters_ = parameters;
  writeWidgets();
}

void Inspector::setFrameRate(double frame_rate_hz) {
  if (!(frame_rate_hz > 0.0)) return;
  frame_rate_hz_ = frame_rate_hz;
  // Cutoffs above Nyquist mean "no filtering"; keep them meaningful.
  const double nyquist_hz = frame_rate_hz / 2.0;
  writing_ = true;
  root_orientation_cutoff_hz_->setMaximum(nyquist_hz);
  root_translation_cutoff_hz_->setMaximum(nyquist_hz);
  joint_cutoff_hz_->setMaximum(nyquist_hz);
  writing_ = false;
  writeWidgets();
}

void Inspector::setPatternCount(int pattern_count) {
  writing_ = true;
  start_pattern_->clear();
  start_pattern_->addItem(tr("Pinned, else from seed"), -1);
  for (int id = 0; id < pattern_count; ++id)
    start_pattern_->addItem(QStringLiteral("P%1").arg(id), id);
  writing_ = false;
  writeWidgets();
}

void Inspector::setBeatSyncAvailable(bool available) {
  group(ParameterGroup::kBeatSync)->setVisible(available);
}

void Inspector::writeWidgets() {
  writing_ = true;
  const PipelineParameters& p = parameters_;
  periods_override_->setValue(p.segmentation.periods_override);
  period_override_s_->setValue(p.segmentation.period_override_s);
  tolerance_percent_->setValue(
      static_cast<int>(std::lround(p.segmentation.period_tolerance_fraction * 100)));
  distance_->setCurrentIndex(distance_->findData(static_cast<int>(p.segmentation.distance)));
  free_start_->setChecked(p.segmentation.free_start);
  lead_in_speed_->setValue(p.segmentation.lead_in_speed);
  min_period_s_->setValue(p.segmentation.min_period_s);
  max_period_s_->setValue(p.segmentation.max_period_s);
  step_weight_->setValue(p.segmentation.step_weight);
  max_degree_->setValue(p.graph.max_degree);
  min_out_degree_->setMaximum(p.graph.max_degree);
  min_out_degree_->setValue(p.graph.min_out_degree);
  heading_invariant_->setChecked(p.graph.heading_invariant);
  seed_->setValue(static_cast<int>(std::min<std::uint32_t>(p.walk.seed, INT_MAX)));
  int start_index = start_pattern_->findData(p.walk.start_pattern);
  if (start_index < 0) {
    // A pattern id beyond the current list (e.g. before the segmentation ran): keep it visible.
    start_pattern_->addItem(QStringLiteral("P%1").arg(p.walk.start_pattern), p.walk.start_pattern);
    start_index = start_pattern_->count() - 1;
  }
  start_pattern_->setCurrentIndex(start_index);
  tie_break_->setCurrentIndex(tie_break_->findData(static_cast<int>(p.walk.tie_break)));
  loop_->setChecked(p.walk.loop);
  root_motion_->setCurrentIndex(root_motion_->findData(static_cast<int>(p.output.root_motion)));
  transition_->setCurrentIndex(transition_->findData(static_cast<int>(p.stitching.transition)));
  transition_s_->setValue(p.stitching.transition_s);
  foot_lock_->setChecked(p.stitching.foot_lock);
  denoise_->setChecked(p.stitching.denoise);
  root_orientation_cutoff_hz_->setValue(p.stitching.root_orientation_cutoff_hz);
  root_translation_cutoff_hz_->setValue(p.stitching.root_translation_cutoff_hz);
  joint_cutoff_hz_->setValue(p.stitching.joint_cutoff_hz);
  in_place_->setChecked(p.stitching.in_place);
  length_s_->setValue(p.output.length_s);
  length_frames_->setValue(p.output.LengthFrames(frame_rate_hz_));
  const BeatSyncParameters& b = p.beat_sync;
  music_path_->setText(QString::fromStdString(b.music_path));
  sync_enabled_->setChecked(b.enabled);
  bpm_override_->setValue(b.bpm_override);
  tempo_factor_->setCurrentIndex(std::max(0, tempo_factor_->findData(b.tempo_factor)));
  mode_->setCurrentIndex(mode_->findData(b.beat_locked));
  beats_per_pattern_->setCurrentIndex(beats_per_pattern_->findData(b.beats_per_pattern));
  downbeat_s_->setValue(b.downbeat_s);
  for (QWidget* w : std::initializer_list<QWidget*>{sync_enabled_, bpm_override_, tempo_factor_}) {
    w->setEnabled(b.has_music());
  }
  for (QWidget* w : std::initializer_list<QWidget*>{mode_, beats_per_pattern_, downbeat_s_}) {
    w->setEnabled(b.active());
  }
  writing_ = false;
}

PipelineParameters Inspector::readWidgets() const {
  PipelineParameters p = parameters_;
  p.segmentation.periods_override = periods_override_->value();
  p.segmentation.period_override_s = period_override_s_->value();
  p.segmentation.period_tolerance_fraction = tolerance_percent_->value() / 100.0;
  p.segmentation.distance = static_cast<SegmentDistance>(distance_->currentData().toInt());
  p.segmentation.free_start = free_start_->isChecked();
  p.segmentation.lead_in_speed = lead_in_speed_->value();
  p.segmentation.min_period_s = min_period_s_->value();
  p.segmentation.max_period_s = max_period_s_->value();
  p.segmentation.step_weight = step_weight_->value();
  p.graph.max_degree = max_degree_->value();
  p.graph.min_out_degree = std::min(min_out_degree_->value(), p.graph.max_degree);
  p.graph.heading_invariant = heading_invariant_->isChecked();
  p.walk.seed = static_cast<std::uint32_t>(seed_->value());
  p.walk.start_pattern = start_pattern_->currentData().toInt();
  p.walk.tie_break = static_cast<WalkTieBreak>(tie_break_->currentData().toInt());
  p.walk.loop = loop_->isChecked();
  p.output.root_motion = static_cast<RootMotion>(root_motion_->currentData().toInt());
  p.stitching.transition = static_cast<StitchTransition>(transition_->currentData().toInt());
  p.stitching.transition_s = transition_s_->value();
  p.stitching.foot_lock = foot_lock_->isChecked();
  p.stitching.denoise = denoise_->isChecked();
  p.stitching.root_orientation_cutoff_hz = root_orientation_cutoff_hz_->value();
  p.stitching.root_translation_cutoff_hz = root_translation_cutoff_hz_->value();
  p.stitching.joint_cutoff_hz = joint_cutoff_hz_->value();
  p.stitching.in_place = in_place_->isChecked();
  p.output.length_s = length_s_->value();
  BeatSyncParameters& b = p.beat_sync;
  b.music_path = music_path_->text().trimmed().toStdString();
  b.enabled = sync_enabled_->isChecked();
  // 0 is "detected"; a typed tempo below the tracker's range is raised to its floor.
  b.bpm_override = bpm_override_->value() > 0.0 ? std::max(bpm_override_->value(), 20.0) : 0.0;
  b.tempo_factor = tempo_factor_->currentData().toDouble();
  b.beat_locked = mode_->currentData().toBool();
  b.beats_per_pattern = beats_per_pattern_->currentData().toInt();
  b.downbeat_s = downbeat_s_->value();
  return p;
}

void Inspector::onEdited() {
  if (writing_) return;
  PipelineParameters next = readWidgets();
  // The period count and the period length are two ways to say one thing: the edited one wins.
  SegmentationParameters& s = next.segmentation;
  const SegmentationParameters& before = parameters_.segmentation;
  // One period is no segmentation: stepping skips from Auto (0) straight to 2 and back.
  if (s.periods_override == 1) s.periods_override = before.periods_override == 0 ? 2 : 0;
  if (s.periods_override != before.periods_override && s.periods_override > 0) {
    s.period_override_s = 0.0;
  } else if (s.period_override_s != before.period_override_s && s.period_override_s > 0.0) {
    s.periods_override = 0;
  }
  // Keep the FFT search band non-empty whichever end moved.
  if (s.min_period_s >= s.max_period_s) {
    if (s.min_period_s != before.min_period_s) {
      s.max_period_s = std::min(s.min_period_s + 0.1, max_period_s_->maximum());
    } else {
      s.min_period_s = std::max(s.max_period_s - 0.1, min_period_s_->minimum());
    }
  }
  const std::optional<ParameterGroup> changed = FirstChangedGroup(parameters_, next);
  parameters_ = next;
  writeWidgets();  // reflects the adjustments above
  if (changed) emit settingsChanged(parameters_, *changed);
}

void Inspector::resetGroup(ParameterGroup g) {
  PipelineParameters next = parameters_;
  ResetGroup(next, g);
  if (next == parameters_) return;
  parameters_ = next;
  writeWidgets();
  emit settingsChanged(parameters_, g);
}

}  // namespace choros::ui
