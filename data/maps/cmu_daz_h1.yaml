# CMU mocap, cgspeed's Daz-friendly BVH release (hip, abdomen, chest, lButtock, lThigh, lShin, lFoot with the
# toe tip as the foot's End Site, lCollar, lShldr, lForeArm, lHand) -> Unitree H1. The 3dsMax-friendly release
# spells its joints as the 131_*.bvh files (LeftHip, LeftKnee, ...: cmu_cgspeed_bvh_h1).
# Keypoints: robot link (+ offset in the link frame, m) <- source joint; weights per metre.
name: cmu_daz_h1
robot: h1
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_daz
root:
  position: [lThigh, rThigh]   # the hip centre
  left: [[lThigh, rThigh]]
  up: [hip, chest]
  offset: [-0.039, 0, 0.174]   # H1's pelvis origin from its hip centre (root frame)
scale:
  source: [lThigh, lShin, lFoot]
  robot: [left_hip_pitch_link, left_knee_link, left_ankle_link]
keypoints:
  - {link: left_hip_pitch_link, source: lThigh, weight: 1.0}
  - {link: left_knee_link, source: lShin, parent: lThigh, weight: 1.0}
  - {link: left_ankle_link, source: lFoot, parent: lShin, weight: 1.5}
  - {link: left_ankle_link, offset: [0.18, 0, -0.045], source: EndSite_lFoot, parent: lFoot, weight: 0.7}
  - {link: left_shoulder_roll_link, source: lShldr, weight: 0.5}
  - {link: left_elbow_link, source: lForeArm, parent: lShldr, weight: 0.5}
  - {link: left_elbow_link, offset: [0.26, 0, -0.015], source: lHand, parent: lForeArm, weight: 0.5}
  - {link: right_hip_pitch_link, source: rThigh, weight: 1.0}
  - {link: right_knee_link, source: rShin, parent: rThigh, weight: 1.0}
  - {link: right_ankle_link, source: rFoot, parent: rShin, weight: 1.5}
  - {link: right_ankle_link, offset: [0.18, 0, -0.045], source: EndSite_rFoot, parent: rFoot, weight: 0.7}
  - {link: right_shoulder_roll_link, source: rShldr, weight: 0.5}
  - {link: right_elbow_link, source: rForeArm, parent: rShldr, weight: 0.5}
  - {link: right_elbow_link, offset: [0.26, 0, -0.015], source: rHand, parent: rForeArm, weight: 0.5}
  - {link: torso_link, offset: [0.03, 0, 0.62], source: head, weight: 0.3}
floor_joints: [EndSite_lFoot, EndSite_rFoot, lFoot, rFoot]
feet: [[lFoot, EndSite_lFoot], [rFoot, EndSite_rFoot]]   # [ankle, toe]: toes point forward (mirror gate)
