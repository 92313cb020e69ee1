#include "engine/serial_vector_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tcsim::engine {

namespace {

inline double* data(N_Vector v) {
  return NV_DATA_S(v);
}
inline sunindextype length(N_Vector v) {
  return NV_LENGTH_S(v);
}

// z = a x + b y, with SUNDIALS' special cases (they round differently from the general formula:
// c (x + y) is not c x + c y), so that every result is the library's to the bit.
void linear_sum(double a, N_Vector xv, double b, N_Vector yv, N_Vector zv) {
  const sunindextype n = length(xv);
  const double *x = data(xv), *y = data(yv);
  double* z = data(zv);
  auto axpy = [n](double c, const double* u, double* w) {  // w += c u
    if (c == 1.0) {
      for (sunindextype i = 0; i < n; ++i) w[i] += u[i];
    } else if (c == -1.0) {
      for (sunindextype i = 0; i < n; ++i) w[i] -= u[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) w[i] += c * u[i];
    }
  };
  if (b == 1.0 && zv == yv) return axpy(a, x, z);
  if (a == 1.0 && zv == xv) return axpy(b, y, z);
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) z[i] = x[i] + y[i];
    return;
  }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const bool first = a == 1.0;
    const double *plus = first ? x : y, *minus = first ? y : x;
    for (sunindextype i = 0; i < n; ++i) z[i] = plus[i] - minus[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // z = c u + w
    const bool first = a == 1.0;
    const double c = first ? b : a;
    const double *u = first ? y : x, *w = first ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = c * u[i] + w[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // z = c u - w
    const bool first = a == -1.0;
    const double c = first ? b : a;
    const double *u = first ? y : x, *w = first ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = c * u[i] - w[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) z[i] = a * x[i] + b * y[i];
}

void scale(double c, N_Vector xv, N_Vector zv) {
  const sunindextype n = length(xv);
  const double* x = data(xv);
  double* z = data(zv);
  if (zv == xv) {
    for (sunindextype i = 0; i < n; ++i) z[i] *= c;
  } else if (c == 1.0) {
    std::copy(x, x + n, z);
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i) z[i] = -x[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) z[i] = c * x[i];
  }
}

void constant(double c, N_Vector zv) {
  std::fill(data(zv), data(zv) + length(zv), c);
}

void prod(N_Vector xv, N_Vector yv, N_Vector zv) {
  const double *x = data(xv), *y = data(yv);
  double* z = data(zv);
  for (sunindextype i = 0, n = length(xv); i < n; ++i) z[i] = x[i] * y[i];
}

void div(N_Vector xv, N_Vector yv, N_Vector zv) {
  const double *x = data(xv), *y = data(yv);
  double* z = data(zv);
  for (sunindextype i = 0, n = length(xv); i < n; ++i) z[i] = x[i] / y[i];
}

void abs(N_Vector xv, N_Vector zv) {
  const double* x = data(xv);
  double* z = data(zv);
  for (sunindextype i = 0, n = length(xv); i < n; ++i) z[i] = std::fabs(x[i]);
}

void inv(N_Vector xv, N_Vector zv) {
  const double* x = data(xv);
  double* z = data(zv);
  for (sunindextype i = 0, n = length(xv); i < n; ++i) z[i] = 1.0 / x[i];
}

void add_const(N_Vector xv, double b, N_Vector zv) {
  const double* x = data(xv);
  double* z = data(zv);
  for (sunindextype i = 0, n = length(xv); i < n; ++i) z[i] = x[i] + b;
}

double max_norm(N_Vector xv) {
  const double* x = data(xv);
  double m = 0.0;
  for (sunindextype i = 0, n = length(xv); i < n; ++i)
    m = std::fabs(x[i]) > m ? std::fabs(x[i]) : m;
  return m;
}

double min(N_Vector xv) {
  const double* x = data(xv);
  double m = x[0];
  for (sunindextype i = 1, n = length(xv); i < n; ++i) m = x[i] < m ? x[i] : m;
  return m;
}

double wsqr_sum(N_Vector xv, N_Vector wv) {
  const double *x = data(xv), *w = data(wv);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(xv); i < n; ++i) {
    const double p = x[i] * w[i];
    sum += p * p;
  }
  return sum;
}

double wsqr_sum_mask(N_Vector xv, N_Vector wv, N_Vector idv) {
  const double *x = data(xv), *w = data(wv), *id = data(idv);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(xv); i < n; ++i)
    if (id[i] > 0.0) {
      const double p = x[i] * w[i];
      sum += p * p;
    }
  return sum;
}

double wrms_norm(N_Vector xv, N_Vector wv) {
  return std::sqrt(wsqr_sum(xv, wv) / static_cast<double>(length(xv)));
}

double wrms_norm_mask(N_Vector xv, N_Vector wv, N_Vector idv) {
  return std::sqrt(wsqr_sum_mask(xv, wv, idv) / static_cast<double>(length(xv)));
}

void compare(double c, N_Vector xv, N_Vector zv) {
  const double* x = data(xv);
  double* z = data(zv);
  for (sunindextype i = 0, n = length(xv); i < n; ++i) z[i] = std::fabs(x[i]) >= c ? 1.0 : 0.0;
}

// z = sum_i c_i X_i, accumulated as SUNDIALS' unfused fallback does it: scale, then one
// z += c_i X_i per term (X[0] may be z).
// The fused form below does the same operations on each element in the same order (c0 x0, then
// + c_k x_k; the fallback's c = 1 and c = -1 cases are exact products), reading each X once and
// writing z once instead of once per term: IDA's predictor and interpolation call it with up to
// six vectors (7 % of the NPCC fault run's instructions unfused). X[k] = z for k > 0 would read
// the partial sum in the fallback: that case keeps the term-by-term form.
template <int N>
void linear_combination_fused(const double* c, N_Vector* X, N_Vector zv) {
  const sunindextype n = length(zv);
  const double* x[N];
  for (int k = 0; k < N; ++k) x[k] = data(X[k]);
  double* z = data(zv);
  for (sunindextype i = 0; i < n; ++i) {
    double t = c[0] * x[0][i];
    for (int k = 1; k < N; ++k) t += c[k] * x[k][i];
    z[i] = t;
  }
}

int linear_combination(int nvec, double* c, N_Vector* X, N_Vector zv) {
  bool aliased = false;
  for (int k = 1; k < nvec; ++k) aliased = aliased || X[k] == zv;
  if (!aliased) {
    switch (nvec) {
      case 2: return linear_combination_fused<2>(c, X, zv), 0;
      case 3: return linear_combination_fused<3>(c, X, zv), 0;
      case 4: return linear_combination_fused<4>(c, X, zv), 0;
      case 5: return linear_combination_fused<5>(c, X, zv), 0;
      case 6: return linear_combination_fused<6>(c, X, zv), 0;
      default: break;
    }
  }
  scale(c[0], X[0], zv);
  for (int k = 1; k < nvec; ++k) linear_sum(c[k], X[k], 1.0, zv, zv);
  return 0;
}

int scale_add_multi(int nvec, double* a, N_Vector xv, N_Vector* Y, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) linear_sum(a[k], xv, 1.0, Y[k], Z[k]);
  return 0;
}

int linear_sum_vector_array(int nvec, double a, N_Vector* X, double b, N_Vector* Y, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) linear_sum(a, X[k], b, Y[k], Z[k]);
  return 0;
}

int scale_vector_array(int nvec, double* c, N_Vector* X, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) scale(c[k], X[k], Z[k]);
  return 0;
}

int const_vector_array(int nvec, double c, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) constant(c, Z[k]);
  return 0;
}

int wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, double* norms) {
  for (int k = 0; k < nvec; ++k) norms[k] = wrms_norm(X[k], W[k]);
  return 0;
}

// Only the entries up to the last column pointer are part of the matrix (nothing reads the rest
// of the arrays), so only those are cleared.
int zero_sparse(SUNMatrix A) {
  const sunindextype np = SM_NP_S(A);
  const sunindextype stored = std::clamp<sunindextype>(SM_INDEXPTRS_S(A)[np], 0, SM_NNZ_S(A));
  std::memset(SM_DATA_S(A), 0, sizeof(double) * stored);
  std::memset(SM_INDEXVALS_S(A), 0, sizeof(sunindextype) * stored);
  std::memset(SM_INDEXPTRS_S(A), 0, sizeof(sunindextype) * (np + 1));
  return SUNMAT_SUCCESS;
}

}  // namespace

void use_compiled_vector_ops(N_Vector v) {
  auto* ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = prod;
  ops->nvdiv = div;
  ops->nvscale = scale;
  ops->nvabs = abs;
  ops->nvinv = inv;
  ops->nvaddconst = add_const;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvmin = min;
  ops->nvcompare = compare;
  ops->nvwsqrsumlocal = wsqr_sum;
  ops->nvwsqrsummasklocal = wsqr_sum_mask;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = min;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvlinearsumvectorarray = linear_sum_vector_array;
  ops->nvscalevectorarray = scale_vector_array;
  ops->nvconstvectorarray = const_vector_array;
  ops->nvwrmsnormvectorarray = wrms_norm_vector_array;
}

void use_compiled_matrix_zero(SUNMatrix A) {
  A->ops->zero = zero_sparse;
}

}  // namespace tcsim::engine
