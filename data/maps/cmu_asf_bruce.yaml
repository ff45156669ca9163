# CMU mocap, original ASF/AMC -> Westwood BRUCE (legs only: the arms are not mapped).
name: cmu_asf_bruce
robot: bruce
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_asf
root:
  position: [lfemur, rfemur]   # the hip centre
  left: [[lfemur, rfemur]]
  up: [root, thorax]
  offset: [-0.029, 0, 0.040]   # BRUCE's base origin from its hip centre (root frame)
scale:
  source: [lfemur, ltibia, lfoot]
  robot: [hip_pitch_link_l, knee_pitch_link_l, ankle_pitch_link_l]
keypoints:
  - {link: hip_pitch_link_l, source: lfemur, weight: 1.0}
  - {link: knee_pitch_link_l, source: ltibia, parent: lfemur, weight: 1.0}
  - {link: ankle_pitch_link_l, source: lfoot, parent: ltibia, weight: 1.5}
  - {link: ankle_pitch_link_l, offset: [0.055, 0, -0.02], source: ltoes, parent: lfoot, weight: 0.7}
  - {link: hip_pitch_link_r, source: rfemur, weight: 1.0}
  - {link: knee_pitch_link_r, source: rtibia, parent: rfemur, weight: 1.0}
  - {link: ankle_pitch_link_r, source: rfoot, parent: rtibia, weight: 1.5}
  - {link: ankle_pitch_link_r, offset: [0.055, 0, -0.02], source: rtoes, parent: rfoot, weight: 0.7}
floor_joints: [ltoes_end, rtoes_end, lfoot, rfoot]
feet: [[lfoot, ltoes], [rfoot, rtoes]]   # [ankle, toe]: toes point forward (mirror gate)
