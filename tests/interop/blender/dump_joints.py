"""Imports a .glb/.gltf, .fbx or .bvh into an empty Blender scene and dumps world joint positions.

Run: blender -b --factory-startup --python dump_joints.py -- IN OUT.json FPS FRAME [FRAME ...]
FPS is the file's exact frame rate; the scene gets round(FPS). FRAME values are 0-based frames of
the file; they map to Blender frame FRAME + 1 for BVH (first data line = frame 1, one line per
frame) and, for glTF, to time FRAME / FPS times the scene's integer fps (what the importer uses),
evaluated with a subframe when FPS is not an integer; for FBX likewise, plus 1 (the importer's
start frame). OUT.json gets
  {"armatures": n, "frame_range": [start, end], "bones": {name: {"head": [..] per sample,
   "tail": [..] per sample, "children": k}},
   "meshes": {name: {"armature": name of its Armature modifier's object or null,
   "vertex_groups": n, "vertices": [[[x, y, z] per vertex] per sample]}}}
in Blender world space (Z up); mesh vertices as the modifiers deform them. The C++ tests compare
them with our forward kinematics and skinning.
"""
import builtins
import json
import math
import sys

import bpy


def patch_numpy_aliases():
    # Blender 3.4's glTF importer uses np.bool, removed in NumPy 1.24 (Debian 12 ships 1.24).
    import numpy
    for name, alias in (("bool", bool), ("int", int), ("float", float), ("object", object)):
        if name not in numpy.__dict__:
            setattr(numpy, name, alias)


def main():
    patch_numpy_aliases()
    argv = sys.argv[sys.argv.index("--") + 1:]
    path, out_path, exact_fps = argv[0], argv[1], float(argv[2])
    fps = int(round(exact_fps))
    frames = [int(f) for f in argv[3:]]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = fps
    scene.render.fps_base = 1
    if path.lower().endswith(".bvh"):
        import io_anim_bvh.import_bvh as ib
        # Blender 3.4's importer opens files with mode 'rU', invalid on Python 3.11.
        ib.open = lambda p, m="r", *a, **k: builtins.open(p, m.replace("U", ""), *a, **k)
        bpy.ops.import_anim.bvh(filepath=path, frame_start=1, use_fps_scale=False,
                                update_scene_fps=False, update_scene_duration=True,
                                rotate_mode="NATIVE")
        to_blender = lambda f: f + 1.0
    elif path.lower().endswith(".fbx"):
        bpy.ops.import_scene.fbx(filepath=path)
        to_blender = lambda f: f / exact_fps * fps + 1.0
    else:
        bpy.ops.import_scene.gltf(filepath=path, bone_heuristic="BLENDER",
                                  guess_original_bind_pose=False)
        to_blender = lambda f: f / exact_fps * fps
    armatures = [o for o in scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in scene.objects if o.type == "MESH"]
    result = {"armatures": len(armatures), "bones": {}, "frame_range": None, "meshes": {}}
    for mesh in meshes:
        modifier = next((m for m in mesh.modifiers if m.type == "ARMATURE"), None)
        result["meshes"][mesh.name] = {
            "armature": modifier.object.name if modifier and modifier.object else None,
            "vertex_groups": len(mesh.vertex_groups), "vertices": []}
    if armatures:
        arm = armatures[0]
        action = arm.animation_data.action if arm.animation_data else None
        if action is not None:
            result["frame_range"] = [action.frame_range[0], action.frame_range[1]]
        bones = {pb.name: {"head": [], "tail": [], "children": len(pb.children)} for pb in arm.pose.bones}
        for frame in frames:
            blender_frame = to_blender(frame)
            whole = math.floor(blender_frame + 1e-9)
            scene.frame_set(int(whole), subframe=max(0.0, blender_frame - whole))
            for pb in arm.pose.bones:
                bones[pb.name]["head"].append(list(arm.matrix_world @ pb.head))
                bones[pb.name]["tail"].append(list(arm.matrix_world @ pb.tail))
            if path.lower().endswith(".fbx"):
                depsgraph = bpy.context.evaluated_depsgraph_get()
                for mesh in meshes:
                    evaluated = mesh.evaluated_get(depsgraph)
                    data = evaluated.to_mesh()
                    result["meshes"][mesh.name]["vertices"].append(
                        [list(evaluated.matrix_world @ v.co) for v in data.vertices])
                    evaluated.to_mesh_clear()
        result["bones"] = bones
    with open(out_path, "w") as f:
        json.dump(result, f)


try:
    main()
except Exception as error:  # report and exit non-zero so the C++ test fails with the reason
    import traceback
    traceback.print_exc()
    sys.exit(1)
sys.exit(0)
