# Each locomotion check's fresh seeds (make learning-check-NAME-seeds), each list written before any
# run of it; tuning and ablations run seed 61 (AlienGo) and 71 (BRUCE), which no check counts.
# AlienGo 62-64 (written 2026-12-24) judged the first style recipe (check_aliengo_style.yaml at commit 6426407: 0 of 2 passed,
# docs/results.md); 67-69 (written 2026-12-25, before any run) judge the recipe with gamma 0.99.
check_aliengo: [67, 68, 69]
check_humanoid: [72, 73, 74]
