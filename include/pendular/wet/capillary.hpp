// pendular/wet/capillary.hpp -- capillary bonds: when a bridge forms and breaks, its
// force, and the liquid it moves between the spheres' films (constant volume) or a
// reservoir (constant suction).
//
// A caller keeps one state_type per pair and, each step, per pair at gap s:
//   if (!b.alive && contact && cap.may_form(b, false)) cap.form(b, Ri, Rj, s, liquid);
//   if (b.alive && s > b.s_rup) cap.rupture(b, Ri, Rj, liquid);
//   if (b.alive) f_c = cap.force(b, s, contact, liquid);
// where liquid refers to the two spheres' films and the reservoir counter
// (pair_liquid). Every path conserves films + bridges (- drawn from the reservoir)
// to round-off. Formation and rupture are rare; force() is the per-step kernel.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "../core/config.hpp"
#include "../core/validate.hpp"
#include "../force/concepts.hpp"
#include "model.hpp"

namespace pendular::wet {

// When a bond forms.
enum class bond_creation : unsigned char {
  at_contact,      // when the spheres touch (s <= 0)
  at_preparation   // every pair within the rupture distance when the run is prepared
                   // ([CoulombCohesion]), and afterwards at contact
};
// Whether a pair whose bridge broke may form a new one ([AgglomerateImpact]).
enum class reformation : unsigned char { reversible, irreversible };

// The liquid a bond formation or rupture may move: the films of the pair's two
// spheres, and the net volume drawn from the reservoir (constant suction).
template <class T>
struct pair_liquid {
  T& film_i;
  T& film_j;
  T& reservoir;
};


// Constant-volume bridges. Liquid: each particle carries a film volume; a forming
// bridge takes V = min(bridge_volume, film_i + film_j) from the two films in
// proportion to their content, and forms only if V >= min_fraction * bridge_volume;
// on rupture V returns to the films in proportion to the radii.
template <force::capillary_law Law>
struct capillary {
  static constexpr wet::role role = wet::role::capillary;
  static constexpr bool present = true;
  static constexpr bool suction_controlled = false;
  using law_type = Law;
  using scalar_type = typename Law::scalar_type;
  using T = scalar_type;
  // The flags come first: a stepper reads `alive` of every pair each step, and
  // placed next to the tangential spring it shares that cache line.
  struct state_type {
    std::uint8_t alive = 0;       // a bridge exists
    std::uint8_t broken = 0;      // a bridge of this pair broke once (irreversible rule)
    T V = T(0);                   // bridge volume
    T s_rup = T(0);               // rupture gap
    T f_overlap = T(0);           // the law's value for s < 0 (constant by force/conventions.hpp)
    typename Law::pair_type p{};  // the law's per-pair constants
  };
  Law law;
  T bridge_volume;
  bond_creation creation = bond_creation::at_contact;
  reformation reform = reformation::reversible;
  T min_fraction = T(0.01);

  capillary(Law l, T V, bond_creation c = bond_creation::at_contact, reformation r = reformation::reversible,
            T min_frac = T(0.01))
      : law(l), bridge_volume(V), creation(c), reform(r), min_fraction(min_frac) {
    validate::positive("bridge_volume", V);
    validate::in_range("min_fraction", min_frac, T(0), T(1), true);
  }

  // Rupture gap of a new bridge between spheres of radii a <= b (validated, host).
  T rupture_gap(T a, T b) const { return law.rupture_distance(law.pair(a, b, bridge_volume)); }

  // Validates (host, once) every bridge this model may form between spheres of radii
  // in [Rmin, Rmax], so that no formation refuses in mid-run: the law's domain is a
  // box in (R2/R1, V/R_ref^3) and V/R_ref^3 is largest for the full bridge between
  // two spheres of radius Rmin and smallest for the smallest bridge the films may
  // form, min_fraction * bridge_volume, between two of radius Rmax (R_ref = R_D, R1 or
  // R2 alike); the corners of the range are checked whether or not such pairs exist.
  // A refusal of the small end names min_fraction and the least value the law's range
  // allows (min_fraction = 0 lets bridges of any volume form, so it is refused by
  // every law).
  void check_radii(T Rmin, T Rmax) const {
    validate::positive("Rmin", Rmin);
    if (!(Rmax >= Rmin)) throw invalid_parameter("Rmax", double(Rmax), "[Rmin, inf) m");
    for (T a : {Rmin, Rmax})
      for (T c : {Rmin, Rmax})
        if (a <= c) (void)law.pair(a, c, bridge_volume);
    const T Vs = min_fraction * bridge_volume;
    const double least = law.domain().v_min * double(Rmax) * double(Rmax) * double(Rmax) / double(bridge_volume);
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "[%.6g, 1] for this law and these radii (the smallest bridge the films may form, min_fraction x "
                  "bridge_volume = %.6g m^3, between the largest spheres, R = %.6g m, ",
                  least, double(Vs), double(Rmax));
    if (!(Vs > T(0))) throw invalid_parameter("min_fraction", double(min_fraction), std::string(buf) + "has no volume)");
    try {
      for (T a : {Rmin, Rmax})
        for (T c : {Rmin, Rmax})
          if (a <= c) (void)law.pair(a, c, Vs);
    } catch (const invalid_parameter& e) {
      throw invalid_parameter("min_fraction", double(min_fraction), std::string(buf) + "is outside the law: " + e.what() + ")");
    }
  }

  bool may_form(const state_type& b, bool at_preparation) const noexcept {
    return !b.alive && (at_preparation || reform != reformation::irreversible || !b.broken);
  }
  // Forms a bridge if the films hold enough liquid; returns whether it formed.
  // Throws invalid_parameter if the pair lies outside the law's domain (a bridge
  // reduced by short films included; check_radii() refuses such a run at its start).
  // A bridge smaller than bridge_volume (films short of liquid) has a shorter
  // rupture distance: at gap s beyond it, none forms (a formation at preparation).
  bool form(state_type& b, T Ri, T Rj, T s, pair_liquid<T> liq) const {
    const T fi = liq.film_i, fj = liq.film_j;
    const T avail = fi + fj;
    const T V = std::min(bridge_volume, avail);
    if (!(V > T(0)) || V < min_fraction * bridge_volume) return false;
    const T a = std::min(Ri, Rj), c = std::max(Ri, Rj);
    const auto p = law.pair(a, c, V);  // the law's domain (law.domain()) holds for every bond
    if (s > law.rupture_distance(p)) return false;
    if (V == avail) {  // all the liquid goes into the bridge
      liq.film_i = T(0);
      liq.film_j = T(0);
    } else {
      const T ti = V * (fi / avail);
      liq.film_i = fi - ti;
      liq.film_j = fj - (V - ti);
      // round-off: keep the films non-negative and the total exact
      if (liq.film_j < T(0)) {
        liq.film_i += liq.film_j;
        liq.film_j = T(0);
      }
      if (liq.film_i < T(0)) {
        liq.film_j += liq.film_i;
        liq.film_i = T(0);
      }
    }
    b.p = p;
    b.V = V;
    b.s_rup = law.rupture_distance(b.p);
    b.f_overlap = law(b.p, -(a + c));  // any s < 0 gives the same value
    b.alive = 1;
    return true;
  }
  // The bridge breaks: its liquid goes back to the films in proportion to the radii.
  void rupture(state_type& b, T Ri, T Rj, pair_liquid<T> liq) const noexcept {
    const T wi = Ri / (Ri + Rj);
    const T back_i = b.V * wi;
    liq.film_i += back_i;
    liq.film_j += b.V - back_i;
    b.V = T(0);
    b.alive = 0;
    b.broken = 1;
  }
  // The force of a live bridge at gap s (in overlap the cached contact value).
  PENDULAR_INLINE T force(state_type& b, T s, bool contact, T& /*reservoir*/) const noexcept {
    return contact ? b.f_overlap : law(b.p, s);
  }
  // The same without changing anything (records).
  T force_at(const state_type& b, T s) const noexcept { return law(b.p, s); }
};

// Constant-suction bridges ([CriticalStateDEM]): the suction S is held by a liquid
// reservoir, the bridge volume follows from the meniscus at each gap. Law: any
// suction law (force::suction_law: pair(R1, R2), evaluate(pair, s) -> {f, volume},
// rupture_distance(pair) the largest gap with a bridge). Liquid: bridges draw their
// volume from the reservoir (not from the films) and give it back as they shrink or
// break; the reservoir counter is the net amount drawn, so films + bridges - drawn
// is conserved.
template <force::suction_law Law>
struct capillary_suction {
  static constexpr wet::role role = wet::role::capillary;
  static constexpr bool present = true;
  static constexpr bool suction_controlled = true;
  using law_type = Law;
  using scalar_type = typename Law::scalar_type;
  using T = scalar_type;
  struct state_type {
    std::uint8_t alive = 0;
    std::uint8_t broken = 0;
    T V = T(0);          // current bridge volume (from the meniscus)
    T s_rup = T(0);      // the largest gap with a bridge
    T f_overlap = T(0);  // force for s < 0
    T V_overlap = T(0);  // volume for s <= 0
    typename Law::pair_type p{};
  };
  Law law;
  bond_creation creation = bond_creation::at_contact;
  reformation reform = reformation::reversible;
  explicit capillary_suction(Law l, bond_creation c = bond_creation::at_contact,
                             reformation r = reformation::reversible)
      : law(l), creation(c), reform(r) {}

  T rupture_gap(T a, T b) const { return law.rupture_distance(law.pair(a, b)); }

  bool may_form(const state_type& b, bool at_preparation) const noexcept {
    return !b.alive && (at_preparation || reform != reformation::irreversible || !b.broken);
  }
  bool form(state_type& b, T Ri, T Rj, T s, pair_liquid<T> liq) const {
    const T a = std::min(Ri, Rj), c = std::max(Ri, Rj);
    b.p = law.pair(a, c);
    b.s_rup = law.rupture_distance(b.p);
    const auto ov = law.evaluate(b.p, -(a + c));
    b.f_overlap = ov.f;
    b.V_overlap = ov.volume;
    b.V = s <= T(0) ? b.V_overlap : law.evaluate(b.p, s).volume;
    liq.reservoir += b.V;
    b.alive = 1;
    return true;
  }
  void rupture(state_type& b, T /*Ri*/, T /*Rj*/, pair_liquid<T> liq) const noexcept {  // back to the reservoir
    liq.reservoir -= b.V;
    b.V = T(0);
    b.alive = 0;
    b.broken = 1;
  }
  // The force at gap s; the volume follows the meniscus, the reservoir the volume.
  PENDULAR_INLINE T force(state_type& b, T s, bool contact, T& reservoir) const noexcept {
    T Vn = b.V_overlap, f;
    if (contact) {
      f = b.f_overlap;
    } else {
      const auto ev = law.evaluate(b.p, s);
      f = ev.f;
      Vn = ev.volume;
    }
    reservoir += Vn - b.V;
    b.V = Vn;
    return f;
  }
  T force_at(const state_type& b, T s) const noexcept { return law(b.p, s); }
};

}  // namespace pendular::wet
