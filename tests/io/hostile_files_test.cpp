// Files that once hung, exhausted memory or were written wrong: FIFOs and devices given as takes,
// glTF key times spanning a day, names that are not UTF-8, lengths beyond float, and the float key
// times of a GLB written at a non-integer frame rate.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/file_util.h"
#include "core/base/limits.h"
#include "core/io/bvh_reader.h"
#include "core/io/clip_io.h"
#include "core/io/gltf_writer.h"
#include "tests/io/chain_clip.h"
#include "tests/support/temp_dir.h"

namespace choros {
namespace {
namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  return choros::testing::MakeTempDir("hostile_" + name);
}

TEST(HostileFiles, AFifoOrADeviceAsATakeIsRefusedAtOnce) {
  const std::string dir = TempDir("fifo");
  for (const char* name : {"take.bvh", "take.fbx", "take.glb"}) {
    const std::string fifo = dir + "/" + name;
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    Result<Clip> clip = LoadClip(fifo);
    ASSERT_FALSE(clip.ok());
    EXPECT_EQ(clip.error().Format(),
              fifo + ": cannot open file: it is a FIFO (named pipe), not a regular file");
  }
  const std::string zero = dir + "/zero.fbx";
  fs::create_symlink("/dev/zero", zero);
  Result<Clip> clip = LoadClip(zero);
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(clip.error().Format(), zero + ": cannot open file: it is a device, not a regular file");
  fs::create_directories(dir + "/folder.bvh");
  EXPECT_EQ(LoadClip(dir + "/folder.bvh").error().Format(),
            dir + "/folder.bvh: cannot open file: it is a directory");
}

// Float key times jitter by a few ulps; the grid must still be found, with its own frame count
// and rate (not resampled at 30 fps).
TEST(HostileFiles, AGlbWrittenAtANonIntegerFrameRateReadsBackOnItsGrid) {
  const std::string dir = TempDir("rate");
  for (const double fps : {120.005, 29.97, 120.0}) {
    const Clip clip = testing::MakeChainClip(4, 3062, fps);
    const std::string path = dir + "/dance.glb";
    ASSERT_TRUE(SaveClip(path, clip).ok());
    Result<LoadedClip> back = LoadClipWithWarnings(path);
    ASSERT_TRUE(back.ok()) << back.error().Format();
    EXPECT_EQ(back->clip.frame_count(), clip.frame_count()) << fps;
    EXPECT_NEAR(back->clip.frame_rate_hz, fps, 1e-3);
    for (const Error& w : back->warnings) ADD_FAILURE() << fps << ": " << w.Format();
  }
}

// The GLB's animation time accessor, to edit its key times in place.
struct GlbTimes {
  std::string bytes;
  size_t first_time = 0;  // byte offset of the first key time
  size_t count = 0;
};

GlbTimes ReadGlbTimes(const std::string& path) {
  GlbTimes glb;
  Result<std::string> bytes = ReadFileBytes(path);
  EXPECT_TRUE(bytes.ok()) << path;
  if (bytes.ok()) glb.bytes = std::move(bytes).value();
  if (glb.bytes.size() < 20) return glb;
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, glb.bytes.data() + 12, 4);
  const nlohmann::json doc = nlohmann::json::parse(glb.bytes.substr(20, json_length));
  const nlohmann::json& accessor =
      doc["accessors"][doc["animations"][0]["samplers"][0]["input"].get<size_t>()];
  const nlohmann::json& view = doc["bufferViews"][accessor["bufferView"].get<size_t>()];
  const size_t bin_data = 20 + json_length + 8;
  glb.first_time =
      bin_data + view.value("byteOffset", size_t{0}) + accessor.value("byteOffset", size_t{0});
  glb.count = accessor["count"].get<size_t>();
  return glb;
}

// Twelve bytes of Fox.glb changed (each animation's last key time set to 100000 s) asked the
// import for gigabytes: the frame count is bounded before anything is allocated.
TEST(HostileFiles, AGlbWhoseLastKeyTimeIsADayAwayIsRefusedBeforeAllocating) {
  const std::string dir = TempDir("long");
  const std::string path = dir + "/long.glb";
  ASSERT_TRUE(SaveClip(path, testing::MakeChainClip(9, 100, 30.0)).ok());
  GlbTimes glb = ReadGlbTimes(path);
  const float day = 100000.0f;
  std::memcpy(glb.bytes.data() + glb.first_time + 4 * (glb.count - 1), &day, 4);
  std::ofstream(path, std::ios::binary) << glb.bytes;
  Result<Clip> clip = LoadClip(path);
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(
      clip.error().Format(),
      path +
          ": the animation is too long to import: 3000001 frames of 10 joints (100000 s at 30 "
          "fps); at most 16777216 joint-frames are read (check the last key times)");
}

TEST(HostileFiles, GltfExportOfANonUtf8JointNameNamesTheJoint) {
  const std::string dir = TempDir("latin1");
  Clip clip = testing::MakeChainClip(3, 10, 30.0);
  clip.skeleton.joints[1].name = "caf\xE9";
  const Status saved = SaveClip(dir + "/out.glb", clip);
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().Format(),
            dir +
                "/out.glb: the name of joint 1 'caf\xEF\xBF\xBD' is not valid UTF-8, which glTF "
                "requires (rename it)");
  EXPECT_FALSE(fs::exists(dir + "/out.glb"));
}

TEST(HostileFiles, GltfExportRefusesPositionsBeyondFloat) {
  const std::string dir = TempDir("huge");
  Clip clip = testing::MakeChainClip(3, 10, 30.0);
  clip.values(4, 1) = 1e39;  // root Y position
  SaveOptions options;
  options.scale = 1.0;
  for (const char* name : {"out.glb", "out.gltf"}) {
    const Status saved = SaveClip(dir + "/" + name, clip, options);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().Format(),
              dir + "/" + name +
                  ": joint 'joint0': the position at frame 4 (1e+39 after scaling by 1) "
                  "is too large for glTF's 32-bit floats (at most 3.4e+38)");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
// The largest take (core/base/limits.h) is refused at its Frames: line before the motion matrix
// is allocated: 2^24 + 1 frames of one channel fit in the bytes given, but not in the limit.
TEST(HostileFiles, ABvhBeyondTheFrameLimitIsRefusedAtItsFramesLine) {
  const long long frames = kMaxClipFrames + 1LL;
  std::string bytes =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Xrotation\n  End Site\n  {\n"
      "    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: " +
      std::to_string(frames) + "\nFrame Time: 0.01\n";
  bytes.reserve(bytes.size() + static_cast<size_t>(frames) * 2);
  for (long long f = 0; f < frames; ++f) bytes += "0\n";
  Result<BvhReadResult> read = ParseBvh(bytes, "long.bvh");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().Format(),
            "long.bvh:12:9: the take would have 16777217 frames; a clip may have at most 16777216");
}

}  // namespace choros
