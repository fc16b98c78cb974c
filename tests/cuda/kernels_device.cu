/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The kernel functions the /kk styles call on a Kokkos device, compiled
   as CUDA device code (tests/cuda/check_kernels_nvcc.sh: compiled, not
   run; no GPU needed): each is called from a __global__ function, so that
   nvcc refuses the file if one of them, or anything it calls, lacks its
   __host__ __device__ mark (kernels/kernel_function.h).
------------------------------------------------------------------------- */

#include "bumper.h"
#include "cement_state.h"
#include "contact_ledger.h"
#include "ground_contact.h"
#include "ground_step.h"
#include "viscoelastic_link.h"

using namespace CementKernel;

// pair_style bumper/kk (KOKKOS/pair_bumper_kokkos.cpp)
__global__ void bumper_kernels(const double *in, double *out)
{
  const Bumper p{in[0], in[1], in[2]};
  double fpair = 0.0, pdamp = 0.0;
  out[0] = bumper_pair(p, in[3], in[4], fpair, &pdamp);
  out[1] = fpair;
  out[2] = pdamp;
  out[3] = bumper_pair_elastic(p.k, p.L, in[3], fpair);
  out[4] = fpair;
  out[5] = bumper_energy(p, in[5]) + bumper_force(p, in[5], in[4]) +
      bumper_force_unclamped(p, in[5], in[4]);
  // with friction
  const GroundContact law = bumper_friction_law(p, BumperFriction{in[6], in[7], in[8], in[9]});
  const double dx[3] = {in[10], in[11], in[12]}, dv[3] = {in[13], in[14], in[15]};
  double xi[3] = {in[16], in[17], in[18]}, ft_prev[3] = {in[19], in[20], in[21]};
  int state = static_cast<int>(in[22]);
  GroundForce gf;
  out[6] = bumper_friction_pair(law, p.L, dx, in[3], dv, in[23], true, xi, state, gf, ft_prev);
  out[7] = gf.f[0] + gf.ft_vec[1] + gf.energy + gf.slip_work + xi[2];
  // the step of a listed pair and its history (BumperHistory), with the ledger
  double h[BUMPER_NHISTORY];
  for (int m = 0; m < BUMPER_NHISTORY; m++) h[m] = in[24 + m];
  int touch = static_cast<int>(in[35]);
  double contact = 0.0, slipped = 0.0;
  bumper_friction_step(law, p.L, dx, in[3], dv, in[23], true, true, in[36], 0.5, h, touch, gf,
                       contact, slipped);
  out[8] = bumper_friction_leave(dv, in[23], true, in[36], 0.5, h, touch, contact) + contact +
      slipped + h[BUMPER_H_EPREV];
}

// bond_style viscoelastic/kk (KOKKOS/bond_viscoelastic_kokkos.cpp)
__global__ void viscoelastic_kernels(const double *in, double *out)
{
  const ViscoelasticLink p{in[0], in[1], in[2]};
  const double dx[3] = {in[3], in[4], in[5]}, dv[3] = {in[6], in[7], in[8]};
  double fi[3], pdamp = 0.0, energy = 0.0;
  out[0] = link_compute(p, dx, dv, fi, &pdamp);
  out[1] = fi[0] + fi[1] + fi[2] + pdamp;
  link_spring(p, dx, fi, &energy);
  out[2] = fi[0] + fi[1] + fi[2] + energy;
  out[3] = link_energy(p, in[9]) + link_force(p, in[9], in[10]);
}

// fix ground/kk (KOKKOS/fix_ground_kokkos.cpp)
__global__ void ground_kernels(const double *in, double *out)
{
  GroundContact law;
  law.kn = in[0];
  law.gamma_n = in[1];
  law.kt = in[2];
  law.gamma_t = in[3];
  law.mu_s = in[4];
  law.mu_d = in[5];
  const double x[3] = {in[6], in[7], in[8]}, v[3] = {in[9], in[10], in[11]};
  const double c[3] = {0.0, 0.0, 0.0};
  double n[3], xi[3] = {in[12], in[13], in[14]}, ft_prev[3] = {in[15], in[16], in[17]};
  int state = static_cast<int>(in[18]);
  double delta = ground_plane(x, 2, 0.0, true, n);
  delta += ground_sphere(x, c, in[19], n);
  GroundForce gf;
  out[0] = ground_contact(law, delta, n, v, in[20], true, xi, state, gf, ft_prev);
  out[1] = contact_step_dissipation(ft_prev, gf.f, v, in[21], gf.energy, in[20]);
  out[2] = gf.slip_work + xi[0] + xi[1] + xi[2] + state;
  // a foundation
  const CementZones fz{0.0, in[22], in[23], in[24], in[25], in[26]};
  double fc[3] = {0.0, 0.0, 0.0}, ecem = 0.0;
  out[3] = cement_anchor(cement_prepare(fz), x, fc, ecem) + fc[0] + ecem;
  // a mass's whole step, with its history and sums (kernels/ground_step.h)
  double h[GH_NHIST];
  for (int m = 0; m < GH_NHIST; m++) h[m] = in[27 + m];
  GroundStepSums sums;
  ground_mass_step(law, cement_prepare(fz), delta, n, v, x, in[20], false, h, fc, sums);
  sums += GroundStepSums();
  out[4] = fc[2] + h[GH_EPREV] + sums.step[4] + sums.fric + sums.damp + sums.nbroken;
}

// bond_style cement/kk (KOKKOS/bond_cement_kokkos.cpp): the fast path, the 4-zone and node
// laws, the state machine
__global__ void cement_kernels(const double *in, double *out)
{
  CementLaw law;
  law.set = 1;
  law.relative = 1;
  law.zones.k1 = in[0];
  law.zones.k2 = in[1];
  law.zones.k3 = in[2];
  law.zones.z2 = in[3];
  law.zones.z3 = in[4];
  const double r0 = cement_rest_length(law, true, in[5], in[6]);
  int zone = 0, segment = 0;
  double energy = 0.0;
  const double w[3] = {in[3], -in[0], -in[1]};
  out[0] = cement_force_near_rest(r0, w, in[6], zone);
  out[1] = cement_force<true>(cement_law_zones(law, r0), in[6], energy, zone) + energy;
  out[2] = cement_law_force<false>(law, r0, in[6], energy, zone);
  law.kind = CementLaw::NODES;
  law.nodes.n = 2;
  out[3] = cement_law_force<true>(law, r0, in[6], energy, zone) + energy +
      cement_nodes_force<false>(law.nodes, in[7], energy, segment, 1) + segment;
  const int state = cement_next_state(static_cast<int>(in[8]), zone, in[9] > 0.0);
  out[4] = state + cement_state_stored(static_cast<int>(in[8]), state) +
      cement_state_breaks(state, false) + cement_state_near_rest(state);
}
