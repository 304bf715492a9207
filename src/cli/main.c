/*
 * main.c -- the `gallop` command: dispatch to the subcommands listed in
 * cli_commands.c; help, man page and --version.
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

int main(int argc, char **argv)
{
  if (argc < 2) {
    cli_print_help(stderr);
    return 2;
  }
  const char *a = argv[1];
  if (!strcmp(a, "--version") || !strcmp(a, "version")) {
    cli_versions(stdout);
    return 0;
  }
  if (!strcmp(a, "help") || !strcmp(a, "--help") || !strcmp(a, "-h")) {
    if (argc > 2 && !strcmp(argv[2], "--man")) { cli_print_man(stdout); return 0; }
    if (argc > 2) {
      const cli_command *c = cli_find_command(argv[2]);
      if (!c) { fprintf(stderr, "gallop: unknown command '%s' (gallop help lists them)\n", argv[2]); return 2; }
      cli_print_command_help(stdout, c);
      return 0;
    }
    cli_print_help(stdout);
    return 0;
  }
  const cli_command *c = cli_find_command(a);
  if (c) return c->run(argc, argv);
  const char *best = NULL;
  int bd = 3;
  for (int k = 0; cli_commands[k]; k++) {
    const int d = cli_edit_distance(a, cli_commands[k]->name);
    if (d < bd) { bd = d; best = cli_commands[k]->name; }
  }
  fprintf(stderr, "gallop: unknown command '%s'%s%s%s (gallop help lists them)\n", a, best ? " (did you mean " : "",
          best ? best : "", best ? "?)" : "");
  return 2;
}
