// The character in the editor: File > Load Character puts it in the document and the viewport,
// which draws it skinned on the GPU where the CPU skinning says it stands. CesiumMan by Cesium,
// CC BY 4.0 (../shared/data/characters; the tests skip without it).
#include <gtest/gtest.h>

#include <QAction>
#include <QColor>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <filesystem>

#include "core/io/clip_io.h"
#include "core/retarget/character.h"
#include "core/retarget/character_mesh.h"
#include "tests/ui/test_support.h"
#include "ui/controllers/character_controller.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/views/viewport.h"
#include "ui/workers/character_loader.h"

namespace choros::ui {
namespace {

QString CesiumManPath() {
  return QString::fromUtf8(CHOROS_SHARED_DIR) + QStringLiteral("/data/characters/CesiumMan.glb");
}

// Loads `path` through File > Load Character (its dialog answering `path`) and waits for the end.
bool LoadThroughMenu(MainWindow& window, const QString& path) {
  CharacterController* characters = window.characters();
  characters->SetOpenDialog([path](const QString& filter) {
    EXPECT_TRUE(filter.contains(QStringLiteral("*.glb")) &&
                filter.contains(QStringLiteral("*.fbx")))
        << filter.toStdString();
    return path;
  });
  QSignalSpy finished(characters, &CharacterController::loadFinished);
  characters->load_action()->trigger();
  if (!test::WaitUntil([&] { return !finished.isEmpty(); }, 60000)) return false;
  return finished.front().front().toBool();
}

// The widget-space box of the character's CPU-skinned pose (rest, or `world`), through the
// viewport's camera.
QRectF CpuSkinBox(const Viewport& viewport, const LoadedCharacter& loaded,
                  const std::vector<Eigen::Matrix4d>* world = nullptr) {
  const std::vector<Eigen::Matrix4f> skinning = SkinningMatrices(
      loaded.character, world != nullptr ? *world : CharacterRestMatrices(loaded.character));
  const QMatrix4x4 mvp = viewport.camera().ProjectionMatrix(static_cast<float>(viewport.width()) /
                                                            static_cast<float>(viewport.height())) *
                         viewport.camera().ViewMatrix() * viewport.CharacterModel();
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const CharacterPrimitive& primitive : loaded.mesh.primitives) {
    SkinPrimitive(primitive, skinning, positions, normals);
    for (const Eigen::Vector3f& p : positions) {
      const QVector3D ndc = mvp.map(QVector3D(p.x(), p.y(), p.z()));
      const double x = (ndc.x() + 1.0) / 2 * viewport.width();
      const double y = (1.0 - ndc.y()) / 2 * viewport.height();
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

// The box of the pixels that differ between two frames (by more than a little in any channel),
// within `area` (the HUD's texts are elsewhere) and above `max_y` (when >= 0).
QRect ChangedBox(const QImage& a, const QImage& b, const QRect& area, int* count = nullptr,
                 int max_y = -1) {
  QRect box;
  int changed = 0;
  const QRect within = area & a.rect();
  for (int y = within.top(); y <= (max_y >= 0 ? std::min(max_y, within.bottom()) : within.bottom());
       ++y) {
    for (int x = within.left(); x <= within.right(); ++x) {
      const QColor p = a.pixelColor(x, y);
      const QColor q = b.pixelColor(x, y);
      if (std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) +
              std::abs(p.blue() - q.blue()) >
          24) {
        box |= QRect(x, y, 1, 1);
        ++changed;
      }
    }
  }
  if (count != nullptr) *count = changed;
  return box;
}

QImage Frame(Viewport& viewport) {
  test::Pump(50);
  return viewport.GrabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

class CharacterView : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(CesiumManPath().toStdString()))
      GTEST_SKIP() << "CesiumMan.glb absent";
    window_ = std::make_unique<MainWindow>(test::QuietWindowOptions());
    window_->resize(1200, 800);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    // A small take: the character stands beside its dancer.
    window_->document()->ResetTakes(Take{QString(), test::MakeSwingClip(60)});
    window_->characters()->skeleton_action()->setChecked(false);
    window_->characters()->overlay_action()->setChecked(false);
  }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(CharacterView, LoadCharacterPutsItInTheDocumentAndTheViewport) {
  ASSERT_TRUE(LoadThroughMenu(*window_, CesiumManPath()));
  const std::shared_ptr<const LoadedCharacter> loaded = window_->document()->character();
  ASSERT_NE(loaded, nullptr);
  EXPECT_EQ(loaded->character.joint_count(), 19);
  EXPECT_EQ(loaded->mesh.primitives.size(), 1u);
  ASSERT_EQ(loaded->images.size(), 1u);
  EXPECT_FALSE(loaded->images[0].isNull()) << "the JPEG texture was not decoded";
  EXPECT_TRUE(window_->characters()->unload_action()->isEnabled());
  Viewport* viewport = window_->viewport();
  if (viewport == nullptr || !viewport->gl_ready())
    GTEST_SKIP() << "no OpenGL for the pixel checks";
  const QImage with = Frame(*viewport);
  EXPECT_TRUE(viewport->character_drawn()) << viewport->character_error().toStdString();
  // Where the GPU drew it is where the CPU skinning puts it (within a few pixels).
  window_->characters()->unload_action()->trigger();
  EXPECT_EQ(window_->document()->character(), nullptr);
  const QImage without = Frame(*viewport);
  EXPECT_FALSE(viewport->character_drawn());
  window_->document()->SetCharacter(loaded);
  const QImage again = Frame(*viewport);
  const QRectF cpu = CpuSkinBox(*viewport, *loaded);
  int changed = 0;
  // The blob shadow under the character changes the floor too: compare above the knees.
  const QRect around = cpu.toAlignedRect().adjusted(-40, -40, 40, 40);
  const QRect drawn = ChangedBox(again, without, around, &changed,
                                 static_cast<int>(cpu.top() + 0.7 * cpu.height()));
  ASSERT_GT(changed, 500) << "the character is not drawn";
  EXPECT_NEAR(drawn.left(), cpu.left(), 4);
  EXPECT_NEAR(drawn.right(), cpu.right(), 4);
  EXPECT_NEAR(drawn.top(), cpu.top(), 4);
  EXPECT_TRUE(ChangedBox(with, again, around).isEmpty())
      << "the same character draws the same frame";
  const QPointF centre = viewport->CharacterScreenCenter();
  EXPECT_TRUE(cpu.contains(centre));
}

// The skinned draw uses the material's colour: the mesh in pure red shows red where it stands,
// and nothing red once hidden.
TEST_F(CharacterView, SkinnedDrawShowsTheMaterialColour) {
  ASSERT_TRUE(LoadThroughMenu(*window_, CesiumManPath()));
  Viewport* viewport = window_->viewport();
  if (viewport == nullptr || !viewport->gl_ready())
    GTEST_SKIP() << "no OpenGL for the pixel checks";
  auto red = std::make_shared<LoadedCharacter>(*window_->document()->character());
  for (CharacterPrimitive& primitive : red->mesh.primitives) {
    primitive.base_color = Eigen::Vector4f(0.9f, 0.05f, 0.05f, 1.0f);
    primitive.texture = -1;
  }
  window_->document()->SetCharacter(red);
  const auto count_red = [](const QImage& image, const QRect& box) {
    int count = 0;
    for (int y = box.top(); y <= box.bottom(); ++y) {
      for (int x = box.left(); x <= box.right(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (c.red() > 90 && c.red() > 2 * c.green() + 20 && c.red() > 2 * c.blue() + 20) ++count;
      }
    }
    return count;
  };
  const QImage shown = Frame(*viewport);
  const QRect box = CpuSkinBox(*viewport, *red).toAlignedRect() & shown.rect();
  ASSERT_FALSE(box.isEmpty());
  const int red_pixels = count_red(shown, box);
  // CesiumMan covers a good part of his box (arms out).
  EXPECT_GT(red_pixels, box.width() * box.height() / 8) << "of " << box.width() * box.height();
  window_->characters()->unload_action()->trigger();
  EXPECT_EQ(count_red(Frame(*viewport), box), 0);
}

TEST_F(CharacterView, SkeletonAndOverlayTogglesChangeWhatIsDrawn) {
  ASSERT_TRUE(LoadThroughMenu(*window_, CesiumManPath()));
  Viewport* viewport = window_->viewport();
  if (viewport == nullptr || !viewport->gl_ready())
    GTEST_SKIP() << "no OpenGL for the pixel checks";
  const QImage mesh_only = Frame(*viewport);
  const QRectF cpu = CpuSkinBox(*viewport, *window_->document()->character());
  window_->characters()->skeleton_action()->setChecked(true);
  EXPECT_TRUE(viewport->show_character_skeleton());
  const QImage with_skeleton = Frame(*viewport);
  int changed = 0;
  const QRect around = cpu.toAlignedRect().adjusted(-40, -40, 40, 40);
  const QRect bones = ChangedBox(mesh_only, with_skeleton, around, &changed);
  EXPECT_GT(changed, 100) << "the skeleton overlay draws nothing";
  EXPECT_TRUE(cpu.adjusted(-8, -8, 8, 8).contains(QRectF(bones)))
      << "the bones are not on the character";
  window_->characters()->skeleton_action()->setChecked(false);
  EXPECT_TRUE(ChangedBox(mesh_only, Frame(*viewport), around).isEmpty());
  // Overlaid: the character moves onto the dancer (the camera re-frames; the character's centre is
  // then on the dancer's root, not beside it).
  const QMatrix4x4 beside = viewport->CharacterModel();
  window_->characters()->overlay_action()->setChecked(true);
  EXPECT_TRUE(viewport->character_overlaid());
  const QMatrix4x4 on = viewport->CharacterModel();
  EXPECT_LT(on.map(QVector3D()).x(), beside.map(QVector3D()).x());
  EXPECT_FALSE(ChangedBox(mesh_only, Frame(*viewport), around).isEmpty());
  EXPECT_TRUE(viewport->character_drawn());
}

TEST_F(CharacterView, BrokenCharacterFileNamesItAndChangesNothing) {
  ASSERT_TRUE(LoadThroughMenu(*window_, CesiumManPath()));
  const std::shared_ptr<const LoadedCharacter> before = window_->document()->character();
  QSignalSpy errors(window_.get(), &MainWindow::errorShown);
  const QString broken = test::WriteTempFile(QStringLiteral("broken_character.glb"),
                                             QByteArray("glTF\x02garbage", 12));
  EXPECT_FALSE(LoadThroughMenu(*window_, broken));
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors.front().at(1).toString().contains(broken))
      << errors.front().at(1).toString().toStdString();
  EXPECT_EQ(window_->document()->character(), before);
}

// Export Dance on Character over the character's own file is refused before the export starts,
// as choros-cli refuses it, and the file is left as it was (a copy of CesiumMan: the shared
// file is never at risk).
TEST_F(CharacterView, ExportRefusesToWriteOverTheCharacter) {
  QFile original(CesiumManPath());
  ASSERT_TRUE(original.open(QIODevice::ReadOnly));
  const QByteArray bytes = original.readAll();
  const QString copy = test::WriteTempFile(QStringLiteral("cesium_copy.glb"), bytes);
  ASSERT_TRUE(window_->OpenInitial(QString()));  // the built-in sample take: it has legs
  ASSERT_TRUE(test::WaitForDance(*window_));
  ASSERT_TRUE(LoadThroughMenu(*window_, copy));
  ASSERT_TRUE(test::WaitUntil(
      [&] { return window_->document()->character_dance().clip != nullptr; }, 60000))
      << window_->document()->character_dance().note.toStdString();
  window_->characters()->SetSaveDialog([copy](const QString&) { return copy; });
  QSignalSpy errors(window_.get(), &MainWindow::errorShown);
  QSignalSpy exported(window_->characters(), &CharacterController::exportFinished);
  window_->characters()->export_action()->trigger();
  ASSERT_EQ(exported.size(), 1);
  EXPECT_FALSE(exported.front().front().toBool());
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors.front().at(1).toString().contains(QStringLiteral("is the input")))
      << errors.front().at(1).toString().toStdString();
  QFile after(copy);
  ASSERT_TRUE(after.open(QIODevice::ReadOnly));
  EXPECT_TRUE(after.readAll() == bytes);
}

// The sample dance retargeted onto the Knight: the character dances (its pose follows the frame,
// drawn where the CPU skinning of the retargeted pose puts it), and Export Dance on Character
// writes a GLB with the dance among the character's clips.
TEST_F(CharacterView, TheKnightDancesTheSampleAndExports) {
  const QString knight =
      QString::fromUtf8(CHOROS_SHARED_DIR) + QStringLiteral("/data/characters/KayKit_Knight.glb");
  if (!std::filesystem::exists(knight.toStdString())) GTEST_SKIP() << "KayKit_Knight.glb absent";
  ASSERT_TRUE(window_->OpenInitial(QString()));  // the built-in sample take
  ASSERT_TRUE(test::WaitForDance(*window_));     // no recompute replaces the displayed clip later
  ASSERT_TRUE(LoadThroughMenu(*window_, knight));
  ASSERT_TRUE(test::WaitUntil(
      [&] { return window_->document()->character_dance().clip != nullptr; }, 60000))
      << window_->document()->character_dance().note.toStdString();
  const CharacterDance& dance = window_->document()->character_dance();
  EXPECT_EQ(dance.retargeted_from, window_->document()->displayed_clip());
  EXPECT_EQ(dance.clip->frame_count(), window_->document()->displayed_clip()->frame_count());
  EXPECT_TRUE(window_->characters()->export_action()->isEnabled());
  Viewport* viewport = window_->viewport();
  if (viewport != nullptr && viewport->gl_ready()) {
    EXPECT_TRUE(viewport->CharacterHudLine().contains(QStringLiteral("dancing")))
        << viewport->CharacterHudLine().toStdString();
    const std::shared_ptr<const LoadedCharacter> loaded = window_->document()->character();
    const auto box_at = [&](int frame) {
      window_->document()->SetCurrentFrame(frame);
      Result<std::vector<JointLocalTransform>> pose =
          CharacterLocalPose(loaded->character, *dance.clip, frame);
      EXPECT_TRUE(pose.ok());
      const std::vector<Eigen::Matrix4d> world = CharacterWorldMatrices(loaded->character, *pose);
      return CpuSkinBox(*viewport, *loaded, &world);
    };
    const QRectF first = box_at(10);
    const QImage a = Frame(*viewport);
    const QRectF moved = box_at(40);  // same camera
    const QRect around = first.united(moved).toAlignedRect().adjusted(-40, -40, 40, 40);
    EXPECT_FALSE(ChangedBox(a, Frame(*viewport), around).isEmpty())
        << "the character does not move";
    EXPECT_NE(first, moved);
    // Framed (the pair in view), then drawn where the CPU skinning of frame 40 says.
    viewport->FrameDancer();
    const QRectF later = box_at(40);
    const QImage b = Frame(*viewport);
    ASSERT_TRUE(QRectF(viewport->rect()).contains(later))
        << "the character is out of the framed view";
    // Frame 40 drawn without the character: the difference is the character (and its shadow).
    window_->characters()->unload_action()->trigger();
    const QImage none = Frame(*viewport);
    int changed = 0;
    const QRect drawn = ChangedBox(b, none, later.toAlignedRect().adjusted(-40, -40, 40, 40),
                                   &changed, static_cast<int>(later.top() + 0.6 * later.height()));
    ASSERT_GT(changed, 300);
    EXPECT_NEAR(drawn.top(), later.top(), 4);
    EXPECT_NEAR(drawn.left(), later.left(), 6);
    EXPECT_NEAR(drawn.right(), later.right(), 6);
    window_->document()->SetCharacter(loaded);
    ASSERT_TRUE(test::WaitUntil(
        [&] { return window_->document()->character_dance().clip != nullptr; }, 60000));
  }
  const QString out = test::WriteTempFile(QStringLiteral("knight_dance.glb"), QByteArray());
  window_->characters()->SetSaveDialog([out](const QString&) { return out; });
  QSignalSpy exported(window_->characters(), &CharacterController::exportFinished);
  window_->characters()->export_action()->trigger();
  ASSERT_TRUE(test::WaitUntil([&] { return !exported.isEmpty(); }, 60000));
  ASSERT_TRUE(exported.front().front().toBool());
  Result<Character> written = LoadCharacter(out.toStdString());
  ASSERT_TRUE(written.ok()) << written.error().Format();
  EXPECT_NE(std::find(written->clip_names.begin(), written->clip_names.end(), "dance"),
            written->clip_names.end());
  EXPECT_EQ(written->joint_count(), window_->document()->character()->character.joint_count());

  // The same action with a .fbx name writes binary FBX, which reads back with the same joints.
  const QString fbx = test::WriteTempFile(QStringLiteral("knight_dance.fbx"), QByteArray());
  window_->characters()->SetSaveDialog([fbx](const QString& filter) {
    EXPECT_TRUE(filter.contains(QStringLiteral("*.fbx"))) << filter.toStdString();
    return fbx;
  });
  exported.clear();
  window_->characters()->export_action()->trigger();
  ASSERT_TRUE(test::WaitUntil([&] { return !exported.isEmpty(); }, 60000));
  ASSERT_TRUE(exported.front().front().toBool());
  QFile fbx_file(fbx);
  ASSERT_TRUE(fbx_file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(fbx_file.read(18) == QByteArrayLiteral("Kaydara FBX Binary"));
  fbx_file.close();
  Result<Clip> written_fbx = LoadClip(fbx.toStdString());
  ASSERT_TRUE(written_fbx.ok()) << written_fbx.error().Format();
  EXPECT_EQ(written_fbx->frame_count(), window_->document()->character_dance().clip->frame_count());
}

}  // namespace
}  // namespace choros::ui
