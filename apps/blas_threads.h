/* blas_threads.h -- the programs' BLAS thread count: one, unless the user
 * set OPENBLAS_NUM_THREADS or OMP_NUM_THREADS.
 *
 * The library splits the one step that scales (the kernel matrix's rows)
 * over the cores itself, and a sweep solves a point per core; OpenBLAS's
 * threads spin in sched_yield while those hold the cores, and its own
 * split of the dense products and of the HODLR setup gained nothing on 2
 * cores: the default run at Lambda = 1e-12 took 0.65 s on two BLAS
 * threads against 0.60 s on one, at 1e-10 0.51 s against 0.49 s (min of
 * 3; CPU time 0.9 s against 0.6 s). */
#ifndef EHL_BLAS_THREADS_H
#define EHL_BLAS_THREADS_H

#include <stdlib.h>

#ifdef HAVE_OPENBLAS_SET_NUM_THREADS
void openblas_set_num_threads(int num_threads);
#endif

/* Returns 1 if it set one thread, 0 if it left the count alone. */
static inline int ehl_app_one_blas_thread(void)
{
#ifdef HAVE_OPENBLAS_SET_NUM_THREADS
  if (!getenv("OPENBLAS_NUM_THREADS") && !getenv("OMP_NUM_THREADS")) {
    openblas_set_num_threads(1);
    return 1;
  }
#endif
  return 0;
}

#endif
