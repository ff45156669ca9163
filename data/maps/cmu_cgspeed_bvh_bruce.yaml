# CMU mocap, cgspeed BVH conversion (131_*.bvh naming), 1 unit = 0.056444 m -> Westwood BRUCE (legs only: the arms are not mapped).
name: cmu_cgspeed_bvh_bruce
robot: bruce
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_cgspeed_bvh
root:
  position: [LeftHip, RightHip]   # the hip centre
  left: [[LeftHip, RightHip]]
  up: [Hips, Chest2]
  offset: [-0.029, 0, 0.040]   # BRUCE's base origin from its hip centre (root frame)
scale:
  source: [LeftHip, LeftKnee, LeftAnkle]
  robot: [hip_pitch_link_l, knee_pitch_link_l, ankle_pitch_link_l]
keypoints:
  - {link: hip_pitch_link_l, source: LeftHip, weight: 1.0}
  - {link: knee_pitch_link_l, source: LeftKnee, parent: LeftHip, weight: 1.0}
  - {link: ankle_pitch_link_l, source: LeftAnkle, parent: LeftKnee, weight: 1.5}
  - {link: ankle_pitch_link_l, offset: [0.055, 0, -0.02], source: LeftToe, parent: LeftAnkle, weight: 0.7}
  - {link: hip_pitch_link_r, source: RightHip, weight: 1.0}
  - {link: knee_pitch_link_r, source: RightKnee, parent: RightHip, weight: 1.0}
  - {link: ankle_pitch_link_r, source: RightAnkle, parent: RightKnee, weight: 1.5}
  - {link: ankle_pitch_link_r, offset: [0.055, 0, -0.02], source: RightToe, parent: RightAnkle, weight: 0.7}
floor_joints: [EndSite_LeftToe, EndSite_RightToe, LeftAnkle, RightAnkle]
feet: [[LeftAnkle, LeftToe], [RightAnkle, RightToe]]   # [ankle, toe]: toes point forward (mirror gate)
