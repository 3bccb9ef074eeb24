# One-command setup, build, demo, tests and benchmarks. See README.md.
# Debian's ROS lives in /usr: its python3 must win over pyenv's, which has no ROS modules.
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
SHELL := /bin/bash

WS        := $(CURDIR)/catkin_ws
OUT       := $(CURDIR)/out
JOBS      ?= 2
CMAKE_ARGS := -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3
# devel/setup.bash is not `set -u` safe; source it in a plain shell.
IN_WS     := cd $(WS) && source devel/setup.bash &&

.PHONY: all deps build tests test demo demo-mapping dataset features locales report real-like bench bench-delivery floorplans fuzz reliability clean

all: build

deps:
	@bash scripts/install_deps.sh

# The first configure leaves Python message modules unimportable for tests: configure twice.
build: deps
	@if [ ! -f $(WS)/build/CMakeCache.txt ]; then \
	  cd $(WS) && catkin_make -j$(JOBS) $(CMAKE_ARGS) && catkin_make -j$(JOBS) --force-cmake $(CMAKE_ARGS); \
	else \
	  cd $(WS) && catkin_make -j$(JOBS) $(CMAKE_ARGS); \
	fi

# gtest binaries are not in `all`.
tests: build
	@cd $(WS) && catkin_make -j$(JOBS) tests $(CMAKE_ARGS)

# ctest runs every gtest, rostest and Python test and ends with its summary line: two at a time, the
# rostests (RUN_SERIAL) each alone.
test: tests
	@$(IN_WS) cd build && ctest -j$(JOBS) --output-on-failure --timeout 600

# The whole experiment on the default world: the thesis dataset, then the lab's report and headline table.
demo: build
	@$(MAKE) --no-print-directory dataset
	@$(MAKE) --no-print-directory report

# The simulated ROME maps one room live through the ROS nodes (roslaunch), maps saved under out/.
demo-mapping: build
	@mkdir -p $(OUT) && rm -f $(OUT)/demo_summary.txt
	@echo "demo-mapping: the simulated ROME maps EB 330 of the default world (full log: out/demo.log) ..."
	@$(IN_WS) roslaunch $(CURDIR)/launch/demo_mapping.launch out_dir:=$(OUT) > $(OUT)/demo.log 2>&1 || true
	@if [ -f $(OUT)/demo_summary.txt ] && [ -f $(OUT)/demo_room_eb330.yaml ]; then cat $(OUT)/demo_summary.txt; \
	 else tail -n 30 $(OUT)/demo.log; echo "demo-mapping: no maps were saved under $(OUT)"; exit 1; fi

# The thesis dataset: 10 rooms x 10 maps and 10 doors x 10 maps of the default world, plus out/dataset/index.csv.
# Built next to the old one and swapped in at the end, so an interrupted build loses nothing.
WORLD ?= $(CURDIR)/maps/eb_floor3.world.yaml
ROBOT ?= $(CURDIR)/src/locale_sim/config/rome.yaml
RUNS  ?= 10
SEED  ?= 1
dataset: build
	@mkdir -p $(OUT) && rm -rf $(OUT)/dataset.partial
	@$(WS)/devel/lib/locale_sim/build_dataset --world $(WORLD) --robot $(ROBOT) --runs $(RUNS) --seed $(SEED) \
	  --jobs $(JOBS) --out $(OUT)/dataset.partial
	@rm -rf $(OUT)/dataset.old && { [ ! -d $(OUT)/dataset ] || mv $(OUT)/dataset $(OUT)/dataset.old; } && \
	  mv $(OUT)/dataset.partial $(OUT)/dataset && rm -rf $(OUT)/dataset.old

# The Table 4.1 features of every map set of out/dataset, one CSV row each, labels first.
features: dataset
	@$(WS)/devel/lib/locale_features/dataset_features --dataset $(OUT)/dataset --out $(OUT)/features.csv

# The default world's locale database trained on the dataset (for launch/localization_sim.launch).
locales: dataset
	@$(WS)/devel/lib/locale_manager/build_locale_database --world $(WORLD) --dataset $(OUT)/dataset \
	  --out $(OUT)/eb_floor3.locales.yaml

# The classification lab on a dataset directory with index.csv (default: the one `make dataset` builds):
# out/report.md, out/results.json, out/fig_*.png. The world pairs each door with its room. Several
# directories (DATASET="a b") are several buildings in one experiment, without the default world.
DATASET   ?= $(OUT)/dataset
BOOTSTRAP ?= 200
# The lab runs from the workspace: paths given relative to this directory made absolute.
override OUT     := $(abspath $(OUT))
override WORLD   := $(abspath $(WORLD))
override DATASET := $(abspath $(DATASET))
report: build
	@for d in $(DATASET); do if [ ! -f $$d/index.csv ]; then echo "report: no dataset at $$d (make dataset, or DATASET=dir)"; exit 2; fi; done
	@$(IN_WS) $(WS)/devel/lib/locale_lab/locale_lab --dataset $(DATASET) --out $(OUT) \
	  $(if $(word 2,$(DATASET)),,--world $(WORLD)) --bootstrap $(BOOTSTRAP) --seed $(SEED)

# The default world as a robot of the real logs sees it: a front laser only (rome_front_laser.yaml: 180
# degrees, 30 m, no return at max_range, through windows), rooms visited in part (in a few metres and out),
# doorways passed straight through (inward on even runs, outward on odd: frames 180 degrees apart),
# map frames from the robot's own path, REAL_LIKE_PEOPLE people walking by; REAL_LIKE_ARGS: more
# build_dataset options, REAL_LIKE_LAB: lab options. The dataset in
# out/real_like_dataset, the lab's report in out/real_like/ (report.md, results.json, figures).
REAL_LIKE_ROBOT      ?= $(CURDIR)/src/locale_sim/config/rome_front_laser.yaml
REAL_LIKE_DOOR_VISIT ?= pass
REAL_LIKE_PEOPLE     ?= 3
REAL_LIKE_LAB        ?=
REAL_LIKE_ARGS       ?=
real-like: build
	@mkdir -p $(OUT) && rm -rf $(OUT)/real_like_dataset.partial
	@$(WS)/devel/lib/locale_sim/build_dataset --world $(WORLD) --robot $(REAL_LIKE_ROBOT) --runs $(RUNS) --seed $(SEED) \
	  --jobs $(JOBS) --real-like --door-visit $(REAL_LIKE_DOOR_VISIT) --people $(REAL_LIKE_PEOPLE) \
	  $(REAL_LIKE_ARGS) --out $(OUT)/real_like_dataset.partial
	@rm -rf $(OUT)/real_like_dataset.old && { [ ! -d $(OUT)/real_like_dataset ] || \
	  mv $(OUT)/real_like_dataset $(OUT)/real_like_dataset.old; } && \
	  mv $(OUT)/real_like_dataset.partial $(OUT)/real_like_dataset && rm -rf $(OUT)/real_like_dataset.old
	@$(IN_WS) $(WS)/devel/lib/locale_lab/locale_lab --dataset $(OUT)/real_like_dataset --out $(OUT)/real_like \
	  --world $(WORLD) --bootstrap $(BOOTSTRAP) --seed $(SEED) $(REAL_LIKE_LAB)

bench: locales real-like fuzz
	@mkdir -p $(OUT)
	@$(IN_WS) bash $(CURDIR)/scripts/run_bench.sh $(OUT)/bench.json

# The delivery benchmark alone (part of `make bench`): DELIVERY_RUNS=50 randomised deliveries.
bench-delivery: locales
	@$(IN_WS) bash $(CURDIR)/scripts/run_delivery_bench.sh

# The experiment on real floor plans: FLOORPLANS=folder, laid out like the floor-plan collection (per
# building NAME.png, NAME_furnitures.png, NAME_gt_segmentation.png); both variants of each become a world,
# every explorable locale is mapped FLOORPLAN_RUNS times and the lab classifies each building. Writes
# out/floorplans/ (floorplans.md, floorplans.json, per building its world, dataset and report) and the
# table into out/report.md. A run stopped part way goes on where it stopped (finished buildings are kept);
# FLOORPLAN_FRESH=1 builds them all again. FLOORPLAN_ROWS=dir takes finished rows kept there too (the rows
# of our own full run: src/locale_import/results/floorplans). FLOORPLAN_REAL_LIKE=1: real-like datasets
# (build_dataset --real-like, the front-laser robot) into out/floorplans_real_like/ (its floorplans.md).
# FLOORPLAN_TEXTURE_SEED (default 1): the walls' paint and posters for the cameras; 0: plain walls.
# FLOORPLAN_ROUTES_ONLY=1: nothing built; the rows already in out/floorplans get their route recognition
# made again by today's route_bench (a change to the recogniser or the belief filter alone).
FLOORPLAN_RUNS ?= 10
FLOORPLAN_TEXTURE_SEED ?= 1
floorplans: build
	@if [ -z "$(FLOORPLANS)" ]; then echo "floorplans: give the folder, FLOORPLANS=dir"; exit 2; fi
	@$(IN_WS) /usr/bin/python3 $(CURDIR)/scripts/run_floorplans.py $(abspath $(FLOORPLANS)) \
	  $(OUT)/floorplans$(if $(FLOORPLAN_REAL_LIKE),_real_like) \
	  --runs $(FLOORPLAN_RUNS) --jobs $(JOBS) --seed $(SEED) --bootstrap $(BOOTSTRAP) \
	  $(if $(FLOORPLAN_REAL_LIKE),,--report $(OUT)/report.md) \
	  $(if $(FLOORPLAN_ROWS),--rows $(abspath $(FLOORPLAN_ROWS))) $(if $(FLOORPLAN_FRESH),--fresh) \
	  $(if $(FLOORPLAN_REAL_LIKE),--real-like) --texture-seed $(FLOORPLAN_TEXTURE_SEED) \
	  $(if $(FLOORPLAN_ROUTES_ONLY),--routes-only)

# Every loader fuzzed (libFuzzer, clang-14, AddressSanitizer and UndefinedBehaviorSanitizer): the workspace
# configured once more in its own build and devel directories (build_fuzz, devel_fuzz, -DLOCALE_SANITIZE=ON
# -DLOCALE_FUZZ=ON), then each loader's target FUZZ_SECONDS on a corpus seeded from the repository's
# fixtures: out/fuzz/summary.md (inputs tried, crashes, hangs per loader), findings in out/fuzz/artifacts/.
# FUZZ_LOADERS="rawlog carmen": only those.
FUZZ_SECONDS ?= 60
FUZZ_LOADERS ?=
FUZZ_CMAKE_ARGS := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DLOCALE_SANITIZE=ON -DLOCALE_FUZZ=ON \
  -DCATKIN_ENABLE_TESTING=OFF -DCATKIN_DEVEL_PREFIX=$(WS)/devel_fuzz
fuzz: deps
	@bash scripts/install_deps.sh --fuzz
	@cd $(WS) && catkin_make --build build_fuzz -j$(JOBS) $(FUZZ_CMAKE_ARGS) fuzz_targets
	@rm -rf $(OUT)/fuzz && FUZZ_LOADERS="$(FUZZ_LOADERS)" bash src/locale_fuzz/scripts/run_fuzz.sh $(WS)/devel_fuzz/lib/locale_fuzz $(OUT)/fuzz $(FUZZ_SECONDS)

# Reliability in numbers: the fuzzing of every loader so far.
reliability: fuzz

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/build_fuzz $(WS)/devel_fuzz $(OUT)
