# CMU mocap, original ASF/AMC (lengths converted by the importer: units_m 1) -> Unitree H1.
# Keypoints: robot link (+ offset in the link frame, m) <- source joint; weights per metre.
name: cmu_asf_h1
robot: h1
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_asf
root:
  position: [lfemur, rfemur]   # the hip centre
  left: [[lfemur, rfemur]]
  up: [root, thorax]
  offset: [-0.039, 0, 0.174]   # H1's pelvis origin from its hip centre (root frame)
scale:
  source: [lfemur, ltibia, lfoot]
  robot: [left_hip_pitch_link, left_knee_link, left_ankle_link]
keypoints:
  - {link: left_hip_pitch_link, source: lfemur, weight: 1.0}
  - {link: left_knee_link, source: ltibia, parent: lfemur, weight: 1.0}
  - {link: left_ankle_link, source: lfoot, parent: ltibia, weight: 1.5}
  - {link: left_ankle_link, offset: [0.12, 0, -0.045], source: ltoes, parent: lfoot, weight: 0.7}
  - {link: left_shoulder_roll_link, source: lhumerus, weight: 0.5}
  - {link: left_elbow_link, source: lradius, parent: lhumerus, weight: 0.5}
  - {link: left_elbow_link, offset: [0.26, 0, -0.015], source: lwrist, parent: lradius, weight: 0.5}
  - {link: right_hip_pitch_link, source: rfemur, weight: 1.0}
  - {link: right_knee_link, source: rtibia, parent: rfemur, weight: 1.0}
  - {link: right_ankle_link, source: rfoot, parent: rtibia, weight: 1.5}
  - {link: right_ankle_link, offset: [0.12, 0, -0.045], source: rtoes, parent: rfoot, weight: 0.7}
  - {link: right_shoulder_roll_link, source: rhumerus, weight: 0.5}
  - {link: right_elbow_link, source: rradius, parent: rhumerus, weight: 0.5}
  - {link: right_elbow_link, offset: [0.26, 0, -0.015], source: rwrist, parent: rradius, weight: 0.5}
  - {link: torso_link, offset: [0.03, 0, 0.62], source: head, weight: 0.3}
floor_joints: [ltoes_end, rtoes_end, lfoot, rfoot]
feet: [[lfoot, ltoes], [rfoot, rtoes]]   # [ankle, toe]: toes point forward (mirror gate)
