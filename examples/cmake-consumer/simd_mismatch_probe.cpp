// Compiled only by scripts/test-install.sh, with another instruction set than the installed
// kernels: kernels/simd_abi_check.hpp must stop it with an #error.
#include "kernels/grasp_quality.hpp"

int simd_mismatch_probe() { return gwsweep::kWrenchDim; }
