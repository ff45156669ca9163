# The demo pipeline: the whole method on shipped data.
#   1. validate and describe every shipped robot          -> $(OUT)/demo/robots/<robot>.txt
#   2. retarget the demo clips onto the humanoids          -> $(OUT)/demo/motions/<robot>/<clip>.npz
#   3. label them into the demo datasets                   -> $(OUT)/demo/datasets/demo_<robot>.npz
#   4. render the datasets' reference motions              -> $(OUT)/demo/videos/demo_<robot>.{mp4,png}
#   5. the learning-check task (data/skills/check_h1.yaml: wave right, wave left, stand; fixed-base H1):
#      train CSI -> rollouts -> coverage, transitions, APD -> video -> a language-directed rollout
#      -> report                                           -> $(OUT)/demo/check_h1/
#   6. the trained policy exported (csi-export), and driven from the ONNX and its deploy config
#      alone against the checkpoint, every skill 200 steps -> $(OUT)/demo/check_h1/export/
#   7. the shipped locomotion controllers (models/, docs/models.md), no training: each driven by
#      free text through csi-command (data/language/NAME_commands.txt), switching skills, and
#      rendered; both go into the report   -> $(OUT)/demo/models/<model>/commanded.{npz,mp4}
# SCALE=smoke (CI) trains for seconds; otherwise training takes a few minutes on 2 cores (the whole demo about 8 once built).
# Every rule writes NAME.tmp and renames it (the tools do so themselves), so a failed stage
# leaves no output and Make stops with that stage's exit code.
DEMO_ROBOTS := h1 bruce aliengo
DEMO_HUMANOIDS := h1 bruce
DEMO_CLIPS := walk march wave stand turn
DEMO_DIR := $(OUT)/demo
DEMO_MOTIONS := $(foreach r,$(DEMO_HUMANOIDS),$(foreach c,$(DEMO_CLIPS),$(DEMO_DIR)/motions/$(r)/$(c).npz))

DEMO_DATASETS := $(DEMO_HUMANOIDS:%=$(DEMO_DIR)/datasets/demo_%.npz)
DEMO_VIDEOS := $(DEMO_HUMANOIDS:%=$(DEMO_DIR)/videos/demo_%.mp4)

# 5. The learning-check task through pipelines/task.mk.
demo_check_DIR := $(DEMO_DIR)/check_h1
demo_check_DATASET := $(DEMO_DIR)/datasets/check_h1.npz
demo_check_METHODS := csi
demo_check_ROBOT := --robot data/robots/h1/h1_fixed.yaml
demo_check_TITLE := Demo: wave right, wave left and stand on the fixed-base H1 (CSI)
demo_check_PAPER :=
ifeq ($(SCALE),smoke)
demo_check_ITERATIONS := $(SMOKE_ITERATIONS)
demo_check_TRAIN := $(SMOKE_TRAIN)
demo_check_TRAJ := $(SMOKE_TRAJ)
demo_check_STEPS := $(SMOKE_STEPS)
demo_check_APD := $(SMOKE_APD)
else
# Settings of the learning check (tests/tools/learning_check_test.sh): about 7 minutes here.
demo_check_ITERATIONS := $(CHECK_ITERATIONS)
demo_check_TRAIN := $(CHECK_TRAIN)
demo_check_TRAJ := 60
demo_check_STEPS := 200
demo_check_APD := --samplings 10 --sample_size 30
endif
# pipelines/models.mk adds step 7's rollouts to both (after the models are declared).
demo_check_REPORT_EXTRA_FILES := $(demo_check_DIR)/commanded.npz
demo_check_REPORT_EXTRA := --extra "Language-directed rollout (data/language/demo_commands.txt)=$(demo_check_DIR)/commanded.npz"
demo: build
	$(MAKE) --no-print-directory demo-artifacts
	@echo "demo: robot summaries in $(DEMO_DIR)/robots/, retargeted motions in $(DEMO_DIR)/motions/,"
	@echo "      labelled datasets in $(DEMO_DIR)/datasets/ (csi-inspect prints their skill tables)"
	@echo "demo: videos of the reference motions: $(DEMO_VIDEOS) (contact sheets beside them, .png)"
	@echo "demo: trained policy $(demo_check_csi_CHECKPOINT)"
	@echo "demo: video of the policy switching skills: $(demo_check_DIR)/csi/rollout.mp4"
	@echo "demo: video of the language-directed rollout: $(demo_check_DIR)/commanded.mp4"
	@echo "demo: metrics $(demo_check_DIR)/report.json, report $(demo_check_DIR)/report.md"
	@echo "demo: exported policy $(demo_check_DIR)/export/policy.onnx with its deploy config policy.yaml;"
	@echo "      onnx-drive against the checkpoint: $(demo_check_DIR)/export/drive.json"
	@$(foreach m,$(DEMO_MODELS_READY),echo "demo: shipped $(m) driven by text: $(DEMO_DIR)/models/$(m)/commanded.mp4";)
	@$(foreach m,$(DEMO_MODELS_MISSING),echo "demo: left out models/$(m): its sources $(SHARED_DATA)/$($(m)_DEMO_SOURCES) are missing (SHARED_DATA=DIR)";)

# The learning check (tests/tools/learning_check_test.sh): the demo task's coverage and transitions.
# help: demo             the whole method on shipped data: retarget, label, train, roll out, match, render, report (out/demo/)
# help: learning-check   CSI on the demo task, the check make test-slow asserts (out/demo/check_h1/csi/)
.PHONY: learning-check
learning-check: $(demo_check_DIR)/csi/coverage.json $(demo_check_DIR)/csi/transitions.json $(demo_check_DIR)/export/drive.json

.PHONY: demo-artifacts
demo-artifacts: $(DEMO_ROBOTS:%=$(DEMO_DIR)/robots/%.txt) $(DEMO_MOTIONS) $(DEMO_DATASETS) $(DEMO_VIDEOS) \
  $(demo_check_DIR)/report.md $(demo_check_DIR)/commanded.mp4 $(demo_check_DIR)/export/drive.json

$(eval $(call task_rules,demo_check))

# 6. The export: policy.onnx + policy.yaml, and onnx-drive against csi-rollout (enforced at full
# scale: a trained policy's 200 steps within 1e-3; a smoke policy falls, which ends the comparison).
$(demo_check_DIR)/export/policy.onnx: $(demo_check_csi_CHECKPOINT) $(BIN)/csi-export
	@mkdir -p $(@D)
	$(BIN)/csi-export --checkpoint $< $(demo_check_ROBOT) --dataset $(demo_check_DATASET) -o $@ --log_level warning

$(demo_check_DIR)/export/drive.json: $(demo_check_DIR)/export/policy.onnx scripts/check-export-drive.py $(BIN)/onnx-drive
	$(PYTHON) scripts/check-export-drive.py --bin $(BIN) --checkpoint $(demo_check_csi_CHECKPOINT) --onnx $< \
	  --robot data/robots/h1/h1_fixed.yaml --dataset $(demo_check_DATASET) -o $@ $(if $(filter full,$(SCALE)),--enforce)

$(demo_check_DATASET): data/skills/check_h1.yaml $(wildcard data/mocap/demo/*.bvh) $(wildcard data/maps/*.yaml) $(BIN)/csi-label
	@mkdir -p $(@D)
	$(BIN)/csi-label $< -o $@ --log_level warning

$(demo_check_DIR)/commanded.npz: $(demo_check_csi_CHECKPOINT) data/language/demo_commands.txt $(BIN)/csi-command
	$(BIN)/csi-command --checkpoint $< --dataset $(demo_check_DATASET) $(demo_check_ROBOT) \
	  --script data/language/demo_commands.txt -o $@ --log_level warning

$(demo_check_DIR)/commanded.mp4: $(demo_check_DIR)/commanded.npz $(BIN)/csi-render
	$(BIN)/csi-render $< $(demo_check_ROBOT) -o $@ --sheet $(@:.mp4=.png) --size 480x360 --log_level warning

# One rule makes both: the video and its contact sheet.
define demo_video_rule
$(DEMO_DIR)/videos/demo_$(1).mp4: $(DEMO_DIR)/datasets/demo_$(1).npz data/robots/$(1)/$(1).yaml $(BIN)/csi-render
	@mkdir -p $$(@D)
	$(BIN)/csi-render $$< --robot data/robots/$(1)/$(1).yaml -o $$@ --sheet $$(@:.mp4=.png) --log_level warning
endef
$(foreach robot,$(DEMO_HUMANOIDS),$(eval $(call demo_video_rule,$(robot))))

# The dataset manifests retarget on the fly (csi-label through lib/motion).
$(DEMO_DIR)/datasets/demo_%.npz: data/skills/demo_%.yaml $(wildcard data/mocap/demo/*.bvh) $(wildcard data/maps/*.yaml) $(BIN)/csi-label
	@mkdir -p $(@D)
	$(BIN)/csi-label $< -o $@ --log_level warning

define demo_robot_rule
$(DEMO_DIR)/robots/$(1).txt: data/robots/$(1)/$(1).urdf data/robots/$(1)/$(1).yaml $(BIN)/csi-inspect
	@mkdir -p $$(@D)
	$(BIN)/csi-inspect --validate data/robots/$(1)/$(1).yaml > $$@.tmp
	mv $$@.tmp $$@
endef
$(foreach robot,$(DEMO_ROBOTS),$(eval $(call demo_robot_rule,$(robot))))

define demo_motion_rule
$(DEMO_DIR)/motions/$(1)/$(2).npz: data/mocap/demo/$(2).bvh data/maps/cmu_cgspeed_bvh_$(1).yaml data/robots/$(1)/$(1).yaml $(BIN)/csi-retarget
	@mkdir -p $$(@D)
	$(BIN)/csi-retarget data/mocap/demo/$(2).bvh --robot data/robots/$(1)/$(1).yaml --map data/maps/cmu_cgspeed_bvh_$(1).yaml -o $$@ --log_level warning
endef
$(foreach robot,$(DEMO_HUMANOIDS),$(foreach clip,$(DEMO_CLIPS),$(eval $(call demo_motion_rule,$(robot),$(clip)))))
