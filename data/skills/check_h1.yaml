# The learning check and the demo's training task: three clearly distinct skills of the demo
# clips (legs, right arm, neither) for Unitree H1 with its pelvis mounted in place. Labelled
# on the floating H1 (retargeting needs the root); train, roll out and match with
# --robot data/robots/h1/h1_fixed.yaml, whose references then ride on the mounted root.
robot: ../robots/h1/h1.yaml
fps: 50
clips:
  - name: march
    source: ../mocap/demo/march.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Marching
    captions: [march in place lifting the knees high, marching]
    loop: true
  - name: wave
    source: ../mocap/demo/wave.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Wave Right Hand
    captions: [wave hello with the right hand, greet someone by waving]
  - name: stand
    source: ../mocap/demo/stand.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Stand Still
    captions: [stand still, stay idle in place]
    loop: true
