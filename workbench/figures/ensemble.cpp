// Ensemble means, standard errors and bootstrap intervals (ensemble.hpp).
#include "workbench/figures/ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace crater::figures {

const std::vector<std::string> kEnsembleQuantities = {
    "depth", "H", "scaled_energy", "at_rest", "stopping_time", "peak_deceleration", "penetration_deceleration",
    "wall_seconds"};

EnsembleStat ensemble_stat(const std::vector<double>& values) {
  EnsembleStat s;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++s.n;
  if (s.n == 0) return s;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double sq = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sq += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(sq / static_cast<double>(s.n - 1));
  s.se = s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

std::vector<std::size_t> ensemble_points(const files::CsvTable& t) {
  std::vector<std::size_t> point(t.rows.size());
  if (!t.has_column(kEnsemblePointColumn)) {
    for (std::size_t i = 0; i < point.size(); ++i) point[i] = i;
    return point;
  }
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < point.size(); ++i)
    point[i] = seen.emplace(t.text(i, kEnsemblePointColumn), seen.size()).first->second;
  return point;
}

std::vector<std::vector<std::size_t>> ensemble_groups(const std::vector<std::size_t>& point_of_row) {
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < point_of_row.size(); ++i) {
    if (point_of_row[i] >= groups.size()) groups.resize(point_of_row[i] + 1);
    groups[point_of_row[i]].push_back(i);
  }
  return groups;
}

namespace {

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

// results.csv's swept-key columns: after index and run, up to the ensemble
// columns or result.csv's first (diameter).
std::vector<std::string> swept_columns(const files::CsvTable& t) {
  std::vector<std::string> keys;
  for (std::size_t c = 2; c < t.header.size(); ++c) {
    const std::string& h = t.header[c];
    if (h == kEnsemblePointColumn || h == kEnsembleMemberColumn || h == "diameter") break;
    if (h != "impact.x_fraction") keys.push_back(h);
  }
  return keys;
}

}  // namespace

std::string ensemble_csv(const files::CsvTable& t) {
  const bool has_index = t.header.size() >= 2 && t.header[0] == "index" && t.header[1] == "run";
  const std::vector<std::string> keys = has_index ? swept_columns(t) : std::vector<std::string>{};
  std::vector<std::string> ball, quantities;
  for (const char* c : {"diameter", "density_ratio", "v0", "mu", "ball_mu", "gamma_n"})
    if (t.has_column(c)) ball.emplace_back(c);
  for (const std::string& q : kEnsembleQuantities)
    if (t.has_column(q)) quantities.push_back(q);

  std::string csv = "point";
  for (const std::string& k : keys) csv.append(",").append(k);
  for (const std::string& b : ball) csv.append(",").append(b);
  csv += ",n,n_at_rest";
  for (const std::string& q : quantities) csv.append(",").append(q).append("_mean,").append(q).append("_se,").append(q).append("_sd");
  csv += "\n";
  const auto groups = ensemble_groups(ensemble_points(t));
  for (std::size_t p = 0; p < groups.size(); ++p) {
    const std::vector<std::size_t>& rows = groups[p];
    csv += std::to_string(p);
    for (const std::string& k : keys) csv.append(",").append(t.text(rows.front(), k));
    for (const std::string& b : ball) csv.append(",").append(t.text(rows.front(), b));
    std::size_t at_rest = 0;
    if (t.has_column("at_rest"))
      for (std::size_t r : rows) at_rest += t.number(r, "at_rest") != 0.0;
    csv += fmt::format(",{},{}", rows.size(), t.has_column("at_rest") ? std::to_string(at_rest) : std::string());
    for (const std::string& q : quantities) {
      std::vector<double> v;
      for (std::size_t r : rows) v.push_back(t.text(r, q).empty() ? EnsembleStat::nan : t.number(r, q));
      const EnsembleStat s = ensemble_stat(v);
      csv += fmt::format(",{},{},{}", csv_number(s.mean), csv_number(s.se), csv_number(s.sd));
    }
    csv += "\n";
  }
  return csv;
}

std::string ensemble_caption(const std::vector<std::size_t>& sizes) {
  std::size_t lo = 0, hi = 0;
  for (std::size_t n : sizes)
    if (n > 0) lo = lo ? std::min(lo, n) : n, hi = std::max(hi, n);
  if (hi <= 1) return "single runs";
  return lo == hi ? fmt::format("means of {} runs ± standard error", hi)
                  : fmt::format("means of {}–{} runs ± standard error", lo, hi);
}

// ---- Bootstrap ----------------------------------------------------------------------

BootstrapInterval bootstrap(const RunGroups& groups, const std::function<double(const RunGroups&)>& statistic,
                            const BootstrapOptions& o) {
  BootstrapInterval b;
  b.level = o.level;
  b.estimate = statistic(groups);
  std::size_t runs = 0;
  bool within = false;
  for (const auto& g : groups) runs += g.size(), within = within || g.size() >= 2;
  if (!std::isfinite(b.estimate) || runs < 3 || o.replicates < 2) return b;
  b.scheme = within ? "runs within points" : "points";

  // Each point's mean, and the factor its deviations are drawn with.
  std::vector<RunXY> centre(groups.size());
  std::vector<double> inflate(groups.size(), 1.0);
  for (std::size_t p = 0; p < groups.size(); ++p) {
    const auto& g = groups[p];
    for (const RunXY& r : g) centre[p].x += r.x, centre[p].y += r.y;
    if (!g.empty()) centre[p].x /= static_cast<double>(g.size()), centre[p].y /= static_cast<double>(g.size());
    if (g.size() >= 2) inflate[p] = std::sqrt(static_cast<double>(g.size()) / static_cast<double>(g.size() - 1));
  }
  std::vector<std::size_t> filled;  // the points with runs (case resampling draws among them)
  for (std::size_t p = 0; p < groups.size(); ++p)
    if (!groups[p].empty()) filled.push_back(p);

  std::mt19937_64 rng(o.seed);
  std::vector<double> stats;
  stats.reserve(o.replicates);
  RunGroups sample(groups.size());
  for (std::size_t rep = 0; rep < o.replicates; ++rep) {
    if (within) {
      for (std::size_t p = 0; p < groups.size(); ++p) {
        const auto& g = groups[p];
        sample[p].resize(g.size());
        if (g.size() < 2) {
          sample[p] = g;
          continue;
        }
        std::uniform_int_distribution<std::size_t> pick(0, g.size() - 1);
        for (RunXY& r : sample[p]) {
          const RunXY& d = g[pick(rng)];
          r = {centre[p].x + inflate[p] * (d.x - centre[p].x), centre[p].y + inflate[p] * (d.y - centre[p].y)};
        }
      }
    } else {
      sample.assign(filled.size(), {});
      std::uniform_int_distribution<std::size_t> pick(0, filled.size() - 1);
      for (auto& s : sample) s = groups[filled[pick(rng)]];
    }
    if (const double v = statistic(sample); std::isfinite(v)) stats.push_back(v);
  }
  b.replicates = stats.size();
  if (stats.size() < 2) return b;
  std::sort(stats.begin(), stats.end());
  const auto quantile = [&](double q) {
    const double at = q * static_cast<double>(stats.size() - 1);
    const auto k = static_cast<std::size_t>(std::floor(at));
    const double f = at - static_cast<double>(k);
    return k + 1 < stats.size() ? stats[k] + f * (stats[k + 1] - stats[k]) : stats[k];
  };
  b.lo = quantile(0.5 * (1.0 - o.level));
  b.hi = quantile(1.0 - 0.5 * (1.0 - o.level));
  b.std_error = ensemble_stat(stats).sd;
  return b;
}

double ols_slope(const RunGroups& groups) {
  double n = 0.0, mx = 0.0, my = 0.0;
  for (const auto& g : groups)
    for (const RunXY& r : g) mx += r.x, my += r.y, n += 1.0;
  if (n < 2.0) return EnsembleStat::nan;
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (const auto& g : groups)
    for (const RunXY& r : g) sxx += (r.x - mx) * (r.x - mx), sxy += (r.x - mx) * (r.y - my);
  return sxx > 0.0 ? sxy / sxx : EnsembleStat::nan;
}

double slope_through_origin(const RunGroups& groups) {
  double xy = 0.0, xx = 0.0;
  for (const auto& g : groups)
    for (const RunXY& r : g) xy += r.x * r.y, xx += r.x * r.x;
  return xx > 0.0 ? xy / xx : EnsembleStat::nan;
}

std::string interval_text(const BootstrapInterval& b) {
  if (!b.resolved()) return "";
  // Digits enough to tell the ends apart: two significant ones of the width.
  const double width = b.hi - b.lo;
  int decimals = 3;
  if (width > 0.0) decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(width))), 0, 8);
  return fmt::format("[{:.{}f}, {:.{}f}]", b.lo, decimals, b.hi, decimals);
}

}  // namespace crater::figures
