// tensile_cohesion: seed 000's scene. A wet polydisperse packing (Soulie bridges on
// every pair within the rupture distance at preparation, linear contacts, friction)
// between two plates of glued spheres,
//   tension: pulled apart; the peak stress sigma_t beside sigma_th of seed 000 Eq. 6
//     with and without the polydispersity factor s, and the split of the tensile
//     stress between contact bonds and gap bridges;
//   shear: consolidated and sheared at several normal stresses (the seed's route);
//     the yield line tau = mu sigma_n + c, c beside c_th = mu sigma_th (Eq. 8).
//
//   tensile_cohesion [--mode tension|shear|both] [--n N] [--n-shear N]
//                    [--sigma-n a,b,c (Pa)] [--gamma N/m] [--theta rad]
//                    [--vratio V/(d/2)^3] [--size-ratio dmax/dmin] [--phi phi_grow]
//                    [--mu mu_contact] [--vpull m/s] [--vshear m/s] [--seed k]
//                    [--dt-net f] [--relax s] [--grow-pressure Pa] [--grow-steps N] [--max-strain g]
//                    [--plateau-from g]
//                    [--gravity m/s^2] [--law soulie|exact] [--table FILE] [--no-dry] [--out DIR]
//
// --gravity g: gravity g along -z during the consolidation and shear of the shear route
// (default 0: none); the tension route is always without gravity.
// --law: the capillary law of the bonds, soulie (default: Soulie's fit, the seed's Eq. 1,
// R2/R1 <= 4) or exact (the Young-Laplace bridge, tabulated over the box the
// configuration needs, built once in seconds and cached in --table FILE, default
// ${XDG_CACHE_HOME:-$HOME/.cache}/pendular/<name from the table's domain>; a file holding
// another table is refused and left unchanged).
// Besides kappa = f0/sqrt(R1 R2) (the seed's Eq. 2; sigma_th and c_th with s and s = 1)
// every route reports kappa_h = f0/R_h and c_th_h with s_h = <d>^3/<d^3> (docs/theory.md).
// --grow-steps N: steps of the dry growth (default 20000). Wide size ratios need more: the
// growth quenches the velocities every 10 steps, so the heavy spheres barely rearrange and
// the packing jams early, and the pressure relief then leaves it loose (size ratio 10:
// solid fraction 0.53 after the relief with 20000 steps, 0.60 with 300000; size ratio 4:
// 0.62 with 20000).
// --dt-net f: dt <= f * simulation::network_time_step() of the prepared sample (default
// 0.7; 0: only the pair rule dt = 0.3 * critical step of the lightest pair).
//
// Writes into DIR: tensile_curve.csv (wet), tensile_curve_dry.csv, shear_curves.csv,
// yield_points.csv, tensile_summary.csv, and with gnuplot installed
// tensile-cohesion-curve.png, tensile-cohesion-theory.png, tensile-cohesion-shear.png,
// tensile-cohesion-yield.png (scripts in docs/plots/tensile_cohesion*.gp).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scene.hpp"
#include <pendular/core/sealed_file.hpp>
#include <pendular/core/text.hpp>

using namespace pendular;

static void write_curve(const std::string& path, const tensile_scene::tensile_result& r) {
  std::ofstream f(path);
  f << "disp_m,strain,sigma_top_Pa,sigma_bottom_Pa,sigma_Pa,slab_total_Pa,slab_contact_Pa,"
       "slab_cap_contact_bonds_Pa,slab_cap_gap_bonds_Pa,bonds,ruptures\n";
  for (const auto& q : r.curve) {
    f << q.disp << ',' << q.strain << ',' << q.sigma_top << ',' << q.sigma_bottom << ','
      << 0.5 * (q.sigma_top + q.sigma_bottom) << ',';
    if (q.has_slab)
      f << q.slab_total << ',' << q.slab_contact << ',' << q.slab_cap_contact_bonds << ',' << q.slab_cap_gap_bonds;
    else
      f << ",,,";
    f << ',' << q.bonds << ',' << q.ruptures << '\n';
  }
}

// sealed::cache_dir()/NAME; empty (the table is then built for this run only) when there
// is no such place.
static std::string cache_path(const std::string& name) {
  std::string why_not;
  const auto dir = sealed::cache_dir(why_not);
  return dir ? (*dir / name).string() : std::string();
}

static void print_dt(const char* tag, const tensile_scene::tensile_result& r) {
  std::printf("%s: dt = %.4g s (pair rule %.4g s); network step: prepared %.4g s, start of loading %.4g s, "
              "smallest %.4g s; largest dt / network step %.3f, dt lowered %zu times\n",
              tag, r.dt, r.dt_pair, r.dt_net_prepared, r.dt_net_start, r.dt_net_min, r.dt_over_net_max, r.dt_lowered);
}

static void print(const char* tag, const tensile_scene::tensile_result& r) {
  std::printf("%s: N = %zu (glued %zu, slab %zu), L = %.4g m, H0 = %.4g m, phi = %.4f, z = %.3f, gap bonds %.1f %%\n",
              tag, r.n, r.n_glued, r.n_slab, r.L, r.H0, r.phi, r.z, 100 * r.gap_fraction);
  std::printf("%s: sigma_t = %.5g Pa at strain %.4g (residual before pull %.3g Pa), %llu steps, %.1f s\n", tag,
              r.sigma_t, r.strain_peak, r.sigma_initial, static_cast<unsigned long long>(r.steps), r.seconds);
  print_dt(tag, r);
}

// Progress on stderr, one line rewritten in place at most every 2 s, a newline at
// the end of each pull or shear.
static void print_progress(const tensile_scene::tensile_progress& ev) {
  static auto last = std::chrono::steady_clock::now();
  const auto now = std::chrono::steady_clock::now();
  if (ev.done) {
    std::fprintf(stderr, "\n");
    last = now;
    return;
  }
  if (now - last <= std::chrono::seconds(2)) return;
  last = now;
  if (ev.what == tensile_scene::tensile_progress::stage::pull)
    std::fprintf(stderr, "\rpull: disp %.3g / %.3g m  sigma %.4g Pa  bonds %zu  %.0f%%   ", ev.disp, ev.max_disp,
                 ev.sigma, ev.bonds, 100.0 * ev.disp / ev.max_disp);
  else
    std::fprintf(stderr, "\rshear at %.4g Pa: strain %.3f / %.3f  tau %.4g Pa   ", ev.sigma_n, ev.strain,
                 ev.max_strain, ev.tau);
}

// "a,b,c": finite numbers separated by commas (empty items are skipped).
static std::vector<double> parse_list(std::string_view option, const char* v) {
  std::vector<double> out;
  for (const std::string_view item : text::split(v, ',')) {
    if (item.empty()) continue;
    try {
      out.push_back(text::option_double(option, item));
    } catch (const invalid_parameter&) {
      throw invalid_parameter(std::string(option), "'" + std::string(v) + "'",
                              "finite numbers separated by commas ('" + std::string(item) + "' is not one)");
    }
  }
  return out;
}

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress of a long run shows up in a log file
  tensile_scene::tensile_config c;
  c.progress = print_progress;
  tensile_scene::shear_config sc;
  std::string out = "tensile-cohesion", mode = "both", law = "soulie", table_file;
  std::size_t n_shear = 1000;
  std::vector<double> sigmas = {200, 400, 800};
  bool dry = true;
  // option values are parsed strictly (pendular/core/text.hpp): a value that is not a
  // finite number (an integer for --n, --n-shear, --seed) is a usage error naming the option
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string_view a = argv[i];
      if (a == "--no-dry") { dry = false; continue; }
      if (i + 1 >= argc) { std::fprintf(stderr, "tensile_cohesion: %s needs a value\n", argv[i]); return 64; }
      const char* v = argv[++i];
      auto x = [&]() { return text::option_double(a, v); };
      if (a == "--n") c.n = text::option_integer<std::size_t>(a, v, 1);
      else if (a == "--n-shear") n_shear = text::option_integer<std::size_t>(a, v, 1);
      else if (a == "--mode") mode = v;
      else if (a == "--sigma-n") sigmas = parse_list(a, v);
      else if (a == "--gamma") c.gamma = x();
      else if (a == "--theta") c.theta = x();
      else if (a == "--vratio") c.v_ratio = x();
      else if (a == "--size-ratio") c.size_ratio = x();
      else if (a == "--phi") c.phi_grow = x();
      else if (a == "--mu") c.mu = x();
      else if (a == "--vpull") c.v_pull = x();
      else if (a == "--vshear") sc.v_shear = x();
      else if (a == "--seed") c.seed = text::option_integer<unsigned>(a, v);
      else if (a == "--dt-net") c.dt_network_fraction = x();
      else if (a == "--relax") c.relax_time = x();
      else if (a == "--grow-pressure") c.grow_pressure = x();
      else if (a == "--grow-steps") c.grow_steps = text::option_integer<std::size_t>(a, v, 10);
      else if (a == "--max-strain") sc.max_strain = x();
      else if (a == "--plateau-from") sc.plateau_from = x();
      else if (a == "--gravity") sc.gravity = x();
      else if (a == "--law") law = v;
      else if (a == "--table") table_file = v;
      else if (a == "--out") out = v;
      else { std::fprintf(stderr, "tensile_cohesion: unknown option %s\n", argv[i - 1]); return 64; }
    }
    tensile_scene::check_shear_config(sc);
  } catch (const invalid_parameter& e) {
    std::fprintf(stderr, "tensile_cohesion: %s\n", e.what());
    return 64;
  }
  if (mode != "tension" && mode != "shear" && mode != "both") {
    std::fprintf(stderr, "tensile_cohesion: --mode must be tension, shear or both, not '%s'\n", mode.c_str());
    return 64;
  }
  if (law != "soulie" && law != "exact") {
    std::fprintf(stderr, "tensile_cohesion: --law must be soulie or exact, not '%s'\n", law.c_str());
    return 64;
  }
  c.law = law == "exact" ? tensile_scene::law_kind::exact : tensile_scene::law_kind::soulie;
  const bool do_t = mode != "shear", do_s = mode != "tension";
  if (c.law == tensile_scene::law_kind::exact && c.gamma > 0) {
    try {
      const std::string path = table_file.empty() ? cache_path(tensile_scene::exact_table_name(c)) : table_file;
      const auto d = tensile_scene::exact_table_domain(c);
      const auto n = tensile_scene::exact_table_size(d);
      const bool cached = !path.empty() && std::filesystem::exists(path);
      const auto t0 = std::chrono::steady_clock::now();
      c.table = tensile_scene::exact_table(c, path);
      std::printf("capillary law: exact (Young-Laplace, tabulated: V/R1^3 in [%.2g, %.2g], R2/R1 <= %.2g, theta = %g, "
                  "%dx%dx%dx%d nodes) %s %s (%.1f s)\n",
                  d.v_min, d.v_max, d.r_max, d.theta_min, n.n_v, n.n_r, n.n_theta, n.n_gap,
                  cached ? "loaded from" : (path.empty() ? "built, not cached" : "built, cached in"), path.c_str(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } catch (const invalid_parameter& e) {
      std::fprintf(stderr, "tensile_cohesion: --law exact: %s\n", e.what());
      return 64;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tensile_cohesion: --law exact: %s\n", e.what());
      return 1;
    }
  }
  try {
    std::filesystem::create_directories(out);
    std::printf("tensile_cohesion: gamma = %g N/m, theta = %g, V_b/(d/2)^3 = %g, d in [%g, %g] mm, mode %s\n",
                c.gamma, c.theta, c.v_ratio, 2e3 * c.d_mean / (1 + c.size_ratio),
                2e3 * c.d_mean * c.size_ratio / (1 + c.size_ratio), mode.c_str());
    if (sc.gravity > 0)
      std::printf("tensile_cohesion: gravity %g m/s^2 along -z on the shear route (consolidation and shear)%s\n",
                  sc.gravity, do_t ? "; the tension route runs without it" : "");
    std::ofstream s(out + "/tensile_summary.csv");
    s << "quantity,value\n";
    std::vector<std::string> plots;
    if (do_t) {
      const auto pk = tensile_scene::make_packing(c);
      std::printf("packing: dt (pair rule) = %.4g s, network step of the grown frictionless packing %.4g s; dry pressure "
                  "%.4g Pa after the growth, %.4g Pa after the expansion, L = %.5g m\n",
                  pk.dt, pk.dt_net_grown, pk.p_grown, pk.p_relieved, pk.L);
      const auto w = tensile_scene::run_tensile(c, pk);
      print("wet", w);
      write_curve(out + "/tensile_curve.csv", w);
      tensile_scene::tensile_result d;
      if (dry) {
        auto cd = c;
        cd.gamma = 0;
        d = tensile_scene::run_tensile(cd, pk);
        print("dry", d);
        write_curve(out + "/tensile_curve_dry.csv", d);
      }
      const double ratio = w.sigma_t / w.sigma_th, ratio1 = w.sigma_t / w.sigma_th_s1;
      std::printf("theory: <d> = %.4g m, s = %.4f, kappa (%s) = %.4f N/m (2 pi gamma cos theta = %.4f)\n",
                  w.mean_d, w.s, law == "exact" ? "exact" : "Soulie", w.kappa, w.kappa_2pi);
      std::printf("theory: sigma_th (Eq. 6, s) = %.5g Pa, s = 1: %.5g Pa, Eq. 5 over the actual bonds: %.5g Pa\n",
                  w.sigma_th, w.sigma_th_s1, w.sigma_eq5);
      std::printf("ratio: sigma_t / sigma_th = %.3f (with s), %.3f (s = 1), sigma_t / Eq.5 = %.3f\n", ratio, ratio1,
                  w.sigma_t / w.sigma_eq5);
      std::printf("theory (harmonic radius, docs/theory.md): s_h = %.4f, kappa_h = f0 / R_h = %.4f N/m, sigma_th_h = "
                  "%.5g Pa; sigma_t / sigma_th_h = %.3f\n",
                  w.s_h, w.kappa_h, w.sigma_th_h, w.sigma_t / w.sigma_th_h);
      std::printf("peak slab stress (Love-Weber, tension +): total %.4g Pa = contact %.4g + capillary at contact "
                  "bonds %.4g + capillary at gap bridges %.4g\n",
                  w.peak_total, w.peak_contact, w.peak_cap_contact, w.peak_cap_gap);
      s << "tension_n," << w.n << "\nn_glued," << w.n_glued << "\nn_slab," << w.n_slab << "\nphi," << w.phi
        << "\nz," << w.z << "\ngap_fraction," << w.gap_fraction << "\nmean_d_m," << w.mean_d << "\ns," << w.s
        << "\nkappa_N_per_m," << w.kappa << "\nkappa_2pi_gamma_N_per_m," << w.kappa_2pi << "\nV_b_m3," << w.V_b
        << "\ns_rup_m," << w.s_rup << "\ndt_s," << w.dt << "\ndt_pair_s," << w.dt_pair << "\ndt_net_prepared_s,"
        << w.dt_net_prepared << "\ndt_net_start_s," << w.dt_net_start << "\ndt_net_min_s," << w.dt_net_min
        << "\ndt_over_net_max," << w.dt_over_net_max << "\ndt_lowered," << w.dt_lowered << "\ninertial_ratio," << w.inertial_ratio
        << "\nsigma_initial_Pa," << w.sigma_initial << "\nsigma_t_Pa," << w.sigma_t << "\nstrain_peak,"
        << w.strain_peak << "\nsigma_th_Pa," << w.sigma_th << "\nsigma_th_s1_Pa," << w.sigma_th_s1
        << "\nsigma_eq5_Pa," << w.sigma_eq5 << "\nratio_sigma_t_sigma_th," << ratio << "\nratio_sigma_t_sigma_th_s1,"
        << ratio1 << "\npeak_slab_total_Pa," << w.peak_total << "\npeak_slab_contact_Pa," << w.peak_contact
        << "\npeak_slab_cap_contact_bonds_Pa," << w.peak_cap_contact << "\npeak_slab_cap_gap_bonds_Pa,"
        << w.peak_cap_gap << "\nseconds_tension_wet," << w.seconds << '\n';
      if (dry) s << "sigma_t_dry_Pa," << d.sigma_t << "\nseconds_tension_dry," << d.seconds << '\n';
      s << "s_h," << w.s_h << "\nkappa_h_N_per_m," << w.kappa_h << "\nsigma_th_h_Pa," << w.sigma_th_h
        << "\nratio_sigma_t_sigma_th_h," << w.sigma_t / w.sigma_th_h << '\n';
      std::ofstream th(out + "/tensile_theory.dat");
      th << "# label sigma_Pa\n\"measured\" " << w.sigma_t << "\n\"Eq. 6 with s\" " << w.sigma_th
         << "\n\"Eq. 6, s = 1\" " << w.sigma_th_s1 << "\n\"Eq. 5, actual bonds\" " << w.sigma_eq5 << '\n';
      plots.push_back("tensile_cohesion.gp");
      plots.push_back("tensile_cohesion_theory.gp");
    }
    if (do_s) {
      auto cs = c;
      cs.n = n_shear;
      const auto pk = tensile_scene::make_packing(cs);
      std::ofstream sh(out + "/shear_curves.csv");
      sh << "wet,sigma_n_target_Pa,strain,tau_Pa,sigma_n_Pa,H_m\n";
      std::ofstream yp(out + "/yield_points.csv");
      yp << "wet,sigma_n_target_Pa,sigma_n_Pa,tau_yield_Pa,tau_sd_Pa,tau_peak_Pa,phi,z,gap_fraction,sigma_th_Pa,"
            "sigma_th_s1_Pa,inertial_number,sigma_n_peak_Pa,strain_peak,kappa_N_per_m,s,mean_d_m,gravity_m_s2,weight_Pa,"
            "kappa_h_N_per_m,s_h,sigma_th_h_Pa\n";
      std::vector<double> wsn, wtau, dsn, dtau, wpeak, dpeak, wsnp, dsnp;
      double sth = 0, sth1 = 0, sthh = 0;
      for (int wet = 1; wet >= (dry ? 0 : 1); --wet) {
        auto cw = cs;
        if (!wet) cw.gamma = 0;
        for (double sn : sigmas) {
          auto scc = sc;
          scc.sigma_n = sn;
          const auto r = tensile_scene::run_shear(cw, pk, scc);
          if (r.weight > 0)
            std::printf("shear %s: weight of the sample %.4g Pa (sigma_n below: mid-height, top plate + half of it)\n",
                        wet ? "wet" : "dry", r.weight);
          std::printf("shear %s sigma_n = %.4g Pa: tau_yield = %.4g +- %.2g Pa, tau_peak = %.4g Pa at sigma_n = %.4g Pa "
                      "(strain %.3g), phi = %.4f, z = %.3f, I = %.2g, %.1f s\n",
                      wet ? "wet" : "dry", r.sigma_n, r.tau_yield, r.tau_sd, r.tau_peak, r.sigma_n_peak, r.strain_peak,
                      r.sample.phi, r.sample.z, r.inertial_number, r.sample.seconds);
          print_dt(wet ? "shear wet" : "shear dry", r.sample);
          for (const auto& q : r.curve)
            sh << wet << ',' << sn << ',' << q.strain << ',' << q.tau << ',' << q.sigma_n << ',' << q.H << '\n';
          sh << "\n\n";
          yp << wet << ',' << sn << ',' << r.sigma_n << ',' << r.tau_yield << ',' << r.tau_sd << ',' << r.tau_peak
             << ',' << r.sample.phi << ',' << r.sample.z << ',' << r.sample.gap_fraction << ','
             << r.sample.sigma_th << ',' << r.sample.sigma_th_s1 << ',' << r.inertial_number << ','
             << r.sigma_n_peak << ',' << r.strain_peak << ',' << r.sample.kappa << ',' << r.sample.s << ','
             << r.sample.mean_d << ',' << scc.gravity << ',' << r.weight << ',' << r.sample.kappa_h << ','
             << r.sample.s_h << ',' << r.sample.sigma_th_h << '\n';
          (wet ? wsn : dsn).push_back(r.sigma_n);
          (wet ? wtau : dtau).push_back(r.tau_yield);
          (wet ? wpeak : dpeak).push_back(r.tau_peak);
          (wet ? wsnp : dsnp).push_back(r.sigma_n_peak);
          if (wet) { sth += r.sample.sigma_th; sth1 += r.sample.sigma_th_s1; sthh += r.sample.sigma_th_h; }
        }
      }
      if (sigmas.size() >= 2) {
        sth /= double(sigmas.size());
        sth1 /= double(sigmas.size());
        sthh /= double(sigmas.size());
        const auto yw = tensile_scene::fit_yield_line(wsn, wtau);
        const double cth = yw.mu * sth, cth1 = yw.mu * sth1;
        std::printf("yield line (wet): tau = %.4f sigma_n + %.4g Pa; sigma_t = c / mu = %.4g Pa\n", yw.mu, yw.c,
                    yw.c / yw.mu);
        std::printf("cohesion: c = %.4g Pa, c_th (Eq. 8, mu of the fit, mean sigma_th) = %.4g Pa (s = 1: %.4g Pa); "
                    "c / c_th = %.3f (s = 1: %.3f)\n",
                    yw.c, cth, cth1, yw.c / cth, yw.c / cth1);
        s << "shear_n," << n_shear << "\ngravity_m_s2," << sc.gravity << "\nmu_wet," << yw.mu << "\nc_Pa," << yw.c << "\nc_th_Pa," << cth
          << "\nc_th_s1_Pa," << cth1 << "\nratio_c_c_th," << yw.c / cth << "\nratio_c_c_th_s1," << yw.c / cth1
          << "\nsigma_th_shear_mean_Pa," << sth << '\n';
        // the peak yield line: (sigma_n at the peak, tau_peak), the seed's c (see the docs page)
        const auto ywp = tensile_scene::fit_yield_line(wsnp, wpeak);
        std::printf("peak line (wet): tau_peak = %.4f sigma_n + %.4g Pa; c_peak / (mu_peak sigma_th) = %.3f (s = 1: %.3f)\n",
                    ywp.mu, ywp.c, ywp.c / (ywp.mu * sth), ywp.c / (ywp.mu * sth1));
        s << "mu_wet_peak," << ywp.mu << "\nc_peak_Pa," << ywp.c << "\nc_th_peak_Pa," << ywp.mu * sth
          << "\nc_th_peak_s1_Pa," << ywp.mu * sth1 << "\nratio_c_peak_c_th_peak_mu," << ywp.c / (ywp.mu * sth)
          << "\nratio_c_peak_c_th_peak_mu_s1," << ywp.c / (ywp.mu * sth1) << '\n';
        std::printf("harmonic radius (docs/theory.md): c / (mu sigma_th_h) = %.3f (late line), %.3f (peak line); "
                    "mean sigma_th_h = %.4g Pa\n",
                    yw.c / (yw.mu * sthh), ywp.c / (ywp.mu * sthh), sthh);
        s << "sigma_th_h_shear_mean_Pa," << sthh << "\nratio_c_c_th_h," << yw.c / (yw.mu * sthh)
          << "\nratio_c_peak_c_th_peak_mu_h," << ywp.c / (ywp.mu * sthh) << '\n';
        std::ofstream yl(out + "/yield_lines.gp");
        yl << "mu_w = " << yw.mu << "\nc_w = " << yw.c << "\nc_th = " << cth << "\nc_th1 = " << cth1 << '\n';
        yl << "mu_wp = " << ywp.mu << "\nc_wp = " << ywp.c << "\nc_thp = " << ywp.mu * sth << "\nc_thp1 = " << ywp.mu * sth1
           << '\n';
        yl << "sn = \"";
        for (double x : sigmas) yl << x << ' ';
        yl << "\"\n";
        if (dry && dsn.size() >= 2) {
          const auto yd = tensile_scene::fit_yield_line(dsn, dtau);
          std::printf("yield line (dry): tau = %.4f sigma_n + %.4g Pa\n", yd.mu, yd.c);
          s << "mu_dry," << yd.mu << "\nc_dry_Pa," << yd.c << '\n';
          const auto ydp = tensile_scene::fit_yield_line(dsnp, dpeak);
          std::printf("peak line (dry): tau_peak = %.4f sigma_n + %.4g Pa\n", ydp.mu, ydp.c);
          s << "mu_dry_peak," << ydp.mu << "\nc_dry_peak_Pa," << ydp.c << '\n';
          yl << "mu_d = " << yd.mu << "\nc_d = " << yd.c << "\nmu_dp = " << ydp.mu << "\nc_dp = " << ydp.c << '\n';
        } else {
          yl << "mu_d = NaN\nc_d = NaN\nmu_dp = NaN\nc_dp = NaN\n";
        }
        plots.push_back("tensile_cohesion_shear.gp");
      }
    }
    s.close();
#ifdef PENDULAR_DOCS_DIR
    if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
      for (const auto& gp : plots) {
        const std::string cmd = "cd '" + out + "' && gnuplot '" + std::string(PENDULAR_DOCS_DIR) + "/plots/" + gp + "'";
        if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "tensile_cohesion: gnuplot failed on %s\n", gp.c_str());
      }
      std::printf("plots: %s/tensile-cohesion-*.png\n", out.c_str());
    }
#endif
    std::printf("wrote %s/tensile_summary.csv and the curves\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tensile_cohesion: %s\n", e.what());
    return 1;
  }
  return 0;
}
