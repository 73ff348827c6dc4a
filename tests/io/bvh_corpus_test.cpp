// The bad-input corpus: every tests/io/corpus/*.bvh must fail with exactly the listed message.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "core/base/file_util.h"
#include "core/io/bvh_reader.h"

namespace choros {
namespace {

const std::map<std::string, std::string>& ExpectedErrors() {
  static const std::map<std::string, std::string> expected = {
      {"binary.bvh", "binary.bvh:1:1: expected HIERARCHY at the start of a BVH file, found '?PNG'"},
      {"channel_count_above_nine.bvh",
       "channel_count_above_nine.bvh:9:14: CHANNELS count must be a whole number from 0 to 9, "
       "found '12'"},
      {"channel_count_not_a_number.bvh",
       "channel_count_not_a_number.bvh:9:14: CHANNELS count must be a whole number from 0 to 9, "
       "found 'three'"},
      {"channel_count_too_high.bvh",
       "channel_count_too_high.bvh:10:5: CHANNELS declares 4 channels but lists 3"},
      {"channel_count_too_low.bvh",
       "channel_count_too_low.bvh:9:36: CHANNELS of joint 'Spine' lists more channels than it "
       "declares ('Yrotation')"},
      {"channels_after_child.bvh",
       "channels_after_child.bvh:13:5: CHANNELS of joint 'Spine' must come before its child "
       "joints"},
      {"cr_only_bad_value.bvh", "cr_only_bad_value.bvh:20:8: invalid number '5.5x'"},
      {"crlf_bad_value.bvh", "crlf_bad_value.bvh:20:8: invalid number '5.5x'"},
      {"deep_nesting.bvh", "deep_nesting.bvh:771:1: joints are nested more than 256 levels deep"},
      {"duplicate_channel.bvh",
       "duplicate_channel.bvh:9:36: channel Zrotation appears twice in joint 'Spine'"},
      {"empty.bvh", "empty.bvh:1:1: file is empty (expected HIERARCHY)"},
      {"end_site_with_channels.bvh",
       "end_site_with_channels.bvh:12:7: expected OFFSET in End Site of joint 'Spine', found "
       "'CHANNELS'"},
      {"end_without_site.bvh",
       "end_without_site.bvh:10:9: expected 'Site' after 'End', found 'Sight'"},
      {"extra_close_brace.bvh",
       "extra_close_brace.bvh:16:1: unexpected '}' after the ROOT joint was closed"},
      {"frame_time_missing.bvh",
       "frame_time_missing.bvh:18:1: missing 'Frame Time:' after 'Frames:' (the frame rate is "
       "never guessed)"},
      {"frame_time_nan.bvh", "frame_time_nan.bvh:18:13: number 'nan' is not finite"},
      {"frame_time_negative.bvh",
       "frame_time_negative.bvh:18:13: Frame Time must be a positive number of seconds, found "
       "'-0.0333333'"},
      {"frame_time_not_numeric.bvh",
       "frame_time_not_numeric.bvh:18:13: expected the Frame Time in seconds, found 'fast'"},
      {"frame_time_trailing_text.bvh",
       "frame_time_trailing_text.bvh:18:23: unexpected 's' after the Frame Time"},
      {"frame_time_zero.bvh",
       "frame_time_zero.bvh:18:13: Frame Time must be a positive number of seconds, found '0'"},
      {"frames_absurd.bvh",
       "frames_absurd.bvh:17:9: Frames: 999999999999 cannot fit in the remaining 41 bytes (at most "
       "2 rows of 9 values); the file is truncated or the count is wrong"},
      {"frames_fractional.bvh",
       "frames_fractional.bvh:17:9: Frames: must be a whole number of frames, found '2.5'"},
      {"frames_missing.bvh",
       "frames_missing.bvh:17:1: expected 'Frames:' after MOTION, found 'Frame'"},
      {"frames_negative.bvh",
       "frames_negative.bvh:17:9: Frames: must be a whole number of frames, found '-5'"},
      {"frames_not_numeric.bvh",
       "frames_not_numeric.bvh:17:9: Frames: must be a whole number of frames, found 'many'"},
      {"frames_overflow.bvh",
       "frames_overflow.bvh:17:9: Frames: count '99999999999999999999999' is out of range"},
      {"frames_zero.bvh", "frames_zero.bvh:17:9: Frames: is 0; a clip needs at least one frame"},
      {"joint_without_name.bvh", "joint_without_name.bvh:6:3: JOINT needs a name"},
      {"missing_close_brace.bvh",
       "missing_close_brace.bvh:15:1: expected '}' to close joint 'Hips' before MOTION"},
      {"missing_motion.bvh",
       "missing_motion.bvh:16:1: unexpected end of file: expected MOTION after the hierarchy"},
      {"missing_open_brace.bvh",
       "missing_open_brace.bvh:7:5: expected '{' after JOINT 'Spine', found 'OFFSET'"},
      {"mixed_line_ends_bad_value.bvh",
       "mixed_line_ends_bad_value.bvh:20:8: invalid number '5.5x'"},
      {"no_channels.bvh",
       "no_channels.bvh:18:13: the hierarchy declares no channels, so there is no motion"},
      {"no_hierarchy_keyword.bvh",
       "no_hierarchy_keyword.bvh:1:1: expected HIERARCHY at the start of a BVH file, found 'ROOT'"},
      {"no_root.bvh", "no_root.bvh:2:1: expected ROOT, found 'MOTION'"},
      {"offset_missing.bvh", "offset_missing.bvh:13:3: joint 'Spine' has no OFFSET"},
      {"offset_not_numeric.bvh",
       "offset_not_numeric.bvh:8:14: expected an OFFSET coordinate, found 'ten'"},
      {"offset_twice.bvh", "offset_twice.bvh:9:5: joint 'Spine' has a second OFFSET"},
      {"root_without_name.bvh", "root_without_name.bvh:2:1: ROOT needs a name"},
      {"second_root.bvh",
       "second_root.bvh:16:1: a second ROOT is not supported: Choros reads one skeleton per file"},
      {"tabs_bad_value.bvh", "tabs_bad_value.bvh:20:9: invalid number '5.5x'"},
      {"too_few_values.bvh",
       "too_few_values.bvh:20:18: motion row 2 of 2 has 8 values, expected 9"},
      {"too_many_values.bvh",
       "too_many_values.bvh:19:21: motion row 1 of 2 has more than 9 values"},
      {"trailing_data.bvh",
       "trailing_data.bvh:21:1: trailing data after the 2 frames declared by 'Frames:'"},
      {"trailing_garbage.bvh",
       "trailing_garbage.bvh:22:3: trailing data after the 2 frames declared by 'Frames:'"},
      {"truncated_after_frame_time.bvh",
       "truncated_after_frame_time.bvh:17:9: Frames: 2 cannot fit in the remaining 1 bytes (at "
       "most 0 rows of 9 values); the file is truncated or the count is wrong"},
      {"truncated_hierarchy.bvh",
       "truncated_hierarchy.bvh:10:1: unexpected end of file: joint 'Spine' is not closed (missing "
       "'}')"},
      {"truncated_row.bvh",
       "truncated_row.bvh:20:41: unexpected end of file in motion row 2 of 2: it has 5 of 9 values "
       "(the file is truncated)"},
      {"unknown_channel.bvh",
       "unknown_channel.bvh:9:26: unknown channel 'Wrotation' (expected Xposition, Yposition, "
       "Zposition, Xrotation, Yrotation, Zrotation, Xscale, Yscale or Zscale)"},
      {"value_comma_decimal.bvh", "value_comma_decimal.bvh:20:8: invalid number '5,5'"},
      {"value_garbage_suffix.bvh", "value_garbage_suffix.bvh:20:8: invalid number '5.5x'"},
      {"value_hex.bvh", "value_hex.bvh:20:8: invalid number '0x10'"},
      {"value_inf.bvh", "value_inf.bvh:20:6: number '-inf' is not finite"},
      {"value_nan.bvh", "value_nan.bvh:20:3: number 'nan' is not finite"},
      {"value_no_digits.bvh", "value_no_digits.bvh:20:6: expected a number, found '-'"},
      {"value_out_of_range.bvh", "value_out_of_range.bvh:20:8: number '1e999' is out of range"},
      {"whitespace_only.bvh",
       "whitespace_only.bvh:3:1: unexpected end of file: expected HIERARCHY"},
  };
  return expected;
}

std::string CorpusDir() { return std::string(CHOROS_SOURCE_DIR) + "/tests/io/corpus"; }

TEST(BvhCorpus, EveryBadFileFailsWithItsExactMessage) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CorpusDir())) {
    const std::string name = entry.path().filename().string();
    if (FileExtension(name) != "bvh") continue;
    SCOPED_TRACE(name);
    const Result<std::string> bytes = ReadFileBytes(entry.path().string());
    ASSERT_TRUE(bytes.ok());
    const Result<BvhReadResult> read = ParseBvh(*bytes, name);
    ASSERT_FALSE(read.ok()) << name << " parsed";
    const auto it = ExpectedErrors().find(name);
    if (it == ExpectedErrors().end()) {
      ADD_FAILURE() << "no expectation for {\"" << name << "\", \"" << read.error().Format()
                    << "\"},";
      continue;
    }
    EXPECT_EQ(read.error().Format(), it->second);
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(ExpectedErrors().size()));
  EXPECT_GE(checked, 25);
}

}  // namespace
}  // namespace choros
