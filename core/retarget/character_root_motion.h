// Root motion on a character's own root bone (RootMotion::kRootBone for a dance retargeted onto a
// character, the Unreal / Unity convention): a character whose root joint is a bone above its hips
// (the KayKit Knight's `root` at the floor; Mixamo and Unreal rigs have one too) gets the hips'
// horizontal travel and heading on that root, and the hips carry the rest (height, lean and sway
// relative to the root). Forward kinematics give every joint the world position it had.
//
// For every frame, with "turn" the rotation about the up axis by the hips' heading change since the
// rest pose (Heading of the hips' world rotation times the inverse of their rest world rotation):
//  - the root's position: the hips' position plus the turned rest vector from the hips to the
//    root, at the root's rest height;
//  - the root's rotation: turn times its rest world rotation;
//  - the joints between the root and the hips keep their local channels; the hips' position and
//    rotation channels are solved so that the hips keep their world transform.
// Other children of the root (IK targets, control bones) follow the root, as engines expect.
#pragma once

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/retarget/character.h"

namespace choros {

// Whether `character` has a root bone to carry the root motion; the error names the file (a
// character whose hips are its root, such as CesiumMan; one whose hips cannot be found).
Status CheckCharacterRootBone(const Character& character);

// `clip`: a clip on CharacterClipSkeleton(character, {hips}) (what Retarget returns). Errors name
// the character's file: no root bone (CheckCharacterRootBone), a clip of another skeleton.
Result<Clip> CarryRootMotionOnCharacterRoot(const Character& character, const Clip& clip);

}  // namespace choros
