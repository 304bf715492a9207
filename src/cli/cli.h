/*
 * cli.h -- the `gallop` subcommands and what they share: option parsing
 * helpers, reading a model with a clear error, and CSV output with a
 * provenance file beside it.
 */
#ifndef GALLOP_CLI_H
#define GALLOP_CLI_H

#include <stdio.h>

#include "../analysis/modes.h"
#include "../model/model.h"

int cmd_check(int argc, char **argv);
int cmd_static(int argc, char **argv);
int cmd_modes(int argc, char **argv);
int cmd_stability(int argc, char **argv);
int cmd_onset(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_sweep(int argc, char **argv);

/* Remove every `--set KEY=VALUE` (and `--set=KEY=VALUE`) from argv, keeping
 * them for cli_read_model, so that every command takes them.  0, or 2 after
 * a usage message. */
int cli_take_sets(int *argc, char **argv);

/* Read a model, with the --set overrides, or print the reader's message and
 * return NULL. */
gallop_model *cli_read_model(const char *path);

/* Open FILE for CSV output and write FILE.meta recording the command line,
 * the model and the library versions.  NULL (with a message) on failure. */
FILE *cli_csv_open(const char *path, const char *header, int argc, char **argv);

/* Parse a double / int option value or exit with a message naming it. */
double cli_double(const char *opt, const char *val);
int cli_int(const char *opt, const char *val);

/* Parse the value of --eigensolver (auto, dense, arnoldi; modes.h) or exit
 * with status 2 and a message. */
modes_method cli_eigensolver(const char *val);

/* Parse MODE:AMPLITUDE (e.g. out-of-plane-1:0.01) into name (len bytes)
 * and amp; 0, or 2 after a usage message naming cmd. */
int cli_mode_amplitude(const char *cmd, const char *arg, char *name, size_t len, double *amp);

/* Whether progress lines should be drawn (stderr is a terminal). */
int cli_progress_enabled(void);

#endif
