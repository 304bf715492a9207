/*
 * cmd_study.c -- `gallop study STUDY.cfg --out FILE [--resume] [--jobs N]`:
 * every case of a study file (docs/study-format.md) run as the analysis
 * command with the case's --set overrides, one CSV row per case.
 *   stdout: `name = value` summary lines (cases, skipped, ok, failed, ...)
 *   CSV:    case,<one column per parameter>,<the analysis's summary names>,
 *           status,message,wall_time_s
 * Serial here (N child processes at a time with --jobs N); under mpirun the
 * cases go to every rank (study_mpi.c, built with MPI=1).
 */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "study_driver.h"

int study_record(study_out *o, study_queue *q, const study_done *d)
{
  if (d->exit_status == 2 && !q->stop) {
    q->stop = 1;
    /* the row ends "...,failed,MESSAGE,WALL\n": quote MESSAGE */
    const char *m = strstr(d->row, ",failed,"), *end = strrchr(d->row, ',');
    const int n = m && end > m + 8 ? (int)(end - m - 8) : 0;
    snprintf(q->stop_msg, sizeof q->stop_msg, "case %d failed with a usage error (%.*s): the study's options "
             "are wrong for the command, so no more cases are started", d->c, n > 400 ? 400 : n, m ? m + 8 : "");
  }
  return study_out_write(o, d);
}

static void on_signal(int sig)
{
  (void)sig;
  study_exec_interrupt();
}

int study_run_serial(const study_job *j)
{
  char err[2048];
  if (study_validate(j->s, err, sizeof err)) { fprintf(stderr, "gallop study: %s\n", err); return 1; }
  study_out *o = study_out_open(j->s, j->out, j->resume, j->progress, err, sizeof err);
  if (!o) { fprintf(stderr, "gallop study: %s\n", err); return 1; }
  study_queue q = { 0 };
  q.ntodo = study_out_todo(o, &q.todo);
  study_exec *e = q.ntodo ? study_exec_create(j->s, j->exe, j->jobs, err, sizeof err) : NULL;
  if (q.ntodo && !e) { fprintf(stderr, "gallop study: %s\n", err); study_out_close(o, stdout); return 1; }
  int status = 0;
  while (!study_exec_interrupted() && (q.next < q.ntodo || (e && study_exec_running(e)))) {
    while (!q.stop && q.next < q.ntodo && study_exec_idle_slots(e)) study_exec_start(e, q.todo[q.next++]);
    if (q.stop && !study_exec_running(e)) break;
    study_done d;
    if (study_exec_poll(e, -1, &d)) {
      const int rc = study_record(o, &q, &d);
      free(d.row);
      if (rc) { status = 1; break; }
    }
  }
  study_exec_free(e);
  if (study_exec_interrupted()) { fprintf(stderr, "gallop study: interrupted: the cases in flight were killed\n"); status = 1; }
  if (q.stop) { fprintf(stderr, "gallop study: %s\n", q.stop_msg); status = 1; }
  if (study_out_close(o, stdout)) status = 1;
  return status;
}

typedef struct {
  const char *out;
  int resume, jobs;
} study_args;

static const cli_option study_opts[] = {
  { "--out", "FILE", CLI_STRING, offsetof(study_args, out), CLI_OUTPUT, "one CSV row per case (required)" },
  { "--resume", NULL, CLI_FLAG, offsetof(study_args, resume), 0, "continue a study into an existing FILE (docs/study-format.md)" },
  { "--jobs", "N", CLI_INT, offsetof(study_args, jobs), 0, "cases run at once (1..1024, default 1)" },
  CLI_END
};

int cmd_study(int argc, char **argv)
{
  study_args a = { NULL, 0, 1 };
  const char *path;
  CLI_PARSE(&cli_cmd_study, argc, argv, &a, &path);
  const char *out = a.out;
  const int resume = a.resume, jobs = a.jobs;
  if (cli_require(&cli_cmd_study, "--out", out)) return 2;
  if (jobs < 1 || jobs > 1024) { fprintf(stderr, "gallop study: --jobs must be 1..1024 (got %d)\n", jobs); return 2; }
  if (cli_has_sets()) {
    fprintf(stderr, "gallop study: --set does not apply to a study: give the key as a parameter with one value\n");
    return 2;
  }
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) { fprintf(stderr, "gallop study: cannot find the gallop binary (/proc/self/exe)\n"); return 1; }
  exe[n] = 0;
  char err[2048];
  study *s = study_read(path, err, sizeof err);
  if (!s) { fprintf(stderr, "gallop study: %s\n", err); return 1; }
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  const study_job j = { s, exe, out, resume, jobs, cli_progress_enabled() };
  int rc;
#ifdef GALLOP_MPI
  if (study_mpi_launched()) rc = study_run_mpi(&j);
  else
#endif
  {
    printf("study = %s\nmodel = %s\nanalysis = %s\nranks = 1 (serial, %d at a time)\n", s->path, s->model,
           s->analysis, jobs);
    fflush(stdout);
    rc = study_run_serial(&j);
  }
  study_free(s);
  return rc;
}

const cli_command cli_cmd_study = {
  "study", "STUDY.cfg --out FILE [--resume] [--jobs N]",
  "a parameter study: every case of the study file run as its analysis with --set overrides",
  "One CSV row per case; under mpirun the cases are shared by the ranks\n(docs/study-format.md).\n",
  study_opts, cmd_study
};
