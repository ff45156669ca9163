# Shipped controllers (models/NAME/): each the run of a check's pipeline task, exported with a
# slim checkpoint, its contact sheet, its check's summary and a model card.
#   make models            retrain every model from scratch as its card says (the task's config
#                          and seed) and write models/NAME/ (SCALE=smoke: OUT/models/, seconds)
#   make models-check      re-evaluate each shipped models/NAME/model.pt by its check's protocol
#                          (fresh rollouts, csi-match, csi-check) and fail when it no longer passes
# A model NAME is declared by NAME_TASK (the task of pipelines/task.mk whose csi run it ships:
# its config, seed, dataset, robot and rollout protocol), NAME_MANIFEST (the dataset's manifest)
# and NAME_TITLE; model_rules writes its rules.
MODELS := aliengo_gaits h1_arms
# Recipes whose models are not under models/ yet (make models-NAME builds one; make models too).
MODELS_PLANNED :=
# Each model is built under OUT/models/NAME; at full scale models-NAME then copies it into
# models/NAME. The shipped files have no rule of their own: a pipeline that reads one (the demo,
# sim2sim, the fine-tune) uses it as committed and never retrains it.
MODELS_DIR := $(if $(filter smoke,$(SCALE)),$(OUT)/models,models)
MODELS_BUILD_DIR := $(OUT)/models
MODEL_FILES := model.pt model.pt.json policy.onnx policy.yaml summary.json sheet.png MODEL_CARD.md
MODELS_CHECK_DIR := $(OUT)/models-check

h1_arms_TASK := demo_check
h1_arms_MANIFEST := data/skills/check_h1.yaml
h1_arms_CONFIG := data/train/check_h1.yaml
h1_arms_LIMITS := the pelvis is mounted (h1_fixed.yaml): arms only, the robot does not stand on its own; shipped from a run at one thread beside other runs (make models-h1_arms trains at the config's two: the same recipe, not the same bits)
h1_arms_TITLE := H1 arms (fixed base): wave right, wave left, stand
h1_arms_MAKE := make models-h1_arms

# The AlienGo gaits: the check's task (dataset, protocol) trained on the style recipe. Interim:
# seed 61, a seed the recipe was tuned on, until a fresh seed's run passes the multi-seed check.
$(foreach v,DATASET METHODS ROBOT PAPER SELECT TRAJ STEPS APD ENFORCE SKILLS TITLE,$(eval model_aliengo_$(v) := $(loco_aliengo_$(v))))
model_aliengo_DIR := $(OUT)/models-train/aliengo_gaits
model_aliengo_CONFIG := data/train/check_aliengo_style.yaml
model_aliengo_SEED := 61
ifeq ($(SCALE),smoke)
model_aliengo_ITERATIONS := $(loco_aliengo_ITERATIONS)
model_aliengo_TRAIN := $(loco_aliengo_TRAIN)
else
model_aliengo_ITERATIONS := $(shell sed -n 's/^iterations: *\([0-9]*\).*/\1/p' $(model_aliengo_CONFIG))
model_aliengo_TRAIN := --config $(model_aliengo_CONFIG) --seed $(model_aliengo_SEED) --threads 1
endif
$(eval $(call task_rules,model_aliengo))
aliengo_gaits_TASK := model_aliengo
aliengo_gaits_MANIFEST := data/skills/check_aliengo.yaml
aliengo_gaits_CONFIG := $(model_aliengo_CONFIG)
aliengo_gaits_TITLE := AlienGo: six gaits on command (trot, pace, canter, turns; CSI)
aliengo_gaits_MAKE := make models-aliengo_gaits
aliengo_gaits_LIMITS := interim: seed $(model_aliengo_SEED) is one the recipe was tuned on; a fresh seed's run replaces it once the multi-seed check passes

# $(1) the model, $(2) its task.
define model_rules
$(1)_OUT := $$(MODELS_BUILD_DIR)/$(1)
$$($(1)_OUT)/model.pt: $$($(2)_csi_CHECKPOINT) $$(BIN)/csi-export
	@mkdir -p $$(@D)
	$$(BIN)/csi-export --checkpoint $$($(2)_csi_EVAL_CHECKPOINT) $$($(2)_ROBOT) --dataset $$($(2)_DATASET) \
	  -o $$(@D)/policy.onnx --slim_checkpoint $$@ --retrain "$$($(1)_MAKE)" --log_level warning
$$($(1)_OUT)/summary.json: $$($(2)_DIR)/csi/coverage.json $$($(2)_DIR)/csi/falls.npz $$(BIN)/csi-check
	@mkdir -p $$(@D)
	$$(BIN)/csi-check $$< --falls $$(word 2,$$^) -o $$@ --log_level warning
$$($(1)_OUT)/sheet.png: $$($(2)_DIR)/csi/rollouts.npz $$(BIN)/csi-render
	@mkdir -p $$(@D)
	$$(BIN)/csi-render $$< $$($(2)_ROBOT) --sheet $$@ --size 320x240 --play each_skill --sheet_frames 0 --log_level warning
$$($(1)_OUT)/MODEL_CARD.md: $$($(1)_OUT)/model.pt $$($(1)_OUT)/summary.json $$($(1)_OUT)/sheet.png scripts/model-card.py
	$$(PYTHON) scripts/model-card.py --model $$(@D) --run $$(dir $$($(2)_csi_CHECKPOINT)) --manifest $$($(1)_MANIFEST) \
	  --config $$($(1)_CONFIG) --title "$$($(1)_TITLE)" --make "$$($(1)_MAKE)" --limits "$$($(1)_LIMITS)" -o $$@
.PHONY: models-$(1) models-check-$(1)
models-$(1): $$($(1)_OUT)/MODEL_CARD.md
ifneq ($$(MODELS_DIR),$$(MODELS_BUILD_DIR))
	@mkdir -p $$(MODELS_DIR)/$(1)
	cp $$(addprefix $$($(1)_OUT)/,$$(MODEL_FILES)) $$(MODELS_DIR)/$(1)/
	@echo "models-$(1): $$(MODELS_DIR)/$(1)/"
endif
# The check's protocol on the shipped model: its task's rollouts, csi-match and csi-check --enforce.
models-check-$(1): $$($(2)_DATASET) $$(BIN)/csi-rollout $$(BIN)/csi-match $$(BIN)/csi-check
	@test -s models/$(1)/model.pt || { echo "models-check: models/$(1)/model.pt is missing (make models-$(1))"; exit 3; }
	@mkdir -p $$(MODELS_CHECK_DIR)/$(1)
	$$(BIN)/csi-rollout --checkpoint models/$(1)/model.pt --dataset $$($(2)_DATASET) $$($(2)_ROBOT) \
	  -o $$(MODELS_CHECK_DIR)/$(1)/rollouts.npz --num_trajectories $$($(2)_TRAJ) --steps $$($(2)_STEPS) --log_level warning
	$$(BIN)/csi-rollout --checkpoint models/$(1)/model.pt --dataset $$($(2)_DATASET) $$($(2)_ROBOT) \
	  -o $$(MODELS_CHECK_DIR)/$(1)/falls.npz --num_trajectories $$(or $$($(2)_FALL_TRAJ),600) --steps $$($(2)_STEPS) \
	  --seed 2 --log_level warning
	$$(BIN)/csi-match --trajectories $$(MODELS_CHECK_DIR)/$(1)/rollouts.npz --dataset $$($(2)_DATASET) $$($(2)_ROBOT) \
	  -o $$(MODELS_CHECK_DIR)/$(1)/coverage.json --log_level warning
	$$(BIN)/csi-check $$(MODELS_CHECK_DIR)/$(1)/coverage.json --falls $$(MODELS_CHECK_DIR)/$(1)/falls.npz \
	  -o $$(MODELS_CHECK_DIR)/$(1)/summary.json --enforce --log_level warning
	@echo "models-check: $(1) passes ($$(MODELS_CHECK_DIR)/$(1)/summary.json)"
endef
$(foreach m,$(MODELS) $(MODELS_PLANNED),$(eval $(call model_rules,$(m),$($(m)_TASK))))

# The demo's step 7 (pipelines/demo.mk): the shipped locomotion models driven by free text through
# csi-command (data/language/NAME_commands.txt), switching skills, rendered and added to the demo's
# report; no training. A model whose dataset's sources are not in SHARED_DATA is left out (the
# demo says so). At SCALE=smoke the video is small and at 10 frames a second.
DEMO_MODELS := aliengo_gaits
aliengo_gaits_DEMO_TITLE := AlienGo gaits driven by text (models/aliengo_gaits, data/language/aliengo_gaits_commands.txt)
aliengo_gaits_SOURCES := reference/amp_for_hardware_aliengo
DEMO_MODELS_READY := $(foreach m,$(DEMO_MODELS),$(if $(wildcard $(SHARED_DATA)/$($(m)_SOURCES)),$(m)))
DEMO_MODELS_MISSING := $(filter-out $(DEMO_MODELS_READY),$(DEMO_MODELS))
DEMO_MODEL_VIDEO := $(if $(filter smoke,$(SCALE)),--size 240x180 --fps 10,--size 480x360)
define demo_model_rules
$(DEMO_DIR)/models/$(1)/dataset.npz: $$($(1)_MANIFEST) $(BIN)/csi-label
	@mkdir -p $$(@D)
	$(BIN)/csi-label $$< -o $$@ --data_dir $(SHARED_DATA) --log_level warning
$(DEMO_DIR)/models/$(1)/commanded.npz: models/$(1)/model.pt $(DEMO_DIR)/models/$(1)/dataset.npz data/language/$(1)_commands.txt $(BIN)/csi-command
	$(BIN)/csi-command --checkpoint $$< --dataset $(DEMO_DIR)/models/$(1)/dataset.npz \
	  --script data/language/$(1)_commands.txt -o $$@ --log_level warning
$(DEMO_DIR)/models/$(1)/commanded.mp4: $(DEMO_DIR)/models/$(1)/commanded.npz $(BIN)/csi-render
	$(BIN)/csi-render $$< -o $$@ --sheet $$(@:.mp4=.png) $(DEMO_MODEL_VIDEO) --log_level warning
$(demo_check_DIR)/report.md: $(DEMO_DIR)/models/$(1)/commanded.npz $(DEMO_DIR)/models/$(1)/commanded.mp4
demo_check_REPORT_EXTRA += --extra "$$($(1)_DEMO_TITLE)=$(DEMO_DIR)/models/$(1)/commanded.npz"
endef
$(foreach m,$(DEMO_MODELS_READY),$(eval $(call demo_model_rules,$(m))))

# Fine-tuning a shipped model (csi-train --init, docs/models.md): the AlienGo gaits with a seventh
# skill, Pace Backward, from models/aliengo_gaits/model.pt at FINETUNE_ITERATIONS (about a fifth
# of the from-scratch budget), judged by the AlienGo check's protocol over all seven skills.
FINETUNE_ITERATIONS ?= 500
FINETUNE_SEED ?= 81
$(foreach v,METHODS ROBOT PAPER SELECT TRAJ FALL_TRAJ STEPS APD ENFORCE,$(eval finetune_aliengo_$(v) := $(loco_aliengo_$(v))))
finetune_aliengo_DIR := $(OUT)/finetune_aliengo
finetune_aliengo_DATASET := $(finetune_aliengo_DIR)/dataset.npz
finetune_aliengo_TITLE := Fine-tuning: the shipped AlienGo gaits and Pace Backward (CSI --init)
finetune_aliengo_INIT := --init models/aliengo_gaits/model.pt --discriminator_states 10 --discriminator_history reference
ifeq ($(SCALE),smoke)
finetune_aliengo_ITERATIONS := $(SMOKE_ITERATIONS)
finetune_aliengo_TRAIN := $(loco_aliengo_TRAIN) $(finetune_aliengo_INIT)
else
finetune_aliengo_ITERATIONS := $(FINETUNE_ITERATIONS)
# The penalties at full weight from the start (the model already moves), and the action noise
# floored at 0.15: the model's has shrunk to 0.06, at which the adaptive rate's KL target holds
# the learning rate at its floor and the new skill does not move (docs/notebook, 2026-12-25).
# The new skill's columns fresh: the run on the results page (it does not pass yet).
finetune_aliengo_TRAIN := --config $(model_aliengo_CONFIG) --seed $(FINETUNE_SEED) --threads 1 $(finetune_aliengo_INIT) \
  --penalty_ramp_start 0 --penalty_ramp_iterations 0 --action_std_floor 0.15 --init_new_skills fresh
endif
$(eval $(call task_rules,finetune_aliengo))
$(finetune_aliengo_DATASET): data/skills/finetune_aliengo.yaml $(BIN)/csi-label
	@test -d $(SHARED_DATA)/reference/amp_for_hardware_aliengo || \
	  { echo "finetune-aliengo: $(SHARED_DATA)/reference/amp_for_hardware_aliengo is missing (SHARED_DATA=DIR)"; exit 3; }
	@mkdir -p $(@D)
	$(BIN)/csi-label $< -o $@ --data_dir $(SHARED_DATA) --log_level warning
$(finetune_aliengo_DIR)/summary.json: $(finetune_aliengo_DIR)/csi/coverage.json $(finetune_aliengo_DIR)/csi/falls.npz $(BIN)/csi-check
	$(BIN)/csi-check $< --falls $(word 2,$^) -o $@ $(finetune_aliengo_ENFORCE) --log_level warning
$(finetune_aliengo_DIR)/curves.png: $(finetune_aliengo_csi_CHECKPOINT) $(BIN)/csi-curves
	$(BIN)/csi-curves $(dir $<) -o $@ --log_level warning
# help: finetune-aliengo  add Pace Backward to the shipped AlienGo gaits (csi-train --init), judged by the check
.PHONY: finetune-aliengo
finetune-aliengo: $(finetune_aliengo_DIR)/summary.json $(finetune_aliengo_DIR)/curves.png
	@$(PYTHON) -c "import json, sys; h = json.load(open(sys.argv[1])); s, i = h['env_steps'], h['init']['env_steps']; \
	  print(f'finetune-aliengo: {s / 1e6:.1f}M env steps on top of the model\'s {i / 1e6:.1f}M ({100 * s / i:.0f} %)')" \
	  $(finetune_aliengo_csi_EVAL_CHECKPOINT).json

# help: models           retrain every shipped controller from scratch as its card says (models/NAME/)
# help: models-check     re-evaluate each shipped models/NAME/model.pt by its check; fail when it no longer passes
.PHONY: models models-check
models: $(MODELS:%=models-%) $(MODELS_PLANNED:%=models-%)
models-check: $(MODELS:%=models-check-%)
