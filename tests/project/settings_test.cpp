// The settings table (core/project/settings.h): every entry round-trips through the project file,
// its defaults are the core structs', out-of-range values are refused naming the key, and a
// project written before the table loads and is written again byte for byte.
#include "core/project/settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/project/project.h"

namespace choros {
namespace {

// A project file written by the serializer that preceded the table (every setting away from its
// default, music included).
constexpr const char* kPreTableProject = R"json({
  "format": "choros-project",
  "music": {
    "beat_locked": true,
    "beat_sync": false,
    "beats_per_pattern": 8,
    "bpm": 96.5,
    "downbeat_s": 0.42,
    "path": "music/song.ogg",
    "tempo_factor": 2.0
  },
  "schema_version": 1,
  "segmentation": {
    "detrend_root_orientation": false,
    "distance": "lag",
    "free_start": true,
    "lead_in_speed": 0.25,
    "max_period_s": 8.5,
    "min_period_s": 0.6,
    "period_s": 1.25,
    "periods": null,
    "q_rule_tolerance": 0.07,
    "step_weight": 0.15,
    "tolerance": 0.15
  },
  "synthesis": {
    "assembly": {
      "in_place": true
    },
    "graph": {
      "added_edges": [
        [
          1,
          2
        ]
      ],
      "excluded_patterns": [
        5
      ],
      "heading_invariant": true,
      "max_degree": 7,
      "min_out_degree": 2,
      "removed_edges": [
        [
          3,
          4
        ]
      ],
      "up_axis": 2
    },
    "output_frames": 900,
    "stitching": {
      "denoise": true,
      "foot_lock": false,
      "joint_cutoff_hz": 5.5,
      "root_orientation_cutoff_hz": 2.5,
      "root_translation_cutoff_hz": 1.75,
      "transition": "raised-cosine",
      "transition_s": 0.45
    },
    "walk": {
      "end_pattern": 4,
      "pins": [
        {
          "pattern": 1,
          "position": 2
        }
      ],
      "seed": 18446744073709551615,
      "start_pattern": 3,
      "tie_break": "seeded_random"
    }
  },
  "takes": [
    {
      "animation": "Take 001",
      "path": "takes/a.bvh",
      "pinned_boundaries": [
        30,
        90
      ]
    },
    {
      "manual_boundaries": [
        0,
        40,
        80
      ],
      "path": "b.bvh",
      "pinned_boundaries": []
    }
  ]
}
)json";

// A valid value of `spec` other than its default (the other settings at their defaults).
SettingValue OtherValue(const SettingSpec& spec) {
  const SettingValue fallback = DefaultSettingValue(spec);
  std::vector<SettingValue> candidates;
  switch (spec.type()) {
    case SettingType::kBool:
      candidates = {SettingValue(!std::get<bool>(fallback))};
      break;
    case SettingType::kChoice:
      for (size_t i = 0; i < spec.choices.size(); ++i)
        candidates.emplace_back(static_cast<std::int64_t>(i));
      break;
    case SettingType::kUnsigned:
      candidates = {SettingValue(std::uint64_t{18446744073709551615ull}),
                    SettingValue(std::uint64_t{7})};
      break;
    case SettingType::kInt:
    case SettingType::kDouble: {
      std::vector<double> numbers;
      for (const SettingChoice& choice : spec.choices) numbers.push_back(choice.value);
      for (double x : {spec.min + 1, spec.min, spec.max - 1, spec.max, 3.0, 1.25, 0.35}) {
        if (std::isfinite(x)) numbers.push_back(x);
      }
      for (double x : numbers) {
        if (spec.type() == SettingType::kInt) {
          candidates.emplace_back(static_cast<std::int64_t>(std::llround(x)));
        } else {
          candidates.emplace_back(x);
        }
      }
      break;
    }
  }
  for (const SettingValue& v : candidates) {
    if (!(v == fallback) && CheckSettingValue(spec, v).empty()) return v;
  }
  ADD_FAILURE() << spec.key << ": no valid value besides the default";
  return fallback;
}

Project BaseProject(const SettingSpec& spec) {
  Project p;
  ProjectTake take;
  take.path = "/d/a.bvh";
  p.takes.push_back(take);
  if (spec.access.music) {
    p.music.emplace();
    p.music->path = "/d/song.ogg";
  }
  return p;
}

TEST(SettingTable, KeysAreUniqueAndEveryEntryIsComplete) {
  std::set<std::string_view> keys, flags;
  for (const SettingSpec& spec : PipelineSettingTable()) {
    EXPECT_TRUE(keys.insert(spec.key).second) << "twice: " << spec.key;
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    EXPECT_NE(spec.access.get, nullptr) << spec.key;
    EXPECT_NE(spec.access.set, nullptr) << spec.key;
    EXPECT_EQ(FindSetting(spec.key), &spec);
    if (spec.type() == SettingType::kChoice) {
      EXPECT_GE(spec.choices.size(), 2u) << spec.key;
    }
    if (!spec.cli_flag.empty()) {
      EXPECT_NE(spec.cli_commands, 0u) << spec.key;
      EXPECT_TRUE(flags.insert(spec.cli_flag).second) << "flag twice: " << spec.cli_flag;
    }
    if (!spec.cli_excludes.empty()) {
      EXPECT_NE(FindSetting(spec.cli_excludes), nullptr) << spec.key;
    }
    // The inspector's relations name entries it can apply them to.
    if (!spec.ui_below.empty()) {
      const SettingSpec* upper = FindSetting(spec.ui_below);
      ASSERT_NE(upper, nullptr) << spec.key;
      EXPECT_EQ(upper->type(), spec.type()) << spec.key;
      EXPECT_TRUE(upper->in_inspector()) << spec.key;
    }
    if (!spec.ui_enabled_by.empty()) {
      const SettingSpec* gate = FindSetting(spec.ui_enabled_by);
      ASSERT_NE(gate, nullptr) << spec.key;
      EXPECT_EQ(gate->type(), SettingType::kBool) << spec.key;
    }
    if (spec.ui_pattern_id) {
      EXPECT_EQ(spec.type(), SettingType::kInt) << spec.key;
      EXPECT_TRUE(spec.optional()) << spec.key;
    }
    if (spec.in_inspector() && (spec.optional() || spec.special_min)) {
      EXPECT_FALSE(spec.auto_text.empty()) << spec.key << ": its automatic state needs a text";
    }
  }
  EXPECT_EQ(FindSetting("segmentation.no_such_setting"), nullptr);
}

TEST(SettingTable, DefaultsAreTheCoreStructsDefaultsAndValid) {
  const PipelineSettings defaults;
  const MusicSettings music;
  for (const SettingSpec& spec : PipelineSettingTable()) {
    PipelineSettings with_music;
    with_music.music = music;
    EXPECT_EQ(DefaultSettingValue(spec), spec.Get(with_music)) << spec.key;
    if (!spec.access.music) {
      EXPECT_EQ(DefaultSettingValue(spec), spec.Get(defaults)) << spec.key;
    }
    EXPECT_EQ(CheckSettingValue(spec, DefaultSettingValue(spec)), "") << spec.key;
  }
  EXPECT_TRUE(ValidateSettings(defaults).ok());
  // Resetting every group of a changed project gives the defaults back (the edits stay).
  PipelineSettings changed;
  changed.synthesis.edits.excluded_patterns = {3};
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (!spec.access.music) spec.Set(changed, OtherValue(spec));
  }
  EXPECT_FALSE(changed == defaults);
  EXPECT_EQ(FirstChangedGroup(defaults, changed), SettingGroup::kSegmentation);
  for (int g = 0; g < kSettingGroupCount; ++g) ResetGroup(changed, static_cast<SettingGroup>(g));
  EXPECT_EQ(changed.synthesis.edits.excluded_patterns, std::vector<int>{3});
  changed.synthesis.edits = {};
  EXPECT_TRUE(changed == defaults);
  EXPECT_EQ(FirstChangedGroup(defaults, changed), std::nullopt);
}

TEST(SettingTable, EveryEntryRoundTripsThroughTheProjectFile) {
  for (const SettingSpec& spec : PipelineSettingTable()) {
    Project p = BaseProject(spec);
    const SettingValue value = OtherValue(spec);
    spec.Set(p, value);
    ASSERT_TRUE(p.Validate().ok()) << spec.key << ": " << p.Validate().error().Format();
    EXPECT_EQ(FirstChangedGroup(BaseProject(spec), p), spec.group) << spec.key;
    const std::string text = SerializeProject(p, "/d");
    Result<Project> back = ParseProject(text, "p.choros", "/d");
    ASSERT_TRUE(back.ok()) << spec.key << ": " << back.error().Format();
    EXPECT_EQ(spec.Get(*back), value) << spec.key << "\n" << text;
    EXPECT_TRUE(static_cast<const PipelineSettings&>(*back) ==
                static_cast<const PipelineSettings&>(p))
        << spec.key;
    if (spec.optional()) {
      spec.Set(p, std::monostate{});
      back = ParseProject(SerializeProject(p, "/d"), "p.choros", "/d");
      ASSERT_TRUE(back.ok()) << spec.key;
      EXPECT_EQ(spec.Get(*back), SettingValue(std::monostate{})) << spec.key;
    }
  }
}

TEST(SettingTable, OutOfRangeValuesAreRefusedNamingTheKey) {
  int checked = 0;
  for (const SettingSpec& spec : PipelineSettingTable()) {
    std::vector<double> bad;
    if (std::isfinite(spec.min)) bad.push_back(spec.min_open ? spec.min : spec.min - 1);
    if (std::isfinite(spec.max)) bad.push_back(spec.max_open ? spec.max : spec.max + 1);
    if (!spec.choices.empty() && spec.type() != SettingType::kChoice &&
        spec.type() != SettingType::kBool) {
      bad.push_back(spec.choices.front().value + 0.125);
    }
    for (double x : bad) {
      const SettingValue v = spec.type() == SettingType::kInt
                                 ? SettingValue(static_cast<std::int64_t>(x))
                                 : SettingValue(x);
      const std::string problem = CheckSettingValue(spec, v);
      EXPECT_FALSE(problem.empty()) << spec.key << " = " << x;
      Project p = BaseProject(spec);
      spec.Set(p, v);
      const Status s = p.Validate();
      ASSERT_FALSE(s.ok()) << spec.key << " = " << x;
      EXPECT_EQ(s.error().message, "'" + std::string(spec.key) + "' " + problem);
      // A file with that value names the file and the key.
      Result<Project> parsed = ParseProject(SerializeProject(p, "/d"), "p.choros", "/d");
      ASSERT_FALSE(parsed.ok()) << spec.key;
      EXPECT_EQ(parsed.error().Format(), "p.choros: '" + std::string(spec.key) + "' " + problem);
      ++checked;
    }
  }
  EXPECT_GT(checked, 25);
  // The texts themselves.
  const SettingSpec& tolerance = *FindSetting("segmentation.tolerance");
  EXPECT_EQ(CheckSettingValue(tolerance, 1.0), "must be above 0 and below 1, got 1");
  EXPECT_EQ(CheckSettingValue(*FindSetting("segmentation.step_weight"), -0.5),
            "must be at least 0, got -0.5");
  EXPECT_EQ(CheckSettingValue(*FindSetting("music.tempo_factor"), 3.0),
            "must be 1, 2 or 0.5, got 3");
  EXPECT_EQ(CheckSettingValue(*FindSetting("synthesis.graph.up_axis"), std::int64_t{3}),
            "must be from 0 to 2, got 3");
  EXPECT_EQ(CheckSettingValue(tolerance, std::nan("")), "must be a finite number");
  EXPECT_EQ(CheckSettingValue(tolerance, std::monostate{}), "must be set");
}

TEST(SettingTable, AProjectWrittenBeforeTheTableLoadsAndIsWrittenAgainByteForByte) {
  Result<Project> p = ParseProject(kPreTableProject, "old.choros", "/d");
  ASSERT_TRUE(p.ok()) << p.error().Format();
  EXPECT_EQ(p->segmentation.period_s, 1.25);
  EXPECT_EQ(p->segmentation.distance, SegmentDistance::kLag);
  EXPECT_FALSE(p->segmentation.signal.detrend_root_orientation);
  EXPECT_EQ(p->synthesis.walk.seed, 18446744073709551615ull);
  EXPECT_EQ(p->synthesis.walk.tie_break, TieBreak::kSeededRandom);
  // The two root cutoffs stay apart.
  EXPECT_EQ(p->synthesis.stitch.root_orientation_cutoff_hz, 2.5);
  EXPECT_EQ(p->synthesis.stitch.root_translation_cutoff_hz, 1.75);
  EXPECT_EQ(p->synthesis.stitch.transition, SeamTransition::kRaisedCosine);
  ASSERT_TRUE(p->music.has_value());
  EXPECT_EQ(p->music->path, "/d/music/song.ogg");
  EXPECT_EQ(p->music->beats_per_pattern, 8);
  EXPECT_FALSE(p->music->beat_sync);
  // Written again, every key of the old file keeps its value; a setting added since may only add
  // keys (today there is none, so the text is the same byte for byte).
  const nlohmann::json before = nlohmann::json::parse(kPreTableProject);
  nlohmann::json after = nlohmann::json::parse(SerializeProject(*p, "/d"));
  const nlohmann::json added = nlohmann::json::diff(before, after);
  for (const nlohmann::json& change : added) {
    EXPECT_EQ(change["op"], "add") << change.dump();
  }
  if (added.empty()) {
    EXPECT_EQ(SerializeProject(*p, "/d"), kPreTableProject);
  }
}

}  // namespace
}  // namespace choros
