#pragma once
// The eigenvalues of a dense Jacobian in the order stability tests read them.

#include "cont/core/types.hpp"

namespace cont {

/// Eigenvalues of A sorted by decreasing real part, then decreasing imaginary part (so a
/// complex pair lists +i before -i and the order is deterministic); empty if the QR iteration
/// fails.
CVec eigenvalues_by_real_part(const Mat& A);

}  // namespace cont
