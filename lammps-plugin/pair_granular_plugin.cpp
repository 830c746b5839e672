/* ----------------------------------------------------------------------
   Split-bottom project: pair_style granular with the plugin's sub models.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#include "pair_granular_plugin.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "gran_sub_mod.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal_luding.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model_plugin.h"
#include "math_const.h"
#include "math_extra.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace Granular_NS;

// Restart sections written by this class start with this (negative) marker, where the built-in
// style writes its (non-negative) number of models. Either layout is read back.
static constexpr int RESTART_MARKER = -20250204;
static constexpr int RESTART_VERSION = 1;

// Warn when dt exceeds t_c / DT_WARN_FRACTION for the stiffest branch and lightest pair: beyond
// the range the sheared cell was validated stable in. The stability map
// (bench/results/stability-tiny.txt, bench/stability.sh; docs/reproduction.md "Stability map")
// sheared the tiny scene stably up to t_c/2 with kc = 0 and 200 N/m, and blew up at t_c/1.5 with
// kc = 0; velocity Verlet's limit for an undamped contact is t_c/1.57. The decks' steps lie well
// inside: the shear's validated t_c/12.5 (docs/design.md, parameters.lmp) and the fill's t_c/4.
// Below t_c/2 a step is an accuracy choice, which the decks make and validate, not this check.
// The walls' contacts (fix wall/gran, the stiff floor: parameters.lmp) are not seen here.
static constexpr double DT_WARN_FRACTION = 2.0;

namespace {

// the built-in model that stands in for a plugin normal model inside PairGranular
const char STANDIN_NORMAL[] = "hooke";
constexpr int STANDIN_NCOEFFS = 2;    // k, eta_n0: the first two coefficients of every plugin model

void copy_sub_model(GranularModel *dest, const GranSubMod *src, SubModelType type)
{
  dest->construct_sub_model(src->name, type);
  GranSubMod *sub = dest->sub_models[type];
  for (int k = 0; k < sub->num_coeffs; k++) sub->coeffs[k] = src->coeffs[k];
  sub->coeffs_to_local();
}

template <typename T> void append(std::string &buf, const T *p, std::size_t n = 1)
{
  buf.append(reinterpret_cast<const char *>(p), sizeof(T) * n);
}

// one sub model as GranularModel::write_restart() writes it: name length, name, count, coefficients
void append_sub_model(std::string &buf, const std::string &name, const double *coeffs, int ncoeff)
{
  const int nchar = (int) name.size();
  append(buf, &nchar);
  append(buf, name.data(), nchar);
  append(buf, &ncoeff);
  append(buf, coeffs, ncoeff);
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairGranularPlugin::PairGranularPlugin(LAMMPS *lmp) : PairGranular(lmp)
{
  // PairGranular leaves cutoff_global unset until settings(); after read_restart it is never set
  // and a value of 0 disables all contacts. -1 selects the automatic cutoff.
  PairGranular::settings(0, nullptr);
  cutoff_global_setting = -1.0;
  reported_dt = -1.0;
  fast_allowed = 1;
  fast_state = -1;
}

/* ---------------------------------------------------------------------- */

void PairGranularPlugin::settings(int narg, char **arg)
{
  // "fast yes/no" is this style's; the rest (an optional global cutoff) goes to PairGranular
  std::vector<char *> rest;
  for (int i = 0; i < narg; i++) {
    if (strcmp(arg[i], "fast") == 0) {
      if (i + 1 >= narg) error->all(FLERR, "Pair style granular: fast needs yes or no");
      fast_allowed = utils::logical(FLERR, arg[++i], false, lmp);
    } else {
      rest.push_back(arg[i]);
    }
  }
  PairGranular::settings((int) rest.size(), rest.data());
  cutoff_global_setting = (rest.size() == 1) ? utils::numeric(FLERR, rest[0], false, lmp) : -1.0;
}

/* ----------------------------------------------------------------------
   pair_coeff with a plugin normal model: parse it here, let the base class
   parse everything else with a built-in stand-in, then swap the real model in
------------------------------------------------------------------------- */

void PairGranularPlugin::coeff(int narg, char **arg)
{
  if (narg < 3 || !GranularModelPlugin::provides(arg[2], NORMAL)) {
    PairGranular::coeff(narg, arg);
    return;
  }

  auto model = std::make_unique<GranularModelPlugin>(lmp);
  const int iarg = model->add_sub_model(arg, 2, narg, NORMAL);    // validates the coefficients

  std::vector<char *> args = {arg[0], arg[1], const_cast<char *>(STANDIN_NORMAL)};
  for (int k = 0; k < STANDIN_NCOEFFS; k++) args.push_back(arg[3 + k]);
  for (int k = iarg; k < narg; k++) args.push_back(arg[k]);
  PairGranular::coeff((int) args.size(), args.data());

  // the stand-in is the model now assigned to the first type pair of this command
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  int index = -1;
  for (int i = ilo; i <= ihi && index < 0; i++)
    if (MAX(jlo, i) <= jhi) index = types_indices[i][MAX(jlo, i)];
  if (index < 0) error->all(FLERR, "Incorrect args for pair coefficients");

  GranularModel *standin = models_list[index];
  for (int t = 0; t < NSUBMODELS; t++)
    if (t != NORMAL) copy_sub_model(model.get(), standin->sub_models[t], (SubModelType) t);
  model->limit_damping = standin->limit_damping;
  model->init();

  delete standin;
  models_list[index] = model.release();
}

/* ---------------------------------------------------------------------- */

void PairGranularPlugin::init_style()
{
  PairGranular::init_style();
  report_stability();
  fast_state = -1;    // decided at the first compute(), once init_one() has mixed all pairs
}

/* ---------------------------------------------------------------------- */

void PairGranularPlugin::compute(int eflag, int vflag)
{
  if (fast_state < 0) fast_state = setup_fast_path() ? 1 : 0;
  if (fast_state == 1)
    compute_fast(eflag, vflag);
  else
    PairGranular::compute(eflag, vflag);
}

/* ----------------------------------------------------------------------
   true if every type pair uses exactly luding + damping velocity +
   tangential linear_history or linear_nohistory, with no rolling, twisting,
   heat or rigid bodies
------------------------------------------------------------------------- */

bool PairGranularPlugin::setup_fast_path()
{
  if (!fast_allowed || !use_history || fix_rigid) return false;
  const int n = atom->ntypes;
  fast_coeffs.assign((n + 1) * (n + 1), FastCoeffs());
  bool spring = false, viscous = false;
  for (int i = 1; i <= n; i++) {
    for (int j = 1; j <= n; j++) {
      GranularModel *m = models_list[types_indices[i][j]];
      auto normal = dynamic_cast<GranSubModNormalLuding *>(m->normal_model);
      const std::string &tangential = m->tangential_model->name;
      if (!normal || m->damping_model->name != "velocity" ||
          (tangential != "linear_history" && tangential != "linear_nohistory") ||
          m->sub_models[ROLLING]->name != "none" || m->sub_models[TWISTING]->name != "none" ||
          m->sub_models[HEAT]->name != "none")
        return false;
      FastCoeffs &c = fast_coeffs[i * (n + 1) + j];
      c.law = normal->get_law();
      c.plastic_fraction = c.law.plastic_fraction();
      c.damp = normal->get_damp();
      c.tangential_history = tangential == "linear_history" ? 1 : 0;
      (c.tangential_history ? spring : viscous) = true;
      c.kt = m->tangential_model->get_k();
      // linear_history: kt xt mu; linear_nohistory: xt mu
      c.xt = m->tangential_model->coeffs[c.tangential_history];
      c.mu = m->tangential_model->get_mu();
      c.limit_damping = m->limit_damping;
      c.normal_index = m->normal_model->history_index;
      c.tangential_index = m->tangential_model->history_index;
    }
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "Pair granular: specialised luding/velocity/{} kernel\n",
                   spring && viscous ? "linear_history,linear_nohistory"
                       : spring      ? "linear_history"
                                     : "linear_nohistory");
  return true;
}

/* ----------------------------------------------------------------------
   the generic path of PairGranular::compute() with GranularModel::check_contact()
   and calculate_forces() for this one combination, operation by operation, so
   that both give the same numbers; the normal law is the shared LudingLaw.

   What makes it faster than the generic path, none of which changes a result:
   - the per-atom data a contact reads and writes (position and radius; velocity,
     angular velocity, force and torque) are copied into two arrays of small
     structs first and the forces and torques copied back after: a neighbour's
     data then lie in two structs (and its type) instead of six arrays, and it
     is memory latency, not arithmetic, that bounds this loop (perf: the
     hottest instructions are the loads of the neighbour's position and
     velocity);
   - two passes per atom: the overlap test over all neighbours first (no force
     arithmetic, so its branch costs little), then the forces of the touching
     pairs only, from the separation the first pass found (the same numbers);
   - a pair that was not touching keeps its (zero) history: fix neigh/history
     zeroes the history of every new pair, and only touching pairs write it;
   - atom i's force and torque stay in locals over its neighbours (added to
     in the same order, so the sums are the same);
   - the per-type-pair coefficients are flattened and looked up once per pair,
     with delta* / a12 of the law among them (a division less per contact);
   - no branch that goes either way from one pair to the next: whether a pair
     just opened and whether a viscous contact slides are computed, not
     branched on (together with -fno-math-errno, 15 % less pair time for the
     decks' default set, bench/results/contact-models-branchless-np1.txt).
------------------------------------------------------------------------- */

void PairGranularPlugin::compute_fast(int eflag, int vflag)
{
  using namespace MathExtra;
  static constexpr double EPSILON = 1e-10;    // as in gran_sub_mod_tangential.cpp

  ev_init(eflag, vflag);
  const int inum = list->inum;
  if (inum == 0 || atom->nmax == 0) return;
  const bool history_update = update->setupflag == 0;
  const double dt = update->dt;

  // the copies the kernel works on (see above); forces and torques go back at the end
  const int nall = atom->nlocal + atom->nghost;
  if ((int) fast_geometry.size() < nall) {
    fast_geometry.resize(atom->nmax);
    fast_motion.resize(atom->nmax);
  }
  FastGeometry *geo = fast_geometry.data();
  FastMotion *mot = fast_motion.data();
  {
    double **x = atom->x, **v = atom->v, **omega = atom->omega, **f = atom->f;
    double **torque = atom->torque;
    const double *radius = atom->radius;
    for (int i = 0; i < nall; i++) {
      geo[i] = {{x[i][0], x[i][1], x[i][2]}, radius[i]};
      mot[i] = {{v[i][0], v[i][1], v[i][2]},
                {omega[i][0], omega[i][1], omega[i][2]},
                {f[i][0], f[i][1], f[i][2]},
                {torque[i][0], torque[i][1], torque[i][2]}};
    }
  }
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  const int ntp1 = atom->ntypes + 1;
  const int size_hist = get_size_history();

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const FastCoeffs *ci = &fast_coeffs[itype * ntp1];
    const double *xi = geo[i].x;
    const double radi = geo[i].radius;
    const double *vi = mot[i].v;
    const double *wi = mot[i].omega;
    double fi[3], ti[3];
    copy3(mot[i].f, fi);
    copy3(mot[i].torque, ti);

    // pass 1: which neighbours touch i
    if ((int) fast_touching.size() < jnum) fast_touching.resize(jnum);
    FastTouch *touching = fast_touching.data();
    int ntouching = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double *xj = geo[j].x;
      const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
      const double radsum = radi + geo[j].radius;
      const double rsq = dx * dx + dy * dy + dz * dz;
      const int contact = rsq < radsum * radsum;
      // what pass 2 reads of j: requested now, so that the misses of all neighbours overlap
      __builtin_prefetch(&mot[j], 1);
      __builtin_prefetch(reinterpret_cast<const char *>(&mot[j]) + sizeof(FastMotion) - 1, 1);
      // a contact that just opened: its history goes. Tested with & (one rarely taken branch),
      // not && (a branch on the contact test, which goes either way from one neighbour to the next)
      if (touch[jj] & (contact ^ 1)) {
        touch[jj] = 0;
        double *history = &allhistory[size_hist * jj];
        for (int k = 0; k < size_hist; k++) history[k] = 0.0;
      }
      touching[ntouching] = {{dx, dy, dz}, rsq, jj};
      ntouching += contact;
    }

    // pass 2: the forces of the touching pairs
    for (int n = 0; n < ntouching; n++) {
      const FastTouch &tn = touching[n];
      const int jj = tn.jj;
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      if (factor_lj == 0) continue;
      touch[jj] = 1;

      double *history = &allhistory[size_hist * jj];
      FastMotion &mj = mot[j];
      const double *dx = tn.dx;
      const double rsq = tn.rsq;
      const double radj = geo[j].radius;
      const double radsum = radi + radj;
      const FastCoeffs &c = ci[type[j]];

      // geometry and relative velocities
      const double Reff = radi * radj / radsum;
      const double r = sqrt(rsq);
      const double rinv = 1.0 / r;
      const double delta = radsum - r;
      double nx[3], vr[3], vn[3], vt[3], wr[3], vtr[3], temp[3];
      scale3(rinv, dx, nx);
      sub3(vi, mj.v, vr);
      const double vnnr = dot3(vr, nx);
      scale3(vnnr, nx, vn);
      sub3(vr, vn, vt);
      scaleadd3(radi, wi, radj, mj.omega, wr);
      cross3(wr, nx, temp);
      sub3(vt, temp, vtr);

      // normal force: luding + damping velocity
      double *hn = &history[c.normal_index];
      const double a12 = 2.0 * Reff;
      const LudingLaw::State s = c.law.evaluate(delta, hn[0], a12, c.plastic_fraction * a12);
      if (history_update) hn[0] = s.dmax;
      const double damp_prefactor = c.damp;
      double Fntot = s.force + (-damp_prefactor * vnnr);
      if (c.limit_damping && Fntot < 0.0) Fntot = 0.0;
      const double Fncrit = c.law.friction_normal_force(Fntot, delta);

      double fs[3];
      const double damp = c.xt * damp_prefactor;
      const double Fscrit = Fncrit * c.mu;
      if (!c.tangential_history) {
        // tangential force: linear_nohistory, viscous up to the Coulomb limit:
        // -min(damp, Fscrit / |v_t|) v_t, the generic path's MIN(Fscrit, damp |v_t|) / |v_t| to
        // an ulp. Without a branch: at mu = 0.01 sliding and sticking contacts alternate, and a
        // mispredicted branch costs more than the square root and division it would save
        const double vrel2 = lensq3(vtr);
        const double vrel = sqrt(vrel2);
        const double vrel_safe = vrel2 > 0.0 ? vrel : 1.0;    // v_t = 0: any finite factor
        const double slide = Fscrit / vrel_safe;
        scale3(-(damp < slide ? damp : slide), vtr, fs);
      } else {
        // tangential force: linear_history
        double *ht = &history[c.tangential_index];
        if (history_update) {
          const double rsht = dot3(ht, nx);
          if ((fabs(rsht) * c.kt) > (EPSILON * Fscrit)) {
            const double shrmag = len3(ht);
            scale3(rsht, nx, temp);
            sub3(ht, temp, ht);
            const double prjmag = len3(ht);
            scale3(prjmag > 0 ? shrmag / prjmag : 0, ht);
          }
          scale3(dt, vtr, temp);
          add3(ht, temp, ht);
        }
        scale3(-c.kt, ht, fs);
        scale3(damp, vtr, temp);
        sub3(fs, temp, fs);
        const double magfs = len3(fs);
        if (magfs > Fscrit) {
          if (len3(ht) != 0.0) {
            const double magfs_inv = 1.0 / magfs;
            scale3(Fscrit * magfs_inv, fs, ht);
            scale3(damp, vtr, temp);
            add3(ht, temp, ht);
            scale3(-1.0 / c.kt, ht);
            scale3(Fscrit * magfs_inv, fs);
          } else {
            zero3(fs);
          }
        }
      }

      // forces and torques
      double forces[3], torquesi[3], torquesj[3];
      scale3(Fntot, nx, forces);
      add3(forces, fs, forces);
      cross3(nx, fs, torquesi);
      scale3(-1, torquesi);
      copy3(torquesi, torquesj);
      scale3(radi - 0.5 * delta, torquesi);
      scale3(radj - 0.5 * delta, torquesj);

      scale3(factor_lj, forces);
      add3(fi, forces, fi);
      scale3(factor_lj, torquesi);
      add3(ti, torquesi, ti);
      if (newton_pair || j < nlocal) {
        sub3(mj.f, forces, mj.f);
        scale3(factor_lj, torquesj);
        add3(mj.torque, torquesj, mj.torque);
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, forces[0], forces[1], forces[2], dx[0],
                     dx[1], dx[2]);
    }
    copy3(fi, mot[i].f);
    copy3(ti, mot[i].torque);
  }

  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < nall; i++) {
    copy3(mot[i].f, f[i]);
    copy3(mot[i].torque, torque[i]);
  }
}

/* ----------------------------------------------------------------------
   mixing: the plugin model mixes itself, the base class mixes stand-ins
   to set its private per-pair cutoff bookkeeping
------------------------------------------------------------------------- */

double PairGranularPlugin::init_one(int i, int j)
{
  if (setflag[i][j] != 0) return PairGranular::init_one(i, j);

  const int ii = types_indices[i][i], jj = types_indices[j][j];
  GranularModel *model_i = models_list[ii];
  GranularModel *model_j = models_list[jj];
  if (!GranularModelPlugin::uses_plugin_models(model_i) &&
      !GranularModelPlugin::uses_plugin_models(model_j))
    return PairGranular::init_one(i, j);

  auto mixed = std::make_unique<GranularModelPlugin>(lmp);
  const int error_code = mixed->mix_coeffs(model_i, model_j);
  if (error_code != -1)
    error->all(FLERR,
               "Granular pair style functional forms are different, cannot mix coefficients for "
               "types {} and {} with sub models {} and {}. This combination must be set "
               "explicitly via a pair_coeff command",
               i, j, model_i->sub_models[error_code]->name, model_j->sub_models[error_code]->name);
  mixed->init();

  std::unique_ptr<GranularModel> standin_i(make_standin(model_i));
  std::unique_ptr<GranularModel> standin_j(ii == jj ? nullptr : make_standin(model_j));
  models_list[ii] = standin_i.get();
  if (standin_j) models_list[jj] = standin_j.get();
  const double cutoff = PairGranular::init_one(i, j);
  models_list[ii] = model_i;
  models_list[jj] = model_j;

  const int ij = types_indices[i][j];
  delete models_list[ij];
  for (int k = 0; k < NSUBMODELS; k++)
    mixed->sub_models[k]->history_index = model_i->sub_models[k]->history_index;
  mixed->dt = update->dt;
  models_list[ij] = mixed.release();
  return cutoff;
}

/* ---------------------------------------------------------------------- */

GranularModel *PairGranularPlugin::make_standin(GranularModel *model)
{
  auto standin = new GranularModel(lmp);
  for (int t = 0; t < NSUBMODELS; t++) {
    const GranSubMod *sub = model->sub_models[t];
    if (GranularModelPlugin::provides(sub->name, (SubModelType) t)) {
      standin->construct_sub_model(STANDIN_NORMAL, (SubModelType) t);
      for (int k = 0; k < STANDIN_NCOEFFS; k++) standin->sub_models[t]->coeffs[k] = sub->coeffs[k];
      standin->sub_models[t]->coeffs_to_local();
    } else {
      copy_sub_model(standin, sub, (SubModelType) t);
    }
    standin->sub_models[t]->history_index = sub->history_index;
  }
  standin->limit_damping = model->limit_damping;
  return standin;
}

/* ---------------------------------------------------------------------- */

void PairGranularPlugin::write_restart(FILE *fp)
{
  bool plugin_models = false;
  for (int n = 0; n < nmodels; n++)
    if (GranularModelPlugin::uses_plugin_models(models_list[n])) plugin_models = true;

  // the built-in layout is kept for decks that need nothing else, so stock LAMMPS reads them
  if (plugin_models || cutoff_global_setting > 0.0) {
    fwrite(&RESTART_MARKER, sizeof(int), 1, fp);
    fwrite(&RESTART_VERSION, sizeof(int), 1, fp);
    fwrite(&cutoff_global_setting, sizeof(double), 1, fp);
  }
  PairGranular::write_restart(fp);
}

/* ---------------------------------------------------------------------- */

void PairGranularPlugin::read_restart(FILE *fp)
{
  const int me = comm->me;
  int marker = 0, version = 0;
  double cutoff = -1.0;
  if (me == 0) {
    utils::sfread(FLERR, &marker, sizeof(int), 1, fp, nullptr, error);
    if (marker == RESTART_MARKER) {
      utils::sfread(FLERR, &version, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &cutoff, sizeof(double), 1, fp, nullptr, error);
    } else if (fseek(fp, -(long) sizeof(int), SEEK_CUR) != 0) {
      error->one(FLERR, "Cannot rewind restart file in pair granular");
    }
  }
  MPI_Bcast(&marker, 1, MPI_INT, 0, world);
  MPI_Bcast(&version, 1, MPI_INT, 0, world);
  MPI_Bcast(&cutoff, 1, MPI_DOUBLE, 0, world);

  if (marker != RESTART_MARKER) {    // built-in layout: no plugin models in it
    PairGranular::read_restart(fp);
    return;
  }
  if (version != RESTART_VERSION)
    error->all(FLERR, "Pair granular restart section version {} is not supported (expected {})",
               version, RESTART_VERSION);

  // Rank 0 splits the section into the models as written (read back by GranularModelPlugin) and a
  // copy in which plugin models are replaced by stand-ins (read back by PairGranular).
  std::string models, standin;
  if (me == 0) {
    auto read = [&](void *ptr, std::size_t size, std::size_t count) {
      utils::sfread(FLERR, ptr, size, count, fp, nullptr, error);
    };
    int nm = 0;
    read(&nm, sizeof(int), 1);
    append(standin, &nm);
    for (int m = 0; m < nm; m++) {
      for (int t = 0; t < NSUBMODELS; t++) {
        int nchar = 0, ncoeff = 0;
        read(&nchar, sizeof(int), 1);
        std::string name(nchar, ' ');
        read(&name[0], sizeof(char), nchar);
        read(&ncoeff, sizeof(int), 1);
        std::vector<double> coeffs(ncoeff);
        read(coeffs.data(), sizeof(double), ncoeff);

        append_sub_model(models, name, coeffs.data(), ncoeff);
        if (GranularModelPlugin::provides(name, (SubModelType) t))
          append_sub_model(standin, STANDIN_NORMAL, coeffs.data(), STANDIN_NCOEFFS);
        else
          append_sub_model(standin, name, coeffs.data(), ncoeff);
      }
      int limit_damping = 0;
      read(&limit_damping, sizeof(int), 1);
      append(models, &limit_damping);
      append(standin, &limit_damping);
    }
    for (int i = 1; i <= atom->ntypes; i++) {
      for (int j = i; j <= atom->ntypes; j++) {
        int set = 0;
        read(&set, sizeof(int), 1);
        append(standin, &set);
        if (set) {
          double cut = 0.0;
          int index = 0;
          read(&cut, sizeof(double), 1);
          read(&index, sizeof(int), 1);
          append(standin, &cut);
          append(standin, &index);
        }
      }
    }
  }

  FILE *fp_standin = nullptr, *fp_models = nullptr;
  if (me == 0) {
    fp_standin = fmemopen(&standin[0], standin.size(), "rb");
    fp_models = fmemopen(&models[0], models.size() + (models.empty() ? 1 : 0), "rb");
    if (!fp_standin || !fp_models) error->one(FLERR, "Cannot buffer pair granular restart data");
  }

  PairGranular::read_restart(fp_standin);
  for (int n = 0; n < nmodels; n++) {
    delete models_list[n];
    models_list[n] = new GranularModelPlugin(lmp);
    models_list[n]->read_restart(fp_models);
    models_list[n]->init();
  }
  if (me == 0) {
    fclose(fp_standin);
    fclose(fp_models);
  }

  if (cutoff > 0.0) {
    std::string value = std::to_string(cutoff);
    char *args[] = {&value[0]};
    settings(1, args);
  } else {
    settings(0, nullptr);
  }
}

/* ----------------------------------------------------------------------
   collision time of the stiffest branch for a pair of reduced mass meff:
   t_c = pi / sqrt(k_max / m_eff - (eta / (2 m_eff))^2)
------------------------------------------------------------------------- */

double PairGranularPlugin::collision_time(double meff, double &kmax_out) const
{
  double tc_min = INFINITY;
  kmax_out = 0.0;
  if (!allocated) return tc_min;    // no pair_coeff yet: nmodels is not even set
  for (int n = 0; n < nmodels; n++) {
    if (!models_list[n]) continue;
    auto normal = dynamic_cast<GranSubModNormalLuding *>(models_list[n]->normal_model);
    if (!normal) continue;
    const LudingLaw &law = normal->get_law();
    double kmax = MAX(law.kp, law.kc);
    // a linear tangential spring acts on m_eff * 2/7 (rolling solid spheres): k equivalent 7/2 kt
    const GranSubModTangential *tangential = models_list[n]->tangential_model;
    if (tangential && utils::strmatch(tangential->name, "^linear_history"))
      kmax = MAX(kmax, 3.5 * tangential->get_k());

    double eta = 0.0;    // other damping models: ignored, which shortens t_c (conservative)
    const std::string &damping = models_list[n]->damping_model->name;
    if (damping == "velocity") eta = normal->get_damp();
    if (damping == "mass_velocity") eta = normal->get_damp() * meff;

    const double tc = luding_collision_time(kmax, meff, eta);
    if (tc < tc_min) {
      tc_min = tc;
      kmax_out = kmax;
    }
  }
  return tc_min;
}

double PairGranularPlugin::lightest_mass() const
{
  double mlocal = INFINITY, mmin = INFINITY;
  for (int i = 0; i < atom->nlocal; i++) mlocal = MIN(mlocal, atom->rmass[i]);
  MPI_Allreduce(&mlocal, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
  return mmin;
}

/* ----------------------------------------------------------------------
   the collision time for the lightest pair present, against the time step
------------------------------------------------------------------------- */

void PairGranularPlugin::report_stability()
{
  const double mmin = lightest_mass();
  if (!std::isfinite(mmin) || mmin <= 0.0) return;
  const double meff = 0.5 * mmin;
  double kmax_min = 0.0;
  const double tc_min = collision_time(meff, kmax_min);
  if (!std::isfinite(tc_min)) return;

  const double dt = update->dt;
  if (dt == reported_dt) return;
  reported_dt = dt;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Luding contact: stiffest branch k = {:.6g}, lightest pair m_eff = {:.6g}, "
                   "collision time t_c = {:.6g}, dt/t_c = {:.4g} (dt = t_c/{:.3g})\n",
                   kmax_min, meff, tc_min, dt / tc_min, tc_min / dt);
  if (dt > tc_min / DT_WARN_FRACTION)
    error->warning(FLERR,
                   "Luding contact: time step dt = {:.6g} is t_c/{:.3g} (dt/t_c = {:.3g}, "
                   "collision time t_c = {:.6g}): above t_c/{:.0f}, the largest step at which the "
                   "sheared cell was validated stable (the shear deck uses t_c/12.5)",
                   dt, tc_min / dt, dt / tc_min, tc_min, DT_WARN_FRACTION);
}
