// pendular/dem/simulation.hpp -- the stepper: builds a scene, checks the time step,
// and steps it, composing the parts below with the model's effects (wet/).
//
// Usage (scene -> model -> run):
//   dem::simulation<Model> sim(model, box, dt, skin);
//   sim.add_sphere(x, v, R, rho, film);  sim.add_wall(...);
//   sim.prepare();                        // checks dt, builds neighbours, bonds
//   sim.run(steps, every, [](const auto& s) { ... });   // callback every `every` steps
//
// Its parts, each in its own header:
//   state.hpp        all the data, plain
//   particles.hpp    spheres in structure-of-arrays storage
//   neighbours.hpp   cell list with a Verlet skin, pair state carried across rebuilds
//   integrator.hpp   velocity Verlet kicks and drift (forces at the half-step
//                    velocities, as LAMMPS does; spheres: I = (2/5) m R^2)
//   forces.hpp       the force loop over pairs and walls, through the effects
//   bonds.hpp        the capillary bond lifecycle's bookkeeping
//   time_step.hpp    critical step of a pair and of the contact network
//                    (eigensolvers.hpp: power iteration, Lanczos)
//   walls.hpp        plane walls, fixed, moving or servo-controlled
//   observe.hpp      interaction records, energies, liquid
// The physics of a wet contact is the effects' (wet/); an absent effect costs
// nothing (its state is empty and its code is compiled away).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "../core/error.hpp"
#include "../core/validate.hpp"
#include "forces.hpp"
#include "integrator.hpp"
#include "neighbours.hpp"
#include "observe.hpp"
#include "state.hpp"
#include "time_step.hpp"

namespace pendular::dem {

// Progress of a run, for a caller's progress display (simulation::run).
struct run_progress {
  std::uint64_t step = 0, steps = 0;  // steps done of this run, and its length
  double time = 0;                    // simulated time [s]
  double elapsed = 0;                 // wall-clock time of this run [s]
  double particle_steps_per_second = 0;
  double eta = 0;                     // estimated wall-clock time left [s]
};

// What the constructor finds questionable in a model (simulation::warnings()); each
// kind is also printed to stderr once per process, unless print_warnings(false).
//   undamped_gap_bridges: capillary bridges without a viscous effect. A bridged pair at
//     a gap s > 0 feels only the conservative capillary force (contact damping,
//     friction and rolling resistance act in contact only), so it oscillates without
//     loss and a loose wet packing never comes to rest.
enum class setup_warning : unsigned char { undamped_gap_bridges };

// What the warning says (printed after "pendular: warning: ").
inline const char* describe(setup_warning) noexcept {
  return "dem::simulation: the model has capillary bridges but no viscous effect: bridged pairs at a gap "
         "oscillate undamped (contact damping acts in contact only) and a loose wet packing never comes to rest; "
         "add dem::viscous<force::lubrication<>> (docs/dem.md, \"Damping of gap bridges\")";
}

namespace detail {
inline std::atomic<bool>& warnings_to_stderr() noexcept {
  static std::atomic<bool> on{true};
  return on;
}
inline void report(setup_warning w) {
  static std::atomic<bool> printed[1]{};
  if (warnings_to_stderr().load() && !printed[static_cast<int>(w)].exchange(true))
    std::fprintf(stderr, "pendular: warning: %s\n", describe(w));
}
}  // namespace detail

// Whether set-up warnings go to stderr (default true); simulation::warnings() lists them regardless.
inline void print_warnings(bool on) noexcept { detail::warnings_to_stderr().store(on); }

template <class Model>
class simulation {
 public:
  using model_type = Model;
  using T = typename Model::scalar_type;
  using pair_state = typename Model::pair_state;
  using wall_state = typename Model::wall_state;
  using wall_type = wall<T>;
  using time_step_method = dem::time_step_method;

  simulation(Model m, box<T> b, T dt, T skin) : S_(std::move(m), b, dt, skin) {
    S_.domain.check();
    validate::positive("dt", dt);
    validate::positive("skin", skin);
    if constexpr (Model::has_capillary && !Model::has_viscous) warn(setup_warning::undamped_gap_bridges);
  }

  // The set-up warnings of this simulation's model (see setup_warning).
  const std::vector<setup_warning>& warnings() const noexcept { return warnings_; }

  // ---- scene building ----
  std::uint32_t add_sphere(const T x[3], const T v[3], T R, T rho, T film = T(0)) {
    const std::uint32_t i = S_.p.add(x, v, R, rho, film);
    S_.prepared = false;
    return i;
  }
  std::size_t add_wall(const wall_type& w) {
    S_.walls.push_back(w);
    S_.prepared = false;
    return S_.walls.size() - 1;
  }
  void set_time_step_safety(T s) {
    validate::in_range("safety", s, T(0), T(1), true);
    S_.safety = s;
  }

  // Critical time step of one pair of the current particles and model
  // (dem/time_step.hpp).
  T critical_time_step() const { return detail::critical_time_step(S_); }

  // Stable time step of the current contact network (host, allocates; call it on a
  // packed state, e.g. after consolidation, and again when the load has changed).
  // In a packing a sphere's rotation is held by the tangential springs and dashpots
  // of all its contacts, and with an overlap-dependent stiffness (Hertz) the stiffest
  // mode belongs to the loaded packing, not to a pair (dem/time_step.hpp has the
  // criterion and the three methods; docs/dem.md their accuracy and cost).
  T network_time_step(time_step_method method = time_step_method::power_iteration, int iterations = 60) const {
    if (method != time_step_method::gershgorin)
      validate::in_range("iterations", iterations, 1, std::numeric_limits<int>::max(), true);
    return detail::network_time_step(S_, method, iterations);
  }

  // Checks the time step, sizes the neighbour search, builds pairs and bonds formed
  // at preparation. A capillary model's rupture distance is computed (and its law's
  // domain validated) for the largest and for every distinct radius with the largest,
  // and a constant-volume model's bridges from full to min_fraction of it.
  void prepare() {
    const T dtc = critical_time_step();
    if (S_.dt > S_.safety * dtc) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "(0, %.6g] s (critical time step %.6g s times safety %.3g)",
                    static_cast<double>(S_.safety * dtc), static_cast<double>(dtc), static_cast<double>(S_.safety));
      throw invalid_parameter("dt", static_cast<double>(S_.dt), buf);
    }
    const auto& p = S_.p;
    T Rmax = T(0);
    for (std::size_t i = 0; i < p.size(); ++i) Rmax = std::max(Rmax, p.R[i]);
    S_.s_rup_max = T(0);
    if constexpr (Model::has_capillary) {
      for (std::size_t i = 0; i < p.size(); ++i) {  // the largest rupture distance over radii
        if (i > 0 && p.R[i] == p.R[i - 1]) continue;
        S_.s_rup_max = std::max(S_.s_rup_max, detail::rupture_gap(S_, std::min(p.R[i], Rmax), Rmax));
      }
      // Every bridge the films may form, from the full one between the two smallest
      // spheres to min_fraction of it between the two largest, lies in the law's
      // domain (wet::capillary::check_radii), here rather than at a formation in mid-run.
      const auto& cap = S_.model.capillary;
      if constexpr (requires { cap.check_radii(T(1), T(1)); })
        if (p.size() > 0) {
          T Rmin = Rmax;
          for (std::size_t i = 0; i < p.size(); ++i) Rmin = std::min(Rmin, p.R[i]);
          cap.check_radii(Rmin, Rmax);
        }
    }
    if constexpr (Model::has_viscous && !Model::has_capillary)
      S_.s_rup_max = std::max(S_.s_rup_max, S_.model.viscous.range);
    S_.cutoff = T(2) * Rmax + S_.s_rup_max;
    for (int d = 0; d < 3; ++d)
      if (S_.domain.periodic[d] && S_.domain.length(d) < T(2) * (S_.cutoff + S_.skin))
        throw invalid_parameter("periodic box length", static_cast<double>(S_.domain.length(d)),
                                "[2 (cutoff + skin), inf) m along a periodic axis");
    S_.wall_st.assign(p.size() * S_.walls.size(), wall_state{});
    detail::build_neighbours(S_, nb_);
    check_network_time_step();
    if constexpr (Model::has_capillary) {
      if (S_.model.capillary.creation == bond_creation::at_preparation) {
        for (std::size_t k = 0; k < S_.pi.size(); ++k) {
          T n[3], r, s;
          S_.geometry(S_.pi[k], S_.pj[k], n, r, s);
          if (s <= detail::pair_rupture(S_, S_.pi[k], S_.pj[k]))
            detail::try_form(S_, S_.pi[k], S_.pj[k], S_.st[k].bond, s, true);
        }
      }
    }
    detail::compute_forces(S_, fs_);
    S_.prepared = true;
  }

  // Throws invalid_parameter when dt exceeds the network estimate of the current
  // contacts (network_time_step(), power iteration): prepare() calls it, and a scene
  // whose load grows should call it now and then (the packing's stiffest mode
  // stiffens with the overlaps). Nothing touching: nothing to check.
  void check_network_time_step() const { check_network_time_step(S_.dt); }
  void check_network_time_step(T dt) const {
    const T est = network_time_step();
    if (dt > est) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "(0, %.6g] s (stable step of the current contact network, translations and rotations; "
                    "see simulation::network_time_step)",
                    static_cast<double>(est));
      throw invalid_parameter("dt", static_cast<double>(dt), buf);
    }
  }
  // Changes the time step between steps (velocity Verlet restarts cleanly from any
  // step: each step is self-contained). Checked against the network estimate.
  // On a rejected step the old one stays.
  void set_time_step(T dt) {
    validate::positive("dt", dt);
    if (S_.prepared) check_network_time_step(dt);
    S_.dt = dt;
  }
  // Keeps the step within the network estimate with one estimate: when dt exceeds
  // trigger x network_time_step(), lowers it to fraction x that estimate
  // (0 < fraction <= trigger <= 1). Returns the estimate (for the caller's records).
  // Scenes whose load grows call it now and then (every few hundred steps).
  T limit_time_step(T fraction, T trigger) {
    validate::in_range("fraction", fraction, T(0), T(1), true);
    validate::in_range("trigger", trigger, fraction, T(1));
    const T est = network_time_step();
    if (S_.dt > trigger * est) S_.dt = fraction * est;
    return est;
  }
  T limit_time_step(T fraction) { return limit_time_step(fraction, fraction); }
  // The same without the network check, for stability studies (tests/stability/dem_time_step.cpp).
  void set_time_step_unchecked(T dt) {
    validate::positive("dt", dt);
    S_.dt = dt;
  }

  // ---- running ----
  void step() {
    if (!S_.prepared) prepare();
    const T h = T(0.5) * S_.dt;
    auto& p = S_.p;
    const std::size_t N = p.size();
    // half kick of the rotations, then half kick, drift and displacement check of the
    // translations in one pass: the operations of half_kick then the drift, so the same numbers
    detail::kick(N, h, p.inv_I.data(), p.tx.data(), p.ty.data(), p.tz.data(), p.wx.data(), p.wy.data(), p.wz.data());
    const T moved2 = detail::kick_drift(N, h, S_.dt, p.inv_m.data(), p.fx.data(), p.fy.data(), p.fz.data(),
                                        p.vx.data(), p.vy.data(), p.vz.data(), p.x.data(), p.y.data(), p.z.data(),
                                        S_.xref.data());
    for (auto& w : S_.walls) advance(w, S_.dt);
    if (moved2 > T(0.25) * S_.skin * S_.skin) detail::build_neighbours(S_, nb_);
    detail::compute_forces(S_, fs_);
    detail::kick(N, h, p.inv_m.data(), p.fx.data(), p.fy.data(), p.fz.data(), p.vx.data(), p.vy.data(), p.vz.data());
    detail::kick(N, h, p.inv_I.data(), p.tx.data(), p.ty.data(), p.tz.data(), p.wx.data(), p.wy.data(), p.wz.data());
    ++S_.step;
    S_.time += S_.dt;
  }

  // Runs `steps` steps; calls cb(*this) every `every` steps (0: never).
  template <class Callback>
  void run(std::uint64_t steps, std::uint64_t every, Callback&& cb) {
    run(steps, every, cb, [](const run_progress&) {}, 0.0);
  }
  // The same, and calls progress(run_progress) about every `progress_every_s`
  // seconds of wall-clock time (the library prints nothing; a program may).
  template <class Callback, class Progress>
  void run(std::uint64_t steps, std::uint64_t every, Callback&& cb, Progress&& progress, double progress_every_s) {
    if (!S_.prepared) prepare();
    const auto t0 = std::chrono::steady_clock::now();
    auto tl = t0;
    for (std::uint64_t k = 1; k <= steps; ++k) {
      step();
      if (every && k % every == 0) cb(static_cast<const simulation&>(*this));
      if (progress_every_s > 0 && ((k & 63u) == 0 || k == steps)) {
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - tl).count() > progress_every_s || k == steps) {
          tl = now;
          const double el = std::chrono::duration<double>(now - t0).count();
          progress(run_progress{k, steps, static_cast<double>(S_.time), el,
                                el > 0 ? double(k) * double(S_.p.size()) / el : 0.0,
                                el * double(steps - k) / double(k)});
        }
      }
    }
  }
  void run(std::uint64_t steps) {
    run(steps, 0, [](const simulation&) {});
  }
  // Runs until stop(*this) returns true (checked every `every` steps) or max_steps
  // steps have run; returns the number of steps run.
  template <class Stop>
  std::uint64_t run_until(Stop&& stop, std::uint64_t every, std::uint64_t max_steps) {
    validate::in_range("every", every, std::uint64_t(1), std::numeric_limits<std::uint64_t>::max(), true);
    if (!S_.prepared) prepare();
    std::uint64_t k = 0;
    while (k < max_steps) {
      step();
      ++k;
      if (k % every == 0 && stop(static_cast<const simulation&>(*this))) break;
    }
    return k;
  }

  // ---- observation ----
  const particles<T>& spheres() const noexcept { return S_.p; }
  particles<T>& spheres() noexcept { return S_.p; }  // for scene set-up between steps
  const std::vector<wall_type>& walls() const noexcept { return S_.walls; }
  std::vector<wall_type>& walls() noexcept { return S_.walls; }
  const Model& model() const noexcept { return S_.model; }
  const box<T>& domain() const noexcept { return S_.domain; }
  T dt() const noexcept { return S_.dt; }
  T time() const noexcept { return S_.time; }
  std::uint64_t step_count() const noexcept { return S_.step; }
  std::size_t pair_count() const noexcept { return S_.pi.size(); }
  std::uint64_t rebuild_count() const noexcept { return S_.counters[0]; }
  T cutoff() const noexcept { return S_.cutoff; }
  // Contacts (overlapping pairs, sphere-wall included) and bridges at the last force evaluation.
  std::size_t contact_count() const noexcept { return S_.n_contacts; }
  std::size_t pair_contact_count() const noexcept { return S_.n_pair_contacts; }
  std::size_t bridge_count() const noexcept { return S_.n_bridges; }
  std::uint64_t ruptures() const noexcept { return S_.n_ruptures; }
  std::uint64_t formations() const noexcept { return S_.n_formations; }

  // Total liquid: films plus bridges.
  T liquid_total() const noexcept { return detail::liquid_total(S_); }
  // Constant-suction bridges: net liquid drawn from the reservoir (0 otherwise).
  T liquid_from_reservoir() const noexcept { return S_.reservoir; }

  energy_ledger<T> ledger() const { return detail::ledger(S_); }

  // One record per pair in contact or bridged (sphere-wall contacts excluded).
  std::vector<interaction_record<T>> interactions() const { return detail::interactions(S_); }

  // Raw state, for checkpoints (dem/io.hpp) and tests.
  struct raw_state {
    std::vector<std::uint32_t>* pi;
    std::vector<std::uint32_t>* pj;
    std::vector<pair_state>* st;
    std::vector<wall_state>* wall_hist;
    std::vector<T>* xref;
    std::vector<std::uint64_t>* broken;
    energy_ledger<T>* acc;
    T* time;
    T* dt;
    std::uint64_t* step;
    std::uint64_t* counters;  // rebuilds, formations, ruptures
    T* cutoff;
    T* s_rup_max;
    T* reservoir;
    bool* prepared;
  };
  raw_state raw() noexcept {
    S_.active_stale = true;  // the caller may rewrite the pair states
    return {&S_.pi,   &S_.pj,   &S_.st,      &S_.wall_st,  &S_.xref,      &S_.broken,     &S_.acc,    &S_.time,
            &S_.dt,   &S_.step, S_.counters, &S_.cutoff,   &S_.s_rup_max, &S_.reservoir, &S_.prepared};
  }
  const std::vector<pair_state>& pair_states() const noexcept { return S_.st; }
  const std::vector<wall_state>& wall_states() const noexcept { return S_.wall_st; }
  std::pair<std::uint32_t, std::uint32_t> pair_at(std::size_t k) const noexcept { return {S_.pi[k], S_.pj[k]}; }
  // Evaluates the forces of the current state again. Like every force evaluation it
  // also advances the springs, bonds and ledger by one evaluation: call it once after
  // loading a checkpoint (the file holds the state before the next evaluation).
  void refresh_forces() { detail::compute_forces(S_, fs_); }

 private:
  void warn(setup_warning w) {
    warnings_.push_back(w);
    detail::report(w);
  }
  std::vector<setup_warning> warnings_;
  state<Model> S_;
  detail::neighbour_scratch<Model> nb_;
  detail::force_scratch<Model> fs_;
};

}  // namespace pendular::dem
