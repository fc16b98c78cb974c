/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cement/fragments,ComputeCementFragments);
// clang-format on
#else

#ifndef LMP_COMPUTE_CEMENT_FRAGMENTS_H
#define LMP_COMPUTE_CEMENT_FRAGMENTS_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The fragments of the group, from the per-atom fragment IDs of a compute such as LAMMPS's
// aggregate/atom (or cluster/atom, fragment/atom): scalar = number of fragments, vector[1..N]
// = the masses of the N largest (descending, 0 beyond the count), local array one row per
// fragment (fragment ID, number of atoms, mass), all rows on processor 0: for dump local and
// fix ave/histo ... kind local (the mass histogram over time). With "bonds" instead of c_ID it
// makes the IDs itself (and gives them as its per-atom vector): aggregate/atom's with the bonds
// alone, without its neighbour list.
class ComputeCementFragments : public Compute {
 public:
  ComputeCementFragments(class LAMMPS *, int, char **);
  ~ComputeCementFragments() override;
  void init() override;
  double compute_scalar() override;
  void compute_peratom() override;
  void compute_vector() override;
  void compute_local() override;
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 private:
  std::string id_ids;       // the per-atom compute of fragment IDs (empty: "bonds", this one)
  class Compute *ids;
  int nlargest;
  bigint computed;          // the step the fragments were gathered at (-1: never)
  bool from_bonds;          // the IDs made here from the bonds
  int nmax;
  double *fragment_id;      // from_bonds: per atom (local and ghost), 0 outside the group
  std::vector<double> rows;          // ID, atoms, mass per fragment, by decreasing mass
  std::vector<double *> row_ptr;     // array_local
  void gather();
};

}    // namespace LAMMPS_NS

#endif
#endif
