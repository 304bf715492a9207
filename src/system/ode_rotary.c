/*
 * ode_rotary.c -- the rotary-inertia ODE z' = f(z) and its analytic
 * Jacobian (see ode_rotary.h).
 *
 * Columns of df/dz and the rows they reach (zrow maps a force row of the
 * assembly to the v' or omega' row it feeds, zscale = -1/m or -1/J):
 *   q_j, translation   force rows of K[:, j]
 *   q_j, rotation      force rows of K[:, j] and of C[:, b..b+2] D_a[:, c];
 *                      theta rows b..b+2 of node a (D_a = d(T^-1 omega_a)/dtheta_a)
 *   v_k                the kinematic row tdof[k]; force rows of C[:, tdof[k]]
 *   omega (a, c)       theta rows b..b+2 (T_a^-1[:, c]); force rows of
 *                      C[:, b..b+2] T_a^-1[:, c]
 * plus every diagonal entry.  b = the first q index of node a's rotations.
 * A translation coupled to another by a string's consistent mass (a pair,
 * system.h: mpair) feeds both pair rows: zrow2 and zscale2 hold the second
 * (the off-diagonal entry of the pair's inverse 2 x 2 mass), -1 elsewhere.
 */
#include "ode_rotary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/so3.h"

void ode_rotary_dtinv(const double th[3], const double w[3], double D[9])
{
  const double t2 = vec3_dot(th, th), t = sqrt(t2), tw = vec3_dot(th, w);
  double c, dc;             /* c(t) = (1 - (t/2) cot(t/2)) / t^2 and c'(t)/t */
  if (t < 0.1) {
    c = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0;
    dc = 1.0 / 360.0 + t2 / 7560.0 + t2 * t2 / 201600.0;
  } else {
    const double h = 0.5 * t / tan(0.5 * t), s = sin(0.5 * t);
    const double hp = 0.5 / tan(0.5 * t) - 0.25 * t / (s * s);
    c = (1.0 - h) / t2;
    dc = -hp / (t2 * t) - 2.0 * (1.0 - h) / (t2 * t2);
  }
  /* T^-1 w = w - 1/2 th x w + c (th (th.w) - t^2 w) */
  double g[3];
  for (int i = 0; i < 3; i++) g[i] = th[i] * tw - t2 * w[i];
  double S[9];
  so3_skew(w, S);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      D[3 * i + j] = 0.5 * S[3 * i + j]
                   + c * ((i == j ? tw : 0.0) + th[i] * w[j] - 2.0 * w[i] * th[j])
                   + dc * g[i] * th[j];
}

void ode_rotary_free(gallop_ode *o)
{
  if (!o) return;
  free(o->mass); free(o->inertia); free(o->qrot); free(o->zrow); free(o->zscale); free(o->zrow2);
  free(o->zscale2);
  free(o->rot_node); free(o->qnode); free(o->rk); free(o->colptr); free(o->rowind);
  free(o->qd); free(o->F); free(o->K); free(o->C); free(o->w); free(o->Tinv); free(o->D);
  free(o);
}

/* The contributions to column j: mark rows (w == NULL) or add values to w. */
static void visit_column(const gallop_ode *o, int j, const double *K, const double *C,
                         double *w, unsigned char *mark)
{
  const gallop_system *s = o->sys;
  const int nq = o->nq, nt = o->nt;
#define ADD(row, val) do { if (w) w[row] += (val); else mark[row] = 1; } while (0)
  /* force row rs times val, into the v' / omega' rows it feeds */
#define ADDF(rs, val) do { ADD(o->zrow[rs], w ? o->zscale[rs] * (val) : 0.0); \
                           if (o->zrow2[rs] >= 0) ADD(o->zrow2[rs], w ? o->zscale2[rs] * (val) : 0.0); } while (0)
  if (!w) mark[j] = 1;
  if (j < nq) {
    for (sunindextype p = s->colptr[j]; p < s->colptr[j + 1]; p++) {
      const int rs = (int)s->rowind[p];
      ADDF(rs, w ? K[p] : 0.0);
    }
    if (s->is_trans[j]) return;
    const int a = o->qnode[j], b = o->rot_node[a], cc = j - b;
    const double *Da = o->D + 9 * a;
    for (int c2 = 0; c2 < 3; c2++) {
      const int col = b + c2;
      const double dcoef = w ? Da[3 * c2 + cc] : 0.0;
      for (sunindextype p = s->colptr[col]; p < s->colptr[col + 1]; p++) {
        const int rs = (int)s->rowind[p];
        ADDF(rs, w ? C[p] * dcoef : 0.0);
      }
      ADD(b + c2, dcoef);
    }
  } else if (j < nq + nt) {
    const int k = j - nq, col = s->tdof[k];
    ADD(col, 1.0);
    for (sunindextype p = s->colptr[col]; p < s->colptr[col + 1]; p++) {
      const int rs = (int)s->rowind[p];
      ADDF(rs, w ? C[p] : 0.0);
    }
  } else {
    const int qi = o->qrot[j - nq - nt], a = o->qnode[qi], b = o->rot_node[a], cc = qi - b;
    const double *Ti = o->Tinv + 9 * a;
    for (int c2 = 0; c2 < 3; c2++) {
      const int col = b + c2;
      const double tcoef = w ? Ti[3 * c2 + cc] : 0.0;
      ADD(b + c2, tcoef);
      for (sunindextype p = s->colptr[col]; p < s->colptr[col + 1]; p++) {
        const int rs = (int)s->rowind[p];
        ADDF(rs, w ? C[p] * tcoef : 0.0);
      }
    }
  }
#undef ADDF
#undef ADD
}

/* The strings' consistent masses: each pair (a, b) of translations with the
 * lumped masses m_a, m_b and the coupling m_ab makes the 2 x 2 block
 * [m_a m_ab; m_ab m_b] of the mass matrix, whose inverse
 * [m_b -m_ab; -m_ab m_a] / (m_a m_b - m_ab^2) maps the force rows a and b
 * to v_a' and v_b'.  The pairs must be disjoint (one string per DOF). */
static int mass_pairs(gallop_ode *o, char *err, size_t errlen)
{
  const gallop_system *s = o->sys;
  for (int i = 0; i < o->nq; i++) { o->zrow2[i] = -1; o->zscale2[i] = 0.0; }
  for (int k = 0; k < s->nmpair; k++) {
    const int a = s->mpair[2 * k], b = s->mpair[2 * k + 1];
    if (o->zrow2[a] >= 0 || o->zrow2[b] >= 0 || !s->is_trans[a] || !s->is_trans[b]) {
      snprintf(err, errlen, "rotary inertia ODE: a translation coupled to two others by strings' masses "
               "(DOFs %d and %d); integrate the DAE with ida (rotary_inertia = 0)", a, b);
      return -1;
    }
    const double ma = s->node_mass[o->qnode[a]], mb = s->node_mass[o->qnode[b]], mab = s->mpair_mass[k];
    const double det = ma * mb - mab * mab;
    if (!(det > 0.0)) {
      snprintf(err, errlen, "rotary inertia ODE: the mass of DOFs %d and %d is not positive definite "
               "(%g, %g and coupling %g kg)", a, b, ma, mb, mab);
      return -1;
    }
    o->zscale[a] = -mb / det;
    o->zscale[b] = -ma / det;
    o->zrow2[a] = o->zrow[b];
    o->zscale2[a] = mab / det;
    o->zrow2[b] = o->zrow[a];
    o->zscale2[b] = mab / det;
  }
  return 0;
}

gallop_ode *ode_rotary_create(gallop_system *s, double rotary_inertia, char *err, size_t errlen)
{
  if (!(rotary_inertia > 0.0)) {
    snprintf(err, errlen, "rotary inertia ODE: section.rotary_inertia must be > 0 (got %g)", rotary_inertia);
    return NULL;
  }
  if (s->nw) {
    snprintf(err, errlen, "rotary inertia ODE: this line section has pendulums, whose eccentric mass "
             "couples a node's translations and rotations through its configuration; integrate its "
             "DAE with ida (rotary_inertia = 0)");
    return NULL;
  }
  gallop_ode *o = calloc(1, sizeof *o);
  if (!o) { snprintf(err, errlen, "out of memory"); return NULL; }
  o->sys = s;
  o->nq = s->nq; o->nt = s->nt; o->nr = s->nq - s->nt; o->n = o->nq + o->nt + o->nr;
  o->rotary_inertia = rotary_inertia;
  const int nq = o->nq, nt = o->nt, nr = o->nr, n = o->n, nn = s->nnodes;
  o->mass = malloc(((size_t)nt + 1) * sizeof *o->mass);
  o->inertia = malloc(((size_t)nr + 1) * sizeof *o->inertia);
  o->qrot = malloc(((size_t)nr + 1) * sizeof *o->qrot);
  o->zrow = malloc((size_t)nq * sizeof *o->zrow);
  o->zscale = malloc((size_t)nq * sizeof *o->zscale);
  o->zrow2 = malloc((size_t)nq * sizeof *o->zrow2);
  o->zscale2 = malloc((size_t)nq * sizeof *o->zscale2);
  o->rot_node = malloc((size_t)nn * sizeof *o->rot_node);
  o->qnode = malloc((size_t)nq * sizeof *o->qnode);
  o->rk = malloc((size_t)nq * sizeof *o->rk);
  o->colptr = malloc(((size_t)n + 1) * sizeof *o->colptr);
  o->qd = malloc((size_t)nq * sizeof *o->qd);
  o->F = malloc((size_t)nq * sizeof *o->F);
  o->K = malloc((size_t)s->nnz * sizeof *o->K);
  o->C = malloc((size_t)s->nnz * sizeof *o->C);
  o->w = calloc((size_t)n, sizeof *o->w);
  o->Tinv = malloc((size_t)9 * nn * sizeof *o->Tinv);
  o->D = malloc((size_t)9 * nn * sizeof *o->D);
  unsigned char *mark = calloc((size_t)n, 1);
  if (!o->mass || !o->inertia || !o->qrot || !o->zrow || !o->zscale || !o->zrow2 || !o->zscale2 ||
      !o->rot_node || !o->qnode ||
      !o->rk || !o->colptr || !o->qd || !o->F || !o->K || !o->C || !o->w || !o->Tinv || !o->D || !mark) {
    snprintf(err, errlen, "out of memory");
    free(mark); ode_rotary_free(o);
    return NULL;
  }
  int kt = 0, kr = 0;
  for (int a = 0; a < nn; a++) {
    int nfree = 0;
    for (int c = 0; c < 3; c++) nfree += s->eq[6 * a + 3 + c] >= 0;
    if (nfree != 0 && nfree != 3) {
      snprintf(err, errlen, "rotary inertia ODE: node %d has %d of its 3 rotations free; "
               "the ODE form needs all or none", a, nfree);
      free(mark); ode_rotary_free(o);
      return NULL;
    }
    o->rot_node[a] = nfree ? s->eq[6 * a + 3] : -1;
    for (int c = 0; c < 6; c++) {
      const int i = s->eq[6 * a + c];
      if (i < 0) continue;
      o->qnode[i] = a;
      if (c < 3) {
        o->mass[kt] = s->node_mass[a];
        o->zrow[i] = nq + kt;
        o->zscale[i] = -1.0 / s->node_mass[a];
        o->rk[i] = -1;
        kt++;
      } else {
        o->inertia[kr] = rotary_inertia * s->trib[a];
        o->qrot[kr] = i;
        o->zrow[i] = nq + nt + kr;
        o->zscale[i] = -1.0 / o->inertia[kr];
        o->rk[i] = kr;
        kr++;
      }
    }
  }
  /* translations before rotations in each node and q ordered node by node
   * (system.h), so kt and kr follow s->tdof and ascending q; check it */
  for (int k = 0; k < nt; k++)
    if (o->zrow[s->tdof[k]] != nq + k) {
      snprintf(err, errlen, "rotary inertia ODE: unexpected DOF ordering");
      free(mark); ode_rotary_free(o);
      return NULL;
    }
  for (int a = 0; a < nn; a++)
    if (o->rot_node[a] >= 0 && (o->rk[o->rot_node[a] + 1] != o->rk[o->rot_node[a]] + 1 ||
                                o->rk[o->rot_node[a] + 2] != o->rk[o->rot_node[a]] + 2)) {
      snprintf(err, errlen, "rotary inertia ODE: node %d's rotations are not consecutive", a);
      free(mark); ode_rotary_free(o);
      return NULL;
    }

  if (mass_pairs(o, err, errlen)) { free(mark); ode_rotary_free(o); return NULL; }

  /* pattern: two passes, count then fill (rows sorted by scanning mark) */
  o->colptr[0] = 0;
  for (int pass = 0; pass < 2; pass++) {
    for (int j = 0; j < n; j++) {
      visit_column(o, j, NULL, NULL, NULL, mark);
      sunindextype p = o->colptr[j];
      for (int i = 0; i < n; i++)
        if (mark[i]) {
          if (pass) o->rowind[p] = i;
          p++;
          mark[i] = 0;
        }
      if (!pass) o->colptr[j + 1] = p;
    }
    if (!pass) {
      o->nnz = o->colptr[n];
      o->rowind = malloc((size_t)o->nnz * sizeof *o->rowind);
      if (!o->rowind) { snprintf(err, errlen, "out of memory"); free(mark); ode_rotary_free(o); return NULL; }
    }
  }
  free(mark);
  return o;
}

/* Per-node T^-1 (and D if wanted), qd, and the assembly. */
static int evaluate(gallop_ode *o, const double *z, double W, int jac)
{
  gallop_system *s = o->sys;
  const int nq = o->nq, nt = o->nt;
  const double *omega = z + nq + nt;
  for (int k = 0; k < nt; k++) o->qd[s->tdof[k]] = z[nq + k];
  for (int a = 0; a < s->nnodes; a++) {
    const int b = o->rot_node[a];
    if (b < 0) continue;
    const double *th = z + b, *wa = omega + o->rk[b];
    double *Ti = o->Tinv + 9 * a;
    so3_tangent_inv(th, Ti);
    mat3_vec(Ti, wa, o->qd + b);
    if (jac) ode_rotary_dtinv(th, wa, o->D + 9 * a);
  }
  const gallop_params p = { W, 1.0 };
  return system_forces(s, z, o->qd, p, o->F, jac ? o->K : NULL, jac ? o->C : NULL, NULL);
}

static void fill_rhs(const gallop_ode *o, const double *z, double *f)
{
  const gallop_system *s = o->sys;
  for (int i = 0; i < o->nq; i++) {
    f[i] = s->is_trans[i] ? 0.0 : o->qd[i];
    f[o->zrow[i]] = o->zscale[i] * o->F[i];
  }
  for (int i = 0; i < o->nq; i++)   /* after every row's own term: the pairs' other one */
    if (o->zrow2[i] >= 0) f[o->zrow2[i]] += o->zscale2[i] * o->F[i];
  for (int k = 0; k < o->nt; k++) f[s->tdof[k]] = z[o->nq + k];
}

int ode_rotary_rhs(gallop_ode *o, const double *z, double W, double *f)
{
  const int rc = evaluate(o, z, W, 0);
  if (rc) return rc;
  fill_rhs(o, z, f);
  return 0;
}

int ode_rotary_jacobian(gallop_ode *o, const double *z, double W, double *f, double *J)
{
  const int rc = evaluate(o, z, W, 1);
  if (rc) return rc;
  if (f) fill_rhs(o, z, f);
  for (int j = 0; j < o->n; j++) {
    visit_column(o, j, o->K, o->C, o->w, NULL);
    for (sunindextype p = o->colptr[j]; p < o->colptr[j + 1]; p++) {
      J[p] = o->w[o->rowind[p]];
      o->w[o->rowind[p]] = 0.0;
    }
  }
  return 0;
}

void ode_rotary_state_from_static(const gallop_ode *o, const double *q, double *z)
{
  memcpy(z, q, (size_t)o->nq * sizeof *z);
  memset(z + o->nq, 0, (size_t)(o->nt + o->nr) * sizeof *z);
}

double ode_rotary_kinetic_energy(const gallop_ode *o, const double *z)
{
  double e = 0.0;
  for (int k = 0; k < o->nt; k++) e += 0.5 * o->mass[k] * z[o->nq + k] * z[o->nq + k];
  const gallop_system *s = o->sys;
  for (int k = 0; k < s->nmpair; k++)   /* m_ab v_a v_b: twice the half of the symmetric pair */
    e += s->mpair_mass[k] * z[o->zrow[s->mpair[2 * k]]] * z[o->zrow[s->mpair[2 * k + 1]]];
  for (int r = 0; r < o->nr; r++) {
    const double w = z[o->nq + o->nt + r];
    e += 0.5 * o->inertia[r] * w * w;
  }
  return e;
}
