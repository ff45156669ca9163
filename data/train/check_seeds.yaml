# Each check's fresh seeds, written before any run of them (tuning: 61 AlienGo, 71 BRUCE; 62-64
# judged the first AlienGo style recipe, docs/results.md).
check_aliengo: [67, 68, 69]
check_humanoid: [72, 73, 74]
