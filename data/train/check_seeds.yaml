# Each locomotion check's fresh seeds (make learning-check-NAME-seeds), written 2026-12-24 before any
# run of them; tuning and ablations run seed 61 (AlienGo) and 71 (BRUCE), which no check counts.
check_aliengo: [62, 63, 64]
check_humanoid: [72, 73, 74]
