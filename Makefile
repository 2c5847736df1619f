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
# whose inputs changed are redone, and `make -j` annotates the videos in parallel. Every
# output is made of the annotations there are now: one deleted, renamed or unlinked is
# gone from the subgraphs, the merge and the trees at the next make. An annotation's file
# name is of letters, digits, '.', '_' and '-' (docs/annotating.md says why); make refuses
# any other before it runs anything.

# No built-in rules: for each of thousands of subgraphs make would otherwise look for a way
# to remake it (from RCS, SCCS, ...), a second of stat calls for 5,000 videos.
MAKEFLAGS  += --no-builtin-rules
.SUFFIXES:
# A symbolic link's time counts too (the later of the link's and its file's): an
# annotation linked to another file, older than its subgraph, is annotated again.
MAKEFLAGS  += --check-symlink-times

# The settings below are taken from make's command line (make BUILD=dir PORT=8000), never
# from the environment: a BUILD or a PORT that a shell or a container happens to export
# would otherwise choose where make writes, what `make clean` removes, or where it serves.
settings := BUILD BUILD_TYPE JOBS BATCH_SIZE LABELS SUBGRAPH_DIR FOON PREFIX FUZZ_SECONDS KEEP_CORPUS PORT
$(foreach setting,$(settings),$(if $(filter environment%,$(origin $(setting))),$(eval undefine $(setting))))

BUILD      ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
JOBS       := $(JOBS)
ANNOTATE   := $(BUILD)/annotator/foon-annotate
MERGE      := $(BUILD)/merger/foon-merge
RETRIEVE   := $(BUILD)/retriever/foon-retrieve
CORPUS     := videos_annotations
UNIVERSAL  := $(BUILD)/universal.txt
TREES      := $(BUILD)/trees
# The merge's options (below, where the merge is): the size of a batch, the labels file
# (LABELS= for none), a folder of subgraphs to merge in place of the corpus's.
BATCH_SIZE   ?= 50
LABELS       ?= $(CORPUS)/labels.yaml
SUBGRAPH_DIR ?=
# make vocabulary FOON=file; make install PREFIX=DIR
FOON         ?=
PREFIX       ?= /usr/local

FUZZ_SECONDS ?= 60
KEEP_CORPUS  ?= 0

# File names are data. Make splits its lists at blanks and reads '$' wherever a name goes
# through $(eval), and a recipe hands names to a shell, which reads quotes, backquotes,
# '$', ';' and '>': an annotation named `id>x`.yaml would have run id. So every path the
# pipeline passes on holds only letters, digits, '.', '_', '-' (and '/' in the paths given
# as variables), and make stops at any other before it reads a rule or runs anything,
# naming it as it is. The checks below never let a name reach $(eval) or a shell: make
# compares a value's characters itself, and the shell that lists a folder gets only the
# folder's (checked) path in its text and prints the names it reads, which make keeps as
# values (a value is never expanded again). Recipes quote every path they pass too.
empty :=
space := $(empty) $(empty)
tab   := $(empty)	$(empty)
define newline


endef
name_chars := a b c d e f g h i j k l m n o p q r s t u v w x y z \
              A B C D E F G H I J K L M N O P Q R S T U V W X Y Z 0 1 2 3 4 5 6 7 8 9 . _ -
# $(call drop_chars,TEXT,CHARS): TEXT without the characters of the list CHARS
drop_chars = $(if $(2),$(call drop_chars,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
# $(call unsafe_path,TEXT): what TEXT holds besides name characters and '/' (a blank shown
# as '?', so that it counts), or '-' for a leading one (it would read as an option); empty
# when TEXT is safe to pass on
unsafe_path = $(call drop_chars,$(subst $(space),?,$(subst $(tab),?,$(subst $(newline),?,$(1)))),$(name_chars) /)$(if $(filter -%,$(firstword $(1))),-)
path_refused = a path the pipeline cannot use safely; use letters, digits, '.', '_', '-' and '/' only, not starting with '-'
name_refused = a file name the pipeline cannot use safely; rename it with letters, digits, '.', '_' and '-' only
kind_refused = not a regular file (a FIFO, a device, a socket or a folder), which the pipeline does not read; remove it
$(foreach variable,BUILD CORPUS LABELS SUBGRAPH_DIR ANNOTATE MERGE RETRIEVE FOON PREFIX,\
  $(if $(call unsafe_path,$($(variable))),$(error $(variable)=$($(variable)): $(path_refused))))
$(if $(call drop_chars,$(BATCH_SIZE),0 1 2 3 4 5 6 7 8 9)$(filter 0%,$(BATCH_SIZE)),\
  $(error BATCH_SIZE=$(BATCH_SIZE): a batch size is a number of subgraphs, 1 or more),\
  $(if $(BATCH_SIZE),,$(error BATCH_SIZE=: a batch size is a number of subgraphs, 1 or more)))
# $(call quote,WORDS): each word single-quoted for a shell (a checked word holds no quote)
quote = $(foreach word,$(1),'$(word)')

# $(call list_names,FOLDER,SUFFIX): the names of FOLDER's files *SUFFIX, in byte order; make
# stops at the first name that holds another character than letters, digits, '.', '_'
# and '-', or that is no regular file (a FIFO would block whatever reads it, make itself
# while it reads these rules: foon-annotate --list-drafts reads the corpus). One shell
# reads the folder (a shell a file would cost seconds for thousands): it prints such a
# name after a tab (two for a file that is not regular), which no name it prints can hold
# (control characters are shown as '?'), or else every name. (A broken symbolic link is
# listed: what reads it says so.)
list_names = $(call names_or_refusal,$(shell cd '$(1)' 2>/dev/null || exit 0; \
  for name in *'$(2)'; do \
    [ -e "$$name" ] || [ -L "$$name" ] || continue; \
    case $$name in (*[!A-Za-z0-9._-]*) \
      printf '\t%s/' '$(1)'; printf '%s' "$$name" | LC_ALL=C tr '\000-\037\177' '[?*]'; exit 0;; esac; \
    [ -f "$$name" ] || [ ! -e "$$name" ] || { printf '\t\t%s/%s' '$(1)' "$$name"; exit 0; }; \
  done; \
  for name in *'$(2)'; do [ -e "$$name" ] || [ -L "$$name" ] && printf '%s\n' "$$name"; done))
names_or_refusal = $(if $(findstring $(tab)$(tab),$(1)),$(error $(subst $(tab),,$(1)): $(kind_refused)),\
  $(if $(findstring $(tab),$(1)),$(error $(subst $(tab),,$(1)): $(name_refused)),$(sort $(1))))

# Goals that use no annotation do not read the corpus: `make clean` works whatever it holds.
no_corpus_goals := clean deps build build-all install deb test test-quick test-sanitize test-tsan fuzz fuzz-long bench bench-report
ifneq ($(if $(MAKECMDGOALS),$(filter-out $(no_corpus_goals),$(MAKECMDGOALS)),all),)
ANNOTATIONS := $(addprefix $(CORPUS)/,$(filter-out labels.yaml,$(call list_names,$(CORPUS),.yaml)))
# Drafts (draft: true: made by foon-annotate --segments, still to complete) are left out
# until they are complete; foon-annotate --list-drafts says which they are, once it is built
# (the pipeline's make runs after the build). It prints paths of the folder's files, whose
# names list_names has checked above; make only compares them.
DRAFTS      := $(if $(wildcard $(ANNOTATE)),$(shell '$(ANNOTATE)' --list-drafts '$(CORPUS)' 2>/dev/null))
ANNOTATIONS := $(filter-out $(DRAFTS),$(ANNOTATIONS))
endif
SUBGRAPHS  := $(patsubst $(CORPUS)/%.yaml,$(BUILD)/subgraphs/%.txt,$(ANNOTATIONS))
SUBGRAPH_JSON := $(SUBGRAPHS:.txt=.json)

# What make wrote stays only while it is of the files there are now. A list of inputs (the
# annotations; each batch's subgraphs and labels file; the batches) is kept in a file,
# rewritten only when it changes: what depends on it is redone when a file goes, which a
# dependency on the files alone cannot see, and only then. Make reads and writes these
# files itself (no shell for each of a hundred batches at every make): the rule of each is
# run at every make, and make redoes what depends on it only if it was rewritten.
# $(call write_if_changed,FILE,WORDS): FILE made to hold WORDS, one a line, unless it
# holds them already. (Compared as words, as make 4.3 reads a file's final newline or not;
# the '|' around both make the comparison exact: a checked word holds none.)
# Not under make -n, which writes nothing (and makes no folder to write into).
write_if_changed = $(if $(dry_run)$(findstring |$(call words_of,$(file <$(1)))|,|$(strip $(2))|),,$(file >$(1),$(call lines,$(2))))
dry_run = $(findstring n,$(firstword -$(MAKEFLAGS)))
words_of = $(strip $(subst $(newline),$(space),$(1)))
lines = $(subst $(space),$(newline),$(strip $(1)))
# $(call safe_words,WORDS): the WORDS that are safe paths. (For the files make wrote, listed
# with $(wildcard), which splits a name with a blank into words: those kept are then also
# filtered to the folder's own paths, so that no piece of a name is taken for another file.)
safe_words = $(foreach word,$(1),$(if $(call unsafe_path,$(word)),,$(word)))

.PHONY: all deps build build-all pipeline universal vocabulary review serve install deb test test-quick test-sanitize test-tsan fuzz fuzz-long bench bench-report clean

all: build
	@$(MAKE) --no-print-directory pipeline

# The lists of inputs are looked at by every make (after the default goal: a rule above
# it would be the default).
FORCE:
.PHONY: FORCE

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B '$(BUILD)' -G Ninja -DCMAKE_BUILD_TYPE='$(BUILD_TYPE)'

# `make` builds the tools (and their man pages and the Python module) only; the tests, the
# benchmarks and what they need are built by `make test`, `make bench` (build-all).
build: deps $(BUILD)/build.ninja
	cmake --build '$(BUILD)' -j $(JOBS) --target tools

build-all: deps $(BUILD)/build.ninja
	cmake --build '$(BUILD)' -j $(JOBS)

$(BUILD)/subgraphs $(BUILD)/batches:
	@mkdir -p -- '$@'

# One subgraph a video, each checked as `foon-annotate --check` checks it (its labels against
# the rest of the corpus), in the lab's text to read and in JSON to merge: the JSON keeps
# where each unit was annotated (the YAML file and line) with the video and its times, so
# that every step of a task tree leads back to its clip. A video whose annotation did not
# change is not redone.
# (The JSON's run says the warnings; the text's, of the same file, only errors.)
$(BUILD)/subgraphs/%.txt: $(CORPUS)/%.yaml $(ANNOTATE) | $(BUILD)/subgraphs
	'$(ANNOTATE)' -q '$<' -o '$@'

$(BUILD)/subgraphs/%.json: $(CORPUS)/%.yaml $(ANNOTATE) | $(BUILD)/subgraphs
	'$(ANNOTATE)' --format json '$<' -o '$@'

# The annotations there are; a subgraph of none of them (its annotation deleted or
# renamed) is removed.
ANNOTATION_LIST := $(BUILD)/annotations.inputs
stale_subgraphs = $(call safe_words,$(filter-out $(SUBGRAPHS) $(SUBGRAPH_JSON),\
                    $(filter $(BUILD)/subgraphs/%.txt $(BUILD)/subgraphs/%.json,\
                      $(wildcard $(BUILD)/subgraphs/*.txt $(BUILD)/subgraphs/*.json))))
$(ANNOTATION_LIST): FORCE | $(BUILD)/subgraphs
	$(call write_if_changed,$@,annotations=$(words $(ANNOTATIONS)) $(ANNOTATIONS))
	$(if $(stale_subgraphs),rm -f -- $(call quote,$(stale_subgraphs)))

# One annotation a video: two files with one video.id (a copy, a video annotated twice)
# are an error naming both, before anything is merged. The ids are read from the JSON
# subgraphs, as the merge sees them; VIDEO_IDS lists each with its file.
VIDEO_IDS := $(BUILD)/video-ids.txt
$(VIDEO_IDS): scripts/check-video-ids $(ANNOTATION_LIST) $(SUBGRAPH_JSON)
	scripts/check-video-ids '$(ANNOTATION_LIST)' '$(BUILD)/subgraphs' '$@'

# The merge is hierarchical, so that `make -j` keeps every core busy on thousands of
# videos: each batch of BATCH_SIZE subgraphs (in name order) is merged on its own, labels
# reconciled, into a pack file (binary, read in place, and it keeps every unit's
# sources); then the batches are merged.
# The result is the flat merge's, byte for byte (tests/corpus/hierarchical_merge.sh).
# To merge a folder of existing subgraphs instead of the corpus's (every *.txt in it, in
# name order):  make universal SUBGRAPH_DIR=folder LABELS=   (LABELS= for no labels file)
# (Expanded once: with thousands of videos, a list made again at every use costs seconds.)
MERGE_INPUTS := $(if $(SUBGRAPH_DIR),$(addprefix $(SUBGRAPH_DIR)/,$(call list_names,$(SUBGRAPH_DIR),.txt)),$(SUBGRAPH_JSON))
# Each batch as "first:last" word numbers, from one shell (a shell a batch costs seconds).
BATCH_RANGES := $(shell n=$(words $(MERGE_INPUTS)); i=1; while [ $$i -le $$n ]; do \
                  echo $$i:$$((i + $(BATCH_SIZE) - 1)); i=$$((i + $(BATCH_SIZE))); done)
BATCH_NUMBERS := $(shell seq 1 $(words $(BATCH_RANGES)))
BATCHES      := $(foreach n,$(BATCH_NUMBERS),$(BUILD)/batches/batch-$(n).foonpack)
BATCH_LISTS  := $(BATCHES:.foonpack=.inputs)
batch_range   = $(subst :, ,$(word $(1),$(BATCH_RANGES)))
batch_members = $(wordlist $(firstword $(call batch_range,$(1))),$(lastword $(call batch_range,$(1))),$(MERGE_INPUTS))

# Rules applied in the batches only: applied again they would chain (a -> b, then b -> c).
# The batches count the labels (each pack keeps its census) and leave judging them to the
# last merge, which judges the whole run's at once and warns as a flat merge would.
# A batch is merged again when its list of subgraphs or its labels file changes, or one of
# them does; the corpus's only once each video is known to be annotated once.
$(BATCHES): $(BUILD)/batches/batch-%.foonpack: $(BUILD)/batches/batch-%.inputs $(LABELS) $(MERGE) \
            $(if $(SUBGRAPH_DIR),,| $(VIDEO_IDS))
	'$(MERGE)' -q --no-likely-duplicates $(if $(LABELS),--labels '$(LABELS)') $(call quote,$(call batch_members,$*)) -o '$@'
$(BATCH_LISTS): $(BUILD)/batches/batch-%.inputs: FORCE | $(BUILD)/batches
	$(call write_if_changed,$@,labels=$(LABELS) $(call batch_members,$*))
# Each batch's subgraphs are its prerequisites. Only the batch's number goes through
# $(eval): the names are a reference in the text it reads, which stay values.
$(foreach n,$(BATCH_NUMBERS),$(eval $$(BUILD)/batches/batch-$(n).foonpack: $$(call batch_members,$(n))))

universal: $(UNIVERSAL)

# The batches are merged once, into the text and the pack; the JSON, for the pipeline, is
# that pack written out (its labels were judged already). They are merged again when a
# batch changes or there are fewer (a batch of files that are gone, removed with its list).
UNIVERSAL_LIST := $(BUILD)/batches/universal.inputs
stale_batches = $(call safe_words,$(filter-out $(BATCHES) $(BATCH_LISTS),\
                  $(filter $(BUILD)/batches/batch-%.foonpack $(BUILD)/batches/batch-%.inputs,\
                    $(wildcard $(BUILD)/batches/batch-*.foonpack $(BUILD)/batches/batch-*.inputs))))
$(UNIVERSAL_LIST): FORCE | $(BUILD)/batches
	$(call write_if_changed,$@,batches=$(words $(BATCHES)) $(BATCHES))
	$(if $(stale_batches),rm -f -- $(call quote,$(stale_batches)))

$(UNIVERSAL): $(BATCHES) $(UNIVERSAL_LIST) $(MERGE)
	'$(MERGE)' -q --stats $(call quote,$(BATCHES)) -o '$@' -o '$(basename $@).foonpack'

$(basename $(UNIVERSAL)).json: $(UNIVERSAL) $(MERGE)
	'$(MERGE)' -q --no-likely-duplicates '$(basename $@).foonpack' -o '$@'

# The labels editors complete in annotations: schemas/vocabulary.schema.json, from the
# pipeline's universal FOON, or from FOON=file (any FOON: make vocabulary FOON=lab.json).
vocabulary: build $(if $(FOON),,$(UNIVERSAL))
	'$(MERGE)' -q '$(if $(FOON),$(FOON),$(basename $(UNIVERSAL)).foonpack)' --write-vocabulary-schema schemas/vocabulary.schema.json

# A review page for every video of the corpus, its index, and a screenshot of one page.
REVIEW := $(BUILD)/review
review: build
	@rm -rf '$(REVIEW)'
	'$(ANNOTATE)' --format html -d '$(REVIEW)' $(call quote,$(ANNOTATIONS))
	chromium --headless --no-sandbox --disable-gpu --user-data-dir='$(REVIEW)/.profile' --window-size=1400,900 \
	  --screenshot='$(REVIEW)/greek-salad.png' 'file://$(abspath $(REVIEW))/greek-salad.html' 2>/dev/null
	@rm -rf '$(REVIEW)/.profile'
	@echo "Review pages: $(REVIEW)/index.html (and a screenshot: $(REVIEW)/greek-salad.png)"

# The review pages of videos_annotations/ served on this machine, each following its file
# as it is saved, until Ctrl-C: foon-annotate --serve (PORT=N for a port of your choice).
PORT ?=
serve: build
	$(if $(call drop_chars,$(PORT),0 1 2 3 4 5 6 7 8 9),$(error PORT=$(PORT): a port is a number))
	'$(ANNOTATE)' --serve '$(CORPUS)' $(if $(PORT),--port '$(PORT)')

# Task trees for the demo goals from the demo kitchen, by every method, as the course's
# text files and as plans; then the summary table.
# A goal without a tree is a row of the summary (and a line saying what is missing), not a
# failed pipeline: foon-retrieve's exit 1 ("not every goal has an executable tree") is
# taken; errors in the inputs (exit 2 and up) stop make. The corpus's vocabulary schema,
# which editors complete labels from, is remade when its labels changed.
pipeline: $(UNIVERSAL) $(basename $(UNIVERSAL)).json $(SUBGRAPHS) $(ANNOTATION_LIST)
	@rm -rf '$(TREES)'
	'$(RETRIEVE)' -q --foon '$(basename $(UNIVERSAL)).foonpack' --kitchen '$(CORPUS)/kitchen.json' --goals '$(CORPUS)/goals.json' -o '$(TREES)' \
	  || [ $$? -eq 1 ]
	'$(RETRIEVE)' -q --foon '$(basename $(UNIVERSAL)).foonpack' --kitchen '$(CORPUS)/kitchen.json' --goals '$(CORPUS)/goals.json' -o '$(TREES)' \
	  --format plan --summary || [ $$? -eq 1 ]
ifeq ($(CORPUS),videos_annotations)
	@'$(MERGE)' -q '$(basename $(UNIVERSAL)).foonpack' --write-vocabulary-schema '$(BUILD)/vocabulary.schema.json'
	@cmp -s '$(BUILD)/vocabulary.schema.json' schemas/vocabulary.schema.json || \
	  { cp '$(BUILD)/vocabulary.schema.json' schemas/vocabulary.schema.json && \
	    echo "schemas/vocabulary.schema.json: remade from the corpus's labels (editors complete them)"; }
endif
	@echo
	@echo "Subgraphs: $(BUILD)/subgraphs/  universal FOON: $(UNIVERSAL) (and .json, with provenance; .foonpack, to query)"
	@echo "Task trees: $(TREES)/output_<METHOD>_<goal>.txt (the course's layout) and .plan.txt (steps to read)"

# The tools, their man pages and completions, the schemas and libfoon (headers, CMake
# package, pkg-config file) under PREFIX; `make install PREFIX=$HOME/.local` needs no root.
install: build-all
	cmake --install '$(BUILD)' --prefix '$(PREFIX)'

# The Debian packages foon (the tools) and libfoon-dev (the library), in $(BUILD)/packages.
deb: build-all
	cd '$(BUILD)' && cpack -G DEB -B packages
	@ls '$(BUILD)'/packages/*.deb

# One stage after the other, even under make -j: the fuzzers' hang limit and the kill
# test's timing want the machine to themselves.
test: deps
	@.ci/check-format
	@$(MAKE) --no-print-directory test-quick
	@$(MAKE) --no-print-directory test-sanitize
	@$(MAKE) --no-print-directory test-tsan
	@$(MAKE) --no-print-directory fuzz

test-quick: build-all
	cd '$(BUILD)' && ctest --output-on-failure -j $(JOBS)

# Every test again, with the sanitizers: any finding fails the test it happens in.
test-sanitize: deps
	cmake -S . -B '$(BUILD)-sanitize' -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOON_SANITIZE=ON \
	  -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build '$(BUILD)-sanitize' -j $(JOBS)
	cd '$(BUILD)-sanitize' && ctest --output-on-failure -j $(JOBS)

# The concurrency tests built with ThreadSanitizer: threads searching one shared FOON,
# read from text and mapped from a pack, must find what one thread finds, and any data race
# fails them. (Only they: the rest of the tests are single-threaded, and ten times slower
# under TSan.)
test-tsan: deps
	cmake -S . -B '$(BUILD)-tsan' -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOON_TSAN=ON -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build '$(BUILD)-tsan' -j $(JOBS) --target foon_dataset_tests
	TSAN_OPTIONS=halt_on_error=1 '$(BUILD)-tsan/tests/foon_dataset_tests' --gtest_filter='Concurrency.*'

# The libFuzzer targets (clang), each for FUZZ_SECONDS.
fuzz: deps
	cmake -S . -B '$(BUILD)-fuzz' -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DFOON_FUZZ=ON -DFOON_BUILD_TESTS=OFF -DFOON_BUILD_BENCHMARKS=OFF
	cmake --build '$(BUILD)-fuzz' -j $(JOBS) --target fuzz_text_reader fuzz_json_reader fuzz_annotation fuzz_kitchen fuzz_pack fuzz_pack_structure fuzz_labels \
	  make_bad_packs
	KEEP_CORPUS=$(KEEP_CORPUS) fuzz/run.sh '$(BUILD)-fuzz' $(FUZZ_SECONDS)

# Each target for 10 minutes; what it finds that reaches new code is merged into
# fuzz/corpus/TARGET, to be committed (fuzz/README.md).
fuzz-long:
	@$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=600 KEEP_CORPUS=1

# The Google Benchmark figures.
bench: build-all
	'$(BUILD)/bench/foon_bench'
	'$(BUILD)/bench/foon_segments_bench'
	@if ls '$(BUILD)'/python/foon.*.so >/dev/null 2>&1; then PYTHONPATH='$(BUILD)/python' bench/python_threads.py; fi

# The scale report: read, merge and retrieve at 10^4..10^6 units, time and memory, the
# growth fitted; writes docs/scale.{md,dat,png} and the table into docs/performance.md.
bench-report: build-all
	@scripts/install-deps report
	bench/report.sh '$(BUILD)'

clean:
	rm -rf -- '$(BUILD)' '$(BUILD)-sanitize' '$(BUILD)-tsan' '$(BUILD)-fuzz'
