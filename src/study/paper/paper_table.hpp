#pragma once
// What report.md's comparisons with the paper share: the groups by shape and contact angle
// (those at the first value of every further axis), and the table of a quantity, the paper's
// value, ours and the difference.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/study/study.hpp"
#include "study/study_tables.hpp"

namespace bubbledem::study::paper {

using Opt = std::optional<double>;
using Get = std::function<double(const Group&)>;  // a group's mean of one quantity

inline const Get kPhi = [](const Group& g) { return g.angle_deg.mean; };
inline const Get kP = [](const Group& g) { return g.capture_percent.mean; };
inline const Get kTau = [](const Group& g) { return g.induction_ms.mean; };

std::string cell(Opt v, int decimals = 2);         // "n/a" when empty
std::string signed_cell(Opt v, int decimals = 2);  // with its sign
Opt minus(Opt a, Opt b);

struct Lookup {
  const Study& s;
  const std::vector<Group>& groups;  // those compared with the paper

  const Group* find(const std::string& shape, double theta) const;
  Opt get(const std::string& shape, double theta, const Get& f) const;
  Opt drop(const std::string& shape, const Get& f) const;  // value(35.6) - value(85.7)
  Opt irregular_mean(double theta, const Get& f) const;    // mean over irregular-a..f
};

// | quantity | paper | ours | ours − paper |
struct Table {
  std::string text = "| quantity | paper | ours | ours − paper |\n| --- | ---: | ---: | ---: |\n";
  void row(const std::string& quantity, double paper, Opt ours, int decimals = 2);
};

}  // namespace bubbledem::study::paper
