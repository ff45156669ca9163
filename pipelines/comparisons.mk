# Method comparisons beyond the paper's tables (not CI):
#   make learning-check-compare   CSI, Baseline-I and CALM on the learning-check task (the
#                                 demo's: wave right / wave left / stand, fixed-base H1), the
#                                 learning check's budget each (about 7 minutes per method here)
#   make compare-floating         CSI and Baseline-I on the floating-base H1 demo task (6 skills,
#                                 demo_h1), 2000 iterations of 256 environments x 32 steps each
#                                 (16M environment steps, about 1.5 hours per method here)
# Each writes report.md and report.json (accuracy, coverage entropy, transitions, APD) with the
# coverage and transition plots (PNG) beside them.
CMP_DIR := $(OUT)/comparisons

check_compare_DIR := $(CMP_DIR)/learning_check
check_compare_DATASET := $(demo_check_DATASET)
check_compare_METHODS := csi baseline-i calm
check_compare_ROBOT := $(demo_check_ROBOT)
check_compare_TITLE := Learning check: CSI, Baseline-I and CALM on wave right / wave left / stand (fixed-base H1)
check_compare_PAPER :=
check_compare_ITERATIONS := $(if $(filter smoke,$(SCALE)),$(SMOKE_ITERATIONS),$(CHECK_ITERATIONS))
check_compare_TRAIN := $(if $(filter smoke,$(SCALE)),$(SMOKE_TRAIN),$(CHECK_TRAIN))
check_compare_TRAJ := $(if $(filter smoke,$(SCALE)),$(SMOKE_TRAJ),60)
check_compare_STEPS := $(if $(filter smoke,$(SCALE)),$(SMOKE_STEPS),200)
check_compare_APD := $(if $(filter smoke,$(SCALE)),$(SMOKE_APD),--samplings 10 --sample_size 30)
$(eval $(call task_rules,check_compare))

floating_compare_DIR := $(CMP_DIR)/floating_h1
floating_compare_DATASET := $(DEMO_DIR)/datasets/demo_h1.npz
floating_compare_METHODS := csi baseline-i
floating_compare_ROBOT :=
floating_compare_TITLE := CSI and Baseline-I on the floating-base H1 demo task (6 skills)
floating_compare_PAPER :=
floating_compare_ITERATIONS := $(if $(filter smoke,$(SCALE)),$(SMOKE_ITERATIONS),2000)
floating_compare_TRAIN := $(if $(filter smoke,$(SCALE)),$(SMOKE_TRAIN),--num_envs 256 --horizon 32 --minibatch_size 2048 \
  --learning_rate 2e-4 --discriminator_updates 1 --checkpoint_every 100 --threads $(JOBS))
floating_compare_TRAJ := $(if $(filter smoke,$(SCALE)),$(SMOKE_TRAJ),120)
floating_compare_STEPS := $(if $(filter smoke,$(SCALE)),$(SMOKE_STEPS),200)
floating_compare_APD := $(if $(filter smoke,$(SCALE)),$(SMOKE_APD),--samplings 10 --sample_size 60)
$(eval $(call task_rules,floating_compare))

# help: learning-check-compare  CSI, Baseline-I and CALM on the learning-check task
# help: compare-floating       CSI and Baseline-I on the floating-base H1 demo task
.PHONY: learning-check-compare compare-floating
learning-check-compare: $(check_compare_DIR)/report.md
	@echo "learning-check-compare: report $<, metrics $(check_compare_DIR)/report.json"
compare-floating: $(floating_compare_DIR)/report.md
	@echo "compare-floating: report $<, metrics $(floating_compare_DIR)/report.json"
