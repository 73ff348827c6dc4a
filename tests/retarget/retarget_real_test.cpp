// Retargeting the shared real takes onto the test characters and onto the other BVH skeletons,
// measured against the source. Test characters from ../shared/data/characters: CesiumMan by
// Cesium, CC BY 4.0; KayKit Knight by Kay Lousberg, CC0.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/io/clip_io.h"
#include "core/retarget/retarget.h"
#include "tests/support/shared_data.h"

namespace choros {
namespace {

struct Case {
  const char* source;
  const char* target;
};

TEST(RetargetRealTakes, BoneDirectionsFeetAndFloor) {
  const std::vector<std::string> sources = {
      "cmu-salsa-outworldz/60_01_scaled.bvh",
      "cmu-salsa-outworldz/60_04_scaled.bvh",
      "cmu-salsa-outworldz/60_10_scaled.bvh",
      "cmu-salsa-outworldz/61_01_scaled.bvh",
      "cmu-salsa-outworldz/61_04_scaled.bvh",
      "cmu-salsa-outworldz/61_10_scaled.bvh",
      "bandai-namco-motiondataset/dataset-1_walk_normal_001.bvh"};
  const std::vector<std::string> targets = {
      "characters/CesiumMan.glb", "characters/KayKit_Knight.glb",
      "bandai-namco-motiondataset/dataset-2_walk_normal_001.bvh",
      "cmu-cgspeed-jonathanalderson/02_01.bvh", "cmu-salsa-outworldz/60_04_scaled.bvh"};
  if (!std::filesystem::exists(testing::SharedDataPath(sources[0])))
    GTEST_SKIP() << "../shared/data absent";
  std::printf("%-40s %-34s %7s %7s %7s %7s %7s %8s\n", "source", "target", "med", "p95", "max",
              "slide", "lowT", "lowS");
  for (const std::string& s : sources) {
    Result<Clip> source = LoadClip(testing::SharedDataPath(s));
    ASSERT_TRUE(source.ok()) << source.error().Format();
    for (const std::string& t : targets) {
      if (t == s) continue;
      Result<Character> character = LoadCharacter(testing::SharedDataPath(t));
      ASSERT_TRUE(character.ok()) << character.error().Format();
      Result<JointMap> map =
          AutoMapJoints(MakeRigView(source->skeleton, s), MakeRigView(*character));
      ASSERT_TRUE(map.ok()) << s << " -> " << t << ": " << map.error().Format();
      Result<RetargetResult> out = Retarget(*source, *character, *map);
      ASSERT_TRUE(out.ok()) << s << " -> " << t << ": " << out.error().Format();
      Result<RetargetQuality> q = MeasureRetarget(*source, *character, *map, out->clip);
      ASSERT_TRUE(q.ok()) << q.error().Format();
      std::printf("%-40s %-34s %7.2f %7.2f %7.2f %7.3f %7.3f %8.3f\n", s.c_str(), t.c_str(),
                  q->direction_median_deg, q->direction_p95_deg, q->direction_max_deg,
                  q->sliding_ratio, q->target_lowest_foot, q->source_lowest_foot);
      for (const BoneDirectionError& b : q->bones) {
        if (b.p95_deg > 5.0)
          std::printf("    bone %-28s med %.2f p95 %.2f\n", b.target.c_str(), b.median_deg,
                      b.p95_deg);
      }
      // The KayKit Knight's feet are 44 % of its leg (the CMU dancers' 23 %): keeping its toes
      // above the floor flattens its feet whenever the source points its toes down, so its foot
      // bones leave the source's directions there. Every other bone holds the 5 degrees.
      const bool long_feet = t == "characters/KayKit_Knight.glb";
      EXPECT_LE(q->direction_median_deg, 2.0) << s << " -> " << t;
      EXPECT_LE(q->direction_p95_deg, long_feet ? 15.0 : 5.0) << s << " -> " << t;
      for (const BoneDirectionError& b : q->bones) {
        const bool foot = b.target == "foot.l" || b.target == "foot.r";
        EXPECT_LE(b.median_deg, long_feet && foot ? 10.0 : 2.0)
            << s << " -> " << t << " " << b.target;
      }
      EXPECT_LE(q->sliding_ratio, 1.1) << s << " -> " << t;
      EXPECT_GE(q->target_lowest_foot, std::min(0.0, q->source_lowest_foot) - 0.02)
          << s << " -> " << t;
    }
  }
}

}  // namespace
}  // namespace choros
