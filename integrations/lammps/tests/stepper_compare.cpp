// The same wet scene in LAMMPS (pair style pendular) and in pendular's own stepper
// (dem::simulation), started from the same state: N polydisperse spheres on a simple
// cubic lattice in a periodic box, velocities from the atom id, Hooke contacts with
// Coulomb friction, Willett's bridges with films and lubrication, no gravity. The
// spheres collide, bridges form, clusters grow and the kinetic energy decays.
//
//   stepper_compare first STEPS EVERY   trajectories over the first STEPS steps: the
//                                       largest position difference (relative to the
//                                       smallest radius), bridge and contact counts
//                                       every EVERY steps; fails if they part
//   stepper_compare settle STEPS EVERY  both runs to STEPS, printing every EVERY steps:
//                                       bridges, contacts, coordination, kinetic
//                                       energy and the pressure of the pair forces
//                                       (virial); once the trajectories have parted
//                                       these are compared as statistics (docs/lammps.md)
//
// The two codes differ in round-off only: LAMMPS sums each atom's forces in its
// neighbour-list order, the stepper in its own; masses are copied from LAMMPS so that
// the spheres are the same to the bit. Bridges forming on one sphere in the same
// step share its film in LAMMPS and draw on it in turn in the stepper; with films of
// ten bridge volumes every bridge gets its full volume in both, so forces are equal.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <pendular/dem/simulation.hpp>
#include <pendular/force/capillary/willett.hpp>
#include <pendular/force/contact/linear.hpp>
#include <pendular/force/viscous/lubrication.hpp>

#include "atom.h"
#include "domain.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "pair_pendular.h"

namespace {
using namespace pendular;
using lsd = force::linear_spring_dashpot<double>;
using model = dem::model<lsd, dem::friction<double>, dem::capillary<force::willett<double>>,
                         dem::viscous<force::lubrication<double>>>;

constexpr int n_side = 13;             // n_side^3 = 2197 spheres
constexpr double a = 1.22e-3;          // lattice spacing (m); diameters in [0.8, 1.2] mm
constexpr double L = n_side * a;       // periodic box
constexpr double v0 = 0.1;             // largest initial velocity component (m/s)
constexpr double kn = 1000, kt = 285.7, e_n = 0.6, e_t = 0.6, mu = 0.4;
constexpr double gamma_ = 0.072, theta_deg = 10, V = 1e-12, film0 = 1e-11, eta = 1e-3, s0 = 5e-7;
constexpr double dt = 2e-6, skin = 1e-4;

struct counts {
  double bridges = 0, contacts = 0, ke = 0, pressure = 0;
};

class lammps_run {
 public:
  lammps_run() {
    const char* args[] = {"stepper_compare", "-log", "none", "-screen", "none", nullptr};
    lmp_ = new LAMMPS_NS::LAMMPS(5, const_cast<char**>(args), MPI_COMM_WORLD);
    pendular_lammps_register(lmp_);
    for (const char* s : {"units si", "atom_style sphere", "atom_modify map array", "newton off",
                          "comm_modify vel yes", "boundary p p p"})
      cmd(s);
    cmdf("region box block 0 %.17g 0 %.17g 0 %.17g", L, L, L);
    cmd("create_box 1 box");
    cmdf("lattice sc %.17g origin 0.5 0.5 0.5", a);
    cmd("create_atoms 1 box");
    // diameters and velocities from the id (golden-ratio sequences: any rank count)
    cmd("variable g atom id*0.6180339887498949-floor(id*0.6180339887498949)");
    cmd("variable d atom 0.8e-3+0.4e-3*v_g");
    cmd("set group all diameter v_d");
    cmd("set group all density 2500");
    cmdf("variable vx atom 2*%.17g*((id*0.7548776662466927-floor(id*0.7548776662466927))-0.5)", v0);
    cmdf("variable vy atom 2*%.17g*((id*0.5698402909980532-floor(id*0.5698402909980532))-0.5)", v0);
    cmdf("variable vz atom 2*%.17g*((id*0.3247179572447460-floor(id*0.3247179572447460))-0.5)", v0);
    cmd("velocity all set v_vx v_vy v_vz");
    cmd("fix liquid all property/atom d_film");
    cmdf("set group all d_film %.17g", film0);
    cmdf("pair_style pendular hooke %.17g %.17g %.17g %.17g friction %.17g capillary willett gamma %.17g "
         "theta_deg %.17g volume %.17g bonds reversible lubrication %.17g %.17g",
         kn, kt, e_n, e_t, mu, gamma_, theta_deg, V, eta, s0);
    cmd("pair_coeff * *");
    cmdf("neighbor %.17g bin", skin);
    cmd("neigh_modify delay 0 every 1 check yes");
    cmd("fix integrate all nve/sphere");
    cmdf("timestep %.17g", dt);
    cmd("compute wet all pair pendular");
    cmd("compute pv all pressure NULL virial");
    cmd("compute rot all erotate/sphere");
    cmd("thermo_style custom step ke c_rot c_wet[1] c_pv");
    cmd("run 0");
  }
  ~lammps_run() { delete lmp_; }
  lammps_run(const lammps_run&) = delete;
  lammps_run& operator=(const lammps_run&) = delete;
  void cmd(const std::string& c) { lmp_->input->one(c); }
  // a command with numbers printed to the bit
  template <class... A>
  void cmdf(const char* format, A... values) {
    char c[512];
    std::snprintf(c, sizeof c, format, values...);
    cmd(c);
  }
  void run(int steps) { cmd("run " + std::to_string(steps) + " pre no post no"); }
  LAMMPS_NS::Atom& atom() { return *lmp_->atom; }
  int index(int tag) { return lmp_->atom->map(tag); }
  counts stats() {
    counts c;
    const auto* w = static_cast<double*>(lammps_extract_compute(lmp_, "wet", 0, 1));
    c.bridges = w[0];
    c.contacts = w[3];
    c.ke = lammps_get_thermo(lmp_, "ke") + *static_cast<double*>(lammps_extract_compute(lmp_, "rot", 0, 0));
    c.pressure = *static_cast<double*>(lammps_extract_compute(lmp_, "pv", 0, 0));
    return c;
  }

 private:
  LAMMPS_NS::LAMMPS* lmp_;
};

// pendular's stepper, from the LAMMPS state (tag order), masses copied
dem::simulation<model> make_stepper(lammps_run& lr) {
  const auto law = force::willett<double>(gamma_, theta_deg * M_PI / 180);
  model m(lsd(kn, kt, force::damping_kind::restitution, e_n, e_t), dem::friction<double>(mu),
          dem::capillary<force::willett<double>>(law, V),
          dem::viscous<force::lubrication<double>>(force::lubrication<double>(eta, s0)));
  dem::box<double> b;
  for (int d = 0; d < 3; ++d) {
    b.hi[d] = L;
    b.periodic[d] = true;
  }
  dem::simulation<model> sim(m, b, dt, skin);
  auto& A = lr.atom();
  const int n = static_cast<int>(A.natoms);
  for (int t = 1; t <= n; ++t) {
    const int i = lr.index(t);
    sim.add_sphere(A.x[i], A.v[i], A.radius[i], 2500, A.dvector[0][i]);
    auto& p = sim.spheres();
    p.m.back() = A.rmass[i];
    p.inv_m.back() = 1 / A.rmass[i];
    p.inv_I.back() = 1 / (0.4 * A.rmass[i] * A.radius[i] * A.radius[i]);
  }
  sim.prepare();
  return sim;
}

counts stepper_stats(const dem::simulation<model>& sim) {
  counts c;
  c.bridges = static_cast<double>(sim.bridge_count());
  c.contacts = static_cast<double>(sim.pair_contact_count());
  c.ke = sim.ledger().kinetic;
  double w = 0;  // sum of f . l over pairs (f on j, l = x_j - x_i): the virial
  for (const auto& r : sim.interactions()) {
    double f[3];
    r.total(f);
    w += f[0] * r.branch[0] + f[1] * r.branch[1] + f[2] * r.branch[2];
  }
  c.pressure = w / (3 * L * L * L);
  return c;
}

// largest minimum-image position difference over the spheres
double max_difference(lammps_run& lr, const dem::simulation<model>& sim) {
  auto& A = lr.atom();
  const auto& p = sim.spheres();
  double worst = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int i = lr.index(static_cast<int>(k) + 1);
    const double q[3] = {p.x[k], p.y[k], p.z[k]};
    for (int d = 0; d < 3; ++d) {
      double dx = A.x[i][d] - q[d];
      dx -= L * std::round(dx / L);
      worst = std::max(worst, std::abs(dx));
    }
  }
  return worst;
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const std::string mode = argc > 1 ? argv[1] : "first";
  const int steps = argc > 2 ? std::atoi(argv[2]) : 2000;
  const int every = argc > 3 ? std::atoi(argv[3]) : 200;
  if ((mode != "first" && mode != "settle") || steps <= 0 || every <= 0) {
    std::fprintf(stderr, "usage: stepper_compare first|settle STEPS EVERY (STEPS, EVERY > 0)\n");
    return 64;
  }
  int fails = 0;
  {
    lammps_run lr;
    auto sim = make_stepper(lr);
    double R_min = 1;
    for (double R : sim.spheres().R) R_min = std::min(R_min, R);
    std::printf("# %zu spheres, box %.4g m, dt %.3g s\n", sim.spheres().size(), L, dt);
    std::printf("# step  max|dx|/R_min  bridges(lmp pendular)  contacts(lmp pendular)  KE(lmp pendular) J  "
                "p_virial(lmp pendular) Pa\n");
    double formed_any = 0;
    for (int done = 0; done < steps;) {
      const int k = std::min(every, steps - done);
      lr.run(k);
      sim.run(static_cast<std::uint64_t>(k));
      done += k;
      const double dx = max_difference(lr, sim) / R_min;
      const counts l = lr.stats(), s = stepper_stats(sim);
      formed_any = std::max(formed_any, l.bridges);
      std::printf("%7d %12.3e %8.0f %8.0f %8.0f %8.0f %12.6e %12.6e %12.6e %12.6e\n", done, dx, l.bridges, s.bridges,
                  l.contacts, s.contacts, l.ke, s.ke, l.pressure, s.pressure);
      if (mode == "first") {
        // the same trajectory: positions within 1e-9 R, the same bridges and contacts,
        // kinetic energy to 1e-9 relative. (The pressures are not compared here: LAMMPS
        // reports the forces of the step, evaluated with the half-step velocities of
        // velocity Verlet, the stepper's records re-evaluate them with the velocities at
        // the end of the step, so their damping and lubrication parts differ while the
        // spheres move fast; settled, the difference vanishes.)
        const bool same = dx <= 1e-9 && l.bridges == s.bridges && l.contacts == s.contacts &&
                          std::abs(l.ke - s.ke) <= 1e-9 * std::abs(s.ke);
        if (!same) {
          std::printf("FAIL the trajectories part at step %d\n", done);
          ++fails;
          break;
        }
      }
    }
    if (mode == "first" && formed_any < 50) {
      std::printf("FAIL only %.0f bridges: the scene does not test bridges\n", formed_any);
      ++fails;
    }
    if (mode == "first" && fails == 0) std::printf("ok   the same trajectory over %d steps\n", steps);
  }
  MPI_Finalize();
  return fails == 0 ? 0 : 1;
}
