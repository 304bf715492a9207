/*
 * main.c -- the `gallop` command: dispatch to the subcommands.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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
  "      --vtk DIR             ParaView series DIR/static.pvd of the equilibrium\n"
  "                          (the summary also gives each support's reaction)\n"
  "  modes MODEL [options]   modes of the linearization at an equilibrium\n"
  "      --out FILE            write index,frequency_hz,damping_ratio,growth_rate,type\n"
  "      --wind W              wind speed, m/s (default: the model's wind.speed)\n"
  "      --count N             modes reported (default 12); --undamped: K and M only\n"
  "      --eigensolver auto|dense|arnoldi  (default auto: LAPACK dggev, every mode,\n"
  "                            up to 1000 unknowns; ARPACK shift-invert Arnoldi,\n"
  "                            the ~15 lowest modes, above); also for stability, onset\n"
  "      --shapes FILE         mode,type,frequency_hz,node,x0,ux_re,ux_im,...,rz_im\n"
  "      --modes NAME,...      the modes of --shapes/--vtk (default: the --count first)\n"
  "      --vtk DIR             DIR/mode_NAME.pvd: each mode animated by phase\n"
  "      --vtk-amplitude A     largest translation in the VTK frames, m (default 1)\n"
  "  stability MODEL --wind-range A:B:STEP --out FILE\n"
  "                          largest growth rate along the static branch:\n"
  "                          wind_speed,max_growth_rate,frequency_hz,type\n"
  "  onset MODEL [--wind-range A:B] [--step S] [--out FILE] [--worst-ice-angle]\n"
  "                          galloping onset/restabilization speeds (NLopt)\n"
  "  run MODEL --wind W --duration T --out FILE [options]\n"
  "                          time integration from the static equilibrium at W\n"
  "                          plus a mode-shaped perturbation; CSV\n"
  "                          t,y_quarter,z_quarter,y_mid,z_mid,twist_mid_deg\n"
  "      --integrator NAME     ida (default; DAE or ODE), cvode, arkode (ODE only:\n"
  "                            need rotary inertia)\n"
  "      --rtol R --atol A     tolerances (default 1e-6, 1e-8)\n"
  "      --output-step DT      s between rows (default 0.05)\n"
  "      --perturb MODE:AMP    displacement along a mode, m (default: the least\n"
  "                            stable mode, 0.01)\n"
  "      --rotary-inertia J    kg m^2/m, overrides section.rotary_inertia\n"
  "      --max-step H          largest internal step, s\n"
  "      --max-steps N         internal steps allowed per output step (default 100000)\n"
  "      --max-order K         BDF order limit of ida and cvode (default 5)\n"
  "      --stations X1,X2,...  the CSV at these points, m along the span, instead\n"
  "                            of l/4, l/2: t,y_X,z_X,twist_X_deg,...\n"
  "      --forces FILE         t,axial_E...,supportK_fx..._mz: element axial forces\n"
  "                            and support reactions (global axes) at every row\n"
  "      --fields FILE         t,ux_N,uy_N,uz_N,rx_N,ry_N,rz_N for every node N\n"
  "      --envelope FILE       per node over t >= settle: peak-to-peak y, z and the\n"
  "                            best-fit ellipse of the y-z orbit\n"
  "      --settle T            start of the envelope's window, s (default T/2)\n"
  "      --vtk DIR             ParaView series DIR/run.pvd, one frame per row\n"
  "  compare MODEL --wind W --duration T [options]\n"
  "                          every integrator and tolerance against a reference\n"
  "                          (IDA, 100 times tighter): errors, statistics, CSV and\n"
  "                          a work-precision figure (FILE.png)\n"
  "      --tolerances LIST     rtol values (default 1e-3,1e-4,1e-5,1e-6)\n"
  "      --integrators LIST    default ida,cvode,arkode\n"
  "      --atol-scale S        atol = rtol * S (default 1e-2)\n"
  "      --repeat N            run each case N times, keep the fastest wall time\n"
  "      --rotary-inertia J, --perturb MODE:AMP, --output-step DT, --max-order K\n"
  "                            as for run\n"
  "      --out FILE            default results/compare.csv\n"
  "  sweep MODEL --wind-range A:B:STEP --out FILE [options]\n"
  "                          settled galloping amplitude at l/4 against W, each speed\n"
  "                          started from the previous one (IDA); CSV wind_speed,\n"
  "                          direction,amplitude_quarter,amplitude_quarter_y,\n"
  "                          amplitude_quarter_z,period,state\n"
  "      --direction up|down|both   (default up; both: up, then back down)\n"
  "      --trajectory FILE     the last cycles of the l/4 orbit at each speed\n"
  "      --t-max T             time limit per speed, s (default 3000)\n"
  "      --cycles N --tol R    settled: amplitude change <= R over N cycles (5, 2e-3)\n"
  "      --rest-amplitude A    rest below A, m (1e-4); --seed-amplitude A (0.01 m)\n"
  "      --ice-angle DEG       override the model's ice angle\n"
  "  orbit MODEL --wind W [options]\n"
  "                          one periodic orbit by shooting (IDAS sensitivities,\n"
  "                          KINSOL) and its Floquet multipliers\n"
  "      --perturb MODE:AMP    start from a mode (least: the least stable) instead\n"
  "                            of an IDA run settled by the sweep's detector\n"
  "      --period-guess T      s; --out FILE one period (run's columns);\n"
  "      --multipliers FILE    index,re,im,modulus\n"
  "  branch MODEL --out FILE [options]\n"
  "                          pseudo-arclength continuation of the orbits in W from\n"
  "                          a Hopf point; folds, period doublings, torus points\n"
  "      --wind-range A:B      stop outside; --from-hopf onset|restabilization|W\n"
  "      --orbits FILE         the l/4 y-z orbit at every point\n"
  "  study STUDY.cfg --out FILE [--resume] [--jobs N]\n"
  "                          a parameter study: every case of the study file run as\n"
  "                          its analysis with --set overrides, one CSV row per case;\n"
  "                          under mpirun the cases are shared by the ranks\n"
  "                          (docs/study-format.md)\n"
  "  help                    this text\n"
  "\n"
  "Every command takes --set KEY=VALUE (repeatable): override one model-file key,\n"
  "validated as if written in the file, e.g. --set ice.angle=30 --set cable.elements=64\n"
  "Every command also takes --max-memory SIZE (default 4G): the largest memory\n"
  "estimate of a model that is read (docs/reliability.md).\n"
  "\n"
  "Output: summaries as `name = value unit` lines on stdout; CSV files with one\n"
  "header line and a FILE.meta beside them. See docs/cli.md.\n";

/* --max-memory SIZE anywhere on the line (SIZE in bytes, or with a suffix
 * K, M, G, T: powers of 1024) sets the model reader's limit and is taken
 * out of argv: 0 on success, 2 after a message. */
static int take_max_memory(int *argc, char **argv)
{
  for (int i = 1; i < *argc; i++) {
    if (strcmp(argv[i], "--max-memory")) continue;
    const char *val = i + 1 < *argc ? argv[i + 1] : "";
    char *end;
    double v = strtod(val, &end);
    const char *units = "KMGT";
    const char *u = *end ? strchr(units, toupper((unsigned char)*end)) : NULL;
    if (u && *u) {
      for (const char *k = units; k <= u; k++) v *= 1024.0;
      end++;
    }
    if (end == val || *end || !isfinite(v) || !(v > 0.0)) {
      fprintf(stderr, "gallop: --max-memory wants a size > 0 in bytes or with K, M, G or T (got '%s')\n", val);
      return 2;
    }
    model_set_memory_limit(v);
    for (int j = i; j + 2 <= *argc; j++) argv[j] = argv[j + 2];
    *argc -= 2;
    i--;
  }
  return 0;
}

static int dispatch(int argc, char **argv)
{
  const int rc = cli_take_sets(&argc, argv);
  if (rc) return rc;
  if (argc < 2 || !strcmp(argv[1], "help") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
    fputs(usage, stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!strcmp(argv[1], "check")) return cmd_check(argc, argv);
  if (!strcmp(argv[1], "static")) return cmd_static(argc, argv);
  if (!strcmp(argv[1], "modes")) return cmd_modes(argc, argv);
  if (!strcmp(argv[1], "stability")) return cmd_stability(argc, argv);
  if (!strcmp(argv[1], "onset")) return cmd_onset(argc, argv);
  if (!strcmp(argv[1], "run")) return cmd_run(argc, argv);
  if (!strcmp(argv[1], "compare")) return cmd_compare(argc, argv);
  if (!strcmp(argv[1], "sweep")) return cmd_sweep(argc, argv);
  if (!strcmp(argv[1], "study")) return cmd_study(argc, argv);
  if (!strcmp(argv[1], "orbit")) return cmd_orbit(argc, argv);
  if (!strcmp(argv[1], "branch")) return cmd_branch(argc, argv);
  fprintf(stderr, "gallop: unknown command '%s' (gallop help lists them)\n", argv[1]);
  return 2;
}

int main(int argc, char **argv)
{
  if (take_max_memory(&argc, argv)) return 2;
  const int status = dispatch(argc, argv);
  /* a summary that did not reach stdout is a failure, as a CSV is */
  if (cli_stdout_finish()) return status ? status : 1;
  return status;
}
