# The sim-to-sim report of an exported policy: the check's protocol (TRAJ trajectories of STEPS
# steps, csi-match, csi-check; falls counted over S2S_FALL_TRAJ other starts, as the check counts
# them) in Bullet, where it was trained, and in MuJoCo, both driven by csi-export's ONNX and
# deploy config through csi-sim2sim; a video of every skill in turn in each; the two side by side
# in sim2sim.md (scripts/sim2sim-table.py).
#   make sim2sim CHECKPOINT=run/checkpoint_best.pt [DATASET=dataset.npz]   under OUT/sim2sim
#   make sim2sim-aliengo, sim2sim-humanoid     a check's kept checkpoint (make learning-check-NAME first)
CHECKPOINT ?=
DATASET ?=
S2S_TRAJ ?= 60
S2S_STEPS ?= 200
S2S_FALL_TRAJ ?= 600

# $(1) the report's name, $(2) its directory, $(3) the checkpoint, $(4) the dataset (empty: the
# checkpoint's), $(5) the skill count (for the videos).
define sim2sim_rules
.PHONY: $(1)
.PRECIOUS: $(2)/%.npz $(2)/%_falls.npz $(2)/%_coverage.json
$(1): $(2)/sim2sim.md
	@echo "$(1): $(2)/sim2sim.md"

$(2)/policy.onnx: $(3) $$(BIN)/csi-export
	@mkdir -p $$(@D)
	$$(BIN)/csi-export --checkpoint $$< -o $$@ $(if $(4),--dataset $(4)) --log_level warning

$(2)/%.npz: $(2)/policy.onnx $$(BIN)/csi-sim2sim
	$$(BIN)/csi-sim2sim --policy $$< --simulator $$* $(if $(4),--dataset $(4)) -o $$@ \
	  --num_trajectories $$(S2S_TRAJ) --steps $$(S2S_STEPS) --log_level warning

$(2)/%_falls.npz: $(2)/policy.onnx $$(BIN)/csi-sim2sim
	$$(BIN)/csi-sim2sim --policy $$< --simulator $$* $(if $(4),--dataset $(4)) -o $$@ \
	  --num_trajectories $$(S2S_FALL_TRAJ) --steps $$(S2S_STEPS) --seed 2 --log_level warning

$(2)/%_skills.npz: $(2)/policy.onnx $$(BIN)/csi-sim2sim
	$$(BIN)/csi-sim2sim --policy $$< --simulator $$* $(if $(4),--dataset $(4)) -o $$@ --schedule each \
	  --num_trajectories $(5) --steps 250 --log_level warning

$(2)/%_coverage.json: $(2)/%.npz $$(BIN)/csi-match
	$$(BIN)/csi-match --trajectories $$< $(if $(4),--dataset $(4)) -o $$@ --log_level warning

$(2)/%_summary.json: $(2)/%_coverage.json $(2)/%_falls.npz $$(BIN)/csi-check
	$$(BIN)/csi-check $$< --falls $(2)/$$*_falls.npz -o $$@ --log_level warning

$(2)/%.mp4: $(2)/%_skills.npz $$(BIN)/csi-render
	$$(BIN)/csi-render $$< -o $$@ --size 480x360 --play each_skill --log_level warning

$(2)/sim2sim.md: $(2)/bullet_summary.json $(2)/mujoco_summary.json $(2)/bullet.mp4 $(2)/mujoco.mp4 scripts/sim2sim-table.py
	/usr/bin/python3 scripts/sim2sim-table.py bullet=$(2)/bullet_summary.json mujoco=$(2)/mujoco_summary.json \
	  --video bullet=$(2)/bullet.mp4 --video mujoco=$(2)/mujoco.mp4 -o $$@ --title "Sim-to-sim: $(3)"
endef

# help: sim2sim          CHECKPOINT=...: the policy's check in Bullet and in MuJoCo side by side (OUT/sim2sim)
# help: sim2sim-aliengo  the AlienGo check's kept policy in Bullet and MuJoCo (after learning-check-aliengo)
# help: sim2sim-humanoid the humanoid check's kept policy in Bullet and MuJoCo
ifneq ($(CHECKPOINT),)
S2S_SKILLS := $(shell /usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['label_names']))" $(CHECKPOINT).json)
$(eval $(call sim2sim_rules,sim2sim,$(OUT)/sim2sim,$(CHECKPOINT),$(DATASET),$(S2S_SKILLS)))
else
.PHONY: sim2sim
sim2sim:
	@echo "make sim2sim: pass CHECKPOINT=run/checkpoint_N.pt (and DATASET= when the checkpoint's has moved)"; exit 2
endif
$(eval $(call sim2sim_rules,sim2sim-aliengo,$(loco_aliengo_DIR)/sim2sim,$(loco_aliengo_csi_EVAL_CHECKPOINT),$(loco_aliengo_DATASET),$(loco_aliengo_SKILLS)))
$(eval $(call sim2sim_rules,sim2sim-humanoid,$(loco_humanoid_DIR)/sim2sim,$(loco_humanoid_csi_EVAL_CHECKPOINT),$(loco_humanoid_DATASET),$(loco_humanoid_SKILLS)))
