// triaxial: the triaxial test to the critical state of seed 002 (dry and wet,
// constant-suction toroidal bridges), with the seed's measurements.
//
//   triaxial [--n N] [--suction kPa | --dry] [--confining kPa] [--strain eps]
//            [--inertial I] [--E Pa] [--meniscus toroidal|exact] [--seed k]
//            [--friction-limit contact|contact_capillary|contact_capillary_viscous]
//            [--wet-only] [--mu-prep mu] [--packing FILE] [--out DIR] [--sweep]
//
// Default: 2,000 spheres (d uniform in 18-22 um, rho 2500, Hertz-Mindlin with
// E softened to 0.1 GPa, nu 0.25, e 0.2, mu 0.5), sigma_3 = 10 kPa, dry and wet
// (S = 100 kPa) runs to 0.4 axial strain (the seed's). Writes DIR/triaxial_dry.csv,
// DIR/triaxial_wet.csv, DIR/summary.txt and PNG plots when gnuplot is installed
// (scripts docs/plots/triaxial.gp, docs/plots/triaxial_sweep.gp). --sweep: a small sample (500 spheres) at two
// confining stresses and several suctions; fits M_w of seed 002 Eq. 12 with
// M_s = 0.73 and with the measured dry M_s (theory/fit.hpp) and compares with
// Table 2 (DIR/sweep.csv, DIR/sweep.txt). --mu-prep: friction during the dry
// consolidation (default 0.1; 0 gives a denser, 0.5 a looser start). --packing FILE:
// the consolidated packing is read from FILE if it exists (its settings must be those
// of the run), else consolidated and written there (atomically), so runs that differ
// only in the shear (suction, friction limit) consolidate once.
// Scene and measurements: examples/triaxial/scene.hpp; docs:
// docs/examples/triaxial.md.
#include <cmath>
#include <cstdio>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <unistd.h>

#include "scene.hpp"
#include <pendular/core/text.hpp>
#include <pendular/theory/critical_state.hpp>
#include <pendular/theory/fit.hpp>

using namespace pendular;
namespace sc = triaxial_scene;

namespace {

void header(std::FILE* f) {
  std::fprintf(f,
               "strain,eps_v,q,p,p_cont,q_cont,p_cap,q_cap,sigma1,sigma3,q_over_p,e,S_r,Z_s,Z_w,dDs,dG,dDsG,dDw,"
               "M_s_sff,M_w_sff,unbalanced,f_cont0,f_cap0,f_cap_max\n");
}
void row(std::FILE* f, const sc::triaxial_row& r) {
  std::fprintf(f, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
               r.strain, r.eps_v, r.q, r.p, r.p_cont, r.q_cont, r.p_cap, r.q_cap, r.sigma1, r.sigma3,
               r.p > 0 ? r.q / r.p : 0.0, r.e, r.S_r, r.Z_s, r.Z_w, r.dDs, r.dG, r.dDsG, r.dDw, r.M_s_sff, r.M_w_sff,
               r.unbalanced, r.f_cont0, r.f_cap0, r.f_cap_max);
  std::fflush(f);
}
const char* limit_name(dem::friction_limit l) {
  return l == dem::friction_limit::contact             ? "contact"
         : l == dem::friction_limit::contact_capillary ? "contact_capillary"
                                                       : "contact_capillary_viscous";
}
void print_summary(std::FILE* f, const char* label, const sc::triaxial_config& c, const sc::triaxial_summary& s) {
  std::fprintf(f,
               "%s: n = %zu, sigma_3 = %.4g kPa, suction = %.4g kPa, friction limit %s, mu_prep %.3g, seed %u, dt = %.3g s (end %.3g s), eps_dot = %.3g 1/s, I = %.2g, steps = %llu\n"
               "  start: e0 = %.4f, p0 = %.4g kPa, S_r0 = %.4g %%\n"
               "  critical state (mean over eps_1 in [%.2f, %.2f]): q = %.4g kPa, p = %.4g kPa, p_cont = %.4g kPa,"
               " q_cont = %.4g kPa, M = q/p = %.4f, q_cont/p_cont = %.4f, e = %.4f, S_r = %.4g %%\n"
               "  omega_s = %.3f, omega_w = %.3f, dD^s = %.4f, dG^sf = %.4f, dD^sG^sf = %.4f, dD^w = %.4f,"
               " M_s(Eq.20) = %.4f, M_w(Eq.21) = %.4f\n"
               "  unbalanced force ratio: mean %.4g, max %.4g\n"
               "  forces: f_cont0 = %.4g N, f_cap0 = %.4g N, f_cap_max = %.4g N, Bo = f_cap_max / (p d_mean^2) = %.4g\n",
               label, c.n, c.confining / 1e3, c.suction / 1e3, limit_name(c.limit), c.mu_prep, static_cast<unsigned>(c.seed), s.dt, s.dt_end, s.strain_rate, s.inertial,
               static_cast<unsigned long long>(s.steps), s.e0, s.p0 / 1e3, 100 * s.S_r0, c.strain_max * 2 / 3,
               c.strain_max, s.q / 1e3, s.p / 1e3, s.p_cont / 1e3, s.q_cont / 1e3, s.M,
               s.p_cont > 0 ? s.q_cont / s.p_cont : 0.0, s.e, 100 * s.S_r, s.Z_s, s.Z_w, s.dDs,
               s.dG, s.dDsG, s.dDw, s.M_s_sff, s.M_w_sff, s.uf_mean, s.uf_max, s.f_cont0, s.f_cap0, s.f_cap_max,
               s.p > 0 ? s.f_cap_max / (s.p * sc::mean_diameter(c) * sc::mean_diameter(c)) : 0.0);
}

sc::triaxial_summary run_one(const sc::triaxial_config& c, const sc::triaxial_packing& pk, const std::string& csv) {
  sc::triaxial_summary s;
  std::FILE* f = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
  if (f) header(f);
  sc::shear(c, pk, s, [&](const sc::triaxial_row& r) {
    if (f) row(f, r);
  });
  if (f) std::fclose(f);
  return s;
}

// Progress on stderr, one line rewritten in place per stage: every 5,000 servo steps,
// every shear row with the remaining time, a newline at the end of each stage.
void print_progress(const sc::triaxial_progress& ev) {
  if (ev.done) {
    std::fprintf(stderr, "\n");
    return;
  }
  if (ev.what != sc::triaxial_progress::stage::shear) {
    if (ev.steps % 5000 == 0)
      std::fprintf(stderr, "\r%s: step %llu  sigma = %.4g %.4g %.4g Pa  UF = %.3g      ", sc::to_string(ev.what),
                   static_cast<unsigned long long>(ev.steps), ev.sigma[0], ev.sigma[1], ev.sigma[2], ev.unbalanced);
    return;
  }
  const auto& row = *ev.row;
  std::fprintf(stderr, "\rshear: eps = %.3f  q/p = %.3f  e = %.3f  UF = %.3g  eta %.0f s     ", row.strain,
               row.p > 0 ? row.q / row.p : 0.0, row.e, row.unbalanced,
               ev.seconds * double(ev.rows - ev.row_index - 1) / double(ev.row_index + 1));
}

void plots(const std::string& out, const char* script) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    std::fprintf(stderr, "triaxial: gnuplot not found, no PNG written\n");
    return;
  }
  const std::string gp = std::string(PENDULAR_DOCS_DIR) + "/plots/" + script;
  const std::string cmd = "cd '" + out + "' && gnuplot '" + gp + "'";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "triaxial: gnuplot failed\n");
}

sc::triaxial_packing consolidate_logged(const sc::triaxial_config& c) {
  std::fprintf(stderr, "triaxial: consolidating %zu spheres to %.4g kPa\n", c.n, c.confining / 1e3);
  return sc::consolidate(c);
}

// ---- packing files ------------------------------------------------------------------
// Text: a title line, one line of the settings that decide the consolidation
// (name=value), the box (lo, hi), the step, then "x y z R" per sphere [m, s]; numbers
// with 17 digits, so a packing read back is the packing written, to the bit.
constexpr const char* packing_title = "# pendular triaxial packing 1";

// The shortest text that reads back as v (std::to_chars).
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::pair<std::string, double>> packing_settings(const sc::triaxial_config& c) {
  return {{"n", double(c.n)},           {"seed", double(c.seed)},
          {"confining", c.confining},   {"mu_prep", c.mu_prep},
          {"mu_wall", c.mu_wall},       {"E", c.E},
          {"nu", c.nu},                 {"restitution", c.restitution},
          {"rho", c.rho},               {"d_min", c.d_min},
          {"d_max", c.d_max},           {"inertial", c.inertial},
          {"dt_safety", c.dt_safety},   {"dt_network", c.dt_network},
          {"consolidation_tol", c.consolidation_tol}};
}

void write_packing(const std::string& path, const sc::triaxial_config& c, const sc::triaxial_packing& pk) {
  const std::string tmp = path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write packing file '" + tmp + "'");
  std::fprintf(f, "%s\n", packing_title);
  for (const auto& [k, v] : packing_settings(c)) std::fprintf(f, "%s=%s ", k.c_str(), shortest(v).c_str());
  std::fprintf(f, "\n%.17g %.17g %.17g %.17g %.17g %.17g\n%.17g\n", pk.lo[0], pk.lo[1], pk.lo[2], pk.hi[0], pk.hi[1],
               pk.hi[2], pk.dt);
  for (std::size_t i = 0; i < pk.R.size(); ++i)
    std::fprintf(f, "%.17g %.17g %.17g %.17g\n", pk.x[i], pk.y[i], pk.z[i], pk.R[i]);
  const bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write packing file '" + tmp + "'");
  std::filesystem::rename(tmp, path);  // readers never see a partial file
}

// Reads a packing written by write_packing; its settings must equal the run's
// (parse_error naming the file, line and field otherwise).
sc::triaxial_packing read_packing(const std::string& path, const sc::triaxial_config& c) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read packing file '" + path + "'");
  std::string line;
  long ln = 0;
  auto next = [&]() -> std::string_view {
    if (!std::getline(in, line)) throw parse_error(path, ln + 1, "unexpected end of file");
    ++ln;
    return line;
  };
  if (next() != packing_title) throw parse_error(path, ln, std::string("title: expected '") + packing_title + "'");
  {
    const auto tok = text::split_ws(next());
    const auto want = packing_settings(c);
    if (tok.size() != want.size())
      throw parse_error(path, ln, "settings: expected " + std::to_string(want.size()) + " fields, found " +
                                      std::to_string(tok.size()));
    for (std::size_t i = 0; i < want.size(); ++i) {
      const auto eq = tok[i].find('=');
      if (eq == std::string_view::npos || tok[i].substr(0, eq) != want[i].first)
        throw parse_error(path, ln, "field " + std::to_string(i + 1) + ": expected '" + want[i].first + "=...'");
      const double v = text::to_double(tok[i].substr(eq + 1), text::field_loc{path, ln, i + 1, want[i].first});
      if (v != want[i].second)
        throw parse_error(path, ln, "field " + want[i].first + ": the packing has " + shortest(v) + ", this run needs " +
                                        shortest(want[i].second) + " (consolidate again: remove the file or name another)");
    }
  }
  sc::triaxial_packing pk;
  {
    const auto r = text::split_row(next(), path, ln, ' ');
    r.expect_size(6);
    for (int a = 0; a < 3; ++a) {
      pk.lo[a] = r.number(std::size_t(a));
      pk.hi[a] = r.number(std::size_t(a) + 3);
    }
    const auto d = text::split_row(next(), path, ln, ' ');
    d.expect_size(1);
    pk.dt = d.number(0);
  }
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto r = text::split_row(next(), path, ln, ' ');
    r.expect_size(4);
    pk.x.push_back(r.number(0));
    pk.y.push_back(r.number(1));
    pk.z.push_back(r.number(2));
    pk.R.push_back(r.number(3));
    if (!(pk.R.back() > 0)) throw parse_error(path, ln, "field 4 (R): radius must be > 0 m");
  }
  if (std::getline(in, line)) throw parse_error(path, ln + 1, "more spheres than n = " + std::to_string(c.n));
  return pk;
}

sc::triaxial_packing load_or_consolidate(const sc::triaxial_config& c, const std::string& path) {
  sc::check(c);
  if (std::filesystem::exists(path)) {
    auto pk = read_packing(path, c);
    std::fprintf(stderr, "triaxial: packing read from %s\n", path.c_str());
    return pk;
  }
  auto pk = consolidate_logged(c);
  write_packing(path, c, pk);
  std::fprintf(stderr, "triaxial: packing written to %s\n", path.c_str());
  return pk;
}

}  // namespace

int main(int argc, char** argv) {
  sc::triaxial_config c;
  c.progress = print_progress;
  std::string out = "triaxial-out";
  double suction_kpa = 100;
  std::string packing_file;
  bool dry_only = false, wet_only = false, sweep = false, n_set = false;
  // option values are parsed strictly (pendular/core/text.hpp): a value that is not a
  // finite number (an integer for --n, --seed) is a usage error naming the option
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string_view a = argv[i];
      auto val = [&]() -> const char* {
        if (i + 1 >= argc) {
          std::fprintf(stderr, "triaxial: %s needs a value\n", argv[i]);
          std::exit(64);
        }
        return argv[++i];
      };
      auto num = [&]() { return text::option_double(a, val()); };
      if (a == "--n") { c.n = text::option_integer<std::size_t>(a, val(), 1); n_set = true; }
      else if (a == "--suction") suction_kpa = num();
      else if (a == "--dry") dry_only = true;
      else if (a == "--wet-only") wet_only = true;
      else if (a == "--confining") c.confining = 1e3 * num();
      else if (a == "--strain") c.strain_max = num();
      else if (a == "--inertial") c.inertial = num();
      else if (a == "--E") c.E = num();
      else if (a == "--seed") c.seed = text::option_integer<std::uint32_t>(a, val());
      else if (a == "--meniscus") {
        const std::string_view m = val();
        if (m == "exact") c.meniscus = force::meniscus_model::exact;
        else if (m == "toroidal") c.meniscus = force::meniscus_model::toroidal;
        else throw invalid_parameter("--meniscus", "'" + std::string(m) + "'", "toroidal or exact");
      }
      else if (a == "--friction-limit") {
        const std::string_view m = val();
        if (m == "contact") c.limit = dem::friction_limit::contact;
        else if (m == "contact_capillary") c.limit = dem::friction_limit::contact_capillary;
        else if (m == "contact_capillary_viscous") c.limit = dem::friction_limit::contact_capillary_viscous;
        else
          throw invalid_parameter("--friction-limit", "'" + std::string(m) + "'",
                                  "contact, contact_capillary or contact_capillary_viscous");
      }
      else if (a == "--out") out = val();
      else if (a == "--sweep") sweep = true;
      else if (a == "--quiet") c.progress = nullptr;
      else if (a == "--mu-prep") c.mu_prep = num();
      else if (a == "--packing") packing_file = val();
      else { std::fprintf(stderr, "triaxial: unknown option %s\n", argv[i]); return 64; }
    }
  } catch (const invalid_parameter& e) {
    std::fprintf(stderr, "triaxial: %s\n", e.what());
    return 64;
  }
  if (suction_kpa <= 0) dry_only = true;
  try {
    std::filesystem::create_directories(out);
    if (!sweep) {
      const auto pk = packing_file.empty() ? consolidate_logged(c) : load_or_consolidate(c, packing_file);
      std::FILE* sf = std::fopen((out + "/summary.txt").c_str(), "w");
      sc::triaxial_config cd = c;
      cd.suction = 0;
      if (wet_only && !dry_only) {
        sc::triaxial_config cw = c;
        cw.suction = 1e3 * suction_kpa;
        const auto sw = run_one(cw, pk, out + "/triaxial_wet.csv");
        print_summary(stdout, "wet", cw, sw);
        if (sf) print_summary(sf, "wet", cw, sw);
        if (sf) std::fclose(sf);
        return 0;
      }
      const auto sd = run_one(cd, pk, out + "/triaxial_dry.csv");
      print_summary(stdout, "dry", cd, sd);
      if (sf) print_summary(sf, "dry", cd, sd);
      if (!dry_only) {
        sc::triaxial_config cw = c;
        cw.suction = 1e3 * suction_kpa;
        const auto sw = run_one(cw, pk, out + "/triaxial_wet.csv");
        print_summary(stdout, "wet", cw, sw);
        if (sf) print_summary(sf, "wet", cw, sw);
        // seed 002 Eq. 12, q = M_s p_cont + M_w p_cap, from one point: with the seed's M_s and with ours
        const double Mw_seed = (sw.q - theory::seed002::M_s * sw.p_cont) / (sw.p - sw.p_cont);
        const double Mw_own = (sw.q - sd.M * sw.p_cont) / (sw.p - sw.p_cont);
        std::printf("trend: M_wet / M_dry = %.4f (seed 002: > 1 at low p)\n", sw.M / sd.M);
        std::printf("M_dry = %.4f vs seed 002 M_s = %.2f (ratio %.3f)\n", sd.M, theory::seed002::M_s,
                    sd.M / theory::seed002::M_s);
        std::printf("M_w (Eq. 12, one point): %.3f with the measured M_s, %.3f with the seed's 0.73\n", Mw_own, Mw_seed);
        if (sf)
          std::fprintf(sf, "trend: M_wet / M_dry = %.4f\nM_w (Eq. 12, one point): %.4f with the measured M_s, %.4f with 0.73\n",
                       sw.M / sd.M, Mw_own, Mw_seed);
      } else {
        std::printf("M_dry = %.4f vs seed 002 M_s = %.2f (ratio %.3f)\n", sd.M, theory::seed002::M_s,
                    sd.M / theory::seed002::M_s);
      }
      if (sf) std::fclose(sf);
      plots(out, "triaxial.gp");
      return 0;
    }
    // ---- sweep ----
    if (!n_set) c.n = 500;
    const std::vector<double> conf = {10e3, 40e3};
    const std::vector<double> suctions = {0, 20e3, 100e3, 700e3};
    std::FILE* f = std::fopen((out + "/sweep.csv").c_str(), "w");
    if (f) std::fprintf(f, "suction_kPa,confining_kPa,q,p,p_cont,M,e,S_r,Z_s,Z_w,dDw,M_w_sff,uf_mean\n");
    std::vector<std::vector<theory::cs_sample>> groups(suctions.size());
    std::vector<double> Sr(suctions.size(), 0.0), Mw_sff(suctions.size(), 0.0);
    std::vector<theory::cs_sample> dry;
    for (double s3 : conf) {
      sc::triaxial_config cc = c;
      cc.confining = s3;
      cc.progress = nullptr;
      std::fprintf(stderr, "sweep: consolidating %zu spheres to %.4g kPa\n", cc.n, s3 / 1e3);
      const auto pk = sc::consolidate(cc);
      for (std::size_t k = 0; k < suctions.size(); ++k) {
        cc.suction = suctions[k];
        const auto s = run_one(cc, pk, "");
        std::fprintf(stderr, "sweep: sigma_3 = %.4g kPa, S = %.4g kPa: M = %.4f, S_r = %.3g %%, UF = %.3g\n",
                     s3 / 1e3, suctions[k] / 1e3, s.M, 100 * s.S_r, s.uf_mean);
        if (f) {
          std::fprintf(f, "%g,%g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", suctions[k] / 1e3,
                       s3 / 1e3, s.q, s.p, s.p_cont, s.M, s.e, s.S_r, s.Z_s, s.Z_w, s.dDw, s.M_w_sff, s.uf_mean);
          std::fflush(f);
        }
        const theory::cs_sample cs{s.p, suctions[k] > 0 ? s.p_cont : s.p, s.q, s.e};
        groups[k].push_back(cs);
        if (suctions[k] == 0) dry.push_back(cs);
        Sr[k] += s.S_r / double(conf.size());
        Mw_sff[k] += s.M_w_sff / double(conf.size());
      }
    }
    if (f) std::fclose(f);
    // dry M_s: q = M_s p through the origin (Eq. 5)
    double num = 0, den = 0;
    for (const auto& d : dry) {
      num += d.q * d.p;
      den += d.p * d.p;
    }
    const double Ms = num / den;
    std::FILE* t = std::fopen((out + "/sweep.txt").c_str(), "w");
    auto both = [&](const char* fmt, auto... args) {
      std::printf(fmt, args...);
      if (t) std::fprintf(t, fmt, args...);
    };
    both("dry M_s (fit of q = M_s p over %zu confining stresses) = %.4f; seed 002: %.2f\n", dry.size(), Ms,
         theory::seed002::M_s);
    both("suction_kPa  S_r_%%  M_w(M_s=0.73)  +-  M_w(M_s=measured)  +-  2/5 dD^w   | seed S_r_%%  M_w\n");
    for (std::size_t k = 1; k < suctions.size(); ++k) {
      const auto a = theory::fit_capillary_stress_ratio(groups[k], theory::seed002::M_s);
      const auto b = theory::fit_capillary_stress_ratio(groups[k], Ms);
      const theory::seed002::table2_row* ref = nullptr;
      for (const auto& r : theory::seed002::table2)
        if (!r.dry && std::abs(r.suction - suctions[k]) < 1) ref = &r;
      both("%10.0f  %6.3g  %13.3f  %5.3f  %17.3f  %5.3f  %9.3f   | %10.3g  %.2f\n", suctions[k] / 1e3, 100 * Sr[k],
           a.value, a.std_error, b.value, b.std_error, Mw_sff[k], ref ? ref->S_r_percent : -1.0,
           ref ? ref->M_w : -1.0);
    }
    if (t) std::fclose(t);
    plots(out, "triaxial_sweep.gp");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triaxial: %s\n", e.what());
    return 1;
  }
}
