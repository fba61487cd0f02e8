#include "sim/core/neighbour_list.hpp"

#include "sim/core/parallel/thread_pool.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace crater::sim {

namespace {
bool both_immobile(const Particles& p, std::uint32_t i, std::uint32_t j) {
  return p.inv_mass[i] == 0.0 && p.inv_mass[j] == 0.0;
}

double squared_gap_limit(const Particles& p, std::uint32_t i, std::uint32_t j, double skin) {
  const double reach = p.radius[i] + p.radius[j] + skin;
  return reach * reach;
}

// Large–large pairs of L (large[a]) with the large particles that `take`
// accepts (by their position b in `large` and index M).
template <class Take>
void large_pairs_of(const Particles& p, const Box& box, const std::vector<std::uint32_t>& large,
                       std::size_t a, double skin, Take&& take, std::vector<std::uint32_t>& out) {
  const std::uint32_t L = large[a];
  for (std::size_t b = 0; b < large.size(); ++b) {
    const std::uint32_t M = large[b];
    if (M == L || !take(b, M) || both_immobile(p, L, M)) continue;
    const double dx = box.wrap_dx(p.x[L] - p.x[M]);
    const double dy = p.y[L] - p.y[M];
    if (dx * dx + dy * dy < squared_gap_limit(p, L, M, skin)) out.push_back(M);
  }
}

// Partners within a row are kept sorted; rows are short, so insertion sort.
void sort_row(std::vector<std::uint32_t>& v, std::size_t begin) {
  for (std::size_t a = begin + 1; a < v.size(); ++a) {
    const std::uint32_t key = v[a];
    std::size_t b = a;
    while (b > begin && v[b - 1] > key) {
      v[b] = v[b - 1];
      --b;
    }
    v[b] = key;
  }
}
}  // namespace

void NeighbourList::set_skin(double skin) {
  if (!(skin > 0.0)) throw std::invalid_argument("neighbour skin must be > 0");
  skin_ = skin;
}

int NeighbourList::Grid::column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0) / cw)), 0, nx - 1);
}
int NeighbourList::Grid::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0) / ch)), 0, ny - 1);
}

void NeighbourList::classify(const Particles& p) {
  const std::size_t n = p.size();
  std::vector<double> radii(p.radius);
  double median = 0.0;
  if (n > 0) {
    // Lower median, so that one huge disk among two particles still counts as large.
    const std::size_t mid = (n - 1) / 2;
    std::nth_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(mid), radii.end());
    median = radii[mid];
  }
  is_large_.assign(n, 0);
  large_index_.clear();
  r_max_small_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool large =
        p.kind[i] == Kind::Projectile || p.radius[i] > kLargeRadiusRatio * median;
    is_large_[i] = large;
    if (large)
      large_index_.push_back(static_cast<std::uint32_t>(i));
    else
      r_max_small_ = std::max(r_max_small_, p.radius[i]);
  }
  if (r_max_small_ == 0.0) r_max_small_ = median > 0.0 ? median : 0.5;
}

void NeighbourList::bin(const Particles& p, const Box& box) {
  const std::size_t n = p.size();
  const double cell = 2.0 * r_max_small_ + skin_;
  double ylo = 0.0, yhi = 0.0, xlo = 0.0, xhi = 0.0;
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (is_large_[i]) continue;
    if (!any) {
      ylo = yhi = p.y[i];
      xlo = xhi = p.x[i];
      any = true;
    }
    ylo = std::min(ylo, p.y[i]);
    yhi = std::max(yhi, p.y[i]);
    xlo = std::min(xlo, p.x[i]);
    xhi = std::max(xhi, p.x[i]);
  }
  Grid& g = grid_;
  if (box.periodic_x) {
    g.x0 = box.x_min;
    g.nx = std::max(1, static_cast<int>(std::floor(box.width / cell)));
    g.cw = box.width / g.nx;
  } else {
    g.x0 = xlo;
    g.nx = std::max(1, static_cast<int>(std::floor((xhi - xlo) / cell)) + 1);
    g.cw = cell;
  }
  g.y0 = ylo;
  g.ny = std::max(1, static_cast<int>(std::floor((yhi - ylo) / cell)) + 1);
  g.ch = cell;
  const std::size_t ncell = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  if (ncell > 50'000'000)
    throw std::runtime_error("neighbour grid would need " + std::to_string(ncell) +
                             " cells: particles are spread over an unreasonably large region");
  g.start.assign(ncell + 1, 0);
  std::vector<std::uint32_t> cell_of(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (is_large_[i]) continue;
    const auto c = static_cast<std::uint32_t>(g.row(p.y[i]) * g.nx + g.column(p.x[i]));
    cell_of[i] = c;
    ++g.start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) g.start[c + 1] += g.start[c];
  g.items.assign(g.start[ncell], 0);
  std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (is_large_[i]) continue;
    g.items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  stats_.cells = ncell;
  stats_.cell_size = cell;
}

std::vector<int> NeighbourList::neighbour_columns(int cx, const Box& box) const {
  std::vector<int> cols;
  for (int d = -1; d <= 1; ++d) {
    int c = cx + d;
    if (box.periodic_x) {
      c = (c + grid_.nx) % grid_.nx;
    } else if (c < 0 || c >= grid_.nx) {
      continue;
    }
    if (std::find(cols.begin(), cols.end(), c) == cols.end()) cols.push_back(c);
  }
  return cols;
}

void NeighbourList::collect_row(const Particles& p, const Box& box, const std::uint8_t* frozen,
                                const std::vector<std::vector<int>>& stencil, std::uint32_t i,
                                std::vector<std::uint32_t>& partner, std::vector<std::uint32_t>& dormant) const {
  const auto still = [&](std::uint32_t k) { return p.inv_mass[k] == 0.0 || frozen[k] != 0; };
  const bool i_still = frozen && still(i);
  if (!is_large_[i]) {
    const std::size_t begin = partner.size();
    const std::size_t begin_dormant = dormant.size();
    const int cx = grid_.column(p.x[i]);
    const int cy = grid_.row(p.y[i]);
    for (int dy = -1; dy <= 1; ++dy) {
      const int r = cy + dy;
      if (r < 0 || r >= grid_.ny) continue;
      for (int c : stencil[static_cast<std::size_t>(cx)]) {
        const std::size_t cell =
            static_cast<std::size_t>(r) * static_cast<std::size_t>(grid_.nx) + static_cast<std::size_t>(c);
        for (std::uint32_t k = grid_.start[cell]; k < grid_.start[cell + 1]; ++k) {
          const std::uint32_t j = grid_.items[k];
          if (j <= i || both_immobile(p, i, j)) continue;
          const double dx = box.wrap_dx(p.x[i] - p.x[j]);
          const double dyy = p.y[i] - p.y[j];
          if (dx * dx + dyy * dyy >= squared_gap_limit(p, i, j, skin_)) continue;
          (i_still && still(j) ? dormant : partner).push_back(j);
        }
      }
    }
    sort_row(partner, begin);
    sort_row(dormant, begin_dormant);
  } else if (p.kind[i] != Kind::Projectile) {
    // A large grain is a grain: its pairs are grain pairs, under the grain
    // law, found by scanning the cells under its footprint (the small
    // grains never see it, as it is not binned, so its row lists them all)
    // and its large non-projectile neighbours after it. A projectile's
    // pairs are build_large_rows'.
    std::vector<std::uint32_t> near;
    scan_footprint(p, box, i, near);
    const auto a = static_cast<std::size_t>(std::lower_bound(large_index_.begin(), large_index_.end(), i) -
                                            large_index_.begin());
    large_pairs_of(p, box, large_index_, a, skin_,
                   [&](std::size_t b, std::uint32_t M) { return p.kind[M] != Kind::Projectile && b > a; }, near);
    std::sort(near.begin(), near.end());
    for (const std::uint32_t j : near) (i_still && still(j) ? dormant : partner).push_back(j);
  }
}

void NeighbourList::build_grain_rows(const Particles& p, const Box& box, const std::uint8_t* frozen) {
  const std::size_t n = p.size();
  // Column stencils are the same for every particle of a column: compute once.
  std::vector<std::vector<int>> stencil(static_cast<std::size_t>(grid_.nx));
  for (int c = 0; c < grid_.nx; ++c) stencil[static_cast<std::size_t>(c)] = neighbour_columns(c, box);
  // Each thread collects the rows of a contiguous range of particles; the
  // ranges are joined in order, so the lists are the same for any count.
  struct Chunk {
    std::vector<std::uint32_t> partner, row_end, dormant, dormant_row, dormant_end;
  };
  const int chunks = static_cast<int>(
      std::clamp<std::size_t>(n / items_per_thread(), 1, static_cast<std::size_t>(std::max(threads_, 1))));
  std::vector<Chunk> part(static_cast<std::size_t>(chunks));
  parallel_for(chunks, static_cast<std::size_t>(chunks), 1, [&](std::size_t, std::size_t, int t) {
    Chunk& c = part[static_cast<std::size_t>(t)];
    const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(chunks);
    const std::size_t end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(chunks);
    c.partner.reserve(4 * (end - begin));
    c.row_end.reserve(end - begin);
    for (std::size_t ii = begin; ii < end; ++ii) {
      const auto i = static_cast<std::uint32_t>(ii);
      const std::size_t dormant_before = c.dormant.size();
      collect_row(p, box, frozen, stencil, i, c.partner, c.dormant);
      c.row_end.push_back(static_cast<std::uint32_t>(c.partner.size()));
      if (c.dormant.size() > dormant_before) {
        c.dormant_row.push_back(i);
        c.dormant_end.push_back(static_cast<std::uint32_t>(c.dormant.size()));
      }
    }
  });
  PairList& list = grains_;
  list.clear();
  dormant_.clear();
  list.row_particle.resize(n);
  for (std::size_t i = 0; i < n; ++i) list.row_particle[i] = static_cast<std::uint32_t>(i);
  list.row_start.reserve(n + 1);
  for (const Chunk& c : part) {
    const auto base = static_cast<std::uint32_t>(list.partner.size());
    for (const std::uint32_t e : c.row_end) list.row_start.push_back(base + e);
    list.partner.insert(list.partner.end(), c.partner.begin(), c.partner.end());
    const auto dormant_base = static_cast<std::uint32_t>(dormant_.partner.size());
    dormant_.row_particle.insert(dormant_.row_particle.end(), c.dormant_row.begin(), c.dormant_row.end());
    for (const std::uint32_t e : c.dormant_end) dormant_.row_start.push_back(dormant_base + e);
    dormant_.partner.insert(dormant_.partner.end(), c.dormant.begin(), c.dormant.end());
  }
  list.history.assign(list.partner.size(), 0.0);
  dormant_.history.assign(dormant_.partner.size(), 0.0);
}

void NeighbourList::scan_footprint(const Particles& p, const Box& box, std::uint32_t L,
                                   std::vector<std::uint32_t>& out) const {
  if (box.periodic_x && box.width < 2.0 * (p.radius[L] + r_max_small_ + skin_))
    throw std::runtime_error("the periodic box (width " + std::to_string(box.width) +
                             ") is too narrow for a particle of radius " +
                             std::to_string(p.radius[L]) + ": it would touch its own image");
  const double reach = p.radius[L] + r_max_small_ + skin_;
  // Cells under the footprint only: the grid stays sized for grains.
  const int r0 = grid_.row(p.y[L] - reach), r1 = grid_.row(p.y[L] + reach);
  const bool below = p.y[L] + reach < grid_.y0;
  const bool above = p.y[L] - reach > grid_.y0 + grid_.ny * grid_.ch;
  if (below || above) return;
  std::vector<int> cols;
  const int c0 = static_cast<int>(std::floor((p.x[L] - reach - grid_.x0) / grid_.cw));
  const int c1 = static_cast<int>(std::floor((p.x[L] + reach - grid_.x0) / grid_.cw));
  if (box.periodic_x) {
    if (c1 - c0 + 1 >= grid_.nx) {
      for (int c = 0; c < grid_.nx; ++c) cols.push_back(c);
    } else {
      for (int c = c0; c <= c1; ++c) cols.push_back(((c % grid_.nx) + grid_.nx) % grid_.nx);
    }
  } else {
    for (int c = std::max(c0, 0); c <= std::min(c1, grid_.nx - 1); ++c) cols.push_back(c);
  }
  for (int r = r0; r <= r1; ++r) {
    for (int c : cols) {
      const std::size_t cell = static_cast<std::size_t>(r) * static_cast<std::size_t>(grid_.nx) +
                               static_cast<std::size_t>(c);
      for (std::uint32_t k = grid_.start[cell]; k < grid_.start[cell + 1]; ++k) {
        const std::uint32_t j = grid_.items[k];
        if (both_immobile(p, L, j)) continue;
        const double dx = box.wrap_dx(p.x[L] - p.x[j]);
        const double dy = p.y[L] - p.y[j];
        if (dx * dx + dy * dy < squared_gap_limit(p, L, j, skin_)) out.push_back(j);
      }
    }
  }
}


// The projectiles' rows: everything near a projectile, each projectile pair
// once (in the earlier projectile's row). Only these pairs take the
// projectile's law; a large grain is a grain (build_grain_rows).
void NeighbourList::build_large_rows(const Particles& p, const Box& box) {
  PairList& list = large_;
  list.clear();
  for (std::size_t a = 0; a < large_index_.size(); ++a) {
    const std::uint32_t L = large_index_[a];
    if (p.kind[L] != Kind::Projectile) continue;
    const std::size_t begin = list.partner.size();
    list.row_particle.push_back(L);
    scan_footprint(p, box, L, list.partner);
    large_pairs_of(p, box, large_index_, a, skin_,
                      [&](std::size_t b, std::uint32_t M) { return p.kind[M] != Kind::Projectile || b > a; },
                      list.partner);
    std::sort(list.partner.begin() + static_cast<std::ptrdiff_t>(begin), list.partner.end());
    list.row_start.push_back(static_cast<std::uint32_t>(list.partner.size()));
  }
  list.history.assign(list.partner.size(), 0.0);
}

std::vector<SpringMemory> NeighbourList::remember_springs(const Particles& p) const {
  std::vector<SpringMemory> memory;
  for (const PairList* list : {&grains_, &large_, &dormant_}) {
    for (std::size_t r = 0; r < list->rows(); ++r) {
      const std::uint32_t i = list->row_particle[r];
      for (std::uint32_t k = list->row_start[r]; k < list->row_start[r + 1]; ++k) {
        if (list->history[k] == 0.0) continue;
        const std::uint32_t a = p.id[i], b = p.id[list->partner[k]];
        memory.push_back({std::min(a, b), std::max(a, b), list->history[k]});
      }
    }
  }
  std::sort(memory.begin(), memory.end(), spring_order);
  return memory;
}

void NeighbourList::restore_springs(const Particles& p, PairList& list,
                                    const std::vector<SpringMemory>& memory) const {
  if (memory.empty()) return;
  parallel_for(threads_, list.rows(), items_per_thread(), [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t r = begin; r < end; ++r) {
      const std::uint32_t i = list.row_particle[r];
      for (std::uint32_t k = list.row_start[r]; k < list.row_start[r + 1]; ++k) {
        const std::uint32_t a0 = p.id[i], b0 = p.id[list.partner[k]];
        const SpringMemory key{std::min(a0, b0), std::max(a0, b0), 0.0};
        auto it = std::lower_bound(memory.begin(), memory.end(), key, spring_order);
        if (it != memory.end() && it->id_a == key.id_a && it->id_b == key.id_b) list.history[k] = it->xi;
      }
    }
  });
}

void NeighbourList::build_structure(const Particles& p, const Box& box, const std::uint8_t* frozen) {
  classify(p);
  bin(p, box);
  build_grain_rows(p, box, frozen);
  build_large_rows(p, box);
}

void NeighbourList::finish_build(const Particles& p) {
  x_ref_ = p.x;
  y_ref_ = p.y;
  ids_at_build_ = p.id;
  ++stats_.builds;
  ++generation_;
  stats_.grain_pairs = grains_.pairs();
  stats_.large_pairs = large_.pairs();
  stats_.dormant_pairs = dormant_.pairs();
}

void NeighbourList::build(const Particles& p, const Box& box,
                          const std::vector<SpringMemory>& memory, const std::uint8_t* frozen) {
  // Springs are keyed by stable id, so a rebuild after spatial reordering
  // finds them too.
  build_structure(p, box, frozen);
  restore_springs(p, grains_, memory);
  restore_springs(p, large_, memory);
  restore_springs(p, dormant_, memory);
  finish_build(p);
}

void NeighbourList::build(const Particles& p, const Box& box, const std::uint8_t* frozen) {
  const std::size_t before = ids_at_build_.size();
  const bool same_order = before <= p.size() && grains_.rows() == before &&
                          std::equal(ids_at_build_.begin(), ids_at_build_.end(), p.id.begin());
  if (!same_order) return build(p, box, remember_springs(p), frozen);
  PairList old_grains = std::move(grains_), old_dormant = std::move(dormant_), old_large = std::move(large_);
  build_structure(p, box, frozen);
  carry_springs(old_grains, old_dormant, old_large);
  finish_build(p);
}

namespace {
// ξ of the pair (row particle, j) in a sorted old row [k, end), advancing k past j; 0 if absent.
double spring_in_row(const PairList& old, std::uint32_t& k, std::uint32_t end, std::uint32_t j) {
  while (k < end && old.partner[k] < j) ++k;
  return k < end && old.partner[k] == j ? old.history[k] : 0.0;
}
}  // namespace

void NeighbourList::carry_springs(const PairList& old_grains, const PairList& old_dormant, const PairList& old_large) {
  // Where particle i's rows were: grain rows are every particle in order;
  // dormant and projectile rows only some.
  std::vector<std::int64_t> dormant_row(old_grains.rows(), -1);
  for (std::size_t r = 0; r < old_dormant.rows(); ++r) dormant_row[old_dormant.row_particle[r]] = static_cast<std::int64_t>(r);
  const std::size_t old_rows = old_grains.rows();
  // A pair is in one of the old per-step or dormant rows of its row particle.
  const auto carry = [&](PairList& list, std::size_t r) {
    const std::uint32_t i = list.row_particle[r];
    if (i >= old_rows) return;  // added since: no springs yet
    std::uint32_t a = old_grains.row_start[i], a_end = old_grains.row_start[i + 1];
    std::uint32_t b = 0, b_end = 0;
    if (dormant_row[i] >= 0) {
      b = old_dormant.row_start[static_cast<std::size_t>(dormant_row[i])];
      b_end = old_dormant.row_start[static_cast<std::size_t>(dormant_row[i]) + 1];
    }
    for (std::uint32_t k = list.row_start[r]; k < list.row_start[r + 1]; ++k) {
      const std::uint32_t j = list.partner[k];
      const double xi = spring_in_row(old_grains, a, a_end, j);
      list.history[k] = xi != 0.0 ? xi : spring_in_row(old_dormant, b, b_end, j);
    }
  };
  parallel_for(threads_, grains_.rows(), items_per_thread(), [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t r = begin; r < end; ++r) carry(grains_, r);
  });
  for (std::size_t r = 0; r < dormant_.rows(); ++r) carry(dormant_, r);
  // Projectile rows: a handful; find each one's old row.
  for (std::size_t r = 0; r < large_.rows(); ++r) {
    const std::uint32_t L = large_.row_particle[r];
    for (std::size_t q = 0; q < old_large.rows(); ++q) {
      if (old_large.row_particle[q] != L) continue;
      std::uint32_t a = old_large.row_start[q];
      for (std::uint32_t k = large_.row_start[r]; k < large_.row_start[r + 1]; ++k)
        large_.history[k] = spring_in_row(old_large, a, old_large.row_start[q + 1], large_.partner[k]);
    }
  }
}

void NeighbourList::reroute(const Particles& p, const std::uint8_t* frozen) {
  const auto still = [&](std::uint32_t k) { return p.inv_mass[k] == 0.0 || (frozen && frozen[k] != 0); };
  PairList grains, dormant;
  grains.row_particle.reserve(grains_.rows());
  grains.partner.reserve(grains_.pairs() + dormant_.pairs());
  grains.history.reserve(grains_.pairs() + dormant_.pairs());
  std::size_t d = 0;  // dormant rows are a subsequence of the grain rows (both ascending)
  for (std::size_t r = 0; r < grains_.rows(); ++r) {
    const std::uint32_t i = grains_.row_particle[r];
    const bool i_still = still(i);
    const std::size_t dormant_begin = dormant.partner.size();
    // Merge the two sorted partner runs of i, so rows stay sorted.
    std::uint32_t a = grains_.row_start[r], a_end = grains_.row_start[r + 1];
    std::uint32_t b = 0, b_end = 0;
    if (d < dormant_.rows() && dormant_.row_particle[d] == i) {
      b = dormant_.row_start[d];
      b_end = dormant_.row_start[d + 1];
      ++d;
    }
    while (a < a_end || b < b_end) {
      const bool take_a = b == b_end || (a < a_end && grains_.partner[a] < dormant_.partner[b]);
      const std::uint32_t j = take_a ? grains_.partner[a] : dormant_.partner[b];
      const double xi = take_a ? grains_.history[a++] : dormant_.history[b++];
      PairList& to = i_still && still(j) ? dormant : grains;
      to.partner.push_back(j);
      to.history.push_back(xi);
    }
    grains.row_particle.push_back(i);
    grains.row_start.push_back(static_cast<std::uint32_t>(grains.partner.size()));
    if (dormant.partner.size() > dormant_begin) {
      dormant.row_particle.push_back(i);
      dormant.row_start.push_back(static_cast<std::uint32_t>(dormant.partner.size()));
    }
  }
  grains_ = std::move(grains);
  dormant_ = std::move(dormant);
  ++generation_;
  stats_.grain_pairs = grains_.pairs();
  stats_.dormant_pairs = dormant_.pairs();
}

std::vector<std::uint32_t> NeighbourList::grid_order(const Particles& p, const Box& box) {
  classify(p);
  bin(p, box);
  std::vector<std::uint32_t> order(grid_.items);
  for (std::uint32_t L : large_index_) order.push_back(L);
  return order;
}

}  // namespace crater::sim
