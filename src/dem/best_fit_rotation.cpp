#include "dem/best_fit_rotation.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cstdint>

namespace drumroll::dem {

namespace {

struct PointSums {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  Mat3 ab = Mat3::Zero();  // sum of a b^T
};

constexpr std::int64_t kBlock = 2048;

}  // namespace

Mat3 best_fit_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::int64_t n = static_cast<std::int64_t>(std::min(a.size(), b.size()));
  if (n == 0) return Mat3::Identity();
  // Coordinates relative to one of the points: the covariance below subtracts the means'
  // product from the sum, which would cancel most digits at metres from the origin.
  const Vec3 origin = a[0];
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<PointSums> partial(blocks);
#pragma omp parallel for schedule(static)
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    PointSums s;
    for (std::int64_t i = blk * kBlock; i < std::min(n, (blk + 1) * kBlock); ++i) {
      const Vec3 ai = a[i] - origin, bi = b[i] - origin;
      s.a += ai, s.b += bi, s.ab += ai * bi.transpose();
    }
    partial[blk] = s;
  }
  PointSums total;
  for (const PointSums& s : partial) total.a += s.a, total.b += s.b, total.ab += s.ab;
  const double count = static_cast<double>(n);
  const Mat3 covariance = total.ab - total.a * total.b.transpose() / count;
  if (!covariance.allFinite()) return Mat3::Identity();
  const Eigen::JacobiSVD<Mat3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 U = svd.matrixU(), V = svd.matrixV();
  // A reflection fits a mirrored set better; the closest proper rotation flips the weakest axis.
  Vec3 flip(1, 1, (V * U.transpose()).determinant() < 0 ? -1 : 1);
  return V * flip.asDiagonal() * U.transpose();
}

}  // namespace drumroll::dem
