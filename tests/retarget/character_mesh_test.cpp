// The skinned geometry of characters, for drawing them. Test characters from
// ../shared/data/characters: CesiumMan by Cesium, CC BY 4.0; KayKit Knight by Kay Lousberg, CC0.
#include "core/retarget/character_mesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/file_util.h"
#include "tests/support/shared_data.h"
#include "tests/support/tiny_bvh.h"

namespace choros {
namespace {

#define SKIP_WITHOUT(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent"

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("choros_character_mesh_" + name)).string();
}

// Height of the character's rest-pose skin (y extent over every vertex).
float RestHeight(const Character& character, const CharacterMeshData& mesh) {
  const std::vector<Eigen::Matrix4f> skinning =
      SkinningMatrices(character, CharacterRestMatrices(character));
  float lo = std::numeric_limits<float>::max();
  float hi = -lo;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  for (const CharacterPrimitive& primitive : mesh.primitives) {
    SkinPrimitive(primitive, skinning, positions, normals);
    for (const Eigen::Vector3f& p : positions) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }
  return hi - lo;
}

// For each character: the rest pose skinned by SkinPrimitive puts every skinned vertex where the
// mesh node puts it unskinned (both characters are bound in their rest pose), weights sum to 1,
// every joint and triangle index is in range, normals are unit length.
void CheckRestSkin(const std::string& path, int expected_primitives, int expected_rigid,
                   float min_height, float max_height) {
  Result<Character> character = LoadCharacter(path);
  ASSERT_TRUE(character.ok()) << character.error().Format();
  Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
  ASSERT_TRUE(mesh.ok()) << mesh.error().Format();
  EXPECT_EQ(static_cast<int>(mesh->primitives.size()), expected_primitives);
  const int rigid =
      static_cast<int>(std::count_if(mesh->primitives.begin(), mesh->primitives.end(),
                                     [](const CharacterPrimitive& p) { return p.rigid; }));
  EXPECT_EQ(rigid, expected_rigid);
  const float height = RestHeight(*character, *mesh);
  EXPECT_GT(height, min_height);
  EXPECT_LT(height, max_height);
  const std::vector<Eigen::Matrix4f> skinning =
      SkinningMatrices(*character, CharacterRestMatrices(*character));
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  double worst = 0.0;
  for (const CharacterPrimitive& primitive : mesh->primitives) {
    const size_t vertices = primitive.positions.size();
    ASSERT_EQ(primitive.normals.size(), vertices) << primitive.name;
    ASSERT_EQ(primitive.joints.size(), vertices) << primitive.name;
    ASSERT_EQ(primitive.weights.size(), vertices) << primitive.name;
    ASSERT_EQ(primitive.indices.size() % 3, 0u) << primitive.name;
    for (std::uint32_t i : primitive.indices) ASSERT_LT(i, vertices) << primitive.name;
    for (size_t v = 0; v < vertices; ++v) {
      ASSERT_NEAR(primitive.weights[v].sum(), 1.0f, 1e-6f) << primitive.name << " vertex " << v;
      ASSERT_GE(primitive.weights[v].minCoeff(), 0.0f);
      for (int j : primitive.joints[v]) {
        ASSERT_GE(j, 0);
        ASSERT_LT(j, character->joint_count());
      }
      ASSERT_NEAR(primitive.normals[v].norm(), 1.0f, 1e-4f);
    }
    ASSERT_GE(primitive.texture, 0) << primitive.name << ": both characters are textured";
    EXPECT_EQ(primitive.texcoords.size(), vertices);
    if (primitive.rigid) continue;  // placed from the rest pose by construction; see the next test
    SkinPrimitive(primitive, skinning, positions, normals);
    for (size_t v = 0; v < vertices; ++v) {
      const Eigen::Vector3d bind =
          (primitive.node_world * primitive.positions[v].cast<double>().homogeneous()).head<3>();
      worst = std::max(worst, (positions[v].cast<double>() - bind).norm());
    }
  }
  EXPECT_LT(worst, 1e-5 * height) << path;
  ASSERT_EQ(mesh->images.size(), 1u);
  EXPECT_FALSE(mesh->images[0].bytes.empty());
}

TEST(CharacterMesh, CesiumManRestSkinIsTheBindPose) {
  const std::string path = testing::SharedDataPath("characters/CesiumMan.glb");
  SKIP_WITHOUT(path);
  CheckRestSkin(path, 1, 0, 1.3f, 2.0f);
}

TEST(CharacterMesh, KnightRestSkinIsTheBindPose) {
  const std::string path = testing::SharedDataPath("characters/KayKit_Knight.glb");
  SKIP_WITHOUT(path);
  // Six skinned body parts; swords, shields, helmet and cape hang from bones.
  CheckRestSkin(path, 15, 9, 1.0f, 3.5f);
}

// A rigid part follows its bone: turning the bone turns the part's vertices about the joint.
TEST(CharacterMesh, RigidPartsFollowTheirJoint) {
  const std::string path = testing::SharedDataPath("characters/KayKit_Knight.glb");
  SKIP_WITHOUT(path);
  Result<Character> character = LoadCharacter(path);
  ASSERT_TRUE(character.ok()) << character.error().Format();
  Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
  ASSERT_TRUE(mesh.ok()) << mesh.error().Format();
  const auto helmet =
      std::find_if(mesh->primitives.begin(), mesh->primitives.end(),
                   [](const CharacterPrimitive& p) { return p.name == "Knight_Helmet"; });
  ASSERT_NE(helmet, mesh->primitives.end());
  ASSERT_TRUE(helmet->rigid);
  const int joint = helmet->joints[0][0];
  std::vector<Eigen::Matrix4d> world = CharacterRestMatrices(*character);
  std::vector<Eigen::Vector3f> rest_positions;
  std::vector<Eigen::Vector3f> normals;
  SkinPrimitive(*helmet, SkinningMatrices(*character, world), rest_positions, normals);
  ASSERT_FALSE(helmet->positions.empty());
  // Turn the helmet's joint (only that one: children are not needed here) 90 degrees about Y.
  Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
  turn.block<3, 3>(0, 0) = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix4d rest = world[static_cast<size_t>(joint)];
  world[static_cast<size_t>(joint)] = rest * turn;
  std::vector<Eigen::Vector3f> turned;
  SkinPrimitive(*helmet, SkinningMatrices(*character, world), turned, normals);
  const Eigen::Matrix4d expected_motion = rest * turn * rest.inverse();
  double worst = 0.0;
  for (size_t v = 0; v < turned.size(); ++v) {
    const Eigen::Vector3d expected =
        (expected_motion * rest_positions[v].cast<double>().homogeneous()).head<3>();
    worst = std::max(worst, (turned[v].cast<double>() - expected).norm());
  }
  EXPECT_LT(worst, 1e-5);
}

// Skinning is linear in the matrices: a vertex weighted half and half between two joints moves
// half way between where each joint alone would put it.
TEST(CharacterMesh, LinearBlendOfTwoJoints) {
  Character character;
  character.joints.resize(2);
  character.joints[0].name = "a";
  character.joints[1].name = "b";
  character.joints[1].parent = 0;
  CharacterPrimitive primitive;
  primitive.positions = {Eigen::Vector3f(1, 0, 0)};
  primitive.normals = {Eigen::Vector3f(0, 1, 0)};
  primitive.joints = {{0, 1, 0, 0}};
  primitive.weights = {Eigen::Vector4f(0.5f, 0.5f, 0, 0)};
  std::vector<Eigen::Matrix4d> world(2, Eigen::Matrix4d::Identity());
  world[1].block<3, 1>(0, 3) = Eigen::Vector3d(0, 2, 0);
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  SkinPrimitive(primitive, SkinningMatrices(character, world), positions, normals);
  EXPECT_TRUE(positions[0].isApprox(Eigen::Vector3f(1, 1, 0)));
  EXPECT_TRUE(normals[0].isApprox(Eigen::Vector3f(0, 1, 0)));
}

TEST(CharacterMesh, BadInputNamesTheFile) {
  // A skeleton without a mesh (BVH).
  {
    const std::string path = TempPath("skeleton.bvh");
    testing::TinyBvh bvh;
    bvh.root_channels = "Xposition Yposition Zposition";
    bvh.chain.clear();
    bvh.end_site = {0, 1, 0};
    bvh.frame_time = "0.033333";
    bvh.frames = {"0 0 0"};
    testing::WriteTinyBvh(path, bvh);
    Result<Character> character = LoadCharacter(path);
    ASSERT_TRUE(character.ok()) << character.error().Format();
    Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
    ASSERT_FALSE(mesh.ok());
    EXPECT_NE(mesh.error().Format().find(path), std::string::npos) << mesh.error().Format();
    EXPECT_NE(mesh.error().Format().find("not supported"), std::string::npos);
    std::filesystem::remove(path);
  }
  const std::string knight = testing::SharedDataPath("characters/KayKit_Knight.glb");
  if (!std::filesystem::exists(knight)) GTEST_SKIP() << knight << " absent";
  Result<std::string> bytes = ReadFileBytes(knight);
  ASSERT_TRUE(bytes.ok());
  // A GLB whose first accessor claims more elements than its buffer view holds (same JSON length,
  // so the GLB chunk stays valid): the character (joints and skin) still loads, the mesh does not.
  {
    std::string broken = *bytes;
    const size_t accessors = broken.find("\"accessors\":");
    ASSERT_NE(accessors, std::string::npos);
    const size_t at = broken.find("\"count\":", accessors);
    ASSERT_NE(at, std::string::npos);
    const size_t digits = at + 8;
    size_t end = digits;
    while (end < broken.size() && std::isdigit(static_cast<unsigned char>(broken[end]))) ++end;
    ASSERT_GT(end, digits + 1);
    broken.replace(digits, end - digits, std::string(end - digits, '9'));
    const std::string path = TempPath("broken_accessor.glb");
    ASSERT_TRUE(WriteFileAtomically(path, broken));
    Result<Character> character = LoadCharacter(path);
    ASSERT_TRUE(character.ok()) << character.error().Format();
    Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
    ASSERT_FALSE(mesh.ok());
    EXPECT_NE(mesh.error().Format().find(path), std::string::npos) << mesh.error().Format();
    EXPECT_NE(mesh.error().Format().find("accessor 0"), std::string::npos) << mesh.error().Format();
    EXPECT_NE(mesh.error().Format().find("past the end"), std::string::npos)
        << mesh.error().Format();
    std::filesystem::remove(path);
  }
  // A skeleton (animated nodes) whose only mesh is neither skinned nor below a joint.
  {
    const std::string path = TempPath("no_skin.gltf");
    {
      std::ofstream out(path);
      out << R"({"asset": {"version": "2.0"},
"buffers": [{"byteLength": 52, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAA=="}],
"bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 4},
                {"buffer": 0, "byteOffset": 40, "byteLength": 12}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
              {"bufferView": 1, "componentType": 5126, "count": 1, "type": "SCALAR", "min": [0], "max": [0]},
              {"bufferView": 2, "componentType": 5126, "count": 1, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"nodes": [{"name": "hips", "children": [1]}, {"name": "spine", "translation": [0, 1, 0]}, {"name": "prop", "mesh": 0}],
"scenes": [{"nodes": [0, 2]}],
"animations": [{"samplers": [{"input": 1, "output": 2}],
                "channels": [{"sampler": 0, "target": {"node": 1, "path": "translation"}},
                             {"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]})";
    }
    Result<Character> character = LoadCharacter(path);
    ASSERT_TRUE(character.ok()) << character.error().Format();
    Result<CharacterMeshData> mesh = LoadCharacterMesh(*character);
    ASSERT_FALSE(mesh.ok());
    EXPECT_NE(mesh.error().Format().find(path), std::string::npos) << mesh.error().Format();
    EXPECT_NE(mesh.error().Format().find("no skinned mesh"), std::string::npos)
        << mesh.error().Format();
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace choros
