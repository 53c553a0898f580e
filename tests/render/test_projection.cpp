// A render of a known pose: particle, bubble and contact-line pixels land where an
// independent pinhole projection (written here, not the renderer's matrices) puts them.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "render/contact_line.hpp"
#include "render/mesh.hpp"
#include "render/scene.hpp"

using namespace bubbledem;
using namespace bubbledem::render;

namespace {

constexpr double R_b = 500e-6, R = 50e-6, h_crit = 61.5e-9;

// A camera on the -y axis at height zc, looking along +y: image x = world x, image up = z.
struct Pinhole {
  double yc, zc, fov_deg;
  int w, h;
  std::pair<double, double> pixel(const Eigen::Vector3d& p) const {
    const double f = (h / 2.0) / std::tan(fov_deg * std::numbers::pi / 360);
    const double depth = p.y() - yc;
    return {w / 2.0 + f * p.x() / depth, h / 2.0 - f * (p.z() - zc) / depth};
  }
};

bool is_particle(Rgb c) { return c.r > c.b + 40; }
bool is_bubble(Rgb c) { return c.b > c.r + 25; }
bool is_red(Rgb c) { return c.r > 170 && c.g < 110 && c.b < 110; }
bool is_background(Rgb c) { return c.r > 250 && c.g > 250 && c.b > 250; }

// True if a pixel within `radius` of (x, y) passes `test`.
template <class Test>
bool near(const Image& img, std::pair<double, double> xy, int radius, Test test) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = int(xy.first) + dx, y = int(xy.second) + dy;
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && test(img.at(x, y))) return true;
    }
  return false;
}

struct KnownPose {
  Shape sphere = make_sphere(2 * R);
  RenderMesh particle = particle_mesh(sphere, {196, 150, 96});
  Eigen::Vector3d x{0, 0, R_b + R - 10e-6};  // 10 um into the bubble: attached
  RenderMesh bubble = bubble_mesh(R_b, x, 1e-3, {150, 190, 228});
  Pinhole pin{-1.2e-3, x.z(), 30, 320, 240};
  Scene scene;

  KnownPose() {
    Camera& c = scene.camera;
    c.eye = {0, pin.yc, pin.zc};
    c.target = x;
    c.up = {0, 0, 1};
    c.fov_deg = pin.fov_deg;
    c.width = pin.w;
    c.height = pin.h;
    c.near_m = 1e-4;
    c.far_m = 5e-3;
    scene.bubble = &bubble;
    scene.particle = &particle;
    scene.x = x;
    scene.contact_line = sphere_contact_line(x, R, R_b + h_crit);
    scene.style.line_pull_m = 3e-6;
  }
};

}  // namespace

TEST_CASE("Camera::project agrees with an independent pinhole model", "[render]") {
  KnownPose k;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, k.x.z()), Eigen::Vector3d(1e-4, 2e-4, 4e-4),
                                   Eigen::Vector3d(-3e-4, -1e-4, 6e-4)}) {
    const auto [u, v] = k.pin.pixel(p);
    const Eigen::Vector3d q = k.scene.camera.project(p);
    CHECK(q.x() == Approx(u).margin(1e-6));
    CHECK(q.y() == Approx(v).margin(1e-6));
  }
}

TEST_CASE("render of a known pose puts particle, bubble and contact line where projected",
          "[render]") {
  KnownPose k;
  const Image img = render_scene(k.scene);
  REQUIRE(img.width == 320);
  REQUIRE(img.height == 240);
  // The particle's centre, and a point of its top surface.
  CHECK(is_particle(img.at(int(k.pin.pixel(k.x).first), int(k.pin.pixel(k.x).second))));
  CHECK(near(img, k.pin.pixel(k.x + Eigen::Vector3d(0, -R * 0.6, R * 0.7)), 0, is_particle));
  // The bubble: a point on its near surface well below the particle.
  const Eigen::Vector3d bubble_pt = R_b * Eigen::Vector3d(0.3, -0.5, 0.81).normalized();
  CHECK(is_bubble(img.at(int(k.pin.pixel(bubble_pt).first), int(k.pin.pixel(bubble_pt).second))));
  // The contact line's point nearest the camera, and its two ends on the silhouette.
  const double Rs = R_b + h_crit, d = k.x.norm();
  const double a = (d * d + Rs * Rs - R * R) / (2 * d), rho = std::sqrt(Rs * Rs - a * a);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, -rho, a), Eigen::Vector3d(rho, 0, a),
                                   Eigen::Vector3d(-rho, 0, a)}) {
    INFO("contact-line point " << p.transpose() << " at pixel " << k.pin.pixel(p).first << ", "
                               << k.pin.pixel(p).second);
    CHECK(near(img, k.pin.pixel(p), 1, is_red));
  }
  // Water above the particle is background.
  CHECK(is_background(img.at(int(k.pin.pixel(k.x + Eigen::Vector3d(0, 0, 2.2 * R)).first),
                             int(k.pin.pixel(k.x + Eigen::Vector3d(0, 0, 2.2 * R)).second))));
}

TEST_CASE("the same scene renders to the same bytes", "[render]") {
  KnownPose k;
  const Image a = render_scene(k.scene), b = render_scene(k.scene);
  CHECK(a.rgb == b.rgb);
}

TEST_CASE("the polyhedron's contact line lies on the sphere R_b + h_crit", "[render]") {
  // A cube of side 60 um pushed 8 um into the sphere, rotated so that a vertex leads.
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) v.push_back(30e-6 * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                             {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                             {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d x(0, 0, R_b + 30e-6 * std::sqrt(3.0) - 8e-6);
  const auto segs = contact_line(v, t, x, q, R_b + h_crit);
  REQUIRE(segs.size() > 10);
  for (const auto& s : segs)
    for (const auto& p : s) CHECK(p.norm() == Approx(R_b + h_crit).margin(1e-9));
  // A closed curve: every end point is shared by another segment.
  int unmatched = 0;
  for (const auto& s : segs)
    for (const auto& p : s) {
      int shared = 0;
      for (const auto& o : segs) shared += (o[0] - p).norm() < 1e-12 || (o[1] - p).norm() < 1e-12;
      unmatched += shared < 2;
    }
  CHECK(unmatched == 0);
}
