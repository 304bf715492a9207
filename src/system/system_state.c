/*
 * system_state.c -- reading nodal motion out of q, and the multiplicative
 * update of the base rotations.
 */
#include "system.h"

#include <math.h>

#include "core/so3.h"
#include "elements/beam_corot.h"

void system_node_state(const gallop_system *s, const double *q, int node, double x[3], double R[9])
{
  double th[3], E[9];
  for (int k = 0; k < 3; k++) {
    const int iu = s->eq[6 * node + k], ir = s->eq[6 * node + 3 + k];
    x[k] = s->model->X[3 * node + k] + (iu >= 0 ? q[iu] : 0.0);
    th[k] = ir >= 0 ? q[ir] : 0.0;
  }
  so3_exp(th, E);
  mat3_mul(E, s->Rb + 9 * node, R);
}

void system_node_motion(const gallop_system *s, const double *q, int node, double u[3], double rv[3])
{
  double x[3], R[9];
  system_node_state(s, q, node, x, R);
  for (int k = 0; k < 3; k++) u[k] = x[k] - s->model->X[3 * node + k];
  so3_log(R, rv);
}

void system_reset_base(gallop_system *s)
{
  for (int i = 0; i < s->nnodes; i++) mat3_identity(s->Rb + 9 * i);
}

void system_rebase(gallop_system *s, double *q)
{
  for (int i = 0; i < s->nnodes; i++) {
    double th[3], E[9], R[9];
    int any = 0;
    for (int k = 0; k < 3; k++) {
      const int ir = s->eq[6 * i + 3 + k];
      th[k] = ir >= 0 ? q[ir] : 0.0;
      any |= ir >= 0;
    }
    if (!any) continue;
    so3_exp(th, E);
    mat3_mul(E, s->Rb + 9 * i, R);
    for (int k = 0; k < 9; k++) s->Rb[9 * i + k] = R[k];
    for (int k = 0; k < 3; k++) {
      const int ir = s->eq[6 * i + 3 + k];
      if (ir >= 0) q[ir] = 0.0;
    }
  }
}

void system_axial_forces(gallop_system *s, const double *q, double *N)
{
  const gallop_model *m = s->model;
  const beam_section sec = { m->EA, m->EIy, m->EIz, m->GJ };
  for (int e = 0; e < m->nelem; e++) {
    const int a = m->elem[2 * e], b = m->elem[2 * e + 1];
    double xa[3], xb[3], Ra[9], Rb[9], f[12];
    beam_corot_local loc;
    system_node_state(s, q, a, xa, Ra);
    system_node_state(s, q, b, xb, Rb);
    beam_corot_eval_curved(&sec, m->L0[e], m->E0 + 9 * e, s->beam_cv ? s->beam_cv + e : NULL, xa, xb, Ra, Rb, f, NULL, &loc);
    N[e] = loc.N;
  }
}

int system_is_translation(const gallop_system *s, int i)
{
  return s->is_trans[i];
}

void system_split_norms(const gallop_system *s, const double *v, double *trans, double *rot)
{
  *trans = 0.0;
  *rot = 0.0;
  for (int i = 0; i < 6 * s->nnodes; i++) {
    const int d = s->eq[i];
    if (d < 0) continue;
    const double a = fabs(v[d]);
    if (i % 6 < 3) { if (a > *trans) *trans = a; }
    else if (a > *rot) *rot = a;
  }
}
