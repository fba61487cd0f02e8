#pragma once
// Verlet pairs in compressed rows: row r belongs to particle row_particle[r]
// and lists its partners partner[row_start[r] .. row_start[r+1]), sorted by
// index. history[k] is the Cundall-Strack tangential displacement ξ of pair k:
// a scalar along t = ẑ × n in 2D, so "rotating it with the contact" is exact.
// ξ is symmetric under swapping the pair (both n and v_rel flip sign).
#include <cstdint>
#include <vector>

namespace crater::sim {

struct PairList {
  std::vector<std::uint32_t> row_particle;
  std::vector<std::uint32_t> row_start{0};
  std::vector<std::uint32_t> partner;
  std::vector<double> history;

  std::size_t rows() const { return row_particle.size(); }
  std::size_t pairs() const { return partner.size(); }
  void clear() {
    row_particle.clear();
    row_start.assign(1, 0);
    partner.clear();
    history.clear();
  }
};

// One remembered tangential spring, keyed by the particles' stable ids so it
// survives rebuilds and spatial reordering.
struct SpringMemory {
  std::uint32_t id_a, id_b;  // id_a < id_b
  double xi;
};

// Springs are kept sorted by (id_a, id_b) so they can be found by binary search.
inline bool spring_order(const SpringMemory& u, const SpringMemory& v) {
  return u.id_a != v.id_a ? u.id_a < v.id_a : u.id_b < v.id_b;
}

}  // namespace crater::sim
