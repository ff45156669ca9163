# The demo pipeline on shipped data. It grows with each stage; today: validate and describe
# every shipped robot (csi-inspect). Outputs go to $(OUT)/demo/.
DEMO_ROBOTS := h1 bruce aliengo
DEMO_DIR := $(OUT)/demo

demo: build
	$(MAKE) --no-print-directory demo-artifacts
	@echo "demo: robot summaries in $(DEMO_DIR)/robots/"

.PHONY: demo-artifacts
demo-artifacts: $(DEMO_ROBOTS:%=$(DEMO_DIR)/robots/%.txt)

# Written to a temporary file and renamed, so a failed stage leaves no output behind.
define demo_robot_rule
$(DEMO_DIR)/robots/$(1).txt: data/robots/$(1)/$(1).urdf data/robots/$(1)/$(1).yaml $(BIN)/csi-inspect
	@mkdir -p $$(@D)
	$(BIN)/csi-inspect --validate data/robots/$(1)/$(1).yaml > $$@.tmp
	mv $$@.tmp $$@
endef
$(foreach robot,$(DEMO_ROBOTS),$(eval $(call demo_robot_rule,$(robot))))
