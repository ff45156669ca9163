# The fresh seeds each locomotion check's recipe is judged on (make learning-check-NAME SEEDS=...
# defaults to these). Written 2026-12-24 before any run of them; no tuning run uses them. Tuning
# and the ablations run seed 61 (AlienGo) and 71 (BRUCE), which no check counts.
check_aliengo: [62, 63, 64]
check_humanoid: [72, 73, 74]
