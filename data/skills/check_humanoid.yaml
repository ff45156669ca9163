# The humanoid learning check (make learning-check-humanoid): six skills on BRUCE with a floating
# base, as the paper's H-Locomotion, from real CMU motion capture in ../shared/data/mocap/cmu
# ({data_dir} is ../shared/data: csi-label --data_dir). Two conversions of the CMU library are
# mixed on purpose: the FBX exports (map cmu_fbx_bruce) and the iClone BVH conversions of the
# AMC originals (map character_creator_bruce). Crops were chosen from the clips' root rates on
# BRUCE (forward / lateral m/s and yaw rad/s in the heading frame, 1 s windows):
#   Walk Forward   07_01 whole (0.67 m/s), 002_01 whole (0.54)
#   Run            002_03 whole (1.24 m/s, flight phases), 09_11 whole (1.67)
#   Walk Backward  006_06 whole (-0.54 m/s)
#   Sidestep Left  006_08 0.14-0.94 s (+0.38 m/s to the left); Sidestep Right its mirror image.
#                  One stepping stride (left stance, right stance, both feet down at each end):
#                  after its first second the clip is a sideways skip with flight phases (17 % of
#                  the whole clip's frames airborne, +0.53 m/s), where seeds 14-16's falls came
#                  from (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md); the crop has none airborne. Since seed 17.
#   No turn: the only turns in ../shared/data are pivots. 006_10 (2-7.5 s, 1.15 rad/s) keeps both
#                  feet down in 89 % of its frames and turns the line between them 68 % of the
#                  way while both are down, the stance feet sliding at 0.07-0.08 m/s; stepping
#                  alone gives 0.37 rad/s, what seeds 10-13 learned (0.03-0.57 of 1.15). 006_11
#                  pivots the same way, 01_01 turns round on planted feet between jumps, 005_02 is
#                  a dance spin (2 pi in 1.3 s), 131_03 a hopping turn, 131_01 changes direction
#                  while walking (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md, "Why the humanoid check has no turn"). A
#                  stepping turn in place (CMU 69_16-69_19) would bring it back.
#   Stand Still    002_04 2.4-4.0 s: the quiet stand after the jumps (|v| < 0.06, |yaw| < 0.05)
robot: ../robots/bruce/bruce.yaml
fps: 50
clips:
  - {name: walk_07_01, source: '{data_dir}/mocap/cmu/fbx/07_01_cmu.fbx', map: ../maps/cmu_fbx_bruce.yaml, loop: true,
     label: Walk Forward, captions: [walk forward, walk straight ahead]}
  - {name: walk_002_01, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/002_01.bvh', map: ../maps/character_creator_bruce.yaml, loop: true,
     label: Walk Forward, captions: [walk forward, walk straight ahead]}
  - {name: run_002_03, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/002_03.bvh', map: ../maps/character_creator_bruce.yaml, loop: true,
     label: Run, captions: [run, jog forward]}
  - {name: run_09_11, source: '{data_dir}/mocap/cmu/fbx/09_11_cmu.fbx', map: ../maps/cmu_fbx_bruce.yaml, loop: true,
     label: Run, captions: [run, jog forward]}
  - {name: backward_006_06, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/006_06.bvh', map: ../maps/character_creator_bruce.yaml, loop: true,
     label: Walk Backward, captions: [walk backward, step back]}
  - {name: sidestep_006_08, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/006_08.bvh', map: ../maps/character_creator_bruce.yaml, start: 0.14, end: 0.94, loop: true,
     label: Sidestep Left, captions: [sidestep to the left, walk sideways to the left],
     mirror: {label: Sidestep Right, captions: [sidestep to the right, walk sideways to the right]}}
  - {name: stand_002_04, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/002_04.bvh', map: ../maps/character_creator_bruce.yaml, start: 2.4, end: 4.0, loop: true,
     label: Stand Still, captions: [stand still, stand]}
