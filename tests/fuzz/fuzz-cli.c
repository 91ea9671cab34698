/* fuzz-cli.c -- libFuzzer target for the command-line parser (issue 7).
 *
 * The input is split into argv words at NUL bytes and newlines (at most
 * 64 words of the program name plus the input), and passed to cli_parse(),
 * which resets getopt itself and never exits.  Besides not crashing (ASan,
 * UBSan), every accepted command line must satisfy the documented
 * invariants of cli_args, and the strict number parsers must return only
 * finite values.  Violations abort, so libFuzzer keeps the input.
 *
 *   make fuzz            build with clang -fsanitize=fuzzer,address,undefined
 *                        and run for FUZZ_SECONDS (default 60) on a copy of
 *                        the seed corpus tests/fuzz/corpus-cli
 *   tests/fuzz/replay-cli  (make check) replays the corpus and the kept
 *                        crashes, tests/fuzz/crashes-cli, without libFuzzer
 *
 * The sweep file reader has its own target, tests/fuzz/fuzz-sweep.c. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli_options.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_WORDS 64

/* What an accepted command line guarantees (cli_options.h): the enums are
 * valid; a single solve or a convergence study has a finite Lambda > 0 and
 * a finite T; --n is 0 or in [CLI_N_MIN, CLI_N_MAX]; --tol in (0, 0.1];
 * --profile is not empty. */
static void check_args(const cli_args *a)
{
  if (a->mode == CLI_MODE_SOLVE || a->mode == CLI_MODE_CONVERGENCE)
    if (!(a->Lambda > 0) || !isfinite(a->Lambda) || !isfinite(a->T))
      abort();
  if (!(a->tol > 0 && a->tol <= 0.1))
    abort();
  if (a->n != 0 && (a->n < CLI_N_MIN || a->n > CLI_N_MAX))
    abort();
  if (a->substrate != EHL_THICK && a->substrate != EHL_THIN)
    abort();
  if (a->method != EHL_NEWTON_KRYLOV && a->method != EHL_DENSE)
    abort();
  if (a->format != CLI_FORMAT_TEXT && a->format != CLI_FORMAT_JSON)
    abort();
  if (a->profile && a->profile[0] == '\0')
    abort();
  if (a->verbose < 0)
    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char *buf = malloc(size + 1), *argv[MAX_WORDS + 2];
  int argc = 0;
  cli_args args;
  if (!buf)
    return 0;
  memcpy(buf, data, size);
  buf[size] = '\0';
  argv[argc++] = (char *)CLI_PROGRAM;
  /* words: split at NUL and newline; an empty input is no argument */
  if (size > 0) {
    char *w = buf;
    for (size_t i = 0; i <= size && argc <= MAX_WORDS; i++)
      if (i == size || buf[i] == '\0' || buf[i] == '\n') {
        buf[i] = '\0';
        argv[argc++] = w;
        w = buf + i + 1;
      }
  }
  argv[argc] = NULL;

  switch (cli_parse(argc, argv, &args)) {
  case CLI_PARSE_RUN:
    check_args(&args);
    break;
  case CLI_PARSE_HELP:
  case CLI_PARSE_VERSION:
  case CLI_PARSE_ERROR:
    break;
  default:
    abort(); /* not a cli_parse_status */
  }
  /* the strict parsers on the whole input as one string */
  {
    double v;
    size_t z;
    if (cli_parse_double(buf, &v) == NULL && !isfinite(v))
      abort();
    (void)cli_parse_size(buf, &z);
  }
  free(buf);
  return 0;
}
