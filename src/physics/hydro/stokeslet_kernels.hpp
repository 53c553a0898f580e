#pragma once
// The regularized Stokeslet and its no-slip wall image system (docs/hydrodynamics.md section 7),
// times 8 pi mu: the velocity at x of a force g spread by the blob
// phi_eps(r) = 15 eps^4 / (8 pi (r^2 + eps^2)^(7/2)) about the source y is K(x, y) g / (8 pi mu).
#include <Eigen/Core>

namespace bubbledem::hydro {

// Cortez, Fauci & Medovikov (2005) eq. 10a: with r = x - y, R^2 = |r|^2 + eps^2,
// K_ij = [delta_ij (|r|^2 + 2 eps^2) + r_i r_j] / R^3.
Eigen::Matrix3d regularized_stokeslet(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double eps);

// Ainley, Durkin, Embid, Boindala & Cortez (2008), with the sign of the Stokes doublet's
// ∂/∂x_3 term as Smith (2009, Proc. R. Soc. A 465, 3605) corrects it: the source at height h
// above the plane x_3 = 0 and its image y* = (y_1, y_2, -h). With x^ = x - y*, R^2 = |x^|^2 +
// eps^2 and D = diag(1, 1, -1), K = S_eps(x - y) - S_eps(x^) (the image Stokeslet)
//   + 2h^2 [D_ij / R^3 - 3 x^_i x^_j D_jj / R^5 - 3 eps^2 delta_ij D_jj / R^5]
//                                   (the potential dipole and the blob's own term)
//   + 2h [delta_i3 x^_j D_jj (|x^|^2 + 4 eps^2) / R^5 - D_ij x^_3 / R^3 + delta_j3 x^_i / R^3
//         + 3 x^_3 x^_i x^_j D_jj / R^5]               (the Stokes doublet)
//   - 6 h eps^2 (delta_i3 x^_j - delta_ij x^_3) / R^5   (the rotlets' difference).
// As eps -> 0 it is Blake's (1971) image system; the velocity vanishes on the plane.
// x and y are relative to the plane (x_3, y_3 heights above it).
Eigen::Matrix3d regularized_blakelet(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double eps);

}  // namespace bubbledem::hydro
