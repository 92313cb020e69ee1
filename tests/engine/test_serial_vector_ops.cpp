// The compiled vector kernels (engine/serial_vector_ops.hpp) against SUNDIALS' own serial ones:
// the same bits for every operation IDA uses, including the coefficient special cases and the
// aliasings (z = x, z = y) under which SUNDIALS takes a different branch.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "engine/serial_vector_ops.hpp"

using namespace tcsim::engine;

namespace {

constexpr sunindextype kN = 37;

struct Vectors {
  SUNContext ctx = nullptr;
  std::vector<N_Vector> lib, ours;  // same contents; `ours` with the compiled kernels
  explicit Vectors(int count) {
    SUNContext_Create(nullptr, &ctx);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < count; ++k) {
      lib.push_back(N_VNew_Serial(kN, ctx));
      ours.push_back(N_VNew_Serial(kN, ctx));
      use_compiled_vector_ops(ours.back());
      for (sunindextype i = 0; i < kN; ++i)
        NV_Ith_S(lib[k], i) = NV_Ith_S(ours[k], i) = u(gen) * std::pow(10.0, u(gen));
    }
  }
  ~Vectors() {
    for (auto v : lib) N_VDestroy(v);
    for (auto v : ours) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  void expect_same(int k, const char* what) const {
    EXPECT_EQ(0, std::memcmp(NV_DATA_S(lib[k]), NV_DATA_S(ours[k]), sizeof(double) * kN)) << what;
  }
};

TEST(SerialVectorOps, LinearSumMatchesSundialsInEveryBranch) {
  const double special[] = {1.0, -1.0, 0.7, -0.7, 2.5, 0.0};
  for (double a : special)
    for (double b : special)
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
        Vectors v(3);
        const int z = alias == 0 ? 2 : alias == 1 ? 0 : 1;
        N_VLinearSum(a, v.lib[0], b, v.lib[1], v.lib[z]);
        N_VLinearSum(a, v.ours[0], b, v.ours[1], v.ours[z]);
        v.expect_same(z, ("a = " + std::to_string(a) + ", b = " + std::to_string(b)).c_str());
      }
}

TEST(SerialVectorOps, ScaleConstAndElementwiseMatchSundials) {
  for (double c : {1.0, -1.0, 0.3})
    for (bool in_place : {false, true}) {
      Vectors v(2);
      N_VScale(c, v.lib[0], v.lib[in_place ? 0 : 1]);
      N_VScale(c, v.ours[0], v.ours[in_place ? 0 : 1]);
      v.expect_same(in_place ? 0 : 1, "scale");
    }
  Vectors v(3);
  N_VProd(v.lib[0], v.lib[1], v.lib[2]);
  N_VProd(v.ours[0], v.ours[1], v.ours[2]);
  v.expect_same(2, "prod");
  N_VDiv(v.lib[0], v.lib[1], v.lib[2]);
  N_VDiv(v.ours[0], v.ours[1], v.ours[2]);
  v.expect_same(2, "div");
  N_VAbs(v.lib[0], v.lib[2]);
  N_VAbs(v.ours[0], v.ours[2]);
  v.expect_same(2, "abs");
  N_VInv(v.lib[1], v.lib[2]);
  N_VInv(v.ours[1], v.ours[2]);
  v.expect_same(2, "inv");
  N_VAddConst(v.lib[0], 0.25, v.lib[2]);
  N_VAddConst(v.ours[0], 0.25, v.ours[2]);
  v.expect_same(2, "addconst");
  N_VCompare(1.0, v.lib[0], v.lib[2]);
  N_VCompare(1.0, v.ours[0], v.ours[2]);
  v.expect_same(2, "compare");
  N_VConst(0.5, v.lib[2]);
  N_VConst(0.5, v.ours[2]);
  v.expect_same(2, "const");
}

TEST(SerialVectorOps, NormsMatchSundials) {
  Vectors v(3);
  for (sunindextype i = 0; i < kN; ++i)
    NV_Ith_S(v.lib[2], i) = NV_Ith_S(v.ours[2], i) = i % 3 == 0 ? 0.0 : 1.0;
  EXPECT_EQ(N_VWrmsNorm(v.lib[0], v.lib[1]), N_VWrmsNorm(v.ours[0], v.ours[1]));
  EXPECT_EQ(N_VWrmsNormMask(v.lib[0], v.lib[1], v.lib[2]),
            N_VWrmsNormMask(v.ours[0], v.ours[1], v.ours[2]));
  EXPECT_EQ(N_VMaxNorm(v.lib[0]), N_VMaxNorm(v.ours[0]));
  EXPECT_EQ(N_VMin(v.lib[0]), N_VMin(v.ours[0]));
}

TEST(SerialVectorOps, LinearCombinationAndArraysMatchSundialsFallback) {
  double c[] = {1.0, -0.4, -1.0, 1.0, 2.0 / 3.0, 1e-3};
  for (int nvec = 1; nvec <= 6; ++nvec)
    for (bool into_first : {false, true}) {
      Vectors v(7);
      const int z = into_first ? 0 : 6;
      N_VLinearCombination(nvec, c, v.lib.data(), v.lib[z]);
      N_VLinearCombination(nvec, c, v.ours.data(), v.ours[z]);
      v.expect_same(z, ("linear combination of " + std::to_string(nvec)).c_str());
    }
  {  // z one of the later terms: the fallback reads the partial sum there (kept term by term)
    Vectors v(7);
    N_VLinearCombination(4, c, v.lib.data(), v.lib[2]);
    N_VLinearCombination(4, c, v.ours.data(), v.ours[2]);
    v.expect_same(2, "linear combination into its third term");
  }
  Vectors v(6);
  N_VLinearSumVectorArray(2, 0.5, v.lib.data(), -1.0, v.lib.data() + 2, v.lib.data() + 4);
  N_VLinearSumVectorArray(2, 0.5, v.ours.data(), -1.0, v.ours.data() + 2, v.ours.data() + 4);
  v.expect_same(4, "linear sum array");
  v.expect_same(5, "linear sum array");
  N_VScaleAddMulti(2, c + 4, v.lib[0], v.lib.data() + 2, v.lib.data() + 4);
  N_VScaleAddMulti(2, c + 4, v.ours[0], v.ours.data() + 2, v.ours.data() + 4);
  v.expect_same(4, "scale add multi");
  v.expect_same(5, "scale add multi");
  N_VScaleVectorArray(2, c + 1, v.lib.data(), v.lib.data() + 4);
  N_VScaleVectorArray(2, c + 1, v.ours.data(), v.ours.data() + 4);
  v.expect_same(4, "scale array");
}

TEST(SerialVectorOps, ClonesInheritTheKernels) {
  Vectors v(1);
  N_Vector clone = N_VClone(v.ours[0]);
  EXPECT_EQ(clone->ops->nvlinearsum, v.ours[0]->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, v.lib[0]->ops->nvlinearsum);
  N_VDestroy(clone);
}

}  // namespace
