/* -*- c++ -*- ----------------------------------------------------------
   lammps-cement builders, stage 4: LAMMPS data files, molecule files and
   the bond_coeff include file, written whole or not at all.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_WRITER_H
#define CEMENT_BUILD_WRITER_H

#include "atom.h"

#include <string>
#include <utility>
#include <vector>

namespace CementBuild {

struct WriteOptions {
  int cement_types = 1;      // bond types reserved after the link types, for create_bonds
  int extra_bonds = 6;       // "extra bond per atom" headroom for the cement bonds
  int extra_specials = 6;    // "extra special per atom" headroom
  double margin = 0.0;       // box margin around the masses (0: 2 link lengths)
  bool hybrid = false;       // bond_coeff lines name the sub-style (bond_style hybrid)
  double diameter = 0.0;     // > 0: molecule files get Diameters and Masses sections, for
                             // atom_style hybrid bond sphere and fix pour (which needs them)
  double gap = 0.002;        // clearance used for the cb_pitch_* variables of the coeffs file
  std::string command;       // the command line, recorded in the files
};

// LAMMPS bond type of the first reserved cement type (= number of link types + 1).
int cement_bond_type(const Atom &a);

std::string data_file_text(const Atom &a, const WriteOptions &w);
std::string molecule_file_text(const Atom &a, const WriteOptions &w);
// bond_coeff lines of the link types and variables describing the numbering:
//   cb_link_types, cb_cement_type, cb_bond_types, cb_molecules, cb_masses, cb_mass,
//   cb_spacing, cb_gap and cb_pitch_x/y/z (distance between neighbouring copies in a wall,
//   faces cb_gap apart; z: stacked, studs / nesting masses in the atom above)
std::string coeff_file_text(const Atom &a, const WriteOptions &w);

// Write every (path, text) or none: each text goes to a temporary file in its target folder,
// which is renamed over the target only once all of them are complete. Throws BuildError
// naming the path that cannot be written; temporaries are removed.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>> &files);

}    // namespace CementBuild

#endif
