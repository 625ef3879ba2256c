# mtac: the two commands are `make all-experiments` and `make test` (see README.md).
# Each does its own set-up: missing Debian packages are installed (as root), external builds
# (a Release Simbody) are found again or rebuilt, then CMake configures and compiles.

SHELL := /bin/bash
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
MTAC := $(BUILD_DIR)/mtac
CMAKE_FLAGS ?=

.PHONY: all deps configure build test all-experiments terrain experts flat clean format

all: build

deps:
	@scripts/install_deps.sh
	@if [ -x scripts/build_simbody.sh ]; then scripts/build_simbody.sh; fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: $(BUILD_DIR)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# ---- The pipeline -----------------------------------------------------------------------------
# Stage 1: terrain. Every config in configs/terrain/ becomes artifacts/terrain/NAME.h5 plus a
# shaded top view reports/terrain/NAME.png.
TERRAIN_CONFIGS := $(wildcard configs/terrain/*.yaml)
TERRAIN_FILES := $(patsubst configs/terrain/%.yaml,artifacts/terrain/%.h5,$(TERRAIN_CONFIGS))

terrain: build
	@$(MAKE) --no-print-directory $(TERRAIN_FILES)

artifacts/terrain/%.h5: configs/terrain/%.yaml $(MTAC)
	$(MTAC) terrain --config $< --out $@ --picture reports/terrain/$*.png

# Stage 2: train-expert. Each expert trains on its own curriculum; the generalist on the mixed
# one. Independent of each other, so `make -j2 experts` trains two at once (one thread each).
# An existing policy file is kept (delete it to retrain); stage skipping by recorded config is
# still to come.
PROFILE ?= quick
EXPERTS := bumpy stairs steps generalist
POLICY_DIR := artifacts/policies
ifeq ($(PROFILE),quick)
POLICY_SUFFIX :=
else
POLICY_SUFFIX := _$(PROFILE)
endif
POLICY_FILES := $(patsubst %,$(POLICY_DIR)/%$(POLICY_SUFFIX).h5,$(EXPERTS))
TRAIN_THREADS ?= $(if $(filter -j%,$(MAKEFLAGS)),1,$(JOBS))

experts: terrain
	@$(MAKE) --no-print-directory $(POLICY_FILES)

$(POLICY_DIR)/%$(POLICY_SUFFIX).h5: | configs/experts/%.yaml configs/profiles/$(PROFILE).yaml artifacts/terrain/%.h5
	$(MTAC) train-expert --config configs/experts/$*.yaml --profile $(PROFILE) --out $@ --threads $(TRAIN_THREADS)

# The flat-ground walking milestone (not part of the paper's tables).
flat: build
	$(MTAC) train-expert --config configs/experts/flat.yaml --profile $(PROFILE) --out $(POLICY_DIR)/flat$(POLICY_SUFFIX).h5

all-experiments: build
	@$(MAKE) --no-print-directory terrain
	@$(MAKE) --no-print-directory experts

format:
	clang-format -i $$(git ls-files 'src/*.cc' 'src/*.h' 'tests/*.cc' 'tests/*.h')

clean:
	rm -rf $(BUILD_DIR)
