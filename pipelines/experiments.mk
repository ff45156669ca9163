# The paper's experiments, one target each (pipelines/task.mk per task):
#   make h_locomotion | h_walkstyle | q_locomotion | h_interaction   CSI, Baseline-I, Baseline-II, CAMP, CALM:
#        train -> rollouts -> coverage, transitions, APD -> videos -> report with the paper's APD
#   make scalability                                                 CSI on the 26-skill H1 set (2.5x the budget)
#   make language                                                    language-directed control on H-Interaction
#   make experiments                                                 all of them
# SCALE=full (default): the paper's budgets (4096 environments, 2e9 environment steps per
# training, 2000 x 200-step rollouts, APD over 10 separate rollouts); SCALE=smoke: seconds per stage.
# The CMU and dog mocap come from `make data` into DATA_DIR (default data/external).
DATA_DIR ?= data/external
EXP_DIR := $(OUT)/experiments
# CALM too: the paper's coverage figure has it in every task.
EXP_METHODS := csi baseline-i baseline-ii camp calm
EXP_TASKS := h_locomotion h_walkstyle q_locomotion h_interaction scalability_h1

ifeq ($(SCALE),smoke)
EXP_ITERATIONS := $(SMOKE_ITERATIONS)
EXP_TRAIN := $(SMOKE_TRAIN)
EXP_TRAJ := $(SMOKE_TRAJ)
EXP_STEPS := $(SMOKE_STEPS)
EXP_APD := $(SMOKE_APD)
EXP_APD_ROLLOUTS := 2
EXP_APD_TRAJ := $(SMOKE_TRAJ)
else
# 2e9 steps = 15259 iterations of 4096 environments x 32 steps; the rest from
# data/train/paper.yaml: the paper's table plus our penalty ramp (its comments say why).
# Checkpoints every 100 iterations: an interrupted run resumes.
EXP_ITERATIONS := 15259
EXP_TRAIN := --num_envs 4096 --horizon 32 --checkpoint_every 100 --threads $(JOBS) --config data/train/paper.yaml
EXP_TRAJ := 2000
EXP_STEPS := 200
EXP_APD := --samplings 10 --sample_size 1000
# The paper's APD ("collect a total of 2000 motion trajectories ... 10 different samples"): 10
# separate rollouts of 2000 trajectories (seeds 1..10), all of each; apd_subsets.json keeps the
# other reading, 10 random halves of the one rollout above.
EXP_APD_ROLLOUTS := 10
EXP_APD_TRAJ := 2000
endif

# help: data             download the experiments' CMU ASF/AMC and dog key points (needs internet)
# help: experiments      every paper experiment, all five methods (SCALE=smoke: seconds each)
# help: language         the paper's two language commands on H-Interaction's CSI policy
.PHONY: data experiments scalability language $(filter-out scalability_h1,$(EXP_TASKS))
data:
	CMU_URL="$(CMU_URL)" MOTION_IMITATION_URL="$(MOTION_IMITATION_URL)" bash scripts/fetch-data.sh $(DATA_DIR)

# experiment(TASK, TITLE, PAPER TASK, METHODS)
define experiment
$(1)_DIR := $(EXP_DIR)/$(1)
$(1)_DATASET := $(EXP_DIR)/$(1)/dataset.npz
$(1)_METHODS := $(4)
$(1)_ROBOT :=
$(1)_ITERATIONS := $(EXP_ITERATIONS)
$(1)_TRAIN := $(EXP_TRAIN)
$(1)_TRAJ := $(EXP_TRAJ)
$(1)_STEPS := $(EXP_STEPS)
$(1)_APD := $(EXP_APD)
$(1)_APD_ROLLOUTS := $(EXP_APD_ROLLOUTS)
$(1)_APD_TRAJ := $(EXP_APD_TRAJ)
$(1)_TITLE := $(2)
$(1)_PAPER := $(3)
$$($(1)_DATASET): data/skills/$(1).yaml $$(wildcard data/maps/*.yaml) $$(BIN)/csi-label
	@mkdir -p $$(@D)
	$$(BIN)/csi-label $$< -o $$@ --data_dir $$(DATA_DIR) --log_level warning
endef
$(eval $(call experiment,h_locomotion,H-Locomotion (BRUCE),H-Locomotion,$(EXP_METHODS)))
$(eval $(call experiment,h_walkstyle,H-WalkStyle (BRUCE),H-WalkStyle,$(EXP_METHODS)))
$(eval $(call experiment,q_locomotion,Q-Locomotion (AlienGo),Q-Locomotion,$(EXP_METHODS)))
$(eval $(call experiment,h_interaction,H-Interaction (H1),H-Interaction,$(EXP_METHODS)))
$(eval $(call experiment,scalability_h1,Scalability: 26 skills on H1 (CSI),,csi))
# The paper trains the scalability task 2.5 times as long as the others ("only extend the
# training duration to 2.5 times of the original", section Scalability Analysis): 5e9 steps.
# The smoke scale keeps one budget for all.
ifneq ($(SCALE),smoke)
scalability_h1_ITERATIONS := 38148
endif
$(foreach t,$(EXP_TASKS),$(eval $(call task_rules,$(t))))

h_locomotion h_walkstyle q_locomotion h_interaction: %: $(EXP_DIR)/%/report.md
	@echo "$@: report $(EXP_DIR)/$@/report.md, metrics $(EXP_DIR)/$@/report.json"
scalability: $(EXP_DIR)/scalability_h1/report.md
	@echo "scalability: report $(EXP_DIR)/scalability_h1/report.md"

# Language-directed control on H-Interaction's CSI policy: the paper's two commands, the
# second after 200 steps.
LANG_DIR := $(EXP_DIR)/language
$(LANG_DIR)/commanded.npz: $(h_interaction_csi_CHECKPOINT) data/language/paper_commands.txt $(BIN)/csi-command
	@mkdir -p $(@D)
	$(BIN)/csi-command --checkpoint $< --dataset $(h_interaction_DATASET) --script data/language/paper_commands.txt \
	  --duration 8 -o $@ --log_level warning
$(LANG_DIR)/commanded.mp4: $(LANG_DIR)/commanded.npz $(BIN)/csi-render
	$(BIN)/csi-render $< -o $@ --sheet $(@:.mp4=.png) --size 480x360 --log_level warning
$(LANG_DIR)/report.md: $(LANG_DIR)/commanded.npz $(LANG_DIR)/commanded.mp4 $(BIN)/csi-report $(h_interaction_csi_CHECKPOINT:%/run/checkpoint_$(EXP_ITERATIONS).pt=%/coverage.json)
	$(BIN)/csi-report --title "Language-directed control on H-Interaction (CSI)" --run csi=$(h_interaction_DIR)/csi \
	  --extra "Commands (data/language/paper_commands.txt)=$<" -o $@ --log_level warning
language: $(LANG_DIR)/report.md
	@echo "language: report $(LANG_DIR)/report.md, video $(LANG_DIR)/commanded.mp4"

experiments: h_locomotion h_walkstyle q_locomotion h_interaction scalability language
