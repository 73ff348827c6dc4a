// Viewport pieces that need no pixels: camera maths, left/right colouring, joint picking by name.
#include <gtest/gtest.h>

#include <QtMath>
#include <algorithm>

#include "core/project/staged_pipeline.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/viewport_binding.h"
#include "ui/data/pattern_palette.h"
#include "ui/document/document.h"
#include "ui/views/viewport.h"
#include "ui/views/viewport_camera.h"

namespace choros::ui {
namespace {

TEST(SideOfJoint, RecognisesTheCommonNamingSchemes) {
  EXPECT_EQ(SideOfJoint("LeftArm"), BodySide::kLeft);
  EXPECT_EQ(SideOfJoint("mixamorig:RightHand"), BodySide::kRight);
  EXPECT_EQ(SideOfJoint("LHipJoint"), BodySide::kLeft);
  EXPECT_EQ(SideOfJoint("RFemur"), BodySide::kRight);
  EXPECT_EQ(SideOfJoint("l_knee"), BodySide::kLeft);
  EXPECT_EQ(SideOfJoint("foot.R"), BodySide::kRight);
  EXPECT_EQ(SideOfJoint("Hips"), BodySide::kCenter);
  EXPECT_EQ(SideOfJoint("LowerBack"), BodySide::kCenter);  // 'L' + lower case is not a side
  EXPECT_EQ(SideOfJoint("Rib"), BodySide::kCenter);
  EXPECT_EQ(SideOfJoint("Neck1"), BodySide::kCenter);
  EXPECT_EQ(SideOfJoint("lThigh"), BodySide::kLeft);  // Poser/DAZ (the CMU salsa rigs)
  EXPECT_EQ(SideOfJoint("rShldr"), BodySide::kRight);
  EXPECT_EQ(SideOfJoint("rib"), BodySide::kCenter);
  EXPECT_EQ(SideOfJoint("leftEye"), BodySide::kLeft);
}

TEST(OrbitCamera, FrameFitsTheSphereAndLooksAtIt) {
  OrbitCamera camera;
  camera.SetSceneScale(170.0f);
  camera.Frame(QVector3D(10, 90, -5), 100.0f, 1.5f);
  EXPECT_EQ(camera.target(), QVector3D(10, 90, -5));
  const float half_fov = qDegreesToRadians(camera.vertical_fov_deg()) / 2;
  // The sphere's silhouette fits the vertical field of view (the narrower one at aspect 1.5).
  EXPECT_GE(camera.distance() * std::sin(half_fov), 100.0f);
  EXPECT_LE(camera.distance() * std::sin(half_fov), 110.0f);
  const QVector3D in_view = camera.ViewMatrix().map(QVector3D(10, 90, -5));
  EXPECT_NEAR(in_view.x(), 0.0f, 1e-3f);
  EXPECT_NEAR(in_view.y(), 0.0f, 1e-3f);
  EXPECT_NEAR(-in_view.z(), camera.distance(), 1e-2f);
}

TEST(OrbitCamera, PresetsLookAlongTheAxes) {
  OrbitCamera camera;
  camera.SetTarget(QVector3D(0, 0, 0));
  camera.SetDistance(5.0f);
  camera.ApplyPreset(CameraPreset::kFront);
  EXPECT_NEAR(camera.EyePosition().z(), 5.0f, 1e-4f);
  camera.ApplyPreset(CameraPreset::kSide);
  EXPECT_NEAR(camera.EyePosition().x(), 5.0f, 1e-4f);
  camera.ApplyPreset(CameraPreset::kTop);
  EXPECT_GT(camera.EyePosition().y(), 4.99f);
}

TEST(OrbitCamera, ZoomAndOrbitStayInRange) {
  OrbitCamera camera;
  camera.SetSceneScale(2.0f);
  for (int i = 0; i < 200; ++i) camera.Zoom(1.0f);
  EXPECT_GT(camera.distance(), 0.0f);
  camera.Orbit(0.0f, 10000.0f);
  EXPECT_LE(camera.pitch_deg(), 89.5f);
  const float before = camera.target().x();
  camera.Pan(100.0f, 0.0f, 500.0f);
  EXPECT_NE(camera.target().x(), before);
}

TEST(Viewport, HudNamesTakePatternAndFrame) {
  Document document;
  ViewportBinding source(&document);
  Viewport viewport(&source);
  source.Connect(&viewport);
  viewport.resize(640, 480);
  document.ResetTakes(Take{QString(), test::MakeSwingClip(90, 30.0, "waltz")});
  PipelineResult result;
  result.boundaries = {{0, 30, 60, 90}};
  document.SetPipelineResult(std::make_shared<const PipelineResult>(result));
  document.SetCurrentFrame(45);
  const QStringList hud = viewport.HudLines();
  ASSERT_EQ(hud.size(), 4);
  EXPECT_EQ(hud[0], QStringLiteral("waltz"));
  EXPECT_EQ(hud[1], QStringLiteral("Pattern 1"));
  EXPECT_EQ(hud[2], QStringLiteral("Frame 45 / 90"));
  EXPECT_TRUE(hud[3].startsWith(QStringLiteral("1.50 s"))) << hud[3].toStdString();
}

// The HUD's pattern swatch has the pattern's colour on the timeline and in the graph.
TEST(Viewport, HudSwatchHasThePatternColor) {
  Document document;
  ViewportBinding source(&document);
  Viewport viewport(&source);
  source.Connect(&viewport);
  viewport.resize(640, 480);
  viewport.show();
  document.ResetTakes(Take{QString(), test::MakeSwingClip(90, 30.0, "waltz")});
  PipelineResult result;
  result.boundaries = {{0, 30, 60, 90}};
  document.SetPipelineResult(std::make_shared<const PipelineResult>(result));
  document.SetCurrentFrame(45);
  test::Pump(100);
  const int pattern = document.current_pattern();
  ASSERT_GE(pattern, 0);
  EXPECT_EQ(viewport.HudPatternColor(), PatternColor(pattern));
  if (!viewport.gl_ready()) GTEST_SKIP() << "no OpenGL: " << viewport.gl_error().toStdString();
  const QImage image = viewport.GrabFramebuffer();
  ASSERT_FALSE(image.isNull());
  // The swatch: a 10 x 10 square at the left margin (12 px) below the title line.
  int matching = 0;
  const QRgb expected = PatternColor(pattern).rgb();
  for (int y = 0; y < std::min(80, image.height()); ++y) {
    for (int x = 10; x < 26; ++x) {
      if ((image.pixel(x, y) & 0xffffff) == (expected & 0xffffff)) ++matching;
    }
  }
  EXPECT_GE(matching, 25) << "swatch pixels in the pattern colour";
}

TEST(Viewport, RepaintsWhenTheFrameChanges) {
  Document document;
  ViewportBinding source(&document);
  Viewport viewport(&source);
  source.Connect(&viewport);
  viewport.resize(640, 480);
  viewport.show();
  document.ResetTakes(Take{QString(), test::MakeSwingClip(90)});
  test::Pump(100);
  const int before = viewport.paint_count();
  document.SetCurrentFrame(10);
  test::Pump(100);
  EXPECT_GT(viewport.paint_count(), before);
}

TEST(Viewport, ShowsAMessageOrTheSceneNeverNothing) {
  Document document;
  ViewportBinding source(&document);
  Viewport viewport(&source);
  source.Connect(&viewport);
  viewport.resize(400, 300);
  viewport.show();
  test::Pump(100);
  // Either the renderer came up, or there is an explanation to paint.
  EXPECT_TRUE(viewport.gl_ready() || !viewport.gl_error().isEmpty() || !ProbeOpenGl(nullptr));
}

}  // namespace
}  // namespace choros::ui
