/*
 * main.c -- the `gallop` command: dispatch to the subcommands.
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
  "gallop -- galloping of iced suspended cables (corotational beams, quasi-steady\n"
  "aerodynamics, SUNDIALS + KLU)\n"
  "\n"
  "usage: gallop COMMAND MODEL [options]\n"
  "\n"
  "commands:\n"
  "  check MODEL             validate a model file and print derived quantities\n"
  "                          (cable length, H, sag, Irvine's lambda^2 and frequencies)\n"
  "  static MODEL [options]  static equilibrium with KINSOL + KLU\n"
  "      --nodes FILE          write node,x0,y0,z0,ux,uy,uz,rx,ry,rz\n"
  "      --wind W              wind speed, m/s (default: the model's wind.speed)\n"
  "      --steps N             load steps (default: the model's static.steps)\n"
  "      --check-jacobian      compare the analytic Jacobians of the model with\n"
  "                            central finite differences and report the error\n"
  "      --wind-range A:B:STEP --out FILE   continuation in wind speed: CSV\n"
  "                            wind_speed,swing_deg,twist_deg,midspan_y,midspan_z,\n"
  "                            max_tension,newton_iterations\n"
  "      --method natural|arclength        (default natural; arclength passes folds)\n"
  "      --profile W --out FILE            CSV x,swing_deg,twist_deg,y,z along the span\n"
  "  help                    this text\n"
  "\n"
  "Output: summaries as `name = value unit` lines on stdout; CSV files with one\n"
  "header line and a FILE.meta beside them. See docs/cli.md.\n";

int main(int argc, char **argv)
{
  if (argc < 2 || !strcmp(argv[1], "help") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
    fputs(usage, stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!strcmp(argv[1], "check")) return cmd_check(argc, argv);
  if (!strcmp(argv[1], "static")) return cmd_static(argc, argv);
  fprintf(stderr, "gallop: unknown command '%s' (gallop help lists them)\n", argv[1]);
  return 2;
}
