/* ----------------------------------------------------------------------
   Split-bottom project: angular periodic boundaries about the z axis.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#include "fix_sector_periodic.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "gran_sub_mod.h"
#include "granular_model.h"
#include "math_const.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "pair_granular.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_2PI;

namespace {
// values per atom in the gathered strips: at a rebuild, and at each step
constexpr int kFull = 15;     // x, v, omega, radius, rmass, type, mask, tag, image's sign
constexpr int kMotion = 9;    // x, v, omega
}    // namespace

FixSectorPeriodic::FixSectorPeriodic(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nsectors(0), angle(0.0), cos_a(1.0), sin_a(0.0), cut(0.0), fresh(0),
    nremapped_total(0), nentry(0), nimage(0), image_first(0)
{
  if (narg != 4)
    error->all(FLERR, "Illegal fix sector/periodic command: fix ID all sector/periodic N");
  if (igroup != 0) error->all(FLERR, "Fix sector/periodic must act on group all, not '{}'", arg[1]);
  char *end = nullptr;
  const long n = strtol(arg[3], &end, 10);
  if (end == arg[3] || *end != '\0' || n < 2)
    error->all(FLERR,
               "Fix sector/periodic: N = '{}' must be an integer of 2 or more (the sector is "
               "2 pi / N; N = 1, the full ring, needs no fix)",
               arg[3]);
  nsectors = static_cast<int>(n);
  angle = MY_2PI / nsectors;
  cos_a = std::cos(angle);
  sin_a = std::sin(angle);
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  global_freq = 1;
}

int FixSectorPeriodic::setmask()
{
  return PRE_EXCHANGE | PRE_NEIGHBOR | PRE_FORCE;
}

void FixSectorPeriodic::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR, "Fix sector/periodic needs atom_style sphere (radius, rmass, omega)");
  if (force->newton_pair)
    error->all(FLERR,
               "Fix sector/periodic needs 'newton off': with newton on a contact with an image "
               "would be computed on neither side or on both");
  if (domain->xperiodic || domain->yperiodic)
    error->all(FLERR, "Fix sector/periodic: the box must not be periodic in x or y");
  if (auto *gran = dynamic_cast<PairGranular *>(force->pair)) {
    for (int m = 0; m < gran->nmodels; m++) {
      auto *model = gran->models_list[m];
      if (!model) continue;
      bool vector_history = false;
      for (int kind : {Granular_NS::TANGENTIAL, Granular_NS::ROLLING, Granular_NS::TWISTING}) {
        const Granular_NS::GranSubMod *sub = model->sub_models[kind];
        vector_history = vector_history || (sub && sub->size_history > 0);
      }
      if (vector_history)
        error->all(FLERR,
                   "Fix sector/periodic: pair granular model {} keeps a tangential, rolling or "
                   "twisting history (a vector that a remap would have to rotate, which is not "
                   "implemented): use 'tangential linear_nohistory' and no rolling or twisting "
                   "model, or the full ring",
                   m + 1);
    }
    // the history fix stores a contact's values before this fix moves its atoms
    int ihistory = -1, iself = -1;
    for (int f = 0; f < modify->nfix; f++) {
      if (modify->fix[f] == this) iself = f;
      if (strcmp(modify->fix[f]->id, "NEIGH_HISTORY_GRANULAR") == 0) ihistory = f;
    }
    if (ihistory > iself)
      error->all(FLERR, "Fix sector/periodic must be defined after pair_style granular");
  } else if (force->pair_match("gran/hooke/history", 1) ||
             force->pair_match("gran/hertz/history", 1))
    error->all(FLERR,
               "Fix sector/periodic: pair style {} keeps a tangential history (a vector that a "
               "remap would have to rotate, which is not implemented): use pair granular with "
               "'tangential linear_nohistory'",
               force->pair_style);
  moves.clear();
  for (int f = 0; f < modify->nfix; f++)
    if (strcmp(modify->fix[f]->style, "move") == 0) moves.push_back(modify->fix[f]);
}

void FixSectorPeriodic::rotate(double *v, int sign) const
{
  const double s = sign * sin_a;
  const double x = v[0], y = v[1];
  v[0] = cos_a * x - s * y;
  v[1] = s * x + cos_a * y;
}

void FixSectorPeriodic::setup_pre_exchange()
{
  remap();
}

void FixSectorPeriodic::pre_exchange()
{
  remap();
}

// Each atom outside the sector goes back through the face nearer to where it is: rotated by
// -angle beyond theta = angle, by +angle below theta = 0.
void FixSectorPeriodic::remap()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int nlocal = atom->nlocal;
  double buf[16];
  for (int i = 0; i < nlocal; i++) {
    double th = std::atan2(x[i][1], x[i][0]);
    if (th < 0.0) th += MY_2PI;
    if (th < angle) continue;
    const int sign = (th - angle < 0.5 * (MY_2PI - angle)) ? -1 : 1;
    rotate(x[i], sign);
    rotate(v[i], sign);
    rotate(omega[i], sign);
    for (auto *move : moves) {
      move->pack_exchange(i, buf);
      rotate(buf, sign);
      move->unpack_exchange(i, buf);
    }
    double after = std::atan2(x[i][1], x[i][0]);
    if (after < -1e-9) after += MY_2PI;
    if (after < -1e-9 || after > angle + 1e-9)
      error->one(FLERR,
                 "Fix sector/periodic: atom {} at theta = {:.6g} rad is more than a sector "
                 "({:.6g} rad) outside; it moved too far between two neighbor-list builds",
                 atom->tag[i], th, angle);
    nremapped_total++;
  }
}

void FixSectorPeriodic::setup_pre_neighbor()
{
  check_thin_sector();
  pre_neighbor();
}

// The faces must be further apart than twice the cut-off wherever an atom is, so that no atom
// lies in both strips and no image reaches its own atom.
void FixSectorPeriodic::check_thin_sector()
{
  cut = neighbor->cutneighmax;
  double rmin = INFINITY;
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    rmin = std::fmin(rmin, std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]));
  double rmin_all = rmin;
  MPI_Allreduce(&rmin, &rmin_all, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!std::isfinite(rmin_all)) return;
  const double gap = angle < 0.5 * MY_2PI / 2.0 ? rmin_all * sin_a : rmin_all;
  if (gap <= 2.0 * cut)
    error->all(FLERR,
               "Fix sector/periodic: the sector of N = {} ({:.6g} rad) is too thin: its faces "
               "are {:.6g} apart at the innermost atom (r = {:.6g}), not more than twice the "
               "ghost cut-off {:.6g}",
               nsectors, angle, gap, rmin_all, cut);
}

void FixSectorPeriodic::pre_neighbor()
{
  cut = neighbor->cutneighmax;
  collect_strips();
  gather(kFull);
  build_images();
  fresh = 1;
}

void FixSectorPeriodic::setup_pre_force(int vflag)
{
  pre_force(vflag);
}

void FixSectorPeriodic::pre_force(int)
{
  if (fresh) {
    fresh = 0;
    return;
  }
  gather(kMotion);
  update_images(kMotion);
}

// the local atoms within the cut-off of a face (right after a remap and exchange, all inside)
void FixSectorPeriodic::collect_strips()
{
  strip_index.clear();
  strip_sign.clear();
  double **x = atom->x;
  const double quarter = 0.25 * MY_2PI;
  for (int i = 0; i < atom->nlocal; i++) {
    const double r = std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]);
    double th = std::atan2(x[i][1], x[i][0]);
    if (th < -0.5 * (MY_2PI - angle)) th += MY_2PI;
    const double d_low = th <= quarter ? r * std::sin(th) : r;                     // to theta = 0
    const double d_high = angle - th <= quarter ? r * std::sin(angle - th) : r;    // to angle
    if (d_low < cut) {
      strip_index.push_back(i);
      strip_sign.push_back(+1);
    }
    if (d_high < cut) {
      strip_index.push_back(i);
      strip_sign.push_back(-1);
    }
  }
}

// every rank's strips, in rank order; the counts are exchanged at a rebuild only (between two
// rebuilds every rank keeps its strip atoms)
void FixSectorPeriodic::gather(int nvalues)
{
  const int n = static_cast<int>(strip_index.size());
  sendbuf.resize(static_cast<size_t>(n) * nvalues + 1);
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int k = 0; k < n; k++) {
    const int i = strip_index[k];
    double *b = &sendbuf[static_cast<size_t>(k) * nvalues];
    for (int d = 0; d < 3; d++) {
      b[d] = x[i][d];
      b[3 + d] = v[i][d];
      b[6 + d] = omega[i][d];
    }
    if (nvalues == kFull) {
      b[9] = atom->radius[i];
      b[10] = atom->rmass[i];
      b[11] = atom->type[i];
      b[12] = atom->mask[i];
      b[13] = static_cast<double>(atom->tag[i]);
      b[14] = strip_sign[k];
    }
  }
  const int nprocs = comm->nprocs;
  if (nvalues == kFull) {
    counts.resize(nprocs);
    displs.resize(nprocs);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    nentry = 0;
    for (int p = 0; p < nprocs; p++) {
      displs[p] = nentry;
      nentry += counts[p];
    }
  }
  // the same counts, in values
  std::vector<int> c(nprocs), d(nprocs);
  for (int p = 0; p < nprocs; p++) c[p] = counts[p] * nvalues, d[p] = displs[p] * nvalues;
  recvbuf.resize(static_cast<size_t>(nentry) * nvalues + 1);
  MPI_Allgatherv(sendbuf.data(), n * nvalues, MPI_DOUBLE, recvbuf.data(), c.data(), d.data(),
                 MPI_DOUBLE, world);
}

// the images that fall within this rank's ghost region, appended after comm's ghosts
void FixSectorPeriodic::build_images()
{
  entry_sign.resize(nentry);
  for (int e = 0; e < nentry; e++)
    entry_sign[e] = static_cast<int>(recvbuf[static_cast<size_t>(e) * kFull + 14]);
  image_entry.clear();
  const double *lo = domain->sublo, *hi = domain->subhi;
  for (int e = 0; e < nentry; e++) {
    const double *b = &recvbuf[static_cast<size_t>(e) * kFull];
    double xr[3] = {b[0], b[1], b[2]};
    rotate(xr, entry_sign[e]);
    bool inside = true;
    for (int d = 0; d < 3; d++) inside = inside && xr[d] >= lo[d] - cut && xr[d] < hi[d] + cut;
    if (inside) image_entry.push_back(e);
  }

  nimage = static_cast<int>(image_entry.size());
  image_first = atom->nlocal + atom->nghost;
  if (image_first + nimage > atom->nmax) atom->avec->grow(image_first + nimage);
  for (int k = 0; k < nimage; k++) {
    const double *b = &recvbuf[static_cast<size_t>(image_entry[k]) * kFull];
    const int j = image_first + k;
    atom->radius[j] = b[9];
    atom->rmass[j] = b[10];
    atom->type[j] = static_cast<int>(b[11]);
    atom->mask[j] = static_cast<int>(b[12]);
    atom->tag[j] = static_cast<tagint>(b[13]);
  }
  atom->nghost += nimage;
  // the map knows the images too, as it knows periodic images (an owned atom or an earlier ghost
  // keeps its tag's entry); a map array sized to the tags present so far grows for theirs
  if (atom->map_style != Atom::MAP_NONE) atom->map_set();
  update_images(kFull);
}

// the images' motion from the gathered strips (records of `nvalues`, motion first)
void FixSectorPeriodic::update_images(int nvalues)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int k = 0; k < nimage; k++) {
    const int e = image_entry[k];
    const double *b = &recvbuf[static_cast<size_t>(e) * nvalues];
    const int j = image_first + k;
    for (int d = 0; d < 3; d++) {
      x[j][d] = b[d];
      v[j][d] = b[3 + d];
      omega[j][d] = b[6 + d];
    }
    rotate(x[j], entry_sign[e]);
    rotate(v[j], entry_sign[e]);
    rotate(omega[j], entry_sign[e]);
  }
}

double FixSectorPeriodic::compute_scalar()
{
  double mine = static_cast<double>(nremapped_total), all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// 1: the images on all ranks now, 2: the remaps so far
double FixSectorPeriodic::compute_vector(int n)
{
  double mine = n == 0 ? nimage : static_cast<double>(nremapped_total), all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
