# The two commands of the README:
#   make        builds the tools, then runs the pipeline on the annotations that ship here:
#               videos_annotations/*.yaml --foon-annotate--> build/subgraphs/*.txt
#               --foon-merge--> build/universal.txt --foon-retrieve--> build/trees/
#   make test   builds and runs every test (unit, golden, schema, and the dataset tests on
#               ../shared/data), then all of them again built with AddressSanitizer and
#               UndefinedBehaviorSanitizer (`make test-quick` skips that second run)
# Both install missing Debian packages first (see scripts/install-deps). Only the files
# whose inputs changed are redone, and `make -j` annotates the videos in parallel.

BUILD      ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
ANNOTATE   := $(BUILD)/annotator/foon-annotate
MERGE      := $(BUILD)/merger/foon-merge
RETRIEVE   := $(BUILD)/retriever/foon-retrieve
CORPUS     := videos_annotations
ANNOTATIONS := $(filter-out $(CORPUS)/labels.yaml,$(wildcard $(CORPUS)/*.yaml))
SUBGRAPHS  := $(patsubst $(CORPUS)/%.yaml,$(BUILD)/subgraphs/%.txt,$(ANNOTATIONS))
UNIVERSAL  := $(BUILD)/universal.txt
TREES      := $(BUILD)/trees

FUZZ_SECONDS ?= 60

.PHONY: all deps build pipeline test test-quick test-sanitize fuzz bench clean

all: build
	@$(MAKE) --no-print-directory pipeline

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# One subgraph a video; a video whose annotation did not change is not redone.
$(BUILD)/subgraphs/%.txt: $(CORPUS)/%.yaml $(ANNOTATE)
	@mkdir -p $(@D)
	$(ANNOTATE) $< -o $@

$(UNIVERSAL): $(SUBGRAPHS) $(CORPUS)/labels.yaml $(MERGE)
	$(MERGE) -q --labels $(CORPUS)/labels.yaml --stats $(SUBGRAPHS) -o $@
	$(MERGE) -q --labels $(CORPUS)/labels.yaml $(SUBGRAPHS) -o $(basename $@).json

# Task trees for the demo goals from the demo kitchen, by every method, as the course's
# text files and as plans; then the summary table.
pipeline: $(UNIVERSAL)
	@rm -rf $(TREES)
	$(RETRIEVE) -q --foon $(UNIVERSAL) --kitchen $(CORPUS)/kitchen.json --goals $(CORPUS)/goals.json -o $(TREES)
	$(RETRIEVE) -q --foon $(UNIVERSAL) --kitchen $(CORPUS)/kitchen.json --goals $(CORPUS)/goals.json -o $(TREES) \
	  --format plan --summary
	@echo
	@echo "Subgraphs: $(BUILD)/subgraphs/  universal FOON: $(UNIVERSAL) (and .json, with provenance)"
	@echo "Task trees: $(TREES)/output_<METHOD>_<goal>.txt (the course's layout) and .plan.txt (steps to read)"

test: test-quick test-sanitize

test-quick: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Every test again, with the sanitizers: any finding fails the test it happens in.
test-sanitize: deps
	cmake -S . -B $(BUILD)-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOON_SANITIZE=ON \
	  -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-sanitize -j $(JOBS)
	cd $(BUILD)-sanitize && ctest --output-on-failure -j $(JOBS)

# The libFuzzer targets (clang), each for FUZZ_SECONDS.
fuzz: deps
	cmake -S . -B $(BUILD)-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DFOON_FUZZ=ON -DFOON_BUILD_TESTS=OFF -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-fuzz -j $(JOBS)
	fuzz/run.sh $(BUILD)-fuzz $(FUZZ_SECONDS)

# Google Benchmark figures, then foon-merge timed on synthetic corpora up to 10^6 units.
bench: build
	$(BUILD)/bench/foon_bench
	bench/scale.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(BUILD)-sanitize $(BUILD)-fuzz
