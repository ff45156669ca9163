# csi: one entry point for set-up, build, tests and pipelines. Every target installs what it
# needs first (scripts/install-deps.sh is idempotent and needs root only when something is missing).
BUILD ?= build
OUT ?= out
JOBS ?= $(shell nproc)
# NATIVE=ON compiles with -march=native (faster; binaries then only run on this CPU kind).
NATIVE ?= OFF
CMAKE_FLAGS ?=
# e.g. CTEST_FLAGS="-LE slow" or "-L shared-data"
CTEST_FLAGS ?=
BIN := $(BUILD)/bin

.PHONY: all deps configure build test demo clean
all: build

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCSI_NATIVE=$(NATIVE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) $(CTEST_FLAGS)

clean:
	rm -rf $(BUILD) $(OUT)

include pipelines/demo.mk
