// One BLAS thread by default: parallelism comes from the scheduler (the critics of the ensemble
// are independent jobs), not from inside a matrix product.
#pragma once

namespace ohprl::nn {

/// Sets OpenBLAS's thread count (1 unless the user chose otherwise with OPENBLAS_NUM_THREADS).
void configure_blas_threads();

}  // namespace ohprl::nn
