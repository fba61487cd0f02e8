#pragma once
// What physics a scene switches on. Each contact-level effect is a template
// parameter of the force kernel (contact_kernel.hpp): a scene that leaves one
// off runs a kernel compiled without it, so it costs nothing per contact.
namespace crater::sim {

struct Effects {
  bool gravity = true;
  bool normal_damping = true;       // −γ_n m_eff v_n
  bool friction = true;             // Cundall–Strack spring −k_t ξ with Coulomb cap μ|F_n|
  bool tangential_damping = false;  // −γ_t m_eff v_t (only with friction)
  bool energy_ledger = false;       // per-channel dissipation and stored energy

  // The active region (active_region.hpp): grains at rest, far from any
  // motion, leave the step loop until a neighbour moves or their contact
  // force changes. With every threshold at zero nothing ever freezes and a
  // run is bit for bit the run without it.
  bool freeze_at_rest = false;
  // A free grain freezes when, at two successive checks, its speed
  // |v| + |ω| r and that of every neighbour within the skin (the ball
  // included) are below freeze_speed [sqrt(g d_g)].
  double freeze_speed = 1.0e-2;
  // It thaws, at the step it happens, when a neighbour moves faster than
  // thaw_speed [sqrt(g d_g)] or its total contact force has changed since it
  // froze by more than thaw_force_fraction of the contact forces it carried
  // (Σ k_n δ over its contacts, at least its weight m g).
  double thaw_speed = 2.0e-2;
  double thaw_force_fraction = 0.1;
  double freeze_check_interval = 0.05;  // time between freeze checks [sqrt(d_g/g)]
};

// Which compiled force kernel a scene runs: the contact-level effects it
// needs. `index()` numbers the 16 variants (friction 8, tangential damping
// 4, normal damping 2, ledger 1) for the tables of compiled kernels.
struct KernelChoice {
  bool friction = true;
  bool tangential_damping = false;  // only with friction
  bool normal_damping = true;
  bool ledger = false;

  static constexpr KernelChoice of(const Effects& e) {
    return {e.friction, e.friction && e.tangential_damping, e.normal_damping, e.energy_ledger};
  }
  static constexpr KernelChoice of_index(int i) {
    return {(i & 8) != 0, (i & 8) != 0 && (i & 4) != 0, (i & 2) != 0, (i & 1) != 0};
  }
  constexpr int index() const {
    return (friction ? 8 : 0) | (friction && tangential_damping ? 4 : 0) | (normal_damping ? 2 : 0) | (ledger ? 1 : 0);
  }
};

// Compile-time image of Effects for the kernel.
template <bool Friction, bool TangentialDamping, bool NormalDamping, bool Ledger>
struct KernelPolicy {
  static constexpr bool friction = Friction;
  static constexpr bool tangential_damping = Friction && TangentialDamping;
  static constexpr bool normal_damping = NormalDamping;
  static constexpr bool ledger = Ledger;
};

}  // namespace crater::sim
