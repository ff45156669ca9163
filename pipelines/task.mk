# One task's pipeline, shared by the demo and every experiment: for each method, train ->
# rollouts (one uniform label per trajectory, and label switches) -> csi-match coverage and
# transitions -> csi-apd -> a rollout video; then csi-report over the methods.
#
# $(eval $(call task_rules,T)) reads these variables of task T:
#   T_DIR         output directory                 T_DATASET   the labelled dataset (its rule is the caller's)
#   T_METHODS     csi baseline-i ...               T_ROBOT     extra robot option, e.g. --robot data/robots/h1/h1_fixed.yaml
#   T_ITERATIONS  training iterations              T_TRAIN     further csi-train options (envs, horizon, rates)
#   T_TRAJ        rollout trajectories             T_STEPS     steps per trajectory (switch rollouts: twice that)
#   T_APD         csi-apd options                  T_TITLE     report title; T_PAPER: the paper's task name (APD column)
#   T_APD_ROLLOUTS  empty: APD over random subsets of the one rollout (rollouts.npz); N: the paper's "10
#                 different samples" read as N separate rollouts of T_APD_TRAJ trajectories (csi-rollout
#                 --seed 1..N), one APD sample each of all its trajectories, into apd.json, and the subsets'
#                 APD (T_APD) into apd_subsets.json
#   T_FALL_TRAJ   trajectories of falls.npz, the rollout whose falls csi-check --falls counts (600
#                 when unset), from other starts than rollouts.npz's (csi-rollout --seed 2)
#   T_SELECT      best: roll out run/checkpoint_best.pt (the checkpoint csi-train's evaluation
#                 measured best, needs --eval_trajectories) instead of the last one
# Every stage writes NAME.tmp and renames it (the tools do so themselves), so a failed stage
# leaves no output and Make stops with that stage's error. Training runs in run.tmp and becomes
# run/ when finished; an interrupted training is resumed (csi-train --resume) by the next make.

define task_method_rules
$(1)_$(2)_CHECKPOINT := $$($(1)_DIR)/$(2)/run/checkpoint_$$($(1)_ITERATIONS).pt
$(1)_$(2)_EVAL_CHECKPOINT := $$(if $$(filter best,$$($(1)_SELECT)),$$($(1)_DIR)/$(2)/run/checkpoint_best.pt,$$($(1)_$(2)_CHECKPOINT))

$$($(1)_$(2)_CHECKPOINT): $$($(1)_DATASET) $$(BIN)/csi-train
	@mkdir -p $$($(1)_DIR)/$(2)
	@if [ -d $$($(1)_DIR)/$(2)/run.tmp ] && ls $$($(1)_DIR)/$(2)/run.tmp/checkpoint_*.pt >/dev/null 2>&1; then \
	  echo "resuming $$($(1)_DIR)/$(2)/run.tmp"; resume=--resume; else rm -rf $$($(1)_DIR)/$(2)/run.tmp; resume=; fi; \
	$$(BIN)/csi-train --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$($(1)_DIR)/$(2)/run.tmp --method $(2) \
	  --iterations $$($(1)_ITERATIONS) $$($(1)_TRAIN) --log_level warning $$$$resume
	rm -rf $$($(1)_DIR)/$(2)/run && mv $$($(1)_DIR)/$(2)/run.tmp $$($(1)_DIR)/$(2)/run

$$($(1)_DIR)/$(2)/rollouts.npz: $$($(1)_$(2)_CHECKPOINT) $$(BIN)/csi-rollout
	$$(BIN)/csi-rollout --checkpoint $$($(1)_$(2)_EVAL_CHECKPOINT) --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ \
	  --num_trajectories $$($(1)_TRAJ) --steps $$($(1)_STEPS) --log_level warning

$$($(1)_DIR)/$(2)/falls.npz: $$($(1)_$(2)_CHECKPOINT) $$(BIN)/csi-rollout
	$$(BIN)/csi-rollout --checkpoint $$($(1)_$(2)_EVAL_CHECKPOINT) --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ \
	  --num_trajectories $$(or $$($(1)_FALL_TRAJ),600) --steps $$($(1)_STEPS) --seed 2 --log_level warning

$$($(1)_DIR)/$(2)/switches.npz: $$($(1)_$(2)_CHECKPOINT) $$(BIN)/csi-rollout
	$$(BIN)/csi-rollout --checkpoint $$($(1)_$(2)_EVAL_CHECKPOINT) --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ --schedule switch \
	  --num_trajectories $$($(1)_TRAJ) --steps $$$$((2 * $$($(1)_STEPS))) --log_level warning

$$($(1)_DIR)/$(2)/coverage.json: $$($(1)_DIR)/$(2)/rollouts.npz $$(BIN)/csi-match
	$$(BIN)/csi-match --trajectories $$< --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ --plots $$(@:.json=) --log_level warning

$$($(1)_DIR)/$(2)/transitions.json: $$($(1)_DIR)/$(2)/switches.npz $$(BIN)/csi-match
	$$(BIN)/csi-match --trajectories $$< --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ --plots $$(@:.json=) --log_level warning

$(1)_$(2)_APD_SEEDS := $$(if $$($(1)_APD_ROLLOUTS),$$(shell seq 1 $$($(1)_APD_ROLLOUTS)))
$(1)_$(2)_APD_FILES := $$(foreach k,$$($(1)_$(2)_APD_SEEDS),$$($(1)_DIR)/$(2)/apd_rollouts/seed_$$(k).npz)
$$(if $$($(1)_$(2)_APD_FILES),$$(eval $$(call task_apd_rollout_rules,$(1),$(2))))
$$($(1)_DIR)/$(2)/apd.json: $$(or $$($(1)_$(2)_APD_FILES),$$($(1)_DIR)/$(2)/rollouts.npz) $$(BIN)/csi-apd
	$$(BIN)/csi-apd --trajectories $$(filter %.npz,$$^) -o $$@ $$(if $$($(1)_$(2)_APD_FILES),,$$($(1)_APD)) --log_level warning

$$($(1)_DIR)/$(2)/rollout.mp4: $$($(1)_DIR)/$(2)/switches.npz $$(BIN)/csi-render
	$$(BIN)/csi-render $$< $$($(1)_ROBOT) -o $$@ --sheet $$(@:.mp4=.png) --size 480x360 --log_level warning

$(1)_ARTIFACTS += $$(addprefix $$($(1)_DIR)/$(2)/,coverage.json transitions.json apd.json rollout.mp4)
endef

# The separate APD rollouts of method $(2) of task $(1), and the subsets' APD beside them.
define task_apd_rollout_rules
$$($(1)_$(2)_APD_FILES): $$($(1)_DIR)/$(2)/apd_rollouts/seed_%.npz: $$($(1)_$(2)_CHECKPOINT) $$(BIN)/csi-rollout
	@mkdir -p $$(@D)
	$$(BIN)/csi-rollout --checkpoint $$($(1)_$(2)_EVAL_CHECKPOINT) --dataset $$($(1)_DATASET) $$($(1)_ROBOT) -o $$@ \
	  --num_trajectories $$($(1)_APD_TRAJ) --steps $$($(1)_STEPS) --seed $$* --log_level warning

$$($(1)_DIR)/$(2)/apd_subsets.json: $$($(1)_DIR)/$(2)/rollouts.npz $$(BIN)/csi-apd
	$$(BIN)/csi-apd --trajectories $$< -o $$@ $$($(1)_APD) --log_level warning

$(1)_ARTIFACTS += $$($(1)_DIR)/$(2)/apd_subsets.json
endef

define task_rules
$(1)_ARTIFACTS :=
$$(foreach m,$$($(1)_METHODS),$$(eval $$(call task_method_rules,$(1),$$(m))))

$$($(1)_DIR)/report.md: $$($(1)_ARTIFACTS) $$($(1)_REPORT_EXTRA_FILES) $$(BIN)/csi-report
	$$(BIN)/csi-report --title "$$($(1)_TITLE)" $$(if $$($(1)_PAPER),--paper_task $$($(1)_PAPER)) \
	  $$(foreach m,$$($(1)_METHODS),--run $$(m)=$$($(1)_DIR)/$$(m)) $$($(1)_REPORT_EXTRA) -o $$@ --log_level warning
endef
