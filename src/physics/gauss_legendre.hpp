#pragma once
// Gauss-Legendre rules on [-1, 1]: Gauss<n>::x (nodes) and Gauss<n>::w (weights), n = 4 and 8
// (the radial rules, radial_*.cpp, and the analytic sphere's squeeze film).
#include <array>

namespace bubbledem {

template <int n>
struct Gauss;
template <>
struct Gauss<4> {
  static constexpr std::array<double, 4> x = {-0.8611363115940526, -0.3399810435848563,
                                              0.3399810435848563, 0.8611363115940526};
  static constexpr std::array<double, 4> w = {0.3478548451374538, 0.6521451548625461,
                                              0.6521451548625461, 0.3478548451374538};
};
template <>
struct Gauss<8> {
  static constexpr std::array<double, 8> x = {-0.9602898564975363, -0.7966664774136267,
                                              -0.5255324099163290, -0.1834346424956498,
                                              0.1834346424956498,  0.5255324099163290,
                                              0.7966664774136267,  0.9602898564975363};
  static constexpr std::array<double, 8> w = {0.1012285362903763, 0.2223810344533745,
                                              0.3137066458778873, 0.3626837833783620,
                                              0.3626837833783620, 0.3137066458778873,
                                              0.2223810344533745, 0.1012285362903763};
};

}  // namespace bubbledem
