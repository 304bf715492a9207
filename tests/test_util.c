/*
 * test_util.c -- shared by the test files (no tests of its own).
 */
#include "test_util.h"

#include <criterion/criterion.h>
#include <stdlib.h>

gallop_model *tu_read(const char *path)
{
  char err[1024];
  gallop_model *m = model_read(path, err, sizeof err);
  cr_assert_not_null(m, "model_read(%s): %s", path, err);
  return m;
}

void tu_solve(const char *path, double W, solved_model *out)
{
  char err[512];
  out->m = tu_read(path);
  out->s = system_create(out->m, err, sizeof err);
  cr_assert_not_null(out->s, "system_create: %s", err);
  out->q = calloc((size_t)out->s->nq, sizeof *out->q);
  static_options o;
  static_options_default(&o);
  o.steps = out->m->static_steps;
  const int rc = static_solve(out->s, out->q, W, &o, &out->res);
  cr_assert_eq(rc, 0, "%s at W = %g: %s", path, W, out->res.message);
}

void tu_free(solved_model *sm)
{
  free(sm->q);
  system_free(sm->s);
  model_free(sm->m);
}

double tu_rand(unsigned long *state)
{
  *state = *state * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*state >> 11) * (1.0 / 9007199254740992.0) - 0.5;
}

/* Under AddressSanitizer (make test-sanitize): LeakSanitizer checks each
 * Criterion worker at its exit, where a leak of a test or of the library
 * is reported, but not the runner process, which runs no code of gallop's
 * and whose own leaks inside libcriterion are not ours (tests/lsan.supp
 * says why they cannot be suppressed by name).  The workers are this
 * binary re-executed as "boxfort-worker". */
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TU_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(TU_ASAN)
#include <fcntl.h>
#include <string.h>
#include <unistd.h>

int __lsan_is_turned_off(void);
int __lsan_is_turned_off(void)
{
  char name[32] = "";
  const int fd = open("/proc/self/cmdline", O_RDONLY);
  if (fd >= 0) {
    const ssize_t n = read(fd, name, sizeof name - 1);
    name[n > 0 ? n : 0] = '\0';
    close(fd);
  }
  return strcmp(name, "boxfort-worker") != 0;
}
#endif
