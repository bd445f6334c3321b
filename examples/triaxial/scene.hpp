// examples/triaxial/scene.hpp -- the triaxial test to the critical state of
// seed 002 ("A DEM investigation of water bridged granular materials at the
// critical state"), built on the public dem/ API.
//
// Scene (seed 002 Sec. 2): a cubic RVE of spheres with diameters uniform in
// [d_min, d_max] (seed: 18-22 um), bounded by six smooth rigid planes; Hertz-Mindlin
// contacts (seed: E = 70 GPa, nu = 0.25, restitution 0.2, rho = 2500 kg/m^3),
// friction mu = 0.5 between spheres, none with the walls (smooth). Dry isotropic
// consolidation by six servo walls to the confining stress sigma_3; then (wet
// case) constant-suction bridges on every pair within the rupture distance (seed
// 002 Eqs. 1-2, toroidal meniscus by default) and re-equilibration at the same
// total boundary stress (seed Sec. 2.2); then axial compression by the two z
// walls at constant speed with the four lateral walls servo-controlled at sigma_3
// (conventional triaxial path, Sec. 2.3).
// Measured at each output row:
//   q = sigma_1 - sigma_3, p = (sigma_1 + sigma_2 + sigma_3)/3 from the wall
//   forces (Eqs. 3-4; compression positive, the seed's sign); the capillary stress
//   from the Love-Weber sum over the bridges (Eq. 9; there are no bridges with the
//   walls, so this sum is complete) and p_cont = p - p_cap, q_cont = q - q_cap;
//   e, S_r (bridge volume / void volume), omega_s, omega_w (2 C / N), the
//   anisotropies dD^s, dG^sf, dD^sG^sf, dD^w (Eqs. 18-24, homogenize/sff.hpp) and the
//   unbalanced force ratio <|F_i|> / <|f_c|> (seed Sec. 2.3: kept below 0.01 there).
// Bridge law: force::gorge_table<T> (pendular/force/capillary/gorge_table.hpp)
//   interpolates a force::gorge law (toroidal or exact meniscus) tabulated once on a
//   grid of (R1, R2, s / s_max) spanning the packing's radii: bilinear in the radii,
//   linear in the gap. Its error against the direct law is checked in
//   tests/unit/capillary_gorge_table.cpp and reported in docs/examples/triaxial.md.
// Validity: quasi-static (inertial number I = eps_dot d sqrt(rho / sigma_3) << 1),
//   pendular regime (constant suction, bridges independent), radii inside the table.
// Sign: forces follow force/conventions.hpp (capillary f <= 0); stresses are
//   compression positive, so p_cap <= 0 and p_cont >= p.
// Walls: a dem::servo_box (pendular/dem/servo_box.hpp); its stresses and dimensions
//   give q, p, e. Progress: triaxial_config::progress, called with a
//   triaxial_progress (examples/triaxial/main.cpp prints it); the scene prints nothing.
// Not library: an example scene (namespace triaxial_scene), included by
//   examples/triaxial/main.cpp and the tests through the include directory examples/.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include <pendular/core/error.hpp>
#include <pendular/core/validate.hpp>
#include <pendular/force/capillary/gorge.hpp>
#include <pendular/force/capillary/gorge_table.hpp>
#include <pendular/force/contact/hertz.hpp>
#include <pendular/homogenize/homogenizer.hpp>
#include <pendular/homogenize/state.hpp>
#include <pendular/dem/effects.hpp>
#include <pendular/dem/homogenize.hpp>
#include <pendular/dem/model.hpp>
#include <pendular/dem/servo_box.hpp>
#include <pendular/dem/simulation.hpp>

namespace triaxial_scene {

using namespace pendular;
using namespace pendular::dem;

struct triaxial_row;

// What the scene reports while it runs (triaxial_config::progress; the example
// prints it): after every 500 servo steps of a consolidation or equilibration, after
// every output row of the shear, and once at the end of each stage (done = true).
struct triaxial_progress {
  enum class stage : unsigned char { consolidation, equilibration, shear };
  stage what = stage::consolidation;
  bool done = false;
  std::uint64_t steps = 0;           // servo stages: steps run so far
  double sigma[3] = {0, 0, 0};       // servo stages: wall stresses [Pa]
  double unbalanced = 0;             // servo stages: unbalanced force ratio
  const triaxial_row* row = nullptr;  // shear: the row just measured
  int row_index = 0, rows = 0;       // shear: its index, the number of rows
  double seconds = 0;                // shear: wall time since the shear began [s]
};
inline const char* to_string(triaxial_progress::stage s) noexcept {
  return s == triaxial_progress::stage::consolidation ? "consolidation"
         : s == triaxial_progress::stage::equilibration ? "equilibration"
                                                         : "shear";
}

// ---- configuration and output ----------------------------------------------
struct triaxial_config {
  std::size_t n = 2000;                   // spheres
  double d_min = 18e-6, d_max = 22e-6;    // seed 002: uniform 0.018-0.022 mm
  double rho = 2500;                      // kg/m^3 (seed)
  double E = 0.1e9;                       // Pa; seed 70 GPa, softened 700x (docs)
  double nu = 0.25, restitution = 0.2;    // seed
  double mu = 0.5;                        // seed
  double mu_prep = 0.1;                   // friction during the dry consolidation (denser start)
  double mu_wall = 0;                     // seed: "smooth rigid wall boundaries"
  // what the Coulomb limit mu N counts between spheres in the wet shear
  // (wet/friction.hpp); the library default counts the capillary pull. The seed does
  // not state its rule (Hertz-Mindlin with the bridge force added, Sec. 2.1).
  friction_limit limit = friction_limit::contact_capillary_viscous;
  double confining = 10e3;                // sigma_3, Pa
  double suction = 0;                     // Pa; 0 = dry
  double gamma = 0.073, theta = 0;        // seed: T = 0.073 N/m, theta = 0
  force::meniscus_model meniscus = force::meniscus_model::toroidal;
  double strain_max = 0.4;                // axial strain at the end (seed: 0.4)
  double inertial = 1e-3;                 // I = eps_dot d_mean sqrt(rho / sigma_3)
  double dt_safety = 0.35;                // dt <= dt_safety * Rayleigh step (one pair) ...
  double dt_network = 0.7;                // ... and <= dt_network * network_time_step() of the
                                          // packing, re-checked every 500 steps (the packed,
                                          // loaded sample's rotations set the limit, docs/dem.md)
  std::uint32_t seed = 2;
  int rows = 120;                         // output rows during shear
  double consolidation_tol = 0.02;        // |sigma - sigma_3| / sigma_3 on every wall
  std::function<void(const triaxial_progress&)> progress;  // empty: silent
};

struct triaxial_row {
  double strain = 0, eps_v = 0;            // axial strain eps_1, volumetric strain
  double q = 0, p = 0, p_cont = 0, q_cont = 0, p_cap = 0, q_cap = 0;
  double sigma1 = 0, sigma3 = 0;
  double e = 0, S_r = 0;
  double Z_s = 0, Z_w = 0;
  double dDs = 0, dG = 0, dDsG = 0, dDw = 0;
  double M_s_sff = 0, M_w_sff = 0;         // Eqs. 20, 21 from the anisotropies
  double f_cont0 = 0, f_cap0 = 0;          // mean contact / capillary force, tr K (sff.hpp) [N]
  double f_cap_max = 0;                    // largest capillary force in the sample [N]
  double unbalanced = 0;
};

struct triaxial_summary {
  double dt = 0, dt_end = 0, strain_rate = 0, inertial = 0;  // step at the start / end of shear
  double e0 = 0, p0 = 0;                   // after consolidation (and wetting)
  double S_r0 = 0;
  // critical state: means over the last third of the strain
  double q = 0, p = 0, p_cont = 0, q_cont = 0, e = 0, S_r = 0, Z_s = 0, Z_w = 0;
  double M = 0;                            // q / p
  double dDs = 0, dG = 0, dDsG = 0, dDw = 0, M_s_sff = 0, M_w_sff = 0;
  double f_cont0 = 0, f_cap0 = 0, f_cap_max = 0;  // N
  double uf_mean = 0, uf_max = 0;          // unbalanced force ratio during shear
  std::uint64_t steps = 0;
};

struct triaxial_packing {
  std::vector<double> x, y, z, R;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  double dt = 0;  // time step at the end of consolidation (0: not known)
};

namespace detail {

using hm = force::hertz_mindlin<double>;
using dry_model = model<hm, friction<double>>;
using wet_model = model<hm, friction<double>, capillary_suction<force::gorge_table<double>>>;

inline hm contact_law(const triaxial_config& c) { return hm(c.E, c.nu, c.restitution); }

// The six walls (dem::servo_box): face 2a the low side (normal +e_a), 2a+1 the high side.
template <class Sim>
servo_box add_box_walls(Sim& sim, const double lo[3], const double hi[3]) {
  return servo_box::add_to(sim, lo, hi);
}
// Servo gain for a wall of area A at the confining stress (dem::servo_box::stable_gain):
// K, C are the stiffness and damping of the wall's contacts, Hertz at the load
// sigma_3 d^2 per contact, A / d^2 contacts. The dashpots matter most: with e = 0.2, C
// is ~3 K dt, and a gain set from K alone makes the wall chatter at period 2.
inline double servo_gain(const triaxial_config& c, double A, double dt, double v_max) {
  const double d = 0.5 * (c.d_min + c.d_max), R = 0.5 * d;
  const double m = c.rho * M_PI / 6.0 * d * d * d;
  const double f = c.confining * d * d;  // load per wall contact
  const auto law = contact_law(c).against_wall();
  const auto pc = law.pair_unchecked(R, m);
  const double delta = std::pow(f / pc.kH, 2.0 / 3.0);
  const double n = A / (d * d);
  const double K = n * law.stiffness(pc, delta), C = n * -law(pc, delta, 1.0).damping;
  return servo_box::stable_gain(c.confining, A, v_max, K, C, dt);
}
// Face widx under the servo at stress sig, with integral action (no steady lag behind
// the dilation, walls.hpp).
template <class Sim>
void set_servo(Sim& sim, const servo_box& bx, int widx, const triaxial_config& c, double sig, double v_max) {
  const double gain = servo_gain(c, bx.face_area(sim, widx / 2), sim.dt(), v_max);
  bx.set_servo(sim, widx, sig, gain, v_max, 2000 * sim.dt());
}
template <class Sim>
double unbalanced_ratio(const Sim& sim, const std::vector<homogenize::interaction<double>>& recs) {
  const auto& p = sim.spheres();
  double res = 0, fsum = 0;
  std::size_t nf = 0;
  for (std::size_t i = 0; i < p.size(); ++i) res += std::sqrt(p.fx[i] * p.fx[i] + p.fy[i] * p.fy[i] + p.fz[i] * p.fz[i]);
  for (const auto& r : recs) {
    double F[3], m2 = 0;
    for (int k = 0; k < 3; ++k) {
      F[k] = r.f_contact_n[k] + r.f_contact_t[k] + r.f_capillary[k] + r.f_viscous[k];
      m2 += F[k] * F[k];
    }
    if (m2 > 0) {
      fsum += std::sqrt(m2);
      ++nf;
    }
  }
  return nf > 0 && fsum > 0 ? (res / double(p.size())) / (fsum / double(nf)) : 0.0;
}
inline double solid_volume(const std::vector<double>& R) {
  double v = 0;
  for (double r : R) v += homogenize::sphere_volume(r);
  return v;
}

template <class Sim>
triaxial_row measure(const Sim& sim, const servo_box& bx, double Lz0, double V0) {
  triaxial_row row;
  const auto s = bx.stresses(sim);
  const auto L = bx.lengths(sim);
  const double V = bx.volume(sim);
  const auto& P = sim.spheres();
  const std::vector<double> R(P.R.begin(), P.R.end());
  const double Vs = solid_volume(R);
  const auto recs = homogenize_records(sim);
  homogenize::homogenizer<double> h(0);
  h.add_all(recs);
  homogenize::homogenize_options<double> o;
  o.volume = V;
  o.n_particles = P.size();
  const auto snap = h.result(o);
  const auto& cap = snap.stress.capillary;
  row.strain = (Lz0 - L[2]) / Lz0;
  row.eps_v = (V0 - V) / V0;
  row.sigma1 = s[2];
  row.sigma3 = 0.5 * (s[0] + s[1]);
  row.p = (s[0] + s[1] + s[2]) / 3;
  row.q = s[2] - row.sigma3;
  row.p_cap = cap.trace() / 3;
  row.q_cap = cap(2, 2) - 0.5 * (cap(0, 0) + cap(1, 1));
  row.p_cont = row.p - row.p_cap;
  row.q_cont = row.q - row.q_cap;
  row.e = (V - Vs) / Vs;
  row.S_r = snap.fabric.liquid_volume / (V - Vs);
  row.Z_s = snap.sff_tensor.omega_s;
  row.Z_w = snap.sff_tensor.omega_w;
  row.dDs = snap.sff_tensor.dDs;
  row.dG = snap.sff_tensor.dG;
  row.dDsG = snap.sff_tensor.dDsG;
  row.dDw = snap.sff_tensor.dDw;
  row.M_s_sff = snap.sff_tensor.M_s;
  row.M_w_sff = snap.sff_tensor.M_w;
  row.f_cont0 = snap.sff_tensor.f_cont0;
  row.f_cap0 = snap.sff_tensor.f_cap0;
  for (const auto& r : recs)
    row.f_cap_max = std::max(row.f_cap_max, std::sqrt(r.f_capillary[0] * r.f_capillary[0] +
                                                      r.f_capillary[1] * r.f_capillary[1] +
                                                      r.f_capillary[2] * r.f_capillary[2]));
  row.unbalanced = unbalanced_ratio(sim, recs);
  return row;
}

inline box<double> domain_of(const double lo[3], const double hi[3], double margin) {
  box<double> b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = lo[a] - margin;
    b.hi[a] = hi[a] + margin;
  }
  return b;
}

template <class Sim>
void add_spheres(Sim& sim, const triaxial_packing& pk, double rho) {
  const double v0[3] = {0, 0, 0};
  for (std::size_t i = 0; i < pk.R.size(); ++i) {
    const double x[3] = {pk.x[i], pk.y[i], pk.z[i]};
    sim.add_sphere(x, v0, pk.R[i], rho);
  }
}
template <class Sim>
triaxial_packing packing_of(const Sim& sim, const servo_box& bx) {
  triaxial_packing pk;
  const auto& P = sim.spheres();
  pk.x.assign(P.x.begin(), P.x.end());
  pk.y.assign(P.y.begin(), P.y.end());
  pk.z.assign(P.z.begin(), P.z.end());
  pk.R.assign(P.R.begin(), P.R.end());
  bx.bounds(sim, pk.lo, pk.hi);
  return pk;
}

// Runs servo steps on all six walls until every wall stress is within tol of sig and
// the unbalanced force ratio is below uf_tol (or max_steps). Returns the steps run.
// Keeps dt <= c.dt_network * network_time_step() (the estimate grows stricter as the
// packing is loaded). Returns the estimate.
template <class Sim>
double adapt_step(Sim& sim, const triaxial_config& c) {
  return sim.limit_time_step(c.dt_network);
}

template <class Sim>
std::uint64_t servo_all(Sim& sim, const servo_box& bx, const triaxial_config& c, double sig, double v_max, double tol, double uf_tol,
                        std::uint64_t min_steps, std::uint64_t max_steps, triaxial_progress::stage stage) {
  for (int w = 0; w < servo_box::faces; ++w) set_servo(sim, bx, w, c, sig, v_max);
  const std::uint64_t chunk = 500;
  std::uint64_t done = 0;
  while (done < max_steps) {
    sim.run(chunk);
    done += chunk;
    bx.update_areas(sim);
    adapt_step(sim, c);
    const auto s = bx.stresses(sim);
    const double err = bx.max_relative_error(sim, sig);
    const auto recs = homogenize_records(sim);
    const double uf = unbalanced_ratio(sim, recs);
    if (c.progress) {
      triaxial_progress ev;
      ev.what = stage;
      ev.steps = done;
      for (int a = 0; a < 3; ++a) ev.sigma[a] = s[std::size_t(a)];
      ev.unbalanced = uf;
      c.progress(ev);
    }
    if (done >= min_steps && err < tol && uf < uf_tol) break;
  }
  if (c.progress) {
    triaxial_progress ev;
    ev.what = stage;
    ev.done = true;
    ev.steps = done;
    c.progress(ev);
  }
  return done;
}

}  // namespace detail

inline double mean_diameter(const triaxial_config& c) { return 0.5 * (c.d_min + c.d_max); }
inline double time_step(const triaxial_config& c) {
  return c.dt_safety * detail::contact_law(c).rayleigh_time_step(0.5 * c.d_min, c.rho);
}
inline double strain_rate(const triaxial_config& c) {
  return c.inertial / (mean_diameter(c) * std::sqrt(c.rho / c.confining));
}

inline void check(const triaxial_config& c) {
  validate::in_range("n", static_cast<double>(c.n), 8.0, 1e7);
  validate::positive("d_min", c.d_min);
  validate::in_range("d_max", c.d_max, c.d_min, 1e300);
  validate::positive("rho", c.rho);
  validate::positive("E", c.E);
  validate::non_negative("mu", c.mu);
  validate::non_negative("mu_wall", c.mu_wall);
  validate::non_negative("mu_prep", c.mu_prep);
  validate::positive("confining", c.confining);
  validate::non_negative("suction", c.suction);
  validate::in_range("strain_max", c.strain_max, 0.0, 0.9);
  validate::in_range("inertial", c.inertial, 0.0, 0.5);
  validate::in_range("dt_safety", c.dt_safety, 0.0, 0.5, true);
  validate::in_range("dt_network", c.dt_network, 0.0, 1.0, true);
  validate::in_range("rows", c.rows, 2, 100000, true);
}

// Dry isotropic consolidation: spheres on a jittered cubic lattice (spacing 1.1 d_max)
// with random radii, six servo walls driven to sigma_3 (seed 002 prepares by radius
// expansion; the servo compaction gives a looser start, which the critical state
// forgets).
inline triaxial_packing consolidate(const triaxial_config& c) {
  check(c);
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int m = int(std::ceil(std::cbrt(double(c.n))));
  const double a = 1.1 * c.d_max;
  triaxial_packing pk;
  for (int k = 0; k < m && pk.R.size() < c.n; ++k)
    for (int j = 0; j < m && pk.R.size() < c.n; ++j)
      for (int i = 0; i < m && pk.R.size() < c.n; ++i) {
        const double jit = 0.04 * c.d_max;
        pk.x.push_back((i + 0.5) * a + jit * (U(rng) - 0.5));
        pk.y.push_back((j + 0.5) * a + jit * (U(rng) - 0.5));
        pk.z.push_back((k + 0.5) * a + jit * (U(rng) - 0.5));
        pk.R.push_back(0.5 * (c.d_min + (c.d_max - c.d_min) * U(rng)));
      }
  for (int d = 0; d < 3; ++d) {
    pk.lo[d] = 0;
    pk.hi[d] = m * a;
  }
  const double dt = time_step(c);
  const double L = m * a;
  simulation<detail::dry_model> sim(detail::dry_model(detail::contact_law(c), friction<double>(c.mu_prep))
                                        .with_wall_contact(detail::contact_law(c).against_wall())
                                        .with_wall_friction(friction<double>(c.mu_wall)),
                                    detail::domain_of(pk.lo, pk.hi, 0.3 * L), dt, 0.1 * c.d_min);
  detail::add_spheres(sim, pk, c.rho);
  const servo_box bx = detail::add_box_walls(sim, pk.lo, pk.hi);
  // wall speed: 4 times the shear strain rate times L (a few thousand steps to close the gaps)
  const double v_max = 4.0 * strain_rate(c) * L;
  detail::servo_all(sim, bx, c, c.confining, v_max, c.consolidation_tol, 1e300, 5000, 200000,
                    triaxial_progress::stage::consolidation);
  auto out = detail::packing_of(sim, bx);
  out.dt = sim.dt();
  return out;
}

// Wetting (if suction > 0) and triaxial shear of a consolidated packing. on_row is
// called with each output row (for CSV writing); returns the rows.
template <class OnRow>
std::vector<triaxial_row> shear(const triaxial_config& c, const triaxial_packing& pk, triaxial_summary& sum,
                                OnRow&& on_row) {
  check(c);
  const double dt = pk.dt > 0 ? std::min(time_step(c), pk.dt) : time_step(c);
  const double L = pk.hi[0] - pk.lo[0];
  const double eps_dot = strain_rate(c);
  sum.dt = dt;
  sum.strain_rate = eps_dot;
  sum.inertial = c.inertial;
  auto body = [&](auto& sim) {
    detail::add_spheres(sim, pk, c.rho);
    const servo_box bx = detail::add_box_walls(sim, pk.lo, pk.hi);
    const double v_lat = 4.0 * eps_dot * L;
    // wetting / re-equilibration at the same boundary stress
    detail::servo_all(sim, bx, c, c.confining, v_lat, c.consolidation_tol, 1e300, c.suction > 0 ? 10000 : 3000, 60000,
                      triaxial_progress::stage::equilibration);
    const double Lz0 = bx.lengths(sim)[2];
    const double V0 = bx.volume(sim);
    {
      const auto r0 = detail::measure(sim, bx, Lz0, V0);
      sum.e0 = r0.e;
      sum.p0 = r0.p;
      sum.S_r0 = r0.S_r;
    }
    // axial walls move at constant speed; lateral walls servo at sigma_3
    const double vz = 0.5 * eps_dot * Lz0;
    for (int side = 0; side < 2; ++side) bx.set_speed(sim, servo_box::face(2, side), vz);
    const double t_total = c.strain_max / eps_dot;
    const double t_sub = t_total / (4.0 * c.rows);  // four sub-chunks per output row
    std::vector<triaxial_row> rows;
    std::uint64_t steps = 0;
    const double t_start = sim.time();
    auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < c.rows; ++r) {
      // keep the lateral servo areas current and the step within the network estimate
      for (int q = 0; q < 4; ++q) {
        const double t_end = t_start + t_sub * double(4 * r + q + 1);
        const auto n = static_cast<std::uint64_t>(std::max(1.0, std::ceil((t_end - sim.time()) / sim.dt())));
        sim.run(n);
        steps += n;
        bx.update_areas(sim);
        detail::adapt_step(sim, c);
      }
      const auto row = detail::measure(sim, bx, Lz0, V0);
      rows.push_back(row);
      on_row(row);
      if (c.progress) {
        triaxial_progress ev;
        ev.what = triaxial_progress::stage::shear;
        ev.steps = steps;
        ev.row = &rows.back();
        ev.row_index = r;
        ev.rows = c.rows;
        ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        c.progress(ev);
      }
    }
    if (c.progress) {
      triaxial_progress ev;
      ev.what = triaxial_progress::stage::shear;
      ev.done = true;
      ev.steps = steps;
      ev.rows = c.rows;
      c.progress(ev);
    }
    sum.steps = steps;
    sum.dt_end = sim.dt();
    // critical state: mean over the last third of the strain
    std::size_t nlast = 0;
    double uf = 0;
    for (const auto& r : rows) {
      uf += r.unbalanced;
      sum.uf_max = std::max(sum.uf_max, r.unbalanced);
      if (r.strain < c.strain_max * 2.0 / 3.0) continue;
      ++nlast;
      sum.q += r.q;
      sum.p += r.p;
      sum.p_cont += r.p_cont;
      sum.q_cont += r.q_cont;
      sum.e += r.e;
      sum.S_r += r.S_r;
      sum.Z_s += r.Z_s;
      sum.Z_w += r.Z_w;
      sum.dDs += r.dDs;
      sum.dG += r.dG;
      sum.dDsG += r.dDsG;
      sum.dDw += r.dDw;
      sum.M_s_sff += r.M_s_sff;
      sum.M_w_sff += r.M_w_sff;
      sum.f_cont0 += r.f_cont0;
      sum.f_cap0 += r.f_cap0;
      sum.f_cap_max += r.f_cap_max;
    }
    sum.uf_mean = rows.empty() ? 0 : uf / double(rows.size());
    if (nlast > 0) {
      const double k = 1.0 / double(nlast);
      for (double* v : {&sum.q, &sum.p, &sum.p_cont, &sum.q_cont, &sum.e, &sum.S_r, &sum.Z_s, &sum.Z_w, &sum.dDs, &sum.dG,
                        &sum.dDsG, &sum.dDw, &sum.M_s_sff, &sum.M_w_sff, &sum.f_cont0, &sum.f_cap0, &sum.f_cap_max})
        *v *= k;
      sum.M = sum.p > 0 ? sum.q / sum.p : 0;
    }
    return rows;
  };
  const box<double> dom = detail::domain_of(pk.lo, pk.hi, 0.5 * L);
  const auto hmw = detail::contact_law(c).against_wall();
  if (c.suction > 0) {
    double Rmin = 1e300, Rmax = 0;
    for (double r : pk.R) {
      Rmin = std::min(Rmin, r);
      Rmax = std::max(Rmax, r);
    }
    const force::gorge<double> direct(c.gamma, c.theta, c.suction, c.meniscus);
    force::gorge_table<double> tab(direct, Rmin, Rmax);
    simulation<detail::wet_model> sim(
        detail::wet_model(detail::contact_law(c), friction<double>(c.mu, c.limit),
                          capillary_suction<force::gorge_table<double>>(tab, bond_creation::at_preparation))
            .with_wall_contact(hmw)
            .with_wall_friction(friction<double>(c.mu_wall)),
        dom, dt, 0.1 * c.d_min);
    return body(sim);
  }
  simulation<detail::dry_model> sim(detail::dry_model(detail::contact_law(c), friction<double>(c.mu))
                                        .with_wall_contact(hmw)
                                        .with_wall_friction(friction<double>(c.mu_wall)),
                                    dom, dt, 0.1 * c.d_min);
  return body(sim);
}

}  // namespace triaxial_scene
