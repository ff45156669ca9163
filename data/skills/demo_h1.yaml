# The demo task on Unitree H1: the shipped demo clips (scripts/make_demo_mocap.py), retargeted
# on the fly. The wave is also mirrored into a left-hand wave under its own label.
robot: ../robots/h1/h1.yaml
fps: 50
clips:
  - name: walk
    source: ../mocap/demo/walk.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    start: 1.0
    label: Walk Forward
    captions: [walk forward, walking ahead at a steady pace]
    loop: true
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
    mirror:
      label: Wave Left Hand
      captions: [wave hello with the left hand]
  - name: stand
    source: ../mocap/demo/stand.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Stand Still
    captions: [stand still, stay idle in place]
    loop: true
  - name: turn
    source: ../mocap/demo/turn.bvh
    map: ../maps/cmu_cgspeed_bvh_h1.yaml
    label: Turn Left in Place
    captions: [turn left in place, rotate on the spot]
