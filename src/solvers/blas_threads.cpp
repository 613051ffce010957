#include "guideway/solvers/blas_threads.hpp"

#include <cstdlib>

// Weak, so another BLAS links too.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace guideway {

void run_blas_on_one_thread_unless_asked() {
  if (openblas_set_num_threads && !std::getenv("OPENBLAS_NUM_THREADS")) openblas_set_num_threads(1);
}

}  // namespace guideway
