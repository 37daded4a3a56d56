#include "robot/sundials_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace gremlins::robot::detail {

namespace {

using Real = realtype;

std::size_t len(N_Vector v) {
  return static_cast<std::size_t>(NV_LENGTH_S(v));
}
Real* data(N_Vector v) {
  return NV_DATA_S(v);
}

// z[i] = f(x[i]) or f(x[i], y[i]) for every element; element-wise, so the order of the
// elements (and any vectorisation of the loop) does not change a result.
template <class F>
void map1(N_Vector x, N_Vector z, F f) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const std::size_t n = len(x);
  for (std::size_t i = 0; i < n; ++i) zd[i] = f(xd[i]);
}
template <class F>
void map2(N_Vector x, N_Vector y, N_Vector z, F f) {
  const Real* xd = data(x);
  const Real* yd = data(y);
  Real* zd = data(z);
  const std::size_t n = len(x);
  for (std::size_t i = 0; i < n; ++i) zd[i] = f(xd[i], yd[i]);
}

// y += a x, with a = 1 and a = -1 as an addition and a subtraction.
void axpy(Real a, N_Vector x, N_Vector y) {
  if (a == 1.0) return map2(x, y, y, [](Real xi, Real yi) { return yi + xi; });
  if (a == -1.0) return map2(x, y, y, [](Real xi, Real yi) { return yi - xi; });
  map2(x, y, y, [a](Real xi, Real yi) { return yi + a * xi; });
}

// z = a x + b y, split into the cases the serial vector distinguishes, each computed with
// the same operations.
void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  if (b == 1.0 && z == y) return axpy(a, x, y);
  if (a == 1.0 && z == x) return axpy(b, y, x);
  if (a == 1.0 && b == 1.0) return map2(x, y, z, [](Real xi, Real yi) { return xi + yi; });
  if (a == 1.0 && b == -1.0) return map2(x, y, z, [](Real xi, Real yi) { return xi - yi; });
  if (a == -1.0 && b == 1.0) return map2(y, x, z, [](Real yi, Real xi) { return yi - xi; });
  // One coefficient 1: c v1 + v2, v1 the vector of the other coefficient.
  if (a == 1.0) return map2(y, x, z, [b](Real yi, Real xi) { return (b * yi) + xi; });
  if (b == 1.0) return map2(x, y, z, [a](Real xi, Real yi) { return (a * xi) + yi; });
  // One coefficient -1: c v1 - v2.
  if (a == -1.0) return map2(y, x, z, [b](Real yi, Real xi) { return (b * yi) - xi; });
  if (b == -1.0) return map2(x, y, z, [a](Real xi, Real yi) { return (a * xi) - yi; });
  if (a == b) return map2(x, y, z, [a](Real xi, Real yi) { return a * (xi + yi); });
  if (a == -b) return map2(x, y, z, [a](Real xi, Real yi) { return a * (xi - yi); });
  map2(x, y, z, [a, b](Real xi, Real yi) { return (a * xi) + (b * yi); });
}

void constant(Real c, N_Vector z) {
  Real* zd = data(z);
  const std::size_t n = len(z);
  for (std::size_t i = 0; i < n; ++i) zd[i] = c;
}

void scale(Real c, N_Vector x, N_Vector z) {
  if (z == x) return map1(x, x, [c](Real xi) { return xi * c; });
  if (c == 1.0) return map1(x, z, [](Real xi) { return xi; });
  if (c == -1.0) return map1(x, z, [](Real xi) { return -xi; });
  map1(x, z, [c](Real xi) { return c * xi; });
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  map2(x, y, z, [](Real xi, Real yi) { return xi * yi; });
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  map2(x, y, z, [](Real xi, Real yi) { return xi / yi; });
}
void abs(N_Vector x, N_Vector z) {
  map1(x, z, [](Real xi) { return std::fabs(xi); });
}
void inv(N_Vector x, N_Vector z) {
  map1(x, z, [](Real xi) { return 1.0 / xi; });
}
void add_const(N_Vector x, Real b, N_Vector z) {
  map1(x, z, [b](Real xi) { return xi + b; });
}

// Reductions, in index order.
Real wsqrsum(N_Vector x, N_Vector w) {
  const Real* xd = data(x);
  const Real* wd = data(w);
  const std::size_t n = len(x);
  Real sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}
Real wrms_norm(N_Vector x, N_Vector w) {
  const Real s = wsqrsum(x, w) / static_cast<Real>(NV_LENGTH_S(x));
  return s <= 0.0 ? 0.0 : std::sqrt(s);
}
Real min(N_Vector x) {
  const Real* xd = data(x);
  const std::size_t n = len(x);
  Real m = xd[0];
  for (std::size_t i = 1; i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}
Real max_norm(N_Vector x) {
  const Real* xd = data(x);
  const std::size_t n = len(x);
  Real m = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}
Real dot(N_Vector x, N_Vector y) {
  const Real* xd = data(x);
  const Real* yd = data(y);
  const std::size_t n = len(x);
  Real sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}
Real l1_norm(N_Vector x) {
  const Real* xd = data(x);
  const std::size_t n = len(x);
  Real sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += std::fabs(xd[i]);
  return sum;
}

// The sparse matrix's operations.
using Index = sunindextype;

int sparse_zero(SUNMatrix a) {
  const auto nnz = static_cast<std::size_t>(SM_NNZ_S(a));
  const auto np = static_cast<std::size_t>(SM_NP_S(a));
  std::fill_n(SM_DATA_S(a), nnz, 0.0);
  std::fill_n(SM_INDEXVALS_S(a), nnz, Index{0});
  std::fill_n(SM_INDEXPTRS_S(a), np + 1, Index{0});
  return 0;
}

bool same_shape(SUNMatrix a, SUNMatrix b) {
  return SUNMatGetID(b) == SUNMATRIX_SPARSE && SM_ROWS_S(a) == SM_ROWS_S(b) &&
         SM_COLUMNS_S(a) == SM_COLUMNS_S(b) && SM_SPARSETYPE_S(a) == SM_SPARSETYPE_S(b);
}

// b = a: b's storage beyond a's entries ends up zero, as after the library's copy.
int sparse_copy(SUNMatrix a, SUNMatrix b) {
  const Index a_nz = SM_INDEXPTRS_S(a)[SM_NP_S(a)];
  if (!same_shape(a, b) || SM_NNZ_S(b) < a_nz) return SUNMatCopy_Sparse(a, b);
  const auto nz = static_cast<std::size_t>(a_nz);
  const auto rest = static_cast<std::size_t>(SM_NNZ_S(b)) - nz;
  const auto np = static_cast<std::size_t>(SM_NP_S(a));
  std::copy_n(SM_DATA_S(a), nz, SM_DATA_S(b));
  std::fill_n(SM_DATA_S(b) + nz, rest, 0.0);
  std::copy_n(SM_INDEXVALS_S(a), nz, SM_INDEXVALS_S(b));
  std::fill_n(SM_INDEXVALS_S(b) + nz, rest, Index{0});
  std::copy_n(SM_INDEXPTRS_S(a), np, SM_INDEXPTRS_S(b));
  SM_INDEXPTRS_S(b)[np] = a_nz;
  return 0;
}

// a = c a + I, in place when every column holds its diagonal entry.
int sparse_scale_add_identity(Real c, SUNMatrix a) {
  const Index n = SM_NP_S(a);
  const Index* p = SM_INDEXPTRS_S(a);
  const Index* r = SM_INDEXVALS_S(a);
  if (SM_SPARSETYPE_S(a) != CSC_MAT || SM_ROWS_S(a) != SM_COLUMNS_S(a))
    return SUNMatScaleAddI_Sparse(c, a);
  for (Index j = 0; j < n; ++j) {
    bool diagonal = false;
    for (Index i = p[j]; i < p[j + 1]; ++i) diagonal = diagonal || r[i] == j;
    if (!diagonal) return SUNMatScaleAddI_Sparse(c, a);
  }
  Real* x = SM_DATA_S(a);
  for (Index j = 0; j < n; ++j)
    for (Index i = p[j]; i < p[j + 1]; ++i) x[i] = r[i] == j ? 1.0 + c * x[i] : c * x[i];
  return 0;
}

SUNMatrix sparse_clone(SUNMatrix a) {
  SUNMatrix b = SUNMatClone_Sparse(a);
  if (b) install_own_sparse_ops(b);
  return b;
}

}  // namespace

void install_own_sparse_ops(SUNMatrix a) {
  auto* ops = a->ops;
  ops->zero = sparse_zero;
  ops->copy = sparse_copy;
  ops->scaleaddi = sparse_scale_add_identity;
  ops->clone = sparse_clone;
}

void install_own_vector_ops(N_Vector v) {
  auto* ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvscale = scale;
  ops->nvprod = prod;
  ops->nvdiv = div;
  ops->nvabs = abs;
  ops->nvinv = inv;
  ops->nvaddconst = add_const;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwsqrsumlocal = wsqrsum;
  ops->nvmin = min;
  ops->nvminlocal = min;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvdotprod = dot;
  ops->nvdotprodlocal = dot;
  ops->nvl1norm = l1_norm;
  ops->nvl1normlocal = l1_norm;
}

}  // namespace gremlins::robot::detail
