/*
 * bench.c -- `make bench`: how the cost of gallop grows with the model, on
 * one core (the Makefile pins it with taskset).  Writes bench/results.csv
 * (benchmark,n_elements,metric,value,unit) and prints a Markdown table for
 * docs/performance.md.  The output format is stable so that results from
 * different commits can be compared.
 *
 * Measured:
 *   assembly     one call of system_forces with K and C (residual and both
 *                Jacobians), the benchmark cable meshed with N elements, at
 *                its static equilibrium in a 10 m/s wind;
 *   klu          one KLU refactorization + one solve of K (what a full
 *                Newton iteration costs on top of the assembly);
 *   continuation S1 from 0 to 25 m/s in 0.5 m/s steps (51 points).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "analysis/continuation.h"
#include "analysis/static_solve.h"
#include "system/system.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static FILE *csv;

static void record(const char *bench, int n, const char *metric, double value, const char *unit)
{
  fprintf(csv, "%s,%d,%s,%.6g,%s\n", bench, n, metric, value, unit);
  fflush(csv);
}

/* The benchmark scenario S1 meshed with n elements, written to a file. */
static gallop_model *s1_with(int n, const char *root)
{
  char path[512], text[4096];
  snprintf(path, sizeof path, "/tmp/gallop_bench_%d.cfg", n);
  snprintf(text, sizeof text,
           "title = \"bench: S1 on %d elements\";\n"
           "gravity = [0.0, 0.0, -9.81];\n"
           "section = { EA = 29.7e6; EI = 740.0; GJ = 180.0; mass = 1.80; };\n"
           "cable = { span = 267.0; horizontal_tension = 25536.0; elements = %d; "
           "reference = \"prestressed\"; ends = \"clamped\"; };\n"
           "aero = { density = 1.225; diameter = 0.0281; table = \"%s/models/aero/u_ice_representative.csv\"; "
           "moment = false; };\n"
           "ice = { eccentricity = 0.0; angle = 0.0; };\n"
           "wind = { speed = 10.0; direction = [0.0, 1.0, 0.0]; };\n",
           n, n, root);
  FILE *f = fopen(path, "w");
  if (!f) return NULL;
  fputs(text, f);
  fclose(f);
  char err[1024];
  gallop_model *m = model_read(path, err, sizeof err);
  if (!m) fprintf(stderr, "bench: %s\n", err);
  remove(path);
  return m;
}

/* Seconds per call of fn(arg), repeated until at least `budget` seconds
 * have passed (so that the clock's resolution does not matter). */
static double time_per_call(double budget, void (*fn)(void *), void *arg)
{
  long reps = 0;
  const double t0 = now();
  double elapsed;
  do {
    fn(arg);
    reps++;
    elapsed = now() - t0;
  } while (elapsed < budget);
  return elapsed / reps;
}

typedef struct {
  gallop_system *s;
  double *q, *r, *K, *C;
  SUNLinearSolver LS;
  SUNMatrix J;
  N_Vector x, b;
  cont_options *o;
} bench_case;

static void run_assembly(void *arg)
{
  bench_case *c = arg;
  gallop_params p = { 10.0, 1.0 };
  system_forces(c->s, c->q, NULL, p, c->r, c->K, c->C, NULL);
}

static void run_klu(void *arg)
{
  bench_case *c = arg;
  SUNLinSolSetup(c->LS, c->J);
  SUNLinSolSolve(c->LS, c->J, c->x, c->b, 0.0);
}

static void run_continuation(void *arg)
{
  bench_case *c = arg;
  cont_result res;
  memset(c->q, 0, (size_t)c->s->nq * sizeof *c->q);
  cont_initial_state(c->s, c->q, c->o, &res);
  continuation_run(c->s, c->q, c->o, NULL, NULL, &res);
}

static void bench_scaling(const char *root, double *assembly_s, double *klu_s, const int *ns, int count)
{
  for (int k = 0; k < count; k++) {
    const int n = ns[k];
    gallop_model *m = s1_with(n, root);
    char err[256];
    gallop_system *s = system_create(m, err, sizeof err);
    double *q = calloc((size_t)s->nq, sizeof *q), *r = malloc((size_t)s->nq * sizeof *r);
    double *K = malloc((size_t)s->nnz * sizeof *K), *C = malloc((size_t)s->nnz * sizeof *C);
    static_options o;
    static_options_default(&o);
    static_result res;
    if (static_solve(s, q, 10.0, &o, &res)) fprintf(stderr, "bench: static failed for N = %d: %s\n", n, res.message);
    bench_case c = { s, q, r, K, C, NULL, NULL, NULL, NULL, NULL };
    const double ta = time_per_call(0.3, run_assembly, &c);
    assembly_s[k] = ta;
    record("assembly", n, "seconds_per_call", ta, "s");
    record("assembly", n, "nonzeros", (double)s->nnz, "-");

    /* KLU: the symbolic analysis once, then refactor + solve per iteration */
    SUNContext ctx;
    SUNContext_Create(NULL, &ctx);
    N_Vector x = N_VNew_Serial(s->nq, ctx), b = N_VNew_Serial(s->nq, ctx);
    SUNMatrix J = SUNSparseMatrix(s->nq, s->nq, s->nnz, CSC_MAT, ctx);
    memcpy(SUNSparseMatrix_IndexPointers(J), s->colptr, ((size_t)s->nq + 1) * sizeof(sunindextype));
    memcpy(SUNSparseMatrix_IndexValues(J), s->rowind, (size_t)s->nnz * sizeof(sunindextype));
    memcpy(SUNSparseMatrix_Data(J), K, (size_t)s->nnz * sizeof(double));
    SUNLinearSolver LS = SUNLinSol_KLU(x, J, ctx);
    SUNLinSolInitialize(LS);
    memcpy(N_VGetArrayPointer(b), r, (size_t)s->nq * sizeof(double));
    SUNLinSolSetup(LS, J);   /* first call: analysis + factorization */
    c.LS = LS;
    c.J = J;
    c.x = x;
    c.b = b;
    const double tk = time_per_call(0.3, run_klu, &c);
    klu_s[k] = tk;
    record("klu_refactor_solve", n, "seconds_per_iteration", tk, "s");
    SUNLinSolFree(LS);
    SUNMatDestroy(J);
    N_VDestroy(x);
    N_VDestroy(b);
    SUNContext_Free(&ctx);
    free(q); free(r); free(K); free(C);
    system_free(s);
    model_free(m);
    fprintf(stderr, "bench: N = %5d  assembly %.3e s  KLU refactor+solve %.3e s\n", n, ta, tk);
  }
}

static double bench_continuation(const char *root)
{
  gallop_model *m = s1_with(16, root);
  char err[256];
  gallop_system *s = system_create(m, err, sizeof err);
  double *q = calloc((size_t)s->nq, sizeof *q);
  cont_options o;
  cont_options_default(&o);
  o.start = 0.0;
  o.stop = 25.0;
  o.step = 0.5;
  bench_case c = { s, q, NULL, NULL, NULL, NULL, NULL, NULL, NULL, &o };
  const double t = time_per_call(1.0, run_continuation, &c);
  free(q);
  system_free(s);
  model_free(m);
  record("continuation_S1", 16, "seconds_0_to_25_step_0.5", t, "s");
  return t;
}

int main(int argc, char **argv)
{
  const char *root = argc > 1 ? argv[1] : ".";
  csv = fopen("bench/results.csv", "w");
  if (!csv) { perror("bench/results.csv"); return 1; }
  fprintf(csv, "benchmark,n_elements,metric,value,unit\n");
  const int ns[5] = { 16, 64, 256, 1024, 4096 };
  double ta[5], tk[5];
  bench_scaling(root, ta, tk, ns, 5);
  const double ea = log(ta[4] / ta[2]) / log(16.0), ek = log(tk[4] / tk[2]) / log(16.0);
  record("assembly", 0, "exponent_256_4096", ea, "-");
  record("klu_refactor_solve", 0, "exponent_256_4096", ek, "-");
  const double tc = bench_continuation(root);
  fclose(csv);

  printf("| quantity | N = 16 | 64 | 256 | 1024 | 4096 | exponent 256-4096 |\n|---|---|---|---|---|---|---|\n");
  printf("| assembly (residual + K + C), s | ");
  for (int k = 0; k < 5; k++) printf("%.3g | ", ta[k]);
  printf("%.3f |\n| KLU refactor + solve, s | ", ea);
  for (int k = 0; k < 5; k++) printf("%.3g | ", tk[k]);
  printf("%.3f |\n\nS1 static continuation, 0-25 m/s in 0.5 m/s steps (51 points): %.3g s\n", ek, tc);
  return 0;
}
