# H-Interaction: simple interactions on H1, 8 skills (the language-control task)
# Sources are the CMU ASF/AMC originals (mocap.cs.cmu.edu, all_asfamc.zip), expected under
# {data_dir}/cmu/subjects/SS/SS_TT.amc with SS.asf beside them (make data, or --data_dir).
# Trials and crops are our choice, matched to the durations of the paper's appendix table;
# the table's duration is the crop length.
robot: ../robots/h1/h1.yaml
fps: 50
clips:
  - {name: dance, source: '{data_dir}/cmu/subjects/05/05_02.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.52,
     label: Dance, captions: [dance with expressive arms]}
  - {name: hand_shake, source: '{data_dir}/cmu/subjects/79/79_06.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.32, amc_fps: 60,
     label: Hand Shake, captions: [shake hands with the right hand, greet someone with a handshake]}
  - {name: stand_still, source: '{data_dir}/cmu/subjects/82/82_08.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 4.72,
     label: Stand Still, captions: [stand still, stay in place without moving, remain idle]}
  - {name: walk_forward, source: '{data_dir}/cmu/subjects/07/07_01.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 2.55,
     label: Walk Forward, captions: [walk forward, walk straight ahead, walk normally at an ordinary pace]}
  - {name: wave_hello, source: '{data_dir}/cmu/subjects/13/13_26.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.88,
     label: Wave Hello, captions: [wave hello with the right hand, wave to someone]}
  - {name: walk_proudly, source: '{data_dir}/cmu/subjects/91/91_33.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.72,
     label: Walk Proudly, captions: [walk proudly, a confident macho walk, strut arrogantly]}
  - {name: walk_happily, source: '{data_dir}/cmu/subjects/82/82_12.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 3.12,
     label: Walk Happily, captions: [walk happily, a cheerful walk, walk in a joyful mood]}
  - {name: zombie, source: '{data_dir}/cmu/subjects/20/20_08.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.43,
     label: Zombie, captions: [walk like a zombie, act as a scary undead creature]}
