/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the state machine of a cement bond, header-only, no LAMMPS.

   A bond's state is the zone of the cement law it was in at its last
   evaluation (1 stop, 2 cohesion, 3 anti-reassembly, 4 free), 0 before its
   first evaluation, and in stateless mode + SEPARATED once it has reached
   zone 4, until it is back in zone 2 or 1 (a re-assembly: the zone-3 barrier
   failed). In irreversible mode reaching zone 4 breaks the bond, and the
   break is counted under the zone the bond came from: its state before.
   bond_style cement keeps 1 <-> 2 in its per-list cache only (they change
   at every vibration); every other change is stored in the bond history.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_CEMENT_STATE_H
#define CEMENT_KERNEL_CEMENT_STATE_H

#include "cement_law.h"

namespace CementKernel {

constexpr int CEMENT_SEPARATED = 10;    // added to the zone of a separated bond (stateless)

// What bond_style cement's 4-zone fast path reads of a bond of its list: the rest length, the
// cohesion width, the slopes of zones 1-2 negated (indexed by the zone) and the atoms
struct CementFastBond {
  double r0;
  double w[3];    // z2, -k1, -k2
  int i1, i2;     // bondlist[n][0], [1]
};

CEMENT_KERNEL_FUNCTION bool cement_state_near_rest(int state)
{
  return state == ZONE_STOP || state == ZONE_COHESION;
}

// a value a history may hold: 0 (never evaluated), 1-4, 11-14
inline bool cement_state_valid(double state)
{
  const int s = static_cast<int>(state);
  if (state != static_cast<double>(s)) return false;
  return (s >= 0 && s <= ZONE_FREE) || (s > CEMENT_SEPARATED && s <= CEMENT_SEPARATED + ZONE_FREE);
}

// the state of a bond found in `zone` whose state was `previous`
CEMENT_KERNEL_FUNCTION int cement_next_state(int previous, int zone, bool stateless)
{
  if (stateless &&
      (zone == ZONE_FREE || (zone == ZONE_ANTIREASSEMBLY && previous > CEMENT_SEPARATED)))
    return zone + CEMENT_SEPARATED;
  return zone;
}

// whether the change previous -> state must go to the history (all but 1 <-> 2 and no change)
CEMENT_KERNEL_FUNCTION bool cement_state_stored(int previous, int state)
{
  return state != previous && !(cement_state_near_rest(state) && cement_state_near_rest(previous));
}

// whether a bond in `state` breaks now
CEMENT_KERNEL_FUNCTION bool cement_state_breaks(int state, bool stateless)
{
  return !stateless && state == ZONE_FREE;
}

// the zone a break is counted under: the zone of the state before (a separated state read into
// irreversible mode counts as its zone); a bond never evaluated before was made beyond r2: 4
inline int cement_break_zone(int previous)
{
  const int z = previous > CEMENT_SEPARATED ? previous - CEMENT_SEPARATED : previous;
  return (z >= ZONE_STOP && z <= ZONE_FREE) ? z : ZONE_FREE;
}

// the separations and re-assemblies a stored change previous -> state makes (stateless mode)
inline int cement_state_separates(int previous, int state)
{
  return previous < CEMENT_SEPARATED && state > CEMENT_SEPARATED;
}
inline int cement_state_reassembles(int previous, int state)
{
  return previous > CEMENT_SEPARATED && state < CEMENT_SEPARATED;
}

}    // namespace CementKernel

#endif
