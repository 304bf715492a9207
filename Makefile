# gallop -- galloping of iced suspended cables.
#
#   make demo    install missing Debian packages, build, run the benchmark
#   make test    build and run the Criterion test suite
#   make paper   regenerate the paper's figures and tables in results/
#   make bench   performance benchmarks (not part of the tests)
#   make test-sanitize, make fuzz, make CC=clang test, make test-repro,
#   make test-scripts
#                reliability checks (docs/reliability.md; .ci/run runs them)

CC       ?= gcc
CFLAGS   ?= -O2 -g
CFLAGS   += -std=c11 -Wall -Wextra -D_DEFAULT_SOURCE -I/usr/include/suitesparse -Isrc
CFLAGS   += $(SANITIZE)
LDLIBS   := -lsundials_idas -lsundials_cvode -lsundials_arkode -lsundials_kinsol \
            -lsundials_sunlinsolklu -lsundials_sunlinsoldense -lsundials_sunmatrixsparse \
            -lsundials_sunmatrixdense -lsundials_nvecserial -lsundials_generic \
            -lklu -larpack -lnlopt -llapack -lblas -lconfig -lgsl -lgslcblas -lm

BUILD    := build$(if $(findstring clang,$(notdir $(firstword $(CC)))),-clang)
DEBS     := gcc libc6-dev libsundials-dev libsuitesparse-dev libnlopt-dev liblapack-dev libconfig-dev \
            libgsl-dev gnuplot-nox libcriterion-dev libarpack2-dev \
            python3-meshio libopenmpi-dev openmpi-bin

LIB_SRC  := $(filter-out src/cli/%,$(wildcard src/*/*.c))
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ  := $(patsubst %.c,$(BUILD)/%.o,$(filter-out src/cli/study_mpi.c,$(wildcard src/cli/*.c)))

# MPI for `gallop study` under mpirun (docs/study-format.md): on when mpicc
# exists, off with `make MPI=0` (then gallop study runs serially only).  Only
# src/cli/study_mpi.c includes mpi.h; gallop is linked with mpicc, the
# library and the tests never see MPI.  Switching MPI rebuilds cmd_study.o.
.DEFAULT_GOAL := all
MPICC    ?= mpicc
MPI      ?= $(if $(shell command -v $(MPICC) 2>/dev/null),1,0)
GALLOP_LD := $(CC)
ifeq ($(MPI),1)
CLI_OBJ  += $(BUILD)/src/cli/study_mpi.o
GALLOP_LD := $(MPICC)
$(BUILD)/src/cli/study_mpi.o: src/cli/study_mpi.c
	@mkdir -p $(dir $@)
	$(MPICC) $(CFLAGS) -MMD -MP -c $< -o $@
$(BUILD)/src/cli/cmd_study.o: CFLAGS += -DGALLOP_MPI
endif
$(BUILD)/src/cli/cmd_study.o: $(BUILD)/mpi-$(MPI).stamp
$(BUILD)/mpi-$(MPI).stamp:
	@mkdir -p $(BUILD) && rm -f $(BUILD)/mpi-*.stamp && touch $@
TEST_SRC := $(wildcard tests/*.c)
TEST_OBJ := $(TEST_SRC:%.c=$(BUILD)/%.o)
DEPS     := $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(TEST_OBJ:.o=.d)

GALLOP   := $(BUILD)/gallop
TESTBIN  := $(BUILD)/test_gallop
JOBS     ?= 2

.PHONY: all demo test paper bench deps clean install
BENCHBIN := $(BUILD)/bench_gallop
all: $(GALLOP)

# Installs only what is missing, so a machine that has everything is not touched.
deps:
	@missing=""; for p in $(DEBS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -ne 0 ]; then echo "error: installing packages needs root (or run: sudo make deps)" >&2; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/libgallop.a: $(LIB_OBJ)
	$(AR) rcs $@ $^

$(GALLOP): $(CLI_OBJ) $(BUILD)/libgallop.a $(BUILD)/mpi-$(MPI).stamp
	$(GALLOP_LD) $(CFLAGS) -o $@ $(CLI_OBJ) $(BUILD)/libgallop.a $(LDLIBS)

# The allocation wrappers of tests/test_reliability.c (malloc failure
# injection) see the allocations of the tests and of libgallop.a.
TEST_WRAP := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc

$(TESTBIN): $(TEST_OBJ) $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) $(TEST_WRAP) -o $@ $^ -lcriterion $(LDLIBS)

test: deps
	$(MAKE) --no-print-directory $(GALLOP) $(TESTBIN)
	$(TESTBIN) --jobs $(JOBS)

demo: deps
	$(MAKE) --no-print-directory $(GALLOP)
	$(GALLOP) check models/benchmark/benchmark.cfg
	$(GALLOP) static models/benchmark/benchmark.cfg --nodes results/benchmark_selfweight_nodes.csv
	$(GALLOP) onset models/benchmark/S1.cfg --out results/onset_S1.csv
	@echo "demo done: the full study (figures and tables in results/) is 'make paper', about 2 minutes"

$(BENCHBIN): bench/bench.c $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

# Performance on one core (not part of the tests): bench/results.csv and the
# table for docs/performance.md; then the cost of gallop study on 1 and 2
# MPI ranks (bench/study.sh: bench/study_results.csv).
bench: deps
	$(MAKE) --no-print-directory $(BENCHBIN)
	taskset -c 0 $(BENCHBIN) $(CURDIR)
	$(MAKE) --no-print-directory $(GALLOP)
	GALLOP=$(GALLOP) bench/study.sh

# The paper's figures and tables, from nothing (scripts/paper.sh says what).
paper: deps
	$(MAKE) --no-print-directory $(GALLOP)
	GALLOP=$(GALLOP) scripts/paper.sh

install: $(GALLOP)
	install -D -m 755 $(GALLOP) $(DESTDIR)$(or $(PREFIX),/usr/local)/bin/gallop

clean:
	rm -rf $(BUILD)

# ---- reliability: sanitizers, fuzzing, clang, reproducibility (issue 14) ----
# The sanitizer, clang and fuzz builds have build directories of their own
# (build-san/, build-clang/, build-fuzz/), so they never mix with build/.
SAN_FLAGS  := -O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_FLAGS := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_TIME  ?= 60
FUZZ_DEBS  := clang libclang-rt-14-dev
FUZZERS    := model table
OPENBLAS_DEB := libopenblas0-pthread
LSAN_ENV   := LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0

.PHONY: test-sanitize test-clang fuzz fuzz-build fuzz-replay fuzz-deps test-repro test-scripts

# The suite under ASan + UBSan (gcc): any report aborts the test's worker,
# which Criterion counts as a crash, and the run fails (docs/reliability.md).
test-sanitize: deps
	$(MAKE) --no-print-directory BUILD=build-san SANITIZE="$(SAN_FLAGS)" build-san/test_gallop
	ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:$(ASAN_OPTIONS) $(LSAN_ENV) \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1:$(UBSAN_OPTIONS) \
	  build-san/test_gallop --jobs $(JOBS)

test-clang: fuzz-deps
	$(MAKE) --no-print-directory CC=clang test

fuzz-deps:
	@$(MAKE) --no-print-directory deps DEBS="$(FUZZ_DEBS)"

$(BUILD)/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_io.c $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

fuzz-build: fuzz-deps
	$(MAKE) --no-print-directory BUILD=build-fuzz CC=clang SANITIZE="$(FUZZ_FLAGS)" \
	  $(FUZZERS:%=build-fuzz/fuzz_%)

# The committed corpus replayed (every input must pass), then a campaign of
# FUZZ_TIME seconds per harness; new inputs go to build-fuzz/corpus_*, crash
# reproducers to build-fuzz/ (crash-*, leak-*, timeout-*, oom-*).
fuzz-replay: fuzz-build
	for f in $(FUZZERS); do $(LSAN_ENV) \
	  build-fuzz/fuzz_$$f -runs=0 -rss_limit_mb=2048 -timeout=10 tests/fuzz/corpus_$$f || exit 1; done

fuzz: fuzz-replay
	for f in $(FUZZERS); do mkdir -p build-fuzz/corpus_$$f; $(LSAN_ENV) \
	  build-fuzz/fuzz_$$f -max_total_time=$(FUZZ_TIME) -rss_limit_mb=2048 -timeout=10 -max_len=8192 \
	    -dict=tests/fuzz/gallop.dict -artifact_prefix=build-fuzz/ -print_final_stats=1 \
	    build-fuzz/corpus_$$f tests/fuzz/corpus_$$f || exit 1; done

# Command-line checks that need the gallop binary (tests/scripts/).
test-scripts: deps
	$(MAKE) --no-print-directory $(GALLOP)
	tests/scripts/check_jacobian.sh $(GALLOP)

# One short run under reference LAPACK and OpenBLAS (tests/scripts/repro_lapack.sh).
# OpenBLAS is the installed $(OPENBLAS_DEB) if there is one, else that Debian
# package unpacked into build/openblas, NOT installed: installing it would
# switch the system's liblapack.so.3 alternative for every program.
test-repro: deps
	$(MAKE) --no-print-directory $(GALLOP)
	@ob=/usr/lib/$$(gcc -print-multiarch)/openblas-pthread; \
	if [ ! -e $$ob/liblapack.so.3 ]; then ob=$(CURDIR)/$(BUILD)/openblas/usr/lib/$$(gcc -print-multiarch)/openblas-pthread; \
	  if [ ! -e $$ob/liblapack.so.3 ]; then mkdir -p $(BUILD)/openblas && \
	    (cd $(BUILD)/openblas && apt-get download -q $(OPENBLAS_DEB) && dpkg-deb -x $(OPENBLAS_DEB)_*.deb .) || \
	    echo "test-repro: could not fetch $(OPENBLAS_DEB)"; fi; fi; \
	tests/scripts/repro_lapack.sh $(GALLOP) $$ob
# ---- end of the reliability block ----

-include $(DEPS)
