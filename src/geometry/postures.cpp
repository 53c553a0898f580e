// The default posture set: each principal axis down in both senses, twisted 0 and 90 deg.
#include "bubbledem/geometry/postures.hpp"
#include "bubbledem/params.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace bubbledem::geometry {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kHalfPi = std::numbers::pi / 2;
constexpr std::array<double, 2> kTwistsDeg = {0.0, 90.0};
static_assert(3 * 2 * kTwistsDeg.size() == kPostureCount, "three axes, two senses, the twists");

// A rotation taking the body axis (index, sense) to world -z.
Quaterniond axis_down(int axis, int sense) {
  switch (2 * axis + (sense > 0 ? 0 : 1)) {
    case 0: return Quaterniond(AngleAxisd(kHalfPi, Vector3d::UnitY()));    // +x -> -z
    case 1: return Quaterniond(AngleAxisd(-kHalfPi, Vector3d::UnitY()));   // -x -> -z
    case 2: return Quaterniond(AngleAxisd(-kHalfPi, Vector3d::UnitX()));   // +y -> -z
    case 3: return Quaterniond(AngleAxisd(kHalfPi, Vector3d::UnitX()));    // -y -> -z
    case 4: return Quaterniond(AngleAxisd(std::numbers::pi, Vector3d::UnitX()));  // +z -> -z
    default: return Quaterniond::Identity();                               // -z -> -z
  }
}

}  // namespace

std::vector<Quaterniond> default_postures() {
  std::vector<Quaterniond> out;
  for (int axis = 0; axis < 3; ++axis)
    for (int sense : {+1, -1})
      for (double twist : kTwistsDeg) {
        // The twist about world z is applied after the axis is brought down.
        const AngleAxisd spin(twist * std::numbers::pi / 180, Vector3d::UnitZ());
        out.push_back((Quaterniond(spin) * axis_down(axis, sense)).normalized());
      }
  return out;
}

std::string down_axis(const Quaterniond& q) {
  // The body vector that q maps to world -z is q^-1 (-z).
  const Vector3d body = q.conjugate() * Vector3d(0, 0, -1);
  Eigen::Index k;
  body.cwiseAbs().maxCoeff(&k);
  return std::string(body[k] >= 0 ? "+" : "-") + char('x' + k);
}

double default_posture_twist_deg(int index) { return kTwistsDeg[size_t(index % 2)]; }

}  // namespace bubbledem::geometry
