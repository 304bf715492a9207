/*
 * fuzz_io.h -- what both libFuzzer harnesses need: the readers take a path,
 * so each input is written to a file in a private temporary directory
 * (created once, removed at exit) and read back from there.
 */
#ifndef GALLOP_FUZZ_IO_H
#define GALLOP_FUZZ_IO_H

#include <stddef.h>
#include <stdint.h>

/* The private directory (mkdtemp under $TMPDIR or /tmp); aborts if it
 * cannot be made: a harness that cannot write its input tests nothing. */
const char *fuzz_dir(void);

/* Writes data to fuzz_dir()/name and returns the full path (a static
 * buffer); aborts on a write error. */
const char *fuzz_write(const char *name, const uint8_t *data, size_t size);

/* 1 if the input names something outside the harness' directory that a
 * reader would block on or exhaust memory with (@include, /dev/, /proc/,
 * /sys/, a FIFO): those are filesystem bounds, not parser bugs, and are
 * left to the readers' own tests. */
int fuzz_touches_system_files(const uint8_t *data, size_t size);

#endif
