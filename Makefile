# mtac: the two commands are `make all-experiments` and `make test` (see README.md).
# Each does its own set-up: missing Debian packages are installed (as root), external builds
# (a Release Simbody) are found again or rebuilt, then CMake configures and compiles.

SHELL := /bin/bash
MAKEFLAGS += --no-print-directory
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
MTAC := $(BUILD_DIR)/mtac
CMAKE_FLAGS ?=

.PHONY: all deps configure build test all-experiments smoke-chain clean format

all: build

deps:
	@scripts/install_deps.sh
	@scripts/install_web_deps.sh
	@if [ -x scripts/build_simbody.sh ]; then scripts/build_simbody.sh; fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: $(BUILD_DIR)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)
	@$(MAKE) --no-print-directory smoke-chain

# ---- The pipeline -----------------------------------------------------------------------------
#   terrain -> experts + generalist (independent; `make -j2` trains two at once) -> high-level
#   -> evaluate (+ the sim-to-sim evaluation in MuJoCo) -> report
# Every stage is a target of its own and always asks mtac, which skips a stage whose output
# exists, is complete and was made from the same config, inputs and stage version ("up to date"),
# resumes an unfinished training run of the same config, and otherwise runs the stage. Changing a
# YAML key therefore re-runs that stage and what depends on it, and nothing else.
#   PROFILE=smoke|quick|paper  budgets (configs/profiles/); quick's files are NAME.h5, the others'
#                              NAME_PROFILE.h5 (the committed policies are quick's)
#   FORCE=1                    run every stage again from scratch
PROFILE ?= quick
FORCE ?=
STAGE_FLAGS := $(if $(FORCE),--force,)
SUFFIX := $(if $(filter quick,$(PROFILE)),,_$(PROFILE))
EXPERTS := bumpy stairs steps generalist
TERRAINS := bumpy stairs steps generalist eval_rows eval_rows_release test_map test_map_eval
POLICY_DIR := artifacts/policies
# The paper profile runs the paper-scale sweep (30 trials per cell) into reports/paper_scale/.
SWEEP ?= $(if $(filter paper,$(PROFILE)),paper_scale,paper)
RUN_NAME := $(if $(and $(filter paper_scale,$(SWEEP)),$(filter paper,$(PROFILE))),paper_scale,$(SWEEP)$(SUFFIX))
EVAL_FILE := artifacts/eval/$(RUN_NAME).h5
REPORT_DIR := reports/$(RUN_NAME)
# Two trainings at once under -j2 share the cores: one thread each.
TRAIN_THREADS ?= $(if $(filter -j%,$(MAKEFLAGS)),1,$(JOBS))
comma := ,
HIGH_LEVEL_EXPERTS := [$(subst $() ,$(comma) ,$(patsubst %,$(POLICY_DIR)/%$(SUFFIX).h5,bumpy stairs steps))]

.PHONY: terrain experts $(addprefix expert-,$(EXPERTS)) high-level evaluate sim-to-sim report flat

# Stage 1: terrain. Every config in configs/terrain/ becomes artifacts/terrain/NAME.h5 plus a
# shaded top view reports/terrain/NAME.png (full size in every profile).
terrain: build
	@for t in $(TERRAINS); do \
	  $(MTAC) terrain --config configs/terrain/$$t.yaml --out artifacts/terrain/$$t.h5 \
	    --picture reports/terrain/$$t.png $(STAGE_FLAGS) || exit 1; \
	done

# Stage 2: train-expert, each expert on its own curriculum, the generalist on the mixed one.
experts: $(addprefix expert-,$(EXPERTS))

$(addprefix expert-,$(EXPERTS)): expert-%: terrain
	$(MTAC) train-expert --config configs/experts/$*.yaml --profile $(PROFILE) \
	  --out $(POLICY_DIR)/$*$(SUFFIX).h5 --threads $(TRAIN_THREADS) $(STAGE_FLAGS)

# Stage 3: train-high, the MTAC controller over the three frozen experts.
high-level: expert-bumpy expert-stairs expert-steps
	$(MTAC) train-high --config configs/high_level.yaml --profile $(PROFILE) \
	  --set "experts=$(HIGH_LEVEL_EXPERTS)" --out $(POLICY_DIR)/high_level$(SUFFIX).h5 \
	  --threads $(JOBS) $(STAGE_FLAGS)

# Stage 4: evaluate, the sweep of configs/sweeps/$(SWEEP).yaml (rows and test map).
evaluate: high-level expert-generalist
	$(MTAC) evaluate --config configs/sweeps/$(SWEEP).yaml --profile $(PROFILE) \
	  --out $(EVAL_FILE) --threads $(JOBS) $(STAGE_FLAGS)

# Stage 4b: sim-to-sim (docs/simulation.md, "MuJoCo"): the same sweep's evaluation rows with MuJoCo
# stepping the robots, and the flat walker's velocity tracking at 0.5 and 1.0 m/s in both engines.
SIM_TO_SIM_FILE := artifacts/eval/$(RUN_NAME)_mujoco.h5
TRACKING_SPEEDS := 0.5 1.0
TRACKING_FLAGS := $(if $(filter smoke,$(PROFILE)),--episodes 2 --duration 2,--episodes 2 --duration 20)
TRACKING_FILES := $(foreach e,simbody mujoco,$(foreach v,$(TRACKING_SPEEDS),artifacts/eval/flat_$(e)_$(v)mps$(SUFFIX).h5))
sim-to-sim: evaluate
	$(MTAC) evaluate --config configs/sweeps/$(SWEEP).yaml --profile $(PROFILE) --engine mujoco \
	  --set 'test_map.policies=[]' --out $(SIM_TO_SIM_FILE) --threads $(JOBS) $(STAGE_FLAGS)
	@for e in simbody mujoco; do for v in $(TRACKING_SPEEDS); do \
	  $(MTAC) play --policy $(POLICY_DIR)/flat.h5 --command $$v 0 0 $(TRACKING_FLAGS) \
	    --engine $$e --out artifacts/eval/flat_$${e}_$${v}mps$(SUFFIX).h5 \
	    --threads $(JOBS) $(STAGE_FLAGS) || exit 1; \
	done; done

# Stage 5: report, tables beside the paper's numbers and plots, in $(REPORT_DIR)/; a run's
# conclusions written for the reader (experiments/$(RUN_NAME)/conclusion.md), when there are
# any, head its README.
CONCLUSION := $(wildcard experiments/$(RUN_NAME)/conclusion.md)
report: evaluate sim-to-sim
	$(MTAC) report --in $(EVAL_FILE) --out $(REPORT_DIR) $(if $(CONCLUSION),--conclusion $(CONCLUSION),) \
	  --sim-to-sim $(SIM_TO_SIM_FILE) $(addprefix --tracking ,$(TRACKING_FILES)) $(STAGE_FLAGS)

all-experiments: build
	@$(MAKE) --no-print-directory report
	@scripts/run_summary.sh $(REPORT_DIR)

# Named experiments (experiments/NAME/experiment.mk): each binds configs, a profile and a sweep
# to a target of its own.
include $(wildcard experiments/*/experiment.mk)

# The flat-ground walking milestone (not part of the paper's tables); the committed policy ran
# 5250 iterations at the quick profile (docs/training.md, "Flat ground").
FLAT_ITERATIONS := $(if $(filter quick,$(PROFILE)),--set train.max_iterations=5250,)
flat: build
	$(MTAC) train-expert --config configs/experts/flat.yaml --profile $(PROFILE) \
	  $(FLAT_ITERATIONS) --out $(POLICY_DIR)/flat$(SUFFIX).h5 $(STAGE_FLAGS)

# The whole chain at the smoke profile (seconds per stage), checked for every expected output.
smoke-chain: build
	@$(MAKE) --no-print-directory all-experiments PROFILE=smoke
	@scripts/check_report.sh reports/$(SWEEP)_smoke

format:
	clang-format -i $$(git ls-files 'src/*.cc' 'src/*.h' 'tests/*.cc' 'tests/*.h')

clean:
	rm -rf $(BUILD_DIR)
