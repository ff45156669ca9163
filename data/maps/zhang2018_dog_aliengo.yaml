# Dog mocap of Zhang et al. 2018 (MANN; BVH in centimetres) -> Unitree AlienGo, after Peng et al.
# 2020: root from the hips and shoulders, each toe at the robot's hip plus the dog's hip-to-toe vector.
name: zhang2018_dog_aliengo
robot: aliengo
method: quadruped
source:   # units and up axis found from the data (motion/source_frame.h)
  skeleton: zhang2018_dog
  forward_axis: '+x'   # the rest pose is a T-pose (legs along +x): the data cannot say
root:
  position: [LeftUpLeg, RightUpLeg, LeftArm, RightArm]
  left: [[LeftUpLeg, RightUpLeg], [LeftArm, RightArm]]
  forward: [Hips, Neck]
  offset: [0, 0, 0]
# Peng et al. use 0.825 for Laikago, whose legs (0.25 m + 0.25 m) match AlienGo's; the body-length
# ratio (1.07) would leave the legs straight and the trunk 12 cm too high.
scale: 0.825
legs:
  - {toe_link: FR_foot, hip_link: FR_thigh, source_toe: EndSite_RightHand, source_hip: RightArm}
  - {toe_link: FL_foot, hip_link: FL_thigh, source_toe: EndSite_LeftHand, source_hip: LeftArm}
  - {toe_link: RR_foot, hip_link: RR_thigh, source_toe: EndSite_RightFoot, source_hip: RightUpLeg}
  - {toe_link: RL_foot, hip_link: RL_thigh, source_toe: EndSite_LeftFoot, source_hip: LeftUpLeg}
floor_joints: [EndSite_RightHand, EndSite_LeftHand, EndSite_RightFoot, EndSite_LeftFoot]
