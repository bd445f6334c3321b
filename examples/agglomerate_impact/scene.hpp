// examples/agglomerate_impact/scene.hpp -- the agglomerate-impact scene of seed 001
// (Sections 2-3, Table 1, Eqs. 2-17), shared by examples/agglomerate_impact/main.cpp and
// tests/scenes/agglomerate_impact.cpp.
//
// Preparation (make_agglomerate): N spheres, diameters in [d_min, ratio d_min] drawn
// uniform by number (<d> = d_min (1 + ratio) / 2) or uniform by volume (the solid volume
// per unit diameter is constant, p(d) ~ d^-3 by number, <d> = 2 ratio d_min / (1 + ratio)),
// placed at random without overlap in a sphere at solid fraction 0.2, then compacted
// by a central body force (a = accel toward the centre, plus a velocity drag) in a dry
// frictionless DEM run until they are at rest: a random dense spherical packing made
// without gravity and without carving (the seed carves its sphere out of a cuboid).
// Impact (run_impact): the packing is lifted so its lowest point is D_0/4 (half its
// radius) above a rigid frictional plane z = 0, every sphere gets v = -v0 e_z; seed 001
// contact (Eq. 2, linear spring-dashpot, absolute damping gamma_n), Coulomb friction
// (Eq. 3, mu = 0.5), Richefeu bridges (Eqs. 4-7, theta = 0, Lian rupture distance
// Eq. 6) formed on every pair within the rupture distance at preparation
// (dem::bond_creation::at_preparation), lubrication (Eqs. 8-10, s0 = 5e-4 d_min),
// gravity 9.81 m/s^2.
// Bonds: reversible = liquid stays on the spheres (films), a broken pair re-forms, any
// new contact forms a bridge; irreversible = a broken pair never re-forms
// (dem::reformation::irreversible) and the liquid released by a rupture is removed
// from the films every step (the seed's "diffusion or evaporation") and a bridge needs
// a full volume V_b to form, so (almost) no new bridge forms either: only when two
// ruptures next to a new contact in the same step leave V_b on its two films.
// Measurements (seed 001 Section 3-6): sigma_zz (Eq. 11, Love-Weber through
// dem/homogenize.hpp and homogenize/stress.hpp, compression > 0, over V_agg = solid
// volume / initial solid fraction), its peak-stage mean sigma_p (from the first touch
// until the 0.2 ms running mean has fallen to half its largest value), D_z (the
// deposit's lowest to highest free surface, and twice its centre-of-mass height; see
// agglomerate_heights; divided by the value at release, so D_z/D_0 = 1 then; D_0 in I_c
// is the bounding diameter), the energy ledger and its drift, Z = 2 bridges / N,
// Z_lost = 2 ruptures / N, I_c (Eq. 14) with v_i the mean approach speed at the first
// touch of the plane.
// Time step: from network_time_step() of the bonded packing (a short probe run), not
// the pair critical step, and re-checked during the run (see run_impact).
// Units SI. Sign: force/conventions.hpp (f > 0 repulsion); stresses compression > 0.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <pendular/dem/homogenize.hpp>
#include <pendular/dem/simulation.hpp>
#include <pendular/force/capillary/richefeu.hpp>
#include <pendular/force/contact/linear.hpp>
#include <pendular/force/viscous/lubrication.hpp>
#include <pendular/homogenize/stress.hpp>
#include <pendular/theory/dimensionless.hpp>

namespace impact {

using namespace pendular;
using lsd = force::linear_spring_dashpot<double>;
using dry_model = dem::model<lsd>;
using wet_model = dem::model<lsd, dem::friction<>, dem::capillary<force::richefeu<>>,
                             dem::viscous<force::lubrication<>>, dem::gravity<>>;

enum class size_distribution : unsigned char { number, volume };

struct params {
  // packing
  std::size_t n = 2000;
  double d_min = 600e-6, ratio = 2.0, rho = 2600.0;
  size_distribution sizes = size_distribution::number;  // diameters uniform by number or by volume
  unsigned seed = 1;
  // contact (seed 001 Table 1)
  double kn = 1e6, kt = 8e5, gamma_n = 0.5, gamma_t = 0.5, mu = 0.5;
  // liquid
  double gamma = 4.64;       // surface tension [N/m]; sigma_c = pi gamma / <d> = 16.2 kPa at <d> = 0.9 mm
  double eta = 0.1;          // viscosity [Pa s]
  double V_fraction = 1e-4;  // bridge volume / volume of a sphere of mean diameter (not printed in the seed)
  double s0_factor = 5e-4;   // s0 = s0_factor d_min (seed 001)
  // impact
  double v0 = 4.0, g = 9.81;
  bool reversible = true;
  double t_energy = 8e-3;    // Delta E is taken this long after the first touch (seed 001)
  double t_after = 12e-3;    // the run ends this long after the first touch ...
  double rest_ratio = 2e-3;  // ... or earlier once t >= t_energy and E_kin < rest_ratio E_before
  double dt_safety = 0.45;   // dt <= dt_safety * pair critical step (the stepper allows <= 0.5) ...
  double dt_network = 0.7;   // ... and <= dt_network * network_time_step() of the current network,
                             // checked at 5, 10, 20, 40, 80 us after release (the bridges pull the
                             // spheres into contact), then every dt_check_interval; when exceeded the
                             // step becomes 0.9 dt_network * network step. 0: never lowered (diagnostics)
  double dt_check_interval = 1e-4;
  double probe_time = 3e-5;  // the probe run that finds the step of the bonded packing (see run_impact)
  double sample_dt = 5e-6;   // time between samples of the series
  double peak_smooth = 2e-4; // running mean of sigma_zz that finds the end of the peak stage
};

struct packing {
  std::vector<std::array<double, 3>> x;  // centres, centre of mass at the origin
  std::vector<double> R;
  double D0 = 0, phi = 0, phi_core = 0, mean_d = 0, solid_volume = 0;
  double dt_ratio = 0;  // compaction step / network_time_step() of the compacted packing  // phi: in the sphere of diameter D0; phi_core: centres within 0.7 D0/2
};

struct sample {
  double t = 0;  // time since the first touch (negative before)
  double sigma_zz = 0, Dz_D0 = 0;  // D_z: deposit height (agglomerate_heights), / its value at release
  double Dz_cluster_D0 = 0;         // the largest cluster's 98th-percentile height, / its value at release
  double Dz_centroid_D0 = 0;        // twice the deposit's centre height, / its value at release
  dem::energy_ledger<double> e{};
  double Z = 0, bridges = 0, ruptures = 0, formations = 0, contacts = 0;
  double cluster = 0, deposit = 0;  // spheres in the largest cluster, in the deposit
};

// What the scene reports while it runs (the example prints it): the compaction every
// 10,000 steps once past its minimum duration, the compacted packing, and each sample
// of the impact series.
struct progress_event {
  enum class stage : unsigned char { compaction, compacted, impact };
  stage what = stage::compaction;
  double t = 0;                 // compaction: time [s]; impact: simulation time [s]
  double rms_speed = 0;         // compaction [m/s]
  const packing* pk = nullptr;  // compacted: the packing
  const sample* sm = nullptr;   // impact: the sample just taken
};
using progress_fn = std::function<void(const progress_event&)>;

struct result {
  double t_impact = 0, v_i = 0, E_before = 0, I_c = 0, sigma_c = 0;
  double sigma_p = 0, sigma_p_std = 0, sigma_p_ratio = 0;  // peak stage: t in [0, t_peak]
  double sigma_run_max = 0;
  double ledger_drift = 0;         // largest |total() - total() at release| over the series, / E_before        // largest running mean of sigma_zz over peak_smooth
  double t_impact_time = 0, sigma_p_impact_time = 0;  // D0 / v_i and the mean of sigma_zz over [0, D0 / v_i]
  double D_stop = 0, D_stop_ratio = 0, Dz_min_ratio = 0;
  double dE = 0, dE_ratio = 0, dE_norm = 0, v_p = 0;
  double Z0 = 0, Z = 0, Z_lost = 0;
  double D_stop_cluster_ratio = 0, D_stop_centroid_ratio = 0;  // the same from the other two heights
  double Dz0 = 0, Dz0_cluster = 0, Dz0_centroid = 0, t_peak = 0, dt = 0, dt_crit = 0, t_end = 0, V_b = 0, s_rup = 0;
  double dt0 = 0;                // the step the run starts with (dt: the one it ends with)
  double dt_net0 = 0;            // network_time_step() at release (few overlaps yet)
  double dt_net_probe = 0;       // ... after probe_time (the bridges have pulled the spheres into contact)
  double dt_net_min = 0;         // its smallest value over the checks of the run ...
  double t_net_min = 0;          // ... at this time after the first touch (negative: before)
  double dt_ratio0 = 0, dt_ratio_max = 0;  // dt / network_time_step(): at release, largest over the run's checks
  int dt_reductions = 0;         // times the step was lowered during the run
  double check_seconds = 0;      // wall time spent in network_time_step()
  std::vector<std::array<double, 3>> dt_checks;  // (t since the first touch, network step, dt) per check
  bool at_rest = false;
  std::uint64_t steps = 0;
  std::vector<sample> series;
  std::vector<std::array<double, 8>> final_state;  // x, y, z, R, vx, vy, vz, 1 if in the deposit
};

// The mean of the number distribution over [d_min, ratio d_min] (uniform by number). It
// also sets the bridge volume, so V_b does not change with the size distribution.
inline double mean_diameter(const params& p) { return p.d_min * (1 + p.ratio) / 2; }
// The mean diameter (by number) of the chosen size distribution.
inline double distribution_mean_diameter(const params& p) {
  return p.sizes == size_distribution::number ? mean_diameter(p) : 2 * p.ratio * p.d_min / (1 + p.ratio);
}
inline double bridge_volume(const params& p) {
  const double d = mean_diameter(p);
  return p.V_fraction * math::pi<double> / 6 * d * d * d;
}

// p.n diameters in [d_min, ratio d_min] from rng, uniform by number or by volume
// (p.sizes), in the order drawn.
inline std::vector<double> draw_diameters(const params& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ud(p.d_min, p.ratio * p.d_min), u01(0.0, 1.0);
  // uniform by volume: the CDF of p(d) ~ d^-3 is (d_min^-2 - d^-2) / (d_min^-2 - d_max^-2)
  const double a2 = 1 / (p.d_min * p.d_min), b2 = 1 / (p.ratio * p.d_min * p.ratio * p.d_min);
  std::vector<double> d(p.n);
  for (auto& di : d) di = p.sizes == size_distribution::number ? ud(rng) : 1 / std::sqrt(a2 - u01(rng) * (a2 - b2));
  return d;
}

inline packing make_agglomerate(const params& p, const progress_fn& progress = {}) {
  std::mt19937_64 rng(p.seed);
  const std::vector<double> diameters = draw_diameters(p, rng);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  packing pk;
  pk.R.resize(p.n);
  double Vs = 0, dsum = 0;
  for (std::size_t i = 0; i < p.n; ++i) {
    const double d = diameters[i];
    pk.R[i] = d / 2;
    dsum += d;
    Vs += math::pi<double> / 6 * d * d * d;
  }
  std::sort(pk.R.begin(), pk.R.end(), std::greater<>());  // big ones first: insertion succeeds
  pk.mean_d = dsum / double(p.n);
  pk.solid_volume = Vs;
  const double R0 = std::cbrt(Vs / 0.2 * 3 / (4 * math::pi<double>));
  // random sequential insertion on a grid of cells (cell = largest diameter)
  const double cell = 2 * pk.R[0];
  const int nc = int(std::ceil(2 * R0 / cell)) + 1;
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(nc) * nc * nc);
  auto cid = [&](double c) { return std::clamp(int((c + R0) / cell), 0, nc - 1); };
  pk.x.resize(p.n);
  for (std::size_t i = 0; i < p.n; ++i) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > 100000) throw invalid_parameter("n", double(p.n), "a packing that fits (insertion failed)");
      std::array<double, 3> c{u(rng) * R0, u(rng) * R0, u(rng) * R0};
      const double rc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      if (rc + pk.R[i] > R0) continue;
      bool ok = true;
      const int gx = cid(c[0]), gy = cid(c[1]), gz = cid(c[2]);
      for (int a = std::max(gx - 1, 0); ok && a <= std::min(gx + 1, nc - 1); ++a)
        for (int b = std::max(gy - 1, 0); ok && b <= std::min(gy + 1, nc - 1); ++b)
          for (int e = std::max(gz - 1, 0); ok && e <= std::min(gz + 1, nc - 1); ++e)
            for (auto j : grid[(std::size_t(a) * nc + b) * nc + e]) {
              const double dx = c[0] - pk.x[j][0], dy = c[1] - pk.x[j][1], dz = c[2] - pk.x[j][2];
              const double rr = pk.R[i] + pk.R[j];
              if (dx * dx + dy * dy + dz * dz < rr * rr) { ok = false; break; }
            }
      if (!ok) continue;
      pk.x[i] = c;
      grid[(std::size_t(gx) * nc + gy) * nc + gz].push_back(std::uint32_t(i));
      break;
    }
  }
  // compaction by a central body force in a dry frictionless run
  dry_model m(lsd(p.kn, p.kt, force::damping_kind::absolute, p.gamma_n, p.gamma_t));
  dem::box<> bx;
  for (int d = 0; d < 3; ++d) { bx.lo[d] = -1.1 * R0; bx.hi[d] = 1.1 * R0; }
  const double zero[3] = {0, 0, 0};
  dem::simulation<dry_model> pre(m, bx, 1e-9, 0.1 * p.d_min);
  for (std::size_t i = 0; i < p.n; ++i) pre.add_sphere(pk.x[i].data(), zero, pk.R[i], p.rho);
  const double dtp = p.dt_safety * pre.critical_time_step();
  dem::simulation<dry_model> sim(m, bx, dtp, 0.1 * p.d_min);
  for (std::size_t i = 0; i < p.n; ++i) sim.add_sphere(pk.x[i].data(), zero, pk.R[i], p.rho);
  sim.prepare();
  const double accel = 5000.0, drag = 1000.0;  // central acceleration [m/s^2], drag [1/s]
  double A = accel;
  auto body = [&](dem::simulation<dry_model>& s) {
    auto& q = s.spheres();
    const double f = 1 - drag * dtp;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double r = std::sqrt(q.x[i] * q.x[i] + q.y[i] * q.y[i] + q.z[i] * q.z[i]);
      const double k = r > 0 ? A * dtp / r : 0;
      q.vx[i] = f * q.vx[i] - k * q.x[i];
      q.vy[i] = f * q.vy[i] - k * q.y[i];
      q.vz[i] = f * q.vz[i] - k * q.z[i];
    }
  };
  // at least 6 fall times sqrt(2 R0 / a), then until the rms speed is below 3 cm/s
  // (checked every 200 steps; at most 10 fall times). The residual rattling does not
  // matter: the impact run keeps only the positions.
  const double t_fall = std::sqrt(2 * R0 / accel);
  const std::uint64_t n_min = std::uint64_t(6 * t_fall / dtp) + 1, n1 = std::uint64_t(10 * t_fall / dtp) + 1;
  for (std::uint64_t k = 0; k < n1; ++k) {
    sim.step();
    body(sim);
    if (k >= n_min && k % 200 == 0) {
      const auto& q = sim.spheres();
      double v2 = 0;
      for (std::size_t i = 0; i < q.size(); ++i) v2 += q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i] + q.vz[i] * q.vz[i];
      if (progress && k % 10000 == 0) {
        progress_event ev;
        ev.t = double(k) * dtp;
        ev.rms_speed = std::sqrt(v2 / double(q.size()));
        progress(ev);
      }
      if (v2 < 9e-4 * double(q.size())) break;
    }
  }
  pk.dt_ratio = dtp / sim.network_time_step();  // the most compressed state
  A = 0;  // release the body force, let the packing relax under the drag
  for (std::uint64_t k = 0; k < n_min / 4; ++k) {
    sim.step();
    body(sim);
  }
  const auto& q = sim.spheres();
  double cm[3] = {0, 0, 0}, M = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    cm[0] += q.m[i] * q.x[i]; cm[1] += q.m[i] * q.y[i]; cm[2] += q.m[i] * q.z[i];
    M += q.m[i];
  }
  for (double& c : cm) c /= M;
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t i = 0; i < q.size(); ++i) {
    pk.x[i] = {q.x[i] - cm[0], q.y[i] - cm[1], q.z[i] - cm[2]};
    pk.R[i] = q.R[i];
    zlo = std::min(zlo, pk.x[i][2] - pk.R[i]);
    zhi = std::max(zhi, pk.x[i][2] + pk.R[i]);
  }
  pk.D0 = zhi - zlo;
  pk.phi = Vs / (math::pi<double> / 6 * pk.D0 * pk.D0 * pk.D0);
  const double rc = 0.35 * pk.D0;
  double Vc = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (pk.x[i][0] * pk.x[i][0] + pk.x[i][1] * pk.x[i][1] + pk.x[i][2] * pk.x[i][2] < rc * rc)
      Vc += 4.0 / 3 * math::pi<double> * pk.R[i] * pk.R[i] * pk.R[i];
  pk.phi_core = Vc / (4.0 / 3 * math::pi<double> * rc * rc * rc);
  if (progress) {
    progress_event ev;
    ev.what = progress_event::stage::compacted;
    ev.pk = &pk;
    progress(ev);
  }
  return pk;
}

// Heights of the deposit, from the clusters of spheres connected by contacts or bridges:
//   deposit  lowest to highest free surface of every cluster on the plane (its lowest
//            free surface z - R <= touch: resting, or hopping less than touch), i.e.
//            what the plane carries; spheres and fragments in flight are left out.
//            Before the first touch (nothing on the plane): the largest cluster.
//   cluster  lowest free surface to the 98th percentile of the top free surfaces of
//            the largest cluster (the first version's measure, kept for comparison).
//   centroid 2 (mass centre height of the deposit above its lowest free surface): the
//            height of a body with the same centre of mass that is symmetric about
//            its mid-height (a sphere: D_0); set by all the deposit's spheres, not by
//            the few on top.
struct heights {
  double deposit = 0, cluster = 0, centroid = 0;
  std::size_t deposit_n = 0, cluster_n = 0;
};
template <class Sim>
heights agglomerate_heights(const Sim& s, const std::vector<dem::interaction_record<double>>& recs, double touch,
                            std::vector<std::uint32_t>& parent, std::vector<std::uint32_t>& size,
                            std::vector<std::uint8_t>& on_plane) {
  const auto& q = s.spheres();
  const std::size_t N = q.size();
  parent.resize(N);
  size.assign(N, 0);
  on_plane.assign(N, 0);
  for (std::size_t i = 0; i < N; ++i) parent[i] = std::uint32_t(i);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& r : recs) {
    const std::uint32_t a = find(r.i), b = find(r.j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::uint32_t best = 0;
  bool any_on_plane = false;
  for (std::size_t i = 0; i < N; ++i) {
    const std::uint32_t c = find(std::uint32_t(i));
    if (++size[c] > size[best]) best = c;
    if (q.z[i] - q.R[i] <= touch) {
      on_plane[c] = 1;
      any_on_plane = true;
    }
  }
  heights h;
  std::vector<double> top;
  double lo = 1e300, dlo = 1e300, dhi = -1e300, mz = 0, mm = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const std::uint32_t c = find(std::uint32_t(i));
    if (any_on_plane ? on_plane[c] != 0 : c == best) {
      dlo = std::min(dlo, q.z[i] - q.R[i]);
      dhi = std::max(dhi, q.z[i] + q.R[i]);
      mz += q.m[i] * q.z[i];
      mm += q.m[i];
      ++h.deposit_n;
    }
    if (c != best) continue;
    lo = std::min(lo, q.z[i] - q.R[i]);
    top.push_back(q.z[i] + q.R[i]);
  }
  h.deposit = dhi > dlo ? dhi - dlo : 0.0;
  h.centroid = mm > 0 ? 2 * (mz / mm - dlo) : 0.0;
  h.cluster_n = top.size();
  if (top.empty()) return h;
  const std::size_t k = std::min(top.size() - 1, std::size_t(std::ceil(0.98 * double(top.size()))) - 1);
  std::nth_element(top.begin(), top.begin() + std::ptrdiff_t(k), top.end());
  h.cluster = top[k] > lo ? top[k] - lo : 0.0;
  return h;
}

inline result run_impact(const packing& pk, const params& p, const progress_fn& progress = {},
                         const std::function<void(const sample&)>& on_sample = {}) {
  result res;
  const double V = bridge_volume(p);
  res.V_b = V;
  wet_model m(lsd(p.kn, p.kt, force::damping_kind::absolute, p.gamma_n, p.gamma_t), dem::friction<>(p.mu),
              dem::capillary<force::richefeu<>>(force::richefeu<>(p.gamma, 0.0), V, dem::bond_creation::at_preparation,
                                                 p.reversible ? dem::reformation::reversible
                                                              : dem::reformation::irreversible,
                                                 p.reversible ? 0.01 : 1.0),  // irreversible: only full bridges
              dem::viscous<force::lubrication<>>(force::lubrication<>(p.eta, p.s0_factor * p.d_min)),
              dem::gravity<>(0, 0, -p.g));
  const double D0 = pk.D0, lift = D0 / 4;  // lowest point at half the radius above the plane
  double zlo = 1e300;
  for (std::size_t i = 0; i < pk.x.size(); ++i) zlo = std::min(zlo, pk.x[i][2] - pk.R[i]);
  const double dz = lift - zlo;
  dem::box<> bx;
  bx.lo[0] = bx.lo[1] = -1.5 * D0;
  bx.hi[0] = bx.hi[1] = 1.5 * D0;
  bx.lo[2] = -0.05 * D0;
  bx.hi[2] = 1.4 * D0;
  const double skin = 0.1 * p.d_min;
  const double v[3] = {0, 0, -p.v0};
  // films: plenty for the bridges formed at preparation (irreversible: emptied afterwards)
  const double film = 30 * V;
  auto build = [&](dem::simulation<wet_model>& s) {
    for (std::size_t i = 0; i < pk.x.size(); ++i) {
      const double x[3] = {pk.x[i][0], pk.x[i][1], pk.x[i][2] + dz};
      s.add_sphere(x, v, pk.R[i], p.rho, film);
    }
    const double o[3] = {0, 0, 0}, nz[3] = {0, 0, 1};
    s.add_wall(dem::wall<>::fixed_plane(o, nz));
  };
  // Time step. critical_time_step() knows one pair at zero overlap; in the packing a
  // sphere's rotation is held by the tangential springs and dashpots (gamma_t) of all
  // its contacts, and with seed 001's absolute dashpots that sets the step
  // (network_time_step(), about 4x below the pair step here). At release the packing
  // has almost no overlaps (network step ~1e-6 s), but the bridges pull the spheres
  // into contact within a few microseconds: a probe runs the bonded packing for
  // probe_time at a small step and the network step of that state (with the one at
  // release) sets dt; the run re-checks it (the impact adds contacts and the plane).
  double dtc, dt_probe_net = std::numeric_limits<double>::infinity();
  {
    dem::simulation<wet_model> probe(m, bx, 1e-12, skin);
    build(probe);
    dtc = probe.critical_time_step();
    if (p.probe_time > 0) {
      probe.set_time_step(0.1 * dtc);
      probe.prepare();
      auto& pq = probe.spheres();
      if (!p.reversible) std::fill(pq.film.begin(), pq.film.end(), 0.0);
      while (probe.time() < p.probe_time) {
        probe.step();
        if (!p.reversible) std::fill(pq.film.begin(), pq.film.end(), 0.0);
      }
      dt_probe_net = probe.network_time_step();
    }
  }
  double dt = p.dt_safety * dtc;
  res.dt_crit = dtc;
  if (p.dt_network > 0) dt = std::min(dt, p.dt_network * dt_probe_net);
  dem::simulation<wet_model> sim(m, bx, dt, skin);
  build(sim);
  sim.prepare();
  res.dt_net0 = p.dt_network > 0 ? sim.limit_time_step(p.dt_network) : sim.network_time_step();
  dt = sim.dt();
  res.dt_net_probe = dt_probe_net;
  res.dt_net_min = std::min(res.dt_net0, dt_probe_net);
  res.t_net_min = 0;
  res.dt0 = dt;
  res.dt_ratio0 = dt / res.dt_net_min;
  res.dt_ratio_max = res.dt_ratio0;
  const std::size_t N = pk.x.size();
  auto& q = sim.spheres();
  if (!p.reversible) std::fill(q.film.begin(), q.film.end(), 0.0);
  res.Z0 = 2.0 * double(sim.bridge_count()) / double(N);
  res.s_rup = std::cbrt(V);
  res.sigma_c = theory::cohesive_stress(p.gamma, pk.mean_d);
  const double Vagg = pk.solid_volume / pk.phi;  // V_agg: solid volume / initial solid fraction
  double next_sample = 0, check_gap = std::min(5e-6, p.dt_check_interval), next_check = check_gap;
  bool touched = false;
  std::vector<std::uint32_t> uf_parent, uf_size;
  std::vector<std::uint8_t> uf_plane;
  const double touch = 0.5 * p.d_min;  // a cluster whose lowest free surface is this close to the plane is on it (hops included)
  double Kbefore = 0;
  bool have_energy = false;
  double E_at = 0;
  auto take_sample = [&]() {
    sample sm;
    sm.t = sim.time();  // made relative to the first touch at the end
    const auto recs = sim.interactions();
    homogenize::stress_accumulator<double> acc;
    for (const auto& r : recs) acc.add(dem::to_homogenize(r, q.R[r.i], q.R[r.j]));
    sm.sigma_zz = acc.result(Vagg).total(2, 2);
    const heights h = agglomerate_heights(sim, recs, touch, uf_parent, uf_size, uf_plane);
    sm.cluster = double(h.cluster_n);
    sm.deposit = double(h.deposit_n);
    if (res.series.empty()) {  // at release, by the same estimators
      res.Dz0 = h.deposit;
      res.Dz0_cluster = h.cluster;
      res.Dz0_centroid = h.centroid;
    }
    sm.Dz_D0 = h.deposit / res.Dz0;
    sm.Dz_cluster_D0 = h.cluster / res.Dz0_cluster;
    sm.Dz_centroid_D0 = h.centroid / res.Dz0_centroid;
    sm.e = sim.ledger();
    sm.bridges = double(sim.bridge_count());
    sm.Z = 2 * sm.bridges / double(N);
    sm.ruptures = double(sim.ruptures());
    sm.formations = double(sim.formations());
    sm.contacts = double(sim.contact_count());
    res.series.push_back(sm);
    if (on_sample) on_sample(sm);
  };
  take_sample();
  next_sample = p.sample_dt;
  const double t_fall_max = 10 * (lift / std::max(p.v0, 0.1)) + 0.1;
  std::uint64_t k = 0;
  for (;; ++k) {
    sim.step();
    if (!p.reversible) std::fill(q.film.begin(), q.film.end(), 0.0);  // released liquid evaporates
    if (!touched) {
      double lo = 1e300, vz = 0, M = 0;
      for (std::size_t i = 0; i < N; ++i) {
        lo = std::min(lo, q.z[i] - q.R[i]);
        vz += q.m[i] * q.vz[i];
        M += q.m[i];
      }
      if (lo <= 0) {
        touched = true;
        res.t_impact = sim.time();
        res.v_i = -vz / M;
        const auto e = sim.ledger();
        Kbefore = e.kinetic;
        res.E_before = e.kinetic + e.gravitational;
      } else if (sim.time() > t_fall_max) {
        throw invalid_parameter("v0", p.v0, "an agglomerate that reaches the plane");
      }
    }
    if (p.dt_check_interval > 0 && sim.time() >= next_check) {
      check_gap = std::min(2 * check_gap, p.dt_check_interval);
      next_check += check_gap;
      const auto tc0 = std::chrono::steady_clock::now();
      // above dt_network x the estimate, the step becomes 0.9 dt_network x the estimate
      const double est = p.dt_network > 0 ? sim.limit_time_step(0.9 * p.dt_network, p.dt_network)
                                           : sim.network_time_step();
      res.check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tc0).count();
      res.dt_checks.push_back({sim.time(), est, dt});
      if (est < res.dt_net_min) {
        res.dt_net_min = est;
        res.t_net_min = sim.time();  // made relative to the first touch at the end
      }
      res.dt_ratio_max = std::max(res.dt_ratio_max, dt / est);
      if (sim.dt() != dt) {
        dt = sim.dt();
        ++res.dt_reductions;
      }
    }
    if (sim.time() >= next_sample - 1e-3 * dt) {
      next_sample += p.sample_dt;
      take_sample();
      if (touched) {
        const double ta = sim.time() - res.t_impact;
        if (!have_energy && ta >= p.t_energy) {
          const auto& e = res.series.back().e;
          E_at = e.kinetic + e.gravitational;
          have_energy = true;
        }
        if (have_energy && res.series.back().e.kinetic < p.rest_ratio * Kbefore) {
          res.at_rest = true;
          break;
        }
        if (ta >= p.t_after) break;
      }
      if (progress) {
        progress_event ev;
        ev.what = progress_event::stage::impact;
        ev.t = sim.time();
        ev.sm = &res.series.back();
        progress(ev);
      }
    }
  }
  res.steps = k + 1;
  res.dt = dt;
  {
    const auto recs = sim.interactions();
    agglomerate_heights(sim, recs, touch, uf_parent, uf_size, uf_plane);  // leaves the cluster forest
    auto find = [&](std::uint32_t a) {
      while (uf_parent[a] != a) a = uf_parent[a];
      return a;
    };
    for (std::size_t i = 0; i < N; ++i)
      res.final_state.push_back({q.x[i], q.y[i], q.z[i], q.R[i], q.vx[i], q.vy[i], q.vz[i],
                                 uf_plane[find(std::uint32_t(i))] ? 1.0 : 0.0});
  }
  res.t_net_min -= res.t_impact;
  for (auto& c : res.dt_checks) c[0] -= res.t_impact;
  res.t_end = sim.time();
  for (auto& s : res.series) s.t -= res.t_impact;
  // Peak stage (seed 001 Fig. 4: sigma_zz rises at the touch, fluctuates over the peak
  // stage, then declines): from the first touch until the running mean of sigma_zz over
  // peak_smooth has fallen to half its largest value. sigma_p is the mean of sigma_zz
  // over it. For comparison, the mean over one impact time 1 / gamma_dot = D0 / v_i
  // (Eq. 14) after the touch (the first version's window).
  auto window_mean = [&](double t0, double t1, double* sd) {
    double sum = 0, sum2 = 0;
    int cnt = 0;
    for (const auto& s : res.series)
      if (s.t >= t0 && s.t <= t1) {
        sum += s.sigma_zz;
        sum2 += s.sigma_zz * s.sigma_zz;
        ++cnt;
      }
    const double mean = cnt ? sum / cnt : 0;
    if (sd) *sd = cnt ? std::sqrt(std::max(0.0, sum2 / cnt - mean * mean)) : 0;
    return mean;
  };
  res.t_impact_time = D0 / res.v_i;
  res.sigma_p_impact_time = window_mean(0, res.t_impact_time, nullptr);
  {
    std::vector<double> ts, run;  // trailing running mean over peak_smooth, from the touch
    std::size_t first = 0;
    double acc = 0;
    std::vector<const sample*> after;
    for (const auto& s : res.series)
      if (s.t >= 0) after.push_back(&s);
    for (std::size_t i = 0; i < after.size(); ++i) {
      acc += after[i]->sigma_zz;
      while (after[i]->t - after[first]->t > p.peak_smooth) acc -= after[first++]->sigma_zz;
      ts.push_back(after[i]->t);
      run.push_back(acc / double(i - first + 1));
    }
    std::size_t i0 = 0;  // the first full window
    while (i0 + 1 < ts.size() && ts[i0] < p.peak_smooth) ++i0;
    std::size_t imax = i0;
    for (std::size_t i = i0; i < run.size(); ++i)
      if (run[i] > run[imax]) imax = i;
    std::size_t iend = imax;
    while (iend + 1 < run.size() && run[iend] > 0.5 * run[imax]) ++iend;
    res.t_peak = ts.empty() ? 0 : ts[iend];
    res.sigma_run_max = run.empty() ? 0 : run[imax];
  }
  res.sigma_p = window_mean(0, res.t_peak, &res.sigma_p_std);
  for (const auto& s : res.series)
    res.ledger_drift = std::max(res.ledger_drift, std::abs(s.e.total() - res.series.front().e.total()) / res.E_before);
  res.sigma_p_ratio = res.sigma_p / res.sigma_c;
  // deposition height: mean over the last 0.5 ms of the run
  double dsum = 0, csum = 0, msum = 0;
  int dn = 0;
  res.Dz_min_ratio = 1e300;
  for (const auto& s : res.series) {
    if (s.t >= 0) res.Dz_min_ratio = std::min(res.Dz_min_ratio, s.Dz_D0);
    if (s.t >= res.t_end - res.t_impact - 5e-4) { dsum += s.Dz_D0; csum += s.Dz_cluster_D0; msum += s.Dz_centroid_D0; ++dn; }
  }
  res.D_stop_ratio = dn ? dsum / dn : res.series.back().Dz_D0;
  res.D_stop_cluster_ratio = dn ? csum / dn : res.series.back().Dz_cluster_D0;
  res.D_stop_centroid_ratio = dn ? msum / dn : res.series.back().Dz_centroid_D0;
  res.D_stop = res.D_stop_ratio * res.Dz0;
  if (!have_energy) {  // the run ended before t_energy (cannot happen with t_after >= t_energy)
    const auto& e = res.series.back().e;
    E_at = e.kinetic + e.gravitational;
  }
  res.dE = res.E_before - E_at;
  res.dE_ratio = res.dE / res.E_before;
  res.v_p = std::sqrt(2 * p.g * pk.mean_d);  // free fall over one mean diameter (our reading of "v_p")
  res.dE_norm = res.dE_ratio / (res.v_i / res.v_p);
  const auto& lastS = res.series.back();
  res.Z = lastS.Z;
  res.Z_lost = 2 * lastS.ruptures / double(N);
  res.I_c = theory::cohesive_inertial_number(theory::impact_rate(res.v_i, D0), pk.mean_d, p.rho, res.sigma_c);
  return res;
}

}  // namespace impact
