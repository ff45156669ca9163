# CMU mocap, cgspeed BVH conversion (131_*.bvh naming: LeftHip/LeftKnee/LeftAnkle), 1 unit = 0.056444 m -> Unitree H1.
# Keypoints: robot link (+ offset in the link frame, m) <- source joint; weights per metre.
name: cmu_cgspeed_bvh_h1
robot: h1
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_cgspeed_bvh
root:
  position: [LeftHip, RightHip]   # the hip centre
  left: [[LeftHip, RightHip]]
  up: [Hips, Chest2]
  offset: [-0.039, 0, 0.174]   # H1's pelvis origin from its hip centre (root frame)
scale:
  source: [LeftHip, LeftKnee, LeftAnkle]
  robot: [left_hip_pitch_link, left_knee_link, left_ankle_link]
keypoints:
  - {link: left_hip_pitch_link, source: LeftHip, weight: 1.0}
  - {link: left_knee_link, source: LeftKnee, parent: LeftHip, weight: 1.0}
  - {link: left_ankle_link, source: LeftAnkle, parent: LeftKnee, weight: 1.5}
  - {link: left_ankle_link, offset: [0.12, 0, -0.045], source: LeftToe, parent: LeftAnkle, weight: 0.7}
  - {link: left_shoulder_roll_link, source: LeftShoulder, weight: 0.5}
  - {link: left_elbow_link, source: LeftElbow, parent: LeftShoulder, weight: 0.5}
  - {link: left_elbow_link, offset: [0.26, 0, -0.015], source: LeftWrist, parent: LeftElbow, weight: 0.5}
  - {link: right_hip_pitch_link, source: RightHip, weight: 1.0}
  - {link: right_knee_link, source: RightKnee, parent: RightHip, weight: 1.0}
  - {link: right_ankle_link, source: RightAnkle, parent: RightKnee, weight: 1.5}
  - {link: right_ankle_link, offset: [0.12, 0, -0.045], source: RightToe, parent: RightAnkle, weight: 0.7}
  - {link: right_shoulder_roll_link, source: RightShoulder, weight: 0.5}
  - {link: right_elbow_link, source: RightElbow, parent: RightShoulder, weight: 0.5}
  - {link: right_elbow_link, offset: [0.26, 0, -0.015], source: RightWrist, parent: RightElbow, weight: 0.5}
  - {link: torso_link, offset: [0.03, 0, 0.62], source: Head, weight: 0.3}
floor_joints: [EndSite_LeftToe, EndSite_RightToe, LeftAnkle, RightAnkle]
feet: [[LeftAnkle, LeftToe], [RightAnkle, RightToe]]   # [ankle, toe]: toes point forward (mirror gate)
