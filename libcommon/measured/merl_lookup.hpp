#pragma once
// The CPU reference of shaders/measured/merl.glsl: the same steps in float, so
// CPU and GPU find the same cell (tests/unit/measured_gpu_lookup_test.cpp).
//   H = normalize(L + V); theta_h = acos(H.z), phi_h = atan2(H.y, H.x);
//   D = L rotated by -phi_h about N, then by -theta_h about the bitangent
//   (computed as the half-difference of L's and V's rotations, symmetric in L and V):
//   theta_d = acos(D.z), phi_d = atan2(D.y, D.x), + pi when negative
//   (reciprocity of an isotropic table: phi_d and phi_d + pi are the same).
//   Cells: theta_h index = floor(90 sqrt(theta_h / (pi/2))) (finer near the
//   specular peak), theta_d index = floor(90 theta_d / (pi/2)),
//   phi_d index = floor(180 phi_d / pi), each clamped to its range.
// Directions below the horizon (either one) have f_r = 0 and no cell.
#include <array>
#include <optional>

#include "measured/merl_table.hpp"

namespace ibl::measured {

struct MerlCellIndex {
  int thetaH = 0, thetaD = 0, phiD = 0;
};

// l and v in the shading frame (x = X, y = Y, z = N), unit length.
std::optional<MerlCellIndex> merlCellOf(const std::array<float, 3>& l, const std::array<float, 3>& v);
std::array<float, 3> merlLookup(const MerlTable& table, const std::array<float, 3>& l, const std::array<float, 3>& v);

// The angles a cell index stands for (its centre in index space), for tabulation.
struct MerlAngles {
  double thetaH, thetaD, phiD;
};
MerlAngles merlCellCentre(double thetaHIndex, double thetaDIndex, double phiDIndex);
// L and V (shading frame) with phi_h = 0 for those angles.
void merlDirections(const MerlAngles& a, std::array<double, 3>& l, std::array<double, 3>& v);

}  // namespace ibl::measured
