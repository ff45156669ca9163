# csi: one entry point for set-up, build, tests and pipelines. Every target installs what it
# needs first (scripts/install-deps.sh is idempotent and needs root only when something is missing).
BUILD ?= build
OUT ?= out
JOBS ?= $(shell nproc)
# NATIVE=ON compiles with -march=native (faster; binaries then only run on this CPU kind).
NATIVE ?= OFF
CMAKE_FLAGS ?=
# e.g. CTEST_FLAGS="-L shared-data"; `make test` leaves out the `slow` label (make test-slow runs it)
CTEST_FLAGS ?=
BIN := $(BUILD)/bin

# help: build            install the dependencies (scripts/install-deps.sh) and build into BUILD (build/)
# help: test             the test suite (about 20 minutes on 2 cores; the `slow` and `locomotion` labels left out)
# help: test-slow        the H1 learning check (about 7 minutes): CSI performs the commanded skill
# help: test-locomotion  the AlienGo locomotion check's test (about 40 minutes; needs ../shared/data)
# help: test-sanitize    the test suite under ASan + UBSan, then the threaded parts under TSan
# help: fuzz             every parser's libFuzzer target for FUZZ_SECONDS (clang)
# help: probe-values     PROBE_MUTANTS value-level mutants of every input kind through every reader
# help: clean            remove BUILD and OUT
.PHONY: all deps configure build test test-slow test-locomotion test-sanitize fuzz probe-values demo clean help
all: build

# make help: the targets, a line each (the `# help:` lines of the Makefile and pipelines/).
help:
	@sed -n 's/^# help: //p' Makefile pipelines/*.mk

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCSI_NATIVE=$(NATIVE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) -LE 'slow|locomotion' $(CTEST_FLAGS)

# The learning check (about 7 minutes on 2 cores): CSI must perform the commanded skill.
test-slow: build
	cd $(BUILD) && ctest --output-on-failure -L slow $(CTEST_FLAGS)

# The AlienGo locomotion check (about 40 minutes; needs ../shared/data): docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md.
test-locomotion: build
	cd $(BUILD) && ctest --output-on-failure -L locomotion $(CTEST_FLAGS)

# The test suite built with ASan + UBSan in $(SANITIZE_BUILD) (GCC, the same labels as `make
# test`), then the thread pool, the vector environments and MPI training built with
# ThreadSanitizer in $(TSAN_BUILD). A report fails the test it came from. Suppressions (reports
# inside Debian's uninstrumented libraries only): tests/sanitize/.
SANITIZE_BUILD ?= build-sanitize
TSAN_BUILD ?= build-tsan
SANITIZE_CMAKE := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCSI_BUILD_BENCH=OFF
test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCSI_SANITIZE=ON $(SANITIZE_CMAKE)
	cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j$(JOBS) -LE 'slow|locomotion' $(CTEST_FLAGS)
	cmake -S . -B $(TSAN_BUILD) -DCSI_TSAN=ON $(SANITIZE_CMAKE)
	cmake --build $(TSAN_BUILD) -j$(JOBS) --target test_core_core test_env_env mpi_equivalence csi-label csi-train
	cd $(TSAN_BUILD) && TSAN_OPTIONS="suppressions=$(CURDIR)/tests/sanitize/tsan.supp halt_on_error=1" \
	  ctest --output-on-failure -R '^(core/ThreadPool|env/|tools/mpi$$)'

# The value-level probe (tests/probe/probe_values.py): PROBE_MUTANTS mutants of every input kind
# (numbers made extreme, lines repeated or cut, counts past the data) through every tool that
# reads them, one process at a time under 30 s and 4 GB; any crash, hang, memory blow-up, exit 1,
# missing error line or partial output fails it. Its table and findings: OUT/probe/probe.json.
PROBE_MUTANTS ?= 5000
probe-values: build
	rm -rf $(OUT)/probe && mkdir -p $(OUT)/probe
	/usr/bin/python3 tests/probe/probe_values.py --bin $(BUILD)/bin --src . --work $(OUT)/probe/work \
	  --shared $(SHARED_DATA) --mutants $(PROBE_MUTANTS) -o $(OUT)/probe/probe.json

# Every parser's libFuzzer target (tests/fuzz) built with clang, ASan and UBSan in
# $(FUZZ_BUILD), each run FUZZ_SECONDS; a finding fails it and keeps the input in
# tests/fuzz/findings/. `make test` replays the kept corpus without clang.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= artifact npy zip bvh fbx keypoints asf_amc urdf robot_yaml map_yaml manifest frames_json \
  checkpoint_header config_yaml command_script tokenizer wordnet deploy_config
fuzz:
	bash scripts/install-deps.sh --fuzz
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCSI_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCSI_BUILD_BENCH=OFF -DCSI_MPI=OFF
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	bash tests/fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

clean:
	rm -rf $(BUILD) $(OUT)

# SCALE=smoke: every pipeline at a few seconds of training (CI); full: the paper's budgets
# (experiments) and the demo's few-minute training.
SCALE ?= full
ifeq ($(filter $(SCALE),smoke full),)
$(error SCALE must be smoke or full, not '$(SCALE)')
endif
# What SCALE=smoke runs in every pipeline: seconds of training, a handful of short rollouts.
SMOKE_ITERATIONS := 2
SMOKE_TRAIN := --num_envs 8 --horizon 8 --minibatch_size 32 --discriminator_batch 64 --discriminator_updates 1 --checkpoint_every 1
SMOKE_TRAJ := 6
SMOKE_STEPS := 20
SMOKE_APD := --samplings 2
# The learning check's training settings (the demo uses them too).
CHECK_ITERATIONS := 400
CHECK_TRAIN := --config data/train/check_h1.yaml

# The pipelines' Python scripts need numpy and PyYAML: Debian's python3 (scripts/install-deps.sh
# installs them there), not whatever python3 a pyenv or virtualenv puts first on PATH.
PYTHON ?= $(firstword $(wildcard /usr/bin/python3) python3)

include pipelines/task.mk
include pipelines/demo.mk
include pipelines/experiments.mk
include pipelines/comparisons.mk
include pipelines/locomotion.mk
include pipelines/sim2sim.mk
include pipelines/models.mk
