# The locomotion learning checks: floating-base skills learned on this machine's budget.
#   make learning-check-aliengo   six AlienGo gaits (data/skills/check_aliengo.yaml) from
#                                 AMP_for_hardware's reference motions in SHARED_DATA
#   make learning-check-humanoid  six BRUCE skills (data/skills/check_humanoid.yaml) from the
#                                 CMU motion capture in SHARED_DATA
#   make learning-check-aliengo-control, learning-check-humanoid-control
#                                 the control of each: the same run with the policy's skill
#                                 input zeroed, passing at no more than chance accuracy
# Each runs pipelines/task.mk (train -> rollouts -> csi-match -> APD -> video -> report) on the
# checkpoint the run's own evaluation measured best (T_SELECT = best, csi-train's
# checkpoint_best.pt: adversarial training oscillates, docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md), then
# its learning curves (csi-curves), videos of every skill in turn and of every skill switching
# to the next, and the pass/fail summary
# of csi-check (commanded-skill accuracy, per-skill rows, falls, root rates against the
# references, the gait), written to summary.json. The falls are counted on a rollout of their own,
# FALL_TRAJ trajectories from other starts (pipelines/task.mk's falls.npz): on the check's 60 one
# fall is 1.7 points, as much as the criterion's margin (lib/eval/locomotion_check.h). SCALE=smoke runs the same at seconds of
# training (the summary is printed, not enforced).
SHARED_DATA ?= $(abspath ../shared/data)
# SEED=N trains on seed N instead of the config's (a fresh seed for a check of the recipe);
# THREADS=N overrides the config's csi-train --threads (1 for runs side by side).
SEED ?=
THREADS ?=
# SEEDS="a b c": make learning-check-aliengo / -humanoid judges the recipe over these seeds
# (learning-check-NAME-seeds, below); empty: one run on SEED or the config's seed.
SEEDS ?=
SEED_JOBS ?= 2
# LOCOMOTION_CONFIG=FILE trains with FILE instead of data/train/check_NAME.yaml (the replays below).
LOCOMOTION_CONFIG ?=

# One locomotion check: its task variables for pipelines/task.mk's task_rules. $(1) the task
# (loco_aliengo), $(2) the name under OUT and data/{skills,train} (check_aliengo), $(3) the title.
define locomotion_task
$(1)_DIR := $$(OUT)/$(2)
$(1)_DATASET := $$($(1)_DIR)/dataset.npz
$(1)_METHODS := csi
$(1)_ROBOT :=
$(1)_TITLE := $(3)
$(1)_PAPER :=
$(1)_SELECT := best
ifeq ($$(SCALE),smoke)
$(1)_ITERATIONS := $$(SMOKE_ITERATIONS)
$(1)_TRAIN := $$(SMOKE_TRAIN) --eval_trajectories 2 --eval_steps 10
$(1)_TRAJ := $$(SMOKE_TRAJ)
$(1)_FALL_TRAJ := $$(SMOKE_TRAJ)
$(1)_STEPS := $$(SMOKE_STEPS)
$(1)_APD := $$(SMOKE_APD)
$(1)_ENFORCE :=
else
$(1)_CONFIG := $$(or $$(LOCOMOTION_CONFIG),data/train/$(2).yaml)
$(1)_ITERATIONS := $$(shell sed -n 's/^iterations: *\([0-9]*\).*/\1/p' $$($(1)_CONFIG))
$(1)_TRAIN := --config $$($(1)_CONFIG) $$(if $$(SEED),--seed $$(SEED)) $$(if $$(THREADS),--threads $$(THREADS))
$(1)_TRAJ := 60
$(1)_FALL_TRAJ := 600
$(1)_STEPS := 200
$(1)_APD := --samplings 10 --sample_size 30
$(1)_ENFORCE := --enforce
endif
$(1)_SKILLS := $$(shell grep -o 'label: [^,}]*' data/skills/$(2).yaml | sort -u | wc -l)
endef

# The dataset of a check; $(3) a directory under SHARED_DATA its sources need.
define locomotion_dataset
$$($(1)_DATASET): data/skills/$(2).yaml $$(BIN)/csi-label
	@test -d $$(SHARED_DATA)/$(3) || \
	  { echo "learning-check: $$(SHARED_DATA)/$(3) is missing (SHARED_DATA=DIR)"; exit 3; }
	@mkdir -p $$(@D)
	$$(BIN)/csi-label $$< -o $$@ --data_dir $$(SHARED_DATA) --log_level warning
endef

$(eval $(call locomotion_task,loco_aliengo,check_aliengo,Locomotion check: six AlienGo gaits (CSI)))
$(eval $(call task_rules,loco_aliengo))
$(eval $(call locomotion_dataset,loco_aliengo,check_aliengo,reference/amp_for_hardware_aliengo))
$(eval $(call locomotion_task,loco_humanoid,check_humanoid,Locomotion check: six BRUCE skills from CMU mocap (CSI)))
$(eval $(call task_rules,loco_humanoid))
$(eval $(call locomotion_dataset,loco_humanoid,check_humanoid,mocap/cmu))

# The control of a check (make learning-check-NAME-control): the same run with the policy's and
# the value function's skill input zeroed (csi-train --blind_policy; the discriminator keeps the
# label), on the check's dataset, under OUT/check_NAME_control, judged by csi-check
# --control: at most chance accuracy. $(1) the check's task, $(2) its title.
define locomotion_control
$$(foreach v,DATASET METHODS ROBOT PAPER SELECT ITERATIONS TRAJ FALL_TRAJ STEPS APD ENFORCE SKILLS,\
  $$(eval $(1)_control_$$(v) := $$($(1)_$$(v))))
$(1)_control_DIR := $$($(1)_DIR)_control
$(1)_control_TITLE := $(2)
$(1)_control_TRAIN := $$($(1)_TRAIN) --blind_policy
$(1)_control_CHECK := --control
endef
$(eval $(call locomotion_control,loco_aliengo,Control: AlienGo gaits with the label input zeroed (CSI)))
$(eval $(call task_rules,loco_aliengo_control))
$(eval $(call locomotion_control,loco_humanoid,Control: BRUCE skills with the label input zeroed (CSI)))
$(eval $(call task_rules,loco_humanoid_control))

# Learning curves, the videos and the check itself. skills.mp4 plays one trajectory per skill in
# turn (csi-rollout --schedule each), 5 s each; switches.mp4 every skill switching to the next,
# 4 s before the switch and 4 s after, from the switch rollouts the check measured; csi-render
# --play finds both by the trajectories' own labels (at smoke scale the switches its TRAJ
# trajectories hold). Their contact sheets hold four frames of each trajectory, a row each.
define locomotion_extras
$$($(1)_DIR)/curves.png: $$($(1)_csi_CHECKPOINT) $$(BIN)/csi-curves
	$$(BIN)/csi-curves $$(dir $$<) -o $$@ --log_level warning

$$($(1)_DIR)/skills.npz: $$($(1)_csi_CHECKPOINT) $$(BIN)/csi-rollout
	$$(BIN)/csi-rollout --checkpoint $$($(1)_csi_EVAL_CHECKPOINT) --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ --schedule each \
	  --num_trajectories $$($(1)_SKILLS) --steps 250 --log_level warning

$$($(1)_DIR)/skills.mp4: $$($(1)_DIR)/skills.npz $$(BIN)/csi-render
	$$(BIN)/csi-render $$< $$($(1)_ROBOT) -o $$@ --sheet $$(@:.mp4=.png) --size 480x360 --log_level warning \
	  --play each_skill --sheet_frames 0

$$($(1)_DIR)/switches.mp4: $$($(1)_DIR)/csi/switches.npz $$(BIN)/csi-render
	$$(BIN)/csi-render $$< $$($(1)_ROBOT) -o $$@ --sheet $$(@:.mp4=.png) --size 480x360 --log_level warning \
	  --play switch_chain --sheet_frames 0

$$($(1)_DIR)/summary.json: $$($(1)_DIR)/csi/coverage.json $$($(1)_DIR)/csi/falls.npz $$(BIN)/csi-check
	$$(BIN)/csi-check $$< --falls $$(word 2,$$^) -o $$@ $$($(1)_ENFORCE) $$($(1)_CHECK) --log_level warning
endef
$(eval $(call locomotion_extras,loco_aliengo))
$(eval $(call locomotion_extras,loco_humanoid))
$(eval $(call locomotion_extras,loco_aliengo_control))
$(eval $(call locomotion_extras,loco_humanoid_control))

# The demo of locomotion: the AlienGo check's pipeline (about 55 minutes on 2 cores: training
# 50, rollouts, matching and videos 5), ending with the trotting policy switching gaits.
# help: learning-check-aliengo   six AlienGo gaits, 13.1M steps, pass/fail summary (SEEDS="a b c": over seeds)
# help: learning-check-humanoid  six BRUCE skills from CMU mocap, 32.8M steps (SEEDS="a b c": over seeds)
# help: learning-check-aliengo-control  the AlienGo check with the skill input zeroed: at most chance
# help: learning-check-humanoid-control the humanoid check with the skill input zeroed
# help: learning-check-aliengo-seeds    the AlienGo recipe on data/train/check_seeds.yaml's fresh seeds
# help: learning-check-humanoid-seeds   the humanoid recipe on its fresh seeds
# help: reproduce-humanoid-seed32       a bit-exact replay of the humanoid run that passed on seed 32
# help: demo-locomotion  the AlienGo check, ending with its switching video
.PHONY: demo-locomotion
demo-locomotion: learning-check-aliengo
	@echo "demo-locomotion: AlienGo switching gaits on command: $(loco_aliengo_DIR)/switches.mp4"

# make learning-check-NAME: the build, then learning-check-NAME-artifacts: the pipeline, the
# curves, the videos and the enforced summary on the binaries as built. The tests call the
# artifacts target: a `build` inside a running `make test` would reconfigure, take in a new
# commit and relink every binary under the other tests.
define locomotion_check
.PHONY: learning-check-$(2) learning-check-$(2)-artifacts
learning-check-$(2): build
	$$(MAKE) --no-print-directory learning-check-$(2)-artifacts
ifneq ($$(and $$(SEEDS),$(3)),)
learning-check-$(2)-artifacts: learning-check-$(2)-seeds-artifacts
else
learning-check-$(2)-artifacts:
	$$(MAKE) --no-print-directory $$($(1)_DIR)/report.md $$($(1)_DIR)/curves.png \
	  $$($(1)_DIR)/skills.mp4 $$($(1)_DIR)/switches.mp4 $$($(1)_DIR)/summary.json
	@echo "learning-check-$(2): $$($(1)_DIR)/summary.json, curves $$($(1)_DIR)/curves.png,"
	@echo "  videos $$($(1)_DIR)/skills.mp4 (each skill in turn) and $$($(1)_DIR)/switches.mp4 (each skill to the next)"
endif
endef
$(eval $(call locomotion_check,loco_aliengo,aliengo,seeds))
$(eval $(call locomotion_check,loco_humanoid,humanoid,seeds))
$(eval $(call locomotion_check,loco_aliengo_control,aliengo-control))
$(eval $(call locomotion_check,loco_humanoid_control,humanoid-control))

# The recipe judged over seeds: make learning-check-NAME SEEDS="a b c", or
# learning-check-NAME-seeds with data/train/check_seeds.yaml's fresh seeds. Each seed is the
# check of its own (learning-check-NAME-artifacts with SEED=S THREADS=1) under
# OUT/check_NAME_seeds/seed_S, SEED_JOBS of them side by side (two runs at one thread each beat
# one at two on 2 cores, docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md); a seed whose check fails does not stop the others.
# Then seeds.json (csi-check --seeds: each seed's verdict and criteria, k of n, per-skill
# margins; enforced: the recipe passes on two thirds of its seeds) and curves.png, every seed's
# run on one figure (csi-curves). $(2) the check's name (aliengo), $(1) its task.
define locomotion_seeds
$(1)_SEED_LIST := $$(or $$(SEEDS),$$(shell sed -n 's/^check_$(2): *\[\(.*\)\]/\1/p' data/train/check_seeds.yaml | tr ',' ' '))
$(1)_SEEDS_DIR := $$(OUT)/check_$(2)_seeds
$(1)_SEED_TARGETS := $$(addprefix learning-check-$(2)-seed-,$$($(1)_SEED_LIST))
$(1)_SEED_RUN = $$($(1)_SEEDS_DIR)/seed_$$(s)/check_$(2)
.PHONY: learning-check-$(2)-seeds learning-check-$(2)-seeds-artifacts $$($(1)_SEED_TARGETS)
learning-check-$(2)-seeds: build
	$$(MAKE) --no-print-directory learning-check-$(2)-seeds-artifacts
$$($(1)_SEED_TARGETS): learning-check-$(2)-seed-%:
	-$$(MAKE) --no-print-directory learning-check-$(2)-artifacts OUT=$$($(1)_SEEDS_DIR)/seed_$$* SEED=$$* THREADS=1 SEEDS=
learning-check-$(2)-seeds-artifacts:
	@test -n "$$($(1)_SEED_LIST)" || { echo "learning-check-$(2)-seeds: no seeds (SEEDS=\"a b c\" or data/train/check_seeds.yaml)"; exit 2; }
	$$(MAKE) --no-print-directory -j$$(SEED_JOBS) $$($(1)_SEED_TARGETS)
	$$(BIN)/csi-curves $$(foreach s,$$($(1)_SEED_LIST),$$($(1)_SEED_RUN)/csi/run) -o $$($(1)_SEEDS_DIR)/curves.png --log_level warning
	$$(BIN)/csi-check --seeds $$(foreach s,$$($(1)_SEED_LIST),$$(s)=$$($(1)_SEED_RUN)/summary.json) \
	  -o $$($(1)_SEEDS_DIR)/seeds.json $$($(1)_ENFORCE) --log_level warning
	@echo "learning-check-$(2)-seeds: $$($(1)_SEEDS_DIR)/seeds.json, curves $$($(1)_SEEDS_DIR)/curves.png"
endef
$(eval $(call locomotion_seeds,loco_aliengo,aliengo))
$(eval $(call locomotion_seeds,loco_humanoid,humanoid))

# A bit-exact replay of one run, not a test of the recipe: the humanoid check's run that passed on
# seed 32 (session 26), its settings frozen in data/train/reproduce_humanoid_seed32.yaml, under
# OUT/reproduce_humanoid_seed32 (log.csv and eval.csv equal that run's in every column but the
# timings; about 2:11 beside a second run).
.PHONY: reproduce-humanoid-seed32
reproduce-humanoid-seed32: build
	$(MAKE) --no-print-directory learning-check-humanoid-artifacts OUT=$(OUT)/reproduce_humanoid_seed32 \
	  LOCOMOTION_CONFIG=data/train/reproduce_humanoid_seed32.yaml
