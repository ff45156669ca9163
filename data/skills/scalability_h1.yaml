# Scalability: 26 skills on H1 (the paper says 25; why 26, below): every humanoid skill of the
# paper's tasks plus mirrored pairs.
# Sources are the CMU ASF/AMC originals (mocap.cs.cmu.edu, all_asfamc.zip), expected under
# {data_dir}/cmu/subjects/SS/SS_TT.amc with SS.asf beside them (make data, or --data_dir).
# Trials and crops are our choice, matched to the durations of the paper's appendix table;
# the table's duration is the crop length.
robot: ../robots/h1/h1.yaml
fps: 50
# Mirrored pairs (the paper's wave left/right hand, left/right leg kicking, left/right hand
# shake) come from one clip each and its mirror image. The unique skills of H-Locomotion,
# H-WalkStyle and H-Interaction are 22; with the three pairs this file holds 26 labels: the
# paper says 25 without listing them, so one of its skills must be counted once where we
# count two (we keep them all rather than guess which).
clips:
  - {name: walk_forward, source: '{data_dir}/cmu/subjects/07/07_01.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 2.55,
     label: Walk Forward, captions: [walk forward, walk straight ahead]}
  - {name: walk_backward, source: '{data_dir}/cmu/subjects/69/69_39.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 2.82,
     label: Walk Backward, captions: [walk backward]}
  - {name: walk_rightward, source: '{data_dir}/cmu/subjects/69/69_59.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 2.82,
     label: Walk Rightward, captions: [walk sideways to the right]}
  - {name: walk_leftward, source: '{data_dir}/cmu/subjects/69/69_48.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 3.48,
     label: Walk Leftward, captions: [walk sideways to the left]}
  - {name: turn_right, source: '{data_dir}/cmu/subjects/69/69_20.amc', map: ../maps/cmu_asf_h1.yaml, start: 1.00, end: 2.48,
     label: Turn Right, captions: [walk forward and turn right]}
  - {name: turn_left, source: '{data_dir}/cmu/subjects/69/69_24.amc', map: ../maps/cmu_asf_h1.yaml, start: 1.00, end: 2.15,
     label: Turn Left, captions: [walk forward and turn left]}
  - {name: turn_right_in_place, source: '{data_dir}/cmu/subjects/69/69_18.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 1.65,
     label: Turn Right in Place, captions: [turn right in place]}
  - {name: turn_left_in_place, source: '{data_dir}/cmu/subjects/69/69_16.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 2.15,
     label: Turn Left in Place, captions: [turn left in place]}
  - {name: run, source: '{data_dir}/cmu/subjects/09/09_01.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.30, end: 1.13,
     label: Run, captions: [run, jog forward]}
  - {name: jump, source: '{data_dir}/cmu/subjects/13/13_11.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.30, end: 1.95,
     label: Jump, captions: [jump forward, jump]}
  - {name: walk_briskly, source: '{data_dir}/cmu/subjects/07/07_12.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 2.10,
     label: Walk Briskly, captions: [walk briskly]}
  - {name: walk_hobble, source: '{data_dir}/cmu/subjects/17/17_05.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 4.15,
     label: Walk Hobble, captions: [walk with a hobble, limp along]}
  - {name: walk_stealthily, source: '{data_dir}/cmu/subjects/17/17_03.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 4.65,
     label: Walk Stealthily, captions: [walk stealthily, sneak quietly]}
  - {name: zombie, source: '{data_dir}/cmu/subjects/20/20_08.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.48,
     label: Zombie, captions: [walk like a zombie, act as a scary undead creature]}
  - {name: walk_happily, source: '{data_dir}/cmu/subjects/82/82_12.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 4.98,
     label: Walk Happily, captions: [walk happily, a cheerful walk]}
  - {name: marching, source: '{data_dir}/cmu/subjects/91/91_19.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.48,
     label: Marching, captions: [march like a soldier]}
  - {name: walk_slowly, source: '{data_dir}/cmu/subjects/07/07_04.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 3.65,
     label: Walk Slowly, captions: [walk slowly]}
  - {name: dance, source: '{data_dir}/cmu/subjects/05/05_02.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.52,
     label: Dance, captions: [dance with expressive arms]}
  - {name: hand_shake, source: '{data_dir}/cmu/subjects/79/79_06.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.32, amc_fps: 60,
     label: Right Hand Shake, captions: [shake hands with the right hand],
     mirror: {label: Left Hand Shake, captions: [shake hands with the left hand]}}
  - {name: stand_still, source: '{data_dir}/cmu/subjects/82/82_08.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.00, end: 4.72,
     label: Stand Still, captions: [stand still]}
  - {name: wave_hello, source: '{data_dir}/cmu/subjects/13/13_26.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.88,
     label: Wave Right Hand, captions: [wave hello with the right hand],
     mirror: {label: Wave Left Hand, captions: [wave hello with the left hand]}}
  - {name: walk_proudly, source: '{data_dir}/cmu/subjects/91/91_33.amc', map: ../maps/cmu_asf_h1.yaml, start: 0.50, end: 5.72,
     label: Walk Proudly, captions: [walk proudly, a confident macho walk]}
  - {name: kick, source: '{data_dir}/cmu/subjects/74/74_03.amc', map: ../maps/cmu_asf_h1.yaml, amc_fps: 60, start: 0.5, end: 3.0,
     label: Right Leg Kicking, captions: [kick with the right leg],
     mirror: {label: Left Leg Kicking, captions: [kick with the left leg]}}
