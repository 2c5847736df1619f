# The two commands of the README:
#   make        builds the tools, then runs the pipeline on the annotations that ship here:
#               videos_annotations/*.yaml --foon-annotate--> build/subgraphs/*.json
#               --foon-merge--> build/universal.txt --foon-retrieve--> build/trees/
#               (and build/subgraphs/*.txt, each video's subgraph in the lab's text)
#   make test   checks the C++ format (.clang-format), builds and runs every test (unit,
#               golden, schema, bad-input corpus, nothing lost, and the dataset tests on
#               ../shared/data), then all of them again
#               built with AddressSanitizer and UndefinedBehaviorSanitizer, then the
#               concurrency tests under ThreadSanitizer, then each fuzzer for
#               FUZZ_SECONDS (`make test-quick` runs the first part only)
# Both install missing Debian packages first (see scripts/install-deps). Only the files
# whose inputs changed are redone, and `make -j` annotates the videos in parallel.

# No built-in rules: for each of thousands of subgraphs make would otherwise look for a way
# to remake it (from RCS, SCCS, ...), a second of stat calls for 5,000 videos.
MAKEFLAGS  += --no-builtin-rules
.SUFFIXES:

BUILD      ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
JOBS       := $(JOBS)
ANNOTATE   := $(BUILD)/annotator/foon-annotate
MERGE      := $(BUILD)/merger/foon-merge
RETRIEVE   := $(BUILD)/retriever/foon-retrieve
CORPUS     := videos_annotations
ANNOTATIONS := $(filter-out $(CORPUS)/labels.yaml,$(wildcard $(CORPUS)/*.yaml))
SUBGRAPHS  := $(patsubst $(CORPUS)/%.yaml,$(BUILD)/subgraphs/%.txt,$(ANNOTATIONS))
SUBGRAPH_JSON := $(SUBGRAPHS:.txt=.json)
UNIVERSAL  := $(BUILD)/universal.txt
TREES      := $(BUILD)/trees

FUZZ_SECONDS ?= 60
KEEP_CORPUS  ?= 0

.PHONY: all deps build build-all pipeline universal vocabulary review serve install deb test test-quick test-sanitize test-tsan fuzz fuzz-long bench bench-report clean

all: build
	@$(MAKE) --no-print-directory pipeline

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

# `make` builds the tools (and their man pages and the Python module) only; the tests, the
# benchmarks and what they need are built by `make test`, `make bench` (build-all).
build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS) --target tools

build-all: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# One subgraph a video, in the lab's text to read and in JSON to merge: the JSON keeps
# where each unit was annotated (the YAML file and line) with the video and its times, so
# that every step of a task tree leads back to its clip. A video whose annotation did not
# change is not redone.
$(BUILD)/subgraphs/%.txt: $(CORPUS)/%.yaml $(ANNOTATE)
	@mkdir -p $(@D)
	$(ANNOTATE) $< -o $@

$(BUILD)/subgraphs/%.json: $(CORPUS)/%.yaml $(ANNOTATE)
	@mkdir -p $(@D)
	$(ANNOTATE) --format json $< -o $@

# The merge is hierarchical, so that `make -j` keeps every core busy on thousands of
# videos: each batch of BATCH_SIZE subgraphs (in name order) is merged on its own, labels
# reconciled, into a pack file (binary, read in place, and it keeps every unit's
# sources); then the batches are merged.
# The result is the flat merge's, byte for byte (tests/corpus/hierarchical_merge.sh).
# To merge a folder of existing subgraphs instead of the corpus's (every *.txt in it, in
# name order):  make universal SUBGRAPH_DIR=folder LABELS=   (LABELS= for no labels file)
BATCH_SIZE   ?= 50
LABELS       ?= $(CORPUS)/labels.yaml
SUBGRAPH_DIR ?=
# (Expanded once: with thousands of videos, a list made again at every use costs seconds.)
MERGE_INPUTS := $(if $(SUBGRAPH_DIR),$(sort $(wildcard $(SUBGRAPH_DIR)/*.txt)),$(SUBGRAPH_JSON))
# Each batch as "first:last" word numbers, from one shell (a shell a batch costs seconds).
BATCH_RANGES := $(shell n=$(words $(MERGE_INPUTS)); i=1; while [ $$i -le $$n ]; do \
                  echo $$i:$$((i + $(BATCH_SIZE) - 1)); i=$$((i + $(BATCH_SIZE))); done)
BATCH_NUMBERS := $(shell seq 1 $(words $(BATCH_RANGES)))
BATCHES      := $(foreach n,$(BATCH_NUMBERS),$(BUILD)/batches/batch-$(n).foonpack)
batch_range   = $(subst :, ,$(word $(1),$(BATCH_RANGES)))
batch_members = $(wordlist $(firstword $(call batch_range,$(1))),$(lastword $(call batch_range,$(1))),$(MERGE_INPUTS))

# Rules applied in the batches only: applied again they would chain (a -> b, then b -> c).
# The batches count the labels (each pack keeps its census) and leave judging them to the
# last merge, which judges the whole run's at once and warns as a flat merge would.
define batch_rule
$(BUILD)/batches/batch-$(1).foonpack: $(call batch_members,$(1)) $(LABELS) $(MERGE)
	@mkdir -p $$(@D)
	$(MERGE) -q --no-likely-duplicates $(if $(LABELS),--labels $(LABELS)) $(call batch_members,$(1)) -o $$@
endef
$(foreach n,$(BATCH_NUMBERS),$(eval $(call batch_rule,$(n))))

universal: $(UNIVERSAL)

# The batches are merged once, into the text and the pack; the JSON, for the pipeline, is
# that pack written out (its labels were judged already).
$(UNIVERSAL): $(BATCHES) $(MERGE)
	$(MERGE) -q --stats $(BATCHES) -o $@ -o $(basename $@).foonpack

$(basename $(UNIVERSAL)).json: $(UNIVERSAL) $(MERGE)
	$(MERGE) -q --no-likely-duplicates $(basename $@).foonpack -o $@

# The labels editors complete in annotations: schemas/vocabulary.schema.json, from the
# pipeline's universal FOON, or from FOON=file (any FOON: make vocabulary FOON=lab.json).
FOON ?=
vocabulary: build $(if $(FOON),,$(UNIVERSAL))
	$(MERGE) -q $(if $(FOON),$(FOON),$(basename $(UNIVERSAL)).foonpack) --write-vocabulary-schema schemas/vocabulary.schema.json

# A review page for every video of the corpus, its index, and a screenshot of one page.
REVIEW := $(BUILD)/review
review: build
	@rm -rf $(REVIEW)
	$(ANNOTATE) --format html -d $(REVIEW) $(ANNOTATIONS)
	chromium --headless --no-sandbox --disable-gpu --user-data-dir=$(REVIEW)/.profile --window-size=1400,900 \
	  --screenshot=$(REVIEW)/greek-salad.png file://$(abspath $(REVIEW))/greek-salad.html 2>/dev/null
	@rm -rf $(REVIEW)/.profile
	@echo "Review pages: $(REVIEW)/index.html (and a screenshot: $(REVIEW)/greek-salad.png)"

# The review pages of videos_annotations/ served on this machine, each following its file
# as it is saved, until Ctrl-C: foon-annotate --serve (PORT=N for a port of your choice).
PORT ?=
serve: build
	$(ANNOTATE) --serve $(CORPUS) $(if $(PORT),--port $(PORT))

# Task trees for the demo goals from the demo kitchen, by every method, as the course's
# text files and as plans; then the summary table.
# A goal without a tree is a row of the summary (and a line saying what is missing), not a
# failed pipeline: foon-retrieve's exit 1 ("not every goal has an executable tree") is
# taken; errors in the inputs (exit 2 and up) stop make. The corpus's vocabulary schema,
# which editors complete labels from, is remade when its labels changed.
pipeline: $(UNIVERSAL) $(basename $(UNIVERSAL)).json $(SUBGRAPHS)
	@rm -rf $(TREES)
	$(RETRIEVE) -q --foon $(basename $(UNIVERSAL)).foonpack --kitchen $(CORPUS)/kitchen.json --goals $(CORPUS)/goals.json -o $(TREES) \
	  || [ $$? -eq 1 ]
	$(RETRIEVE) -q --foon $(basename $(UNIVERSAL)).foonpack --kitchen $(CORPUS)/kitchen.json --goals $(CORPUS)/goals.json -o $(TREES) \
	  --format plan --summary || [ $$? -eq 1 ]
ifeq ($(CORPUS),videos_annotations)
	@$(MERGE) -q $(basename $(UNIVERSAL)).foonpack --write-vocabulary-schema $(BUILD)/vocabulary.schema.json
	@cmp -s $(BUILD)/vocabulary.schema.json schemas/vocabulary.schema.json || \
	  { cp $(BUILD)/vocabulary.schema.json schemas/vocabulary.schema.json && \
	    echo "schemas/vocabulary.schema.json: remade from the corpus's labels (editors complete them)"; }
endif
	@echo
	@echo "Subgraphs: $(BUILD)/subgraphs/  universal FOON: $(UNIVERSAL) (and .json, with provenance; .foonpack, to query)"
	@echo "Task trees: $(TREES)/output_<METHOD>_<goal>.txt (the course's layout) and .plan.txt (steps to read)"

# The tools, their man pages and completions, the schemas and libfoon (headers, CMake
# package, pkg-config file) under PREFIX; `make install PREFIX=$HOME/.local` needs no root.
PREFIX ?= /usr/local
install: build-all
	cmake --install $(BUILD) --prefix $(PREFIX)

# The Debian packages foon (the tools) and libfoon-dev (the library), in $(BUILD)/packages.
deb: build-all
	cd $(BUILD) && cpack -G DEB -B packages
	@ls $(BUILD)/packages/*.deb

# One stage after the other, even under make -j: the fuzzers' hang limit and the kill
# test's timing want the machine to themselves.
test: deps
	@.ci/check-format
	@$(MAKE) --no-print-directory test-quick
	@$(MAKE) --no-print-directory test-sanitize
	@$(MAKE) --no-print-directory test-tsan
	@$(MAKE) --no-print-directory fuzz

test-quick: build-all
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Every test again, with the sanitizers: any finding fails the test it happens in.
test-sanitize: deps
	cmake -S . -B $(BUILD)-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOON_SANITIZE=ON \
	  -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-sanitize -j $(JOBS)
	cd $(BUILD)-sanitize && ctest --output-on-failure -j $(JOBS)

# The concurrency tests built with ThreadSanitizer: threads searching one shared FOON,
# read from text and mapped from a pack, must find what one thread finds, and any data race
# fails them. (Only they: the rest of the tests are single-threaded, and ten times slower
# under TSan.)
test-tsan: deps
	cmake -S . -B $(BUILD)-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOON_TSAN=ON -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-tsan -j $(JOBS) --target foon_dataset_tests
	TSAN_OPTIONS=halt_on_error=1 $(BUILD)-tsan/tests/foon_dataset_tests --gtest_filter='Concurrency.*'

# The libFuzzer targets (clang), each for FUZZ_SECONDS.
fuzz: deps
	cmake -S . -B $(BUILD)-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DFOON_FUZZ=ON -DFOON_BUILD_TESTS=OFF -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-fuzz -j $(JOBS) --target fuzz_text_reader fuzz_json_reader fuzz_annotation fuzz_kitchen fuzz_pack fuzz_pack_structure fuzz_labels \
	  make_bad_packs
	KEEP_CORPUS=$(KEEP_CORPUS) fuzz/run.sh $(BUILD)-fuzz $(FUZZ_SECONDS)

# Each target for 10 minutes; what it finds that reaches new code is merged into
# fuzz/corpus/TARGET, to be committed (fuzz/README.md).
fuzz-long:
	@$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=600 KEEP_CORPUS=1

# The Google Benchmark figures.
bench: build-all
	$(BUILD)/bench/foon_bench
	@if ls $(BUILD)/python/foon.*.so >/dev/null 2>&1; then PYTHONPATH=$(BUILD)/python bench/python_threads.py; fi

# The scale report: read, merge and retrieve at 10^4..10^6 units, time and memory, the
# growth fitted; writes docs/scale.{md,dat,png} and the table into docs/performance.md.
bench-report: build-all
	@scripts/install-deps report
	bench/report.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(BUILD)-sanitize $(BUILD)-tsan $(BUILD)-fuzz
