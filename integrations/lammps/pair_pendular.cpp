// pair_pendular.cpp -- the LAMMPS pair style `pendular` (pair_pendular.h, docs/lammps.md).
//
// Design:
// * The input chooses a contact law, a capillary law and lubrication on or off; each
//   combination is a wet::model type, compiled here once (engine_t<Model>), and the
//   style picks one at `pair_style` time. compute() makes one virtual call into it;
//   the per-pair loop is wet::interact() on that model.
// * The per-pair state (Model::pair_state, trivially copyable) lives in FixNeighHistory
//   as ceil(sizeof / 8) doubles per neighbour. The neighbour list is a plain half list
//   whose cut-off is 2 r_max + the largest rupture gap (not the "size" list, which
//   holds only pairs closer than r_i + r_j + skin), and beyond_contact = 1 keeps the
//   history of every listed pair across list rebuilds.
// * Each pair is evaluated in a canonical orientation (the atom of smaller tag is
//   "i" of wet::interact), so a pair seen from either atom, on either rank, gives the
//   same bits, and its state is stored in that orientation (transfer_history copies).
// * newton off for pairs: a pair across a processor boundary is evaluated on both
//   ranks and each rank updates only its own atom's force, torque and film. Film
//   changes are deferred to the end of compute() (every pair sees the films of the
//   start of the step, shared among the bridges forming on an atom in that step), so
//   both ranks move the same liquid. One forward communication per step gives the
//   ghosts their films and formation counts; no reverse communication is needed.
#include "pair_pendular.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include <pendular/core/error.hpp>
#include <pendular/force/capillary/gorge.hpp>
#include <pendular/force/capillary/gorge_table.hpp>
#include <pendular/force/capillary/registry.hpp>
#include <pendular/force/capillary/tabulated.hpp>
#include <pendular/force/contact/hertz.hpp>
#include <pendular/force/contact/linear.hpp>
#include <pendular/force/viscous/lubrication.hpp>
#include <pendular/wet/capillary.hpp>
#include <pendular/wet/friction.hpp>
#include <pendular/wet/model.hpp>
#include <pendular/wet/pair.hpp>
#include <pendular/wet/viscous.hpp>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace pendular::lammps {

// ---- what the input asks for ----------------------------------------------------
struct spec {
  enum class contact_kind { hooke, hertz } contact = contact_kind::hooke;
  double kn = 0, kt = 0, gn = 0, gt = 0;  // hooke
  force::damping_kind damping = force::damping_kind::restitution;
  double E = 0, nu = 0, e = 0;  // hertz
  double mu = 0;
  wet::friction_limit limit = wet::friction_limit::contact_capillary_viscous;
  std::string law;
  double gamma = 0, theta = 0, volume = 0, min_fraction = 0.01;
  // which keywords were given (a value of any sign is checked by the law, not mistaken
  // for an absent one)
  bool gamma_set = false, theta_set = false, volume_set = false, suction_set = false, meniscus_set = false,
       min_fraction_set = false;
  double suction = 0;  // law gorge: constant suction (Pa)
  force::meniscus_model meniscus = force::meniscus_model::toroidal;
  // law gorge: tabulated once on radii [tab_rmin, tab_rmax] (m), tab_nr x tab_nr radius
  // nodes and tab_ns gap nodes (force::gorge_table)
  bool tabulate = false, tab_nodes_set = false;
  double tab_rmin = 0, tab_rmax = 0;
  int tab_nr = 5, tab_ns = 129;
  std::optional<bridge::rupture_rule> rupture;
  std::string table;
  wet::reformation reform = wet::reformation::reversible;
  bool lubrication = false;
  double eta = 0, s0 = 0;
};

// ---- the compiled model -----------------------------------------------------------
class engine {
 public:
  virtual ~engine() = default;
  virtual int state_doubles() const = 0;
  // Rupture gap of a full bridge between radii a <= b; throws invalid_parameter
  // outside the law's domain.
  virtual double rupture_gap(double a, double b) const = 0;
  // every bridge between radii in [a, b] in the law's domain (constant volume; throws)
  virtual void check_radii(double a, double b) const = 0;
  virtual bool irreversible() const = 0;
  virtual bool suction() const = 0;
  virtual void compute(PairPendular& p) = 0;
};

template <class M>
class engine_t final : public engine {
 public:
  explicit engine_t(M m) : m_(std::move(m)) {
    const state s{};
    const auto* base = reinterpret_cast<const unsigned char*>(&s);
    alive_at_ = static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(&s.bond.alive) - base);
    broken_at_ = static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(&s.bond.broken) - base);
  }
  using state = typename M::pair_state;
  static constexpr int doubles = static_cast<int>((sizeof(state) + sizeof(double) - 1) / sizeof(double));
  int state_doubles() const override { return doubles; }
  double rupture_gap(double a, double b) const override { return m_.capillary.rupture_gap(a, b); }
  void check_radii(double a, double b) const override {
    if constexpr (requires { m_.capillary.check_radii(a, b); }) m_.capillary.check_radii(a, b);
  }
  bool irreversible() const override { return m_.capillary.reform == wet::reformation::irreversible; }
  bool suction() const override { return M::capillary_type::suction_controlled; }
  void compute(PairPendular& p) override;

 private:
  M m_;
  std::size_t alive_at_ = 0, broken_at_ = 0;  // byte offsets of the bond's flags in a state
};

template <class M>
void engine_t<M>::compute(PairPendular& p) {
  Atom* atom = p.atom;
  double** x = atom->x;
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  double* film = p.film;
  double* dfilm = p.dfilm.data();
  std::fill(dfilm, dfilm + nlocal, 0.0);
  // Force setup (update->setupflag) evaluates without changing state or films: the
  // first step of the run then starts from the state the previous run ended with.
  const bool commit = !p.update->setupflag;
  const bool keep_broken = irreversible();
  const double cut = p.cutforce, dt = p.dt;

  NeighList* list = p.list;
  const int inum = list->inum;
  const int* ilist = list->ilist;
  const int* numneigh = list->numneigh;
  int** firstneigh = list->firstneigh;
  int** firsttouch = p.fix_history->firstflag;
  double** firstvalue = p.fix_history->firstvalue;

  // Irreversible bonds: a pair whose bond broke is remembered by both atoms (the tag of
  // the other), so a pair that left the neighbour list, and with it its history, still
  // may not bond again. Each rank records the owned atom of the pairs it computes
  // (newton off: a pair across ranks is computed on both).
  int** brk = keep_broken ? atom->iarray[p.broken_index] : nullptr;
  constexpr int slots = PairPendular::broken_slots;
  auto broke_before = [&](int i, int j) {  // i owned
    const int* row = brk[i];
    for (int k = 0; k < slots && row[k] != 0; ++k)
      if (row[k] == tag[j]) return true;
    return false;
  };
  auto remember = [&](int i, int j) {  // i owned
    int* row = brk[i];
    int k = 0;
    while (k < slots && row[k] != 0) ++k;
    if (k == slots || tag[j] > std::numeric_limits<int>::max())
      p.error->one(FLERR, "pair pendular: atom {}: irreversible bonds broken with more than {} atoms, or atom ID {} "
                   "above {} (the style remembers {} partners per atom, as integers)",
                   tag[i], slots, tag[j], std::numeric_limits<int>::max(), slots);
    row[k] = static_cast<int>(tag[j]);
  };

  // Pass 1: the bridges each owned atom may form this step (pairs in contact without a
  // bridge, allowed to form). A forming bridge draws on the share film / count of each
  // film, so that several bridges forming at once on one atom never take more than
  // its film, whatever the order of the pairs. Each owned atom's pairs are all in this
  // rank's list (newton off), so its count is complete; ghosts get theirs, with their
  // films, by one forward communication.
  // (Constant suction draws on the reservoir, not the films: no counts.)
  double* cand = p.cand.data();
  std::fill(cand, cand + nlocal, 0.0);
  for (int ii = 0; ii < (M::capillary_type::suction_controlled ? 0 : inum); ++ii) {
    const int i = ilist[ii];
    const int* jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const int* touch = firsttouch[i];
    const double* values = firstvalue[i];
    for (int jj = 0; jj < jnum; ++jj) {
      // the bond first (only its two flags: the state is larger): in a packing most
      // listed pairs hold a bridge, and need no geometry here
      if (touch[jj]) {
        typename M::capillary_type::state_type b{};
        const auto* at = reinterpret_cast<const unsigned char*>(&values[doubles * jj]);
        std::memcpy(&b.alive, at + alive_at_, sizeof b.alive);
        std::memcpy(&b.broken, at + broken_at_, sizeof b.broken);
        if (!m_.capillary.may_form(b, false)) continue;
      }
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double rsum = radius[i] + radius[j];
      if (rsq >= rsum * rsum || !(rsum - std::sqrt(rsq) > 0)) continue;  // interact()'s contact test
      if (!touch[jj] && keep_broken && broke_before(i, j)) continue;
      cand[i] += 1;
      if (j < nlocal) cand[j] += 1;
    }
  }
  p.comm->forward_comm_pair(&p);

  double n_bridges = 0, n_contacts = 0, formed = 0, ruptured = 0;
  long double v_bridges = 0, drawn_sum = 0;  // extended sums: the liquid totals are checked to round-off
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const int* jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int* touch = firsttouch[i];
    double* values = firstvalue[i];
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double rsum = radius[i] + radius[j];
      // A pair without state (no bridge, no contact) acts only once it touches.
      if (!touch[jj] && rsq >= rsum * rsum) continue;
      // canonical orientation: lo has the smaller tag
      const bool i_lo = tag[i] < tag[j];
      const int lo = i_lo ? i : j, hi = i_lo ? j : i;
      const double r = std::sqrt(rsq);
      const double sgn = i_lo ? 1.0 : -1.0, inv_r = 1.0 / r;
      wet::pair_input<double> in{};
      in.n[0] = sgn * dx * inv_r;
      in.n[1] = sgn * dy * inv_r;
      in.n[2] = sgn * dz * inv_r;
      in.s = r - rsum;
      in.Ri = radius[lo];
      in.Rj = radius[hi];
      in.mi = rmass[lo];
      in.mj = rmass[hi];
      in.Ii = 0.4 * in.mi * in.Ri * in.Ri;
      in.Ij = 0.4 * in.mj * in.Rj * in.Rj;
      for (int d = 0; d < 3; ++d) {
        in.v_rel[d] = v[hi][d] - v[lo][d];
        in.wi[d] = omega[lo][d];
        in.wj[d] = omega[hi][d];
      }
      in.dt = dt;
      state st;
      if (touch[jj])
        std::memcpy(static_cast<void*>(&st), &values[doubles * jj], sizeof st);
      else {
        wet::init_pair(m_, st, in.Ri, in.Rj);
        if (keep_broken && broke_before(i, j)) st.bond.broken = 1;
      }
      // the shares of the films this pair may draw on (all of it for a single formation)
      const double share_lo = cand[lo] > 1 ? film[lo] / cand[lo] : film[lo];
      const double share_hi = cand[hi] > 1 ? film[hi] / cand[hi] : film[hi];
      double film_lo = share_lo, film_hi = share_hi, drawn = 0;
      const auto out = wet::interact(m_, st, in, {film_lo, film_hi, drawn});
      if (out.formed && st.bond.s_rup > cut - rsum)
        p.error->one(FLERR,
                     "pair pendular: a bridge between atoms {} and {} (radii {} and {} m) ruptures at gap "
                     "{} m, beyond the neighbour cut-off {} m; set a larger `cutoff`",
                     tag[lo], tag[hi], in.Ri, in.Rj, st.bond.s_rup, cut);
      const bool counts = j < nlocal || i_lo;  // one rank, one listing per pair
      if (film_lo != share_lo || film_hi != share_hi) {
        const double d_lo = film_lo - share_lo, d_hi = film_hi - share_hi;
        dfilm[i] += i_lo ? d_lo : d_hi;
        if (j < nlocal) dfilm[j] += i_lo ? d_hi : d_lo;
      }
      if (counts) drawn_sum += drawn;
      if (commit) {
        std::memcpy(&values[doubles * jj], static_cast<const void*>(&st), sizeof st);
        touch[jj] = (st.bond.alive || out.contact || (keep_broken && st.bond.broken)) ? 1 : 0;
        if (keep_broken && out.ruptured) {
          remember(i, j);
          if (j < nlocal) remember(j, i);
        }
        if (counts) {
          formed += out.formed;
          ruptured += out.ruptured;
        }
      }
      if (counts) {
        if (st.bond.alive) {
          n_bridges += 1;
          v_bridges += st.bond.V;
        }
        n_contacts += out.contact;
      }
      // force on hi is out.force; on i: LAMMPS's f_i and del = x_i - x_j for the virial
      const double fi[3] = {-sgn * out.force[0], -sgn * out.force[1], -sgn * out.force[2]};
      const double* ti = i_lo ? out.torque_i : out.torque_j;
      const double* tj = i_lo ? out.torque_j : out.torque_i;
      for (int d = 0; d < 3; ++d) {
        f[i][d] += fi[d];
        torque[i][d] += ti[d];
      }
      if (j < nlocal) {
        for (int d = 0; d < 3; ++d) {
          f[j][d] -= fi[d];
          torque[j][d] += tj[d];
        }
      }
      if (p.evflag) p.ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fi[0], fi[1], fi[2], -dx, -dy, -dz);
    }
  }
  // the films (and in setup the films as they would be, so that films + bridges
  // of the reported values hold the liquid)
  long double film_sum = 0;
  double negative = 0;  // films overdrawn by several formations in one step (docs/lammps.md)
  for (int i = 0; i < nlocal; ++i) {
    film_sum += static_cast<long double>(film[i]) + dfilm[i];
    negative += film[i] + dfilm[i] < 0;
  }
  if (commit) {
    for (int i = 0; i < nlocal; ++i) film[i] += dfilm[i];
    p.n_formed += formed;
    p.drawn += drawn_sum;
    p.n_ruptured += ruptured;
  }
  p.pvector[0] = n_bridges;
  p.pvector[1] = static_cast<double>(v_bridges);
  p.pvector[2] = static_cast<double>(film_sum);
  p.pvector[3] = n_contacts;
  p.pvector[4] = p.n_formed;
  p.pvector[5] = p.n_ruptured;
  p.pvector[6] = static_cast<double>(commit ? p.drawn : p.drawn + drawn_sum);
  p.pvector[7] = negative;
}

// ---- building the engine from the spec ----------------------------------------------
namespace {

using friction_t = wet::friction<double>;
using lub_t = wet::viscous<force::lubrication<double>>;

template <class C, class Cap>
std::unique_ptr<engine> make_engine(const spec& s, const C& c, const Cap& cap) {
  const friction_t fr(s.mu, s.limit);
  if (s.lubrication) {
    using M = wet::model<C, friction_t, Cap, lub_t>;
    return std::make_unique<engine_t<M>>(M(c, fr, cap, lub_t(force::lubrication<double>(s.eta, s.s0))));
  }
  using M = wet::model<C, friction_t, Cap>;
  return std::make_unique<engine_t<M>>(M(c, fr, cap));
}

template <class C, class L>
std::unique_ptr<engine> constant_volume(const spec& s, const C& c, const L& law) {
  if (!s.volume_set) throw invalid_parameter("volume", std::string("(none)"), "`volume V` (bridge volume, m^3)");
  if (s.meniscus_set)
    throw invalid_parameter("meniscus", std::string("given"), "only with law gorge (constant suction)");
  if (s.tabulate || s.tab_nodes_set)
    throw invalid_parameter(s.tabulate ? "tabulate" : "tabulate_nodes", std::string("given"),
                            "only with law gorge (constant suction; law tabulated reads its table with `table`)");
  if (s.suction_set)
    throw invalid_parameter("suction", s.suction, "only with law gorge (constant suction); law " + s.law +
                                                      " holds the bridge volume constant");
  return make_engine(s, c, wet::capillary<L>(law, s.volume, wet::bond_creation::at_contact, s.reform, s.min_fraction));
}

template <class C>
std::unique_ptr<engine> with_law(const spec& s, const C& c) {
  if (s.law == "tabulated") {
    if (s.table.empty())
      throw invalid_parameter("table", std::string("(none)"), "a table file (`table FILE`) for law tabulated");
    if (s.rupture && *s.rupture != bridge::rupture_rule::lian)
      throw invalid_parameter("rupture", std::string("willett"), "lian for law tabulated (the exact meniscus)");
    auto t = std::make_shared<const force::capillary_table>(force::capillary_table::load(s.table));
    return constant_volume(s, c, force::tabulated<double>(s.gamma, s.theta, t));
  }
  if (s.law == "gorge") {
    if (!s.suction_set)
      throw invalid_parameter("suction", std::string("(none)"), "`suction S` (Pa > 0) for law gorge");
    if (s.min_fraction_set)
      throw invalid_parameter("min_fraction", s.min_fraction, "none for law gorge (no films are drawn)");
    if (!s.table.empty())
      throw invalid_parameter("table", s.table, "only with law tabulated");
    if (s.volume_set)
      throw invalid_parameter("volume", s.volume, "none for law gorge (the suction sets the bridge volume)");
    if (s.rupture)
      throw invalid_parameter("rupture", std::string("given"), "none for law gorge (a bridge exists up to the "
                                                              "largest gap of a meniscus at the suction)");
    const force::gorge<double> law(s.gamma, s.theta, s.suction, s.meniscus);
    if (s.tab_nodes_set && !s.tabulate)
      throw invalid_parameter("tabulate_nodes", std::string("given"), "only with `tabulate R_MIN R_MAX`");
    if (s.tabulate)
      return make_engine(s, c, wet::capillary_suction<force::gorge_table<double>>(
                                   force::gorge_table<double>(law, s.tab_rmin, s.tab_rmax, s.tab_nr, s.tab_ns),
                                   wet::bond_creation::at_contact, s.reform));
    return make_engine(s, c, wet::capillary_suction<force::gorge<double>>(law, wet::bond_creation::at_contact,
                                                                          s.reform));
  }
  if (!s.table.empty()) throw invalid_parameter("table", s.table, "only with law tabulated");
  const auto law = force::make_closed_form<double>(s.law, s.gamma, s.theta, s.rupture);
  return std::visit([&](const auto& l) { return constant_volume(s, c, l); }, law);
}

std::unique_ptr<engine> build(const spec& s) {
  if (s.contact == spec::contact_kind::hooke)
    return with_law(s, force::linear_spring_dashpot<double>(s.kn, s.kt, s.damping, s.gn, s.gt));
  return with_law(s, force::hertz_mindlin<double>(s.E, s.nu, s.e));
}

}  // namespace

// ---- the pair style -------------------------------------------------------------------
PairPendular::PairPendular(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 0;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  restartinfo = 1;
  beyond_contact = 1;               // keep the history of pairs beyond contact (bridges)
  nondefault_history_transfer = 1;  // states are stored in canonical orientation
  comm_forward = 2;                 // the film and the count of bridges forming
  nextra = n_extra;
  pvector = new double[n_extra]();
  // Placeholder holding the history fix's place among the fixes (as LAMMPS's
  // granular styles do): init_style replaces it once the state size is known.
  modify->add_fix("NEIGH_HISTORY_PENDULAR_DUMMY" + std::to_string(instance_me) + " all DUMMY");
}

PairPendular::~PairPendular() {
  if (copymode) return;
  delete[] pvector;
  if (!fix_history)
    modify->delete_fix("NEIGH_HISTORY_PENDULAR_DUMMY" + std::to_string(instance_me));
  else
    modify->delete_fix("NEIGH_HISTORY_PENDULAR" + std::to_string(instance_me));
  if (!broken_fix.empty() && modify->find_fix(broken_fix) >= 0) modify->delete_fix(broken_fix);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairPendular::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; ++i)
    for (int j = i; j <= n; ++j) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
}

namespace {
const char* const usage =
    "pair_style pendular hooke KN KT GN GT [damping restitution|mass_weighted|absolute] | hertz E NU E_REST, "
    "then keywords: friction MU [limit contact|contact_capillary|contact_capillary_viscous], "
    "capillary LAW gamma G theta RAD|theta_deg DEG volume V [rupture lian|willett] [table FILE] "
    "[min_fraction F] (or capillary gorge gamma G theta RAD suction S [meniscus toroidal|exact] "
    "[tabulate R_MIN R_MAX [tabulate_nodes NR NS]]), bonds reversible|irreversible, lubrication ETA S0|off, film NAME, cutoff D "
    "(docs/lammps.md)";
}

void PairPendular::settings(int narg, char** arg) {
  std::vector<std::string> a(arg, arg + narg);
  spec s;
  film_name = "film";  // a redefined style starts from the defaults
  cutoff_user = 0;
  std::size_t k = 0;
  // n words from position k: the keyword and its n - 1 values
  auto need = [&](std::size_t n, const char* what) {
    if (k + n > a.size())
      error->all(FLERR, "pair_style pendular: `{}` needs {} value(s); usage: {}", what, n - 1, usage);
  };
  auto num = [&](std::size_t at) { return utils::numeric(FLERR, a[at].c_str(), false, lmp); };
  if (a.empty()) error->all(FLERR, "pair_style pendular: no contact model; usage: {}", usage);
  if (a[k] == "hooke") {
    need(5, "hooke");
    s.contact = spec::contact_kind::hooke;
    s.kn = num(k + 1), s.kt = num(k + 2), s.gn = num(k + 3), s.gt = num(k + 4);
    k += 5;
    if (k < a.size() && a[k] == "damping") {
      need(2, "damping");
      const std::string& d = a[k + 1];
      if (d == "restitution")
        s.damping = force::damping_kind::restitution;
      else if (d == "mass_weighted")
        s.damping = force::damping_kind::mass_weighted;
      else if (d == "absolute")
        s.damping = force::damping_kind::absolute;
      else
        error->all(FLERR, "pair_style pendular: damping = {}: allowed restitution (GN, GT are e_n, e_t in (0, 1]), "
                   "mass_weighted (1/s, as gran/hooke) or absolute (N s/m)", d);
      k += 2;
    }
  } else if (a[k] == "hertz") {
    need(4, "hertz");
    s.contact = spec::contact_kind::hertz;
    s.E = num(k + 1), s.nu = num(k + 2), s.e = num(k + 3);
    k += 4;
  } else {
    error->all(FLERR, "pair_style pendular: contact model = {}: allowed hooke or hertz; usage: {}", a[k], usage);
  }
  bool have_friction = false, have_capillary = false;
  while (k < a.size()) {
    const std::string& w = a[k];
    if (w == "friction") {
      need(2, "friction");
      s.mu = num(k + 1);
      k += 2;
      have_friction = true;
      if (k < a.size() && a[k] == "limit") {
        need(2, "limit");
        const std::string& l = a[k + 1];
        if (l == "contact")
          s.limit = wet::friction_limit::contact;
        else if (l == "contact_capillary")
          s.limit = wet::friction_limit::contact_capillary;
        else if (l == "contact_capillary_viscous")
          s.limit = wet::friction_limit::contact_capillary_viscous;
        else
          error->all(FLERR, "pair_style pendular: limit = {}: allowed contact, contact_capillary or "
                     "contact_capillary_viscous", l);
        k += 2;
      }
    } else if (w == "capillary") {
      need(2, "capillary");
      s.law = a[k + 1];
      k += 2;
      have_capillary = true;
      while (k < a.size()) {
        const std::string& q = a[k];
        if (q == "gamma") {
          need(2, "gamma");
          s.gamma = num(k + 1);
          s.gamma_set = true;
        } else if (q == "theta") {
          need(2, "theta");
          s.theta = num(k + 1);
          s.theta_set = true;
        } else if (q == "theta_deg") {
          need(2, "theta_deg");
          s.theta = num(k + 1) * M_PI / 180.0;
          s.theta_set = true;
        } else if (q == "volume") {
          need(2, "volume");
          s.volume = num(k + 1);
          s.volume_set = true;
        } else if (q == "suction") {
          need(2, "suction");
          s.suction = num(k + 1);
          s.suction_set = true;
        } else if (q == "meniscus") {
          need(2, "meniscus");
          s.meniscus_set = true;
          if (a[k + 1] == "toroidal")
            s.meniscus = force::meniscus_model::toroidal;
          else if (a[k + 1] == "exact")
            s.meniscus = force::meniscus_model::exact;
          else
            error->all(FLERR, "pair_style pendular: meniscus = {}: allowed toroidal or exact", a[k + 1]);
        } else if (q == "tabulate") {
          need(3, "tabulate");
          s.tabulate = true;
          s.tab_rmin = num(k + 1);
          s.tab_rmax = num(k + 2);
          k += 1;  // one value more than the two-word keywords
        } else if (q == "tabulate_nodes") {
          need(3, "tabulate_nodes");
          s.tab_nodes_set = true;
          s.tab_nr = utils::inumeric(FLERR, a[k + 1].c_str(), false, lmp);
          s.tab_ns = utils::inumeric(FLERR, a[k + 2].c_str(), false, lmp);
          k += 1;
        } else if (q == "min_fraction") {
          need(2, "min_fraction");
          s.min_fraction = num(k + 1);
          s.min_fraction_set = true;
        } else if (q == "table") {
          need(2, "table");
          s.table = a[k + 1];
        } else if (q == "rupture") {
          need(2, "rupture");
          if (a[k + 1] == "lian")
            s.rupture = bridge::rupture_rule::lian;
          else if (a[k + 1] == "willett")
            s.rupture = bridge::rupture_rule::willett;
          else
            error->all(FLERR, "pair_style pendular: rupture = {}: allowed lian or willett", a[k + 1]);
        } else {
          break;
        }
        k += 2;
      }
      if (!s.gamma_set) error->all(FLERR, "pair_style pendular: capillary needs `gamma G` (surface tension, N/m)");
      if (!s.theta_set)
        error->all(FLERR, "pair_style pendular: capillary needs `theta RAD` or `theta_deg DEG` (contact angle)");
    } else if (w == "bonds") {
      need(2, "bonds");
      if (a[k + 1] == "reversible")
        s.reform = wet::reformation::reversible;
      else if (a[k + 1] == "irreversible")
        s.reform = wet::reformation::irreversible;
      else
        error->all(FLERR, "pair_style pendular: bonds = {}: allowed reversible or irreversible", a[k + 1]);
      k += 2;
    } else if (w == "lubrication") {
      need(2, "lubrication");
      if (a[k + 1] == "off") {
        s.lubrication = false;
        k += 2;
      } else {
        need(3, "lubrication");
        s.lubrication = true;
        s.eta = num(k + 1), s.s0 = num(k + 2);
        k += 3;
      }
    } else if (w == "film") {
      need(2, "film");
      film_name = a[k + 1].rfind("d_", 0) == 0 ? a[k + 1].substr(2) : a[k + 1];
      k += 2;
    } else if (w == "cutoff") {
      need(2, "cutoff");
      cutoff_user = num(k + 1);
      if (!(cutoff_user > 0)) error->all(FLERR, "pair_style pendular: cutoff = {}: allowed > 0 (m)", cutoff_user);
      k += 2;
    } else {
      error->all(FLERR, "pair_style pendular: unknown keyword `{}`; usage: {}", w, usage);
    }
  }
  if (!have_friction) error->all(FLERR, "pair_style pendular: `friction MU` is required (MU = 0 for none)");
  const bool known = s.law == "tabulated" || s.law == "gorge" ||
                     std::find(force::closed_form_names.begin(), force::closed_form_names.end(), s.law) !=
                         force::closed_form_names.end();
  if (have_capillary && !known)
    error->all(FLERR, "pair_style pendular: capillary law = {}: allowed richefeu, soulie, willett, willett-simple, "
               "lambert, rabinovich, mikami, weigert, tabulated, gorge (constant suction)", s.law);
  if (!have_capillary)
    error->all(FLERR, "pair_style pendular: `capillary LAW ...` is required; laws: richefeu, soulie, willett, "
               "willett-simple, lambert, rabinovich, mikami, weigert, tabulated, gorge (constant suction)");
  // pendular validates every parameter and throws invalid_parameter naming it;
  // LAMMPS is built without exceptions, so they stop here as LAMMPS errors.
  if (fix_history) {
    // a second pair_style pendular after a run: the stored states belong to the
    // model they were written by; refuse rather than misread them
    error->all(FLERR, "pair_style pendular: cannot be redefined after a run (the stored bonds belong to the "
               "first model); use `pair_style none` first (bonds are then lost) or a new input");
  }
  try {
    eng = build(s);
  } catch (const std::exception& ex) {
    error->all(FLERR, "pair_style pendular: {}", ex.what());
  }
  args_ = std::move(a);
}

void PairPendular::coeff(int narg, char** arg) {
  if (narg != 2) error->all(FLERR, "pair_coeff for pendular takes only the two types (e.g. pair_coeff * *)");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  int count = 0;
  for (int i = ilo; i <= ihi; ++i)
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      setflag[i][j] = 1;
      ++count;
    }
  if (count == 0) error->all(FLERR, "pair_coeff for pendular: no type pair in {} {}", arg[0], arg[1]);
}

void PairPendular::film_vector() {
  int flag = 0, cols = 0;
  film_index = atom->find_custom(film_name.c_str(), flag, cols);
  // constant suction draws from the reservoir, not the films: they may be absent
  if (film_index < 0 && eng->suction()) return;
  if (film_index < 0 || flag != 1 || cols != 0)
    error->all(FLERR, "pair pendular: needs the per-atom film volume d_{} (m^3): add `fix ID all property/atom "
               "d_{}` and set it (`set group all d_{} V`)", film_name, film_name, film_name);
  film = atom->dvector[film_index];
}

void PairPendular::init_style() {
  if (!eng) error->all(FLERR, "pair pendular: pair_style settings missing");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair pendular: needs atom attributes radius, rmass, omega, torque (atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair pendular: needs ghost velocities (comm_modify vel yes)");
  if (force->newton_pair)
    error->all(FLERR, "pair pendular: needs newton off for pairs (`newton off`): each rank updates only its own "
               "atoms' forces and films, so no reverse communication is needed and liquid is conserved");
  if (std::strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "pair pendular: needs `units si` (the laws' domains and parameters are SI); units = {}",
               update->unit_style);
  film_vector();

  const int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->size = 0;  // cut-off from init_one: beyond contact
  neighbor->requests[irequest]->history = 1;
  dt = update->dt;

  if (!fix_history) {
    const auto cmd = fmt::format("NEIGH_HISTORY_PENDULAR{} all NEIGH_HISTORY {}", instance_me, eng->state_doubles());
    fix_history = dynamic_cast<FixNeighHistory*>(
        modify->replace_fix("NEIGH_HISTORY_PENDULAR_DUMMY" + std::to_string(instance_me), cmd, 1));
    if (!fix_history) error->all(FLERR, "pair pendular: could not create its neighbour-history fix");
    fix_history->pair = this;
  }
  const int ifix = modify->find_fix("NEIGH_HISTORY_PENDULAR" + std::to_string(instance_me));
  if (ifix < 0) error->all(FLERR, "pair pendular: its neighbour-history fix is missing");
  fix_history = dynamic_cast<FixNeighHistory*>(modify->fix[ifix]);
  if (eng->irreversible()) {  // the per-atom record of broken bonds (compute())
    const std::string id = "PENDULAR_BROKEN" + std::to_string(instance_me);
    const std::string name = "pendular_broken" + std::to_string(instance_me);
    if (modify->find_fix(id) < 0)
      modify->add_fix(fmt::format("{} all property/atom i2_{} {} ghost no", id, name, broken_slots));
    broken_fix = id;
    int flag = -1, cols = -1;
    broken_index = atom->find_custom(name.c_str(), flag, cols);
    if (broken_index < 0 || flag != 0 || cols != broken_slots)
      error->all(FLERR, "pair pendular: its per-atom record of broken bonds (i2_{}, {} columns) is missing", name,
                 broken_slots);
  }

  // the radii present: their largest rupture gap sets the cut-off, and every bridge
  // the films may form between them (full to min_fraction of it) must lie in the
  // law's domain (refused here rather than mid-run)
  double lo = 1e300, hi = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    lo = std::min(lo, atom->radius[i]);
    hi = std::max(hi, atom->radius[i]);
  }
  MPI_Allreduce(&lo, &rad_min, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&hi, &rad_max, 1, MPI_DOUBLE, MPI_MAX, world);
  if (!(rad_max > 0)) error->all(FLERR, "pair pendular: no atoms with a radius > 0 when the run starts");
  if (!(rad_min > 0))
    error->all(FLERR, "pair pendular: an atom of radius {} m: allowed > 0 m (point particles carry no bridge)",
               rad_min);
  rupture_max = 0;
  constexpr int n = 6;
  for (int p = 0; p < n; ++p)
    for (int q = p; q < n; ++q) {
      const double a = rad_min * std::pow(rad_max / rad_min, p / double(n - 1));
      const double b = rad_min * std::pow(rad_max / rad_min, q / double(n - 1));
      try {
        rupture_max = std::max(rupture_max, eng->rupture_gap(a, b));
      } catch (const std::exception& ex) {
        error->all(FLERR, "pair pendular: radii {} and {} m (of those present, {} to {} m): {}", a, b, rad_min,
                   rad_max, ex.what());
      }
    }
  try {
    eng->check_radii(rad_min, rad_max);
  } catch (const std::exception& ex) {
    error->all(FLERR, "pair pendular: radii {} to {} m present: {}", rad_min, rad_max, ex.what());
  }
}

double PairPendular::init_one(int /*i*/, int /*j*/) {
  if (!allocated) allocate();
  // 2 % margin over the sampled rupture gaps (the rupture gap is smooth in the
  // radii); a bridge beyond the cut-off stops the run with an error (compute()).
  const double auto_cut = 2 * rad_max + 1.02 * rupture_max;
  // a smaller cut-off would drop contacts or bridges of the radii present without a word
  if (cutoff_user > 0 && cutoff_user < 2 * rad_max + rupture_max)
    error->all(FLERR, "pair pendular: cutoff = {} m: allowed >= {} m (2 r_max + the largest rupture gap of the radii "
               "present, {} m and {} m)", cutoff_user, 2 * rad_max + rupture_max, rad_max, rupture_max);
  return cutoff_user > 0 ? cutoff_user : auto_cut;
}

void PairPendular::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  if (atom->nmax > static_cast<int>(dfilm.size())) {
    dfilm.resize(static_cast<std::size_t>(atom->nmax));
    cand.resize(static_cast<std::size_t>(atom->nmax));
  }
  if (film_index >= 0) {
    film = atom->dvector[film_index];  // the vector may move when atoms are added
  } else {  // constant suction without films: zero films, never changed
    if (atom->nmax > static_cast<int>(no_film.size())) no_film.assign(static_cast<std::size_t>(atom->nmax), 0.0);
    film = no_film.data();
  }
  try {
    eng->compute(*this);
  } catch (const std::exception& ex) {
    error->one(FLERR, "pair pendular: {}", ex.what());
  }
}

int PairPendular::pack_forward_comm(int n, int* list_, double* buf, int /*pbc_flag*/, int* /*pbc*/) {
  for (int i = 0; i < n; ++i) {
    buf[2 * i] = film[list_[i]];
    buf[2 * i + 1] = cand[static_cast<std::size_t>(list_[i])];
  }
  return 2 * n;
}

void PairPendular::unpack_forward_comm(int n, int first, double* buf) {
  for (int i = 0; i < n; ++i) {
    film[first + i] = buf[2 * i];
    cand[static_cast<std::size_t>(first + i)] = buf[2 * i + 1];
  }
}

void PairPendular::transfer_history(double* source, double* target) {
  // states are stored in the pair's canonical orientation: the same for both atoms
  std::memcpy(target, source, sizeof(double) * static_cast<std::size_t>(eng->state_doubles()));
}

void PairPendular::reset_dt() { dt = update->dt; }

double PairPendular::memory_usage() {
  return Pair::memory_usage() + static_cast<double>(dfilm.capacity() * sizeof(double));
}

// ---- restart: the settings' words, replayed --------------------------------------
void PairPendular::write_restart(FILE* fp) {
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) fwrite(&setflag[i][j], sizeof(int), 1, fp);
}

void PairPendular::read_restart(FILE* fp) {
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
    }
}

void PairPendular::write_restart_settings(FILE* fp) {
  const int n = static_cast<int>(args_.size());
  fwrite(&n, sizeof(int), 1, fp);
  for (const auto& s : args_) {
    const int len = static_cast<int>(s.size());
    fwrite(&len, sizeof(int), 1, fp);
    fwrite(s.data(), 1, s.size(), fp);
  }
}

void PairPendular::read_restart_settings(FILE* fp) {
  int n = 0;
  if (comm->me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  // the settings are a few dozen short words: anything else is a damaged file
  if (n < 1 || n > 256)
    error->all(FLERR, "pair pendular: restart file: settings word count = {}: allowed 1 to 256 (damaged file?)", n);
  std::vector<std::string> a(static_cast<std::size_t>(n));
  for (auto& s : a) {
    int len = 0;
    if (comm->me == 0) utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    if (len < 0 || len > 4096)
      error->all(FLERR, "pair pendular: restart file: settings word length = {}: allowed 0 to 4096 (damaged file?)",
                 len);
    s.resize(static_cast<std::size_t>(len));
    if (comm->me == 0 && len > 0) utils::sfread(FLERR, s.data(), 1, s.size(), fp, nullptr, error);
    if (len > 0) MPI_Bcast(s.data(), len, MPI_CHAR, 0, world);
  }
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  settings(static_cast<int>(argv.size()), argv.data());
}

}  // namespace pendular::lammps

// ---- registration --------------------------------------------------------------------
namespace {
Pair* create_pendular(LAMMPS* lmp) { return new pendular::lammps::PairPendular(lmp); }
}  // namespace

extern "C" int pendular_lammps_register(void* lammps_handle) {
  auto* lmp = static_cast<LAMMPS*>(lammps_handle);
  (*lmp->force->pair_map)["pendular"] = &create_pendular;
  return 0;
}
