/*
 * cmd_branch.c -- `gallop branch`: continuation of periodic orbits in W
 * (orbit_branch.h).
 */
#include <stdio.h>

#include "cli.h"

int cmd_branch(int argc, char **argv)
{
  (void)argc; (void)argv;
  fprintf(stderr, "gallop branch: not implemented yet\n");
  return 1;
}
