/*
 * study_expr.h -- the small arithmetic of derived values in a study file.
 *
 * A derived value is a template: text copied as it is, except {EXPR}
 * (a real number) and {EXPR:int} (an integer; EXPR must be integral), e.g.
 *     "[{cosd(x)}, {sind(x)}, 0.0]"     a unit vector at x degrees
 *     "{x / 2:int}"                     half of an integer parameter
 * EXPR: numbers, x (the parameter's value), pi, + - * / ^ (power), unary
 * minus, parentheses and the functions sin cos tan (radians), sind cosd tand
 * (degrees; exact at multiples of 90), sqrt abs exp log floor ceil round.
 */
#ifndef GALLOP_STUDY_EXPR_H
#define GALLOP_STUDY_EXPR_H

#include <stddef.h>

/* Evaluate EXPR at x: 0 and *out, or -1 with a message in err. */
int study_expr_eval(const char *expr, double x, double *out, char *err, size_t errlen);

/* Expand a template at x into buf (len bytes): 0, or -1 with a message. */
int study_expr_expand(const char *tmpl, double x, char *buf, size_t len, char *err, size_t errlen);

#endif
