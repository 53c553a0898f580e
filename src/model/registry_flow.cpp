// The keys of the bubble's flow and of the efficiency search (docs/flow.md).
#include <fmt/format.h>

#include "model/key_builders.hpp"
#include "model/registry.hpp"

namespace bubbledem::model {
namespace {

using namespace build_keys;

// A number in `unit` within `r`, or the word `word` (stored as an empty optional).
Key number_or_word(std::string name, std::string unit, std::optional<double> Params::*field,
                   double scale, Range r, std::string word, std::string description) {
  const std::string allowed = "\"" + word + "\" or a number in " + r.text();
  Key k{name, unit, allowed, std::move(description), nullptr, nullptr, nullptr};
  auto outside = [=](double v) {
    return fmt::format("value {} is outside the allowed range: expected {}", v, allowed);
  };
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    if (n.is_string()) {
      const std::string s = *n.value<std::string>();
      if (s != word) bad(where, name, "\"" + s + "\" is not allowed: expected " + allowed);
      p.*field = std::nullopt;
      return;
    }
    double v = read_number(n, name, where, allowed);
    if (!r.contains(v)) bad(where, name, outside(v));
    p.*field = v * scale;
  };
  k.write = [=](const Params& p) {
    return (p.*field) ? nlohmann::json(in_unit(*(p.*field), scale)) : nlohmann::json(word);
  };
  k.check = [=](const Params& p, const InputSource& where) {  // empty: `word`
    if (p.*field) check_si(*(p.*field), scale, r, name, where, allowed, outside);
  };
  return k;
}

}  // namespace

void add_flow_keys(std::vector<Key>& v) {
  using P = Params;
  v.push_back(choice("flow.model", &P::flow_model,
                     {{"quiescent", FlowModel::quiescent},
                      {"stokes", FlowModel::stokes},
                      {"hadamard", FlowModel::hadamard},
                      {"potential", FlowModel::potential},
                      {"computed", FlowModel::computed}},
                     "the liquid's flow past the bubble in its frame: none (the paper's), "
                     "creeping flow past a no-slip or a clean sphere, potential flow, or the "
                     "Navier-Stokes solution (docs/flow.md)"));
  v.push_back(number_or_word("bubble.rise_velocity_mm_s", "mm/s", &P::rise_velocity_m_s, 1e-3,
                             kPositive, "terminal",
                             "the bubble's rise velocity U (with a flow): a number, or the "
                             "terminal velocity of a sphere of air (Schiller-Naumann drag for an "
                             "immobile surface, Mei et al. 1994 for a mobile one)"));
  v.push_back(choice("bubble.surface", &P::bubble_surface,
                     {{"immobile", BubbleSurface::immobile}, {"mobile", BubbleSurface::mobile}},
                     "no slip, or zero shear stress: the terminal velocity's drag law and the "
                     "lubrication (a quarter of Taylor's against a mobile surface)"));
  v.push_back(number_or_word("efficiency.collision_gap_nm", "nm", &P::collision_gap_m, 1e-9,
                             kPositive, "critical",
                             "efficiency: a trajectory collides when its gap reaches this "
                             "(\"critical\": the film rupture thickness h_crit)"));
  v.push_back(integer("efficiency.samples", &P::efficiency_samples, 1, 10000, "10000",
                      "efficiency: release offsets sampled (uniform in the particles' flux) for E_a"));
  v.push_back(number("efficiency.tolerance", "", &P::efficiency_tolerance, 1,
                     Range{0, 0.1, true, false},
                     "efficiency: the grazing offset's bisection stops at this relative width"));
}

}  // namespace bubbledem::model
