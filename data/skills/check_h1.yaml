# The learning check and the demo's training task: three clearly distinct skills of the demo
# clips for Unitree H1 with its pelvis mounted in place: wave with the right hand, wave with
# the left (the mirrored clip), stand still. Labelled on the floating H1 (retargeting needs the
# root); train, roll out and match with --robot data/robots/h1/h1_fixed.yaml, whose
# references then ride on the mounted root. (Marching was tried as the third skill: the
# policy had not found the leg motion after 1.6M steps, the budget here.)
robot: ../robots/h1/h1.yaml
fps: 50
clips:
  - name: wave
    source: ../mocap/demo/wave.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Wave Right Hand
    captions: [wave hello with the right hand, greet someone by waving the right arm]
    mirror:
      label: Wave Left Hand
      captions: [wave hello with the left hand, greet someone by waving the left arm]
  - name: stand
    source: ../mocap/demo/stand.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Stand Still
    captions: [stand still, stay idle in place]
    loop: true
