// examples/agglomerate_impact/main.cpp -- seed 001: a wet agglomerate dropped on a rigid plane,
// with reversible and irreversible capillary bonds (scene: examples/agglomerate_impact/scene.hpp,
// docs: docs/examples/agglomerate-impact.md).
//
//   agglomerate_impact [--n 2000] [--bonds both|reversible|irreversible] [--gamma 4.64]
//                      [--eta 0.1] [--v0 4] [--seed 1] [--t-after 0.012] [--out DIR]
//                      [--dt-network 0.7] [--dt-safety 0.45] [--dt-check 1e-4]
//                      [--size-distribution number|volume]
//   agglomerate_impact --sweep [--n 400] [--out DIR]
//
// Writes into DIR (default agglomerate_impact_out): series_<bonds>.csv (time series),
// timestep_<bonds>.csv (network time-step checks), final_<bonds>.csv (spheres at the end),
// summary.csv (one row per run), sweep.csv (sweep mode) and PNG plots when gnuplot is
// installed (scripts docs/plots/agglomerate_impact_{series,sweep}.gp).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <pendular/core/text.hpp>
#include <pendular/theory/master_curves.hpp>

#include "scene.hpp"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: agglomerate_impact [--n N] [--bonds both|reversible|irreversible] [--gamma N/m]\n"
               "         [--eta Pa.s] [--v0 m/s] [--seed S] [--t-after s] [--out DIR] [--sweep]\n"
               "         [--dt-network F] [--dt-safety F] [--dt-check s] [--size-distribution number|volume]\n");
}

// Progress on stderr: the compaction as the scene reports it, the impact at most
// every 2 s of wall time.
void print_progress(const impact::progress_event& ev) {
  using stage = impact::progress_event::stage;
  if (ev.what == stage::compaction) {
    std::fprintf(stderr, "  compaction: t = %.2f ms, rms speed %.3g m/s\n", ev.t * 1e3, ev.rms_speed);
  } else if (ev.what == stage::compacted) {
    std::fprintf(stderr, "  compaction done: D0 = %.3g mm, solid fraction %.3f (core %.3f), dt / network step %.3f\n",
                 ev.pk->D0 * 1e3, ev.pk->phi, ev.pk->phi_core, ev.pk->dt_ratio);
  } else {
    static auto last = std::chrono::steady_clock::now();
    const auto now = std::chrono::steady_clock::now();
    if (now - last <= std::chrono::seconds(2)) return;
    last = now;
    const auto& b = *ev.sm;
    std::fprintf(stderr, "  t = %6.2f ms  Dz/D0 = %.3f  sigma_zz = %9.3g Pa  bridges %6.0f  ruptures %6.0f\n",
                 ev.t * 1e3, b.Dz_D0, b.sigma_zz, b.bridges, b.ruptures);
  }
}

const char* bond_name(bool rev) { return rev ? "reversible" : "irreversible"; }

void summary_header(std::FILE* f) {
  std::fprintf(f,
               "bonds,n,gamma,eta,v0,D0,phi,phi_core,mean_d,V_b,dt,dt_crit,sigma_c,v_i,I_c,sigma_p,sigma_p_std,sigma_p_over_sigma_c,"
               "D_stop_over_D0,Dz_min_over_D0,E_before,dE,dE_over_E,dE_norm,Z0,Z,Z_lost,at_rest,t_end,steps,"
               "master_sigma,master_D,master_E,t_peak,sigma_run_max_over_sigma_c,sigma_impact_time_over_sigma_c,"
               "D_stop_cluster_over_D0,D_stop_centroid_over_D0,dt0,dt_net_release,dt_net_probe,dt_net_min,"
               "dt_over_net_max,ledger_drift\n");
}

void summary_row(std::FILE* f, const impact::params& p, const impact::packing& pk, const impact::result& r) {
  const auto& mc = p.reversible ? pendular::theory::seed001::reversible : pendular::theory::seed001::irreversible;
  std::fprintf(f,
               "%s,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
               "%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.6g,%llu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
               "%.6g,%.6g\n",
               bond_name(p.reversible), pk.x.size(), p.gamma, p.eta, p.v0, pk.D0, pk.phi, pk.phi_core, pk.mean_d, r.V_b, r.dt,
               r.dt_crit, r.sigma_c, r.v_i, r.I_c, r.sigma_p, r.sigma_p_std, r.sigma_p_ratio, r.D_stop_ratio,
               r.Dz_min_ratio, r.E_before, r.dE, r.dE_ratio, r.dE_norm, r.Z0, r.Z, r.Z_lost, r.at_rest ? 1 : 0,
               r.t_end, static_cast<unsigned long long>(r.steps),
               pendular::theory::peak_strength_ratio(mc.strength, r.I_c),
               pendular::theory::deposition_height_ratio(mc.deposition, r.I_c),
               pendular::theory::energy_consumption_ratio(mc.energy, r.I_c), r.t_peak, r.sigma_run_max / r.sigma_c,
               r.sigma_p_impact_time / r.sigma_c, r.D_stop_cluster_ratio, r.D_stop_centroid_ratio, r.dt0, r.dt_net0,
               r.dt_net_probe, r.dt_net_min, r.dt_ratio_max, r.ledger_drift);
  std::fflush(f);
}

void write_series(const std::string& path, const impact::result& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f,
               "t_ms,sigma_zz,Dz_over_D0,kinetic,gravitational,elastic,capillary,damping,friction,viscous,total,"
               "E_mech_over_E_before,Z,bridges,contacts,ruptures,formations,cluster,deposit,Dz_cluster_over_D0,Dz_centroid_over_D0\n");
  for (const auto& s : r.series)
    std::fprintf(f, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.0f,%.0f,%.0f,%.0f,%.0f,%.0f,%.6g,%.6g\n",
                 s.t * 1e3, s.sigma_zz, s.Dz_D0, s.e.kinetic, s.e.gravitational, s.e.elastic, s.e.capillary,
                 s.e.damping, s.e.friction, s.e.viscous, s.e.total(), (s.e.kinetic + s.e.gravitational) / r.E_before,
                 s.Z, s.bridges, s.contacts, s.ruptures, s.formations, s.cluster, s.deposit,
                 s.Dz_cluster_D0, s.Dz_centroid_D0);
  std::fclose(f);
}

void write_time_steps(const std::string& path, const impact::result& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "t_ms,network_step,dt,dt_over_network_step\n");
  for (const auto& c : r.dt_checks) std::fprintf(f, "%.6g,%.6g,%.6g,%.6g\n", c[0] * 1e3, c[1], c[2], c[2] / c[1]);
  std::fclose(f);
}

void write_final(const std::string& path, const impact::result& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "x,y,z,R,vx,vy,vz,in_deposit\n");
  for (const auto& c : r.final_state)
    std::fprintf(f, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.0f\n", c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
  std::fclose(f);
}

void print_result(const impact::params& p, const impact::result& r, double secs) {
  std::printf(
      "%-12s gamma %.3g eta %.3g v0 %.3g | v_i %.3f m/s  I_c %.4f | sigma_p/sigma_c %.3f (+-%.3f)  "
      "D_stop/D0 %.3f (cluster %.3f, centroid %.3f)  dE/E %.3f  (dE/E)/(v_i/v_p) %.4f | Z0 %.2f Z %.2f Z_lost %.2f | %s, %.1f s\n",
      bond_name(p.reversible), p.gamma, p.eta, p.v0, r.v_i, r.I_c, r.sigma_p_ratio, r.sigma_p_std / r.sigma_c,
      r.D_stop_ratio, r.D_stop_cluster_ratio, r.D_stop_centroid_ratio, r.dE_ratio, r.dE_norm, r.Z0, r.Z, r.Z_lost, r.at_rest ? "at rest" : "end time", secs);
  std::printf("  time step %.4g s (start %.4g s, pair critical %.4g s); network step %.4g s at release, %.4g s after the probe, min %.4g s "
              "at t = %.2f ms: dt/network %.3f at start, max %.3f, %d reductions, %zu checks (%.1f s) | largest ledger drift %.4f E_before\n",
              r.dt, r.dt0, r.dt_crit, r.dt_net0, r.dt_net_probe, r.dt_net_min, r.t_net_min * 1e3, r.dt_ratio0, r.dt_ratio_max,
              r.dt_reductions, r.dt_checks.size(), r.check_seconds, r.ledger_drift);
  std::printf("  peak stage %.2f ms: sigma_p/sigma_c %.3f (largest 0.2 ms mean %.3f; mean over one impact time %.2f ms: %.3f)\n",
              r.t_peak * 1e3, r.sigma_p_ratio, r.sigma_run_max / r.sigma_c, r.t_impact_time * 1e3,
              r.sigma_p_impact_time / r.sigma_c);
  std::fflush(stdout);
}

void plot(const std::string& script, const std::string& dir) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::printf("gnuplot not installed: no PNG (apt-get install gnuplot-nox)\n");
    return;
  }
  const std::string cmd = "gnuplot -e \"dir='" + dir + "'\" " PENDULAR_DOCS_DIR "/plots/" + script;
  if (std::system(cmd.c_str()) == 0) std::printf("plots written by %s into %s\n", script.c_str(), dir.c_str());
  else std::printf("gnuplot failed on %s; the CSV files are complete\n", script.c_str());
}

}  // namespace

int main(int argc, char** argv) try {
  impact::params p;
  std::string out = "agglomerate_impact_out", bonds = "both", sizes = "number";
  bool sweep = false, n_given = false;
  // option values are parsed strictly (pendular/core/text.hpp): a value that is not a
  // finite number (an integer for --n, --seed) is a usage error naming the option
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string k = argv[a];
      auto val = [&]() -> std::string {
        if (a + 1 >= argc) {
          std::fprintf(stderr, "agglomerate_impact: %s needs a value\n", k.c_str());
          usage();
          std::exit(2);
        }
        return argv[++a];
      };
      auto num = [&]() { return pendular::text::option_double(k, val()); };
      if (k == "--n") { p.n = pendular::text::option_integer<std::size_t>(k, val(), 1); n_given = true; }
      else if (k == "--bonds") bonds = val();
      else if (k == "--gamma") p.gamma = num();
      else if (k == "--eta") p.eta = num();
      else if (k == "--v0") p.v0 = num();
      else if (k == "--seed") p.seed = pendular::text::option_integer<unsigned>(k, val());
      else if (k == "--t-after") p.t_after = num();
      else if (k == "--dt-network") p.dt_network = num();
      else if (k == "--dt-safety") p.dt_safety = num();
      else if (k == "--dt-check") p.dt_check_interval = num();
      else if (k == "--size-distribution") sizes = val();
      else if (k == "--out") out = val();
      else if (k == "--sweep") sweep = true;
      else {
        std::fprintf(stderr, "agglomerate_impact: unknown option %s\n", k.c_str());
        usage();
        return 2;
      }
    }
    if (bonds != "both" && bonds != "reversible" && bonds != "irreversible")
      throw pendular::invalid_parameter("--bonds", "'" + bonds + "'", "both, reversible or irreversible");
    if (sizes != "number" && sizes != "volume")
      throw pendular::invalid_parameter("--size-distribution", "'" + sizes + "'",
                                        "number (diameters uniform by number) or volume (uniform by volume)");
    p.sizes = sizes == "number" ? impact::size_distribution::number : impact::size_distribution::volume;
  } catch (const pendular::invalid_parameter& e) {
    std::fprintf(stderr, "agglomerate_impact: %s\n", e.what());
    usage();
    return 2;
  }
  if (sweep && !n_given) p.n = 400;
  std::filesystem::create_directories(out);
  const auto t0 = std::chrono::steady_clock::now();
  auto secs = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::printf("agglomerate impact (seed 001): preparing %zu spheres, d in [%.3g, %.3g] mm, uniform by %s (<d> = %.3g mm)\n",
              p.n, p.d_min * 1e3, p.ratio * p.d_min * 1e3, sizes.c_str(), impact::distribution_mean_diameter(p) * 1e3);
  const impact::packing pk = impact::make_agglomerate(p, print_progress);
  std::printf("packing: D0 = %.3f mm, solid fraction %.3f (core %.3f), <d> = %.3f mm (%.1f s)\n", pk.D0 * 1e3,
              pk.phi, pk.phi_core, pk.mean_d * 1e3, secs());
  std::fflush(stdout);
  std::vector<bool> kinds;
  if (bonds != "irreversible") kinds.push_back(true);
  if (bonds != "reversible") kinds.push_back(false);
  std::FILE* sf = std::fopen((out + (sweep ? "/sweep.csv" : "/summary.csv")).c_str(), "w");
  if (!sf) throw std::runtime_error("cannot write into " + out);
  summary_header(sf);
  if (!sweep) {
    for (bool rev : kinds) {
      p.reversible = rev;
      const double ts = secs();
      const auto r = impact::run_impact(pk, p, print_progress);
      print_result(p, r, secs() - ts);
      summary_row(sf, p, pk, r);
      write_series(out + "/series_" + bond_name(rev) + ".csv", r);
      write_time_steps(out + "/timestep_" + bond_name(rev) + ".csv", r);
      write_final(out + "/final_" + bond_name(rev) + ".csv", r);
    }
    std::fclose(sf);
    if (kinds.size() == 2) plot("agglomerate_impact_series.gp", out);
  } else {
    const double gammas[] = {2.3, 9.3};   // sigma_c = 8 and 32 kPa at <d> = 0.9 mm
    const double etas[] = {0.05, 0.5};    // 50 and 500 mPa s
    const double v0s[] = {1.0, 4.0};      // m/s
    for (double g : gammas)
      for (double e : etas)
        for (double v : v0s)
          for (bool rev : {true, false}) {
            p.gamma = g;
            p.eta = e;
            p.v0 = v;
            p.reversible = rev;
            const double ts = secs();
            const auto r = impact::run_impact(pk, p);
            print_result(p, r, secs() - ts);
            summary_row(sf, p, pk, r);
          }
    std::fclose(sf);
    plot("agglomerate_impact_sweep.gp", out);
  }
  std::printf("done in %.1f s; CSV in %s\n", secs(), out.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "agglomerate_impact: %s\n", e.what());
  return 1;
}
