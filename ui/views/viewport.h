// Viewport: the 3D view of the displayed clip (a take or the synthesised dance). Shaded capsule
// bones with joint spheres (left side blue, right side orange, as in DCC tools), ground grid, root
// trajectory, blob shadow, and a HUD with take, pattern and frame.
//
// Navigation (Blender defaults): MMB orbit, Shift+MMB pan, Ctrl+MMB or wheel zoom, Alt+wheel scrubs
// frames. Maya style (option): Alt+LMB orbit, Alt+MMB pan, Alt+RMB zoom. LMB picks a joint.
// Without a usable OpenGL 3.3 context the widget paints a message instead of the scene; main
// windows should prefer ProbeOpenGl() and a ViewportMessage before creating one.
//
// Rendering: OpenGL 3.3 core into an offscreen framebuffer of the widget's own context, read back
// and drawn by QPainter together with the HUD. Deliberately not a QOpenGLWidget: one of those in a
// window makes Qt composite the whole top-level window with OpenGL on every repaint, which under
// software OpenGL (Mesa llvmpipe, CI, remote desktops) cost about 55 ms per played frame at
// 1280x800, while this widget's read back costs a millisecond or two and the rest of the window is
// flushed as plain dirty rectangles.
#pragma once

#include <QImage>
#include <QMatrix4x4>
#include <QPoint>
#include <QString>
#include <QSurfaceFormat>
#include <QWidget>
#include <memory>
#include <vector>

#include "core/motion/kinematics.h"
#include "ui/views/viewport_camera.h"
#include "ui/views/viewport_source.h"

class QAction;
class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace choros::ui {

class CharacterRenderer;
class ViewportRenderer;

enum class NavigationStyle { kBlender, kMaya };

// The surface format the viewport asks for: OpenGL 3.3 core, depth, and 4x MSAA on a GPU but none
// on a software rasteriser (Mesa llvmpipe/softpipe, SwiftShader, where 4x MSAA quadruples the cost
// of every repaint). CHOROS_VIEWPORT_SAMPLES overrides the sample count either way.
QSurfaceFormat ViewportSurfaceFormat();
// Tries to create and use a context of that format; on failure explains why in `reason`. The
// probe runs once per process; later calls return its answer.
bool ProbeOpenGl(QString* reason);
// GL_RENDERER of the probed context ("" when there is none), and whether it names a software
// rasteriser.
QString OpenGlRendererName();
bool IsSoftwareRenderer(const QString& renderer);

// Side of a joint from its name (LeftArm, mixamorig:LeftHand, LHipJoint, l_knee, foot.L, ...).
enum class BodySide { kCenter, kLeft, kRight };
BodySide SideOfJoint(const std::string& name);

class Viewport : public QWidget {
  Q_OBJECT

 public:
  // Shows what `source` (which must outlive the viewport) answers; it reads the source again when
  // told of a change (OnClipChanged, OnFrameChanged, ...) and on every paint.
  explicit Viewport(ViewportSource* source, QWidget* parent = nullptr);
  ~Viewport() override;

  [[nodiscard]] const OrbitCamera& camera() const { return camera_; }
  [[nodiscard]] NavigationStyle navigation_style() const { return navigation_; }
  void SetNavigationStyle(NavigationStyle style) { navigation_ = style; }
  [[nodiscard]] bool follow_root() const { return follow_root_; }
  void SetFollowRoot(bool follow);
  void SetShowTrajectory(bool show);
  [[nodiscard]] bool show_trajectory() const { return show_trajectory_; }
  // The loaded character (ViewportSource::character()): drawn skinned beside the source dancer, or
  // on it when overlaid; its own skeleton drawn over the mesh when asked (viewport_character.cpp).
  void SetShowCharacterSkeleton(bool show);
  [[nodiscard]] bool show_character_skeleton() const { return show_character_skeleton_; }
  void SetCharacterOverlaid(bool overlaid);
  [[nodiscard]] bool character_overlaid() const { return character_overlaid_; }
  // Whether the last painted frame drew the character's mesh, and why it could not (empty when
  // it did or no character is loaded).
  [[nodiscard]] bool character_drawn() const { return character_drawn_; }
  [[nodiscard]] QString character_error() const { return character_error_; }
  // Where the character stands (its rest height's middle) in widget coordinates.
  [[nodiscard]] QPointF CharacterScreenCenter() const;
  // The HUD line naming the character and its pose ("" without one), with the reason its mesh is
  // not drawn when it is not.
  [[nodiscard]] QString CharacterHudLine() const;
  // Scene space of the character to the viewport's world: its rest height scaled to the source's,
  // standing on the source's ground, beside (or on) the source dancer.
  [[nodiscard]] QMatrix4x4 CharacterModel() const;
  // Non-empty when the scene cannot be drawn (no OpenGL 3.3, shader errors).
  [[nodiscard]] QString gl_error() const { return gl_error_; }
  [[nodiscard]] bool gl_ready() const;
  // Number of frames painted so far (tests check that playback repaints).
  [[nodiscard]] int paint_count() const { return paint_count_; }
  // The HUD lines currently shown (tests read them instead of OCR).
  [[nodiscard]] QStringList HudLines() const;
  // The HUD's swatch of the pattern under the playhead: PatternColor, as on the timeline and in the
  // graph; grey when no pattern is known.
  [[nodiscard]] QColor HudPatternColor() const;
  // The dancer's root is outside the view (e.g. a recomputed dance starts elsewhere).
  [[nodiscard]] bool DancerOutOfView() const;
  // The viewport as shown: scene and HUD (renders a frame now).
  QImage GrabFramebuffer();

  // Camera actions (F, Home, numpad presets); also listed in the View menu.
  [[nodiscard]] std::vector<QAction*> camera_actions() const { return camera_actions_; }

 public slots:
  void FrameAll();
  void FrameSelected();
  // The current pose, large and centred, from a three-quarter view (used when a take opens).
  void FrameDancer();
  void ApplyPreset(choros::ui::CameraPreset preset);

  // The source's changes: a new displayed clip, playhead, character or retargeted dance (a new
  // selection or result only needs update()).
  void OnClipChanged();
  void OnFrameChanged();
  void OnCharacterChanged();
  void OnCharacterDanceChanged();

 signals:
  void jointPicked(int joint);
  // Alt+wheel: the frame the user scrubbed to (not clamped).
  void frameRequested(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void changeEvent(QEvent* event) override;  // repaints the HUD for a new language or locale

 private:
  enum class Drag { kNone, kOrbit, kPan, kZoom };
  void CreateActions();
  void RetranslateActions();  // the camera actions' texts (the HUD calls tr() when painted)
  void UpdatePose();
  // Creates the context, surface and renderer on first use; false (and gl_error_) if impossible.
  bool EnsureGl();
  // The scene rendered at the widget's size in device pixels, or a null image.
  QImage RenderScene();
  void PaintScene(const QSize& size_px);
  void UpdateCharacterPose();
  // The source's retargeted dance when it belongs to the displayed clip, else null.
  [[nodiscard]] const Clip* CharacterDanceClip() const;
  void PaintCharacter();
  void PaintSkeleton(bool x_ray);
  void PaintHud(QPainter& painter);
  void PaintAxisGizmo(QPainter& painter);
  void PaintMessage(QPainter& painter, const QString& title, const QString& detail);
  [[nodiscard]] float Aspect() const;
  [[nodiscard]] QPointF Project(const QVector3D& world) const;
  [[nodiscard]] int PickJoint(const QPoint& position_px) const;

  ViewportSource* source_;
  std::unique_ptr<ViewportRenderer> renderer_;
  std::unique_ptr<CharacterRenderer> character_renderer_;
  OrbitCamera camera_;
  NavigationStyle navigation_ = NavigationStyle::kBlender;
  bool follow_root_ = false;
  // Whether the clip shown last was the dance (a switch between take and dance re-frames).
  bool showed_dance_ = false;
  bool show_trajectory_ = true;
  QVector3D follow_offset_;
  QString gl_error_;
  bool gl_failed_ = false;  // do not retry every frame
  // Declared before renderer_ users: destroyed explicitly, with the context current (~Viewport).
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLFramebufferObject> framebuffer_;
  std::unique_ptr<QOpenGLFramebufferObject> resolved_;  // the MSAA resolve target, if samples > 0
  QImage frame_;                                        // the read-back scene, reused
  int paint_count_ = 0;

  // Per displayed clip. clip_ is the source's and valid only until the next OnClipChanged;
  // shown_joint_count_ is its rig's joint count (-1 = none), kept by value.
  const Clip* clip_ = nullptr;
  int shown_joint_count_ = -1;
  std::vector<BodySide> sides_;
  std::vector<bool> head_joints_;     // joints whose end site is drawn as a head
  std::vector<QVector3D> root_path_;  // root position per frame
  quint64 path_revision_ = 1;         // names root_path_ for the renderer's cached copy
  std::vector<int> path_frames_;      // the frame of each vertex of that (thinned) copy
  float extent_ = 1.0f;               // RestPoseExtent, skeleton units
  float ground_height_ = 0.0f;
  // Per frame.
  WorldPose pose_;
  bool pose_valid_ = false;

  // The character: uploaded to the GPU on the next paint after it changed.
  bool character_dirty_ = false;
  bool character_drawn_ = false;
  QString character_error_;
  bool show_character_skeleton_ = false;
  bool character_overlaid_ = false;
  std::vector<BodySide> character_sides_;
  std::vector<Eigen::Matrix4d> character_world_;  // scene-space joint transforms, this frame
  QVector3D character_origin_;  // the centre of the retargeted dance's path (character space)

  Drag drag_ = Drag::kNone;
  QPoint last_mouse_;
  QPoint press_position_;
  std::vector<QAction*> camera_actions_;
};

// What the main window shows in place of the viewport when OpenGL cannot be used.
class ViewportMessage : public QWidget {
  Q_OBJECT

 public:
  ViewportMessage(QString reason, QWidget* parent = nullptr);
  [[nodiscard]] QString reason() const { return reason_; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString reason_;
};

}  // namespace choros::ui
