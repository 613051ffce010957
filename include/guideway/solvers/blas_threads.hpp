// How many threads BLAS runs on. OpenBLAS's own threads (CHOLMOD's
// supernodal kernels) fight each other when two sweep workers call it at
// once - a sweep with --jobs 2 spent most of its time spinning in OpenBLAS
// locks - and give little on the guideway's supernodes even for one run;
// on one thread CHOLMOD's factors are also the same to the last bit in the
// program, the Python module and the benchmarks, and the idle threads of a
// factorization do not spin beside what is timed after it.
#pragma once

namespace guideway {

// One BLAS thread, unless the user sets OPENBLAS_NUM_THREADS. Does nothing
// when the BLAS linked is not OpenBLAS.
void run_blas_on_one_thread_unless_asked();

}  // namespace guideway
