#include "study/paper/paper_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "study/paper/paper_reference.hpp"

namespace bubbledem::study::paper {

std::string cell(Opt v, int dec) { return v ? fmt::format("{:.{}f}", *v, dec) : "n/a"; }
std::string signed_cell(Opt v, int dec) { return v ? fmt::format("{:+.{}f}", *v, dec) : "n/a"; }
Opt minus(Opt a, Opt b) { return a && b ? Opt(*a - *b) : std::nullopt; }

const Group* Lookup::find(const std::string& shape, double theta) const {
  for (const auto& g : groups)
    if (g.labels[0] == shape && std::abs(g.theta_deg - theta) < 1e-6) return &g;
  return nullptr;
}

Opt Lookup::get(const std::string& shape, double theta, const Get& f) const {
  const Group* g = find(shape, theta);
  return g ? Opt(f(*g)) : std::nullopt;
}

Opt Lookup::drop(const std::string& shape, const Get& f) const {
  Opt a = get(shape, kTheta_deg[0], f), b = get(shape, kTheta_deg[2], f);
  return a && b ? Opt(*a - *b) : std::nullopt;
}

Opt Lookup::irregular_mean(double theta, const Get& f) const {
  double sum = 0;
  for (const char* n : kIrregular) {
    Opt v = get(n, theta, f);
    if (!v) return std::nullopt;
    sum += *v / kIrregular.size();
  }
  return sum;
}

void Table::row(const std::string& q, double paper, Opt ours, int dec) {
  text += fmt::format("| {} | {:.{}f} | {} | {} |\n", q, paper, dec, cell(ours, dec),
                      signed_cell(minus(ours, paper), dec));
}

}  // namespace bubbledem::study::paper
