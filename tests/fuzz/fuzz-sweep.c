/* fuzz-sweep.c -- libFuzzer target for the sweep file reader (issue 7).
 *
 * The input is written to a temporary file and read with read_sweep(), the
 * reader and validator behind --resume and --table (apps/cli_sweepfile.c,
 * linked here as in the program).  Besides not crashing
 * (ASan, UBSan) and not leaking, the reader must keep what its callers rely
 * on, and violations abort, so that libFuzzer keeps the input:
 *
 *   - refused: sf.row is NULL (nothing to free);
 *   - accepted: the parameters are those the format allows (0 < lo < hi,
 *     2 <= points <= 100000, substrate and method at most 15 bytes), at
 *     most points rows, row i at the i-th Lambda of the sweep (finite,
 *     > 0), converged 0 or 1, n at most CLI_N_MAX, the substrate of the
 *     header, a converged row with A > 0, B > 0 and finite c, E.
 *
 * An accepted complete table then goes through cli_write_curves() at two
 * torques, as --torque-curves does (its output to /dev/null), which
 * exercises the library's table interpolation on whatever the reader let
 * through.
 *
 *   make fuzz              builds tests/fuzz/fuzz-sweep-bin with clang
 *                          -fsanitize=fuzzer,address,undefined and runs it
 *                          for FUZZ_SECONDS on a copy of the seed corpus
 *                          tests/fuzz/corpus-sweep
 *   tests/fuzz/replay-sweep  (make check) replays the corpus and the kept
 *                          crashes, tests/fuzz/crashes-sweep, without
 *                          libFuzzer */
#define _POSIX_C_SOURCE 200809L

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_curves.h"
#include "cli_sweepfile.h"

#include <gsl/gsl_errno.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char tmp_path[4096];
static int tmp_fd = -1, null_fd = -1;

static void remove_tmp(void)
{
  if (tmp_fd >= 0) {
    close(tmp_fd);
    unlink(tmp_path);
    tmp_fd = -1;
  }
}

static int setup(void)
{
  const char *dir = getenv("TMPDIR");
  if (tmp_fd >= 0)
    return 0;
  snprintf(tmp_path, sizeof tmp_path, "%s/fuzz-sweep.XXXXXX",
           dir && *dir ? dir : "/tmp");
  tmp_fd = mkstemp(tmp_path);
  if (tmp_fd < 0) {
    perror("fuzz-sweep: mkstemp");
    abort();
  }
  atexit(remove_tmp);
  gsl_set_error_handler_off(); /* as ehl-spectral's main() */
  null_fd = open("/dev/null", O_WRONLY);
  if (null_fd < 0)
    abort();
  return 0;
}

static void put_file(const uint8_t *data, size_t size)
{
  size_t done = 0;
  if (ftruncate(tmp_fd, 0) != 0)
    abort();
  while (done < size) {
    ssize_t w = pwrite(tmp_fd, data + done, size - done, (off_t)done);
    if (w <= 0)
      abort();
    done += (size_t)w;
  }
}

static void check_accepted(const sweep_file *sf)
{
  ehl_substrate sub;
  if (!sf->row)
    abort();
  if (!(sf->lo > 0) || !(sf->hi > sf->lo) || sf->points < 2 ||
      sf->points > 100000 || sf->rows > sf->points)
    abort();
  if (memchr(sf->substrate, '\0', sizeof sf->substrate) == NULL ||
      memchr(sf->method, '\0', sizeof sf->method) == NULL)
    abort();
  if (sf->cavitation == EHL_CAVITATION_NONE ? sf->cavity_pressure != 0
      : sf->cavitation != EHL_CAVITATION_REYNOLDS ||
            !(sf->cavity_pressure >= 0 &&
              sf->cavity_pressure <= EHL_CAVITY_PRESSURE_MAX))
    abort();
  sub = strcmp(sf->substrate, "thin") == 0 ? EHL_THIN : EHL_THICK;
  for (size_t i = 0; i < sf->rows; i++) {
    const ehl_result *r = &sf->row[i];
    if (r->Lambda != sweep_Lambda(sf->lo, sf->hi, sf->points, i) ||
        !(r->Lambda > 0) || !isfinite(r->Lambda))
      abort();
    if (r->converged != 0 && r->converged != 1)
      abort();
    if (r->n > CLI_N_MAX)
      abort();
    if (r->substrate != sub)
      abort();
    if (r->converged && !(r->A.value > 0 && r->B.value > 0 &&
                          isfinite(r->c.value) && isfinite(r->E.value)))
      abort();
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  sweep_file sf;
  setup();
  put_file(data, size);
  memset(&sf, 0xa5, sizeof sf); /* read_sweep must set every field */
  if (read_sweep(tmp_path, "--table", &sf) != 0) {
    if (sf.row != NULL)
      abort();
    return 0;
  }
  check_accepted(&sf);
  if (sf.rows == sf.points) {
    cli_args a;
    int saved;
    memset(&a, 0, sizeof a);
    a.format = size % 2 ? CLI_FORMAT_JSON : CLI_FORMAT_TEXT;
    a.curves = 2;
    a.curve_T[0] = 0;
    a.curve_T[1] = -0.25;
    fflush(stdout); /* the curves to /dev/null, the replay's TAP not */
    saved = dup(STDOUT_FILENO);
    if (saved < 0 || dup2(null_fd, STDOUT_FILENO) < 0)
      abort();
    (void)cli_write_curves(&a, sf.row, sf.rows);
    fflush(stdout);
    if (dup2(saved, STDOUT_FILENO) < 0)
      abort();
    close(saved);
  }
  free(sf.row);
  return 0;
}
