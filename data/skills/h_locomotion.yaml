# H-Locomotion: versatile locomotion on BRUCE, 10 skills
# Sources are the CMU ASF/AMC originals (mocap.cs.cmu.edu, all_asfamc.zip), expected under
# {data_dir}/cmu/subjects/SS/SS_TT.amc with SS.asf beside them (make data, or --data_dir).
# Trials and crops are our choice, matched to the durations of the paper's appendix table;
# the table's duration is the crop length.
robot: ../robots/bruce/bruce.yaml
fps: 50
clips:
  - {name: walk_forward, source: '{data_dir}/cmu/subjects/07/07_01.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.00, end: 2.55,
     label: Walk Forward, captions: [walk forward, walk straight ahead, walk normally at an ordinary pace]}
  - {name: walk_backward, source: '{data_dir}/cmu/subjects/69/69_39.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 2.82,
     label: Walk Backward, captions: [walk backward, step back]}
  - {name: walk_rightward, source: '{data_dir}/cmu/subjects/69/69_59.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 2.82,
     label: Walk Rightward, captions: [walk sideways to the right, sidestep to the right]}
  - {name: walk_leftward, source: '{data_dir}/cmu/subjects/69/69_48.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 3.48,
     label: Walk Leftward, captions: [walk sideways to the left, sidestep to the left]}
  - {name: turn_right, source: '{data_dir}/cmu/subjects/69/69_20.amc', map: ../maps/cmu_asf_bruce.yaml, start: 1.00, end: 2.48,
     label: Turn Right, captions: [walk forward and turn right]}
  - {name: turn_left, source: '{data_dir}/cmu/subjects/69/69_24.amc', map: ../maps/cmu_asf_bruce.yaml, start: 1.00, end: 2.15,
     label: Turn Left, captions: [walk forward and turn left]}
  - {name: turn_right_in_place, source: '{data_dir}/cmu/subjects/69/69_18.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 1.65,
     label: Turn Right in Place, captions: [turn right in place, rotate right on the spot without walking]}
  - {name: turn_left_in_place, source: '{data_dir}/cmu/subjects/69/69_16.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 2.15,
     label: Turn Left in Place, captions: [turn left in place, rotate left on the spot without walking]}
  - {name: run, source: '{data_dir}/cmu/subjects/09/09_01.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.30, end: 1.13,
     label: Run, captions: [run, jog forward]}
  - {name: jump, source: '{data_dir}/cmu/subjects/13/13_11.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.30, end: 1.95,
     label: Jump, captions: [jump forward, jump]}
