#include "bubbledem/run/efficiency_json.hpp"

#include "bubbledem/config.hpp"

namespace bubbledem {
namespace {

nlohmann::json correlations_json(const EfficiencyCorrelations& c) {
  nlohmann::json j = {{"sutherland", c.sutherland},
                      {"gaudin", c.gaudin},
                      {"yoon_luttrell", c.yoon_luttrell},
                      {"weber_paddock", c.weber_paddock}};
  j["gse"] = c.gse ? nlohmann::json(*c.gse) : nlohmann::json(nullptr);
  if (!c.gse) j["gse_note"] = c.gse_note;
  return j;
}

}  // namespace

nlohmann::json efficiency_json(const EfficiencyResult& e, const Params& p, const Shape& shape) {
  const nlohmann::json params = params_to_json(p);
  return {{"collision_efficiency", e.collision_efficiency},
          {"attachment_efficiency", e.attachment_efficiency},
          {"collection_efficiency", e.collection_efficiency},
          {"grazing_offset_um", e.grazing_offset_m * 1e6},
          {"grazing_bracket_um", {e.grazing_offset_m * 1e6, e.grazing_bracket_hi_m * 1e6}},
          {"reynolds", e.reynolds},
          {"rise_velocity_mm_s", e.rise_velocity_m_s * 1e3},
          {"settling_speed_mm_s", e.settling_speed_m_s * 1e3},
          {"flow_model", params["flow.model"]},
          {"surface", params["bubble.surface"]},
          {"shape", shape.name},
          {"particle_radius_um", shape.equivalent_radius_m * 1e6},
          {"bubble_radius_um", p.bubble_radius_m * 1e6},
          {"collision_gap_nm", e.collision_gap_m * 1e9},
          {"release_height_um", e.release_height_m * 1e6},
          {"samples", e.samples},
          {"samples_collided", e.samples_collided},
          {"samples_captured", e.samples_captured},
          {"trajectories", e.trajectories},
          {"numerical_runs", e.numerical},
          {"undecided_runs", e.undecided},
          {"correlations", correlations_json(e.correlations)},
          {"parameters", params}};
}

}  // namespace bubbledem
