# robustness.mk - sanitizers, valgrind, fuzzing and static analysis.
# Included by the top Makefile.
#
#   make sanitize      unit tests rebuilt with ASan + UBSan (no recovery) in
#                      $(BUILD)/sanitize; any report fails
#   make memcheck      unit tests under valgrind memcheck (errors and leaks
#                      fail), built in $(BUILD)/memcheck
#   make fuzz          libFuzzer targets (clang), FUZZ_TIME seconds each on a
#                      scratch copy of the committed corpus
#   make fuzz-replay   replay the committed corpus and regression inputs, then
#                      FUZZ_REPLAY_TIME seconds of fresh fuzzing per target (CI)
#   make fuzz-merge    minimise the scratch corpus (and FUZZ_MERGE_FROM/<target>) into
#                      tests/fuzz/corpus; inputs that fail are left out
#   make lint          cppcheck and clang-tidy on src/ (settings:
#                      tools/lint/cppcheck-suppressions.txt, .clang-tidy);
#                      cppcheck runs for the x86-64 float, double and the M4F
#                      preprocessor configurations
#
# (sanitizer frames are larger: the frame budget is the firmware build's check)
# Options: SAN_CC=$(CC)  FUZZ_CC=clang  FUZZ_TIME=60  FUZZ_REPLAY_TIME=20
#          CPPCHECK=cppcheck  CLANG_TIDY=clang-tidy  VALGRIND=valgrind

SAN_CC        ?= $(CC)
SAN_BUILD     := $(BUILD)/sanitize
SAN_FLAGS     := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer -g
SAN_ENV       := ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:check_initialization_order=1:strict_string_checks=1 \
                 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

MEMCHECK_BUILD := $(BUILD)/memcheck
VALGRIND       ?= valgrind
VALGRIND_FLAGS := --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible \
                  --show-leak-kinds=definite,indirect,possible --track-origins=yes -q
# (not test_fpenv: valgrind runs every program with its own FP mode and
# ignores FTZ/DAZ in MXCSR, so the flush that test checks does not happen)
MEMCHECK_BIN   := $(patsubst tests/unit/%.c,$(MEMCHECK_BUILD)/tests/%,$(filter-out tests/unit/test_fpenv.c,$(TEST_SRC)))

FUZZ_CC          ?= clang
FUZZ_BUILD       := $(BUILD)/fuzz
FUZZ_TIME        ?= 60
FUZZ_REPLAY_TIME ?= 20
FUZZ_TARGETS     := fuzz_config fuzz_process fuzz_gev fuzz_stream fuzz_cli_options fuzz_cli_input
FUZZ_FLAGS       := $(WARN_APP) -g -O2 -fsanitize=fuzzer,address,undefined \
                    -fno-sanitize-recover=all -Iinclude $(FUZZ_EXTRA_CFLAGS)
FUZZ_BIN         := $(addprefix $(FUZZ_BUILD)/,$(FUZZ_TARGETS))
FUZZ_ENV         := ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

CPPCHECK   ?= cppcheck
CLANG_TIDY ?= clang-tidy
LINT_DEFS  := -DCRPFB_OPENMP
CPPCHECK_FLAGS := --std=c99 --language=c --enable=warning,style,performance,portability \
                  --inline-suppr --suppressions-list=tools/lint/cppcheck-suppressions.txt \
                  --error-exitcode=1 --quiet -Iinclude -Isrc \
                  -DCRPFB_MAX_THREADS=1 -D__GNUC__=12
CPPCHECK_HOST := -D__x86_64__ -D__SSE2__
CPPCHECK_M4   := -D__arm__ -D__ARM_ARCH_7EM__ -D__thumb2__

.PHONY: sanitize memcheck fuzz fuzz-build fuzz-replay fuzz-merge lint lint-cppcheck lint-clang-tidy

# ---- sanitizers -----------------------------------------------------------------

sanitize:
	$(SAN_ENV) $(MAKE) --no-print-directory CC='$(SAN_CC)' BUILD=$(SAN_BUILD) OPT='-O1' STACK_LIMIT=65536 \
	  EXTRA_CFLAGS='$(SAN_FLAGS)' TEST_CFLAGS='$(TEST_CFLAGS) $(SAN_FLAGS)' unit
	@echo "sanitize: clean"

# ---- valgrind -------------------------------------------------------------------

memcheck:
	$(MAKE) --no-print-directory BUILD=$(MEMCHECK_BUILD) OPT='-O1 -g' $(MEMCHECK_BIN)
	@set -e; for t in $(MEMCHECK_BIN); do echo "== valgrind $$t"; \
	  CRPFB_TEST_CONFIGS=20000 $(VALGRIND) $(VALGRIND_FLAGS) --suppressions=tools/lint/valgrind.supp $$t; done
	@echo "memcheck: clean"

# ---- fuzzing --------------------------------------------------------------------

# The library for the fuzzers: the ordinary build (per-file kernel flags)
# with the sanitizers and libFuzzer's coverage, no OpenMP.
FUZZ_LIB := $(FUZZ_BUILD)/lib/libcrpfb.a
$(FUZZ_LIB): $(LIB_SRC) $(HEADERS)
	$(MAKE) --no-print-directory CC=$(FUZZ_CC) BUILD=$(FUZZ_BUILD)/lib OPENMP=0 OPT='-O2 -g' \
	  EXTRA_CFLAGS='-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all $(FUZZ_EXTRA_CFLAGS)' \
	  $(FUZZ_LIB)

$(FUZZ_BUILD)/%: tests/fuzz/%.c tests/fuzz/fuzz_common.h $(FUZZ_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(FUZZ_LIB) -lm -o $@

# crpfb-detect's option parser and input readers, with the CLI's sources
# and libraries (cJSON, libsndfile: not instrumented, only the CLI's code is)
FUZZ_CLI_FLAGS = -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Itools/cli \
                 $(shell pkg-config --cflags libcjson sndfile 2>/dev/null)
FUZZ_CLI_LIBS  = $(shell pkg-config --libs libcjson sndfile 2>/dev/null || echo -lcjson -lsndfile)

$(FUZZ_BUILD)/fuzz_cli_options: tests/fuzz/fuzz_cli_options.c tests/fuzz/fuzz_common.h \
                                tools/cli/options.c tools/cli/options.h tools/cli/input.h $(FUZZ_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FUZZ_CLI_FLAGS) $< $(FUZZ_LIB) -lm -o $@

$(FUZZ_BUILD)/fuzz_cli_input: tests/fuzz/fuzz_cli_input.c tests/fuzz/fuzz_common.h \
                              tools/cli/input.c tools/cli/input.h $(FUZZ_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FUZZ_CLI_FLAGS) $< tools/cli/input.c $(FUZZ_LIB) $(FUZZ_CLI_LIBS) -lm -o $@

fuzz-build: $(FUZZ_BIN)

# New inputs go to a scratch corpus so the committed one stays minimal.
fuzz: $(FUZZ_BIN)
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/artifacts; \
	  echo "== $$t for $(FUZZ_TIME) s"; \
	  seeds=$$(test -d tests/fuzz/corpus/$$t && echo tests/fuzz/corpus/$$t || true); \
	  $(FUZZ_ENV) $(FUZZ_BUILD)/$$t -max_total_time=$(FUZZ_TIME) -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t- $(FUZZ_BUILD)/corpus/$$t $$seeds; \
	done

fuzz-replay: $(FUZZ_BIN)
	@set -e; mkdir -p $(FUZZ_BUILD)/artifacts $(FUZZ_BUILD)/logs; for t in $(FUZZ_TARGETS); do \
	  files=$$(find tests/fuzz/corpus/$$t tests/fuzz/regressions/$$t -type f 2>/dev/null | sort); \
	  echo "== $$t: $$(echo $$files | wc -w) committed inputs (corpus and regressions)"; \
	  if [ -n "$$files" ]; then \
	    $(FUZZ_ENV) $(FUZZ_BUILD)/$$t $$files > $(FUZZ_BUILD)/logs/$$t-replay.log 2>&1 || \
	      { grep -E 'runtime error|property violated|ERROR|SUMMARY|Running:' $(FUZZ_BUILD)/logs/$$t-replay.log | tail -8; \
	        echo "fuzz-replay: $$t fails on a committed input (log: $(FUZZ_BUILD)/logs/$$t-replay.log)"; exit 1; }; \
	  fi; \
	  echo "== $$t: $(FUZZ_REPLAY_TIME) s of fresh fuzzing"; \
	  rm -rf $(FUZZ_BUILD)/replay/$$t; mkdir -p $(FUZZ_BUILD)/replay/$$t; \
	  seeds=$$(test -d tests/fuzz/corpus/$$t && echo tests/fuzz/corpus/$$t || true); \
	  $(FUZZ_ENV) $(FUZZ_BUILD)/$$t -max_total_time=$(FUZZ_REPLAY_TIME) -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t- $(FUZZ_BUILD)/replay/$$t $$seeds \
	    > $(FUZZ_BUILD)/logs/$$t-fresh.log 2>&1 || \
	    { grep -E 'runtime error|property violated|ERROR|SUMMARY|Test unit written' $(FUZZ_BUILD)/logs/$$t-fresh.log | tail -8; \
	      echo "fuzz-replay: $$t failed (log: $(FUZZ_BUILD)/logs/$$t-fresh.log)"; exit 1; }; \
	  grep -E '^stat::number_of_executed_units' $(FUZZ_BUILD)/logs/$$t-fresh.log || true; \
	done
	@echo "fuzz-replay: clean"

fuzz-merge: $(FUZZ_BIN)
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p tests/fuzz/corpus/$$t tests/fuzz/corpus/$$t.new $(FUZZ_BUILD)/corpus/$$t; \
	  $(FUZZ_ENV) $(FUZZ_BUILD)/$$t -merge=1 -artifact_prefix=$(FUZZ_BUILD)/artifacts/merge-$$t- tests/fuzz/corpus/$$t.new tests/fuzz/corpus/$$t $(FUZZ_BUILD)/corpus/$$t $(if $(FUZZ_MERGE_FROM),$(FUZZ_MERGE_FROM)/$$t); \
	  rm -rf tests/fuzz/corpus/$$t; mv tests/fuzz/corpus/$$t.new tests/fuzz/corpus/$$t; \
	  echo "$$t: $$(ls tests/fuzz/corpus/$$t | wc -l) inputs"; \
	done

# ---- static analysis ------------------------------------------------------------

lint: lint-cppcheck lint-clang-tidy
	@echo "lint: clean"

lint-cppcheck:
	$(CPPCHECK) $(CPPCHECK_FLAGS) $(CPPCHECK_HOST) src/
	$(CPPCHECK) $(CPPCHECK_FLAGS) $(CPPCHECK_HOST) -DCRPFB_DOUBLE src/
	$(CPPCHECK) $(CPPCHECK_FLAGS) $(CPPCHECK_M4) src/

# each file with its own instruction-set flags (the kernels' intrinsics need them)
lint-clang-tidy:
	@set -e; for f in $(LIB_SRC); do \
	  isa=$$(case $$f in *kernels_avx512.c) echo "-mavx512f -mfma";; *kernels_avx2.c) echo "-mavx2 -mfma";; esac); \
	  $(CLANG_TIDY) --quiet $$f -- -std=c99 -Iinclude -Isrc $(LINT_DEFS) $$isa; \
	  $(CLANG_TIDY) --quiet $$f -- -std=c99 -Iinclude -Isrc -DCRPFB_DOUBLE $$isa; \
	done
