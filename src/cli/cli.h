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
#include "cli_opts.h"
#include "progress.h"

/* The commands (each defined at the end of its cmd_NAME.c, listed in
 * cli_commands.c; cli_opts.h says how to add one). */
extern const cli_command cli_cmd_check, cli_cmd_static, cli_cmd_modes, cli_cmd_stability, cli_cmd_onset,
  cli_cmd_run, cli_cmd_compare, cli_cmd_sweep;

/* Keep one `--set KEY=VALUE` override (the parser calls it, in argv order)
 * for cli_read_model.  0, or 2 after a usage message. */
int cli_add_set(const char *kv);

/* Make sure path can be written before anything is computed: create its
 * missing directories; 0, or 1 after a message naming the path (and cmd). */
int cli_output_check(const char *cmd, const char *path);
/* The same for a directory the command writes into (created if missing). */
int cli_output_dir_check(const char *cmd, const char *dir);

/* The version block of --version and of every .meta file: `name = value`
 * lines for gallop (version, git commit) and the libraries in use. */
void cli_versions(FILE *f);

/* Read a model, with the --set overrides, or print the reader's message and
 * return NULL. */
gallop_model *cli_read_model(const char *path);

/* Open FILE for CSV output and write FILE.meta recording the command line,
 * the model and the library versions.  NULL (with a message) on failure. */
FILE *cli_csv_open(const char *path, const char *header, int argc, char **argv);

/* 0 if value is set, else 2 after "gallop CMD: OPT is required (usage...)". */
int cli_require(const cli_command *c, const char *opt, const void *value);

/* The wind speeds A, A + S, ..., B of a --wind-range A:B[:S] that a sweep
 * needs (given, 0 <= A <= B, S > 0; S defaults to default_step); 0, or 2
 * after a message. */
int cli_sweep_range(const cli_command *c, const cli_range *r, double default_step, double *A, double *B, double *S);

/* Append `key = value` to path's .meta file (e.g. the units of the columns). */
void cli_meta_add(const char *path, const char *key, const char *value);

/* Parse a double / int option value or exit with a message naming it. */
double cli_double(const char *opt, const char *val);
int cli_int(const char *opt, const char *val);

/* Parse the value of --eigensolver (auto, dense, arnoldi; modes.h) or exit
 * with status 2 and a message. */
modes_method cli_eigensolver(const char *val);

/* Parse MODE:AMPLITUDE (e.g. out-of-plane-1:0.01) into name (len bytes)
 * and amp; 0, or 2 after a usage message naming cmd. */
int cli_mode_amplitude(const char *cmd, const char *arg, char *name, size_t len, double *amp);

/* Whether progress lines should be drawn (stderr is a terminal); progress.h
 * draws them. */
int cli_progress_enabled(void);

#endif
