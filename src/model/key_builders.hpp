#pragma once
// The builders of the key table's entries (registry.cpp, registry_flow.cpp): a number in a
// unit with its range, an optional number, a choice among names, and the error they raise.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <sstream>

#include "bubbledem/config.hpp"
#include "model/registry.hpp"

namespace bubbledem::model::build_keys {

inline constexpr double kDeg = std::numbers::pi / 180;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    std::ostringstream s;
    s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    return s.str();
  }
};
inline const Range kPositive{0, kInf, true, true};
inline const Range kNonNegative{0, kInf, false, true};
inline const Range kAny{-kInf, kInf, true, true};

[[noreturn]] inline void bad(const InputSource& where, const std::string& key, const std::string& msg) {
  throw InputError(InputSource{where.file, where.line, key}, msg);
}

// `range`, when given, is named in the message for NaN or an infinity too.
inline void check_finite(double v, const std::string& key, const InputSource& where,
                         const std::string& range = "") {
  if (!std::isfinite(v))
    bad(where, key, "must be a finite number" + (range.empty() ? "" : " in " + range) +
                        ", got " + fmt::format("{}", v));
}

inline double read_number(const toml::node& n, const std::string& key, const InputSource& where,
                   const std::string& range = "") {
  auto v = n.value<double>();
  if (!v || n.is_boolean() || n.is_string()) bad(where, key, "expected a number");
  check_finite(*v, key, where, range);
  return *v;
}

// A typed value in SI checked against r, given in the key's unit, by scaling the bounds to SI:
// rounding is monotonic, so a value the reader accepted (stored as v * scale) passes, unless
// its product rounds onto an open bound: for this table's bounds only a denormal underflowing
// to 0 (a diameter of 1e-320 um is stored as 0 m; 180 deg's neighbours stay below pi).
// `outside` words the message for the value in the key's unit (in_unit, as the key writes it).
template <typename Outside>
void check_si(double si, double scale, const Range& r, const std::string& key,
              const InputSource& where, const std::string& finite_range, Outside outside) {
  check_finite(si, key, where, finite_range);  // inf and NaN read the same in any unit
  if (!Range{r.lo * scale, r.hi * scale, r.lo_open, r.hi_open}.contains(si))
    bad(where, key, outside(in_unit(si, scale)));
}

inline std::string outside_range(double v, const Range& r) {
  return fmt::format("value {} is outside the allowed range {}", v, r.text());
}

// A number given in `unit`, stored in SI as value * scale.
inline Key number(std::string name, std::string unit, double Params::*field, double scale, Range r,
           std::string description) {
  Key k{name, unit, r.text(), std::move(description), nullptr, nullptr, nullptr};
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    double v = read_number(n, name, where, r.text());
    if (!r.contains(v)) bad(where, name, outside_range(v, r));
    p.*field = v * scale;
  };
  k.write = [=](const Params& p) { return nlohmann::json(in_unit(p.*field, scale)); };
  k.check = [=](const Params& p, const InputSource& where) {
    check_si(p.*field, scale, r, name, where, r.text(), [&](double v) { return outside_range(v, r); });
  };
  return k;
}

inline Key optional_number(std::string name, std::string unit, std::optional<double> Params::*field,
                    double scale, Range r, std::string description) {
  Key k{name, unit, r.text() + " or \"table2\"", std::move(description), nullptr, nullptr,
        nullptr};
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    if (n.is_string() && n.value<std::string>() == "table2") {
      p.*field = std::nullopt;
      return;
    }
    double v = read_number(n, name, where);
    if (!r.contains(v)) bad(where, name, outside_range(v, r));
    p.*field = v * scale;
  };
  k.write = [=](const Params& p) {
    return (p.*field) ? nlohmann::json(in_unit(*(p.*field), scale)) : nlohmann::json("table2");
  };
  k.check = [=](const Params& p, const InputSource& where) {  // empty: "table2"
    if (p.*field)
      check_si(*(p.*field), scale, r, name, where, "", [&](double v) { return outside_range(v, r); });
  };
  return k;
}

template <typename E>
Key choice(std::string name, E Params::*field, std::vector<std::pair<std::string, E>> options,
           std::string description) {
  std::string names;
  for (auto& [s, e] : options) names += (names.empty() ? "" : " | ") + ("\"" + s + "\"");
  Key k{name, "", names, std::move(description), nullptr, nullptr, nullptr};
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    auto s = n.value<std::string>();
    if (!n.is_string() || !s) bad(where, name, "expected one of " + names);
    for (auto& [text, e] : options)
      if (text == *s) {
        p.*field = e;
        return;
      }
    bad(where, name, "\"" + *s + "\" is not one of " + names);
  };
  k.write = [=](const Params& p) {
    for (auto& [text, e] : options)
      if (e == p.*field) return nlohmann::json(text);
    return nlohmann::json(nullptr);
  };
  k.check = [=](const Params& p, const InputSource& where) {  // an enum value cast from a number
    for (auto& [text, e] : options)
      if (e == p.*field) return;
    bad(where, name, fmt::format("{} is not one of {}", static_cast<long long>(p.*field), names));
  };
  return k;
}


// A whole number in [lo, hi] (range_text names it, e.g. "10^12").
template <typename I>
Key integer(std::string name, I Params::*field, std::int64_t lo, std::int64_t hi,
            std::string hi_text, std::string description) {
  const std::string range = fmt::format("[{}, {}]", lo, hi_text);
  Key k{name, "", range, std::move(description), nullptr, nullptr, nullptr};
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    auto v = integer_value(n);
    if (!v || *v < lo || *v > hi)
      bad(where, name, fmt::format("expected an integer from {} to {}", lo, hi_text));
    p.*field = static_cast<I>(*v);
  };
  k.write = [=](const Params& p) { return nlohmann::json(p.*field); };
  k.check = [=](const Params& p, const InputSource& where) {
    const std::int64_t v = p.*field;
    if (v < lo || v > hi)
      bad(where, name, fmt::format("expected an integer from {} to {}, got {}", lo, hi_text, v));
  };
  return k;
}

}  // namespace bubbledem::model::build_keys
