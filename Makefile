# gallop -- galloping of iced suspended cables.
#
#   make demo    install missing Debian packages, build, run the benchmark
#   make test    build and run the Criterion test suite
#   make paper   regenerate the paper's figures and tables in results/
#   make bench   performance benchmarks (not part of the tests)

CC       ?= gcc
CFLAGS   ?= -O2 -g
CFLAGS   += -std=c11 -Wall -Wextra -D_DEFAULT_SOURCE -I/usr/include/suitesparse -Isrc
LDLIBS   := -lsundials_idas -lsundials_cvode -lsundials_arkode -lsundials_kinsol \
            -lsundials_sunlinsolklu -lsundials_sunlinsoldense -lsundials_sunmatrixsparse \
            -lsundials_sunmatrixdense -lsundials_nvecserial -lsundials_generic \
            -lklu -larpack -lnlopt -llapack -lblas -lconfig -lgsl -lgslcblas -lm

BUILD    := build
DEBS     := gcc libc6-dev libsundials-dev libsuitesparse-dev libnlopt-dev liblapack-dev libconfig-dev \
            libgsl-dev gnuplot-nox libcriterion-dev libarpack2-dev \
            python3-meshio

LIB_SRC  := $(filter-out src/cli/%,$(wildcard src/*/*.c))
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ  := $(patsubst %.c,$(BUILD)/%.o,$(wildcard src/cli/*.c))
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

$(GALLOP): $(CLI_OBJ) $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

$(TESTBIN): $(TEST_OBJ) $(BUILD)/libgallop.a
	$(CC) $(CFLAGS) -o $@ $^ -lcriterion $(LDLIBS)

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
# table for docs/performance.md.
bench: deps
	$(MAKE) --no-print-directory $(BENCHBIN)
	taskset -c 0 $(BENCHBIN) $(CURDIR)

# The paper's figures and tables, from nothing (scripts/paper.sh says what).
paper: deps
	$(MAKE) --no-print-directory $(GALLOP)
	GALLOP=$(GALLOP) scripts/paper.sh

install: $(GALLOP)
	install -D -m 755 $(GALLOP) $(DESTDIR)$(or $(PREFIX),/usr/local)/bin/gallop

clean:
	rm -rf $(BUILD)

-include $(DEPS)
