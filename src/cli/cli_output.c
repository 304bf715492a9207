/*
 * cli_output.c -- output that is checked, and runs that can be interrupted
 * (docs/reliability.md, "Writes and signals").
 *
 * Writes: every CSV file is opened by cli_csv_open, which remembers its
 * name, so that cli_flush (after each row) and cli_close (at the end) can
 * say which file failed and why; the first failure of a file is reported
 * once on stderr, and the command then exits with status 1.  stdout (the
 * `name = value` summary) is checked by cli_stdout_finish in main.
 *
 * Signals: cli_signals_install makes SIGINT and SIGTERM set a flag (and
 * puts the default action back, so that a second signal ends the process
 * at once); the row-by-row commands poll cli_interrupted between rows,
 * finish the row they are on, flush, print their summary with
 * `completed = no (interrupted at ...)` and exit with 128 + the signal
 * (130, 143) through cli_interrupt_status.
 */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include <errno.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>


/* ------------------------------------------------------------------ writes */

#define MAX_OPEN 16

static struct {
  FILE *f;
  char path[4096];
  int failed;
} open_files[MAX_OPEN];

static const char *path_of(FILE *f)
{
  for (int i = 0; i < MAX_OPEN; i++)
    if (open_files[i].f == f) return open_files[i].path;
  return "an output file";
}

/* Report a failed write of f once (errno as left by the failing call). */
static int write_failed(FILE *f, int err)
{
  for (int i = 0; i < MAX_OPEN; i++)
    if (open_files[i].f == f) {
      if (open_files[i].failed) return -1;
      open_files[i].failed = 1;
    }
  fprintf(stderr, "gallop: writing %s failed: %s\n", path_of(f), err ? strerror(err) : "I/O error");
  return -1;
}

static void forget(FILE *f)
{
  for (int i = 0; i < MAX_OPEN; i++)
    if (open_files[i].f == f) open_files[i].f = NULL;
}

/* FILE.meta: only beside a regular file (not /dev/full.meta, /dev/stdout.meta). */
static int write_meta(FILE *f, const char *path, int argc, char **argv)
{
  struct stat st;
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  char meta[4096 + 8];
  snprintf(meta, sizeof meta, "%s.meta", path);
  FILE *g = fopen(meta, "w");
  if (!g) {
    fprintf(stderr, "gallop: cannot write %s: %s\n", meta, strerror(errno));
    return -1;
  }
  /* "gallop", not argv[0]: where the binary lives is not part of the run;
   * no time stamp: the same run writes the same file (cli_version.c) */
  fprintf(g, "file = %s\ncommand = gallop", path);
  for (int i = 1; i < argc; i++) fprintf(g, " %s", argv[i]);
  fprintf(g, "\n");
  cli_write_overrides(g);
  cli_versions(g);
  errno = 0;
  const int bad = ferror(g) | fflush(g);
  const int e = errno;
  if (fclose(g) != 0 || bad) {
    fprintf(stderr, "gallop: writing %s failed: %s\n", meta, strerror(e ? e : errno ? errno : EIO));
    return -1;
  }
  return 0;
}

FILE *cli_csv_open(const char *path, const char *header, int argc, char **argv)
{
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "gallop: cannot write %s: %s\n", path, strerror(errno));
    return NULL;
  }
  for (int i = 0; i < MAX_OPEN; i++)
    if (!open_files[i].f) {
      open_files[i].f = f;
      open_files[i].failed = 0;
      snprintf(open_files[i].path, sizeof open_files[i].path, "%s", path);
      break;
    }
  fprintf(f, "%s\n", header);
  if (cli_flush(f) || write_meta(f, path, argc, argv)) {
    forget(f);
    fclose(f);
    return NULL;
  }
  return f;
}

int cli_flush(FILE *f)
{
  if (!f) return 0;
  errno = 0;
  if (ferror(f) || fflush(f) != 0) return write_failed(f, errno);
  return 0;
}

int cli_close(FILE *f)
{
  if (!f) return 0;
  errno = 0;
  int rc = 0;
  if (ferror(f) || fflush(f) != 0) rc = write_failed(f, errno);
  errno = 0;
  if (fclose(f) != 0 && rc == 0) rc = write_failed(f, errno);
  forget(f);
  return rc;
}

int cli_stdout_finish(void)
{
  errno = 0;
  if (ferror(stdout) || fflush(stdout) != 0) {
    const int e = errno;
    fprintf(stderr, "gallop: writing the summary to stdout failed: %s\n", e ? strerror(e) : "I/O error");
    return -1;
  }
  return 0;
}

/* ----------------------------------------------------------------- signals */

static volatile sig_atomic_t caught;

static void on_signal(int sig)
{
  caught = sig;
  signal(sig, SIG_DFL);     /* a second one ends the process */
}

void cli_signals_install(void)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  /* writes and waits in progress go on */
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

int cli_interrupted(void)
{
  return caught;
}

int cli_interrupt_status(void)
{
  return caught ? 128 + caught : 0;
}

const char *cli_signal_name(void)
{
  return caught == SIGINT ? "SIGINT" : caught == SIGTERM ? "SIGTERM" : "a signal";
}
