// Binary FBX export: the record layer parsed back by a strict independent reader
// (fbx_test_reader.h), invalid scenes refused with their reason, and a clip's forward kinematics
// rebuilt from the written Models and curves equal to ours at every frame.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "chain_clip.h"
#include "core/base/file_util.h"
#include "core/io/clip_io.h"
#include "core/io/fbx_records.h"
#include "core/io/fbx_writer.h"
#include "core/motion/kinematics.h"
#include "fbx_test_reader.h"

namespace choros {
namespace {

constexpr std::int64_t kKTime = 46186158000;

testing::FbxFile Parse(const Result<std::string>& bytes) {
  EXPECT_TRUE(bytes.ok()) << (bytes.ok() ? "" : bytes.error().Format());
  if (!bytes.ok()) return {};
  testing::FbxFile file = testing::ParseFbx(*bytes);
  EXPECT_EQ(file.error, "");
  return file;
}

// A two-bone scene with one frame, valid as it is; the tests break one rule at a time.
FbxScene SmallScene() {
  FbxScene scene;
  scene.bones.push_back({"hips", -1, {}});
  FbxBone spine{"spine", 0, {}};
  spine.rest.translation = Eigen::Vector3d(0.0, 1.0, 0.0);
  scene.bones.push_back(spine);
  scene.frames.assign(1, std::vector<FbxTransform>(2));
  scene.frames[0][1].translation = spine.rest.translation;
  return scene;
}

FbxMesh Triangle() {
  FbxMesh mesh;
  mesh.name = "tri";
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}};
  mesh.normals.assign(3, Eigen::Vector3f::UnitZ());
  mesh.texcoords = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 0.25f}};
  mesh.indices = {0, 1, 2};
  mesh.joints = {{0, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}};
  mesh.weights = {{1.0f, 0.0f, 0.0f, 0.0f}, {0.5f, 0.5f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}};
  mesh.texture_file = "skin.png";
  mesh.texture_bytes = std::string("\x89PNG\r\n\x1a\n\0fake", 13);
  return mesh;
}

const std::vector<testing::FbxNode>& objects_of(const testing::FbxFile& file) {
  static const std::vector<testing::FbxNode> none;
  const testing::FbxNode* objects = file.Find("Objects");
  return objects != nullptr ? objects->children : none;
}

TEST(FbxRecords, EveryPropertyTypeParsesBack) {
  FbxRecord record("Values");
  record.Bool(true).Int16(-7).Int32(-70000).Int64(-(std::int64_t{1} << 40)).Float(1.5f);
  record.Double(-2.25).String(FbxObjectName("bone", "Model")).Raw(std::string("\0\1\2", 3));
  record.Int32Array(std::vector<std::int32_t>{1, -2, 3});
  record.Int64Array(std::vector<std::int64_t>{kKTime});
  record.FloatArray(std::vector<float>{0.5f});
  record.DoubleArray(std::vector<double>{1e300, -0.0});
  record.Add("Child").Add("Empty");  // a record without properties closes its (empty) list
  FbxRecord closing("Closing");
  closing.Add("Leaf").Int32(1);
  const testing::FbxFile file = Parse(EncodeFbxDocument({record, closing}));
  ASSERT_EQ(file.error, "");
  EXPECT_EQ(file.version, 7400u);
  ASSERT_EQ(file.records.size(), 4u);  // FileId and CreationTime follow the first record
  EXPECT_EQ(file.records[1].name, "FileId");
  EXPECT_EQ(file.records[2].name, "CreationTime");
  const testing::FbxNode& values = file.records[0];
  ASSERT_EQ(values.props.size(), 12u);
  EXPECT_EQ(values.props[0].integer, 1);
  EXPECT_EQ(values.props[1].integer, -7);
  EXPECT_EQ(values.props[2].integer, -70000);
  EXPECT_EQ(values.props[3].integer, -(std::int64_t{1} << 40));
  EXPECT_EQ(values.props[4].number, 1.5);
  EXPECT_EQ(values.props[5].number, -2.25);
  EXPECT_EQ(values.props[6].text, std::string("bone\0\1Model", 11));
  EXPECT_EQ(values.props[7].text, std::string("\0\1\2", 3));
  EXPECT_EQ(values.props[8].integers, (std::vector<std::int64_t>{1, -2, 3}));
  EXPECT_EQ(values.props[9].integers, (std::vector<std::int64_t>{kKTime}));
  EXPECT_EQ(values.props[10].numbers, (std::vector<double>{0.5}));
  EXPECT_EQ(values.props[11].numbers, (std::vector<double>{1e300, -0.0}));
  ASSERT_EQ(values.children.size(), 1u);
  EXPECT_EQ(values.children[0].children.size(), 1u);
  EXPECT_EQ(values.children[0].children[0].name, "Empty");
}

TEST(FbxRecords, RefusesANameLongerThan255Bytes) {
  FbxRecord record("Top");
  record.Add(std::string(256, 'n'));
  Result<std::string> bytes = EncodeFbxDocument({record});
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error().message, "an FBX record name is longer than 255 bytes");
}

TEST(FbxWriter, RefusesInvalidScenes) {
  const auto expect_refused = [](const FbxScene& scene, const std::string& message) {
    Result<std::string> bytes = EncodeFbx(scene);
    ASSERT_FALSE(bytes.ok()) << message;
    EXPECT_EQ(bytes.error().message, message);
  };
  EXPECT_TRUE(EncodeFbx(SmallScene()).ok());
  FbxScene s = SmallScene();
  s.bones.clear();
  expect_refused(s, "an FBX scene needs at least one bone");
  s = SmallScene();
  s.bones[1].name = "hips";
  expect_refused(s, "two bones are named 'hips'; FBX bones need unique names");
  s = SmallScene();
  s.bones[1].name = std::string("a\0b", 3);
  expect_refused(s, "bone 1 needs a name without NUL bytes");
  s = SmallScene();
  s.bones[0].parent = 1;
  expect_refused(s, "bone 'hips' has a parent that does not precede it");
  s = SmallScene();
  s.frame_rate_hz = 0.0;
  expect_refused(s, "the FBX frame rate must be finite and above 0");
  s = SmallScene();
  s.metres_per_unit = std::nan("");
  expect_refused(s, "the FBX unit (metres per unit) must be finite and above 0");
  s = SmallScene();
  s.frames.clear();
  expect_refused(s, "an FBX animation needs at least one frame");
  s = SmallScene();
  s.frames[0].pop_back();
  expect_refused(s, "FBX frame 0 has 1 transforms for 2 bones");
  s = SmallScene();
  s.frames[0][1].translation.x() = std::nan("");
  expect_refused(s, "bone 'spine' has a value that is not finite at frame 0");
  s = SmallScene();
  s.bind_world.assign(1, Eigen::Matrix4d::Identity());
  expect_refused(s, "the FBX bind pose has 1 matrices for 2 bones");
  s = SmallScene();
  s.meshes.push_back(Triangle());
  EXPECT_TRUE(EncodeFbx(s).ok());
  s.meshes[0].indices.push_back(0);
  expect_refused(s, "mesh 'tri' needs vertices and whole triangles");
  s.meshes[0] = Triangle();
  s.meshes[0].indices[2] = 3;
  expect_refused(s, "mesh 'tri' has a triangle index beyond its vertices");
  s.meshes[0] = Triangle();
  s.meshes[0].joints[2][0] = 2;
  expect_refused(s, "mesh 'tri' weighs a vertex to a bone that does not exist");
  s.meshes[0] = Triangle();
  s.meshes[0].normals.pop_back();
  expect_refused(s, "mesh 'tri' has per-vertex arrays of different lengths");
}

// A clip with large rotations (a full turn and more about every axis over the clip) and a moving
// root: the written curves rebuild our forward kinematics at every frame.
Clip SpinningClip() {
  Clip clip = testing::MakeChainClip(4, 90, 30.0);
  for (Eigen::Index f = 0; f < clip.values.rows(); ++f) {
    const double t = static_cast<double>(f) / static_cast<double>(clip.values.rows());
    for (Eigen::Index c = 3; c < clip.values.cols(); ++c) {
      clip.values(f, c) += 800.0 * t * (c % 2 == 0 ? 1.0 : -0.5);
    }
  }
  clip.name = "spin";
  return clip;
}

TEST(FbxWriter, ClipCurvesRebuildOurForwardKinematics) {
  const Clip clip = SpinningClip();
  Result<FbxScene> scene = FbxSceneFromClip(clip, 0.01);
  ASSERT_TRUE(scene.ok()) << scene.error().Format();
  const testing::FbxFile file = Parse(EncodeFbx(*scene));
  ASSERT_EQ(file.error, "");
  // Settings: centimetres, custom frame rate, Y up.
  const testing::FbxNode* settings = file.Find("GlobalSettings");
  ASSERT_NE(settings, nullptr);
  EXPECT_DOUBLE_EQ(settings->Property("UnitScaleFactor").at(0).number, 1.0);
  EXPECT_EQ(settings->Property("TimeMode").at(0).integer, 14);
  EXPECT_DOUBLE_EQ(settings->Property("CustomFrameRate").at(0).number, 30.0);
  EXPECT_EQ(settings->Property("UpAxis").at(0).integer, 1);
  EXPECT_EQ(settings->Property("TimeSpanStop").at(0).integer, 89 * kKTime / 30);
  // One LimbNode per joint (the End Site included) below one Null.
  int limbs = 0, nulls = 0;
  for (const testing::FbxNode& o : objects_of(file)) {
    if (o.name != "Model") continue;
    limbs += o.props[2].text == "LimbNode";
    nulls += o.props[2].text == "Null";
  }
  EXPECT_EQ(limbs, clip.skeleton.joint_count());
  EXPECT_EQ(nulls, 1);
  double worst = 0.0, largest_step = 0.0;
  for (int f = 0; f < clip.frame_count(); ++f) {
    const Eigen::Matrix3Xd ours = WorldPositionsAt(clip, f);
    const std::map<std::string, Eigen::Matrix4d> theirs = testing::FbxWorldAt(file, f);
    for (int j = 0; j < clip.skeleton.joint_count(); ++j) {
      const std::string& name = clip.skeleton.joints[static_cast<size_t>(j)].name;
      ASSERT_TRUE(theirs.count(name)) << name;
      worst = std::max(worst, (theirs.at(name).topRightCorner<3, 1>() - ours.col(j)).norm());
    }
  }
  // Euler keys stay continuous: no curve jumps by more than the motion does between frames.
  for (const testing::FbxNode& o : objects_of(file)) {
    if (o.name != "AnimationCurve") continue;
    const std::vector<double>& keys = o.Get("KeyValueFloat").Prop(0).numbers;
    EXPECT_EQ(keys.size(), 90u);
    const std::vector<std::int64_t>& times = o.Get("KeyTime").Prop(0).integers;
    ASSERT_EQ(times.size(), 90u);
    EXPECT_EQ(times[30], kKTime);  // one second
    for (size_t k = 1; k < keys.size(); ++k)
      largest_step = std::max(largest_step, std::abs(keys[k] - keys[k - 1]));
  }
  EXPECT_LT(worst, 1e-4 * 35.0) << "35 units tall, float keys";
  EXPECT_LT(largest_step, 60.0);
}

TEST(FbxWriter, SkinRecordsHoldTheWeightsAndBindMatrices) {
  FbxScene scene = SmallScene();
  scene.meshes.push_back(Triangle());
  const testing::FbxFile file = Parse(EncodeFbx(scene));
  ASSERT_EQ(file.error, "");
  const testing::FbxNode* objects = file.Find("Objects");
  ASSERT_NE(objects, nullptr);
  std::map<std::string, const testing::FbxNode*> clusters;
  const testing::FbxNode* geometry = nullptr;
  const testing::FbxNode* video = nullptr;
  const testing::FbxNode* pose = nullptr;
  for (const testing::FbxNode& o : objects->children) {
    if (o.name == "Deformer" && o.props[2].text == "Cluster") clusters[o.props[1].text] = &o;
    if (o.name == "Geometry") geometry = &o;
    if (o.name == "Video") video = &o;
    if (o.name == "Pose") pose = &o;
  }
  ASSERT_NE(geometry, nullptr);
  EXPECT_EQ(geometry->Get("PolygonVertexIndex").Prop(0).integers,
            (std::vector<std::int64_t>{0, 1, ~std::int64_t{2}}));
  const std::vector<double>& uv = geometry->Get("LayerElementUV").Get("UV").Prop(0).numbers;
  EXPECT_EQ(uv, (std::vector<double>{0.0, 1.0, 1.0, 1.0, 0.0, 0.75}));
  ASSERT_NE(video, nullptr);
  EXPECT_EQ(video->Get("Content").Prop(0).text, Triangle().texture_bytes);
  ASSERT_NE(pose, nullptr);
  EXPECT_EQ(pose->All("PoseNode").size(), 3u);  // two bones and the mesh
  ASSERT_EQ(clusters.size(), 2u);
  const testing::FbxNode* hips = clusters.at(FbxObjectName("tri_hips", "SubDeformer"));
  const testing::FbxNode* spine = clusters.at(FbxObjectName("tri_spine", "SubDeformer"));
  EXPECT_EQ(hips->Get("Indexes").Prop(0).integers, (std::vector<std::int64_t>{0, 1}));
  EXPECT_EQ(hips->Get("Weights").Prop(0).numbers, (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(spine->Get("Indexes").Prop(0).integers, (std::vector<std::int64_t>{1, 2}));
  // The spine's bind matrix is its rest: one unit up; Transform is its inverse.
  const std::vector<double>& link = spine->Get("TransformLink").Prop(0).numbers;
  const std::vector<double>& transform = spine->Get("Transform").Prop(0).numbers;
  ASSERT_EQ(link.size(), 16u);
  EXPECT_EQ(link[13], 1.0);  // column-major: translation y
  EXPECT_EQ(transform[13], -1.0);
}

TEST(FbxWriter, SaveClipWritesFbxAtomicallyAndNamesTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "choros_test_fbx_writer";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "spin.fbx").string();
  ASSERT_TRUE(CheckSavable(path).ok());
  const Clip clip = SpinningClip();
  ASSERT_TRUE(SaveClip(path, clip).ok());
  Result<std::string> bytes = ReadFileBytes(path);
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(testing::ParseFbx(*bytes).error, "");
  // Nothing but the file is left in the folder (the temporary file was renamed).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
  const std::string missing = (dir / "no" / "spin.fbx").string();
  Status s = SaveClip(missing, clip);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().file, missing);
  // A cancelled write leaves the file as it was and reports the cancel.
  const std::atomic<bool> cancel{true};
  s = SaveClip(path, testing::MakeChainClip(2, 10, 30.0), SaveOptions{{}, true, 6, {&cancel, {}}});
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(IsCancelledError(s.error()));
  EXPECT_EQ(ReadFileBytes(path).value(), *bytes);
  // A scene the writer refuses names the output file and the reason.
  FbxScene bad = SmallScene();
  bad.frame_rate_hz = -1.0;
  s = WriteFbxFile(path, bad);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().Format(),
            path + ": cannot write FBX: the FBX frame rate must be finite and above 0");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace choros
