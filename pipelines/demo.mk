# The demo pipeline on shipped data. It grows with each stage; today:
#   1. validate and describe every shipped robot          -> $(OUT)/demo/robots/<robot>.txt
#   2. retarget the demo clips onto the humanoids          -> $(OUT)/demo/motions/<robot>/<clip>.npz
#   3. label them into the demo datasets                   -> $(OUT)/demo/datasets/demo_<robot>.npz
#   4. render the datasets' reference motions              -> $(OUT)/demo/videos/demo_<robot>.{mp4,png}
# Every rule writes NAME.tmp and renames it (the tools do so themselves), so a failed stage
# leaves no output and Make stops with that stage's exit code.
DEMO_ROBOTS := h1 bruce aliengo
DEMO_HUMANOIDS := h1 bruce
DEMO_CLIPS := walk march wave stand turn
DEMO_DIR := $(OUT)/demo
DEMO_MOTIONS := $(foreach r,$(DEMO_HUMANOIDS),$(foreach c,$(DEMO_CLIPS),$(DEMO_DIR)/motions/$(r)/$(c).npz))

DEMO_DATASETS := $(DEMO_HUMANOIDS:%=$(DEMO_DIR)/datasets/demo_%.npz)
DEMO_VIDEOS := $(DEMO_HUMANOIDS:%=$(DEMO_DIR)/videos/demo_%.mp4)

demo: build
	$(MAKE) --no-print-directory demo-artifacts
	@echo "demo: robot summaries in $(DEMO_DIR)/robots/, retargeted motions in $(DEMO_DIR)/motions/,"
	@echo "      labelled datasets in $(DEMO_DIR)/datasets/ (csi-inspect prints their skill tables)"
	@echo "demo: videos of the reference motions: $(DEMO_VIDEOS) (contact sheets beside them, .png)"

.PHONY: demo-artifacts
demo-artifacts: $(DEMO_ROBOTS:%=$(DEMO_DIR)/robots/%.txt) $(DEMO_MOTIONS) $(DEMO_DATASETS) $(DEMO_VIDEOS)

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
