/*
 * jacobian_check.c -- central finite differences of system_forces, column
 * by column, against the analytic K = dF/dq, C = dF/dqd and F_W = dF/dW.
 */
#include "jacobian_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double system_length_scale(const gallop_system *s)
{
  const gallop_model *m = s->model;
  double sum = 0.0;
  for (int e = 0; e < m->nelem; e++) sum += m->L0[e];
  return m->nelem > 0 ? sum / m->nelem : 1.0;
}

void system_dof_name(const gallop_system *s, int i, char *buf, size_t len)
{
  static const char *comp[6] = { "ux", "uy", "uz", "rx", "ry", "rz" };
  for (int g = 0; g < 6 * s->nnodes; g++)
    if (s->eq[g] == i) { snprintf(buf, len, "node %d %s", g / 6, comp[g % 6]); return; }
  snprintf(buf, len, "dof %d", i);
}

/* Column j of a CSC matrix, densified into col (nq). */
static void csc_column(const gallop_system *s, const double *val, int j, double *col)
{
  memset(col, 0, (size_t)s->nq * sizeof *col);
  for (sunindextype p = s->colptr[j]; p < s->colptr[j + 1]; p++) col[s->rowind[p]] = val[p];
}

/* max_i |a_i - b_i| / max_i |a_i| (or the absolute difference if a = 0). */
static double column_error(int n, const double *an, const double *fd, int *worst)
{
  double dmax = 0.0, amax = 0.0;
  for (int i = 0; i < n; i++) {
    const double d = fabs(an[i] - fd[i]);
    if (d > dmax) { dmax = d; *worst = i; }
    if (fabs(an[i]) > amax) amax = fabs(an[i]);
  }
  return amax > 0.0 ? dmax / amax : dmax;
}

int system_check_jacobian(gallop_system *s, const double *q, const double *qd,
                          gallop_params p, double h, jacobian_check_result *res)
{
  const int n = s->nq;
  const double L = system_length_scale(s);
  double *K = malloc((size_t)s->nnz * sizeof *K), *C = malloc((size_t)s->nnz * sizeof *C);
  double *FW = malloc((size_t)n * sizeof *FW), *r = malloc((size_t)n * sizeof *r);
  double *rp = malloc((size_t)n * sizeof *rp), *rm = malloc((size_t)n * sizeof *rm);
  double *fd = malloc((size_t)n * sizeof *fd), *an = malloc((size_t)n * sizeof *an);
  double *qq = malloc((size_t)n * sizeof *qq), *vv = malloc((size_t)n * sizeof *vv);
  int rc = 0;
  memset(res, 0, sizeof *res);
  if (!K || !C || !FW || !r || !rp || !rm || !fd || !an || !qq || !vv) { rc = -1; goto out; }
  memcpy(qq, q, (size_t)n * sizeof *qq);
  if (qd) memcpy(vv, qd, (size_t)n * sizeof *vv); else memset(vv, 0, (size_t)n * sizeof *vv);
  if ((rc = system_forces(s, qq, vv, p, r, K, C, FW))) goto out;
  /* the aerodynamic forces vary on the scale of the relative wind
   * |W e - v| <= |W| + max |v|: the rate and wind steps follow it */
  double uref = fabs(p.W);
  {
    double vmax = 0.0;
    for (int j = 0; j < n; j++)
      if (system_is_translation(s, j)) vmax = fmax(vmax, fabs(vv[j]));
    uref = fmax(1.0, uref + vmax);
  }

  for (int pass = 0; pass < 2; pass++) {       /* 0: K (q columns), 1: C (qd columns) */
    double *x = pass == 0 ? qq : vv;
    for (int j = 0; j < n; j++) {
      const int trans = system_is_translation(s, j);
      /* Velocities: the aerodynamic forces vary on the scale of the wind
       * speed, while the residual carries axial forces many orders larger,
       * whose round-off would swamp a step of h m/s. */
      const double hj = pass == 0 ? h * (trans ? L : 1.0) : 1000.0 * h * uref;
      const double x0 = x[j];
      x[j] = x0 + hj;
      if ((rc = system_forces(s, qq, vv, p, rp, NULL, NULL, NULL))) goto out;
      x[j] = x0 - hj;
      if ((rc = system_forces(s, qq, vv, p, rm, NULL, NULL, NULL))) goto out;
      if (pass == 0) {
        for (int i = 0; i < n; i++) fd[i] = (rp[i] - rm[i]) / (2.0 * hj);
      } else {
        /* fourth-order central stencil: the rate step must be large to beat
         * the round-off of the axial forces, so O(h^2) would not do */
        for (int i = 0; i < n; i++) fd[i] = 8.0 * (rp[i] - rm[i]);
        x[j] = x0 + 2.0 * hj;
        if ((rc = system_forces(s, qq, vv, p, rp, NULL, NULL, NULL))) goto out;
        x[j] = x0 - 2.0 * hj;
        if ((rc = system_forces(s, qq, vv, p, rm, NULL, NULL, NULL))) goto out;
        for (int i = 0; i < n; i++) fd[i] = (fd[i] - (rp[i] - rm[i])) / (12.0 * hj);
      }
      x[j] = x0;
      csc_column(s, pass == 0 ? K : C, j, an);
      int wr = 0;
      const double e = column_error(n, an, fd, &wr);
      if (pass == 0 && e > res->err_K) { res->err_K = e; res->worst_K_col = j; res->worst_K_row = wr; }
      if (pass == 1 && e > res->err_C) { res->err_C = e; res->worst_C_col = j; res->worst_C_row = wr; }
    }
  }
  {
    const double hw = h * uref;
    gallop_params pp = p, pm = p;
    pp.W += hw;
    pm.W -= hw;
    if ((rc = system_forces(s, qq, vv, pp, rp, NULL, NULL, NULL))) goto out;
    if ((rc = system_forces(s, qq, vv, pm, rm, NULL, NULL, NULL))) goto out;
    for (int i = 0; i < n; i++) fd[i] = (rp[i] - rm[i]) / (2.0 * hw);
    int wr = 0;
    res->err_W = column_error(n, FW, fd, &wr);
  }
out:
  free(K); free(C); free(FW); free(r); free(rp); free(rm); free(fd); free(an); free(qq); free(vv);
  return rc;
}
