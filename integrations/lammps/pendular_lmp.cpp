// pendular-lmp -- LAMMPS with the pair style `pendular` registered: the same command
// line as `lmp` (-in FILE, -var, -log, ...; the input from stdin without -in), run
// serially or under mpirun.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "pair_pendular.h"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    pendular_lammps_register(lmp);
    lmp->input->file();
    delete lmp;
  }
  MPI_Finalize();
  return 0;
}
