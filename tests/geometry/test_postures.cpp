// The default posture set, docs/model.md section 6.
#include <catch2/catch.hpp>
#include <numbers>

#include "bubbledem/geometry/postures.hpp"

using Eigen::Vector3d;
namespace geo = bubbledem::geometry;

TEST_CASE("12 distinct unit quaternions, each putting its body axis down", "[geometry][postures]") {
  const auto qs = geo::default_postures();
  REQUIRE(qs.size() == 12);
  const std::vector<std::string> axes = {"+x", "+x", "-x", "-x", "+y", "+y",
                                         "-y", "-y", "+z", "+z", "-z", "-z"};
  for (size_t i = 0; i < qs.size(); ++i) {
    INFO("posture " << i);
    CHECK(std::abs(qs[i].norm() - 1) < 1e-15);
    CHECK(geo::down_axis(qs[i]) == axes[i]);
    const int k = axes[i][1] - 'x';
    Vector3d body = Vector3d::Zero();
    body[k] = axes[i][0] == '+' ? 1 : -1;
    CHECK((qs[i] * body - Vector3d(0, 0, -1)).norm() < 1e-15);
    CHECK(geo::default_posture_twist_deg(int(i)) == (i % 2 ? 90.0 : 0.0));
    for (size_t j = 0; j < i; ++j)
      CHECK(qs[i].angularDistance(qs[j]) > 0.1);  // distinct rotations (q and -q are one)
  }
}

TEST_CASE("the 90-degree twist turns the posture about world z", "[geometry][postures]") {
  const auto qs = geo::default_postures();
  for (size_t i = 0; i < qs.size(); i += 2) {
    const Eigen::Quaterniond rel = qs[i + 1] * qs[i].conjugate();
    const Eigen::AngleAxisd aa(rel);
    CHECK(std::abs(aa.angle() - std::numbers::pi / 2) < 1e-12);
    CHECK((aa.axis() - Vector3d::UnitZ()).norm() < 1e-12);
  }
}
