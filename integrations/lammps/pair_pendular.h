// pair_pendular.h -- LAMMPS pair style `pendular`: wet granular contacts (contact law with
// tangential history, capillary bonds of a pendular law with liquid films, lubrication)
// computed by pendular's wet-contact protocol, wet::interact() (pendular/wet/pair.hpp).
//
// Syntax and behaviour: docs/lammps.md. The style is registered at run time (Debian's
// LAMMPS has no PLUGIN package): pendular-lmp does it before reading the input, Python
// calls pendular_lammps_register() (end of pair_pendular.cpp) through ctypes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pair.h"

namespace LAMMPS_NS {
class FixNeighHistory;
}

namespace pendular::lammps {

class engine;  // the wet model chosen by the input, compiled for its types (pair_pendular.cpp)
template <class Model>
class engine_t;

class PairPendular : public LAMMPS_NS::Pair {
 public:
  explicit PairPendular(LAMMPS_NS::LAMMPS* lmp);
  ~PairPendular() override;
  PairPendular(const PairPendular&) = delete;
  PairPendular& operator=(const PairPendular&) = delete;

  void compute(int eflag, int vflag) override;
  void settings(int narg, char** arg) override;
  void coeff(int narg, char** arg) override;
  void init_style() override;
  double init_one(int i, int j) override;
  void write_restart(FILE* fp) override;
  void read_restart(FILE* fp) override;
  void write_restart_settings(FILE* fp) override;
  void read_restart_settings(FILE* fp) override;
  void reset_dt() override;
  int pack_forward_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  void unpack_forward_comm(int n, int first, double* buf) override;
  void transfer_history(double* source, double* target) override;
  double memory_usage() override;

  // ---- state shared with the engine (pair_pendular.cpp) ----
  std::unique_ptr<engine> eng;
  LAMMPS_NS::FixNeighHistory* fix_history = nullptr;
  std::string film_name = "film";  // per-atom double vector (fix property/atom d_film)
  int film_index = -1;
  double* film = nullptr;
  std::vector<double> dfilm;        // film changes of owned atoms during one compute
  std::vector<double> no_film;      // zero films (constant suction without d_film)
  std::vector<double> cand;         // bridges that may form on each atom this step
  double dt = 0;
  double rupture_max = 0;           // largest rupture gap over the radii present
  double rad_min = 0, rad_max = 0;  // radii present at init_style
  double cutoff_user = 0;           // `cutoff` keyword (0: automatic)
  // irreversible bonds: the tags of the atoms each atom's bonds broke with, a per-atom
  // integer array of fix property/atom (so it migrates with the atom and is written to
  // restart files), 0 = empty slot
  static constexpr int broken_slots = 32;
  int broken_index = -1;
  std::string broken_fix;
  // cumulative counts of this rank (each pair counted on one rank only)
  double n_formed = 0, n_ruptured = 0;
  long double drawn = 0;  // net liquid drawn from the reservoir (constant suction)
  static constexpr int n_extra = 8;  // pvector: see docs/lammps.md
  template <class Model>
  friend class engine_t;  // reads the atoms, the list and the tallies of this style

 private:
  std::vector<std::string> args_;  // the settings, replayed from restart files
  void allocate();
  void film_vector();
};

}  // namespace pendular::lammps

// Registers the style with a LAMMPS instance (handle: the void* of lammps_open(), or
// lammps.lmp in Python). Returns 0.
extern "C" int pendular_lammps_register(void* lammps_handle);
