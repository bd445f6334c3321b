// examples/tensile_cohesion/scene.hpp -- seed 000's wet packing pulled apart:
// the tensile strength sigma_t of a wet polydisperse packing beside sigma_th (Eq. 6).
//
// Source: seed 000 (Richefeu, El Youssoufi, Peyroux & Radjai, "The Coulomb cohesion
//   of wet granular materials"): Soulie's capillary law (Eq. 1) on every pair within
//   the de-bonding distance (1 + theta/2) V^(1/3) at preparation, linear contacts,
//   Coulomb friction; sigma_th = (3/(4 pi)) s kappa phi z / <d> (Eq. 6), s of Eq. 7,
//   the stress of Eq. 3 split by the kind of each bond (contact bond / gap bridge).
// Scene (what this header builds; the seed sheared its sample, see the docs page):
//   1. N spheres, diameters uniform by number on [d_min, d_max], placed at random
//      (no overlap) in a fully periodic cube at phi = 0.3 with shrunk radii, then grown
//      (frictionless, dry, velocities quenched) to the final radii at phi_grow.
//      1b. The growth jams the packing (dry pressure of kPa, several f0 per contact, a
//      prestress that does not scale with gamma): positions and box are expanded
//      affinely by the mean overlap and quenched until the dry pressure is below
//      grow_pressure.
//   2. The cube is cut open along z: periodic in x and y, free along z. The spheres
//      within `glue` d_max of the bottom and top faces are glued to two rigid plates:
//      their inverse mass and inertia are set to zero through the public
//      simulation::spheres() arrays, so they move only with the velocity given to them
//      (the stepper forms no bridges with walls; glued spheres bond like any other).
//   3. Wet: Soulie bridges (volume V_b) on all pairs within the rupture distance at
//      preparation; the top plate is servo-controlled to zero force while the interior
//      velocities are quenched (static relaxation to a free-standing sample).
//   4. Pull: the top plate moves up at v_pull (the interior starts on the affine
//      velocity profile), the bottom plate is fixed. sigma = -F_z(top plate) / A,
//      tension positive, with the force from the bottom plate and the Love-Weber stress
//      (homogenize/stress.hpp, Eq. 3) of the middle slab as checks.
// Theory inputs measured on the packing at the start of the pull, in the middle slab:
//   phi (volume of the spheres whose centres lie in the slab / slab volume), z (bonds
//   per sphere, all bonds of the slab's spheres), <d> and s (theory/polydispersity.hpp,
//   all spheres), kappa = pi gamma (exp(B) + C) (Soulie, Eq. 1 at delta_n <= 0, B and C
//   from each bond's V_b / R2^3, averaged over the slab's bonds; seed 000 quotes
//   kappa ~ 0.4 N/m for glass and water).
// Time step: the smaller of dt_fraction x the critical step of the lightest pair and
//   dt_network_fraction x simulation::network_time_step() of the prepared sample (the
//   stiffest mode of the packing, rotations held by the tangential springs and dashpots
//   of all contacts: about 0.38 of the pair step here), re-estimated every
//   network_check_time during relaxation and loading and lowered if dt exceeds
//   dt_network_recheck x the estimate. The result records the estimates and dt.
// Shear route: run_shear consolidates at sigma_n and shears at constant sigma_n (PI
//   servo); the peak point is (sigma_n measured at the peak, tau_peak) because the servo
//   lags the dilation there; fit_yield_line gives mu and the intercept c.
//   shear_config::gravity > 0 (seed 000: "in the presence of gravity") puts gravity
//   along -z on every sphere from the bond attribution on (consolidation and shear; the
//   growth of step 1 stays without it); the plates' own weight is taken out of their
//   forces, and sigma_n is the mean of the two plates (the stress at mid-height).
// Capillary law (tensile_config::law): Soulie's fit (the seed's Eq. 1; refuses
//   R2/R1 > 4 and V/R2^3 > 1e-2, its fitted range) or the exact Young-Laplace bridge at
//   constant volume, tabulated (force/capillary/tabulated.hpp) over a box that
//   exact_table_domain() chooses from the configuration's radii and bridge volume.
//   Per bond the scene reports kappa = f0 / sqrt(R1 R2) (the seed's Eq. 2, sigma_th with
//   s and s = 1) and kappa_h = f0 / R_h, R_h = 2 R1 R2 / (R1 + R2), with the harmonic
//   factor s_h = <d>^3 / <d^3> (sigma_th_h; docs/theory.md, not in the seed): the exact
//   contact force follows R_h (Derjaguin), not sqrt(R1 R2), at wide size ratios.
// Validity: quasi-static pulling (v_pull H / (d sqrt(kn/m)) << 1, reported as the
//   inertial ratio), pendular bridges (Soulie's fit: V/R^3 <~ 1e-2), theta <~ 50 deg.
// Sign: the library's force convention (force/conventions.hpp); stresses here are
//   TENSION POSITIVE (the opposite of homogenize's default), strengths positive.
// Progress: tensile_config::progress, called with a tensile_progress
//   (examples/tensile_cohesion/main.cpp prints it); the scene prints nothing.
// Not library: an example scene (namespace tensile_scene), included by
//   examples/tensile_cohesion/main.cpp and the tests through the include directory examples/.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <span>
#include <type_traits>
#include <vector>

#include <pendular/core/error.hpp>
#include <pendular/core/math.hpp>
#include <pendular/core/validate.hpp>
#include <pendular/force/capillary/soulie.hpp>
#include <pendular/force/capillary/tabulated.hpp>
#include <pendular/force/contact/linear.hpp>
#include <pendular/homogenize/stress.hpp>
#include <pendular/theory/cohesion.hpp>
#include <pendular/theory/polydispersity.hpp>
#include <pendular/dem/effects.hpp>
#include <pendular/dem/homogenize.hpp>
#include <pendular/dem/model.hpp>
#include <pendular/dem/simulation.hpp>

namespace tensile_scene {

using namespace pendular;
using namespace pendular::dem;

// What the scene reports while it runs (tensile_config::progress; the example prints
// it): after every loading-curve point of a pull or a shear, and once at the end of
// each (done = true).
struct tensile_progress {
  enum class stage : unsigned char { pull, shear };
  stage what = stage::pull;
  bool done = false;
  double disp = 0, max_disp = 0, sigma = 0;  // pull: plate displacement [m], its end, plate stress [Pa]
  std::size_t bonds = 0;                     // pull: live bonds
  double sigma_n = 0, strain = 0, max_strain = 0, tau = 0;  // shear: target [Pa], strain, its end, tau [Pa]
};


// The capillary law of the wet bonds (see the header comment).
enum class law_kind : unsigned char { soulie, exact };

struct tensile_config {
  std::size_t n = 2000;           // spheres
  double d_mean = 1e-3;           // mean diameter [m]
  double size_ratio = 2.0;        // d_max / d_min (uniform by number)
  double phi_grow = 0.63;         // solid fraction reached by the dry growth
  double gamma = 0.072;           // surface tension [N/m] (water); 0: dry packing
  double theta = 0.0;             // contact angle [rad]
  double v_ratio = 1e-3;          // bridge volume V_b / (d_mean/2)^3
  double rho = 2500.0;            // density [kg/m^3] (glass)
  double kn = 1000.0;             // normal stiffness [N/m]
  double kt_ratio = 2.0 / 7.0;    // kt / kn
  double restitution = 0.3;       // normal and tangential (damping_kind::restitution)
  double mu = 0.5;                // Coulomb friction coefficient
  double dt_fraction = 0.3;       // dt <= this * critical time step of the lightest pair ...
  double dt_network_fraction = 0.7;  // ... and <= this * network_time_step() of the prepared
                                     // sample (0: the pair rule only); re-checked during loading
  double dt_network_recheck = 0.75;  // a re-check lowers dt to dt_network_fraction * estimate
                                     // once dt exceeds this * estimate
  double network_check_time = 1e-2;  // time between re-checks [s]
  double v_pull = 2e-3;           // top plate speed [m/s]
  double max_disp = 2.5e-4;       // stop after this plate displacement [m] ...
  double stop_fraction = 0.02;    // ... or once past the peak and sigma < this * peak
  double glue = 1.0;              // glued layer thickness in d_max
  std::size_t grow_steps = 20000; // dry growth
  double grow_pressure = 2.0;     // expand the grown packing until its dry pressure is below this [Pa] (0: off)
  double relax_time = 0.12;       // wet servo relaxation [s] (a time: the step depends on d_min)
  std::size_t record_every = 100; // steps between loading-curve points
  std::size_t homog_every = 5;    // Love-Weber slab stress every this many points
  unsigned seed = 1;
  law_kind law = law_kind::soulie;  // capillary law of the wet bonds
  // law_kind::exact: the table (exact_table()); empty: built for each run (seconds)
  std::shared_ptr<const force::capillary_table> table;
  std::function<void(const tensile_progress&)> progress;  // empty: silent
};

struct tensile_point {
  double disp = 0, strain = 0;              // top plate displacement [m], disp / H0
  double sigma_top = 0, sigma_bottom = 0;   // -F_z(top)/A, +F_z(bottom)/A [Pa], tension +
  bool has_slab = false;                    // the slab stress below was evaluated
  double slab_total = 0;                    // Love-Weber sigma_zz of the middle slab, tension +
  double slab_contact = 0;                  // ... its repulsive contact part (normal + friction)
  double slab_cap_contact_bonds = 0;        // ... capillary part of bridges at contact
  double slab_cap_gap_bonds = 0;            // ... capillary part of gap bridges
  std::size_t bonds = 0, ruptures = 0;
};

struct tensile_result {
  // packing (middle slab, start of the pull)
  std::size_t n = 0, n_glued = 0, n_slab = 0;
  double L = 0, H0 = 0, area = 0;
  double phi = 0, z = 0, gap_fraction = 0;   // z: bonds per sphere; gap bonds / all bonds
  double mean_d = 0, s = 1, kappa = 0, kappa_2pi = 0, V_b = 0, s_rup = 0;
  double s_h = 1, kappa_h = 0;               // <d>^3/<d^3>; f0 / R_h, mean over the slab's bonds
  double dt = 0, inertial_ratio = 0;         // dt: the step used (the last one, if lowered)
  double dt_pair = 0;                        // dt_fraction * critical step of the lightest pair
  double dt_net_prepared = 0;                // network_time_step() after prepare()
  double dt_net_start = 0;                   // ... after the relaxation (start of the loading)
  double dt_net_min = 0;                     // ... smallest over the re-checks (prepare to end)
  double dt_over_net_max = 0;                // largest dt / network_time_step() seen
  std::size_t dt_lowered = 0;                // re-checks that lowered dt
  double sigma_initial = 0;                  // residual plate stress after relaxation
  // theory
  double sigma_th = 0, sigma_th_s1 = 0;      // Eq. 6 with s and with s = 1
  double sigma_th_h = 0;                     // Eq. 6 with kappa_h and s_h (docs/theory.md)
  double sigma_eq5 = 0;                      // Eq. 5 summed over the slab's actual bonds
  // measurement
  double sigma_t = 0, disp_peak = 0, strain_peak = 0;
  double peak_total = 0, peak_contact = 0, peak_cap_contact = 0, peak_cap_gap = 0;  // slab at peak
  std::size_t bonds_start = 0, ruptures_end = 0, steps = 0;
  double seconds = 0;
  std::vector<tensile_point> curve;
};

namespace detail {

// Soulie's kappa = f(delta_n <= 0) / sqrt(R1 R2) = pi gamma (exp(B) + C), seed 000 Eq. 1,
// coefficients of Soulie et al. 2006 with v = V / R2^3 (R2 the larger radius).
inline double soulie_kappa(double gamma, double theta, double V, double R2) {
  const double L = std::log(V / (R2 * R2 * R2));
  const double B = (-0.148 * L - 0.96) * theta * theta - 0.0082 * L + 0.48;
  const double C = 0.0018 * L + 0.078;
  return math::pi<double> * gamma * (std::exp(B) + C);
}

inline double min_image(double a, double L) { return a - L * std::round(a / L); }

using lsd = force::linear_spring_dashpot<double>;
using dry_grow_model = model<lsd, no_friction, no_capillary, no_viscous, no_gravity>;
using wet_model = model<lsd, friction<double>, capillary<force::soulie<double>>, no_viscous, no_gravity>;
using dry_model = model<lsd, friction<double>, no_capillary, no_viscous, no_gravity>;
// the shear route under gravity (shear_config::gravity > 0)
using wet_model_g = model<lsd, friction<double>, capillary<force::soulie<double>>, no_viscous, gravity<double>>;
using dry_model_g = model<lsd, friction<double>, no_capillary, no_viscous, gravity<double>>;
// the exact law (law_kind::exact)
using exact_law = force::tabulated<double>;
using wet_model_x = model<lsd, friction<double>, capillary<exact_law>, no_viscous, no_gravity>;
using wet_model_xg = model<lsd, friction<double>, capillary<exact_law>, no_viscous, gravity<double>>;
// a bridge formed by films short of liquid holds down to this fraction of V_b (wet/capillary.hpp)
inline constexpr double min_bridge_fraction = 0.01;

// x rounded to two significant digits, down or up.
inline double round2(double x, bool up) {
  const double e = std::pow(10.0, std::floor(std::log10(x)) - 1);
  return (up ? std::ceil(x / e * (1 - 1e-12)) : std::floor(x / e * (1 + 1e-12))) * e;
}

// Step 1: a dense periodic packing of the final radii; returns positions (3 per sphere).
inline std::vector<double> grow_packing(const tensile_config& c, const std::vector<double>& R, double& L,
                                        double dt, double& dt_net_grown, double& p_grown, double& p_relieved) {
  const std::size_t N = R.size();
  double vs = 0;
  for (double r : R) vs += 4.0 / 3.0 * math::pi<double> * r * r * r;
  const double phi0 = std::min(0.3, 0.9 * c.phi_grow);
  const double lam0 = std::cbrt(phi0 * L * L * L / vs);
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> U(0.0, L);
  std::vector<double> X;
  X.reserve(3 * N);
  // random sequential addition, largest first
  std::vector<std::size_t> order(N);
  for (std::size_t i = 0; i < N; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return R[a] > R[b]; });
  std::vector<double> P(3 * N);
  std::vector<std::size_t> placed;
  for (std::size_t i : order) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > 100000) throw invalid_parameter("phi_grow", c.phi_grow, "a value the random placement can seed");
      const double x = U(rng), y = U(rng), z = U(rng);
      bool ok = true;
      for (std::size_t j : placed) {
        const double dx = min_image(x - P[3 * j], L), dy = min_image(y - P[3 * j + 1], L),
                     dz = min_image(z - P[3 * j + 2], L), rr = lam0 * (R[i] + R[j]);
        if (dx * dx + dy * dy + dz * dz < rr * rr) { ok = false; break; }
      }
      if (ok) {
        P[3 * i] = x; P[3 * i + 1] = y; P[3 * i + 2] = z;
        placed.push_back(i);
        break;
      }
    }
  }
  box<double> b;
  for (int d = 0; d < 3; ++d) { b.lo[d] = 0; b.hi[d] = L; b.periodic[d] = true; }
  dry_grow_model m(lsd(c.kn, 0.0, force::damping_kind::restitution, 0.1, 1.0));
  simulation<dry_grow_model> sim(m, b, dt, 0.05 * c.d_mean);
  const double v0[3] = {0, 0, 0};
  for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&P[3 * i], v0, R[i], c.rho);
  sim.prepare();  // sizes the neighbour search for the final radii
  auto& p = sim.spheres();
  const std::size_t chunk = 10;
  const std::size_t nchunks = std::max<std::size_t>(1, c.grow_steps / chunk);
  for (std::size_t k = 0; k <= nchunks + nchunks / 4; ++k) {
    const double lam = k >= nchunks ? 1.0 : lam0 + (1.0 - lam0) * double(k) / double(nchunks);
    for (std::size_t i = 0; i < N; ++i) {
      p.R[i] = lam * R[i];
      p.vx[i] = p.vy[i] = p.vz[i] = 0;
    }
    sim.refresh_forces();
    sim.run(chunk);
  }
  // Dry pressure (Love-Weber, contact forces) and mean overlap of the current state.
  auto pressure = [&](const simulation<dry_grow_model>& s, double Lc, double& mean_overlap) {
    double pr = 0, ov = 0;
    std::size_t nc = 0;
    for (const auto& r : s.interactions()) {
      if (r.gap >= 0) continue;
      const double l = std::sqrt(r.branch[0] * r.branch[0] + r.branch[1] * r.branch[1] + r.branch[2] * r.branch[2]);
      pr += r.f_contact_n * l;
      ov -= r.gap;
      ++nc;
    }
    mean_overlap = nc ? ov / double(nc) : 0.0;
    return pr / (3 * Lc * Lc * Lc);
  };
  auto wrap = [&](const simulation<dry_grow_model>& s, double Lc) {
    const auto& q = s.spheres();
    for (std::size_t i = 0; i < N; ++i) {
      P[3 * i] = q.x[i] - Lc * std::floor(q.x[i] / Lc);
      P[3 * i + 1] = q.y[i] - Lc * std::floor(q.y[i] / Lc);
      P[3 * i + 2] = q.z[i] - Lc * std::floor(q.z[i] / Lc);
    }
  };
  double ov = 0;
  p_grown = p_relieved = pressure(sim, L, ov);
  wrap(sim, L);
  dt_net_grown = sim.network_time_step();  // normal springs and dashpots only (frictionless)
  // Step 1b: growing to phi_grow can jam the packing with a dry pressure of kPa (contact
  // forces of several f0), a prestress that does not scale with gamma and that friction
  // would lock into the wet sample. Expand positions and box affinely by the mean overlap
  // and quench again, until the dry pressure is below grow_pressure.
  for (int it = 0; c.grow_pressure > 0 && p_relieved > c.grow_pressure && it < 20; ++it) {
    const double e = 1 + ov / c.d_mean;
    for (double& x : P) x *= e;
    L *= e;
    box<double> b2;
    for (int d = 0; d < 3; ++d) { b2.lo[d] = 0; b2.hi[d] = L; b2.periodic[d] = true; }
    simulation<dry_grow_model> s2(m, b2, dt, 0.05 * c.d_mean);
    for (std::size_t i = 0; i < N; ++i) s2.add_sphere(&P[3 * i], v0, R[i], c.rho);
    s2.prepare();
    auto& q = s2.spheres();
    for (int k = 0; k < 50; ++k) {
      for (std::size_t i = 0; i < N; ++i) q.vx[i] = q.vy[i] = q.vz[i] = 0;
      s2.run(chunk);
    }
    p_relieved = pressure(s2, L, ov);
    wrap(s2, L);
    dt_net_grown = s2.network_time_step();
  }
  return P;
}

}  // namespace detail

// The grown packing (step 1), shared by several runs of the same configuration.
struct packing {
  std::vector<double> D, P;  // diameters; positions (3 per sphere) in the periodic cube
  double L = 0, dt = 0, d_min = 0, d_max = 0;  // dt: the pair rule (dt_fraction * critical step)
  double dt_net_grown = 0;  // network_time_step() of the grown (dry, frictionless) packing
  double p_grown = 0;       // its dry pressure after the growth [Pa] ...
  double p_relieved = 0;    // ... and after the expansion to grow_pressure (step 1b)
};

inline void check_config(const tensile_config& c) {
  validate::positive("n", static_cast<double>(c.n));
  validate::positive("d_mean", c.d_mean);
  validate::in_range("size_ratio", c.size_ratio, 1.0, 10.0, true);
  validate::in_range("phi_grow", c.phi_grow, 0.3, 0.7, true);
  validate::non_negative("gamma", c.gamma);
  validate::positive("v_pull", c.v_pull);
  validate::positive("max_disp", c.max_disp);
  validate::in_range("glue", c.glue, 0.5, 3.0, true);
  validate::positive("v_ratio", c.v_ratio);
}

inline detail::lsd contact_law(const tensile_config& c) {
  return detail::lsd(c.kn, c.kt_ratio * c.kn, force::damping_kind::restitution, c.restitution, c.restitution);
}

// The exact law's table for a configuration: V/R1^3 (R1 the smaller radius) over every
// pair of radii in [d_min/2, d_max/2] and every bridge volume from min_bridge_fraction V_b
// to V_b, R2/R1 up to d_max/d_min (at least 1.5), the angle theta alone; the bounds are
// rounded outward to two significant digits, so every seed of a configuration shares one
// table. Refuses (invalid_parameter naming the option) a configuration whose bridges
// leave V/R1^3 in [1e-7, 0.1] (pendular bridges the exact solver resolves) or theta
// outside [0, 1.4] rad.
inline force::table_domain exact_table_domain(const tensile_config& c) {
  check_config(c);
  validate::in_range("theta", c.theta, 0.0, 1.4, true);
  const double d_min = 2.0 * c.d_mean / (1.0 + c.size_ratio), d_max = c.size_ratio * d_min;
  const double Vb = c.v_ratio * std::pow(c.d_mean / 2, 3);
  const double v_hi = Vb / std::pow(d_min / 2, 3), v_lo = detail::min_bridge_fraction * Vb / std::pow(d_max / 2, 3);
  char buf[200];
  if (v_hi > 0.1) {
    std::snprintf(buf, sizeof buf,
                  "a bridge volume with V_b/R_min^3 <= 0.1 for the exact law (here %.3g: the smallest spheres, "
                  "d_min = %.3g m, are not in the pendular range)", v_hi, d_min);
    throw invalid_parameter("vratio", c.v_ratio, buf);
  }
  if (v_lo < 1e-7) {
    std::snprintf(buf, sizeof buf,
                  "a bridge volume with %g V_b/R_max^3 >= 1e-7 for the exact law (here %.3g)",
                  detail::min_bridge_fraction, v_lo);
    throw invalid_parameter("vratio", c.v_ratio, buf);
  }
  force::table_domain d;
  d.v_min = detail::round2(v_lo, false);
  d.v_max = std::min(0.1, detail::round2(v_hi, true));
  d.r_max = std::max(1.5, detail::round2(c.size_ratio, true));
  d.theta_min = d.theta_max = c.theta;
  return d;
}
// Its size: about 3 volume nodes per decade, size-ratio nodes 0.1 apart in R1/R2, one
// angle (two equal nodes), the law's gap resolution.
inline force::table_size exact_table_size(const force::table_domain& d) {
  force::table_size n;
  n.n_v = std::max(5, int(std::ceil(3 * std::log10(d.v_max / d.v_min))) + 1);
  n.n_r = std::max(3, int(std::ceil((1 - 1 / d.r_max) / 0.1)) + 1);
  n.n_theta = 2;
  n.n_gap = detail::exact_law::gap_intervals;
  return n;
}
// The table of exact_table_domain(c): loaded from path if it holds that table, else built
// (seconds) and saved there (force::capillary_table::load_or_build: a file that holds
// another table or fails a check is refused and left as it is). path empty: built, not saved.
inline std::shared_ptr<const force::capillary_table> exact_table(const tensile_config& c, const std::string& path) {
  const auto d = exact_table_domain(c);
  const auto n = exact_table_size(d);
  return std::make_shared<const force::capillary_table>(path.empty() ? force::capillary_table::build(d, n)
                                                                     : force::capillary_table::load_or_build(path, d, n));
}
// A file name for that table (the domain and size in the name).
inline std::string exact_table_name(const tensile_config& c) {
  const auto d = exact_table_domain(c);
  const auto n = exact_table_size(d);
  char buf[200];
  std::snprintf(buf, sizeof buf, "capillary-table-v%.2g-%.2g-r%.2g-theta%.6g-%dx%dx%dx%d.bin", d.v_min, d.v_max,
                d.r_max, d.theta_min, n.n_v, n.n_r, n.n_theta, n.n_gap);
  return buf;
}

// Step 1. Diameters uniform by number on [d_min, d_max] with mean d_mean.
inline packing make_packing(const tensile_config& c) {
  check_config(c);
  packing pk;
  const std::size_t N = c.n;
  pk.d_min = 2.0 * c.d_mean / (1.0 + c.size_ratio);
  pk.d_max = c.size_ratio * pk.d_min;
  std::mt19937_64 rng(c.seed + 7919);
  std::uniform_real_distribution<double> Ud(pk.d_min, pk.d_max);
  pk.D.resize(N);
  std::vector<double> R(N);
  double vs = 0;
  for (std::size_t i = 0; i < N; ++i) {
    pk.D[i] = Ud(rng);
    R[i] = pk.D[i] / 2;
    vs += math::pi<double> / 6 * pk.D[i] * pk.D[i] * pk.D[i];
  }
  pk.L = std::cbrt(vs / c.phi_grow);
  {  // time step: a fraction of the critical step of the lightest pair
    box<double> b;
    for (int d = 0; d < 3; ++d) { b.hi[d] = pk.L; b.periodic[d] = true; }
    simulation<detail::dry_model> probe(detail::dry_model(contact_law(c), friction<double>(c.mu)), b, 1.0, 1.0);
    const double x0[3] = {0, 0, 0};
    probe.add_sphere(x0, x0, pk.d_min / 2, c.rho);
    pk.dt = c.dt_fraction * probe.critical_time_step();
  }
  pk.P = detail::grow_packing(c, R, pk.L, pk.dt, pk.dt_net_grown, pk.p_grown, pk.p_relieved);
  return pk;
}

namespace detail {

// What a loading stage sees of the prepared sample.
template <class Sim>
struct sample {
  Sim& sim;
  const tensile_config& cfg;
  tensile_result& res;
  std::vector<std::uint32_t> top, bot;
  std::vector<char> glued, in_slab;
  double A = 0, zb0 = 0, zt0 = 0, slab_lo = 0, slab_hi = 0, Vslab = 0;
  double g = 0;           // gravity along -z [m/s^2]: the plates' own weight is taken out of force()
  double next_check = 0;  // simulation time of the next time-step re-check
  // The network estimate of the stable step (simulation::network_time_step) changes as
  // contacts open and close: every cfg.network_check_time, re-estimate it, record it,
  // and lower dt to dt_network_fraction of it once dt exceeds dt_network_recheck of it.
  void recheck(bool now = false) {
    if (!now && sim.time() < next_check) return;
    next_check = sim.time() + cfg.network_check_time;
    const double dt_before = sim.dt();
    const double est = cfg.dt_network_fraction > 0
                           ? sim.limit_time_step(cfg.dt_network_fraction, cfg.dt_network_recheck)
                           : sim.network_time_step();
    res.dt_net_min = std::min(res.dt_net_min, est);
    res.dt_over_net_max = std::max(res.dt_over_net_max, dt_before / est);
    if (sim.dt() != dt_before) ++res.dt_lowered;
  }
  // the force the sample exerts on a glued group (its own weight removed)
  double force(const std::vector<std::uint32_t>& grp, int d) const {
    const auto& p = sim.spheres();
    const auto& f = d == 0 ? p.fx : (d == 1 ? p.fy : p.fz);
    double s = 0;
    if (d == 2 && g > 0)
      for (auto i : grp) s += f[i] + p.m[i] * g;
    else
      for (auto i : grp) s += f[i];
    return s;
  }
  void set_plate(const std::vector<std::uint32_t>& g, double vx, double vz) {
    auto& p = sim.spheres();
    for (auto i : g) {
      p.vx[i] = vx; p.vy[i] = 0; p.vz[i] = vz;
      p.wx[i] = p.wy[i] = p.wz[i] = 0;
    }
  }
  double mean(const std::vector<std::uint32_t>& g, int d) const {
    const auto& p = sim.spheres();
    const auto& x = d == 0 ? p.x : (d == 1 ? p.y : p.z);
    double s = 0;
    for (auto i : g) s += x[i];
    return g.empty() ? 0.0 : s / double(g.size());
  }
  // Love-Weber sigma_zz and sigma_xz of the slab, tension positive, split by bond kind.
  void slab_stress(tensile_point& q, double* sxz = nullptr) const {
    const auto& p = sim.spheres();
    homogenize::stress_accumulator<double> all, cb, gb;
    for (const auto& r : sim.interactions()) {
      const double zm = r.xi[2] + 0.5 * r.branch[2];
      if (zm < slab_lo || zm >= slab_hi) continue;
      const auto h = to_homogenize(r, p.R[r.i], p.R[r.j]);
      all.add(h);
      if (r.kind == interaction_kind::contact_and_bridge) cb.add(h);
      if (r.kind == interaction_kind::bridge) gb.add(h);
    }
    const auto ts = homogenize::stress_sign::tension_positive;
    const auto sa = all.result(Vslab, ts), sc = cb.result(Vslab, ts), sg = gb.result(Vslab, ts);
    q.has_slab = true;
    q.slab_total = sa.total(2, 2);
    q.slab_contact = sa.contact(2, 2);
    q.slab_cap_contact_bonds = sc.capillary(2, 2);
    q.slab_cap_gap_bonds = sg.capillary(2, 2);
    if (sxz) *sxz = -0.5 * (sa.total(0, 2) + sa.total(2, 0));
  }
};

// Steps 2-3: glue, wet (or dry) preparation, servo relaxation of the top plate to the
// compressive stress sigma_n (0: free-standing), packing measures; then fn(sample).
// g > 0: gravity g along -z on every sphere from the preparation of the bonds on
// (consolidation and loading); the growth of step 1 is always without gravity.
template <class Fn>
void with_sample(const tensile_config& c, const packing& pk, double sigma_n, tensile_result& res, Fn&& fn,
                 double g = 0) {
  check_config(c);
  validate::non_negative("sigma_n", sigma_n);
  validate::non_negative("gravity", g);
  const std::size_t N = c.n;
  if (pk.D.size() != N) throw invalid_parameter("packing size", double(pk.D.size()), "equal to n");
  res.n = N;
  res.L = pk.L;
  res.dt_pair = pk.dt;
  const auto mom = theory::sample_moments<double>(std::span<const double>(pk.D));
  res.mean_d = mom.m_one;
  res.s = theory::polydispersity_factor(mom);
  res.s_h = theory::polydispersity_factor_harmonic(mom);
  const bool wet = c.gamma > 0;
  const bool exact = c.law == law_kind::exact;
  std::shared_ptr<const force::capillary_table> table;
  if (wet && exact) table = c.table ? c.table : exact_table(c, "");
  // f0 of a bond under the exact law (contact value of the tabulated law)
  const auto exact_f0 = [&](double R1, double R2, double V) {
    const exact_law law(c.gamma, c.theta, table);
    return -law(law.pair(R1, R2, V), 0.0);
  };
  const double Vb = c.v_ratio * std::pow(c.d_mean / 2, 3);
  res.V_b = Vb;
  res.s_rup = wet ? (1 + 0.5 * c.theta) * std::cbrt(Vb) : 0.0;
  const double L = pk.L, dmax = pk.d_max;

  auto stage = [&](auto& sim) {
    using Sim = std::remove_reference_t<decltype(sim)>;
    sample<Sim> S{sim, c, res, {}, {}, std::vector<char>(N, 0), std::vector<char>(N, 0)};
    S.g = g;
    auto& p = sim.spheres();
    const double zb_cut = c.glue * dmax, zt_cut = L - c.glue * dmax;
    for (std::size_t i = 0; i < N; ++i) {
      if (pk.P[3 * i + 2] < zb_cut) S.bot.push_back(static_cast<std::uint32_t>(i));
      else if (pk.P[3 * i + 2] > zt_cut) S.top.push_back(static_cast<std::uint32_t>(i));
    }
    res.n_glued = S.top.size() + S.bot.size();
    for (auto i : S.top) S.glued[i] = 1;
    for (auto i : S.bot) S.glued[i] = 1;
    for (std::size_t i = 0; i < N; ++i)
      if (S.glued[i]) { p.inv_m[i] = 0; p.inv_I[i] = 0; }  // kinematic: moves only with its velocity
    S.A = L * L;
    res.area = S.A;
    sim.prepare();  // bonds on every pair within the rupture distance (seed 000)
    {  // the time step: the pair rule, capped by the network estimate of this sample
      const double est = sim.network_time_step();
      res.dt_net_prepared = res.dt_net_min = est;
      double dt = pk.dt;
      if (c.dt_network_fraction > 0) dt = std::min(dt, c.dt_network_fraction * est);
      sim.set_time_step(dt);
      res.dt_over_net_max = dt / est;
      S.next_check = sim.time() + c.network_check_time;
    }
    const double ks = c.kn * L / c.d_mean;  // rough axial stiffness of the sample
    const double gain = 1.0 / (2e-3 * ks);   // relaxation time ~ 2 ms
    const double vmax = 0.02;
    const std::size_t chunk = 20;
    const double t_relax_end = sim.time() + c.relax_time * (1 - 1e-9);
    while (sim.time() < t_relax_end) {
      S.recheck();
      const double v = std::clamp(gain * (S.force(S.top, 2) - sigma_n * S.A), -vmax, vmax);
      for (std::size_t i = 0; i < N; ++i)
        if (!S.glued[i]) { p.vx[i] = p.vy[i] = p.vz[i] = 0; p.wx[i] = p.wy[i] = p.wz[i] = 0; }
      S.set_plate(S.top, 0, v);
      S.set_plate(S.bot, 0, 0);
      sim.run(chunk);
    }
    S.set_plate(S.top, 0, 0);
    sim.refresh_forces();
    S.recheck(true);
    res.dt_net_start = sim.network_time_step();
    res.sigma_initial = -S.force(S.top, 2) / S.A;
    S.zb0 = S.mean(S.bot, 2);
    S.zt0 = S.mean(S.top, 2);
    double zlo = 1e300, zhi = -1e300;
    for (std::size_t i = 0; i < N; ++i)
      if (!S.glued[i]) { zlo = std::min(zlo, p.z[i]); zhi = std::max(zhi, p.z[i]); }
    res.H0 = S.zt0 - S.zb0;
    S.slab_lo = zlo + dmax;
    S.slab_hi = zhi - dmax;
    if (!(S.slab_hi > S.slab_lo))
      throw invalid_parameter("n", double(N), "a sample thicker than 2 glue layers + 2 d_max");
    S.Vslab = S.A * (S.slab_hi - S.slab_lo);
    double vsol = 0;
    res.n_slab = 0;
    for (std::size_t i = 0; i < N; ++i)
      if (p.z[i] >= S.slab_lo && p.z[i] < S.slab_hi) {
        S.in_slab[i] = 1;
        ++res.n_slab;
        vsol += 4.0 / 3.0 * math::pi<double> * p.R[i] * p.R[i] * p.R[i];
      }
    res.phi = vsol / S.Vslab;
    {
      std::size_t ends = 0, nb = 0, ngap = 0;
      double ksum = 0, khsum = 0, eq5 = 0;
      for (const auto& r : sim.interactions()) {
        if (r.kind == interaction_kind::contact) continue;
        const int e = S.in_slab[r.i] + S.in_slab[r.j];
        if (e == 0) continue;
        ends += std::size_t(e);
        ++nb;
        if (r.kind == interaction_kind::bridge) ++ngap;
        const double R1 = p.R[r.i], R2 = p.R[r.j];
        const double kap = exact && wet ? exact_f0(R1, R2, r.volume) / std::sqrt(R1 * R2)
                                 : soulie_kappa(c.gamma, c.theta, r.volume, std::max(R1, R2));
        ksum += kap;
        khsum += kap * std::sqrt(R1 * R2) * (R1 + R2) / (2 * R1 * R2);  // f0 / R_h
        const double l = std::sqrt(r.branch[0] * r.branch[0] + r.branch[1] * r.branch[1] + r.branch[2] * r.branch[2]);
        eq5 += 0.5 * double(e) * kap * std::sqrt(R1 * R2) * l;  // half weight for a bond leaving the slab
      }
      res.z = res.n_slab ? double(ends) / double(res.n_slab) : 0.0;
      res.gap_fraction = nb ? double(ngap) / double(nb) : 0.0;
      res.kappa = nb ? ksum / double(nb) : 0.0;
      res.kappa_h = nb ? khsum / double(nb) : 0.0;
      res.bonds_start = sim.bridge_count();
      res.sigma_eq5 = 0.5 * eq5 / S.Vslab;  // Eq. 5: (n_w / 2) <f0 l> over the slab's bonds
    }
    res.kappa_2pi = wet ? theory::capillary_kappa<double>(c.gamma, c.theta) : 0.0;
    if (wet && res.z > 0) {
      res.sigma_th = theory::tensile_strength<double>(res.kappa, res.phi, res.z, res.mean_d, res.s);
      res.sigma_th_s1 = theory::tensile_strength<double>(res.kappa, res.phi, res.z, res.mean_d, 1.0);
      res.sigma_th_h = theory::tensile_strength<double>(res.kappa_h, res.phi, res.z, res.mean_d, res.s_h);
    }
    fn(S);
    S.recheck(true);
    res.dt = sim.dt();
    res.steps = sim.step_count();
    res.ruptures_end = sim.ruptures();
  };

  box<double> b;
  for (int d = 0; d < 2; ++d) { b.lo[d] = 0; b.hi[d] = L; b.periodic[d] = true; }
  b.lo[2] = -0.5 * L;
  b.hi[2] = 1.5 * L + 2 * c.max_disp;
  const double v0[3] = {0, 0, 0};
  const double skin = 0.05 * c.d_mean;
  // prepare() checks dt against the network estimate of the sample, which the stage then
  // uses to choose the step: prepare with a quarter of the pair rule (a sample stiffer than
  // 16 times the pair would still throw, naming the estimate).
  const double dt_prepare = c.dt_network_fraction > 0 ? 0.25 * pk.dt : pk.dt;
  const auto cap = [&] {
    return capillary<force::soulie<double>>(force::soulie<double>(c.gamma, c.theta), Vb,
                                            bond_creation::at_preparation, reformation::reversible);
  };
  const auto cap_x = [&] {
    return capillary<exact_law>(exact_law(c.gamma, c.theta, table), Vb, bond_creation::at_preparation,
                                reformation::reversible, detail::min_bridge_fraction);
  };
  // g = 0 keeps the gravity-free model types: the same arithmetic as before gravity existed
  if (wet && exact && g > 0) {
    wet_model_xg m(contact_law(c), friction<double>(c.mu), cap_x(), gravity<double>(0, 0, -g));
    simulation<wet_model_xg> sim(m, b, dt_prepare, skin);
    for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&pk.P[3 * i], v0, pk.D[i] / 2, c.rho, 10 * Vb);
    stage(sim);
  } else if (wet && exact) {
    wet_model_x m(contact_law(c), friction<double>(c.mu), cap_x());
    simulation<wet_model_x> sim(m, b, dt_prepare, skin);
    for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&pk.P[3 * i], v0, pk.D[i] / 2, c.rho, 10 * Vb);
    stage(sim);
  } else if (wet && g > 0) {
    wet_model_g m(contact_law(c), friction<double>(c.mu), cap(), gravity<double>(0, 0, -g));
    simulation<wet_model_g> sim(m, b, dt_prepare, skin);
    for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&pk.P[3 * i], v0, pk.D[i] / 2, c.rho, 10 * Vb);
    stage(sim);
  } else if (wet) {
    wet_model m(contact_law(c), friction<double>(c.mu), cap());
    simulation<wet_model> sim(m, b, dt_prepare, skin);
    for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&pk.P[3 * i], v0, pk.D[i] / 2, c.rho, 10 * Vb);
    stage(sim);
  } else if (g > 0) {
    dry_model_g m(contact_law(c), friction<double>(c.mu), gravity<double>(0, 0, -g));
    simulation<dry_model_g> sim(m, b, dt_prepare, skin);
    for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&pk.P[3 * i], v0, pk.D[i] / 2, c.rho);
    stage(sim);
  } else {
    dry_model m(contact_law(c), friction<double>(c.mu));
    simulation<dry_model> sim(m, b, dt_prepare, skin);
    for (std::size_t i = 0; i < N; ++i) sim.add_sphere(&pk.P[3 * i], v0, pk.D[i] / 2, c.rho);
    stage(sim);
  }
}

}  // namespace detail

// Step 4, tension: pulls the free-standing sample apart (see the header comment).
inline tensile_result run_tensile(const tensile_config& c, const packing& pk) {
  const auto t0 = std::chrono::steady_clock::now();
  tensile_result res;
  detail::with_sample(c, pk, 0.0, res, [&](auto& S) {
    auto& sim = S.sim;
    auto& p = sim.spheres();
    const std::size_t N = c.n;
    const double mmean = c.rho * math::pi<double> / 6 * c.d_mean * c.d_mean * c.d_mean;
    res.inertial_ratio = c.v_pull / (c.d_mean * std::sqrt(c.kn / mmean)) * (res.H0 / c.d_mean);
    for (std::size_t i = 0; i < N; ++i)
      if (!S.glued[i]) {  // the affine velocity profile
        p.vx[i] = p.vy[i] = 0;
        p.vz[i] = c.v_pull * std::clamp((p.z[i] - S.zb0) / res.H0, 0.0, 1.0);
        p.wx[i] = p.wy[i] = p.wz[i] = 0;
      }
    S.set_plate(S.top, 0, c.v_pull);
    S.set_plate(S.bot, 0, 0);
    std::size_t npt = 0;
    auto record = [&](double disp) {
      tensile_point q;
      q.disp = disp;
      q.strain = disp / res.H0;
      q.sigma_top = -S.force(S.top, 2) / S.A;
      q.sigma_bottom = S.force(S.bot, 2) / S.A;
      q.bonds = sim.bridge_count();
      q.ruptures = sim.ruptures();
      if (npt % c.homog_every == 0) S.slab_stress(q);
      ++npt;
      res.curve.push_back(q);
    };
    record(0);
    double peak = -1e300;
    while (res.curve.back().disp < c.max_disp * (1 - 1e-9)) {
      S.recheck();
      sim.run(c.record_every);
      S.set_plate(S.top, 0, c.v_pull);
      S.set_plate(S.bot, 0, 0);
      record(S.mean(S.top, 2) - S.zt0);
      const auto& q = res.curve.back();
      const double sig = 0.5 * (q.sigma_top + q.sigma_bottom);
      peak = std::max(peak, sig);
      if (c.progress) {
        tensile_progress ev;
        ev.disp = q.disp;
        ev.max_disp = c.max_disp;
        ev.sigma = sig;
        ev.bonds = q.bonds;
        c.progress(ev);
      }
      if (peak > 0 && q.disp > 2 * res.s_rup && sig < c.stop_fraction * peak) break;
    }
    if (c.progress) {
      tensile_progress ev;
      ev.done = true;
      c.progress(ev);
    }
  });
  // the peak of the plate average, and the slab decomposition at the slab point nearest it
  std::size_t ip = 0;
  auto plate = [&](std::size_t k) { return 0.5 * (res.curve[k].sigma_top + res.curve[k].sigma_bottom); };
  for (std::size_t k = 0; k < res.curve.size(); ++k)
    if (plate(k) > plate(ip)) ip = k;
  res.sigma_t = plate(ip);
  res.disp_peak = res.curve[ip].disp;
  res.strain_peak = res.curve[ip].strain;
  std::size_t is = 0;
  auto dist = [ip](std::size_t k) { return k > ip ? k - ip : ip - k; };
  for (std::size_t k = 0; k < res.curve.size(); ++k)
    if (res.curve[k].has_slab && dist(k) < dist(is)) is = k;
  res.peak_total = res.curve[is].slab_total;
  res.peak_contact = res.curve[is].slab_contact;
  res.peak_cap_contact = res.curve[is].slab_cap_contact_bonds;
  res.peak_cap_gap = res.curve[is].slab_cap_gap_bonds;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

inline tensile_result run_tensile(const tensile_config& c) { return run_tensile(c, make_packing(c)); }

// ---- the shear route (seed 000: yield shear stress at several normal stresses) ----

struct shear_config {
  double sigma_n = 400;       // normal (compressive) stress held by the top plate [Pa]
  double v_shear = 0.01;      // top plate speed along x [m/s]
  double max_strain = 0.3;    // shear displacement / H0
  double plateau_from = 0.15; // the yield stress is the mean of tau over [plateau_from, max_strain]
  std::size_t record_every = 100;
  std::size_t servo_every = 10;  // steps between updates of the normal-stress servo
  double servo_time = 5e-4;      // its relaxation time [s] (gain = 1 / (servo_time kn L / d))
  double servo_integral_time = 5e-3;  // integral time of the PI servo [s] (holds sigma_n while the sample dilates)
  double gravity = 0;  // [m/s^2] along -z during consolidation and shear, [0, 1000] (0: none)
};

// Refuses a shear configuration outside its ranges, naming the parameter.
inline void check_shear_config(const shear_config& sc) {
  validate::positive("sigma_n", sc.sigma_n);
  validate::positive("v_shear", sc.v_shear);
  validate::in_range("plateau_from", sc.plateau_from, 0.0, sc.max_strain);
  if (!(sc.gravity >= 0 && sc.gravity <= 1000))
    throw invalid_parameter("gravity", sc.gravity, "[0, 1000] m/s^2 (acceleration along -z; 0: none)");
}

struct shear_point {
  double strain = 0, tau = 0, sigma_n = 0, H = 0;  // tau, sigma_n from the plates [Pa], compression +
  double sigma_top = 0, sigma_bottom = 0;           // normal stress on each plate [Pa], compression +
};
// Under gravity the normal stress grows with depth: sigma_n here is the mean of the top
// and bottom plates' normal stresses, the stress at mid-height (where the top plate's
// stress plus half the weight per unit area of the spheres between the plates acts).

struct shear_result {
  tensile_result sample;     // packing measures after consolidation at sigma_n
  double sigma_n = 0;        // mean measured normal stress over the plateau
  double tau_peak = 0, tau_yield = 0, tau_sd = 0;  // peak; plateau mean and its standard deviation
  double sigma_n_peak = 0, strain_peak = 0;        // normal stress and strain at the peak of tau: the
                                                   // servo lags the dilation there (sigma_n overshoots)
  double inertial_number = 0;
  double weight = 0;         // weight of the spheres between the plates per unit area [Pa] (0 without gravity)
  std::vector<shear_point> curve;
};

// Consolidates the sample under sigma_n (servo top plate), then shears it at constant
// sigma_n: top plate along +x, bottom fixed, the interior on the affine profile.
inline shear_result run_shear(const tensile_config& c, const packing& pk, const shear_config& sc) {
  check_shear_config(sc);
  const auto t0 = std::chrono::steady_clock::now();
  shear_result out;
  detail::with_sample(c, pk, sc.sigma_n, out.sample, [&](auto& S) {
    auto& sim = S.sim;
    auto& p = sim.spheres();
    const std::size_t N = c.n;
    const double H0 = out.sample.H0;
    const double gdot = sc.v_shear / H0;
    out.inertial_number = gdot * c.d_mean / std::sqrt(sc.sigma_n / c.rho);
    for (std::size_t i = 0; i < N; ++i)
      if (!S.glued[i]) out.weight += p.m[i] * sc.gravity / S.A;
    for (std::size_t i = 0; i < N; ++i)
      if (!S.glued[i]) {
        p.vx[i] = sc.v_shear * std::clamp((p.z[i] - S.zb0) / H0, 0.0, 1.0);
        p.vy[i] = p.vz[i] = 0;
        p.wx[i] = p.wy[i] = p.wz[i] = 0;
      }
    const double ks = c.kn * pk.L / c.d_mean;
    const double gain = 1.0 / (sc.servo_time * ks), vmax = 0.05;
    const double t0s = sim.time();
    double integral = 0, strain = 0;
    while (strain < sc.max_strain * (1 - 1e-9)) {
      S.recheck();
      for (std::size_t k = 0; k < sc.record_every; k += sc.servo_every) {
        const double e = S.force(S.top, 2) - sc.sigma_n * S.A;  // PI servo on the normal force
        integral += e * double(sc.servo_every) * sim.dt();
        const double vz = std::clamp(gain * (e + integral / sc.servo_integral_time), -vmax, vmax);
        S.set_plate(S.top, sc.v_shear, vz);
        S.set_plate(S.bot, 0, 0);
        sim.run(sc.servo_every);
      }
      strain = (sim.time() - t0s) * sc.v_shear / H0;  // x wraps in the periodic box: integrate
      shear_point q;
      q.strain = strain;
      q.tau = 0.5 * (-S.force(S.top, 0) + S.force(S.bot, 0)) / S.A;
      const double ft = S.force(S.top, 2), fb = S.force(S.bot, 2);
      q.sigma_n = 0.5 * (ft - fb) / S.A;
      q.sigma_top = ft / S.A;
      q.sigma_bottom = -fb / S.A;
      q.H = S.mean(S.top, 2) - S.mean(S.bot, 2);
      out.curve.push_back(q);
      if (c.progress) {
        tensile_progress ev;
        ev.what = tensile_progress::stage::shear;
        ev.sigma_n = sc.sigma_n;
        ev.strain = q.strain;
        ev.max_strain = sc.max_strain;
        ev.tau = q.tau;
        c.progress(ev);
      }
    }
    if (c.progress) {
      tensile_progress ev;
      ev.what = tensile_progress::stage::shear;
      ev.done = true;
      c.progress(ev);
    }
  }, sc.gravity);
  double st = 0, st2 = 0, sn = 0;
  std::size_t n = 0;
  for (const auto& q : out.curve) {
    if (q.tau > out.tau_peak) {
      out.tau_peak = q.tau;
      out.sigma_n_peak = q.sigma_n;
      out.strain_peak = q.strain;
    }
    if (q.strain >= sc.plateau_from) { st += q.tau; st2 += q.tau * q.tau; sn += q.sigma_n; ++n; }
  }
  if (n > 0) {
    out.tau_yield = st / double(n);
    out.tau_sd = std::sqrt(std::max(0.0, st2 / double(n) - out.tau_yield * out.tau_yield));
    out.sigma_n = sn / double(n);
  }
  out.sample.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// Least-squares yield line tau = mu sigma_n + c through (sigma_n, tau) points.
struct yield_line {
  double mu = 0, c = 0;
};
inline yield_line fit_yield_line(const std::vector<double>& sn, const std::vector<double>& tau) {
  if (sn.size() < 2 || tau.size() != sn.size())
    throw invalid_parameter("points", double(sn.size()), "[2, inf) normal stresses, as many shear stresses");
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < sn.size(); ++i) { mx += sn[i]; my += tau[i]; }
  mx /= double(sn.size());
  my /= double(sn.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < sn.size(); ++i) {
    sxy += (sn[i] - mx) * (tau[i] - my);
    sxx += (sn[i] - mx) * (sn[i] - mx);
  }
  if (!(sxx > 0)) throw invalid_parameter("normal stresses", mx, "at least two different values");
  yield_line y;
  y.mu = sxy / sxx;
  y.c = my - y.mu * mx;
  return y;
}

}  // namespace tensile_scene
