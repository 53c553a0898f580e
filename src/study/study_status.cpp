// `bubbledem study status DIR...`: cases done and left per shard, from shard.json and the
// journal's time stamps; the time left at each shard's own pace, shards running side by side.
#include <fmt/format.h>

#include <algorithm>
#include <ctime>
#include <set>

#include "bubbledem/error.hpp"
#include "bubbledem/study/progress.hpp"
#include "bubbledem/study/study_merge.hpp"
#include "study/shard_dir.hpp"

namespace bubbledem::study {
namespace {

struct Pace {
  int done = 0, left = 0;
  double per_case_s = 0;  // 0: not known yet
  double last_s = 0;      // the last record's time stamp
};

Pace pace_of(const ShardDir& d) {
  Pace p;
  std::set<std::string> own(d.cases.begin(), d.cases.end()), seen;
  std::vector<double> at;
  for (const auto& e : d.journal.entries) {
    if (own.count(e.id)) seen.insert(e.id);
    if (e.at_s > 0) at.push_back(e.at_s);  // helpers take time too
  }
  p.done = static_cast<int>(seen.size());
  p.left = static_cast<int>(own.size()) - p.done;
  std::sort(at.begin(), at.end());
  if (at.size() >= 2) p.per_case_s = (at.back() - at.front()) / static_cast<double>(at.size() - 1);
  if (!at.empty()) p.last_s = at.back();
  return p;
}

std::string line_of(const ShardDir& d, const Pace& p, double now) {
  std::string pace = p.per_case_s > 0 ? fmt::format("{:.1f} s a case", p.per_case_s) : "pace ?";
  std::string left = p.left == 0 ? "finished"
                     : p.per_case_s > 0 ? "left ~" + clock_text(p.left * p.per_case_s)
                                        : "left ?";
  std::string last = p.last_s > 0 ? ", last record " + clock_text(now - p.last_s) + " ago" : "";
  return fmt::format("shard {:>7}  {:>6} done {:>6} left  {}, {}{}  {}\n", d.shard.text(), p.done,
                     p.left, pace, left, last, d.dir);
}

}  // namespace

std::string study_status(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("study status: no directories given");
  const double now = static_cast<double>(std::time(nullptr));
  std::string out;
  int done = 0, left = 0;
  double eta = 0;
  bool known = true;
  std::string hash;
  for (const auto& dir : dirs) {
    ShardDir d = read_shard_dir(dir);
    if (hash.empty()) hash = d.study_hash;
    if (d.study_hash != hash)
      throw InputError(dir + ": a shard of a different study (hash " + d.study_hash + ", not " +
                       hash + ")");
    Pace p = pace_of(d);
    out += line_of(d, p, now);
    done += p.done;
    left += p.left;
    if (p.left > 0 && p.per_case_s == 0) known = false;
    eta = std::max(eta, p.left * p.per_case_s);
  }
  out += fmt::format("total: {} of {} cases done, {} left, {}\n", done, done + left, left,
                     left == 0 ? std::string("ready to merge")
                     : known   ? "time left ~" + clock_text(eta) + " (shards running side by side)"
                               : std::string("time left ? (a shard has fewer than two records)"));
  return out;
}

}  // namespace bubbledem::study
