# CMU mocap, cgspeed's Daz-friendly BVH release (hip, lThigh, lShin, lFoot with the toe tip as the foot's
# End Site) -> Westwood BRUCE (legs only: the arms are not mapped). The 3dsMax-friendly release spells its
# joints as the 131_*.bvh files (cmu_cgspeed_bvh_bruce).
name: cmu_daz_bruce
robot: bruce
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_daz
root:
  position: [lThigh, rThigh]   # the hip centre
  left: [[lThigh, rThigh]]
  up: [hip, chest]
  offset: [-0.029, 0, 0.040]   # BRUCE's base origin from its hip centre (root frame)
scale:
  source: [lThigh, lShin, lFoot]
  robot: [hip_pitch_link_l, knee_pitch_link_l, ankle_pitch_link_l]
keypoints:
  - {link: hip_pitch_link_l, source: lThigh, weight: 1.0}
  - {link: knee_pitch_link_l, source: lShin, parent: lThigh, weight: 1.0}
  - {link: ankle_pitch_link_l, source: lFoot, parent: lShin, weight: 1.5}
  - {link: ankle_pitch_link_l, offset: [0.08, 0, -0.02], source: EndSite_lFoot, parent: lFoot, weight: 0.7}
  - {link: hip_pitch_link_r, source: rThigh, weight: 1.0}
  - {link: knee_pitch_link_r, source: rShin, parent: rThigh, weight: 1.0}
  - {link: ankle_pitch_link_r, source: rFoot, parent: rShin, weight: 1.5}
  - {link: ankle_pitch_link_r, offset: [0.08, 0, -0.02], source: EndSite_rFoot, parent: rFoot, weight: 0.7}
floor_joints: [EndSite_lFoot, EndSite_rFoot, lFoot, rFoot]
feet: [[lFoot, EndSite_lFoot], [rFoot, EndSite_rFoot]]   # [ankle, toe]: toes point forward (mirror gate)
