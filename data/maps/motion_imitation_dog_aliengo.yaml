# motion_imitation keypoint files of the same dog (dog_*_joint_pos.txt: 27 keypoints a frame,
# metres, Y up, 60 fps) -> Unitree AlienGo, as Peng et al. 2020 and AMP_for_hardware do it.
# Keypoints used: kp0 pelvis, kp3 neck; shoulders kp6 (left) kp11 (right), hips kp16 (left)
# kp20 (right); toes kp10 (left front) kp15 (right front) kp19 (left rear) kp23 (right rear).
name: motion_imitation_dog_aliengo
robot: aliengo
method: quadruped
source:   # units and up axis found from the data (motion/source_frame.h)
  skeleton: motion_imitation_dog
  forward_axis: '+x'   # keypoint files have no rest pose; frame 0 says where the dog starts, not the file's axes
  amc_fps: 60
root:
  position: [kp0, kp3]
  left: [[kp6, kp11], [kp16, kp20]]
  forward: [kp0, kp3]
  offset: [0, 0, 0]
# Peng et al. use 0.825 for Laikago, whose legs (0.25 m + 0.25 m) match AlienGo's; the body-length
# ratio (1.07) would leave the legs straight and the trunk 12 cm too high.
scale: 0.825
legs:
  - {toe_link: FR_foot, hip_link: FR_thigh, source_toe: kp15, source_hip: kp11}
  - {toe_link: FL_foot, hip_link: FL_thigh, source_toe: kp10, source_hip: kp6}
  - {toe_link: RR_foot, hip_link: RR_thigh, source_toe: kp23, source_hip: kp20}
  - {toe_link: RL_foot, hip_link: RL_thigh, source_toe: kp19, source_hip: kp16}
floor_joints: [kp10, kp15, kp19, kp23]
