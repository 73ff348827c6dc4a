#include "ui/views/viewport.h"

#include <QAction>
#include <QEvent>
#include <QFontMetrics>
#include <QGuiApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QPainterPath>
#include <QSysInfo>
#include <QThread>
#include <QWheelEvent>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>

#include "ui/data/pattern_palette.h"
#include "ui/util/number_format.h"
#include "ui/views/character_renderer.h"
#include "ui/views/viewport_renderer.h"

namespace choros::ui {
namespace {

const QColor kBackgroundTop(0x4a, 0x4d, 0x52);
const QColor kBackgroundBottom(0x1f, 0x20, 0x23);
const QVector3D kLeftColor(0.30f, 0.56f, 0.92f);
const QVector3D kRightColor(0.95f, 0.56f, 0.22f);
const QVector3D kCenterColor(0.80f, 0.80f, 0.82f);
const QVector3D kSelectedColor(1.00f, 0.82f, 0.25f);

QVector3D ToQt(const Eigen::Vector3d& v) {
  return QVector3D(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

QVector3D ColorOf(BodySide side) {
  switch (side) {
    case BodySide::kLeft:
      return kLeftColor;
    case BodySide::kRight:
      return kRightColor;
    case BodySide::kCenter:
      break;
  }
  return kCenterColor;
}

std::string Lower(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

QSurfaceFormat BaseSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  return format;
}

struct OpenGlProbe {
  enum class Failure { kNone, kNoContext, kVersion, kNotCurrent };
  Failure failure = Failure::kNoContext;
  int major = 0;
  int minor = 0;
  QString renderer;  // GL_RENDERER
};

OpenGlProbe RunProbe() {
  OpenGlProbe probe;
  // Qt's offscreen platform may hand out a context, but rendering with it is unreliable (a
  // QOpenGLWidget there says "not supported on this platform" and crashes when drawing).
  if (QGuiApplication::platformName() == QStringLiteral("offscreen")) return probe;
  QOpenGLContext context;
  context.setFormat(BaseSurfaceFormat());
  if (!context.create()) return probe;
  const QSurfaceFormat format = context.format();
  probe.major = format.majorVersion();
  probe.minor = format.minorVersion();
  if (context.isOpenGLES() || probe.major < 3 || (probe.major == 3 && probe.minor < 3)) {
    probe.failure = OpenGlProbe::Failure::kVersion;
    return probe;
  }
  QOffscreenSurface surface;
  surface.setFormat(format);
  surface.create();
  if (!surface.isValid() || !context.makeCurrent(&surface)) {
    probe.failure = OpenGlProbe::Failure::kNotCurrent;
    return probe;
  }
  const auto* renderer = context.functions()->glGetString(GL_RENDERER);
  if (renderer != nullptr)
    probe.renderer = QString::fromLatin1(reinterpret_cast<const char*>(renderer));
  context.doneCurrent();
  probe.failure = OpenGlProbe::Failure::kNone;
  return probe;
}

// Once per process: creating a context costs tens of milliseconds, and the answer cannot change.
// Before the first context exists: on a machine with few cores, Mesa llvmpipe rasterises in the
// calling (UI) thread. Its own raster threads compete with the recompute worker for those cores,
// and a UI thread waiting for a raster thread the OS has not scheduled yet froze played frames for
// 100-200 ms (measured at 1280x800 on 2 cores). LP_NUM_THREADS set by the user is left alone; no
// other driver reads it.
const OpenGlProbe& Probe() {
  static const OpenGlProbe probe = [] {
    if (!qEnvironmentVariableIsSet("LP_NUM_THREADS") && QThread::idealThreadCount() <= 4) {
      qputenv("LP_NUM_THREADS", "0");
    }
    return RunProbe();
  }();
  return probe;
}

}  // namespace

QSurfaceFormat ViewportSurfaceFormat() {
  QSurfaceFormat format = BaseSurfaceFormat();
  bool ok = false;
  const int samples = qEnvironmentVariableIntValue("CHOROS_VIEWPORT_SAMPLES", &ok);
  format.setSamples(ok ? samples : (IsSoftwareRenderer(Probe().renderer) ? 0 : 4));
  return format;
}

bool ProbeOpenGl(QString* reason) {
  const OpenGlProbe& probe = Probe();
  if (reason != nullptr) {
    switch (probe.failure) {
      case OpenGlProbe::Failure::kNone:
        break;
      case OpenGlProbe::Failure::kNoContext:
        *reason = QObject::tr("No OpenGL context could be created.");
        break;
      case OpenGlProbe::Failure::kVersion:
        *reason = QObject::tr("OpenGL 3.3 is required; the system offers %1.%2.")
                      .arg(probe.major)
                      .arg(probe.minor);
        break;
      case OpenGlProbe::Failure::kNotCurrent:
        *reason = QObject::tr("The OpenGL context cannot be made current.");
        break;
    }
  }
  return probe.failure == OpenGlProbe::Failure::kNone;
}

QString OpenGlRendererName() { return Probe().renderer; }

bool IsSoftwareRenderer(const QString& renderer) {
  for (const char* name :
       {"llvmpipe", "softpipe", "swrast", "SwiftShader", "Software Rasterizer"}) {
    if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
  }
  return false;
}

BodySide SideOfJoint(const std::string& name) {
  // Drop namespaces such as "mixamorig:" or "Armature|".
  const size_t cut = name.find_last_of(":|");
  const std::string base = cut == std::string::npos ? name : name.substr(cut + 1);
  const std::string lower = Lower(base);
  if (lower.find("left") != std::string::npos) return BodySide::kLeft;
  if (lower.find("right") != std::string::npos) return BodySide::kRight;
  if (base.size() >= 2) {
    // CMU style "LHipJoint", "RFemur" and Poser/DAZ style "lThigh", "rShldr": an L/R (either
    // case) followed by a capital.
    const bool capital_next = std::isupper(static_cast<unsigned char>(base[1])) != 0;
    if ((base[0] == 'L' || base[0] == 'l') && capital_next) return BodySide::kLeft;
    if ((base[0] == 'R' || base[0] == 'r') && capital_next) return BodySide::kRight;
    // "l_knee", "L.Arm", "foot_l", "hand.R".
    const char first = static_cast<char>(std::tolower(static_cast<unsigned char>(base[0])));
    const bool prefix_sep = base[1] == '_' || base[1] == '.';
    if (prefix_sep && first == 'l') return BodySide::kLeft;
    if (prefix_sep && first == 'r') return BodySide::kRight;
    const char last = lower.back();
    const char sep = lower[lower.size() - 2];
    if ((sep == '_' || sep == '.') && last == 'l') return BodySide::kLeft;
    if ((sep == '_' || sep == '.') && last == 'r') return BodySide::kRight;
  }
  return BodySide::kCenter;
}

Viewport::Viewport(ViewportSource* source, QWidget* parent) : QWidget(parent), source_(source) {
  setAttribute(Qt::WA_OpaquePaintEvent);  // every pixel is painted (scene or message)
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setMouseTracking(false);
  setObjectName(QStringLiteral("viewport"));
  CreateActions();
  OnClipChanged();
  OnCharacterChanged();
}

Viewport::~Viewport() {
  // GL resources must be released with the context current.
  if (context_ != nullptr && surface_ != nullptr && context_->makeCurrent(surface_.get())) {
    resolved_.reset();
    framebuffer_.reset();
    if (character_renderer_ != nullptr) character_renderer_->Release();
    character_renderer_.reset();
    renderer_.reset();
    context_->doneCurrent();
  }
}

void Viewport::CreateActions() {
  auto add = [this](const QKeySequence& key, auto slot) {
    auto* action = new QAction(this);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(action, &QAction::triggered, this, slot);
    addAction(action);
    camera_actions_.push_back(action);
  };
  add(QKeySequence(Qt::Key_F), [this] { FrameSelected(); });
  // F frames the dancer from anywhere in the window (the transport's frame field included); views
  // with their own F (the graph) claim it while they have focus.
  camera_actions_.back()->setShortcutContext(Qt::WindowShortcut);
  add(QKeySequence(Qt::Key_Home), [this] { FrameAll(); });
  add(QKeySequence(Qt::KeypadModifier | Qt::Key_1), [this] { ApplyPreset(CameraPreset::kFront); });
  add(QKeySequence(Qt::ControlModifier | Qt::KeypadModifier | Qt::Key_1),
      [this] { ApplyPreset(CameraPreset::kBack); });
  add(QKeySequence(Qt::KeypadModifier | Qt::Key_3), [this] { ApplyPreset(CameraPreset::kSide); });
  add(QKeySequence(Qt::ControlModifier | Qt::KeypadModifier | Qt::Key_3),
      [this] { ApplyPreset(CameraPreset::kOtherSide); });
  add(QKeySequence(Qt::KeypadModifier | Qt::Key_7), [this] { ApplyPreset(CameraPreset::kTop); });
  RetranslateActions();
}

void Viewport::RetranslateActions() {
  // In the order CreateActions made them.
  const QString texts[] = {tr("Frame Selected"), tr("Frame All"), tr("Front View"),
                           tr("Back View"),      tr("Side View"), tr("Other Side View"),
                           tr("Top View")};
  for (size_t i = 0; i < camera_actions_.size() && i < std::size(texts); ++i) {
    QAction* action = camera_actions_[i];
    action->setText(texts[i]);
    action->setToolTip(QStringLiteral("%1 (%2)").arg(
        texts[i], action->shortcut().toString(QKeySequence::NativeText)));
  }
}

bool Viewport::gl_ready() const {
  return context_ != nullptr && context_->isValid() && renderer_ != nullptr &&
         renderer_->initialized();
}

void Viewport::SetFollowRoot(bool follow) {
  follow_root_ = follow;
  if (follow && pose_valid_) {
    const QVector3D root = ToQt(pose_.positions.col(0));
    follow_offset_ = camera_.target() - QVector3D(root.x(), 0.0f, root.z());
  }
  update();
}

void Viewport::SetShowTrajectory(bool show) {
  show_trajectory_ = show;
  update();
}

void Viewport::OnClipChanged() {
  const Clip* clip = source_->displayed_clip();
  // clip_ may be gone already (the document frees the old takes before it signals), so
  // the rig shown last is compared by its remembered joint count, never through clip_.
  const bool same_rig = clip != nullptr && clip->skeleton.joint_count() == shown_joint_count_;
  clip_ = clip;
  shown_joint_count_ = clip != nullptr ? clip->skeleton.joint_count() : -1;
  sides_.clear();
  root_path_.clear();
  ++path_revision_;
  pose_valid_ = false;
  if (clip_ != nullptr && clip_->frame_count() > 0 && clip_->skeleton.joint_count() > 0) {
    head_joints_.clear();
    for (const Joint& joint : clip_->skeleton.joints) {
      sides_.push_back(SideOfJoint(joint.name));
      head_joints_.push_back(Lower(joint.name).find("head") != std::string::npos);
    }
    // End Sites inherit their parent's side (their names are derived, e.g. "Head_end").
    for (size_t j = 0; j < sides_.size(); ++j) {
      const Joint& joint = clip_->skeleton.joints[j];
      if (joint.end_site && joint.parent >= 0)
        sides_[j] = sides_[static_cast<size_t>(joint.parent)];
    }
    extent_ = std::max(1e-3f, static_cast<float>(RestPoseExtent(clip_->skeleton)));
    const Joint& root = clip_->skeleton.joints[0];
    root_path_.reserve(static_cast<size_t>(clip_->frame_count()));
    for (int f = 0; f < clip_->frame_count(); ++f) {
      root_path_.push_back(ToQt(JointLocalTranslation(root, clip_->values.row(f))));
    }
    // Ground: the lowest joint over a sample of frames (feet), so rigs that stand on y = 0 and
    // rigs that float both look grounded.
    float lowest = std::numeric_limits<float>::max();
    const int step = std::max(1, clip_->frame_count() / 120);
    WorldPose pose;
    for (int f = 0; f < clip_->frame_count(); f += step) {
      ComputeWorldPose(clip_->skeleton, clip_->values.row(f), pose);
      lowest = std::min(lowest, static_cast<float>(pose.positions.row(1).minCoeff()));
    }
    ground_height_ = lowest;
    camera_.SetSceneScale(extent_);
  }
  UpdatePose();
  // A new rig, a switch between the take and the dance (which travels elsewhere), or a dancer a
  // recompute moved out of sight: frame the dancer. Otherwise the user's view stays as it is.
  const bool switched = source_->showing_dance() != showed_dance_;
  showed_dance_ = source_->showing_dance();
  if (!same_rig || switched || DancerOutOfView()) FrameDancer();
  update();
}

bool Viewport::DancerOutOfView() const {
  if (!pose_valid_ || follow_root_) return false;
  const QVector4D clip_space = camera_.ProjectionMatrix(Aspect()) * camera_.ViewMatrix() *
                               QVector4D(ToQt(pose_.positions.col(0)), 1.0f);
  if (clip_space.w() <= 0.0f) return true;  // behind the camera
  const float x = clip_space.x() / clip_space.w();
  const float y = clip_space.y() / clip_space.w();
  return std::abs(x) > 0.9f || std::abs(y) > 0.9f;
}

void Viewport::OnFrameChanged() {
  UpdatePose();
  update();
}

void Viewport::UpdatePose() {
  pose_valid_ = false;
  if (clip_ == nullptr || clip_->frame_count() == 0) return;
  const int frame = std::clamp(source_->current_frame(), 0, clip_->frame_count() - 1);
  ComputeWorldPose(clip_->skeleton, clip_->values.row(frame), pose_);
  pose_valid_ = true;
  UpdateCharacterPose();
  if (follow_root_) {
    const QVector3D root = ToQt(pose_.positions.col(0));
    const QVector3D target = QVector3D(root.x(), 0.0f, root.z()) + follow_offset_;
    camera_.SetTarget(target);
  }
}

void Viewport::FrameAll() {
  if (clip_ == nullptr || root_path_.empty()) {
    camera_.Frame(QVector3D(0, 1, 0), 2.0f, Aspect());
    update();
    return;
  }
  QVector3D lo = root_path_.front();
  QVector3D hi = lo;
  for (const QVector3D& p : root_path_) {
    lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
    hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
  }
  lo.setY(ground_height_);
  hi.setY(std::max(hi.y(), ground_height_ + extent_));
  const QVector3D center = (lo + hi) / 2;
  const float radius = (hi - lo).length() / 2 + extent_ * 0.15f;
  camera_.Frame(center, radius, Aspect());
  if (follow_root_) SetFollowRoot(true);
  update();
}

void Viewport::FrameDancer() {
  if (!pose_valid_) {
    FrameAll();
    return;
  }
  // The dancer at about half the view height, standing on the grid, seen from slightly above.
  const QVector3D root = ToQt(pose_.positions.col(0));
  // With a character beside the dancer, the pair is centred.
  QVector3D middle = root;
  float radius = extent_ * 1.05f;
  if (source_->character() != nullptr && !character_overlaid_ && !character_world_.empty()) {
    const Eigen::Matrix4d& character_root = character_world_[0];
    const QVector3D other = CharacterModel().map(QVector3D(
        static_cast<float>(character_root(0, 3)), static_cast<float>(character_root(1, 3)),
        static_cast<float>(character_root(2, 3))));
    middle = (root + other) / 2;
    radius += std::hypot(other.x() - root.x(), other.z() - root.z()) / 2;
  }
  const QVector3D center(middle.x(), ground_height_ + extent_ * 0.5f, middle.z());
  camera_.SetAngles(28.0f, 14.0f);
  camera_.Frame(center, radius, Aspect());
  if (follow_root_) SetFollowRoot(true);
  update();
}

void Viewport::FrameSelected() {
  if (!pose_valid_) return;
  const int joint = source_->selected_joint();
  if (joint >= 0 && joint < pose_.positions.cols()) {
    // Centred on the joint, far enough out that the whole body stays in view.
    const Eigen::Vector3d centre = pose_.positions.col(joint);
    const double reach = (pose_.positions.colwise() - centre).colwise().norm().maxCoeff();
    camera_.Frame(ToQt(centre), std::max(static_cast<float>(reach) * 1.1f, extent_ * 0.1f),
                  Aspect());
  } else {
    const Eigen::Vector3d lo = pose_.positions.rowwise().minCoeff();
    const Eigen::Vector3d hi = pose_.positions.rowwise().maxCoeff();
    camera_.Frame(ToQt((lo + hi) / 2), static_cast<float>((hi - lo).norm() / 2) * 1.1f, Aspect());
  }
  if (follow_root_) SetFollowRoot(true);
  update();
}

void Viewport::ApplyPreset(CameraPreset preset) {
  camera_.ApplyPreset(preset);
  update();
}

float Viewport::Aspect() const {
  return static_cast<float>(std::max(1, width())) / static_cast<float>(std::max(1, height()));
}

bool Viewport::EnsureGl() {
  if (gl_ready()) return true;
  if (gl_failed_) return false;
  const auto fail = [this](const QString& reason) {
    gl_error_ = reason;
    gl_failed_ = true;
    return false;
  };
  QString reason;
  if (!ProbeOpenGl(&reason)) return fail(reason);
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(ViewportSurfaceFormat());
  if (!context_->create()) return fail(tr("No OpenGL context could be created."));
  surface_ = std::make_unique<QOffscreenSurface>();
  surface_->setFormat(context_->format());
  surface_->create();
  if (!surface_->isValid() || !context_->makeCurrent(surface_.get())) {
    return fail(tr("The OpenGL context cannot be made current."));
  }
  renderer_ = std::make_unique<ViewportRenderer>();
  character_renderer_ = std::make_unique<CharacterRenderer>();
  character_dirty_ = true;
  QString error;
  const bool ok = renderer_->Initialize(&error);
  context_->doneCurrent();
  return ok || fail(error);
}

QImage Viewport::RenderScene() {
  if (!EnsureGl()) return {};
  if (!context_->makeCurrent(surface_.get())) {
    gl_error_ = tr("The OpenGL context cannot be made current.");
    return {};
  }
  const qreal dpr = devicePixelRatioF();
  const QSize size_px(std::max(1, static_cast<int>(width() * dpr)),
                      std::max(1, static_cast<int>(height() * dpr)));
  const int samples = ViewportSurfaceFormat().samples();
  if (framebuffer_ == nullptr || framebuffer_->size() != size_px) {
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    format.setSamples(samples);
    framebuffer_ = std::make_unique<QOpenGLFramebufferObject>(size_px, format);
    resolved_.reset();
    if (samples > 0) resolved_ = std::make_unique<QOpenGLFramebufferObject>(size_px);
    // One image for the whole life of this size: a fresh 1-4 MB image per frame would map and
    // unmap memory every frame, and those calls queue behind the worker thread's own.
    frame_ = QImage(size_px, QImage::Format_ARGB32_Premultiplied);
  }
  if (!framebuffer_->isValid() || (resolved_ != nullptr && !resolved_->isValid()) ||
      !framebuffer_->bind()) {
    gl_error_ = tr("The OpenGL framebuffer cannot be created.");
    context_->doneCurrent();
    return {};
  }
  PaintScene(size_px);
  renderer_->EndFrame();
  if (resolved_ != nullptr) {
    QOpenGLFramebufferObject::blitFramebuffer(resolved_.get(), framebuffer_.get());
    resolved_->bind();
  }
  // The scene was drawn upside down (PaintScene), so GL's bottom-up rows arrive top-down; BGRA
  // bytes are ARGB32 words on little-endian machines, so the image needs no conversion.
  QOpenGLFunctions* gl = context_->functions();
  gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->glReadPixels(0, 0, size_px.width(), size_px.height(),
                   QSysInfo::ByteOrder == QSysInfo::LittleEndian ? GL_BGRA : GL_RGBA,
                   GL_UNSIGNED_BYTE, frame_.bits());
  QOpenGLFramebufferObject::bindDefault();
  context_->doneCurrent();
  frame_.setDevicePixelRatio(dpr);
  return frame_;
}

void Viewport::paintEvent(QPaintEvent*) {
  ++paint_count_;
  QPainter painter(this);
  const QImage frame = RenderScene();
  if (frame.isNull()) {
    PaintMessage(painter, tr("The 3D view cannot be drawn"), gl_error_);
    return;
  }
  painter.drawImage(QPoint(0, 0), frame);
  painter.setRenderHint(QPainter::Antialiasing);
  PaintHud(painter);
  PaintAxisGizmo(painter);
}

QImage Viewport::GrabFramebuffer() { return grab().toImage(); }

void Viewport::PaintScene(const QSize& size_px) {
  // Upside down (a y-flipped projection, the background's colours swapped): glReadPixels returns
  // rows bottom-up, so the read-back image is then the right way up without a copy.
  QMatrix4x4 flip;
  flip.scale(1.0f, -1.0f, 1.0f);
  renderer_->BeginFrame(size_px.width(), size_px.height(), camera_.ViewMatrix(),
                        flip * camera_.ProjectionMatrix(Aspect()));
  renderer_->DrawBackground(kBackgroundBottom, kBackgroundTop);

  // Grid spacing from the rig's size: 10 cm / 1 m for a 1.7 m dancer in centimetres or metres.
  const float minor = std::pow(10.0f, std::floor(std::log10(extent_))) / 10.0f;
  const QVector3D focus = camera_.target();
  renderer_->DrawGrid(QVector3D(focus.x(), ground_height_, focus.z()), ground_height_, minor, 10,
                      std::max(extent_ * 6.0f, camera_.distance() * 1.5f));
  if (!pose_valid_) return;

  const float lift = extent_ * 0.002f;
  const QVector3D root = ToQt(pose_.positions.col(0));
  renderer_->DrawShadow(QVector3D(root.x(), ground_height_ + lift, root.z()), extent_ * 0.28f,
                        0.45f);
  if (show_trajectory_ && root_path_.size() > 1) {
    if (renderer_->path_revision() != path_revision_) {
      // One vertex per frame would be 18,000 line segments for a ten-minute take, each set up by
      // the rasteriser every frame: keep a vertex only once the root moved 1% of the rig's size
      // (and always the last one), which leaves the drawn curve unchanged to the eye.
      std::vector<LineVertex> path;
      path_frames_.clear();
      const float min_step = extent_ * 0.01f;
      for (size_t f = 0; f < root_path_.size(); ++f) {
        const QVector3D p(root_path_[f].x(), ground_height_ + 2 * lift, root_path_[f].z());
        if (!path.empty() && f + 1 < root_path_.size() &&
            (p - path.back().position).length() < min_step) {
          continue;
        }
        path.push_back({p, QVector4D(0.35f, 0.80f, 0.85f, 0.85f)});
        path_frames_.push_back(static_cast<int>(f));
      }
      renderer_->SetPath(path_revision_, path);
    }
    // Frames up to the current one solid, the rest faint.
    const auto split =
        std::upper_bound(path_frames_.begin(), path_frames_.end(), source_->current_frame());
    renderer_->DrawPath(static_cast<int>(split - path_frames_.begin()) - 1, 0.30f / 0.85f);
  }

  // The character first, so that an overlaid source dancer is drawn through it.
  PaintCharacter();
  PaintSkeleton(character_drawn_ && character_overlaid_);
}

void Viewport::PaintSkeleton(bool x_ray) {
  const Skeleton& skeleton = clip_->skeleton;
  const int selected = source_->selected_joint();
  const float bone_radius = extent_ * 0.019f;
  const float joint_radius = extent_ * 0.027f;
  std::vector<ShadedCapsule> bones;
  std::vector<ShadedSphere> joints;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    const QVector3D position = ToQt(pose_.positions.col(j));
    const QVector3D color = ColorOf(sides_[static_cast<size_t>(j)]);
    if (joint.parent >= 0) {
      const QVector3D parent = ToQt(pose_.positions.col(joint.parent));
      bones.push_back(
          {parent, position, joint.end_site ? bone_radius * 0.7f : bone_radius, color * 0.85f});
    }
    if (joint.end_site && joint.parent >= 0 && head_joints_[static_cast<size_t>(joint.parent)]) {
      // A head reads better as a head: a sphere between the head joint and its end.
      const QVector3D head = ToQt(pose_.positions.col(joint.parent));
      const float size = std::max((position - head).length() * 0.75f, joint_radius * 2.2f);
      joints.push_back({(head + position) / 2, size, color * 0.95f});
    }
    if (!joint.end_site) {
      const float radius = j == 0 ? joint_radius * 1.3f : joint_radius;
      joints.push_back({position, j == selected ? radius * 1.35f : radius,
                        j == selected ? kSelectedColor : color * 1.08f});
    } else if (j == selected) {
      joints.push_back({position, joint_radius * 1.2f, kSelectedColor});
    }
  }
  if (x_ray) context_->functions()->glDisable(GL_DEPTH_TEST);
  renderer_->DrawCapsules(bones);
  renderer_->DrawSpheres(joints);
  if (x_ray) context_->functions()->glEnable(GL_DEPTH_TEST);
}

QColor Viewport::HudPatternColor() const {
  const int pattern = source_->current_pattern();
  return pattern >= 0 ? PatternColor(pattern) : QColor(170, 170, 175);
}

QStringList Viewport::HudLines() const {
  QStringList lines;
  if (clip_ == nullptr) return lines;
  if (source_->showing_dance()) {
    lines << tr("Synthesised dance");
  } else {
    lines << source_->current_take_name();
  }
  const int pattern = source_->current_pattern();
  lines << (pattern >= 0 ? tr("Pattern %1").arg(pattern) : tr("Pattern –"));
  const int frame = source_->current_frame();
  const double fps = clip_->frame_rate_hz;
  lines << tr("Frame %1 / %2").arg(frame).arg(clip_->frame_count());
  lines << tr("%1 s · %2 fps")
               .arg(FormatFixed(static_cast<double>(frame) / fps, 2), FormatSignificant(fps, 4));
  return lines;
}

void Viewport::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) RetranslateActions();
  if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange) update();
  QWidget::changeEvent(event);
}

void Viewport::PaintHud(QPainter& painter) {
  const QStringList lines = HudLines();
  if (lines.isEmpty()) {
    PaintMessage(painter, tr("No take loaded"),
                 tr("Open a BVH file (Ctrl+O) or drop one onto the window."));
    return;
  }
  QFont title_font = font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.15);
  title_font.setBold(true);
  QFont body_font = font();
  const int margin = 12;
  // Left block: what is shown.
  painter.setPen(QColor(235, 235, 238));
  painter.setFont(title_font);
  const QFontMetrics title_metrics(title_font);
  painter.drawText(margin, margin + title_metrics.ascent(), lines[0]);
  painter.setFont(body_font);
  const QFontMetrics body_metrics(body_font);
  const QColor pattern_color = HudPatternColor();
  const int pattern_y = margin + title_metrics.height() + body_metrics.ascent() + 2;
  painter.setPen(Qt::NoPen);
  painter.setBrush(pattern_color);
  painter.drawRoundedRect(QRectF(margin, pattern_y - body_metrics.ascent() + 2, 10, 10), 2, 2);
  painter.setPen(QColor(210, 210, 214));
  painter.drawText(margin + 16, pattern_y, lines[1]);
  if (const QString character = CharacterHudLine(); !character.isEmpty()) {
    painter.setPen(QColor(150, 215, 165));
    painter.drawText(margin, pattern_y + body_metrics.height() + 2, character);
  }
  // Right block: where we are.
  QFont frame_font = title_font;
  frame_font.setFamily(QStringLiteral("monospace"));
  frame_font.setStyleHint(QFont::Monospace);
  const QFontMetrics frame_metrics(frame_font);
  painter.setFont(frame_font);
  painter.setPen(QColor(235, 235, 238));
  const int right = width() - margin;
  painter.drawText(right - frame_metrics.horizontalAdvance(lines[2]),
                   margin + frame_metrics.ascent(), lines[2]);
  painter.setFont(body_font);
  painter.setPen(QColor(180, 180, 186));
  painter.drawText(right - body_metrics.horizontalAdvance(lines[3]),
                   margin + frame_metrics.height() + body_metrics.ascent() + 2, lines[3]);
  // Bottom right: how to navigate.
  const QString hint = navigation_ == NavigationStyle::kBlender
                           ? tr("MMB orbit · Shift+MMB pan · Wheel zoom · F frame · Home all")
                           : tr("Alt+LMB orbit · Alt+MMB pan · Alt+RMB zoom · F frame · Home all");
  painter.setPen(QColor(150, 150, 156));
  painter.drawText(right - body_metrics.horizontalAdvance(hint), height() - margin, hint);
  if (follow_root_) {
    painter.drawText(margin, height() - margin - 70, tr("Following root"));
  }
}

void Viewport::PaintAxisGizmo(QPainter& painter) {
  const QMatrix4x4 view = camera_.ViewMatrix();
  const QPointF origin(44, height() - 44);
  const float length = 26.0f;
  struct Axis {
    QVector3D direction;
    QColor color;
    const char* label;
  };
  std::vector<Axis> axes = {{{1, 0, 0}, QColor(230, 80, 80), "X"},
                            {{0, 1, 0}, QColor(120, 200, 90), "Y"},
                            {{0, 0, 1}, QColor(80, 140, 240), "Z"}};
  // Far axes first so near ones draw on top.
  std::sort(axes.begin(), axes.end(), [&](const Axis& a, const Axis& b) {
    return view.mapVector(a.direction).z() < view.mapVector(b.direction).z();
  });
  painter.setBrush(QColor(0, 0, 0, 60));
  painter.setPen(Qt::NoPen);
  painter.drawEllipse(origin, 36, 36);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  small.setBold(true);
  painter.setFont(small);
  for (const Axis& axis : axes) {
    const QVector3D d = view.mapVector(axis.direction);
    const QPointF tip = origin + QPointF(d.x(), -d.y()) * length;
    painter.setPen(QPen(axis.color, 2.0));
    painter.drawLine(origin, tip);
    painter.setPen(Qt::NoPen);
    painter.setBrush(axis.color);
    painter.drawEllipse(tip, 7, 7);
    painter.setPen(QColor(20, 20, 20));
    painter.drawText(QRectF(tip.x() - 7, tip.y() - 7, 14, 14), Qt::AlignCenter,
                     QString::fromLatin1(axis.label));
  }
}

void Viewport::PaintMessage(QPainter& painter, const QString& title, const QString& detail) {
  painter.fillRect(rect(), kBackgroundBottom);
  painter.setPen(QColor(225, 225, 228));
  QFont title_font = font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.3);
  title_font.setBold(true);
  painter.setFont(title_font);
  const QRect top = rect().adjusted(20, 0, -20, -rect().height() / 2);
  painter.drawText(top, Qt::AlignHCenter | Qt::AlignBottom | Qt::TextWordWrap, title);
  painter.setFont(font());
  painter.setPen(QColor(170, 170, 176));
  const QRect bottom = rect().adjusted(20, rect().height() / 2 + 8, -20, 0);
  painter.drawText(bottom, Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, detail);
}

QPointF Viewport::Project(const QVector3D& world) const {
  const QMatrix4x4 mvp = camera_.ProjectionMatrix(Aspect()) * camera_.ViewMatrix();
  const QVector4D clip = mvp * QVector4D(world, 1.0f);
  if (clip.w() <= 0.0f) return QPointF(-1e9, -1e9);
  const QVector3D ndc = clip.toVector3DAffine();
  return QPointF((ndc.x() + 1.0f) / 2 * static_cast<float>(width()),
                 (1.0f - ndc.y()) / 2 * static_cast<float>(height()));
}

int Viewport::PickJoint(const QPoint& position_px) const {
  if (!pose_valid_) return -1;
  int best = -1;
  double best_distance = 14.0;
  for (int j = 0; j < pose_.positions.cols(); ++j) {
    const QPointF p = Project(ToQt(pose_.positions.col(j)));
    const double d = std::hypot(p.x() - position_px.x(), p.y() - position_px.y());
    if (d < best_distance) {
      best_distance = d;
      best = j;
    }
  }
  return best;
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->position().toPoint();
  press_position_ = last_mouse_;
  const Qt::KeyboardModifiers mods = event->modifiers();
  const Qt::MouseButton button = event->button();
  drag_ = Drag::kNone;
  if (navigation_ == NavigationStyle::kBlender) {
    if (button == Qt::MiddleButton) {
      drag_ = (mods & Qt::ShiftModifier)     ? Drag::kPan
              : (mods & Qt::ControlModifier) ? Drag::kZoom
                                             : Drag::kOrbit;
    }
  } else if (mods & Qt::AltModifier) {
    drag_ = button == Qt::LeftButton     ? Drag::kOrbit
            : button == Qt::MiddleButton ? Drag::kPan
            : button == Qt::RightButton  ? Drag::kZoom
                                         : Drag::kNone;
  }
  if (drag_ != Drag::kNone) {
    setCursor(drag_ == Drag::kPan ? Qt::SizeAllCursor : Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPoint position = event->position().toPoint();
  const QPoint delta = position - last_mouse_;
  last_mouse_ = position;
  switch (drag_) {
    case Drag::kOrbit:
      camera_.Orbit(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
      break;
    case Drag::kPan:
      camera_.Pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()),
                  static_cast<float>(height()));
      if (follow_root_) SetFollowRoot(true);
      break;
    case Drag::kZoom:
      camera_.Zoom(static_cast<float>(delta.x() - delta.y()) / 40.0f);
      break;
    case Drag::kNone:
      QWidget::mouseMoveEvent(event);
      return;
  }
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  const bool was_dragging = drag_ != Drag::kNone;
  drag_ = Drag::kNone;
  unsetCursor();
  if (!was_dragging && event->button() == Qt::LeftButton &&
      (event->position().toPoint() - press_position_).manhattanLength() < 4) {
    emit jointPicked(PickJoint(event->position().toPoint()));
  }
  QWidget::mouseReleaseEvent(event);
}

void Viewport::wheelEvent(QWheelEvent* event) {
  // Some platforms report Alt+wheel on the horizontal axis.
  const QPoint angle = event->angleDelta();
  const int delta = angle.y() != 0 ? angle.y() : angle.x();
  if (event->modifiers() & Qt::AltModifier) {
    const int frames = delta > 0 ? -1 : (delta < 0 ? 1 : 0);
    emit frameRequested(source_->current_frame() + frames);
  } else {
    camera_.Zoom(static_cast<float>(delta) / 120.0f);
    update();
  }
  event->accept();
}

ViewportMessage::ViewportMessage(QString reason, QWidget* parent)
    : QWidget(parent), reason_(std::move(reason)) {
  setObjectName(QStringLiteral("viewportMessage"));
  setMinimumSize(320, 240);
}

void ViewportMessage::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackgroundBottom);
  painter.setPen(QColor(225, 225, 228));
  QFont title_font = font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.3);
  title_font.setBold(true);
  painter.setFont(title_font);
  painter.drawText(rect().adjusted(20, 0, -20, -rect().height() / 2),
                   Qt::AlignHCenter | Qt::AlignBottom | Qt::TextWordWrap,
                   tr("The 3D view is unavailable"));
  painter.setFont(font());
  painter.setPen(QColor(170, 170, 176));
  painter.drawText(rect().adjusted(20, rect().height() / 2 + 8, -20, 0),
                   Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
                   reason_ + QLatin1Char('\n') +
                       tr("Everything else works; run on a display with OpenGL 3.3 to see the "
                          "dancer."));
}

}  // namespace choros::ui
