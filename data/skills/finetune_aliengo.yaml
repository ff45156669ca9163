# Fine-tuning a shipped model (make finetune-aliengo, docs/models.md): the AlienGo check's six
# gaits (data/skills/check_aliengo.yaml, the same clips) and a seventh, Pace Backward: pace1
# played in reverse. Trained from models/aliengo_gaits/model.pt with csi-train --init.
# {data_dir} is ../shared/data (csi-label --data_dir).
robot: ../robots/aliengo/aliengo.yaml
fps: 50
clips:
  - {name: trot0, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/trot0.txt', loop: true, label: Trot, captions: [trot, move diagonal legs together]}
  - {name: trot1, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/trot1.txt', loop: true, label: Trot, captions: [trot, move diagonal legs together]}
  - {name: trot2, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/trot2.txt', loop: true, label: Trot, captions: [trot, move diagonal legs together]}
  - {name: pace0, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/pace0.txt', loop: true, label: Pace, captions: [pace, move both legs of a side together]}
  - {name: pace1, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/pace1.txt', loop: true, label: Pace, captions: [pace, move both legs of a side together]}
  - {name: pace2, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/pace2.txt', loop: true, label: Pace, captions: [pace, move both legs of a side together]}
  - {name: canter0, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/canter0.txt', loop: true, label: Canter, captions: [canter, run with a three-beat gait]}
  - {name: canter1, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/canter1.txt', loop: true, label: Canter, captions: [canter, run with a three-beat gait]}
  - {name: canter2, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/canter2.txt', loop: true, label: Canter, captions: [canter, run with a three-beat gait]}
  - {name: left_turn0, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/left_turn0.txt', loop: true, label: Turn Left, captions: [turn left, walk in a circle to the left]}
  - {name: left_turn1, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/left_turn1.txt', loop: true, label: Turn Left, captions: [turn left, walk in a circle to the left]}
  - {name: left_turn2, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/left_turn2.txt', loop: true, label: Turn Left, captions: [turn left, walk in a circle to the left]}
  - {name: right_turn0, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/right_turn0.txt', loop: true, label: Turn Right, captions: [turn right, walk in a circle to the right]}
  - {name: right_turn1, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/right_turn1.txt', loop: true, label: Turn Right, captions: [turn right, walk in a circle to the right]}
  - {name: right_turn2, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/right_turn2.txt', loop: true, label: Turn Right, captions: [turn right, walk in a circle to the right]}
  - {name: trot_backward, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/trot1.txt', reverse: true, loop: true, label: Trot Backward, captions: [trot backward, walk backwards]}
  - {name: pace_backward, source: '{data_dir}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/pace1.txt', reverse: true, loop: true, label: Pace Backward, captions: [pace backward, move both legs of a side together going backwards]}
