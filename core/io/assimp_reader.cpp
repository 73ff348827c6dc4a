#include "core/io/assimp_reader.h"

#include <assimp/config.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <new>
#include <set>

#include "core/base/file_util.h"
#include "core/io/gltf_buffers.h"
#include "core/motion/rotation.h"

namespace choros {
namespace {

// Assimp documents mTicksPerSecond == 0 as "not specified"; its own code then uses 25.
constexpr double kDefaultTicksPerSecond = 25.0;
constexpr double kDefaultResampleRateHz = 30.0;
constexpr double kMaxGridRateHz = 1000.0;
// Local translations varying less than this (relative to the skeleton extent) become OFFSETs.
constexpr double kStaticTranslationTolerance = 1e-4;
constexpr EulerAxes kEulerAxes = {2, 0, 1};  // Z X Y, the CMU BVH order

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      out(r, c) = static_cast<double>(m[static_cast<unsigned>(r)][static_cast<unsigned>(c)]);
  }
  return out;
}

// The rotation nearest to `m` (polar decomposition), dropping scale and shear.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  if ((u * svd.matrixV().transpose()).determinant() < 0.0) u.col(2) = -u.col(2);
  return u * svd.matrixV().transpose();
}

struct SceneNode {
  const aiNode* node = nullptr;
  int parent = -1;
  std::vector<int> children;
};

// Scene nodes in depth-first order (parents before children).
std::vector<SceneNode> FlattenNodes(const aiNode* root) {
  std::vector<SceneNode> nodes;
  std::vector<std::pair<const aiNode*, int>> stack = {{root, -1}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(nodes.size());
    nodes.push_back({node, parent, {}});
    if (parent >= 0) nodes[static_cast<size_t>(parent)].children.push_back(index);
    for (unsigned i = node->mNumChildren; i-- > 0;) stack.push_back({node->mChildren[i], index});
  }
  return nodes;
}

template <typename Key>
std::pair<size_t, double> Bracket(const Key* keys, unsigned count, double time) {
  // Returns (i, w): interpolate keys[i] and keys[i + 1] with weight w (i + 1 clamped).
  if (count == 1 || time <= keys[0].mTime) return {0, 0.0};
  if (time >= keys[count - 1].mTime) return {count - 1, 0.0};
  const Key* upper = std::upper_bound(keys, keys + count, time,
                                      [](double t, const Key& k) { return t < k.mTime; });
  const size_t i = static_cast<size_t>(upper - keys) - 1;
  const double span = keys[i + 1].mTime - keys[i].mTime;
  return {i, span > 0.0 ? (time - keys[i].mTime) / span : 0.0};
}

// Local transform of a node at `time` (ticks): animated components from `anim`, the others from the
// node's own transformation.
Eigen::Matrix4d EvaluateLocal(const aiNode* node, const aiNodeAnim* anim, double time) {
  if (anim == nullptr) return ToEigen(node->mTransformation);
  aiVector3D scaling, position;
  aiQuaternion rotation;
  node->mTransformation.Decompose(scaling, rotation, position);
  if (anim->mNumPositionKeys > 0) {
    const auto [i, w] = Bracket(anim->mPositionKeys, anim->mNumPositionKeys, time);
    const aiVector3D& a = anim->mPositionKeys[i].mValue;
    const aiVector3D& b =
        anim->mPositionKeys[std::min<size_t>(i + 1, anim->mNumPositionKeys - 1)].mValue;
    position = a + static_cast<ai_real>(w) * (b - a);
  }
  if (anim->mNumRotationKeys > 0) {
    const auto [i, w] = Bracket(anim->mRotationKeys, anim->mNumRotationKeys, time);
    const aiQuaternion& a = anim->mRotationKeys[i].mValue;
    const aiQuaternion& b =
        anim->mRotationKeys[std::min<size_t>(i + 1, anim->mNumRotationKeys - 1)].mValue;
    aiQuaternion::Interpolate(rotation, a, b, static_cast<ai_real>(w));
  }
  if (anim->mNumScalingKeys > 0) {
    const auto [i, w] = Bracket(anim->mScalingKeys, anim->mNumScalingKeys, time);
    const aiVector3D& a = anim->mScalingKeys[i].mValue;
    const aiVector3D& b =
        anim->mScalingKeys[std::min<size_t>(i + 1, anim->mNumScalingKeys - 1)].mValue;
    scaling = a + static_cast<ai_real>(w) * (b - a);
  }
  rotation.Normalize();
  return ToEigen(aiMatrix4x4(scaling, rotation, position));
}

// Share of the progress given to Assimp's own import (parse and scene conversion); the rest goes to
// our frame-by-frame evaluation. Measured on the CMU FBX files the import is 25-70% of the load
// (55_01: 0.09 s of 0.38 s; 07_01: 0.05 s of 0.08 s).
constexpr double kImportProgressShare = 0.4;

// Forwards Assimp's import progress to a TaskContext and asks Assimp to abort once it is
// cancelled. Assimp calls it when the file read starts and ends and per post-processing step; the
// FBX, COLLADA and glTF parsers do not report in between (Assimp 5.2), and they do not poll the
// answer either, so a cancel during a parse takes effect when that parse returns.
class TaskProgressHandler final : public Assimp::ProgressHandler {
 public:
  explicit TaskProgressHandler(TaskContext task) : task_(std::move(task)) {}

  // `percentage` is a fraction in [0, 1] despite its name (Assimp's own UpdateFileRead passes
  // 0.5 * step / steps); -1 means "no estimate". Reports never go backwards.
  bool Update(float percentage = -1.F) override {
    if (std::isfinite(percentage) && percentage >= 0.0F) {
      const double fraction = std::clamp(static_cast<double>(percentage), 0.0, 1.0);
      if (fraction > reported_) {
        reported_ = fraction;
        task_.Report(fraction);
      }
    }
    cancelled_ = cancelled_ || task_.Cancelled();
    return !cancelled_;
  }
  // No post-processing is requested, so the file read is the whole import.
  void UpdateFileRead(int current_step, int step_count) override {
    Update(step_count > 0 ? static_cast<float>(current_step) / static_cast<float>(step_count)
                          : 1.F);
  }
  void UpdatePostProcess(int, int) override { Update(); }
  [[nodiscard]] bool cancelled() const { return cancelled_; }

 private:
  TaskContext task_;
  double reported_ = 0.0;
  bool cancelled_ = false;
};

// Loads a scene with Assimp; errors carry the file name and Assimp's message. `task` receives the
// import's progress; cancellation (checked before and after Assimp's read, and whenever Assimp
// reports) gives CancelledError().
Result<const aiScene*> ImportScene(Assimp::Importer& importer, const std::string& path,
                                   const TaskContext& task = {}) {
  if (Status s = CheckRegularFile(path); !s) return s.error();
  if (task.Cancelled()) return CancelledError();
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  // The importer owns (and deletes) its progress handler.
  auto* progress = new TaskProgressHandler(task);
  importer.SetProgressHandler(progress);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, 0);
  } catch (const std::bad_alloc&) {
    return MakeFileError(path, 0, 0,
                         "out of memory while Assimp read the file (damaged or too large?)");
  } catch (const std::exception& e) {
    return MakeFileError(path, 0, 0, std::string("Assimp failed: ") + e.what());
  } catch (...) {
    return MakeFileError(path, 0, 0, "Assimp failed with an unknown exception");
  }
  if (progress->cancelled() || task.Cancelled()) return CancelledError();
  if (scene == nullptr || scene->mRootNode == nullptr) {
    const std::string why = importer.GetErrorString();
    return MakeFileError(
        path, 0, 0,
        "Assimp cannot read the file: " + (why.empty() ? std::string("no scene") : why));
  }
  return scene;
}

std::string AnimationName(const aiAnimation* animation, unsigned index) {
  const std::string name = animation->mName.C_Str();
  return name.empty() ? "animation " + std::to_string(index) : name;
}

Result<unsigned> SelectAnimation(const aiScene* scene, const std::string& path,
                                 const std::string& selector) {
  if (scene->mNumAnimations == 0) {
    return MakeFileError(path, 0, 0,
                         "the file has no animation (" + std::to_string(scene->mNumMeshes) +
                             " meshes); Choros imports skeletal animations");
  }
  if (selector.empty()) return 0u;
  for (unsigned i = 0; i < scene->mNumAnimations; ++i) {
    if (selector == scene->mAnimations[i]->mName.C_Str()) return i;
  }
  unsigned index = 0;
  const auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), index);
  if (ec == std::errc() && end == selector.data() + selector.size() &&
      index < scene->mNumAnimations)
    return index;
  std::string names;
  for (unsigned i = 0; i < scene->mNumAnimations; ++i) {
    names +=
        (i ? ", " : "") + std::to_string(i) + " '" + AnimationName(scene->mAnimations[i], i) + "'";
  }
  return MakeFileError(path, 0, 0, "no animation '" + selector + "' (the file has " + names + ")");
}

// The sample times (ticks) of the clip and its frame rate.
struct TimeGrid {
  std::vector<double> ticks;
  double frame_rate_hz = 0.0;
};

// The import's memory grows with frames x joints (about 100 bytes each); a file whose key times
// span days is refused before anything is sized by them.
constexpr double kMaxJointFrames = double{1 << 24};

// Key times are stored as floats (glTF: seconds, which Assimp turns into float milliseconds), so
// a uniform grid jitters by a few float ulps: 0.002 ms at 25 s, which over 3,000 frames adds up to
// more than one frame. A time is on the grid when it lies within a thousandth of a step plus this
// multiple of its magnitude (about 3 float ulps) of its grid point.
constexpr double kFloatTimeJitter = 4e-7;

// The key times, sorted, with times closer than float jitter merged.
std::vector<double> DistinctKeyTimes(const aiAnimation* animation) {
  std::vector<double> times;
  for (unsigned c = 0; c < animation->mNumChannels; ++c) {
    const aiNodeAnim* a = animation->mChannels[c];
    for (unsigned k = 0; k < a->mNumPositionKeys; ++k) times.push_back(a->mPositionKeys[k].mTime);
    for (unsigned k = 0; k < a->mNumRotationKeys; ++k) times.push_back(a->mRotationKeys[k].mTime);
    for (unsigned k = 0; k < a->mNumScalingKeys; ++k) times.push_back(a->mScalingKeys[k].mTime);
  }
  std::sort(times.begin(), times.end());
  std::vector<double> distinct;
  for (const double t : times) {
    if (!std::isfinite(t)) continue;
    if (!distinct.empty() &&
        t - distinct.back() <= kFloatTimeJitter * std::max(std::abs(t), std::abs(distinct.front())))
      continue;
    distinct.push_back(t);
  }
  return distinct;
}

// The step (ticks) of the uniform grid the distinct key times lie on, or 0 when they lie on none.
// Keys may skip grid points. Each key's grid index is found from the previous one, with the step
// re-estimated from the first key to the last placed one (whose error shrinks with the distance),
// then the step is fitted to all of them by least squares.
double UniformStep(const std::vector<double>& times) {
  double smallest = times.back() - times.front();
  for (size_t i = 1; i < times.size(); ++i) smallest = std::min(smallest, times[i] - times[i - 1]);
  std::vector<double> index(times.size(), 0.0);
  double step = smallest;
  for (size_t i = 1; i < times.size(); ++i) {
    index[i] = index[i - 1] + std::max(1.0, std::round((times[i] - times[i - 1]) / step));
    step = (times[i] - times.front()) / index[i];
  }
  double kk = 0.0, kt = 0.0;
  for (size_t i = 1; i < times.size(); ++i) {
    kk += index[i] * index[i];
    kt += index[i] * (times[i] - times.front());
  }
  step = kt / kk;
  for (size_t i = 0; i < times.size(); ++i) {
    const double off_grid = std::abs(times[i] - (times.front() + index[i] * step));
    if (off_grid > 1e-3 * step + kFloatTimeJitter * std::abs(times[i])) return 0.0;
  }
  return step;
}

Result<TimeGrid> MakeTimeGrid(const aiAnimation* animation, double ticks_per_second,
                              double requested_rate_hz, int joints, const std::string& path,
                              std::vector<Error>& warnings) {
  const std::vector<double> times = DistinctKeyTimes(animation);
  TimeGrid grid;
  if (times.size() < 2) {
    grid.frame_rate_hz = requested_rate_hz > 0.0 ? requested_rate_hz : kDefaultResampleRateHz;
    grid.ticks = {times.empty() ? 0.0 : times.front()};
    return grid;
  }
  const double first = times.front(), span = times.back() - times.front();
  const double uniform_step = UniformStep(times);
  const bool uniform = uniform_step > 0.0 && ticks_per_second / uniform_step <= kMaxGridRateHz;
  double step_ticks = uniform_step;
  double frames = 0.0;
  if (requested_rate_hz > 0.0) {
    step_ticks = ticks_per_second / requested_rate_hz;
  } else if (!uniform) {
    step_ticks = ticks_per_second / kDefaultResampleRateHz;
  }
  if (uniform && requested_rate_hz <= 0.0) {
    frames = std::round(span / step_ticks) + 1.0;  // exact: the keys' own grid
  } else {
    frames = std::floor(span / step_ticks + 1e-6) + 1.0;
  }
  grid.frame_rate_hz = ticks_per_second / step_ticks;
  if (!(frames * joints <= kMaxJointFrames)) {
    char what[160];
    std::snprintf(what, sizeof what, "%.0f frames of %d joints (%.6g s at %.6g fps)", frames,
                  joints, span / ticks_per_second, grid.frame_rate_hz);
    return MakeFileError(path, 0, 0,
                         std::string("the animation is too long to import: ") + what +
                             "; at most " + std::to_string(static_cast<long>(kMaxJointFrames)) +
                             " joint-frames are read (check the last key times)");
  }
  if (requested_rate_hz <= 0.0 && !uniform) {
    warnings.push_back(MakeFileError(path, 0, 0,
                                     "animation keys are not on a uniform grid; resampled at " +
                                         std::to_string(static_cast<int>(kDefaultResampleRateHz)) +
                                         " fps (linear/slerp interpolation)"));
  }
  grid.ticks.resize(static_cast<size_t>(frames));
  for (size_t i = 0; i < grid.ticks.size(); ++i)
    grid.ticks[i] = first + static_cast<double>(i) * step_ticks;
  return grid;
}

// True when every key of the channel equals its first key.
bool IsMotionless(const aiNodeAnim* a) {
  for (unsigned k = 1; k < a->mNumPositionKeys; ++k) {
    if (!(a->mPositionKeys[k].mValue == a->mPositionKeys[0].mValue)) return false;
  }
  for (unsigned k = 1; k < a->mNumRotationKeys; ++k) {
    if (!(a->mRotationKeys[k].mValue == a->mRotationKeys[0].mValue)) return false;
  }
  for (unsigned k = 1; k < a->mNumScalingKeys; ++k) {
    if (!(a->mScalingKeys[k].mValue == a->mScalingKeys[0].mValue)) return false;
  }
  return true;
}

bool SubtreeHasWanted(const std::vector<SceneNode>& nodes, const std::vector<bool>& wanted,
                      int node) {
  if (wanted[static_cast<size_t>(node)]) return true;
  for (int c : nodes[static_cast<size_t>(node)].children) {
    if (SubtreeHasWanted(nodes, wanted, c)) return true;
  }
  return false;
}

std::string UniqueName(std::string name, int index, std::set<std::string>& used) {
  if (name.empty()) name = "node_" + std::to_string(index);
  std::string candidate = name;
  for (int n = 2; !used.insert(candidate).second; ++n) candidate = name + "_" + std::to_string(n);
  return candidate;
}

}  // namespace

std::vector<std::string> AssimpLoadableExtensions() { return {"fbx", "dae", "gltf", "glb"}; }

Result<AssimpSceneInfo> ReadAssimpSceneInfo(const std::string& path) {
  Assimp::Importer importer;
  Result<const aiScene*> scene = ImportScene(importer, path);
  if (!scene) return scene.error();
  AssimpSceneInfo info;
  info.node_count = static_cast<int>(FlattenNodes((*scene)->mRootNode).size());
  info.mesh_count = static_cast<int>((*scene)->mNumMeshes);
  for (unsigned i = 0; i < (*scene)->mNumAnimations; ++i) {
    const aiAnimation* a = (*scene)->mAnimations[i];
    AssimpAnimationInfo animation;
    animation.name = a->mName.C_Str();
    animation.ticks_per_second = a->mTicksPerSecond;
    const double tps = a->mTicksPerSecond > 0.0 ? a->mTicksPerSecond : kDefaultTicksPerSecond;
    animation.duration_s = a->mDuration / tps;
    animation.channel_count = static_cast<int>(a->mNumChannels);
    info.animations.push_back(std::move(animation));
  }
  return info;
}

Result<AssimpReadResult> ReadAssimpFile(const std::string& path, const AssimpReadOptions& options) {
  if (!(std::isfinite(options.frame_rate_hz) && options.frame_rate_hz >= 0.0)) {
    return MakeFileError(path, 0, 0, "the resampling frame rate must be a finite number >= 0");
  }
  // A .bin from another write would be imported as the wrong numbers without a complaint.
  if (FileExtension(path) == "gltf") {
    if (Status s = CheckGltfBuffers(path); !s) return s.error();
  }
  Assimp::Importer importer;
  Result<const aiScene*> imported =
      ImportScene(importer, path, options.task.Sub(0.0, kImportProgressShare));
  if (!imported) return imported.error();
  const aiScene* scene = *imported;
  Result<unsigned> selected = SelectAnimation(scene, path, options.animation);
  if (!selected) return selected.error();
  const aiAnimation* animation = scene->mAnimations[*selected];
  AssimpReadResult result;

  try {
    const std::vector<SceneNode> nodes = FlattenNodes(scene->mRootNode);
    std::map<std::string, int> by_name;
    for (size_t i = 0; i < nodes.size(); ++i)
      by_name.emplace(nodes[i].node->mName.C_Str(), static_cast<int>(i));
    std::vector<const aiNodeAnim*> node_anim(nodes.size(), nullptr);
    std::vector<bool> wanted(nodes.size(), false), bone(nodes.size(), false);
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
      const aiNodeAnim* a = animation->mChannels[c];
      const auto it = by_name.find(a->mNodeName.C_Str());
      if (it == by_name.end()) {
        result.warnings.push_back(
            MakeFileError(path, 0, 0,
                          std::string("animation channel for unknown node '") +
                              a->mNodeName.C_Str() + "' ignored"));
        continue;
      }
      node_anim[static_cast<size_t>(it->second)] = a;
      wanted[static_cast<size_t>(it->second)] = true;
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b) {
        const auto it = by_name.find(scene->mMeshes[m]->mBones[b]->mName.C_Str());
        if (it == by_name.end()) continue;
        wanted[static_cast<size_t>(it->second)] = true;
        bone[static_cast<size_t>(it->second)] = true;
      }
    }
    // Lowest common ancestor of the wanted nodes.
    int root = -1;
    auto depth = [&](int n) {
      int d = 0;
      for (; nodes[static_cast<size_t>(n)].parent >= 0; n = nodes[static_cast<size_t>(n)].parent)
        ++d;
      return d;
    };
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (!wanted[i]) continue;
      if (root < 0) {
        root = static_cast<int>(i);
        continue;
      }
      int a = root, b = static_cast<int>(i);
      int da = depth(a), db = depth(b);
      for (; da > db; --da) a = nodes[static_cast<size_t>(a)].parent;
      for (; db > da; --db) b = nodes[static_cast<size_t>(b)].parent;
      while (a != b) {
        a = nodes[static_cast<size_t>(a)].parent;
        b = nodes[static_cast<size_t>(b)].parent;
      }
      root = a;
    }
    // An animated but motionless root with a single animated-or-bone path below it (the FBX
    // armature node above Hips) is baked into its child, so the skeleton starts at the real root
    // joint.
    while (root >= 0) {
      const aiNodeAnim* a = node_anim[static_cast<size_t>(root)];
      if ((a != nullptr && !IsMotionless(a)) || bone[static_cast<size_t>(root)]) break;
      int next = -1, branches = 0;
      for (int c : nodes[static_cast<size_t>(root)].children) {
        if (SubtreeHasWanted(nodes, wanted, c)) {
          next = c;
          ++branches;
        }
      }
      if (branches != 1) break;
      root = next;
    }
    if (root < 0) {
      return MakeFileError(path, 0, 0,
                           "animation '" + AnimationName(animation, *selected) +
                               "' animates no node of the scene; no skeleton to import");
    }
    // Included joints: wanted nodes and their ancestors up to the root; then End Sites.
    std::vector<bool> included(nodes.size(), false);
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (!wanted[i]) continue;
      for (int n = static_cast<int>(i); n >= 0 && !included[static_cast<size_t>(n)];
           n = nodes[static_cast<size_t>(n)].parent) {
        included[static_cast<size_t>(n)] = true;
        if (n == root) break;
      }
    }
    // End Sites: childless mesh-less nodes hanging from included nodes, and included leaves that
    // are not animated (e.g. skin joints at finger tips); neither needs channels.
    std::vector<bool> end_site(nodes.size(), false);
    for (size_t i = 0; i < nodes.size(); ++i) {
      const SceneNode& n = nodes[i];
      if (!included[i] && n.parent >= 0 && included[static_cast<size_t>(n.parent)] &&
          n.children.empty() && n.node->mNumMeshes == 0) {
        end_site[i] = true;
      }
    }
    for (size_t i = 0; i < nodes.size(); ++i) {
      const SceneNode& n = nodes[i];
      if (!included[i] || static_cast<int>(i) == root || node_anim[i] != nullptr ||
          n.node->mNumMeshes > 0)
        continue;
      const bool leaf = std::none_of(n.children.begin(), n.children.end(), [&](int c) {
        return included[static_cast<size_t>(c)] || end_site[static_cast<size_t>(c)];
      });
      if (leaf) {
        end_site[i] = true;
        included[i] = false;
      }
    }
    // Joints in depth-first order from the root (node order is already depth-first).
    Skeleton skeleton;
    std::vector<int> joint_node;
    std::vector<int> node_joint(nodes.size(), -1);
    std::set<std::string> used_names;
    for (size_t i = static_cast<size_t>(root); i < nodes.size(); ++i) {
      if (!included[i] && !end_site[i]) continue;
      Joint joint;
      joint.parent =
          static_cast<int>(i) == root ? -1 : node_joint[static_cast<size_t>(nodes[i].parent)];
      if (static_cast<int>(i) != root && joint.parent < 0) continue;  // outside the root's subtree
      joint.name = UniqueName(nodes[i].node->mName.C_Str(), static_cast<int>(i), used_names);
      joint.end_site = end_site[i];
      node_joint[i] = skeleton.joint_count();
      joint_node.push_back(static_cast<int>(i));
      skeleton.joints.push_back(std::move(joint));
    }
    if (skeleton.animated_joint_count() < 2) {
      return MakeFileError(path, 0, 0,
                           "animation '" + AnimationName(animation, *selected) +
                               "' moves a single node, not a skeleton");
    }

    double ticks_per_second = animation->mTicksPerSecond;
    if (!(ticks_per_second > 0.0)) {
      ticks_per_second = kDefaultTicksPerSecond;
      result.warnings.push_back(MakeFileError(
          path, 0, 0,
          "the animation does not state its ticks per second; assuming 25 (Assimp's default)"));
    }
    Result<TimeGrid> made = MakeTimeGrid(animation, ticks_per_second, options.frame_rate_hz,
                                         skeleton.joint_count(), path, result.warnings);
    if (!made) return made.error();
    const TimeGrid& grid = *made;
    const Eigen::Index frames = static_cast<Eigen::Index>(grid.ticks.size());
    const int joints = skeleton.joint_count();

    // Pass over the frames: world transforms by Assimp's rules, then local rotation/translation.
    Eigen::MatrixXd euler(frames, 3 * joints), translation(frames, 3 * joints);
    std::vector<Eigen::Matrix4d> world(nodes.size());
    std::vector<Eigen::Matrix3d> world_rotation(static_cast<size_t>(joints));
    bool non_uniform_scale = false;
    for (Eigen::Index f = 0; f < frames; ++f) {
      if (options.task.Cancelled()) return CancelledError();
      const double time = grid.ticks[static_cast<size_t>(f)];
      for (size_t i = 0; i < nodes.size(); ++i) {
        const Eigen::Matrix4d local = EvaluateLocal(nodes[i].node, node_anim[i], time);
        world[i] = nodes[i].parent < 0
                       ? local
                       : Eigen::Matrix4d(world[static_cast<size_t>(nodes[i].parent)] * local);
      }
      for (int j = 0; j < joints; ++j) {
        const Eigen::Matrix4d& w = world[static_cast<size_t>(joint_node[static_cast<size_t>(j)])];
        const Eigen::Matrix3d linear = w.topLeftCorner<3, 3>();
        world_rotation[static_cast<size_t>(j)] = NearestRotation(linear);
        if (f == 0 && !non_uniform_scale) {
          const Eigen::Vector3d norms = linear.colwise().norm();
          non_uniform_scale = norms.maxCoeff() > norms.minCoeff() * (1.0 + 1e-4);
        }
        const int parent = skeleton.joints[static_cast<size_t>(j)].parent;
        Eigen::Matrix3d local_rotation = world_rotation[static_cast<size_t>(j)];
        Eigen::Vector3d local_translation = w.block<3, 1>(0, 3);
        if (parent >= 0) {
          const Eigen::Matrix3d& parent_rotation = world_rotation[static_cast<size_t>(parent)];
          const Eigen::Vector3d parent_position =
              world[static_cast<size_t>(joint_node[static_cast<size_t>(parent)])].block<3, 1>(0, 3);
          local_rotation = parent_rotation.transpose() * world_rotation[static_cast<size_t>(j)];
          local_translation = parent_rotation.transpose() * (local_translation - parent_position);
        }
        const Eigen::Vector3d near =
            f > 0 ? Eigen::Vector3d(euler.block<1, 3>(f - 1, 3 * j).transpose())
                  : Eigen::Vector3d::Zero();
        euler.block<1, 3>(f, 3 * j) = MatrixToEuler(kEulerAxes, local_rotation, near).transpose();
        translation.block<1, 3>(f, 3 * j) = local_translation.transpose();
      }
      if (f % 256 == 0) {
        options.task.Report(kImportProgressShare + (1.0 - kImportProgressShare) *
                                                       static_cast<double>(f) /
                                                       static_cast<double>(frames));
      }
    }
    if (non_uniform_scale) {
      result.warnings.push_back(MakeFileError(
          path, 0, 0, "the skeleton has non-uniform scale; only joint positions are kept exactly"));
    }

    // Offsets from the first frame; position channels where the local translation moves.
    for (int j = 0; j < joints; ++j) {
      skeleton.joints[static_cast<size_t>(j)].offset =
          translation.block<1, 3>(0, 3 * j).transpose();
    }
    const double extent = std::max(RestPoseExtent(skeleton), 1e-9);
    using C = Channel;
    for (int j = 0; j < joints; ++j) {
      Joint& joint = skeleton.joints[static_cast<size_t>(j)];
      if (joint.end_site) continue;
      double largest_motion = 0.0;
      for (Eigen::Index f = 1; f < frames; ++f) {
        for (int k = 0; k < 3; ++k) {
          largest_motion = std::max(
              largest_motion, std::abs(translation(f, 3 * j + k) - translation(0, 3 * j + k)));
        }
      }
      const bool moves = joint.parent < 0 || largest_motion > kStaticTranslationTolerance * extent;
      if (moves) joint.channels = {C::kXposition, C::kYposition, C::kZposition};
      joint.channels.insert(joint.channels.end(), {C::kZrotation, C::kXrotation, C::kYrotation});
    }
    skeleton.AssignChannelColumns();

    Clip& clip = result.clip;
    clip.skeleton = std::move(skeleton);
    clip.frame_rate_hz = grid.frame_rate_hz;
    clip.name = AnimationName(animation, *selected);
    clip.values.resize(frames, clip.skeleton.channel_count());
    for (int j = 0; j < joints; ++j) {
      const Joint& joint = clip.skeleton.joints[static_cast<size_t>(j)];
      if (joint.end_site) continue;
      int column = joint.first_channel;
      if (joint.channels.size() == 6) {
        clip.values.middleCols(column, 3) = translation.middleCols(3 * j, 3);
        column += 3;
      }
      clip.values.middleCols(column, 3) = euler.middleCols(3 * j, 3);
    }
    if (Status s = clip.Validate(); !s)
      return MakeFileError(path, 0, 0, "imported clip is invalid: " + s.error().message);
  } catch (const std::bad_alloc&) {
    return MakeFileError(path, 0, 0, "out of memory while converting the animation to a clip");
  } catch (const std::exception& e) {
    return MakeFileError(path, 0, 0, std::string("import failed: ") + e.what());
  }
  options.task.Report(1.0);
  return result;
}

}  // namespace choros
