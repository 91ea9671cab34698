# configure.ac -- ehl-spectral: libehl and the ehl-spectral command.
#
# Regenerate the build system with ./bootstrap (autoreconf -fi).

AC_PREREQ([2.69])
AC_INIT([ehl-spectral],[0.1.0])
AC_CONFIG_SRCDIR([include/ehl.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror])
AC_CONFIG_HEADERS([config.h])

# --------------------------------------------------------------------------
# Library interface version, passed to libtool as -version-info CUR:REV:AGE.
#
# Update rule (GSL's how-to, from the libtool manual), applied just before
# each public release:
#   1. If the library source code has changed at all since the last
#      release, increment REVISION.
#   2. If any interfaces have been added, removed or changed, increment
#      CURRENT and set REVISION to 0.
#   3. If any interfaces have been added since the last release, increment
#      AGE.
#   4. If any interfaces have been removed or changed since the last
#      release, set AGE to 0.
# The package version and the library version are unrelated; never copy
# one into the other.
#
#   release   CURRENT:REVISION:AGE
#   0.1.0     0:0:0
# --------------------------------------------------------------------------
m4_define([ehl_lt_current], [0])
m4_define([ehl_lt_revision], [0])
m4_define([ehl_lt_age], [0])
AC_SUBST([EHL_LT_VERSION], [ehl_lt_current:ehl_lt_revision:ehl_lt_age])

# Version components for include/ehl_version.h.
EHL_VERSION_MAJOR=`echo "$PACKAGE_VERSION" | sed 's/^\([[0-9]]*\).*/\1/'`
EHL_VERSION_MINOR=`echo "$PACKAGE_VERSION" | sed 's/^[[0-9]]*\.\([[0-9]]*\).*/\1/'`
EHL_VERSION_PATCH=`echo "$PACKAGE_VERSION" | sed 's/^[[0-9]]*\.[[0-9]]*\.\([[0-9]]*\).*/\1/'`
AC_SUBST([EHL_VERSION_MAJOR])
AC_SUBST([EHL_VERSION_MINOR])
AC_SUBST([EHL_VERSION_PATCH])

# --------------------------------------------------------------------------
# Tools.
# --------------------------------------------------------------------------
AC_PROG_CC
AM_PROG_AR
LT_INIT
LT_LIB_M
AC_PROG_AWK
PKG_PROG_PKG_CONFIG
PKG_INSTALLDIR

AC_CHECK_PROG([GNUPLOT], [gnuplot], [gnuplot])
AM_CONDITIONAL([HAVE_GNUPLOT], [test -n "$GNUPLOT"])

AC_CHECK_PROG([VALGRIND], [valgrind], [valgrind])
AM_CONDITIONAL([HAVE_VALGRIND], [test -n "$VALGRIND"])

# --------------------------------------------------------------------------
# FFTW, GSL, LAPACKE (all ship .pc files on Debian).
# --------------------------------------------------------------------------
PKG_CHECK_MODULES([FFTW3], [fftw3])
PKG_CHECK_MODULES([GSL], [gsl])
PKG_CHECK_MODULES([LAPACKE], [lapacke])

# Debian's lapacke.pc names LAPACK only in Requires.private, and the linker
# does not resolve symbols through liblapacke's own dependencies, so code
# that calls dgbtrf_/dgetrf_ (or links statically) needs LAPACK and BLAS
# named explicitly.  Prefer OpenBLAS, which provides both; fall back to the
# reference/alternatives pair lapack + blas.  BLAS_PC_REQUIRES or
# BLAS_PC_LIBS (exactly one is set) carry the choice into ehl.pc.
BLAS_PC_REQUIRES=
BLAS_PC_LIBS=
PKG_CHECK_MODULES([BLAS], [openblas], [BLAS_PC_REQUIRES=openblas],
  [PKG_CHECK_MODULES([BLAS], [lapack blas], [BLAS_PC_REQUIRES="lapack blas"],
    [AC_MSG_NOTICE([neither openblas.pc nor lapack.pc/blas.pc: trying -llapack -lblas])
     BLAS_CFLAGS=
     BLAS_LIBS="-llapack -lblas"
     BLAS_PC_LIBS=$BLAS_LIBS])])
AC_SUBST([BLAS_PC_REQUIRES])
AC_SUBST([BLAS_PC_LIBS])
# GSL's own CBLAS is its reference implementation (gsl.pc names it); with
# a tuned BLAS at hand, the CBLAS calls of the library and of GSL go to it
# instead.  Left in, -lgslcblas comes first in the programs' lookup scope,
# and the dense products of the graded grid ran 3x slower.
AS_IF([test -n "$BLAS_PC_REQUIRES"],
  [GSL_LIBS=`echo " $GSL_LIBS " | sed 's/ -lgslcblas / /'`])

ehl_save_CPPFLAGS=$CPPFLAGS
ehl_save_LIBS=$LIBS
CPPFLAGS="$LAPACKE_CFLAGS $CPPFLAGS"
LIBS="$LAPACKE_LIBS $BLAS_LIBS $LIBM $LIBS"
AC_CHECK_HEADERS([lapacke.h], [], [AC_MSG_ERROR([lapacke.h not found (Debian: apt-get install liblapacke-dev)])])
AC_CACHE_CHECK([whether LAPACKE_dgbtrf and LAPACKE_dgetrf link], [ehl_cv_lapacke_link],
  [AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <lapacke.h>]],
     [[double ab[4] = {0, 0, 1, 2}, a[1] = {2};
       lapack_int ipiv[2];
       lapack_int info = LAPACKE_dgbtrf(LAPACK_COL_MAJOR, 2, 2, 0, 0, ab, 1, ipiv);
       info += LAPACKE_dgetrf(LAPACK_COL_MAJOR, 1, 1, a, 1, ipiv);
       return (int) info;]])],
     [ehl_cv_lapacke_link=yes], [ehl_cv_lapacke_link=no])])
AS_IF([test "x$ehl_cv_lapacke_link" != xyes],
  [AC_MSG_ERROR([cannot link LAPACKE_dgbtrf with $LAPACKE_LIBS $BLAS_LIBS; set LAPACKE_LIBS/BLAS_LIBS])])
AC_CACHE_CHECK([whether the Fortran LAPACK routines dgbtrf_ and dgetrf_ link], [ehl_cv_lapack_f77_link],
  [AC_LINK_IFELSE([AC_LANG_PROGRAM([[char dgbtrf_ (void); char dgetrf_ (void);]],
     [[return dgbtrf_ () + dgetrf_ ();]])],
     [ehl_cv_lapack_f77_link=yes], [ehl_cv_lapack_f77_link=no])])
AS_IF([test "x$ehl_cv_lapack_f77_link" != xyes],
  [AC_MSG_ERROR([cannot link dgbtrf_/dgetrf_ with $LAPACKE_LIBS $BLAS_LIBS; set BLAS_LIBS])])
# OpenBLAS's own threads: the command line sets one (apps/ehl-spectral.c)
AC_CHECK_FUNCS([openblas_set_num_threads])
CPPFLAGS=$ehl_save_CPPFLAGS
LIBS=$ehl_save_LIBS

# --------------------------------------------------------------------------
# SUNDIALS KINSOL (no .pc file on Debian).  SUNDIALS_CFLAGS and
# SUNDIALS_LDFLAGS point at a non-system install; SUNDIALS_LIBS is computed.
# --------------------------------------------------------------------------
AC_ARG_VAR([SUNDIALS_CFLAGS], [C preprocessor flags for SUNDIALS, e.g. -I/opt/sundials/include])
AC_ARG_VAR([SUNDIALS_LDFLAGS], [linker flags for SUNDIALS, e.g. -L/opt/sundials/lib])
ehl_save_CPPFLAGS=$CPPFLAGS
ehl_save_LDFLAGS=$LDFLAGS
ehl_save_LIBS=$LIBS
CPPFLAGS="$SUNDIALS_CFLAGS $CPPFLAGS"
LDFLAGS="$SUNDIALS_LDFLAGS $LDFLAGS"
LIBS=
AC_CHECK_HEADERS([kinsol/kinsol.h], [],
  [AC_MSG_ERROR([kinsol/kinsol.h not found (Debian: apt-get install libsundials-dev)])])
AC_CHECK_HEADERS([nvector/nvector_serial.h sunlinsol/sunlinsol_spgmr.h sunlinsol/sunlinsol_spfgmr.h], [],
  [AC_MSG_ERROR([a SUNDIALS header is missing (Debian: apt-get install libsundials-dev)])])

AC_COMPUTE_INT([ehl_sundials_major], [SUNDIALS_VERSION_MAJOR],
  [[#include <sundials/sundials_config.h>]],
  [AC_MSG_ERROR([cannot read SUNDIALS_VERSION_MAJOR from sundials/sundials_config.h])])
AC_MSG_CHECKING([SUNDIALS major version])
AC_MSG_RESULT([$ehl_sundials_major])
AS_IF([test "$ehl_sundials_major" -lt 6],
  [AC_MSG_ERROR([SUNDIALS >= 6 is required, found $ehl_sundials_major])])
AC_DEFINE_UNQUOTED([EHL_SUNDIALS_VERSION_MAJOR], [$ehl_sundials_major],
  [SUNDIALS major version found by configure (6 on Debian bookworm, 7 upstream)])
AC_CACHE_CHECK([whether SUNDIALS was built in double precision], [ehl_cv_sundials_double],
  [AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <sundials/sundials_config.h>
#ifndef SUNDIALS_DOUBLE_PRECISION
# error "sunrealtype is not double"
#endif]], [])],
     [ehl_cv_sundials_double=yes], [ehl_cv_sundials_double=no])])
AS_IF([test "x$ehl_cv_sundials_double" != xyes],
  [AC_MSG_ERROR([SUNDIALS must be built with double precision (sunrealtype = double)])])

# SUNDIALS 7 keeps SUNContext and the other shared pieces in
# libsundials_core, which every other SUNDIALS library needs: look for it
# first.  SUNDIALS 6 has no libsundials_core (it copies those pieces into
# every library), so "no" is fine there; with 7 the solver calls
# SUNContext_Create itself, so the library must be named.
AC_SEARCH_LIBS([SUNContext_Create], [sundials_core], [],
  [AS_IF([test "$ehl_sundials_major" -ge 7],
     [AC_MSG_ERROR([SUNDIALS $ehl_sundials_major needs libsundials_core, not found])])],
  [$LIBM])
# Each AC_SEARCH_LIBS prepends its library to LIBS.  SUNDIALS 6 also copies
# the serial vector and the SPGMR/SPFGMR solvers into libsundials_kinsol, so
# search the small libraries first: each is then named explicitly.
AC_SEARCH_LIBS([N_VNew_Serial], [sundials_nvecserial], [],
  [AC_MSG_ERROR([libsundials_nvecserial not found])], [$LIBM])
AC_SEARCH_LIBS([SUNLinSol_SPGMR], [sundials_sunlinsolspgmr], [],
  [AC_MSG_ERROR([libsundials_sunlinsolspgmr not found])], [$LIBM])
AC_SEARCH_LIBS([SUNLinSol_SPFGMR], [sundials_sunlinsolspfgmr], [],
  [AC_MSG_ERROR([libsundials_sunlinsolspfgmr not found])], [$LIBM])
AC_SEARCH_LIBS([KINCreate], [sundials_kinsol], [],
  [AC_MSG_ERROR([libsundials_kinsol not found])], [$LIBM])
SUNDIALS_LIBS=`echo $SUNDIALS_LDFLAGS $LIBS`
AC_SUBST([SUNDIALS_LIBS])
CPPFLAGS=$ehl_save_CPPFLAGS
LDFLAGS=$ehl_save_LDFLAGS
LIBS=$ehl_save_LIBS

# --------------------------------------------------------------------------
# POSIX threads (the FFTW planner lock).  glibc >= 2.34 has them in libc,
# but -pthread is still the portable spelling.
# --------------------------------------------------------------------------
PTHREAD_CFLAGS=
PTHREAD_LIBS=
AC_CACHE_CHECK([whether $CC accepts -pthread], [ehl_cv_cc_pthread],
  [ehl_save_CFLAGS=$CFLAGS
   CFLAGS="$CFLAGS -pthread"
   AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <pthread.h>
static void *run (void *arg) { return arg; }]],
     [[pthread_t t; pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
       pthread_mutex_lock (&m); pthread_mutex_unlock (&m);
       if (pthread_create (&t, 0, run, 0) == 0) pthread_join (t, 0);]])],
     [ehl_cv_cc_pthread=yes], [ehl_cv_cc_pthread=no])
   CFLAGS=$ehl_save_CFLAGS])
AS_IF([test "x$ehl_cv_cc_pthread" = xyes],
  [PTHREAD_CFLAGS=-pthread
   PTHREAD_LIBS=-pthread],
  [ehl_save_LIBS=$LIBS
   LIBS=
   AC_SEARCH_LIBS([pthread_create], [pthread], [],
     [AC_MSG_ERROR([POSIX threads (pthread_create) not found])])
   PTHREAD_LIBS=$LIBS
   LIBS=$ehl_save_LIBS])
AC_SUBST([PTHREAD_CFLAGS])
AC_SUBST([PTHREAD_LIBS])

# OpenMP's simd pragmas alone (no runtime, no threads): the kernel matrix's
# series loop (lib/graded.c) is vectorized by them.
SIMD_CFLAGS=
AC_CACHE_CHECK([whether $CC accepts -fopenmp-simd], [ehl_cv_cc_openmp_simd],
  [ehl_save_CFLAGS=$CFLAGS
   CFLAGS="$CFLAGS -fopenmp-simd -Werror"
   AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[]],
     [[double a[8] = {0}; int i;
#pragma omp simd
       for (i = 0; i < 8; i++) a[i] += 1.0;
       return (int) a[3] - 1;]])],
     [ehl_cv_cc_openmp_simd=yes], [ehl_cv_cc_openmp_simd=no])
   CFLAGS=$ehl_save_CFLAGS])
AS_IF([test "x$ehl_cv_cc_openmp_simd" = xyes], [SIMD_CFLAGS=-fopenmp-simd])
AC_SUBST([SIMD_CFLAGS])

# --------------------------------------------------------------------------
# Options.
# --------------------------------------------------------------------------
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers],
    [build with -fsanitize=address,undefined -fno-omit-frame-pointer @<:@default=no@:>@])],
  [], [enable_sanitizers=no])
ehl_sanitize_flags="-fsanitize=address,undefined -fno-omit-frame-pointer"
AS_CASE([$enable_sanitizers],
  [yes],
    [ehl_save_CFLAGS=$CFLAGS
     ehl_save_LDFLAGS=$LDFLAGS
     CFLAGS="$CFLAGS $ehl_sanitize_flags"
     LDFLAGS="$LDFLAGS $ehl_sanitize_flags"
     AC_MSG_CHECKING([whether $CC links with $ehl_sanitize_flags])
     AC_LINK_IFELSE([AC_LANG_PROGRAM([], [])],
       [AC_MSG_RESULT([yes])],
       [AC_MSG_RESULT([no])
        AC_MSG_ERROR([--enable-sanitizers: $CC cannot link with $ehl_sanitize_flags])])],
  [no], [],
  [AC_MSG_ERROR([bad value '$enable_sanitizers' for --enable-sanitizers])])

# Make the linker reject undefined symbols in libehl.so, so that a missing
# entry in the library's LIBADD is a build error and not a surprise for the
# program that links it.  Not with the sanitizers: their run-time symbols are
# resolved only in the final executable.
EHL_LIB_LDFLAGS=
AS_IF([test "x$enable_sanitizers" != xyes],
  [AC_CACHE_CHECK([whether the linker accepts -Wl,-z,defs], [ehl_cv_ld_zdefs],
    [ehl_save_LDFLAGS=$LDFLAGS
     LDFLAGS="$LDFLAGS -Wl,-z,defs"
     AC_LINK_IFELSE([AC_LANG_PROGRAM([], [])],
       [ehl_cv_ld_zdefs=yes], [ehl_cv_ld_zdefs=no])
     LDFLAGS=$ehl_save_LDFLAGS])
   AS_IF([test "x$ehl_cv_ld_zdefs" = xyes], [EHL_LIB_LDFLAGS="-Wl,-z,defs"])])
AC_SUBST([EHL_LIB_LDFLAGS])

# --------------------------------------------------------------------------
# Output.
# --------------------------------------------------------------------------
AC_CONFIG_FILES([
  Makefile
  ehl-uninstalled.pc
  include/ehl_version.h
])
AC_OUTPUT

AC_MSG_NOTICE([
  ehl-spectral $PACKAGE_VERSION (libehl -version-info $EHL_LT_VERSION)
    CC           $CC
    CFLAGS       $CFLAGS
    LDFLAGS      $LDFLAGS
    FFTW3_LIBS   $FFTW3_LIBS
    GSL_LIBS     $GSL_LIBS
    LAPACKE_LIBS $LAPACKE_LIBS
    BLAS_LIBS    $BLAS_LIBS
    SUNDIALS     $ehl_sundials_major: $SUNDIALS_LIBS
    PTHREAD_LIBS $PTHREAD_LIBS
    sanitizers   $enable_sanitizers
    gnuplot      ${GNUPLOT:-no}
    valgrind     ${VALGRIND:-no}
])
