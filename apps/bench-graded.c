/* bench-graded.c -- the graded grid (EHL_GRID_GRADED) against its targets
 * and against the clustered grid, in one run:
 *
 *   bench-graded [--quick] [--cavitation] [--markdown FILE]
 *
 * (--cavitation: table 6 alone)
 *
 *  1. thick, ehl_compute with the defaults (graded, tol 1e-6), cold, at
 *     Lambda = 1e-2 .. 1e-12; the clustered grid (the default before) beside
 *     it where it converges in reasonable time;
 *  2. thin, the same at Lambda = 1e-10 .. 1e6;
 *  3. the error at a fixed node count (one solve on 801 nodes) at Lambda =
 *     1e-4, 1e-8, 1e-12, against ehl_compute on n = 3200 of the same grid,
 *     and the clustered grid at one n beside it;
 *  4. the preconditioner: the Jacobian's LU against its HODLR
 *     factorization, at fixed n from 1600 (1e-4) to 6400 (1e-12);
 *  5. the deflection: dense product with the exact hat coefficients on the
 *     graded nodes against the FFT convolution on the uniform grid that
 *     would resolve the same finest spacing;
 *  6. cavitation (the Reynolds outlet) against the Sommerfeld film at the
 *     same Lambda and fixed grid.
 * Wall times are single cold calls (each one a whole continuation and
 * refinement) on a shared machine: read ratios, not digits. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <fftw3.h>
#include <gsl/gsl_cblas.h>
#include <gsl/gsl_errno.h>

#include "bench_table.h"
#include "blas_threads.h"
#include "bench_util.h"
#include "ehl.h"
#include "ehl_kernel.h"

static FILE *md;
static int quick, cavitation_only;

/* What the graded grid's design rests on, measured while it was built
 * (not re-run here: the numbers are the commits' and the code's). */
static const char DESIGN_NOTES[] =
    "## Design notes (measured during development, not re-run by this "
    "bench)\n"
    "\n"
    "- Deflection: the dense product with the exact hat coefficients "
    "wins on every graded grid (table above: 90x to 2000x fewer "
    "seconds per product than one FFT on a uniform grid as fine as the "
    "finest graded spacing; the FFT would also need an exact remap of "
    "a non-uniform pressure). The coefficients cost one log per pair "
    "of node and interval (libm's, in a loop of their own; beyond 16 "
    "widths a series of 14 terms in a branch-free loop that the "
    "compiler vectorizes, 4 entries at a time with AVX2, the near "
    "intervals in closed form after; centrosymmetry halves the rows, "
    "rows split over the cores): n = 3201 on one core 23 -> 8 ns per "
    "entry, the entries the same to round-off (libmvec's vector log, "
    "4 ulp, was 25% faster still and not used: the film near dry is "
    "1e-8 of the deflection). A third of a level's products repeat the "
    "last one bit for bit (the residual where the preconditioner is "
    "set up, the quantities at the converged state): they are copied "
    "(3201 nodes, 1e-12: 10 of 33 products of 2.7 ms).\n"
    "- Preconditioner: the whole Jacobian, reused for up to 10 Newton "
    "steps from 500 nodes (a level needs one setup); below 1000 "
    "unknowns its LU by dgetrf, above it a HODLR factorization (table "
    "above). Reuse from 500 rather than 1000 nodes: the levels of 801 "
    "nodes and the truncation pair's renewed their LU (802 unknowns, "
    "10 to 16 ms) 4 to 6 times a level, now once, for a few more "
    "Krylov iterations (CPU time, one BLAS thread, min of 4 side by "
    "side: Lambda = 1e-4 0.26 -> 0.22 s, 1e-10 0.66 -> 0.59 s, 1e-12 "
    "2.04 -> 1.88 s, 1e-8 equal); from 400 nodes (the 401-node "
    "continuations) it gained nothing (1e-4, 1e-10, 1e-12: 1.00, 1.02, "
    "0.99) and on the 201-node continuation a stale LU made a step "
    "fail at 1e-12. HODLR needs the column of c and the load row taken "
    "out by a Schur complement: left in, that rank-one column "
    "dominated the blocks it crosses, and the relative compression "
    "tolerance dropped the rest (Lambda = 1e-8, 1601 unknowns: a "
    "relative residual of 5e-3 instead of 1e-6). Integrating the flux "
    "rows first (so that the contact blocks are the log kernel rather "
    "than its derivative) made the blocks singular: rejected. A "
    "single-precision LU (sgetrf, rows equilibrated) was 2x faster to "
    "factor but, near dry, GMRES then needed 30 to 80 iterations per "
    "Newton step (Lambda = 1e-12, n = 3200: 2.4 s -> 27 s): rejected.\n"
    "- HODLR sketch: it starts at 22 columns (rank 16 plus 6 to spare) "
    "and grows by its own size, the new columns orthogonalized against "
    "the old (two passes of block Gram-Schmidt and a QR, twice: once "
    "only, the QR completed the columns of an exhausted range with "
    "directions not orthogonal to the old ones, t-hodlr (e)) and only "
    "they applied. The Jacobian's off-diagonal blocks have ranks 7 to "
    "18 on average (largest 23) at 3201 nodes, Lambda = 1e-10; the "
    "former fixed start of 40 columns with a restart at twice the size "
    "did two to four times the work in the two products and more in "
    "the SVD of B (its cost goes as the sketch's square): the two "
    "HODLR setups of Lambda = 1e-10 (1601 and 3201 nodes) 0.41/0.36 s "
    "-> 0.32/0.25 s (load 6), ranks and t-hodlr's accuracies "
    "unchanged. The SVD of B through the QR of B^T and the SVD of its "
    "s x s factor (no LAPACKE transposes, Q2 applied only to the r "
    "columns kept) was measured next and did not pay (the same two "
    "setups 0.261 s against 0.255 s, min of 4): not kept.\n"
    "- HODLR blocks by adaptive cross approximation: a block of the "
    "Jacobian is a few rows of the kernel matrix per row, so one row or "
    "column of it costs O(n), and ACA with partial pivoting (first "
    "pivot the row next to the diagonal, stop at |u| |v| <= tol/10 of "
    "the block's norm, QR of both factors and the SVD of the core for "
    "the sketch's rank rule) needs O(n r^2) where the sketch's two "
    "products read the block 2 x 22 times. ACA is a heuristic, so "
    "each block is multiplied by 4 random vectors and the cross "
    "approximation kept only if it reproduces them to 10 tol; else the "
    "sketch compresses the block (t-hodlr: an entry no pivot meets is "
    "caught and sketched). Lambda = 1e-12, 3201 nodes: the Jacobian's "
    "setup 0.10 -> 0.06 s, film_guess's factorization of K_TT 0.077 -> "
    "0.043 s, Newton and GMRES iterations unchanged (4 and 5), no "
    "block refused at any Lambda of the table above; the results move "
    "by at most 2% of their bars (the solver's tolerance). The "
    "compression tolerance itself hardly matters: 1e-10 against 1e-7, "
    "1e-5 and 1e-4 gave CPU 0.55, 0.54, 0.53, 0.54 s at 1e-12 (3201 "
    "nodes: 4 Newton steps, 5 to 9 GMRES iterations).\n"
    "- Hand-over between graded levels near dry: film_guess aims at "
    "the coarser grid's film interpolated by Steffen's monotone cubic "
    "(positive between positive films) rather than linearly, which put "
    "the new nodes of the edge layers, where the film curves on the "
    "scale of the spacing, far off the finer grid's film. Newton steps "
    "per level, Lambda = 1e-10: 401 10 -> 6, 801 6 -> 4, 1601 7 -> 4 "
    "(one HODLR setup instead of two); 1e-12: 801 15 -> 6, 1601 8 -> "
    "5, 3201 7 -> 4 (CPU time 1e-10 0.69 -> 0.63 s, 1e-12 2.28 -> 1.98 "
    "s).\n"
    "- film_guess's bordered system on the thin-film nodes: where they "
    "are one run of nodes (the contact, always so far) and HODLR "
    "factors it, K_TT is taken in place from the kernel matrix instead "
    "of copied into an (m + 1)^2 buffer (m = 2211 at Lambda = 1e-12, n "
    "= 3201: 39 MB to fresh pages), and the right-hand side sums over "
    "the other nodes alone: the hand-over's film_guess at 3201 nodes "
    "0.154 -> 0.144 s, at 1601 0.051 -> 0.047 s (min of 3, load 8). "
    "Its cost is the HODLR factorization of K_TT (m = 2211: 0.09 to "
    "0.15 s, as much as the Jacobian's setup on the same grid; "
    "refinement 3 steps). A looser factorization does not pay: at "
    "tolerance 1e-6 (ranks 22 -> 11) it took 0.04 s, but the "
    "refinement needed 19 instead of 6 steps over the run, each a "
    "product with K_TT; 1e-8: 0.085 s and 7 steps.\n"
    "- Cold start: the coarsest graded grid (128 to 255 intervals) "
    "continues from Lambda = 0.1 down to 1e-10 at most and hands over "
    "there, the finer grid continuing from it. Below about 1e-11 the "
    "hand-over from 200 to 400 intervals failed (KINSOL, then 30 dense "
    "Newton steps), and the retries at 10 and 100 times Lambda "
    "re-solved both grids: the 401-node level of 1e-12 is reached in "
    "0.24 s instead of 0.50 s (3e-12: 0.15 against 0.35 s; 1e-11, "
    "where the hand-over worked: 0.22 against 0.19 s; wall, min of 3, "
    "load 6 to 8). Starting the chain at 256 intervals (a continuation "
    "on 401 nodes from 0.1) instead cost about twice the coarse path's "
    "time at 1e-12: rejected.\n"
    "- Where the time of a default thick run goes (Lambda = 1e-10, "
    "3201 nodes on the finest level, one BLAS thread, CPU 0.55 s on a "
    "loaded machine; perf and timers): the kernel matrices 0.11 s (one "
    "log per node and interval, mostly the finest grid's: 3201 nodes "
    "0.11 to 0.3 s against 0.04 s at 1601), the products delta = K p "
    "of the residuals and of J*v about 17% (dgemv streams the n x n "
    "matrix, 82 MB at 3201 nodes), the two HODLR setups 0.15 s, the 93 "
    "dense LUs 0.12 s before their reuse from 500 nodes (81 of them on "
    "the 201-node continuation at 0.33 ms), film_guess 0.045 s, the "
    "quantities' minimum of h between nodes (each evaluation a sum "
    "over the nodes) 6%, the truncation pair 9%, the solver's step of "
    "the budget 6%. At 1e-12 the finest level of 6401 nodes is 60% of "
    "the run (its kernel matrix 0.65 s, its HODLR setup 0.3 s).\n"
    "- The same at 1e-12 after the cross approximation, the vectorized "
    "series, the repeated products and one BLAS thread (CPU 0.43 s, wall "
    "0.44 s, min of 5 on an idle machine; was 0.58 s and 0.60 s): the "
    "3201-node level is about 0.25 s of it, its kernel matrix 0.06 s "
    "(two threads), HODLR setup 0.06 s, film_guess 0.04 s, 23 products "
    "of 2.7 ms; the 201- and 401-node continuations to 1e-12 0.09 s, "
    "the 1601-node level 0.08 s, the truncation pair 0.05 s.\n"
    "- OpenBLAS's threads on this shared 2-core machine: at load 8, "
    "Lambda = 1e-10 took 1.20 s on one thread against 2.04 s on two "
    "(1e-4: 0.66 against 0.71 s); they spin in sched_yield while the "
    "machine's other work holds the cores (perf: a third of all "
    "samples). The library leaves OPENBLAS_NUM_THREADS to its caller; "
    "the programs (the command line, the benchmarks) set one thread "
    "unless OPENBLAS_NUM_THREADS or OMP_NUM_THREADS is set "
    "(apps/blas_threads.h): the default run at 1e-12 0.65 -> 0.60 s, "
    "1e-10 0.51 -> 0.49 s (min of 3, CPU 0.9 -> 0.6 s).\n"
    "- Continuation: a last step within 15% of the current one is "
    "taken whole, so that the steps of 10 from 0.0125 do not end "
    "1.25e-10 -> 1e-10 by a solve of its own (one solve fewer on the "
    "201-node path and on the 401-node path at 1e-12; 26 Lambda from "
    "1e-12 to 1e4: all exit 0 on the same nodes, results within 2% of "
    "their bars).\n"
    "- The spectral (Chebyshev) preconditioner of the issue was not "
    "tried. It would replace a preconditioner that already gives one "
    "GMRES iteration per Newton step by one whose setup is cheaper, "
    "but whose every extra iteration costs a dense product (10 ms at "
    "3201 nodes); the edge layers, where the flux rows are not the log "
    "kernel's, are what it would leave to GMRES.\n"
    "- KINSOL's stopping target includes the residual's round-off "
    "level: below it Newton only crawled (Lambda = 1e-12 on 3201 "
    "nodes: 9.7 s -> 2.1 s).\n"
    "- Flux scheme: EHL_MIDPOINT (central, face film hm^3) against "
    "UPWIND2 (mean of cubes), graded n = 800, Lambda = 1e-4: error of "
    "A 1.1e-4 against 2.7e-3, of B 5.5e-5 against 8.7e-4.\n"
    "- Thin coating: Simpson's rule for the load (its c is the balance "
    "of a parabolic pressure; the trapezoid's error exceeded 1 - c "
    "near dry).\n"
    "- Grading: edge clusters 1/sqrt(d^2 + s^2) with d = delta/4 were "
    "the best of d = delta/32 .. delta and weights 0.5 .. 3 for A and "
    "B at fixed n; edge densities that fall off faster "
    "(asinh(asinh(s/d)/k)) bound the map's range but did not make A's "
    "error flat in Lambda (ratio 4.1 to 4.4 from 1e-4 to 1e-12, "
    "against 5.8).\n"
    "- Why the error at a fixed node count is not flat (thick, one solve "
    "on n = 800 against ehl_compute on n = 6400, bars below 1e-7 "
    "relative). With the log map, A's error is 1.34e-4, 2.74e-4, 4.17e-4, "
    "5.58e-4, 7.02e-4 at Lambda = 1e-4, 1e-6, .., 1e-12, the square of the "
    "map's range (41.1, 55.8, 70.5 at 1e-4, 1e-8, 1e-12) from 1e-8 on "
    "(error / range^2 = 1.3e-7, 1.4e-7, 1.4e-7; 8e-8 at 1e-4). Where the "
    "errors live, from one more node bump of mass 2 at u = asinh(s/d) = "
    "u0 on each side of each edge (s the distance to it, N fixed, "
    "1e-12): A's error falls most with u0 = 4, s ~ 27 d (7.0e-4 -> "
    "3.9e-4), B's with u0 = 2 (1.9e-4 -> 1.0e-4), h_min's with u0 = 0 "
    "(3.4e-3 -> 1.6e-3), c's with the bump at s ~ 0.1 .. 1 whatever "
    "Lambda (u0 = 12 at 1e-12, 8 to 10 at 1e-8: 2.4e-7 -> 1.2e-7). So the "
    "layer quantities are made within about 100 d of the edges and c in "
    "the outer region, as the hypothesis of a fixed budget per zone has "
    "it. Maps with such budgets (the edge density saturating beyond u = "
    "3 .. 12 by k tanh(u/k) or u / (1 + (u/U)^4)^(1/4), with or without "
    "the bump at u = 4, plus an outer asinh(s/e), e = 0.02 .. 0.1, or "
    "the power law s^(p-1), p = 1/4 or 2/5, of the hypothesis; 30 "
    "variants) cut the errors at 1e-12 (A to 3.0e-4 .. 4.6e-4, B to "
    "0.9e-4 .. 1.3e-4, h_min to 1.3e-3 .. 2.6e-3) but those at 1e-4 more "
    "(A to 2e-5 .. 1e-4), where the layer overlaps the outer region and "
    "its nodes serve both; and c traded against A (c's error at 1e-12 "
    "rose to 0.5e-6 .. 1.9e-6 where the outer zone lost nodes). The best "
    "max/min over c, A, B and h_min was 4.1 (log map: 5.25). With the "
    "layer's share of N held fixed (range 46 at 1e-4, 53 at 1e-12), A's "
    "error still grew 5.8x (5.1e-5 -> 3.0e-4): its error constant per "
    "layer node grows about 4x from 1e-4 (layers 0.025 wide, half the "
    "contact) to 1e-8, so the factor 3 from 1e-4 is out of reach of the "
    "grading alone, and the log map was kept. The issue's numpy code "
    "(A 1.1e-4 at 1e-4, 1.7e-4 at 1e-12 on 1600 intervals) does not "
    "contradict this: on 1600 intervals this code has 3.3e-5 and 1.75e-4, "
    "the same at 1e-12 and 3.3x smaller at 1e-4.\n"
    "- Error bar near dry: the four-level rule read every ratio of "
    "successive Richardson differences above 16 as a cancellation; the "
    "graded grid's R(n) converge at ratios 20 to 60 near dry before they "
    "settle at 8 (B at 1e-12: 58, 29, 18) and at 16 (dx^4) on the thin "
    "coating, so those bars were 25x to 200x the true error (B at 1e-12 "
    "on n = 3200: 1.5e-5 against 1.9e-7) and 1e-12 refined to 6400 "
    "nodes. Ratios up to 32 of one sign are now steady convergence "
    "capped at 8, and differences of opposite signs a cancellation (at "
    "3e-11, A on n = 1600, e2/e1 = -15.8 and the ratio-8 bar was 0.76 of "
    "the true error). Coverage against R of grids 4x finer, discretization "
    "bar over true error (cases above 1e-9 relative): thick (1e-12 .. "
    "100, 18 Lambda, n = 1600) 34 steady ratios <= 16: 1.26 .. 2.4, 5 "
    "ratios 16 .. 32: 1.84 .. 4.3, 5 cancellations: 10.5 .. 114, 9 "
    "three-level: 1.5 .. 27 (before: least 0.76); thin (1e-10 .. 1e6, "
    "17 Lambda, n = 1600 .. 12800) 12: 2.6 .. 10, 20: 1.93 .. 10.6, 11: "
    "5.5 .. 1100. The uniform and clustered grids keep the old rule (the "
    "ratio 32 there left t-estimate's clustered A at Lambda = 1 and 0.01 "
    "0.90x and 0.96x). Default command line, thick, every half decade "
    "from 1e-12 to 1e-2 (21 Lambda), main against this rule side by side "
    "at load 7: exit 0 at all; finest level 6401 -> 3201 nodes at 1e-12, "
    "3.16e-12, 1e-11 and 3.16e-11 (wall 5.2, 6.1, 6.7, 9.5 s -> 2.5, 3.1, "
    "1.5, 3.0 s), every other Lambda the same nodes and bars (3201 at "
    "1e-10, 2401 from 3.16e-10 to 1e-7, 1601 above); at 1e-12, the "
    "least of three alternating calls: 2.86 s (6401 nodes) against 1.10 "
    "s (3201). `--boundary-layer --lambda-range 1e-12:1e-2:11`: every "
    "point meets tol, 1e-12 and 1e-11 on 3200 intervals instead of 6400, "
    "15.4 s against 10.5 s (load 6 to 8). Lambda = 5e-13 still ends on "
    "6401 and 1e-13 on 8193.\n"
    "- Cavitation's cost on the thin coating (n = 6400, Lambda = 1 and "
    "1e4; perf, and the CPU time of the calling thread with "
    "OPENBLAS_NUM_THREADS=1, the least of 25 calls in rounds of 5, "
    "builds and outlets alternating): the Reynolds outlet cost 1.66x "
    "and 1.70x the Sommerfeld solve (0.070 s against 0.042 s), and two "
    "parts of the difference were work done again. (1) J*v found the "
    "cavity rows (cavity_row: each row's flux, D and dD) anew in every "
    "Krylov product, though they depend on the Newton point alone: 12% "
    "of the run, most of it in the finest level's budget step, whose "
    "GMRES multiplies up to 60 times at one point. ehl_jtimes now lists "
    "them once per point with the film it keeps there (hj_valid = 2; a "
    "new point or film clears it), the products bit for bit the same: "
    "1.66x -> 1.46x, 1.70x -> 1.47x. (2) Brent solves each graded node "
    "from the domain's bracket, a dozen evaluations of the map (an "
    "asinh, and on a pinned map an exp), and the pin's maps are not "
    "symmetric, so that a cavitating family solved 26036 nodes against "
    "a Sommerfeld family's 11376 (27% of its run against 13%). The node "
    "at the fraction k/N of the domain is the same double on every grid "
    "of its map (k/N = 2k/2N exactly), and so is an extension's node j "
    "steps / r beyond an end, for r and 2r; one ehl_family_compute now "
    "keeps, per thread, the finest nodes of its last 8 maps and "
    "extensions and solves only the new ones (14496 and 6053 nodes "
    "solved; every result bit for bit), and the pin's bend skips its "
    "exp beyond 9 widths, where it is below half a unit in the last "
    "place of F. Together 1.19x and 1.26x (Reynolds 0.050 s, Sommerfeld "
    "0.042 s and 0.040 s). The thick substrate's ratios are unchanged "
    "(CPU time of the process, one BLAS thread: Lambda = 1, 100, 1e4: "
    "1.34, 1.30, 1.02 -> 1.30, 1.29, 1.01; its time is the kernel "
    "matrices' and the dense products'). Not changed: the pin's four "
    "coarse solves (N and 2N unpinned, then on the first pin), 13% of "
    "the thin cavitating run; fewer or cheaper ones move every result "
    "of the family beyond round-off. Rejected: inverting the map in "
    "closed form where it has no edge clusters (Lambda >= 1/2: x = L "
    "sinh(y), y the bend's inverse by Newton), 1.22x without the node "
    "cache but not bit for bit: the values moved at round-off, the "
    "rupture's by 4e-10 (its pin and truncation pair amplify rounding), "
    "and the domain part of x_rupture's bar, the difference of the two "
    "extended solves, which is noise at that level, moved 2.6e-5 -> "
    "3.6e-5 (Lambda = 1) and 3.3e-3 -> 1.6e-3 (1e4); `--constants "
    "--substrate thin`'s rupture bar rose above the 1e-4 that "
    "cli-cavitation asserts. In the table above (one run of "
    "`bench-graded --cavitation`, 2026-12-22 11:25 UTC, load 4.2) "
    "against main's code run just before it by the same bench: thin, "
    "Lambda = 1, 1.67 -> 1.27 (wall) and 1.66 -> 1.27 (CPU); 1e4, 1.73 "
    "-> 1.33 and 1.74 -> 1.33. Thick, Lambda = 1, 100, 1e4: 1.57, 1.46, "
    "0.91 -> 1.56, 1.48, 0.49 (wall; the Sommerfeld call at 1e4 varies "
    "0.39 .. 0.82 s from run to run) and 1.58, 1.49, 0.87 -> 1.59, "
    "1.47, 0.60 (CPU): at Lambda = 1 above 1.5 on this loaded machine "
    "with either code (1.43 in the quiet run the table had before).\n"
    "- The incompressible thin layer in the rigid regime (nu = 1/2, D ="
    " 1e-3, Lambda = 1e6, the one of the 98 layer targets that missed "
    "tol: bars 1.1e-5 on 6400 nodes, exit 3): above Lambda = 1/2 the "
    "map has no edge clusters, and its tails' density 1/sqrt(L^2 + "
    "x^2), L = Lh/2 = 0.9, spaced the pressure zone (|x| ~ 1 to 10) "
    "1.76 D to 2.6 D apart on 6400 nodes, 6.1 D at x = 3. Fixed grids "
    "on maps with a core g atan(x/X) added (g = 10, 40; X = 1.5, 1.8, "
    "3; n = 1024 .. 16384) all converge to c = -3.2755104 (the old map "
    "too, by Richardson on 12800 and 25600), and the finer their "
    "spacing in |x| < 2, the sooner c's differences keep one sign (old "
    "map: from 4096; g = 10, X = 1.5: 2048; g = 40: 1024) and A's and "
    "B's fall 4x per doubling. The layer's model now gives the graded "
    "map a core of weight `rigid_core` = 10 with X = Lh (model.h, "
    "model_layer.c; the half-space and coating tables have none, so "
    "their results are bit for bit the same: `--lambda 1e-4` and "
    "`1e-12` JSON identical but for wall_s, and nu = 0.3 and Lambda < "
    "1/2 too): 43 % of the nodes in |x| < Lh, spacing 1.03 D at x = 0 "
    "and 1.37 D at x = 1 on 6400. c's differences on 1600 .. 25600: "
    "-1.8e-6, -2.5e-6, -7.4e-7, -1.9e-7. Default run: exit 0 on 6400 "
    "nodes, c = -3.2755094 +- 2.5e-6 (worst relative bar 7.5e-7), bar "
    "over distance to the Richardson limit of n = 12800 and 25600: c "
    "2.5, h_min 2.5, A 17, B 20, E 22. The other 11 changed targets (D "
    "= 1e-3, 1e-2, 0.1 by Lambda = 1, 1e2, 1e4, 1e6) meet tol, bars 2.6"
    " .. 3700 times the distance to the limit of 8192 and 16384 (least:"
    " D = 0.1, Lambda = 1, c; D = 1e-3, Lambda = 1, E 3.2 and A 3.4); "
    "their finest levels 3200 -> 1600 (D = 1e-3 at Lambda = 1), 6400 ->"
    " 1600 (1e-3 at 1e2), 6400 -> 3200 (1e-2 at 1e6), 3200 -> 1600 (0.1"
    " at 1e6), the others unchanged. Off the matrix, D = 3e-3, 3e-2 and"
    " 0.2 by Lambda = 0.5, 10, 1e3, 1e5 meet tol before and after "
    "(worst bars 1.5e-7 .. 7.5e-7 after), the three checked against the"
    " limit of 8192 and 16384 (3e-3 at 1e3 and 1e5, 3e-2 at 1e5) with "
    "bars 5.8 .. 820 times their distance to it. Weights: 5 left the "
    "case at 1.0e-6 (exit 3); 20 starved the tails (the domain's part "
    "of A's bar, from the coarsest level, 1.1e-6 relative; 3.9e-7 with "
    "10, 3.5e-8 with none). Cost at equal nodes (`--grid graded --n "
    "6400`, least of 3 alternating, this case): half-space 0.84 s, "
    "layer 1.23 s on the old map and 1.27 s with the core (1.5x the "
    "half-space, the kernel's tables included). With `--cavitation "
    "reynolds` (D = 1e-2, Lambda = 10; 1e-3, 1e3) the core's runs meet "
    "tol on 3200 nodes instead of 1600 (0.71 and 0.47 s against 0.50 "
    "and 0.41), c within the old map's bars.\n"
    "- The layer's second branch near dry (D = 1e-2, nu = 1/2, between "
    "the turns at Lambda = 1.158e-6 and 1.93e-6, where a run returns "
    "the branch continued from 0.1): below 0.1 `ehl_compute` probes for"
    " it on its coarsest level's grid (near-dry starts at Lambda, "
    "Lambda/10, Lambda/100 continued up, at most 1000 convolutions of "
    "the call's budget) and confirms a state more than 10 tol away by "
    "Newton on the next level's grid. Found at 1.3e-6, 1.5e-6, 1.7e-6, "
    "1.9e-6 (A 31 % to 41 % from the returned branch, on n = 400); none"
    " at 1.2e-6 or 2e-6 .. 1e-5, nor at 1e-6 .. 1e-2 (5 Lambda) for any"
    " of the 7 D at nu = 1/2 and 0.3. Probes that find it take 150 to "
    "300 convolutions; failing ones ran to 7500 uncapped (0.4 s on a "
    "1.1 s run at 1e-5), so the cap: 0.05 to 0.07 s on 0.6 s at 2e-6 "
    "and 1e-5 (least of 2, side by side); the 21 targets below 0.1 at "
    "nu = 1/2 together no slower (15.9 -> 15.6 s), nor the 21 at 0.3 "
    "(14.9 -> 12.7 s; a noisy load). Values and bars unchanged bit for "
    "bit; total_convolutions includes the probe.\n"
    "- The layer's pressure piecewise quadratic wherever D < b, at any "
    "nu (it had been so only where (4/3) D^3 outweighs s b^2, nu = 1/2 "
    "at D <= 0.1): below nu = 1/2 the kernel's D^3 p'' is the next term"
    " after s p, and the hats' kinks still showed in it. nu = 0.49, D ="
    " 1e-3, Lambda = 1, fixed n = 400 .. 3200: orders of c 0.05, 2.2, "
    "4.1 and of B 2.9, 1.7, 1.0 with hats, 1.985 .. 2.000 for c, A, B "
    "and h_min with the quadratic. Of the 49 (D, Lambda) from 1e-3 to "
    "1e3 by 1e-6 to 1e6: nu = 0.49 40 -> 49 meet tol; nu = 0.3, 0.1 and"
    " 0.3 slipping 49 -> 49, nu = 0.3 at D = 1e-3 on 1600 .. 3200 nodes"
    " where the hats took 1600 .. 6400, the worst bars 3x to 10x "
    "smaller (the 49 in 209 s -> 202 s at nu = 0.3, 219 -> 204 s at "
    "0.49, on a loaded machine). The audit (tests/audit: Richardson of "
    "raw solves on 1024 .. 8192 nodes over a 4x longer domain) found "
    "the hats' nu = 0.3, D = 1e-3, Lambda = 100 short: c = -0.601616244"
    " +- 3.5e-7 against the quadratic's limit -0.6016166991 (1.3x its "
    "bar; the hats' own references converged at ratios 1.4, not 8); "
    "with the quadratic the eight cases audited (nu = 0.1 .. 0.49, "
    "bonded and slipping, D = 1e-3 .. 0.1, Lambda = 1e-6 .. 1e6) cover "
    "with at most 0.70 of the bar. The incompressible core (above) "
    "keeps its own condition, (4/3) D^3 >= s b^2, so that nu < 1/2 is "
    "not moved by it; nu = 1/2 bit for bit the same. Each bubble's "
    "moments then came from the hats' own panels and points (M0 = F + R, "
    "M1 = R, and one more sum for M2), the matrix in one pass: the layer "
    "at D = 0.01 on 1600 and 3200 nodes 1.85x and 1.81x of the half-space "
    "-> 1.37x and 1.28x (table above).\n"
    "- Newton at the state's own precision (thick, below Lambda ~ "
    "5e-14): the stopping test allows each flux row rtol plus its "
    "round-off model (floor_rows: the film's h known to 4 eps of its "
    "terms); at Lambda = 3e-14 on n = 1025 the contact's rows stalled "
    "at 2e-10 .. 3e-10 against 1.8e-10, and moving every component of "
    "the converged state by one unit in its last place moved those rows"
    " by 1e-9 .. 3e-9 (5x to 16x the model; the kernel carries each p_j"
    " ~ 1 into a film 3e-9 thick). The deflection's own rounding was "
    "not it: dgemv against a long double sum, 0.03 .. 0.19 of the "
    "model's term at every level and Lambda. Newton stalled on every "
    "grid (line searches of 30 halvings) and the call gave up after 150"
    " s at 1e-14; a floor 10x larger let 3e-14 finish in 3.5 s. Now, "
    "where the first reading fails, the test reads each row's noise "
    "from four such moves (signs from a fixed sequence) and allows it: "
    "3e-14 meets tol in 3.8 s and 1e-14 in 19 s on 8192 nodes, their "
    "bars 0.29 and 0.29 (c), at most 0.73 (h0) of the distance to the "
    "Richardson limit of 1024 .. 8192 on a 4x longer domain; 5e-14 in "
    "2.9 s; 2e-14 ends at 1.0e-6 (just short); 5e-15 and 1e-15 fail in "
    "8 to 11 s (the truncation pair's continuation). 1e-4 .. 3e-13 are "
    "bit for bit the same (the first reading passes there); 1e-13 moved"
    " by 1e-10 relative of B, 8e-4 of its bar.\n";

static double worst_bar(const ehl_result *r)
{
  double e = r->c.error / fmax(fabs(r->c.value), 1.0);
  e = fmax(e, r->A.error / fabs(r->A.value));
  return fmax(e, r->B.error / fabs(r->B.value));
}

static int compute(ehl_substrate sub, ehl_grid grid, size_t n, double Lambda,
                   ehl_result *r)
{
  ehl_options o;
  ehl_options_default(&o);
  o.problem.substrate = sub;
  o.tuning.grid = grid;
  o.tuning.n = n;
  return ehl_compute(&o, Lambda, 0.0, r);
}

static void defaults_table(ehl_substrate sub, const double *lambdas, int m,
                           double t_target)
{
  static const char *cols[] = {"Lambda", "grid", "status", "wall_s", "n",
                               "nodes", "worst_bar", "newton", "target"};
  bench_table t;
  table_begin(&t, NULL, NULL, md, 9, cols);
  for (int i = 0; i < m; i++) {
    for (int g = 0; g < 2; g++) {
      ehl_grid grid = g ? EHL_GRID_CLUSTERED : EHL_GRID_GRADED;
      ehl_result r;
      int rc;
      /* the clustered grid beside it only where it finishes in seconds */
      if (g && (sub == EHL_THIN || lambdas[i] < 1e-5 || lambdas[i] > 1e-1 ||
                quick))
        continue;
      rc = compute(sub, grid, 0, lambdas[i], &r);
      table_cell(&t, "%g", lambdas[i]);
      table_cell(&t, "%s", g ? "clustered" : "graded");
      table_cell(&t, "%d", rc);
      table_cell(&t, "%.3f", r.wall_s);
      table_cell(&t, "%zu", r.n);
      table_cell(&t, "%zu", r.nodes);
      table_cell(&t, "%.1e", r.converged ? worst_bar(&r) : NAN);
      table_cell(&t, "%d", r.newton_iterations);
      table_cell(&t, "%s", g ? "-"
                           : rc == 0 && r.wall_s <= t_target &&
                                     (sub == EHL_THIN || r.nodes <= 4000)
                               ? "met"
                               : "missed");
      table_end_row(&t);
    }
  }
  table_close(&t);
}

/* One solve on a fixed grid (no refinement): its raw quantities. */
static int single(ehl_grid grid, size_t n, double Lambda, ehl_result *r)
{
  ehl_options o;
  ehl_solver *s = NULL;
  int rc;
  ehl_options_default(&o);
  o.tuning.grid = grid;
  o.tuning.n = n;
  rc = ehl_solver_create(&o, Lambda, &s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solve_continuation(s, Lambda, 0.0, r);
  ehl_solver_free(s);
  return rc;
}

static double rel(double v, double ref) { return fabs(v - ref) / fabs(ref); }

static void fixed_n_table(void)
{
  static const char *cols[] = {"grid", "Lambda", "nodes", "err_c", "err_A",
                               "err_B", "err_h_min", "wall_s"};
  const double lambdas[3] = {1e-4, 1e-8, 1e-12};
  double err[2][3][4];
  bench_table t;
  table_begin(&t, NULL, NULL, md, 8, cols);
  for (int g = 0; g < 2; g++)
    for (int i = 0; i < 3; i++) {
      ehl_result ref, r;
      int rc;
      for (int q = 0; q < 4; q++)
        err[g][i][q] = NAN;
      /* the reference: the graded grid's own refinement on n = 3200 */
      if (compute(EHL_THICK, EHL_GRID_GRADED, 3200, lambdas[i], &ref))
        continue;
      rc = g ? single(EHL_GRID_CLUSTERED, 16384, lambdas[i], &r)
             : single(EHL_GRID_GRADED, 800, lambdas[i], &r);
      table_cell(&t, "%s", g ? "clustered n=16384" : "graded n=800");
      table_cell(&t, "%g", lambdas[i]);
      if (rc) {
        for (int k = 0; k < 6; k++)
          table_cell(&t, "%s", k == 0 ? "failed" : "-");
        table_end_row(&t);
        continue;
      }
      err[g][i][0] = rel(r.c.value, ref.c.value);
      err[g][i][1] = rel(r.A.value, ref.A.value);
      err[g][i][2] = rel(r.B.value, ref.B.value);
      err[g][i][3] = rel(r.h_min.value, ref.h_min.value);
      table_cell(&t, "%zu", r.nodes);
      for (int q = 0; q < 4; q++)
        table_cell(&t, "%.2e", err[g][i][q]);
      table_cell(&t, "%.3f", r.wall_s);
      table_end_row(&t);
    }
  table_close(&t);
  for (int g = 0; g < 2; g++) {
    const char *names[4] = {"c", "A", "B", "h_min"};
    char line[256];
    int len = snprintf(line, sizeof line, "%s: max/min over Lambda:",
                       g ? "clustered" : "graded");
    for (int q = 0; q < 4; q++) {
      double lo = INFINITY, hi = 0;
      int solved = 0;
      for (int i = 0; i < 3; i++)
        if (isfinite(err[g][i][q])) {
          lo = fmin(lo, err[g][i][q]);
          hi = fmax(hi, err[g][i][q]);
          solved++;
        }
      if (solved < 3)
        len += snprintf(line + len, sizeof line - (size_t)len,
                        " %s n/a (%d of 3 solved)", names[q], solved);
      else
        len += snprintf(line + len, sizeof line - (size_t)len, " %s %.2g",
                        names[q], hi / lo);
    }
    printf("# %s (flat within 3 is the target)\n", line);
    if (md)
      fprintf(md, "%s (flat within 3 is the target)\n\n", line);
  }
}

typedef struct {
  size_t n;
  const double *K;
  const double *p;
  double *out;
} apply_arg;

/* One zero-padded linear convolution of m points with FFTW (what the
 * library's uniform and clustered grids do per deflection): the pressure
 * padded to 2m, forward, times the kernel's transform, back. */
typedef struct {
  size_t m;
  double *buf;
  fftw_complex *spec, *kernel;
  fftw_plan fwd, bwd;
} fft_conv;

static int fft_conv_init(fft_conv *f, size_t m)
{
  size_t M = 2 * m, nc = m + 1;
  f->m = m;
  f->buf = fftw_alloc_real(M);
  f->spec = fftw_alloc_complex(nc);
  f->kernel = fftw_alloc_complex(nc);
  if (!f->buf || !f->spec || !f->kernel)
    return -1;
  f->fwd = fftw_plan_dft_r2c_1d((int)M, f->buf, f->spec, FFTW_ESTIMATE);
  f->bwd = fftw_plan_dft_c2r_1d((int)M, f->spec, f->buf, FFTW_ESTIMATE);
  for (size_t k = 0; k < nc; k++)
    f->kernel[k][0] = 1.0 / (1.0 + (double)k), f->kernel[k][1] = 0.0;
  return f->fwd && f->bwd ? 0 : -1;
}

static void fft_conv_free(fft_conv *f)
{
  if (f->fwd)
    fftw_destroy_plan(f->fwd);
  if (f->bwd)
    fftw_destroy_plan(f->bwd);
  fftw_free(f->buf);
  fftw_free(f->spec);
  fftw_free(f->kernel);
}

static void do_fft(void *a)
{
  fft_conv *f = a;
  memset(f->buf + f->m, 0, f->m * sizeof(double)); /* the padding */
  fftw_execute(f->fwd);
  for (size_t k = 0; k <= f->m; k++) {
    double re = f->spec[k][0], im = f->spec[k][1];
    f->spec[k][0] = re * f->kernel[k][0] - im * f->kernel[k][1];
    f->spec[k][1] = re * f->kernel[k][1] + im * f->kernel[k][0];
  }
  fftw_execute(f->bwd);
}

/* The nodes of the graded grid of N intervals at Lambda on [-X, X], from
 * a solver's profile. */
static int graded_nodes(double Lambda, double X, size_t N, double *x)
{
  ehl_options o;
  ehl_solver *s = NULL;
  int rc;
  ehl_options_default(&o);
  o.tuning.grid = EHL_GRID_GRADED;
  o.tuning.n = N;
  o.problem.x_min = -X;
  o.problem.x_max = X;
  rc = ehl_solver_create(&o, Lambda, &s);
  if (rc == EHL_SUCCESS)
    rc = ehl_solver_size(s) == N + 1
             ? ehl_solver_profile(s, x, NULL, NULL, NULL)
             : EHL_EINVAL;
  ehl_solver_free(s);
  return rc;
}

static void do_gemv(void *a)
{
  apply_arg *g = a;
  cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)g->n, (int)g->n, 1.0, g->K,
              (int)g->n, g->p, 1, 0.0, g->out, 1);
}


static void deflection_table(void)
{
  static const char *cols[] = {"nodes", "kmat_s", "gemv_s", "dx_min",
                               "uniform_n", "fft_s", "fft/gemv"};
  const size_t ns[4] = {800, 1600, 3200, 6400};
  bench_table t;
  table_begin(&t, NULL, NULL, md, 7, cols);
  for (int k = 0; k < (quick ? 2 : 4); k++) {
    size_t N = ns[k], n = N + 1, nu;
    double *x = malloc(n * sizeof(double)), *K = malloc(n * n * sizeof(double));
    double *p = malloc(n * sizeof(double)), *out = malloc(n * sizeof(double));
    double t0, kmat_s, dxmin = INFINITY, fft_s = NAN;
    bench_samples sg, sf;
    apply_arg a = {n, K, p, out};
    if (!x || !K || !p || !out || graded_nodes(1e-8, 8.0, N, x)) {
      free(x);
      free(K);
      free(p);
      free(out);
      continue;
    }
    for (size_t i = 0; i < n; i++)
      p[i] = fabs(x[i]) < 1 ? sqrt(1 - x[i] * x[i]) : 0.0;
    t0 = bench_now();
    ehl_hat_kernel_matrix(n, x, K);
    kmat_s = bench_now() - t0;
    bench_repeat(do_gemv, &a, 3, 0.1, &sg);
    for (size_t i = 0; i + 1 < n; i++)
      dxmin = fmin(dxmin, x[i + 1] - x[i]);
    /* the uniform grid that holds this spacing everywhere; the FFT is
     * timed at the next power of two, at most 2^22, and scaled by n log n
     * to nu points */
    nu = (size_t)ceil(16.0 / dxmin) + 1;
    {
      size_t m = 1024;
      while (m < nu && m < ((size_t)1 << 22))
        m *= 2; /* a power of two, at most 2^22 */
      fft_conv f = {0, NULL, NULL, NULL, NULL, NULL};
      if (fft_conv_init(&f, m) == 0) {
        for (size_t i = 0; i < m; i++)
          f.buf[i] = 1.0 / (1.0 + (double)i);
        bench_repeat(do_fft, &f, 3, 0.1, &sf);
        fft_s = bench_min(&sf) * ((double)nu * log((double)nu)) /
                ((double)m * log((double)m));
      }
      fft_conv_free(&f);
    }
    table_cell(&t, "%zu", n);
    table_cell(&t, "%.4f", kmat_s);
    table_cell(&t, "%.2e", bench_min(&sg));
    table_cell(&t, "%.2e", dxmin);
    table_cell(&t, "%zu", nu);
    table_cell(&t, "%.2e", fft_s);
    table_cell(&t, "%.0f", fft_s / bench_min(&sg));
    table_end_row(&t);
    free(x);
    free(K);
    free(p);
    free(out);
  }
  table_close(&t);
}

/* The preconditioner of the graded grid: the whole Jacobian's LU by
 * dgetrf against its HODLR factorization, in ehl_compute at a fixed n (its
 * four levels n/8 .. n and the truncation pair), each cold. */
static void precond_table(void)
{
  static const char *cols[] = {"Lambda", "n", "precond", "status", "wall_s",
                               "newton", "krylov", "A", "A_bar",
                               "lu/hodlr"};
  const struct {
    double Lambda;
    size_t n;
  } cases[] = {{1e-4, 1600}, {1e-8, 2400}, {1e-10, 3200}, {1e-12, 6400}};
  bench_table t;
  table_begin(&t, NULL, NULL, md, 10, cols);
  for (int i = 0; i < (quick ? 2 : 4); i++) {
    double wall[2];
    for (int h = 0; h < 2; h++) {
      ehl_options o;
      ehl_result r;
      int rc;
      ehl_options_default(&o);
      o.tuning.grid = EHL_GRID_GRADED;
      o.tuning.n = cases[i].n;
      o.tuning.precond_hodlr = h;
      rc = ehl_compute(&o, cases[i].Lambda, 0.0, &r);
      wall[h] = r.wall_s;
      table_cell(&t, "%g", cases[i].Lambda);
      table_cell(&t, "%zu", cases[i].n);
      table_cell(&t, "%s", h ? "HODLR" : "LU");
      table_cell(&t, "%d", rc);
      table_cell(&t, "%.3f", r.wall_s);
      table_cell(&t, "%d", r.newton_iterations);
      table_cell(&t, "%d", r.krylov_iterations);
      table_cell(&t, "%.12g", r.A.value);
      table_cell(&t, "%.1e", r.A.error);
      if (h)
        table_cell(&t, "%.2f", wall[0] / wall[1]);
      else
        table_cell(&t, "%s", "-");
      table_end_row(&t);
    }
  }
  table_close(&t);
}

/* ehl_compute on a fixed graded n with and without the Reynolds outlet:
 * the minimum wall time of at least CAV_REPS cold calls each (more, up to
 * CAV_REPS_MAX, until the calls took CAV_SECONDS: the thin coating's take
 * 0.05 s), the two outlets alternating (so that a shared machine's load
 * falls on both alike), and the ratio (target 1.5). */
#define CAV_REPS 5
#define CAV_REPS_MAX 40
#define CAV_SECONDS 2.0
/* The CPU time of the process (every thread's), seconds */
static double cpu_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void cavitation_table(void)
{
  static const char *cols[] = {"substrate", "Lambda", "n",      "outlet",
                               "status",    "wall_s", "cpu_s",  "newton",
                               "krylov",    "x_rupture", "ratio", "cpu_ratio"};
  const struct {
    ehl_substrate sub;
    double Lambda;
    size_t n;
  } cases[] = {{EHL_THICK, 1, 1600}, {EHL_THICK, 100, 1600},
               {EHL_THICK, 1e4, 1600}, {EHL_THIN, 1, 6400},
               {EHL_THIN, 1e4, 6400}};
  bench_table t;
  table_begin(&t, NULL, NULL, md, 12, cols);
  for (int i = 0; i < (quick ? 2 : 5); i++) {
    double wall[2] = {INFINITY, INFINITY}, cpu[2] = {INFINITY, INFINITY};
    double spent = 0.0;
    ehl_options o[2];
    ehl_result r[2];
    int rc[2] = {0, 0};
    for (int cav = 0; cav < 2; cav++) {
      ehl_options_default(&o[cav]);
      o[cav].problem.substrate = cases[i].sub;
      o[cav].tuning.grid = EHL_GRID_GRADED;
      o[cav].tuning.n = cases[i].n;
      o[cav].problem.cavitation =
          cav ? EHL_CAVITATION_REYNOLDS : EHL_CAVITATION_NONE;
    }
    for (int k = 0; k < CAV_REPS_MAX && (k < CAV_REPS || spent < CAV_SECONDS);
         k++)
      for (int cav = 0; cav < 2; cav++) {
        double c0 = cpu_seconds();
        rc[cav] = ehl_compute(&o[cav], cases[i].Lambda, 0.0, &r[cav]);
        cpu[cav] = fmin(cpu[cav], cpu_seconds() - c0);
        wall[cav] = fmin(wall[cav], r[cav].wall_s);
        spent += r[cav].wall_s;
      }
    for (int cav = 0; cav < 2; cav++) {
      table_cell(&t, "%s", cases[i].sub == EHL_THIN ? "thin" : "thick");
      table_cell(&t, "%g", cases[i].Lambda);
      table_cell(&t, "%zu", cases[i].n);
      table_cell(&t, "%s", cav ? "reynolds" : "sommerfeld");
      table_cell(&t, "%d", rc[cav]);
      table_cell(&t, "%.3f", wall[cav]);
      table_cell(&t, "%.3f", cpu[cav]);
      table_cell(&t, "%d", r[cav].newton_iterations);
      table_cell(&t, "%d", r[cav].krylov_iterations);
      table_cell(&t, "%.6g", r[cav].x_rupture.value);
      if (cav) {
        table_cell(&t, "%.2f", wall[1] / wall[0]);
        table_cell(&t, "%.2f", cpu[1] / cpu[0]);
      } else {
        table_cell(&t, "%s", "-");
        table_cell(&t, "%s", "-");
      }
      table_end_row(&t);
    }
  }
  table_close(&t);
}

/* The layer against the half-space at equal nodes: ehl_compute on a fixed
 * graded n, the minimum wall time of 3 cold calls each (the layer's
 * kernel tables are made once per process: the first call, outside the
 * minimum, pays them), and the ratio (target 2). */
static void layer_table(void)
{
  static const char *cols[] = {"Lambda", "n", "substrate", "D", "status",
                               "wall_s", "newton", "A", "A_bar", "ratio"};
  const double lambdas[2] = {1e-2, 1}, Ds[3] = {0.01, 1, 100};
  const size_t ns[2] = {1600, 3200};
  bench_table t;
  table_begin(&t, NULL, NULL, md, 10, cols);
  for (int l = 0; l < 2; l++)
    for (int k = 0; k < (quick ? 1 : 2); k++) {
      double base = NAN;
      for (int d = -1; d < 3; d++) {
        ehl_options o;
        ehl_result r;
        double wall = INFINITY;
        int rc = 0;
        ehl_options_default(&o);
        o.tuning.grid = EHL_GRID_GRADED;
        o.tuning.n = ns[k];
        if (d >= 0) {
          o.problem.substrate = EHL_LAYER;
          o.problem.thickness = Ds[d];
          o.problem.poisson = 0.3;
          ehl_compute(&o, lambdas[l], 0.0, &r); /* the tables, once */
        }
        for (int rep = 0; rep < 3; rep++) {
          rc = ehl_compute(&o, lambdas[l], 0.0, &r);
          wall = fmin(wall, r.wall_s);
        }
        if (d < 0)
          base = wall;
        table_cell(&t, "%g", lambdas[l]);
        table_cell(&t, "%zu", ns[k]);
        table_cell(&t, "%s", d < 0 ? "thick" : "layer");
        if (d < 0)
          table_cell(&t, "%s", "-");
        else
          table_cell(&t, "%g", Ds[d]);
        table_cell(&t, "%d", rc);
        table_cell(&t, "%.3f", wall);
        table_cell(&t, "%d", r.newton_iterations);
        table_cell(&t, "%.12g", r.A.value);
        table_cell(&t, "%.1e", r.A.error);
        table_cell(&t, "%.2f", wall / base);
        table_end_row(&t);
      }
    }
  table_close(&t);
}

static void section(const char *title, const char *text)
{
  printf("# %s\n", title);
  if (md)
    fprintf(md, "## %s\n\n%s\n\n", title, text);
}

/* The bars of ehl_compute on n = 1600 and 3200 against a family of
 * graded grids at least 2.5x finer and nested in neither (thick 8192, thin
 * 25600): their relative difference, the bar and its discretization part
 * relative to the same, and the reference's own bar. */
static void coverage_table(void)
{
  static const char *cols[] = {"substrate", "Lambda", "n", "q", "diff",
                               "bar", "disc/diff", "ref_bar", "covers"};
  const double thick_l[] = {1e-12, 3e-11, 1e-10, 1e-8, 1e-4};
  const double thin_l[] = {1e-8, 1e-5, 1e-3, 1};
  const size_t ns[2] = {1600, 3200};
  double worst = INFINITY;
  int rows = 0, covered = 0;
  bench_table t;
  table_begin(&t, NULL, NULL, md, 9, cols);
  for (int sb = 0; sb < 2; sb++) {
    ehl_substrate sub = sb ? EHL_THIN : EHL_THICK;
    const double *ls = sb ? thin_l : thick_l;
    int m = sb ? 4 : 5;
    for (int i = 0; i < m; i++) {
      ehl_result ref;
      if (compute(sub, EHL_GRID_GRADED, sb ? 25600 : 8192, ls[i], &ref))
        continue;
      for (int k = 0; k < 2; k++) {
        ehl_result r;
        if (compute(sub, EHL_GRID_GRADED, ns[k], ls[i], &r))
          continue;
        for (int q = 0; q < 3; q++) {
          const ehl_estimate *a = q == 0 ? &r.c : q == 1 ? &r.A : &r.B;
          const ehl_estimate *b = q == 0   ? &ref.c
                                  : q == 1 ? &ref.A
                                           : &ref.B;
          double scale = q == 0 ? fmax(fabs(b->value), 1.0) : fabs(b->value);
          double diff = fabs(a->value - b->value);
          int cov = diff <= a->error + b->error;
          table_cell(&t, "%s", sb ? "thin" : "thick");
          table_cell(&t, "%g", ls[i]);
          table_cell(&t, "%zu", ns[k]);
          table_cell(&t, "%s", q == 0 ? "c" : q == 1 ? "A" : "B");
          table_cell(&t, "%.1e", diff / scale);
          table_cell(&t, "%.1e", a->error / scale);
          table_cell(&t, "%.2f", a->discretization / diff);
          table_cell(&t, "%.1e", b->error / scale);
          table_cell(&t, "%s", cov ? "yes" : "NO");
          table_end_row(&t);
          rows++;
          covered += cov;
          /* where the difference is well above the reference's bar */
          if (diff > 10 * b->error)
            worst = fmin(worst, a->discretization / diff);
        }
      }
    }
  }
  table_close(&t);
  printf("# %d of %d bars cover; least disc/diff where diff > 10 ref_bar: "
         "%.2f\n", covered, rows, worst);
  if (md)
    fprintf(md, "%d of %d bars cover the difference (within the sum of "
            "the two bars); the least discretization part over the "
            "difference, where the difference is above 10 times the "
            "reference's bar: %.2f.\n\n", covered, rows, worst);
}

int main(int argc, char **argv)
{
  const double thick[] = {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  const double thin[] = {1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1, 1e2, 1e4, 1e6};
  bench_machine m;
  ehl_app_one_blas_thread(); /* as the command line: blas_threads.h */
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--quick") == 0)
      quick = 1;
    else if (strcmp(argv[i], "--cavitation") == 0)
      cavitation_only = 1;
    else if (strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
      if (!(md = fopen(argv[++i], "w"))) {
        fprintf(stderr, "bench-graded: cannot write %s\n", argv[i]);
        return 4;
      }
    } else {
      fprintf(stderr, "usage: bench-graded [--quick] [--cavitation] "
                      "[--markdown FILE]\n");
      return 2;
    }
  }
  gsl_set_error_handler_off(); /* libehl reports through status codes */
  bench_machine_get(&m);
  printf("# cpu = %s\n# nproc = %ld\n# date = %s\n# loadavg = %s\n"
         "# OPENBLAS_NUM_THREADS = %s\n",
         m.cpu, m.nproc, m.date, m.loadavg, m.openblas_threads);
  if (md)
    fprintf(md,
            "# The graded grid\n\nFrom `make bench` (apps/bench-graded): %s, "
            "%ld cores, %s, load %s. Wall times are single cold calls on "
            "a shared machine; read the ratios.\n\n",
            m.cpu, m.nproc, m.date, m.loadavg);
  if (cavitation_only)
    goto cavitation;
  section("Thick substrate, default settings",
          "`ehl_compute` with the defaults (graded grid, tol 1e-6 on c, A "
          "and B), cold. target: exit 0, wall <= 0.5 s, <= 4000 nodes. "
          "worst_bar: the largest relative error bar of c, A, B. The "
          "clustered grid (the default before) beside it at 1e-4, where it "
          "finishes in seconds.");
  defaults_table(EHL_THICK, thick, quick ? 3 : 6, 0.5);
  section("Thin coating, default settings",
          "The same for the Winkler coating (banded exact Newton, no "
          "kernel matrix). target: exit 0, wall <= 0.1 s.");
  defaults_table(EHL_THIN, thin, quick ? 4 : 9, 0.1);
  if (!quick) {
    section("Error at a fixed node count",
            "One solve (no extrapolation) on 801 graded nodes, and on the "
            "clustered grid of n = 16384 intervals, against `ehl_compute` "
            "on the graded grid of n = 3200 (its Richardson value).");
    fixed_n_table();
  }
  if (!quick) {
    section("Error bars against finer grids",
            "`ehl_compute` at fixed n = 1600 and 3200 (levels n/8 .. n) "
            "against a fixed n of 8192 (thick) or 25600 (thin), nested in "
            "neither: diff the relative difference, bar the relative error "
            "bar (discretization, domain and solver), disc/diff its "
            "discretization part over the difference (below 1 it would "
            "under-cover but for the other parts), ref_bar the "
            "reference's. The Richardson values of the graded grid, read "
            "as steady convergence at ratios up to 32 and as a "
            "cancellation where successive differences change sign "
            "(lib/estimate.c), are what this table checks.");
    coverage_table();
  }
  section("Preconditioner: LU against HODLR",
          "`ehl_compute` on the graded grid at a fixed n (levels n/8 .. n "
          "and the truncation pair), cold, with the whole Jacobian's LU "
          "(`precond_hodlr = 0`, LAPACK dgetrf) and with its HODLR "
          "factorization (the default from 1000 nodes): wall time, the "
          "finest level's Newton and Krylov iterations, and A with its "
          "bar (the two must agree within it).");
  precond_table();
  section("Deflection: dense product against the FFT",
          "The graded nodes of Lambda = 1e-8 on [-8, 8]: kmat_s builds the "
          "exact hat coefficients once per grid, gemv_s is one product "
          "(OpenBLAS dgemv, minimum of repeats); uniform_n is the FFT grid "
          "whose spacing equals the finest graded spacing, fft_s one "
          "zero-padded convolution there (FFTW_ESTIMATE, timed at the "
          "next power of two up to 2^22 points, scaled by n log n to "
          "uniform_n).");
  deflection_table();
  section("The elastic layer against the half-space",
          "`ehl_compute` on a fixed graded n (levels n/8 .. n and the "
          "truncation pair), cold, minimum of 3: the half-space, then the "
          "layer (nu = 0.3, bonded) at D = 0.01, 1 and 100 on the same n; "
          "ratio: the layer's wall time over the half-space's (target 2). "
          "The layer's kernel tables, made once per process, are paid "
          "before the timed calls.");
  layer_table();
cavitation:
  section("Cavitation: the Reynolds outlet against Sommerfeld",
          "`ehl_compute` on a fixed graded n (levels n/8 .. n and the "
          "truncation pair), cold, the minimum of 5 to 40 calls each (at "
          "least 2 s of calls), with `cavitation` EHL_CAVITATION_NONE and "
          "EHL_CAVITATION_REYNOLDS at the same Lambda and grid, the two "
          "alternating; ratio: the cavitating wall time over the "
          "Sommerfeld one (target 1.5); cpu_s, cpu_ratio: the same for "
          "the CPU time of the process, which the machine's load moves "
          "less (but OpenBLAS's threads spin in it).");
  cavitation_table();
  if (md) {
    fputs(DESIGN_NOTES, md);
    fclose(md);
  }
  return 0;
}
