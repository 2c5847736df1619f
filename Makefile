# The two commands of the README:
#   make        builds the tools and runs the main job on the examples that ship here:
#               merges examples/subgraphs, then retrieves task trees for examples/goals.json
#   make test   builds and runs every test (unit, golden, and the dataset tests on ../shared/data)
# Both install missing Debian packages first (see scripts/install-deps).

BUILD      ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
MERGE      := $(BUILD)/merger/foon-merge
RETRIEVE   := $(BUILD)/retriever/foon-retrieve
OUT        := $(BUILD)/examples

.PHONY: all deps build test bench clean

all: build $(OUT)/universal.txt
	@echo
	@echo "Task trees for examples/goals.json from the kitchen examples/kitchen.json, by every method:"
	$(RETRIEVE) --foon $(OUT)/universal.txt --kitchen examples/kitchen.json --goals examples/goals.json -o $(OUT)/trees --format plan -q
	$(RETRIEVE) --foon $(OUT)/universal.txt --kitchen examples/kitchen.json --goals examples/goals.json -o $(OUT)/trees -q --summary
	@echo
	@echo "Merged FOON: $(OUT)/universal.txt (also .json with provenance, .dot to draw)."
	@echo "Task trees: $(OUT)/trees/output_<METHOD>_<goal>.txt (the course's layout) and .plan.txt (steps to read)."

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# The main job: merge the example subgraphs, reconciling their labels.
$(OUT)/universal.txt: build examples/labels.yaml $(wildcard examples/subgraphs/*.txt)
	@mkdir -p $(OUT)
	$(MERGE) --labels examples/labels.yaml --stats examples/subgraphs/*.txt -o $@
	$(MERGE) -q --labels examples/labels.yaml examples/subgraphs/*.txt -o $(OUT)/universal.json
	$(MERGE) -q --labels examples/labels.yaml examples/subgraphs/*.txt -o $(OUT)/universal.dot

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Google Benchmark figures, then foon-merge timed on synthetic corpora up to 10^6 units.
bench: build
	$(BUILD)/bench/foon_bench
	bench/scale.sh $(BUILD)

clean:
	rm -rf $(BUILD)
