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
