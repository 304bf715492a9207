/* arpack.h -- the ARPACK routines gallop calls (Debian's libarpack2 ships
 * no C header).  ARPACK is Fortran 77: character arguments of fixed length
 * with their hidden lengths passed last, LOGICAL as int. */
#ifndef GALLOP_ARPACK_H
#define GALLOP_ARPACK_H

#include <stddef.h>

extern void dnaupd_(int *ido, const char *bmat, const int *n, const char *which, const int *nev,
                    const double *tol, double *resid, const int *ncv, double *v, const int *ldv,
                    int *iparam, int *ipntr, double *workd, double *workl, const int *lworkl,
                    int *info, size_t lbmat, size_t lwhich);
extern void dneupd_(const int *rvec, const char *howmny, int *select, double *dr, double *di,
                    double *z, const int *ldz, const double *sigmar, const double *sigmai,
                    double *workev, const char *bmat, const int *n, const char *which,
                    const int *nev, const double *tol, double *resid, const int *ncv, double *v,
                    const int *ldv, int *iparam, int *ipntr, double *workd, double *workl,
                    const int *lworkl, int *info, size_t lhowmny, size_t lbmat, size_t lwhich);

#endif
