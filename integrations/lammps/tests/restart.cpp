// A bridge and the films survive a restart file: two spheres form a bridge at contact,
// move apart to half the rupture gap, and the state is written with write_restart
// (`restart write FILE`). Another process reads it (`restart read FILE`; LAMMPS numbers
// the history fix of a style by its instance in the process, so a restart is read by
// a new process, as a user does); at the same gap the force is still pendular's law
// called directly (no bridge forms at a gap: without the stored bond it would be 0),
// each film holds half of what the bridge did not take (equal films share the
// bridge's volume equally), and films + bridge hold the liquid. Bonds are
// irreversible: a second pair (atoms 3 and 4) bonds, breaks and parts beyond the
// neighbour list before the restart, and does not bond again at contact after it.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <pendular/force/capillary/willett.hpp>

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
LAMMPS_NS::LAMMPS* open() {
  const char* args[] = {"restart", "-log", "none", "-screen", "none", nullptr};
  auto* lmp = new LAMMPS_NS::LAMMPS(5, const_cast<char**>(args), MPI_COMM_WORLD);
  pendular_lammps_register(lmp);
  return lmp;
}
double* wet(LAMMPS_NS::LAMMPS* lmp) { return static_cast<double*>(lammps_extract_compute(lmp, "p", 0, 1)); }
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc != 3) {
    std::fprintf(stderr, "usage: test_lammps_restart write|read FILE\n");
    return 2;
  }
  const std::string mode = argv[1], file = argv[2];
  const double R1 = 5e-4, R2 = 7e-4, V = 1e-12;
  const pendular::force::willett<double> law(0.072, 0.2);
  const auto p = law.pair(R1, R2, V);
  const double s = 0.5 * law.rupture_distance(p), ref = law(p, s);

  const double film1 = 0.5e-12, film2 = 0.5e-12;
  if (mode == "write") {
    auto* lmp = open();
    for (const char* c : {"units si", "atom_style sphere", "atom_modify map array", "newton off", "comm_modify vel yes",
                          "boundary f f f", "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01", "create_box 1 box",
                          "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.00119 0 0",
                          "create_atoms 1 single 0 0.005 0", "create_atoms 1 single 0.00119 0.005 0",
                          "set atom 1 diameter 1e-3", "set atom 2 diameter 1.4e-3", "set atom 3 diameter 1e-3",
                          "set atom 4 diameter 1.4e-3", "set group all density 2500", "fix film all property/atom d_film",
                          "set group all d_film 1e-12",
                          "pair_style pendular hooke 1000 285.7 0.6 0.6 friction 0.4 capillary willett gamma 0.072 "
                          "theta 0.2 volume 1e-12 bonds irreversible lubrication 1e-3 5e-7",
                          "pair_coeff * *", "timestep 1e-7", "compute p all pair pendular",
                          "thermo_style custom step c_p[1]", "run 1"})
      lmp->input->one(c);
    check(wet(lmp)[0] == 2, "before the restart: two bridges at contact");
    // atoms 3 and 4: the bond breaks (gap 2e-4 m, beyond the rupture gap 1.1e-4 m),
    // then atom 4 moves far beyond the cut-off and the skin (the pair leaves the list)
    for (const char* c : {"set atom 4 x 0.0014", "velocity all set 0 0 0", "run 1", "set atom 4 x 0.009",
                          "velocity all set 0 0 0", "run 1"})
      lmp->input->one(c);
    check(wet(lmp)[0] == 1, "before the restart: the bond of atoms 3 and 4 broke");
    char c[96];
    std::snprintf(c, sizeof c, "set atom 2 x %.17g", R1 + R2 + s);
    lmp->input->one(c);
    lmp->input->one("run 1");
    const int i1 = lmp->atom->map(1), i2 = lmp->atom->map(2);
    check(lmp->atom->dvector[0][i1] == film1 && lmp->atom->dvector[0][i2] == film2, "before the restart: films 5e-13");
    check(wet(lmp)[0] == 1 && std::abs(lmp->atom->f[i2][0] - ref) <= 1e-12 * std::abs(ref),
          "before the restart: one bridge, force = pendular's law at half the rupture gap");
    lmp->input->one("write_restart " + file);
    delete lmp;
  } else {
    auto* lmp = open();
    for (const std::string& c : {"read_restart " + file, std::string("newton off"), std::string("fix film all property/atom d_film"),
                                std::string("compute p all pair pendular"), std::string("thermo_style custom step c_p[1]"),
                                std::string("run 1")})
      lmp->input->one(c);
    const int i1 = lmp->atom->map(1), i2 = lmp->atom->map(2);
    const double f = lmp->atom->f[i2][0];
    char w[160];
    std::snprintf(w, sizeof w, "after the restart: force %.17g N, pendular's law %.17g N", f, ref);
    check(std::abs(f - ref) <= 1e-12 * std::abs(ref), w);
    check(wet(lmp)[0] == 1, "after the restart: one bridge");
    check(lmp->atom->dvector[0][i1] == film1 && lmp->atom->dvector[0][i2] == film2,
          "after the restart: the films as written");
    check(std::abs(wet(lmp)[1] + wet(lmp)[2] - 4e-12) <= 1e-12 * 4e-12, "after the restart: films + bridge = 4e-12 m^3");
    for (const char* c : {"set atom 4 x 0.00119", "velocity all set 0 0 0", "run 1"}) lmp->input->one(c);
    check(wet(lmp)[0] == 1 && wet(lmp)[3] == 1,
          "after the restart: atoms 3 and 4 touch and do not bond again (irreversible, broken before the restart)");
    delete lmp;
    std::remove(file.c_str());
  }
  std::printf("%d passed, %d failed\n", passes, fails);
  MPI_Finalize();
  return fails == 0 ? 0 : 1;
}
