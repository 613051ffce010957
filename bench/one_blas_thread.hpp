// The program runs BLAS on one thread unless OPENBLAS_NUM_THREADS is set
// (cli/main.cpp); a benchmark that times it must do the same, or the idle
// BLAS and OpenMP threads of a factorization spin on the second core and
// the CPU time of what follows doubles.
#pragma once

#include <cstdlib>

extern "C" void openblas_set_num_threads(int) __attribute__((weak));

inline void run_blas_as_the_program_does() {
  if (openblas_set_num_threads && !std::getenv("OPENBLAS_NUM_THREADS")) openblas_set_num_threads(1);
}
