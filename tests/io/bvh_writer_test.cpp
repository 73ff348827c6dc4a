#include "core/io/bvh_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/base/file_util.h"
#include "core/io/bvh_reader.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"

namespace choros {
namespace {

Joint MakeJoint(std::string name, int parent, Eigen::Vector3d offset, std::vector<Channel> channels,
                bool end_site = false) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.channels = std::move(channels);
  j.end_site = end_site;
  return j;
}

using C = Channel;
const std::vector<Channel> kZxy = {C::kZrotation, C::kXrotation, C::kYrotation};
const std::vector<Channel> kPosZxy = {C::kXposition, C::kYposition, C::kZposition,
                                      C::kZrotation, C::kXrotation, C::kYrotation};

// Root (6, ZXY) -> Spine (3, YXZ) -> End Site, 3 frames.
Clip ProfileClipFixture() {
  Clip clip;
  clip.skeleton.joints = {
      MakeJoint("mixamorig:Hips", -1, {0, 0, 0}, kPosZxy),
      MakeJoint("Spine Upper.1", 0, {0, 10, 0}, {C::kYrotation, C::kXrotation, C::kZrotation}),
      MakeJoint("Spine Upper.1_end", 1, {0, 5, 0}, {}, true)};
  clip.skeleton.AssignChannelColumns();
  clip.values.resize(3, 9);
  clip.values << 0, 90, 0, 0, 0, 0, 10, 0, 0,  //
      1, 90, 0.5, 5, -0, 0, 20, 1e-20, 0,      //
      2, 91, 1e20, 10, 3, 0, 30, 0, -7.25;
  clip.frame_rate_hz = 30.0;
  return clip;
}

Clip Reparse(const std::string& text) {
  Result<BvhReadResult> r = ParseBvh(text, "written.bvh");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().Format()) << "\n" << text;
  return r.ok() ? std::move(r->clip) : Clip{};
}

double MaxWorldDifference(const Clip& a, const Clip& b) {
  return (WorldPositions(a) - WorldPositions(b)).cwiseAbs().maxCoeff();
}

TEST(BvhWriter, WritesTheProfileExactly) {
  Clip clip = ProfileClipFixture();
  clip.values(2, 2) = 0.0;  // keep the text short
  const Result<std::string> text = FormatBvh(clip);
  ASSERT_TRUE(text.ok()) << text.error().Format();
  EXPECT_EQ(
      *text,
      "HIERARCHY\n"
      "ROOT mixamorig:Hips\n"
      "{\n"
      "\tOFFSET 0.000000 0.000000 0.000000\n"
      "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "\tJOINT Spine Upper.1\n"
      "\t{\n"
      "\t\tOFFSET 0.000000 10.000000 0.000000\n"
      "\t\tCHANNELS 3 Yrotation Xrotation Zrotation\n"
      "\t\tEnd Site\n"
      "\t\t{\n"
      "\t\t\tOFFSET 0.000000 5.000000 0.000000\n"
      "\t\t}\n"
      "\t}\n"
      "}\n"
      "MOTION\n"
      "Frames: 3\n"
      "Frame Time: 0.03333333333\n"
      "0.000000 90.000000 0.000000 0.000000 0.000000 0.000000 10.000000 0.000000 0.000000\n"
      "1.000000 90.000000 0.500000 5.000000 0.000000 0.000000 20.000000 0.000000 0.000000\n"
      "2.000000 91.000000 0.000000 10.000000 3.000000 0.000000 30.000000 0.000000 -7.250000\n");
}

TEST(BvhWriter, NeverWritesScientificNotation) {
  const Result<std::string> text = FormatBvh(ProfileClipFixture());
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text->find_first_of("eE", text->find('\n', text->find("Frame Time:"))),
            std::string::npos);
  EXPECT_NE(text->find(" 100000000000000000000.000000 "), std::string::npos);
  EXPECT_EQ(Reparse(*text).values(2, 2), 1e20);
}

TEST(BvhWriter, FrameTimeKeepsAtLeastSevenDecimals) {
  Clip clip = ProfileClipFixture();
  for (const auto& [fps, expected] : std::vector<std::pair<double, std::string>>{
           {30.0, "Frame Time: 0.03333333333\n"},
           {1.0 / 0.0333333, "Frame Time: 0.0333333\n"},
           {120.0, "Frame Time: 0.008333333333\n"},
           {1.0 / 0.008333, "Frame Time: 0.0083330\n"},
           {0.5, "Frame Time: 2.0000000\n"},
           {24000.0 / 1001.0, "Frame Time: 0.04170833333\n"}}) {
    clip.frame_rate_hz = fps;
    const Result<std::string> text = FormatBvh(clip);
    ASSERT_TRUE(text.ok());
    EXPECT_NE(text->find(expected), std::string::npos) << fps;
    EXPECT_NEAR(Reparse(*text).frame_rate_hz, fps, 1e-7 * fps);
  }
}

TEST(BvhWriter, ShortestDecimalsRoundTripBitExact) {
  Clip clip = ProfileClipFixture();
  clip.values(1, 4) = 0.1 + 0.2;
  clip.values(2, 7) = -1.0 / 3.0;
  BvhWriteOptions options;
  options.decimals = -1;
  const Result<std::string> text = FormatBvh(clip, options);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(Reparse(*text).values, clip.values);
}

TEST(BvhWriter, ScaleMultipliesOffsetsAndPositionsOnly) {
  BvhWriteOptions options;
  options.scale = 0.01;
  const Result<std::string> text = FormatBvh(ProfileClipFixture(), options);
  ASSERT_TRUE(text.ok());
  const Clip clip = Reparse(*text);
  EXPECT_DOUBLE_EQ(clip.skeleton.joints[1].offset.y(), 0.1);
  EXPECT_DOUBLE_EQ(clip.values(2, 0), 0.02);
  EXPECT_DOUBLE_EQ(clip.values(2, 3), 10.0);  // rotations untouched
  options.scale = -1;
  EXPECT_EQ(FormatBvh(ProfileClipFixture(), options).error().message,
            "scale must be a positive number");
}

TEST(BvhWriter, FoldsConstantJointPositionsIntoOffsetsAndKeepsAnimatedOnes) {
  Clip clip;
  clip.skeleton.joints = {
      MakeJoint("root", -1, {0, 0, 0}, kPosZxy), MakeJoint("still", 0, {0, 10, 0}, kPosZxy),
      MakeJoint("stretchy", 1, {0, 10, 0}, kPosZxy), MakeJoint("tip", 2, {0, 3, 0}, {}, true)};
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Zero(4, 18);
  for (int f = 0; f < 4; ++f) {
    clip.values.row(f).segment<6>(0) << f, 90, 0, 10.0 * f, 0, 0;
    clip.values.row(f).segment<6>(6) << 1, 12, 0, 0, 5.0 * f, 0;       // constant position
    clip.values.row(f).segment<6>(12) << 0, 10 + f, 0, 0, 0, 3.0 * f;  // animated position
  }
  const Result<ProfileClip> profile = ToBvhWriterProfile(clip);
  ASSERT_TRUE(profile.ok()) << profile.error().Format();
  const Skeleton& s = profile->clip.skeleton;
  EXPECT_EQ(s.joints[1].channels, kZxy);
  EXPECT_EQ(s.joints[1].offset, Eigen::Vector3d(1, 12, 0));
  EXPECT_EQ(s.joints[2].channels, kPosZxy);
  ASSERT_EQ(profile->notes.size(), 1u);
  EXPECT_EQ(profile->notes[0],
            "joint 'stretchy' keeps its animated position channels (6 channels)");
  EXPECT_LT(MaxWorldDifference(clip, profile->clip), 1e-12);
}

TEST(BvhWriter, GivesEveryJointThreeRotationsAndTheRootPositions) {
  // Dummy root without channels, a joint with one rotation, a joint with two, a 9-channel joint
  // with uniform constant scale.
  Clip clip;
  clip.skeleton.joints = {
      MakeJoint("world", -1, {1, 2, 3}, {}),
      MakeJoint("hinge", 0, {0, 10, 0}, {C::kXrotation}),
      MakeJoint("pair", 1, {0, 10, 0}, {C::kYrotation, C::kZrotation}),
      MakeJoint("scaled", 2, {0, 10, 0},
                {C::kXscale, C::kYscale, C::kZscale, C::kXposition, C::kYposition, C::kZposition,
                 C::kXrotation, C::kZrotation, C::kYrotation}),
      MakeJoint("leaf", 3, {0, 4, 0}, {}),
      MakeJoint("leaf_end", 4, {1, 1, 0}, {}, true)};
  clip.skeleton.AssignChannelColumns();
  const int frames = 50;
  clip.values = Eigen::MatrixXd::Zero(frames, clip.skeleton.channel_count());
  for (int f = 0; f < frames; ++f) {
    const double t = f / static_cast<double>(frames - 1);
    clip.values(f, 0) = 720.0 * t;  // hinge sweeps two full turns
    clip.values(f, 1) = 40.0 * t;
    clip.values(f, 2) = -30.0 * t;
    clip.values.row(f).segment<9>(3) << 2, 2, 2, 0, 10, 0, 15 * t, 80 * t, 0;
  }
  const Result<ProfileClip> profile = ToBvhWriterProfile(clip);
  ASSERT_TRUE(profile.ok()) << profile.error().Format();
  const Skeleton& s = profile->clip.skeleton;
  EXPECT_EQ(s.joints[0].channels, kPosZxy);
  EXPECT_EQ(s.joints[1].channels, kZxy);
  EXPECT_EQ(s.joints[2].channels, kZxy);
  EXPECT_EQ(s.joints[3].channels,
            (std::vector<Channel>{C::kXrotation, C::kZrotation, C::kYrotation}));
  EXPECT_EQ(s.joints[4].channels, kZxy);
  EXPECT_EQ(profile->clip.values(7, 0), 1.0);  // root holds its OFFSET
  const double extent = RestPoseExtent(clip.skeleton);
  EXPECT_LT(MaxWorldDifference(clip, profile->clip), 1e-9 * extent);
  // Angles follow the previous frame: the two-turn sweep stays continuous.
  const Eigen::MatrixXd& v = profile->clip.values;
  const int hinge_x = s.ChannelColumn(1, C::kXrotation);
  for (int f = 1; f < frames; ++f)
    EXPECT_LT(std::abs(v(f, hinge_x) - v(f - 1, hinge_x)), 20.0) << f;
  EXPECT_NEAR(v(frames - 1, hinge_x), 720.0, 1e-6);

  // Through text and back the world positions still agree.
  const Result<std::string> text = FormatBvh(clip);
  ASSERT_TRUE(text.ok());
  EXPECT_LT(MaxWorldDifference(clip, Reparse(*text)), 1e-5 * extent);
}

// Skeleton only promises parent < index; BVH needs children nested in their parent, so a
// breadth-first skeleton is written depth-first (joints and motion columns reordered together).
TEST(BvhWriter, WritesBreadthFirstSkeletonsDepthFirst) {
  Clip clip;
  clip.skeleton.joints = {
      MakeJoint("root", -1, {0, 0, 0}, kPosZxy), MakeJoint("left", 0, {-5, 0, 0}, kZxy),
      MakeJoint("right", 0, {5, 0, 0}, kZxy), MakeJoint("left_knee", 1, {0, -10, 0}, kZxy),
      MakeJoint("right_knee", 2, {0, -10, 0}, kZxy)};
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Zero(2, 18);
  clip.values.row(1) << 1, 2, 3, 10, 20, 30, 40, 0, 0, 0, 50, 0, 0, 0, 60, 0, 0, 70;
  const Result<std::string> text = FormatBvh(clip);
  ASSERT_TRUE(text.ok());
  const Clip back = Reparse(*text);
  ASSERT_EQ(back.skeleton.joint_count(), 5);
  const std::vector<std::string> expected_order = {"root", "left", "left_knee", "right",
                                                   "right_knee"};
  const Eigen::MatrixXd before = WorldPositions(clip);
  const Eigen::MatrixXd after = WorldPositions(back);
  for (int j = 0; j < 5; ++j) {
    const std::string& name = back.skeleton.joints[static_cast<size_t>(j)].name;
    EXPECT_EQ(name, expected_order[static_cast<size_t>(j)]);
    const int original = clip.skeleton.FindJoint(name);
    EXPECT_LT(
        (after.middleCols(3 * j, 3) - before.middleCols(3 * original, 3)).cwiseAbs().maxCoeff(),
        1e-5)
        << name;
  }
}

TEST(BvhWriter, RefusesScaleThatRotationsCannotExpress) {
  Clip clip;
  clip.skeleton.joints = {MakeJoint("root", -1, {0, 0, 0}, {C::kXscale, C::kYscale, C::kZscale}),
                          MakeJoint("root_end", 0, {0, 1, 0}, {}, true)};
  clip.skeleton.AssignChannelColumns();
  clip.values = Eigen::MatrixXd::Ones(2, 3);
  clip.values(1, 1) = 2.0;
  EXPECT_EQ(FormatBvh(clip).error().message,
            "joint 'root' has animated or non-uniform scale, which BVH rotations cannot express");
}

TEST(BvhWriter, RefusesNamesThatWouldNotReadBack) {
  Clip clip = ProfileClipFixture();
  clip.skeleton.joints[1].name = "Spine\nJOINT";
  EXPECT_EQ(
      FormatBvh(clip).error().message,
      "joint name 'Spine\nJOINT' cannot be written to BVH (line breaks, braces and surrounding "
      "spaces would not read back)");
  clip.skeleton.joints[1].name = " Spine";
  EXPECT_FALSE(FormatBvh(clip).ok());
}

TEST(BvhWriter, RefusesInvalidClips) {
  Clip clip = ProfileClipFixture();
  clip.values(0, 0) = std::nan("");
  EXPECT_EQ(FormatBvh(clip).error().message, "motion contains non-finite values");
  BvhWriteOptions options;
  options.decimals = 16;
  EXPECT_EQ(FormatBvh(ProfileClipFixture(), options).error().message,
            "BVH decimals must be -1 (shortest) or 0 to 15");
}

TEST(BvhWriter, WritesAtomicallyAndReportsUnwritablePaths) {
  const auto dir = std::filesystem::temp_directory_path() / "choros_test_bvh_writer_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.bvh").string();
  ASSERT_TRUE(WriteBvhFile(path, ProfileClipFixture()).ok());
  ASSERT_TRUE(WriteBvhFile(path, ProfileClipFixture()).ok());  // replaces
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);  // no temporary left behind
  const Status bad = WriteBvhFile((dir / "missing" / "out.bvh").string(), ProfileClipFixture());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "cannot write: No such file or directory");
  std::filesystem::remove_all(dir);
}

TEST(ClipIo, DispatchesOnExtensionCaseInsensitively) {
  const auto dir = std::filesystem::temp_directory_path() / "choros_test_clip_io";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "Take.BVH").string();
  ASSERT_TRUE(SaveClip(path, ProfileClipFixture()).ok());
  const Result<Clip> clip = LoadClip(path);
  ASSERT_TRUE(clip.ok()) << clip.error().Format();
  EXPECT_EQ(clip->name, "Take");
  EXPECT_EQ(clip->frame_count(), 3);
  LoadOptions pick;
  pick.animation = "Walk";
  EXPECT_EQ(LoadClip(path, pick).error().message,
            "a BVH file holds a single animation; no animation named 'Walk' can be selected");
  std::filesystem::remove_all(dir);
}

TEST(ClipIo, RejectsUnsupportedFormatsByName) {
  const Result<Clip> r = LoadClip("/tmp/dance.xyz");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, "/tmp/dance.xyz");
  EXPECT_EQ(
      r.error().message.rfind("unsupported format: cannot load '.xyz' files (supported: .bvh", 0),
      0u)
      << r.error().message;
  const Status s = SaveClip("/tmp/dance", ProfileClipFixture());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message.rfind("unsupported format: cannot save a file without extension", 0),
            0u)
      << s.error().message;
}

}  // namespace
}  // namespace choros
