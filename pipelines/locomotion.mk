# The locomotion learning checks: floating-base skills learned on this machine's budget.
#   make learning-check-aliengo   six AlienGo gaits (data/skills/check_aliengo.yaml) from
#                                 AMP_for_hardware's reference motions in SHARED_DATA
# Each runs pipelines/task.mk (train -> rollouts -> csi-match -> APD -> video -> report), then
# its learning curves (csi-curves), a video of every skill in turn, and the pass/fail summary
# of scripts/check-locomotion.py (commanded-skill accuracy, per-skill rows, falls, root rates
# against the references), written to summary.json. SCALE=smoke runs the same at seconds of
# training (the summary is printed, not enforced).
SHARED_DATA ?= $(abspath ../shared/data)

loco_aliengo_DIR := $(OUT)/check_aliengo
loco_aliengo_DATASET := $(loco_aliengo_DIR)/dataset.npz
loco_aliengo_METHODS := csi
loco_aliengo_ROBOT :=
loco_aliengo_TITLE := Locomotion check: six AlienGo gaits (CSI)
loco_aliengo_PAPER :=
ifeq ($(SCALE),smoke)
loco_aliengo_ITERATIONS := $(SMOKE_ITERATIONS)
loco_aliengo_TRAIN := $(SMOKE_TRAIN) --eval_trajectories 2 --eval_steps 10
loco_aliengo_TRAJ := $(SMOKE_TRAJ)
loco_aliengo_STEPS := $(SMOKE_STEPS)
loco_aliengo_APD := $(SMOKE_APD)
loco_aliengo_ENFORCE :=
else
loco_aliengo_ITERATIONS := $(shell sed -n 's/^iterations: *//p' data/train/check_aliengo.yaml)
loco_aliengo_TRAIN := --config data/train/check_aliengo.yaml
loco_aliengo_TRAJ := 60
loco_aliengo_STEPS := 200
loco_aliengo_APD := --samplings 10 --sample_size 30
loco_aliengo_ENFORCE := --enforce
endif

$(eval $(call task_rules,loco_aliengo))

$(loco_aliengo_DATASET): data/skills/check_aliengo.yaml $(BIN)/csi-label
	@test -d $(SHARED_DATA)/reference/amp_for_hardware_aliengo || \
	  { echo "learning-check-aliengo: $(SHARED_DATA)/reference/amp_for_hardware_aliengo is missing (SHARED_DATA=DIR)"; exit 3; }
	@mkdir -p $(@D)
	$(BIN)/csi-label $< -o $@ --data_dir $(SHARED_DATA) --log_level warning

# Learning curves, one trajectory per skill in turn (video), and the check itself.
define locomotion_extras
$$($(1)_DIR)/curves.png: $$($(1)_csi_CHECKPOINT) $$(BIN)/csi-curves
	$$(BIN)/csi-curves $$(dir $$<) -o $$@ --log_level warning

$$($(1)_DIR)/skills.npz: $$($(1)_csi_CHECKPOINT) $$(BIN)/csi-rollout
	$$(BIN)/csi-rollout --checkpoint $$< --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ --schedule each \
	  --num_trajectories $$($(1)_SKILLS) --steps 250 --log_level warning

$$($(1)_DIR)/skills.mp4: $$($(1)_DIR)/skills.npz $$(BIN)/csi-render
	$$(BIN)/csi-render $$< $$($(1)_ROBOT) -o $$@ --sheet $$(@:.mp4=.png) --size 480x360 --log_level warning

$$($(1)_DIR)/summary.json: $$($(1)_DIR)/csi/coverage.json scripts/check-locomotion.py
	python3 scripts/check-locomotion.py $$< -o $$@ $$($(1)_ENFORCE)
endef
loco_aliengo_SKILLS := 6
$(eval $(call locomotion_extras,loco_aliengo))

# The demo of locomotion: the AlienGo check's pipeline (about 40 minutes on 2 cores: training
# 35, rollouts, matching and videos 5), ending with the trotting policy switching gaits.
.PHONY: demo-locomotion
demo-locomotion: learning-check-aliengo
	@echo "demo-locomotion: AlienGo switching gaits on command: $(loco_aliengo_DIR)/csi/rollout.mp4"

.PHONY: learning-check-aliengo
learning-check-aliengo: build
	$(MAKE) --no-print-directory $(loco_aliengo_DIR)/report.md $(loco_aliengo_DIR)/curves.png \
	  $(loco_aliengo_DIR)/skills.mp4 $(loco_aliengo_DIR)/summary.json
	@echo "learning-check-aliengo: $(loco_aliengo_DIR)/summary.json, curves $(loco_aliengo_DIR)/curves.png,"
	@echo "  videos $(loco_aliengo_DIR)/skills.mp4 (each skill) and $(loco_aliengo_DIR)/csi/rollout.mp4 (switches)"
