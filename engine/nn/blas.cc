#include "engine/nn/blas.h"

#include <cstdlib>

extern "C" void openblas_set_num_threads(int);

namespace ohprl::nn {

void configure_blas_threads() {
  const char* chosen = std::getenv("OPENBLAS_NUM_THREADS");
  if (chosen == nullptr || *chosen == '\0') openblas_set_num_threads(1);
}

}  // namespace ohprl::nn
