# gallop -- galloping of iced suspended cables.
#
#   make demo    install missing Debian packages, build, run the benchmark
#   make test    build and run the Criterion test suite
#   make paper   regenerate the paper's figures and tables in $(OUT)/paper (ignored by git)
#   make publish copy them into results/, the tracked copy the docs link (on purpose only)
#   make bench   performance benchmarks (not part of the tests)
#   make install / uninstall   PREFIX (default /usr/local) and DESTDIR
#   make sundials-opt          an optimized SUNDIALS in sundials-opt/prefix;
#                              make SUNDIALS_DIR=/path builds against any SUNDIALS
#   make test-sanitize, make fuzz, make CC=clang test, make test-repro,
#   make test-scripts
#                reliability checks (docs/reliability.md; .ci/run runs them)

CC       ?= gcc
# -O3 -fno-math-errno: the 600 s run of the five-span section 20 % faster
# than -O2 (sqrt inline, the element loops vectorized), to the same bits
# (docs/performance.md, 6c).
CFLAGS   ?= -O3 -g -fno-math-errno
CFLAGS   += -std=c11 -Wall -Wextra -D_DEFAULT_SOURCE -I/usr/include/suitesparse -Isrc

# SUNDIALS: Debian's packages by default; SUNDIALS_DIR=/path (a prefix with
# include/ and lib/, as a cluster module or a Spack build has) takes that
# one, found at run time through the rpath.
SUNDIALS_DIR ?=
ifneq ($(SUNDIALS_DIR),)
CFLAGS   := -I$(SUNDIALS_DIR)/include $(CFLAGS)
SUNDIALS_LIBDIR := $(firstword $(wildcard $(SUNDIALS_DIR)/lib/libsundials_idas.so $(SUNDIALS_DIR)/lib64/libsundials_idas.so))
LDFLAGS  += -L$(dir $(SUNDIALS_LIBDIR)) -Wl,-rpath,$(dir $(SUNDIALS_LIBDIR))
endif
CFLAGS   += $(SANITIZE)
LDLIBS   := -lsundials_idas -lsundials_cvode -lsundials_arkode -lsundials_kinsol \
            -lsundials_sunlinsolklu -lsundials_sunlinsoldense -lsundials_sunlinsolspgmr -lsundials_sunmatrixsparse \
            -lsundials_sunmatrixdense -lsundials_nvecserial -lsundials_generic \
            -lklu -lsuitesparseconfig -larpack -lnlopt -llapack -lblas -lconfig -lgsl -lgslcblas -lnettle -lm

BUILD    := build$(if $(findstring clang,$(notdir $(firstword $(CC)))),-clang)
# Where make demo and make paper write: ignored by git (results/ is the
# curated copy that docs/ links, refreshed by make publish).
OUT      := out
PREFIX   ?= /usr/local
DATADIR  := $(PREFIX)/share/gallop
VERSION  := 0.13.0
# The commit, embedded at build time: from git in a checkout (+modified if
# src/ or the Makefile differ from it), from .gallop-commit in a tarball of
# make dist, else "unknown (no git)".
GALLOP_GIT := $(shell if [ "$$(git -C $(CURDIR) rev-parse --show-toplevel 2>/dev/null)" = "$(CURDIR)" ]; then \
                git -C $(CURDIR) rev-parse --short=12 HEAD; \
                git -C $(CURDIR) diff --quiet HEAD -- src Makefile || echo '+modified'; \
              elif [ -f $(CURDIR)/.gallop-commit ]; then cat $(CURDIR)/.gallop-commit; \
              else echo 'unknown (no git)'; fi | tr -d '\n')
DEBS     := gcc libc6-dev libsundials-dev libsuitesparse-dev libnlopt-dev liblapack-dev libconfig-dev \
            libgsl-dev gnuplot-nox libcriterion-dev libarpack2-dev \
            python3-meshio libopenmpi-dev openmpi-bin nettle-dev

# src/<layer>/*.c and src/analysis/<family>/*.c (docs/contributing.md)
LIB_SRC  := $(filter-out src/cli/%,$(wildcard src/*/*.c src/*/*/*.c))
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

.PHONY: all demo test paper publish bench docs dist deps clean install uninstall sundials-opt FORCE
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

# Version and commit (cli_version.o), data directory (model_aero_table.o): each
# object is rebuilt only when its value changes (the stamp files hold them).
$(BUILD)/version.stamp: FORCE
	@mkdir -p $(BUILD); v='$(VERSION) $(GALLOP_GIT) $(SUNDIALS_DIR)'; \
	  [ -f $@ ] && [ "$$(cat $@)" = "$$v" ] || echo "$$v" > $@
$(BUILD)/datadir.stamp: FORCE
	@mkdir -p $(BUILD); v='$(DATADIR)'; [ -f $@ ] && [ "$$(cat $@)" = "$$v" ] || echo "$$v" > $@
$(BUILD)/src/cli/cli_version.o: $(BUILD)/version.stamp
$(BUILD)/src/cli/cli_version.o: CFLAGS += -DGALLOP_VERSION='"$(VERSION)"' -DGALLOP_GIT='"$(GALLOP_GIT)"'
$(BUILD)/src/model/model_aero_table.o: $(BUILD)/datadir.stamp
$(BUILD)/src/model/model_aero_table.o: CFLAGS += -DGALLOP_DATADIR='"$(DATADIR)"'
$(BUILD)/src/cli/cli_opts.o: $(BUILD)/datadir.stamp
$(BUILD)/src/cli/cli_opts.o: CFLAGS += -DGALLOP_DATADIR='"$(DATADIR)"'

$(GALLOP): $(CLI_OBJ) $(BUILD)/libgallop.a $(BUILD)/mpi-$(MPI).stamp
	$(GALLOP_LD) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(BUILD)/libgallop.a $(LDLIBS)

# The allocation wrappers of tests/test_reliability.c (malloc failure
# injection) see the allocations of the tests and of libgallop.a.
TEST_WRAP := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc

$(TESTBIN): $(TEST_OBJ) $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) $(LDFLAGS) $(TEST_WRAP) -o $@ $^ -lcriterion $(LDLIBS)

# The Criterion suite, then the command-line layer (tests/cli: the commands
# of README.md and docs/cli.md, --help of every command, make install into a
# DESTDIR), then docs/verification.md's generated figures.
test: deps
	$(MAKE) --no-print-directory $(GALLOP) $(TESTBIN)
	$(TESTBIN) --jobs $(JOBS) > $(BUILD)/test_output.txt 2>&1; rc=$$?; cat $(BUILD)/test_output.txt; exit $$rc
	GALLOP=$(GALLOP) CLI_NUMBERS=$(BUILD)/cli_numbers.txt tests/cli/run.sh
	$(if $(filter build,$(BUILD)),$(MAKE) --no-print-directory docs,@echo "docs/verification.md is generated from the gcc build only (make test)")

demo: deps
	$(MAKE) --no-print-directory $(GALLOP)
	$(GALLOP) check models/benchmark/S1_graded24.cfg
	$(GALLOP) static models/benchmark/S1_graded24.cfg --nodes $(OUT)/demo/S1_graded24_selfweight_nodes.csv
	$(GALLOP) onset models/benchmark/S1_graded24.cfg --out $(OUT)/demo/onset_S1_graded24.csv
	@echo "demo done (CSV in $(OUT)/demo): the full study is 'make paper' (about 110 min of CPU with the branches, see docs/results.md)"

$(BENCHBIN): bench/bench.c $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/bench_sections: bench/sections.c $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# Performance on one core (not part of the tests): the CSV and the tables of
# docs/performance.md, written to $(OUT)/bench (make publish copies the CSV
# to bench/results.csv).
# With sundials-opt/prefix built (make sundials-opt), the 600 s IDA run is
# measured again, in the same make bench, with a second binary linked
# against the optimized SUNDIALS, and the ratio is printed and recorded.
SUNOPT      := $(CURDIR)/sundials-opt/prefix
BENCHBINOPT := $(BUILD)/bench_gallop_sundials_opt
bench: deps
	$(MAKE) --no-print-directory $(BENCHBIN)
	@mkdir -p $(OUT)/bench
	taskset -c 0 $(BENCHBIN) $(CURDIR) all $(OUT)/bench/results.csv
	@if [ -f $(SUNOPT)/lib/libsundials_idas.so ]; then \
	  $(MAKE) --no-print-directory $(BENCHBINOPT) && \
	  scripts/bench_sundials_ratio.sh $(BENCHBIN) $(BENCHBINOPT) $(OUT)/bench/results.csv; \
	else echo "bench: no optimized SUNDIALS (make sundials-opt): packaged library only"; fi
	$(MAKE) --no-print-directory $(GALLOP)
	GALLOP=$(GALLOP) bench/study.sh
	GALLOP=$(GALLOP) bench/branch.sh
	GALLOP=$(GALLOP) bench/onset_curve.sh
	$(MAKE) --no-print-directory $(BUILD)/bench_sections
	BENCH_SECTIONS=$(BUILD)/bench_sections bench/sections.sh

$(BENCHBINOPT): bench/bench.c $(BUILD)/libgallop.a
	$(CC) -I$(SUNOPT)/include $(CFLAGS) -o $@ $^ -L$(SUNOPT)/lib -Wl,-rpath,$(SUNOPT)/lib $(LDLIBS)

# Debian's SUNDIALS 6.4.1 source package, built with -O3 and KLU into
# sundials-opt/prefix (git-ignored; scripts/sundials_opt.sh says how).
sundials-opt:
	scripts/sundials_opt.sh sundials-opt

# The paper's figures and tables, from nothing, into $(OUT)/paper
# (scripts/paper.sh says what); results/ is not touched.
paper: deps
	$(MAKE) --no-print-directory $(GALLOP)
	GALLOP=$(GALLOP) PAPER_OUT=$(OUT)/paper scripts/paper.sh

# Publish the last make paper / make bench into the tracked copies the docs
# link (results/, bench/results.csv): on purpose only, then commit.
publish:
	@[ -d $(OUT)/paper ] || { echo "publish: run make paper first" >&2; exit 1; }
	find $(OUT)/paper -maxdepth 1 -type f -exec cp {} results/ \;
	@if [ -f $(OUT)/bench/results.csv ]; then cp $(OUT)/bench/results.csv bench/; fi
	@echo "published into results/ (and bench/): review git diff, then commit"

# A source tarball of HEAD that knows its commit (.gallop-commit), in $(OUT).
dist:
	@mkdir -p $(OUT)/dist/gallop-$(VERSION)
	git archive --format=tar --prefix=gallop-$(VERSION)/ -o $(OUT)/gallop-$(VERSION).tar HEAD
	git rev-parse --short=12 HEAD > $(OUT)/dist/gallop-$(VERSION)/.gallop-commit
	tar -rf $(OUT)/gallop-$(VERSION).tar -C $(OUT)/dist gallop-$(VERSION)/.gallop-commit
	gzip -f $(OUT)/gallop-$(VERSION).tar
	@echo "$(OUT)/gallop-$(VERSION).tar.gz"

# docs/verification.md's generated block, from the test output (tests/cli);
# docs/cli.md's columns; and the checks that the tree keeps the plan of
# docs/contributing.md (layers, no circles, every folder and command drawn).
# (The Arnoldi tests log their figures only with --verbose: run them again so.)
docs:
	$(TESTBIN) --filter 'arpack/*' --verbose 2>&1 | sed -n 's/^\[----\] \(W = \|undamped\|Rayleigh\)/arpack: \1/p' \
	  > $(BUILD)/arpack_numbers.txt
	scripts/verification_numbers.sh docs/verification.md $(BUILD)/test_output.txt $(BUILD)/cli_numbers.txt \
	  $(BUILD)/arpack_numbers.txt
	scripts/columns_doc.sh $(GALLOP) docs/cli.md
	scripts/layers_check.sh src $(BUILD)/src
	scripts/contributing_check.sh $(GALLOP) docs/contributing.md

# Installs the binary, the man page written from the option tables, the
# models and aerodynamic tables (share/gallop/models, with their relative
# table paths intact) and the documentation.
MANPAGE := $(BUILD)/gallop.1
$(MANPAGE): $(GALLOP)
	$(GALLOP) help --man > $@

install: $(GALLOP) $(MANPAGE)
	install -D -m 755 $(GALLOP) $(DESTDIR)$(PREFIX)/bin/gallop
	install -D -m 644 $(MANPAGE) $(DESTDIR)$(PREFIX)/share/man/man1/gallop.1
	for d in benchmark sections verification aero examples; do \
	  install -d $(DESTDIR)$(DATADIR)/models/$$d && \
	  install -m 644 $$(find models/$$d -maxdepth 1 -type f) $(DESTDIR)$(DATADIR)/models/$$d/ || exit 1; \
	done
	install -d $(DESTDIR)$(PREFIX)/share/doc/gallop/results
	install -m 644 $$(ls results/*.png results/*.gif results/*.svg 2>/dev/null) $(DESTDIR)$(PREFIX)/share/doc/gallop/results/
	install -d $(DESTDIR)$(PREFIX)/share/doc/gallop/bench
	install -m 644 $$(ls bench/*.png bench/*.svg 2>/dev/null) $(DESTDIR)$(PREFIX)/share/doc/gallop/bench/
	# the installed documents sit beside each other with the figures in results/
	# and bench/: docs/X.md links ../results/F and ../bench/F, README.md links docs/X.md
	for f in docs/*.md; do \
	  sed -e 's#\.\./results/#results/#g' -e 's#\.\./bench/#bench/#g' $$f \
	    > $(DESTDIR)$(PREFIX)/share/doc/gallop/$$(basename $$f) || exit 1; \
	done
	sed -e 's#(docs/\([A-Za-z0-9_-]*\.md\)#(\1#g' README.md > $(DESTDIR)$(PREFIX)/share/doc/gallop/README.md
	chmod 644 $(DESTDIR)$(PREFIX)/share/doc/gallop/*.md

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/bin/gallop $(DESTDIR)$(PREFIX)/share/man/man1/gallop.1
	rm -rf $(DESTDIR)$(DATADIR) $(DESTDIR)$(PREFIX)/share/doc/gallop

clean:
	rm -rf $(BUILD)

# ---- reliability: sanitizers, fuzzing, clang, reproducibility (issue 14) ----
# The sanitizer, clang and fuzz builds have build directories of their own
# (build-san/, build-clang/, build-fuzz/), so they never mix with build/.
SAN_FLAGS  := -O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_FLAGS := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_TIME  ?= 60
FUZZ_DEBS  := clang libclang-rt-14-dev
# the readers: model files, aerodynamic tables, state files, study files with
# their expressions, the CSV of study --resume, --set overrides (issue 25);
# the line-section reader of issue 22 is to be added here once it exists
FUZZERS    := model table state study resume set
OPENBLAS_DEB := libopenblas0-pthread
LSAN_ENV   := LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0

.PHONY: test-sanitize test-clang fuzz fuzz-build fuzz-replay fuzz-deps test-repro test-scripts

# The suite under ASan + UBSan (gcc): any report aborts the test's worker,
# which Criterion counts as a crash, and the run fails (docs/reliability.md).
# Then the command-line tests (tests/cli/run.sh) on the sanitized gallop
# (issue 25): a report there is a failed check (the command aborts).
SAN_ENV := ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:$(ASAN_OPTIONS) $(LSAN_ENV) \
           UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1:$(UBSAN_OPTIONS)
test-sanitize: deps
	$(MAKE) --no-print-directory BUILD=build-san SANITIZE="$(SAN_FLAGS)" build-san/test_gallop build-san/gallop
	$(SAN_ENV) build-san/test_gallop --jobs $(JOBS)
	$(SAN_ENV) GALLOP=build-san/gallop CLI_NUMBERS=build-san/cli_numbers.txt tests/cli/run.sh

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
	    -dict=$$(d=tests/fuzz/$$f.dict; [ -f $$d ] || d=tests/fuzz/gallop.dict; echo $$d) \
	    -artifact_prefix=build-fuzz/ -print_final_stats=1 \
	    build-fuzz/corpus_$$f tests/fuzz/corpus_$$f || exit 1; done

# Command-line checks that need the gallop binary (tests/scripts/).
test-scripts: deps
	$(MAKE) --no-print-directory $(GALLOP)
	tests/scripts/check_jacobian.sh $(GALLOP)
	tests/scripts/check_orbit_sweep.sh $(GALLOP)
	tests/scripts/check_torus.sh $(GALLOP)
	tests/scripts/fresh_clone_demo.sh $(CURDIR)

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
