/*
 * sun_check.h -- the one way a SUNDIALS or KLU set-up call is checked: the
 * message names the solver, the function called and the flag it returned
 * ("KINSOL: KINSetFuncNormTol returned -2"), so that a failure says which of
 * the many set-up calls went wrong and why.
 *
 * Both macros are used inside a function that has `char *err, size_t
 * errlen` (the project's error convention, docs/contributing.md), an `int rc`
 * and a label `fail:` that releases what was made and returns the failure.
 *
 *   SUN_CHECK(solver, call)        call returns an int flag; negative is an
 *                                  error (SUNDIALS' *_SUCCESS are 0, its
 *                                  warnings positive); rc receives the flag.
 *   SUN_CHECK_NEW(solver, ptr, call)  call returns a pointer stored in ptr;
 *                                  NULL is an error (out of memory or bad
 *                                  arguments); rc = -1.
 */
#ifndef GALLOP_SUN_CHECK_H
#define GALLOP_SUN_CHECK_H

#include <stdio.h>
#include <string.h>

/* The function name of a stringified call: "KINInit(kmem, ...)" -> "KINInit". */
#define SUN_CALL_NAME_(text) (int)strcspn(text, "("), text

#define SUN_CHECK(solver, call) do {                                             \
    rc = (call);                                                                 \
    if (rc < 0) {                                                                \
      snprintf(err, errlen, "%s: %.*s returned %d", solver, SUN_CALL_NAME_(#call), rc); \
      goto fail;                                                                 \
    }                                                                            \
  } while (0)

#define SUN_CHECK_NEW(solver, ptr, call) do {                                    \
    if (!((ptr) = (call))) {                                                     \
      snprintf(err, errlen, "%s: %.*s failed (NULL: out of memory or bad arguments)", \
               solver, SUN_CALL_NAME_(#call));                                   \
      rc = -1;                                                                   \
      goto fail;                                                                 \
    }                                                                            \
  } while (0)

#endif
