// Two spheres in LAMMPS with the pair style pendular: the force LAMMPS reports equals
// pendular's laws called directly (contact law + capillary law at the same gap) to
// 1e-12 relative, in overlap and across the gap up to rupture, and is exactly 0 past
// the rupture distance, where the bridge's liquid is back in the films (films +
// bridge conserved). Every closed-form capillary law, Hooke and Hertz contacts; and
// constant suction (law gorge): force and bridge volume of force::gorge called
// directly, the volume drawn from the reservoir equal to the bridge's.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <pendular/force/capillary/gorge.hpp>
#include <pendular/force/capillary/registry.hpp>
#include <pendular/force/capillary/gorge_table.hpp>
#include <pendular/force/capillary/tabulated.hpp>
#include <pendular/force/contact/hertz.hpp>
#include <pendular/force/contact/linear.hpp>

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "pair_pendular.h"

namespace {
int fails = 0, passes = 0;
void check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  (ok ? passes : fails) += 1;
}

constexpr double R1 = 5e-4, R2 = 7e-4, V = 1e-12, film0 = 1e-12, gamma_ = 0.072, theta = 0.2, rho = 2500;

// A LAMMPS instance with the style registered, an SI box of 2 cm and the two spheres
// (1 mm at the origin, 1.4 mm at x = 1.1 mm, density 2500).
LAMMPS_NS::LAMMPS* two_sphere_box() {
  const char* args[] = {"two_spheres", "-log", "none", "-screen", "none", nullptr};
  auto* lmp = new LAMMPS_NS::LAMMPS(5, const_cast<char**>(args), MPI_COMM_WORLD);
  pendular_lammps_register(lmp);
  for (const char* c : {"units si", "atom_style sphere", "atom_modify map array", "newton off", "comm_modify vel yes",
                        "boundary f f f", "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01", "create_box 1 box",
                        "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.0011 0 0", "set atom 1 diameter 1e-3",
                        "set atom 2 diameter 1.4e-3", "set group all density 2500"})
    lmp->input->one(c);
  return lmp;
}


// law: pendular's law object, called directly for the reference; extra: words after
// the law's name in the pair_style command besides gamma, theta and volume.
template <class Law>
void run_case(const std::string& law_name, const Law& law, bool hertz, const std::string& extra = "") {
  auto* lmp = two_sphere_box();
  auto cmd = [&](const std::string& c) { lmp->input->one(c); };
  const std::string contact = hertz ? "hertz 7e7 0.25 0.5" : "hooke 1000 285.7 0.6 0.6";
  cmd("fix film all property/atom d_film");
  cmd("set group all d_film 1e-12");
  cmd("pair_style pendular " + contact + " friction 0.4 capillary " + law_name +
      " gamma 0.072 theta 0.2 volume 1e-12 " + extra + " lubrication 1e-3 5e-7");
  cmd("pair_coeff * *");
  cmd("timestep 1e-7");
  cmd("compute p all pair pendular");
  cmd("thermo_style custom step c_p[1]");

  // pendular called directly
  const double m1 = rho * 4.0 / 3 * M_PI * R1 * R1 * R1, m2 = rho * 4.0 / 3 * M_PI * R2 * R2 * R2;
  const double Reff = R1 * R2 / (R1 + R2), meff = m1 * m2 / (m1 + m2);
  auto contact_force = [&](double delta) {
    if (hertz) {
      const pendular::force::hertz_mindlin<double> h(7e7, 0.25, 0.5);
      return h(h.pair_unchecked(Reff, meff), delta, 0.0).elastic;
    }
    const pendular::force::linear_spring_dashpot<double> l(1000, 285.7, pendular::force::damping_kind::restitution,
                                                           0.6, 0.6);
    return l(l.pair_unchecked(Reff, meff), delta, 0.0).elastic;
  };
  double s_rup = 0;
  s_rup = law.rupture_distance(law.pair(R1, R2, V));
  auto reference = [&](double s) { return (s < 0 ? contact_force(-s) : 0.0) + law(law.pair(R1, R2, V), s); };

  const std::string tag = law_name + (hertz ? " (hertz)" : " (hooke)");
  const int i2 = lmp->atom->map(2), i1 = lmp->atom->map(1);
  // the gap as any pair code forms it: |x_j - x_i| - (R_i + R_j)
  auto gap_of = [&] {
    return (lmp->atom->x[i2][0] - lmp->atom->x[i1][0]) - (lmp->atom->radius[i1] + lmp->atom->radius[i2]);
  };
  auto liquid = [&] {
    const auto* p = static_cast<double*>(lammps_extract_compute(lmp, "p", 0, 1));
    return p[1] + p[2];
  };
  auto bridges = [&] { return static_cast<double*>(lammps_extract_compute(lmp, "p", 0, 1))[0]; };
  // contact (overlap 1e-4 m): the bridge forms
  std::vector<double> fractions = {-1, 0.0, 0.1, 0.3, 0.6, 0.9, 0.999};
  double worst = 0;
  for (double q : fractions) {
    const double x2 = q < 0 ? 0.0011 : R1 + R2 + q * s_rup;
    char c[96];
    std::snprintf(c, sizeof c, "set atom 2 x %.17g", x2);
    cmd(c);
    cmd("run 1");
    const double s = gap_of(), f = lmp->atom->f[i2][0], ref = reference(s);
    const double rel = std::abs(f - ref) / std::abs(ref);
    worst = std::max(worst, rel);
    char w[200];
    std::snprintf(w, sizeof w, "%s: gap %.6g m: LAMMPS %.17g N, pendular %.17g N, relative %.2g", tag.c_str(), s, f,
                  ref, rel);
    check(rel <= 1e-12 && std::abs(lmp->atom->f[i1][0] + f) <= 1e-12 * std::abs(ref), w);
    check(bridges() == 1, tag + ": one bridge");
  }
  // past rupture: nothing, and the liquid back in the films
  char c[96];
  std::snprintf(c, sizeof c, "set atom 2 x %.17g", R1 + R2 + 1.001 * s_rup);
  cmd(c);
  cmd("run 1");
  check(lmp->atom->f[i2][0] == 0.0 && lmp->atom->f[i1][0] == 0.0, tag + ": force exactly 0 past rupture");
  check(bridges() == 0, tag + ": no bridge past rupture");
  const double* film = lmp->atom->dvector[0];
  const double total = film[i1] + film[i2];
  check(std::abs(total - 2 * film0) <= 1e-12 * 2 * film0 && std::abs(liquid() - 2 * film0) <= 1e-12 * 2 * film0,
        tag + ": films hold all the liquid again");
  std::printf("     %s: worst relative force difference %.3g\n", tag.c_str(), worst);
  delete lmp;
}
// law: pendular's constant-suction law for the reference (force::gorge, or
// force::gorge_table built as the style builds it from `extra`).
template <class Law>
void run_suction(double suction, const Law& law, const std::string& extra = "") {
  auto* lmp = two_sphere_box();
  auto cmd = [&](const std::string& c) { lmp->input->one(c); };
  // no films: constant suction draws from the reservoir
  cmd("pair_style pendular hooke 1000 285.7 0.6 0.6 friction 0.4 capillary gorge gamma 0.072 theta 0.2 suction " +
      std::to_string(suction) + " " + extra);
  cmd("pair_coeff * *");
  cmd("timestep 1e-7");
  cmd("compute p all pair pendular");
  cmd("thermo_style custom step c_p[1]");
  const auto p = law.pair(R1, R2);
  const double s_max = law.rupture_distance(p);
  const pendular::force::linear_spring_dashpot<double> l(1000, 285.7, pendular::force::damping_kind::restitution,
                                                         0.6, 0.6);
  const double m1 = rho * 4.0 / 3 * M_PI * R1 * R1 * R1, m2 = rho * 4.0 / 3 * M_PI * R2 * R2 * R2;
  const auto pc = l.pair_unchecked(R1 * R2 / (R1 + R2), m1 * m2 / (m1 + m2));
  const int i2 = lmp->atom->map(2), i1 = lmp->atom->map(1);
  const std::string tag = "gorge, suction " + std::to_string(suction) + " Pa" + (extra.empty() ? "" : ", " + extra);
  auto wet = [&] { return static_cast<double*>(lammps_extract_compute(lmp, "p", 0, 1)); };
  for (double q : {-1.0, 0.0, 0.2, 0.5, 0.9, 0.999}) {
    const double x2 = q < 0 ? 0.0011 : R1 + R2 + q * s_max;
    char c[96];
    std::snprintf(c, sizeof c, "set atom 2 x %.17g", x2);
    cmd(c);
    cmd("run 1");
    const double s = (lmp->atom->x[i2][0] - lmp->atom->x[i1][0]) - (lmp->atom->radius[i1] + lmp->atom->radius[i2]);
    const auto ev = law.evaluate(p, s);
    const double ref = ev.f + (s < 0 ? l(pc, -s, 0.0).elastic : 0.0), f = lmp->atom->f[i2][0];
    const double rel = std::abs(f - ref) / std::abs(ref);
    char w[220];
    std::snprintf(w, sizeof w, "%s: gap %.6g m: LAMMPS %.17g N, pendular %.17g N, relative %.2g; volume %.6g m^3",
                  tag.c_str(), s, f, ref, rel, ev.volume);
    check(rel <= 1e-12, w);
    check(wet()[0] == 1 && std::abs(wet()[1] - ev.volume) <= 1e-12 * ev.volume &&
              std::abs(wet()[6] - ev.volume) <= 1e-12 * ev.volume,
          tag + ": one bridge, its volume = gorge's, drawn from the reservoir");
  }
  char c[96];
  std::snprintf(c, sizeof c, "set atom 2 x %.17g", R1 + R2 + 1.001 * s_max);
  cmd(c);
  cmd("run 1");
  check(lmp->atom->f[i2][0] == 0.0 && wet()[0] == 0 && std::abs(wet()[6]) <= 1e-27,
        tag + ": past the largest gap: force 0, no bridge, the volume back in the reservoir");
  delete lmp;
}
// Irreversible bonds are remembered after the pair leaves the neighbour list: a bridge
// forms at contact and breaks, the spheres part far beyond the cut-off and the skin
// (each `run 1` rebuilds the list, dropping the pair and its history) and touch again.
// Reversible: a new bridge forms; irreversible: none.
void run_rebond(const std::string& bonds) {
  auto* lmp = two_sphere_box();
  auto cmd = [&](const std::string& c) { lmp->input->one(c); };
  for (const char* c : {"create_atoms 1 single 0.005 0 0", "set atom 3 diameter 1.4e-3", "set atom 3 density 2500",
                        "fix film all property/atom d_film", "set group all d_film 1e-12"})
    cmd(c);
  cmd("pair_style pendular hooke 1000 285.7 0.6 0.6 friction 0.4 capillary willett gamma 0.072 theta 0.2 volume "
      "1e-12 bonds " + bonds);
  cmd("pair_coeff * *");
  cmd("timestep 1e-7");
  cmd("compute p all pair pendular");
  cmd("thermo_style custom step c_p[1]");
  auto bridges = [&] { return static_cast<double*>(lammps_extract_compute(lmp, "p", 0, 1))[0]; };
  auto place = [&](int atom, double x) {
    char c[96];
    std::snprintf(c, sizeof c, "set atom %d x %.17g", atom, x);
    cmd(c);
    cmd("velocity all set 0 0 0");
    cmd("run 1");
  };
  const std::string what = bonds + " bonds: ";
  place(2, 0.0011);
  check(bridges() == 1, what + "a bridge at contact");
  place(2, 0.0014);  // gap 2e-4 m, beyond the rupture gap (1.1e-4 m)
  check(bridges() == 0, what + "it broke");
  place(2, 0.009);  // far beyond cut-off + skin: the pair leaves the neighbour list
  check(bridges() == 0, what + "apart");
  place(2, 0.0011);
  const double expect = bonds == "irreversible" ? 0 : 1;
  check(bridges() == expect, what + (expect ? "a new bridge at the next contact" : "no new bridge at the next contact"));
  // atom 3 never bonded with atom 1: its first contact forms a bridge either way
  place(2, 0.009);
  place(3, -0.0011);
  check(bridges() == 1, what + "a pair that never bonded bonds at contact");
  delete lmp;
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  using pendular::force::make_closed_form;
  for (auto name : pendular::force::closed_form_names)
    std::visit([&](const auto& l) { run_case(std::string(name), l, false); },
               make_closed_form<double>(name, gamma_, theta));
  std::visit([&](const auto& l) { run_case("willett", l, true); }, make_closed_form<double>("willett", gamma_, theta));
  std::visit([&](const auto& l) { run_case("rabinovich", l, true); },
             make_closed_form<double>("rabinovich", gamma_, theta));
  // the tabulated law: a small table (3 x 2 x 2 nodes, the style's 24 gap intervals)
  // built here and written to a file the style reads; the reference is the same
  // file loaded here. Its V/R1^3 floor 1e-4 needs min_fraction >= 0.034 for these radii.
  if (argc > 1) {
    const std::string path = argv[1];
    const pendular::force::table_domain d{1e-4, 1e-2, 2.0, 0.0, 0.3};
    pendular::force::capillary_table::build(d, {3, 2, 2, 24}, 1e-9).save(path);
    auto t = std::make_shared<const pendular::force::capillary_table>(pendular::force::capillary_table::load(path));
    run_case("tabulated", pendular::force::tabulated<double>(gamma_, theta, t), false,
             "table " + path + " min_fraction 0.05");
  }
  for (double S : {1000.0, 10000.0}) run_suction(S, pendular::force::gorge<double>(gamma_, theta, S));
  // tabulated once on radii 0.4-0.8 mm (5 x 5 x 129 nodes; 3 x 3 x 33 given)
  const pendular::force::gorge<double> g(gamma_, theta, 1000.0);
  run_suction(1000.0, pendular::force::gorge_table<double>(g, 4e-4, 8e-4), "tabulate 4e-4 8e-4");
  run_suction(1000.0, pendular::force::gorge_table<double>(g, 4e-4, 8e-4, 3, 33),
              "tabulate 4e-4 8e-4 tabulate_nodes 3 33");
  run_rebond("reversible");
  run_rebond("irreversible");
  std::printf("%d passed, %d failed\n", passes, fails);
  MPI_Finalize();
  return fails == 0 ? 0 : 1;
}
