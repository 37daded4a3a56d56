#pragma once
// The project's own compiled arithmetic for CVODE's serial state vector
// (SolverOptions::own_ops). CVODE spends most of a small system's time (17 states
// for three climbing robots) in vector operations, and the SUNDIALS library this project
// links is built without optimisation. These replace the serial vector's element-wise
// operations (linear sums, scalings, constants, absolute values, inverses) and its
// reductions (weighted RMS norm, minimum, maximum norm, dot product, L1 norm) with loops
// that perform the same floating-point operations on every element, in the same order and
// with the same special cases (a linear sum with a coefficient of 1, -1 or equal
// coefficients is computed as the library computes it), so the results are identical bit
// for bit (tested on the climbing trials and the golden corpus). Reductions are summed in
// index order, as the library does. Clones of a vector (CVODE's work vectors) inherit the
// operations.
//
// The same for the sparse (CSC) Jacobian matrix of the KLU solver: zeroing, copying (the
// saved Jacobian into the Newton matrix) and M = c M + I, which the library computes as
// c m + 1 on the diagonal and c m elsewhere when every column has its diagonal (the
// OdeSystem pattern's rule); any other case falls back to the library's functions.
// Clones of the matrix (CVODE's saved Jacobian) inherit the operations.

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

namespace gremlins::robot::detail {

// Installs the operations on a serial vector made by N_VNew_Serial.
void install_own_vector_ops(N_Vector v);
// Installs the operations on a compressed-sparse-column matrix made by SUNSparseMatrix.
void install_own_sparse_ops(SUNMatrix a);

}  // namespace gremlins::robot::detail
