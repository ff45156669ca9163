# Q-Locomotion: gaits on AlienGo, 6 skills. Sources are motion_imitation's dog keypoint
# files (github.com/google-research/motion_imitation, retarget_motion/data), expected under
# {data_dir}/motion_imitation/, with the frame ranges AMP_for_hardware uses for its AlienGo
# motions (60 fps). The backward gaits are the forward ones played in reverse.
robot: ../robots/aliengo/aliengo.yaml
fps: 50
clips:
  - {name: pace, source: '{data_dir}/motion_imitation/dog_walk00_joint_pos.txt', map: ../maps/motion_imitation_dog_aliengo.yaml,
     start_frame: 162, end_frame: 201, loop: true, label: Pace, captions: [pace, move both legs of a side together]}
  - {name: trot, source: '{data_dir}/motion_imitation/dog_walk03_joint_pos.txt', map: ../maps/motion_imitation_dog_aliengo.yaml,
     start_frame: 448, end_frame: 481, loop: true, label: Trot, captions: [trot, move diagonal legs together]}
  - {name: pace_backward, source: '{data_dir}/motion_imitation/dog_walk00_joint_pos.txt', map: ../maps/motion_imitation_dog_aliengo.yaml,
     start_frame: 162, end_frame: 201, reverse: true, loop: true, label: Pace Backward, captions: [pace backward]}
  - {name: trot_backward, source: '{data_dir}/motion_imitation/dog_walk03_joint_pos.txt', map: ../maps/motion_imitation_dog_aliengo.yaml,
     start_frame: 448, end_frame: 481, reverse: true, loop: true, label: Trot Backward, captions: [trot backward]}
  - {name: turn_left, source: '{data_dir}/motion_imitation/dog_walk09_joint_pos.txt', map: ../maps/motion_imitation_dog_aliengo.yaml,
     start_frame: 1085, end_frame: 1124, label: Turn Left, captions: [turn left]}
  - {name: turn_right, source: '{data_dir}/motion_imitation/dog_walk09_joint_pos.txt', map: ../maps/motion_imitation_dog_aliengo.yaml,
     start_frame: 2404, end_frame: 2450, label: Turn Right, captions: [turn right]}
