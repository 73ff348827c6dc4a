#include "core/io/bvh_reader.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "core/motion/kinematics.h"

namespace choros {
namespace {

// Root with 6 channels (ZXY), one joint with 3 (ZXY), one End Site; 2 frames of 9 values.
const char* const kTiny =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Spine\n"
    "  {\n"
    "    OFFSET 0 10 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 5 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.0333333\n"
    "0 90 0 0 0 0 10 0 0\n"
    "1 90 0 5 0 0 20 0 0\n";

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

Clip MustParse(const std::string& text) {
  Result<BvhReadResult> r = ParseBvh(text, "t.bvh");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().Format());
  if (!r.ok()) return {};
  EXPECT_TRUE(r->warnings.empty());
  return std::move(r->clip);
}

TEST(BvhReader, ReadsHierarchyChannelsAndMotion) {
  const Clip clip = MustParse(kTiny);
  ASSERT_EQ(clip.skeleton.joint_count(), 3);
  EXPECT_EQ(clip.skeleton.joints[0].name, "Hips");
  EXPECT_EQ(clip.skeleton.joints[1].name, "Spine");
  EXPECT_EQ(clip.skeleton.joints[1].parent, 0);
  EXPECT_TRUE(clip.skeleton.joints[2].end_site);
  EXPECT_EQ(clip.skeleton.joints[2].name, "Spine_end");
  EXPECT_EQ(clip.skeleton.joints[2].offset, Eigen::Vector3d(0, 5, 0));
  EXPECT_EQ(clip.skeleton.joints[1].first_channel, 6);
  EXPECT_EQ(clip.skeleton.RotationOrderLabel(0), "ZXY");
  ASSERT_EQ(clip.frame_count(), 2);
  ASSERT_EQ(clip.channel_count(), 9);
  EXPECT_EQ(clip.values(1, 0), 1.0);
  EXPECT_EQ(clip.values(1, 3), 5.0);
  EXPECT_EQ(clip.values(1, 6), 20.0);
  EXPECT_DOUBLE_EQ(clip.frame_rate_hz, 1.0 / 0.0333333);
}

TEST(BvhReader, AcceptsCrlfCrAndMixedLineEnds) {
  const Clip lf = MustParse(kTiny);
  const std::string crlf = ReplaceAll(kTiny, "\n", "\r\n");
  const std::string cr = ReplaceAll(kTiny, "\n", "\r");
  std::string mixed = kTiny;
  mixed = ReplaceAll(mixed, "{\n", "{\r\n");
  mixed = ReplaceAll(mixed, "}\n", "}\r");
  for (const std::string& text : {crlf, cr, mixed}) {
    const Clip clip = MustParse(text);
    EXPECT_EQ(clip.values, lf.values);
    EXPECT_EQ(clip.skeleton.joint_count(), 3);
  }
}

TEST(BvhReader, AcceptsTabsScientificNotationPlusSignsAndAnyKeywordCase) {
  std::string text = ReplaceAll(kTiny, "  ", "\t");
  text = ReplaceAll(text, "HIERARCHY", "hierarchy");
  text = ReplaceAll(text, "OFFSET", "Offset");
  text = ReplaceAll(text, "End Site", "end site");
  text = ReplaceAll(text, "Frames:", "FRAMES:\t");
  text = ReplaceAll(text, "Frame Time:", "frame time :\t");
  text = ReplaceAll(text, "Xposition", "XPOSITION");
  text = ReplaceAll(text, "1 90 0 5 0 0 20 0 0", "1e0\t9.0E+1 -0 +5 0.0e-3 0 2e1 0 0");
  const Clip clip = MustParse(text);
  EXPECT_EQ(clip.values(1, 0), 1.0);
  EXPECT_EQ(clip.values(1, 1), 90.0);
  EXPECT_EQ(clip.values(1, 3), 5.0);
  EXPECT_EQ(clip.values(1, 6), 20.0);
}

TEST(BvhReader, KeepsNamesWithSpacesColonsAndDots) {
  std::string text = ReplaceAll(kTiny, "ROOT Hips", "ROOT mixamorig:Hips");
  text = ReplaceAll(text, "JOINT Spine\n  {", "JOINT Left Upper.Arm 2 {");
  const Clip clip = MustParse(text);
  EXPECT_EQ(clip.skeleton.joints[0].name, "mixamorig:Hips");
  EXPECT_EQ(clip.skeleton.joints[1].name, "Left Upper.Arm 2");
}

TEST(BvhReader, AcceptsAByteOrderMark) {
  const Clip clip = MustParse("\xEF\xBB\xBF" + std::string(kTiny));
  EXPECT_EQ(clip.frame_count(), 2);
}

TEST(BvhReader, ReadsChannelsInAnyOrderWithAnyCount) {
  // Dummy root without channels, a 9-channel joint with scale, a 6-channel joint in odd order.
  const std::string text =
      "HIERARCHY\nROOT world\n{\n OFFSET 0 0 0\n CHANNELS 0\n"
      " JOINT hip\n {\n  OFFSET 1 2 3\n"
      "  CHANNELS 9 Xscale Zrotation Yposition Xposition Yrotation Zposition Xrotation Yscale "
      "Zscale\n"
      "  JOINT knee\n  {\n   OFFSET 0 -4 0\n"
      "   CHANNELS 6 Yrotation Xposition Xrotation Yposition Zrotation Zposition\n"
      "   End Site\n   {\n    OFFSET 0 -4 0\n   }\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.01\n"
      "1 2 3 4 5 6 7 1 1 10 11 12 13 14 15\n";
  const Clip clip = MustParse(text);
  ASSERT_EQ(clip.channel_count(), 15);
  EXPECT_TRUE(clip.skeleton.joints[0].channels.empty());
  EXPECT_EQ(clip.skeleton.joints[1].channels[0], Channel::kXscale);
  EXPECT_EQ(clip.skeleton.joints[1].channels[2], Channel::kYposition);
  EXPECT_EQ(clip.skeleton.RotationOrderLabel(1), "ZYX");
  EXPECT_EQ(clip.skeleton.RotationOrderLabel(2), "YXZ");
  EXPECT_EQ(clip.skeleton.joints[2].first_channel, 9);
  EXPECT_EQ(clip.values(0, 9), 10.0);
  // Position channels replace the OFFSET: hip at (4, 3, 6).
  const Eigen::Matrix3Xd p = WorldPositionsAt(clip, 0);
  EXPECT_TRUE(p.col(1).isApprox(Eigen::Vector3d(4, 3, 6)));
}

TEST(BvhReader, WarnsWhenFramesDeclaresMoreRowsThanPresent) {
  // Wide numbers, so three rows could fit in the bytes present (else Frames: is refused outright).
  std::string text = ReplaceAll(kTiny, "Frames: 2", "Frames: 3");
  text = ReplaceAll(text, " 0 0 ", " 0.0000000 0.0000000 ");
  const Result<BvhReadResult> r = ParseBvh(text, "short.bvh");
  ASSERT_TRUE(r.ok()) << r.error().Format();
  EXPECT_EQ(r->clip.frame_count(), 2);
  EXPECT_EQ(r->clip.values(1, 6), 20.0);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].Format(),
            "short.bvh:17:9: Frames: declares 3 frames but the file has 2 rows; using 2");
}

TEST(BvhReader, AcceptsMissingFinalNewlineAndTrailingBlankLines) {
  std::string text = kTiny;
  text.pop_back();
  EXPECT_EQ(MustParse(text).frame_count(), 2);
  EXPECT_EQ(MustParse(std::string(kTiny) + "\r\n \t\r\n\n").frame_count(), 2);
}

TEST(BvhReader, SkipsBlankLinesBetweenRows) {
  const std::string text = ReplaceAll(kTiny, "0 0 10 0 0\n", "0 0 10 0 0\n\n  \n");
  EXPECT_EQ(MustParse(text).values(1, 6), 20.0);
}

TEST(BvhReader, ReportsLineAndColumnOfBadNumberAfterCrlf) {
  const std::string text = ReplaceAll(ReplaceAll(kTiny, "\n", "\r\n"), "1 90 0 5", "1 90 0 x5");
  const Result<BvhReadResult> r = ParseBvh(text, "bad.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(), "bad.bvh:20:8: invalid number 'x5'");
}

TEST(BvhReader, ShortensAndMasksBinaryTokensInMessages) {
  const Result<BvhReadResult> r =
      ParseBvh(std::string("\x01\x02garbage_that_goes_on_and_on_for_a_while", 40), "bin");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(),
            "bin:1:1: expected HIERARCHY at the start of a BVH file, found "
            "'??garbage_that_goes_on_and_on_fo...'");
}

TEST(BvhReader, HonoursCancellation) {
  std::string text = ReplaceAll(kTiny, "Frames: 2", "Frames: 10000");
  const std::string row = "1 90 0 5 0 0 20 0 0\n";
  for (int i = 2; i < 10000; ++i) text += row;
  std::atomic<bool> cancel{true};
  const TaskContext task(&cancel, nullptr);
  const Result<BvhReadResult> r = ParseBvh(text, "big.bvh", task);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(IsCancelledError(r.error()));
  cancel = false;
  double last_progress = 0;
  const TaskContext reporting(&cancel, [&](double f) { last_progress = f; });
  EXPECT_TRUE(ParseBvh(text, "big.bvh", reporting).ok());
  EXPECT_EQ(last_progress, 1.0);
}

TEST(BvhReader, RejectsEmptyFile) {
  const Result<BvhReadResult> r = ParseBvh("", "empty.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(), "empty.bvh:1:1: file is empty (expected HIERARCHY)");
}

TEST(BvhReader, ReadFileNamesClipAfterStemAndReportsMissingFile) {
  const Result<BvhReadResult> r = ReadBvhFile("/nonexistent/dir/x.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().Format(),
            "/nonexistent/dir/x.bvh: cannot open file: No such file or directory");
}

// Every byte-prefix of a small valid file (LF and CRLF) gives a clip or a located error.
TEST(BvhReader, EveryPrefixOfASmallFileParsesOrFails) {
  for (const std::string& full : {std::string(kTiny), ReplaceAll(kTiny, "\n", "\r\n")}) {
    int values = 0;
    for (size_t n = 0; n <= full.size(); ++n) {
      const std::string prefix = full.substr(0, n);
      const Result<BvhReadResult> r = ParseBvh(prefix, "p.bvh");
      if (r.ok()) {
        ++values;
        EXPECT_TRUE(r->clip.Validate().ok());
      } else {
        EXPECT_GT(r.error().line, 0) << n;
        EXPECT_GT(r.error().column, 0) << n;
        EXPECT_FALSE(r.error().message.empty());
      }
    }
    // Only prefixes ending inside or after the last row can succeed.
    EXPECT_GT(values, 0);
    EXPECT_LT(values, 45);
  }
}

}  // namespace
}  // namespace choros
