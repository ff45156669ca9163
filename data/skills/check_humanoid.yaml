# The humanoid learning check (make learning-check-humanoid): six skills on BRUCE with a floating
# base, as the paper's H-Locomotion, from real CMU motion capture in ../shared/data/mocap/cmu
# ({data_dir} is ../shared/data: csi-label --data_dir). Two conversions of the CMU library are
# mixed on purpose: the FBX exports (map cmu_fbx_bruce) and the iClone BVH conversions of the
# AMC originals (map character_creator_bruce). Crops were chosen from the clips' root rates on
# BRUCE (forward / lateral m/s and yaw rad/s in the heading frame, 1 s windows):
#   Walk Forward   07_01 whole (0.67 m/s), 002_01 whole (0.54)
#   Run            002_03 whole (1.24 m/s, flight phases), 09_11 whole (1.67)
#   Walk Backward  006_06 whole (-0.54 m/s)
#   Sidestep       006_08 whole (+0.53 m/s to the left)
#   Turn Left      006_10 2-7.5 s: turning on the spot, 1.0 rad/s, forward < 0.05 m/s. Its steps
#                  lift the feet 3-4 cm on a human, 1.5-2.5 cm at BRUCE's scale (0.42): under the
#                  retargeting's default contact height (3 cm) they were held on the floor and the
#                  feet slid round at 0.3-0.5 m/s, which no policy can follow under friction; the
#                  clip's contact_height of 1 cm keeps the steps (docs/learning.md)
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
  - {name: sidestep_006_08, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/006_08.bvh', map: ../maps/character_creator_bruce.yaml, loop: true,
     label: Sidestep Left, captions: [sidestep to the left, walk sideways to the left]}
  - {name: turn_006_10, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/006_10.bvh', map: ../maps/character_creator_bruce.yaml, start: 2.0, end: 7.5, loop: true, contact_height: 0.01,
     label: Turn Left in Place, captions: [turn left in place, rotate left on the spot]}
  - {name: stand_002_04, source: '{data_dir}/mocap/cmu/bvh_iclone_rig/002_04.bvh', map: ../maps/character_creator_bruce.yaml, start: 2.4, end: 4.0, loop: true,
     label: Stand Still, captions: [stand still, stand]}
