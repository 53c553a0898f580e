#pragma once
// Renders a swarm at any time: every particle present as its own hull in its interpolated pose
// (pose.cpp: linear in position, slerp in orientation), free ones ochre as the single-particle
// renderer draws them, attached ones red-orange, the bubble, and a caption (time, counts, key).
#include <map>
#include <utility>
#include <vector>

#include "bubbledem/render/image.hpp"
#include "render/swarm_data.hpp"
#include "bubbledem/render/view.hpp"
#include "render/camera.hpp"
#include "render/mesh.hpp"
#include "render/pose.hpp"

namespace bubbledem::render {

inline constexpr Rgb kAttachedColor{222, 66, 38};

struct SwarmPose {
  size_t index;  // into SwarmData::particles
  Pose pose;
};

class SwarmRenderer {
 public:
  // The fixed camera only (a swarm has no one particle to follow).
  SwarmRenderer(const SwarmData& swarm, const ViewOptions& view);

  Image render(double t_s);
  const Camera& camera() const { return camera_; }
  // The particles present at t with their poses.
  std::vector<SwarmPose> poses_at(double t_s) const;

 private:
  const RenderMesh& mesh(size_t particle, bool attached) const;

  const SwarmData& swarm_;
  ViewOptions view_;
  std::map<std::pair<std::string, double>, std::pair<RenderMesh, RenderMesh>> meshes_;  // free, attached
  std::vector<const std::pair<RenderMesh, RenderMesh>*> mesh_of_;  // per particle
  RenderMesh bubble_;
  Camera camera_;
};

}  // namespace bubbledem::render
