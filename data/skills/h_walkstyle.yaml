# H-WalkStyle: walking in different styles on BRUCE, 7 skills
# Sources are the CMU ASF/AMC originals (mocap.cs.cmu.edu, all_asfamc.zip), expected under
# {data_dir}/cmu/subjects/SS/SS_TT.amc with SS.asf beside them (make data, or --data_dir).
# Trials and crops are our choice, matched to the durations of the paper's appendix table;
# the table's duration is the crop length.
robot: ../robots/bruce/bruce.yaml
fps: 50
clips:
  - {name: walk_briskly, source: '{data_dir}/cmu/subjects/07/07_12.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.00, end: 2.10,
     label: Walk Briskly, captions: [walk briskly]}
  - {name: walk_hobble, source: '{data_dir}/cmu/subjects/17/17_05.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 4.15,
     label: Walk Hobble, captions: [walk with a hobble, limp along]}
  - {name: walk_stealthily, source: '{data_dir}/cmu/subjects/17/17_03.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 4.65,
     label: Walk Stealthily, captions: [walk stealthily, sneak quietly]}
  - {name: zombie, source: '{data_dir}/cmu/subjects/20/20_08.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 5.48,
     label: Zombie, captions: [walk like a zombie, act as a scary undead creature]}
  - {name: walk_happily, source: '{data_dir}/cmu/subjects/82/82_12.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.00, end: 4.98,
     label: Walk Happily, captions: [walk happily, a cheerful walk, walk in a joyful mood]}
  - {name: marching, source: '{data_dir}/cmu/subjects/91/91_19.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.50, end: 5.48,
     label: Marching, captions: [march like a soldier]}
  - {name: walk_slowly, source: '{data_dir}/cmu/subjects/07/07_04.amc', map: ../maps/cmu_asf_bruce.yaml, start: 0.00, end: 3.65,
     label: Walk Slowly, captions: [walk slowly]}
