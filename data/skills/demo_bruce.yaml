# The demo task on BRUCE (legs only): the leg skills of the demo clips.
robot: ../robots/bruce/bruce.yaml
fps: 50
clips:
  - {name: walk, source: ../mocap/demo/walk.bvh, map: ../maps/cmu_cgspeed_bvh_bruce.yaml, start: 1.0,
     label: Walk Forward, captions: [walk forward], loop: true}
  - {name: march, source: ../mocap/demo/march.bvh, map: ../maps/cmu_cgspeed_bvh_bruce.yaml,
     label: Marching, captions: [march in place lifting the knees high], loop: true}
  - {name: stand, source: ../mocap/demo/stand.bvh, map: ../maps/cmu_cgspeed_bvh_bruce.yaml,
     label: Stand Still, captions: [stand still], loop: true}
  - {name: turn, source: ../mocap/demo/turn.bvh, map: ../maps/cmu_cgspeed_bvh_bruce.yaml,
     label: Turn Left in Place, captions: [turn left in place]}
