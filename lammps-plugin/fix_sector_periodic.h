/* -*- c++ -*- ----------------------------------------------------------
   Split-bottom project: angular periodic boundaries about the z axis.
   GPL-2.0, as LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sector/periodic,FixSectorPeriodic);
// clang-format on
#else

#ifndef LMP_FIX_SECTOR_PERIODIC_H
#define LMP_FIX_SECTOR_PERIODIC_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   fix ID group sector/periodic N

   The cell is the sector 0 <= theta < 2 pi / N about the z axis through the
   origin, its two faces glued together by the rotation R of 2 pi / N. An
   atom that leaves through one face is remapped through the other (its
   position, velocity and angular velocity rotated, and the original
   coordinates of fix move, whose rotation about the same axis commutes with
   R), before each exchange. The atoms within the ghost cut-off of a face
   get images beyond the other face, as extra ghost atoms that pair styles
   see like any other: rebuilt after each neighbor-list build's borders(),
   moved with their owners before each force computation. Needs newton_pair
   off (each owner computes its own side of a contact with an image, so the
   per-contact history of either side stays with its atom) and a sector
   whose faces are more than two cut-offs apart at the smallest radius of
   the atoms. Contact histories that hold vectors (a tangential spring,
   rolling, twisting) are refused: rotating them at a remap is not
   implemented.
------------------------------------------------------------------------- */

class FixSectorPeriodic : public Fix {
 public:
  FixSectorPeriodic(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  // rotation by +/- 2 pi / N of a vector's x and y (z is the axis)
  void rotate(double *v, int sign) const;

 private:
  int nsectors;
  double angle, cos_a, sin_a;
  double cut;                        // strip width: the ghost cut-off
  int fresh;                         // images rebuilt this step, their data current
  bigint nremapped_total;            // remaps since the fix was defined (this rank)
  std::vector<class Fix *> moves;    // fix move instances whose xoriginal follows a remap

  // the atoms of this rank within the cut-off of a face: local index and the rotation sign of
  // their image (+1: near theta = 0, the image lies beyond theta = 2 pi / N)
  std::vector<int> strip_index, strip_sign;
  std::vector<int> counts, displs;         // per rank, in atoms (exchanged at a rebuild)
  int nentry;                              // gathered strip atoms, all ranks
  std::vector<double> sendbuf, recvbuf;    // gathered strips
  std::vector<int> entry_sign;             // per gathered entry: its image's rotation sign
  std::vector<int> image_entry;            // per image: its entry in the gathered strips
  int nimage;                              // extra ghosts appended after comm's ghosts
  int image_first;                         // index of the first image

  void remap();
  void collect_strips();
  void gather(int nvalues);
  void build_images();
  void update_images(int nvalues);
  void check_thin_sector();
};

}    // namespace LAMMPS_NS

#endif
#endif
